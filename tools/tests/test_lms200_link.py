import math

import pytest

from sim.devices.lms200 import scan as lms_scan
from sim.devices.lms200.telegram import device_telegram
from tools import foxglove
from tools.lms200_link import RecordedLaser, decode_b0


def b0(values, unit=lms_scan.UNIT_MM):
    # the emulator's own encoder, then strip STX ADR LEN and the status + CRC
    telegram = device_telegram(0, lms_scan.b0_payload(values, unit))
    return telegram[4:-3]


def test_decoding_inverts_the_emulators_b0_encoding_including_the_device_codes():
    ranges_m = [1.234 + 0.01 * i for i in range(361)]
    ranges_m[10] = math.inf      # no echo
    ranges_m[11] = 9.0           # beyond 8.183 m in mm mode: too far
    values = [lms_scan.encode_range(r, lms_scan.UNIT_MM, 0) for r in ranges_m]
    scan = decode_b0(b0(values), 5, 3)
    assert scan.ranges_mm[0] == 1234 and scan.ranges_mm[360] == 4834
    assert scan.states[10] == "NO_ECHO" and scan.ranges_mm[10] == 0
    assert scan.states[11] == "TOO_FAR"
    assert scan.start_angle == pytest.approx(-math.pi / 2)
    assert scan.angle_step == pytest.approx(math.radians(0.5))
    assert scan.interlace_offset_ns == 13_320_000 and scan.scan_counter == 3 and scan.timestamp_ns == 5


def test_centimetre_mode_and_the_100_degree_variants_are_decoded():
    values = [lms_scan.encode_range(12.5, lms_scan.UNIT_CM, 0)] * 401
    scan = decode_b0(b0(values, lms_scan.UNIT_CM), 0, 0)
    assert scan.ranges_mm[0] == 12500
    assert scan.start_angle == pytest.approx(math.radians(-50))
    assert scan.angle_step == pytest.approx(math.radians(0.25))


def test_a_partial_or_short_telegram_is_refused():
    with pytest.raises(ValueError, match="B0h with 7 values"):
        decode_b0(b0([100] * 7), 0, 0)
    with pytest.raises(ValueError, match="declares 181"):
        decode_b0(b0([100] * 181)[:100], 0, 0)


def scans(n, period_ns=200_000_000):
    step = math.radians(0.5)
    return [(k * period_ns, foxglove.Scan(k * period_ns, -math.pi / 2, step, [1000 + k] * 361, ["VALID"] * 361,
                                          scan_counter=k)) for k in range(n)]


def test_at_recorded_speed_the_newest_due_scan_is_measured():
    laser = RecordedLaser(scans(5), start=10.0, speed=1.0)
    assert laser.measure_raster(0, 1, 181, 10.0)[0] == 1.000
    assert laser.measure_raster(0, 1, 181, 10.45)[90] == 1.002
    assert not laser.finished
    assert laser.measure_raster(0.5, 1, 180, 11.0)[0] == 1.004
    assert laser.finished


def test_at_speed_zero_each_scan_is_held_for_one_link_period():
    laser = RecordedLaser(scans(3), start=0.0, speed=0, hold=0.25)
    seen = [laser.measure_raster(0, 1, 181, t)[0] for t in (0.0, 0.2, 0.3, 0.55, 0.8)]
    assert seen == [1.0, 1.0, 1.001, 1.002, 1.002]
    assert laser.finished


def test_raster_angles_map_onto_the_recorded_beams():
    s = scans(1)[0][1]
    s.ranges_mm[1] = 2000      # 0.5 deg in the sensor frame (-89.5 deg in the laser frame)
    s.states[2] = "TOO_FAR"
    laser = RecordedLaser([(0, s)], start=0, speed=1)
    odd = laser.measure_raster(0.5, 1, 180, 0)   # the second rotation: half degrees
    assert odd[0] == 2.0
    even = laser.measure_raster(0, 1, 181, 0)
    assert even[1] > 1000  # index 2: too far, beyond every mode's maximum
