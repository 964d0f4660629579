"""Hokuyo URG firmware on a fake clock: every host vector answered as the vector file says, the
scan timeline, ranges from the world, streams, faults, RS-232C pacing."""
from __future__ import annotations

import math

import pytest

from sim.devices.hokuyo.firmware import (USB_PACING_BAUD, URG_04LX, UTM_30LX, HokuyoFaults, HokuyoFirmware,
                                         HokuyoSettings)
from sim.tests.fakes import FixedLaser
from sim.tests.hokuyo_rig import HokuyoRig
from sim.tests.scip_host import MessageSplitter, load_scip_vectors, sum_char

STEP_DEG = 360.0 / 1024
STEP_TIME = 0.1 / 1024


def replies(settings: HokuyoSettings, requests: list[bytes], wait: float = 0.02) -> list[bytes]:
    """Sends the requests together at t = 0 and returns each reply's exact bytes."""
    rig = HokuyoRig(settings)
    rig.fw.receive(b"".join(requests), 0.0)
    rig.run_until(wait)
    raw = b"".join(d for _, d in rig.raw)
    parts = raw.split(b"\n\n")
    return [p + b"\n\n" for p in parts[:-1]]


# scenario: settings, host requests (vector names, or raw lines), expected replies (vector names)
SCENARIOS = [
    (dict(), ["host_vv", "host_vv_tag", "host_pp"], ["sensor_vv_urg04lx", "sensor_vv_tag", "sensor_pp_urg04lx"]),
    (dict(), ["host_vv", "host_pp"], ["real_urg04lx_vv", "real_urg04lx_pp"]),
    (dict(timer_start_ms=0x081615), ["host_ii"], ["sensor_ii_urg04lx_laser_off"]),
    (dict(timer_start_ms=0x6A5404), ["host_bm", "host_ii", "host_bm", "host_cr_00"],
     ["sensor_bm_ok", "real_urg04lx_ii", "real_urg04lx_bm_already_on", "real_urg04lx_cr00_already"]),
    (dict(), ["host_bm", "host_bm"], ["sensor_bm_ok", "sensor_bm_already_on"]),
    (dict(), ["host_qt", "host_qt_tag", "host_rs", "host_rt"],
     ["sensor_qt_ok", "sensor_qt_tag", "sensor_rs_ok", "sensor_rt_ok"]),
    (dict(timer_start_ms=6968824), ["host_tm1", "host_tm0", "host_tm0", "host_tm1", "host_tm2", "host_tm2", "host_tm3"],
     ["sensor_tm1_not_in_adjust_mode", "sensor_tm0_ok", "sensor_tm0_already", "sensor_tm1_ok", "sensor_tm2_ok",
      "sensor_tm2_already_off", "sensor_tm3_invalid"]),
    (dict(timer_start_ms=16_000_000), ["host_tm0", "host_tm1_tag"], ["sensor_tm0_ok", "sensor_tm1_tag"]),
    (dict(timer_start_ms=3_292_603), ["host_tm0", "host_tm1", "host_tm2"],
     ["real_uxm30lxe_tm0", "real_uxm30lxe_tm1", "real_uxm30lxe_tm2"]),
    (dict(), ["host_ss_019200", "host_ss_012345", "host_ss_115200"],
     ["sensor_ss_same", "sensor_ss_invalid", "sensor_ss_ok"]),
    (dict(), ["host_cr_00", "host_cr_11", "host_cr_05"], ["sensor_cr_already", "sensor_cr_out_of_range", "sensor_cr_ok"]),
    (dict(model=UTM_30LX), ["host_cr_00"], ["sensor_cr_not_supported"]),
    (dict(model=UTM_30LX), ["host_cr_00"], ["real_utm30lx_cr00_not_supported"]),
    (dict(model=UTM_30LX), ["host_vv", "host_pp"], ["real_utm30lx_vv", "real_utm30lx_pp"]),
    (dict(model=UTM_30LX, timer_start_ms=0x4991D0), ["host_bm", "host_ii"], ["sensor_bm_ok", "real_utm30lx_ii"]),
    (dict(), ["host_hs_1"], ["sensor_hs_not_supported"]),
    (dict(), ["host_gd_all_urg04lx", "host_gd_end_before_start", "host_gd_end_out_of_range", "host_gd_bad_start"],
     ["sensor_gd_laser_off", "sensor_gd_end_before_start", "sensor_gd_end_out_of_range", "sensor_gd_bad_start"]),
    (dict(), ["host_md_bad_interval", "host_md_bad_count"], ["sensor_md_bad_interval", "sensor_md_bad_count"]),
    (dict(), ["host_md_two_scans"], ["sensor_md_ack"]),
    (dict(), ["host_md_forever"], ["sensor_md_forever_ack"]),
    (dict(), ["host_ms_tag"], ["sensor_ms_tag_ack"]),
    (dict(), ["host_undefined", "host_tag_too_long", "host_tag_bad_char"],
     ["sensor_undefined_0e", "sensor_tag_too_long", "sensor_tag_bad_char"]),
    (dict(protocol="1.1"), ["host_scip2"], ["sensor_scip2_ok"]),
    (dict(protocol="2.0"), ["host_scip2"], ["sensor_scip2_rejected_0e"]),
]

# host vectors answered by scans (checked below with a scene that yields their values) or otherwise
HOST_VECTORS_ELSEWHERE = {
    "host_gd_straddle", "host_gd_three_full_blocks", "host_gs_one_full_block",   # produced exactly, below
    "host_gd_small", "host_gs_small", "host_gd_cluster3",   # hold error code 7, which no world range yields:
                                                            # rebuilt at codec level (test_hokuyo_scip)
    "host_gd_crlf", "host_bare_lf",                          # terminator tests below
}


@pytest.mark.parametrize("settings, requests, expected", SCENARIOS)
def test_replies_match_the_vector_file(settings, requests, expected):
    v = load_scip_vectors()
    got = replies(HokuyoSettings(protocol=settings.pop("protocol", "2.0"), **settings), [v[r] for r in requests])
    assert got[:len(expected)] == [v[e] for e in expected]


def test_every_host_vector_is_answered_by_some_test():
    v = load_scip_vectors()
    used = {r for _, requests, _ in SCENARIOS for r in requests} | HOST_VECTORS_ELSEWHERE
    assert {n for n in v if n.startswith("host_")} <= used


def _scene_from_vector(raw: bytes, width: int, first_step: int) -> FixedLaser:
    """A laser whose beam at step ``first_step + i`` reads the vector's value ``i``."""
    values = MessageSplitter().feed(raw)[0].scan(width)[1]

    def fn(angle_deg: float, t: float) -> float:
        step = round((angle_deg - 90.0) / STEP_DEG + 384)
        return values[step - first_step] / 1000.0
    return FixedLaser(fn)


@pytest.mark.parametrize("host, sensor, width, first", [
    ("host_gd_straddle", "sensor_gd_straddle", 3, 384),
    ("host_gd_three_full_blocks", "sensor_gd_three_full_blocks", 3, 384),
    ("host_gs_one_full_block", "sensor_gs_one_full_block", 2, 384),
])
def test_single_scans_reproduce_the_vectors_from_a_scene(host, sensor, width, first):
    v = load_scip_vectors()
    stamp = MessageSplitter().feed(v[sensor])[0].scan(width)[0]
    rig = HokuyoRig(HokuyoSettings(protocol="2.0", timer_start_ms=stamp), _scene_from_vector(v[sensor], width, first))
    rig.ask("BM")
    rig.run_until(0.06)          # scan 0 (stamped at power-on) has passed its last requested step
    assert rig.raw_reply(v[host][:-1]) == v[sensor]


def test_crlf_ends_one_request_and_a_bare_lf_gets_no_reply():
    v = load_scip_vectors()
    rig = HokuyoRig()
    assert rig.raw_reply(b"", terminator=v["host_bare_lf"]) == b""
    got = rig.raw_reply(v["host_gd_crlf"][:-2], terminator=b"\r\n")
    assert got == b"GD0380038801\n10Q\n\n"       # one reply, echo without the CR (laser off)
    assert rig.fw.commands == 1


# ------------------------------------------------------------------ protocol states


def test_scip11_answers_everything_but_the_switch_with_e():
    rig = HokuyoRig(HokuyoSettings())             # the URG-04LX powers up in SCIP 1.1
    assert rig.raw_reply("QT") == b"QT\nE\n\n"
    assert rig.raw_reply("SCIP2.0") == b"SCIP2.0\n0\n\n"
    assert rig.raw_reply("QT") == b"QT\n00P\n\n"


def test_utm30lx_has_no_scip11():
    assert HokuyoRig(HokuyoSettings(model=UTM_30LX)).raw_reply("QT") == b"QT\n00P\n\n"
    with pytest.raises(ValueError):
        HokuyoSettings(model=UTM_30LX, protocol="1.1")


def test_time_adjust_mode_refuses_everything_but_tm():
    rig = HokuyoRig()
    rig.ask("TM0")
    assert rig.raw_reply("VV") == b"VV\n0Ee\n\n"
    assert rig.raw_reply("TM2") == b"TM2\n00P\n\n"
    assert rig.ask("VV")[0].status == b"00"


def test_parameter_length_errors():
    rig = HokuyoRig()
    assert rig.ask("GD004407250")[0].status == b"0C"     # one character short
    assert rig.ask("GD00440725011")[0].status == b"0D"   # one too many, no tag
    assert rig.ask("VVX")[0].status == b"0D"


# ------------------------------------------------------------------ the scan timeline


def test_stream_delivers_every_scan_started_after_the_command():
    rig = HokuyoRig(HokuyoSettings(protocol="2.0", timer_start_ms=1000))
    rig.run_until(0.25)                           # scan 2 is under way: not delivered
    rig.send("MD0044072501000")
    rig.run_until(0.75)
    msgs = rig.take()
    assert msgs[0].status == b"00"
    data = msgs[1:]
    stamps = [m.scan(3)[0] for m in data]
    assert stamps == [1300, 1400, 1500, 1600]
    # each leaves once step 725 of its scan was measured
    for m, k in zip(data, range(3, 7)):
        assert m.end_time == pytest.approx(k * 0.1 + 726 * STEP_TIME, abs=0.002)


def test_finite_stream_counts_down_and_switches_the_laser_off():
    rig = HokuyoRig()
    msgs = rig.ask("MD0380038801003", wait=0.5)
    assert [m.echo for m in msgs] == [b"MD0380038801003", b"MD0380038801002", b"MD0380038801001",
                                      b"MD0380038801000"]
    assert not rig.fw.laser and not rig.fw.streaming
    assert rig.ask("GD0380038801")[0].status == b"10"


def test_scan_interval_skips_scans():
    rig = HokuyoRig(HokuyoSettings(protocol="2.0", timer_start_ms=0))
    msgs = rig.ask("MD0380038802200", wait=1.0)[1:]
    stamps = [m.scan(3)[0] for m in msgs]
    assert [b - a for a, b in zip(stamps, stamps[1:])] == [300] * (len(stamps) - 1)
    assert len(msgs[0].scan(3)[1]) == 5                # 9 steps in groups of 2: the last group is emitted


def test_qt_stops_the_stream_after_the_message_in_progress():
    rig = HokuyoRig(HokuyoSettings(protocol="2.0", link="rs232", baud=115200))
    rig.ask("MD0044072501000", wait=0.3)
    # at 115200 bit/s a full scan takes 186 ms: scan 3's message (ready at 0.371) is on the wire at 0.38
    rig.run_until(0.3 + 726 * STEP_TIME + 0.01)
    rig.take()
    rig.send("QT")
    rig.run_for(1.0)
    msgs = rig.take()
    assert [m.echo for m in msgs] == [b"MD0044072501000", b"QT"]
    assert msgs[0].scan(3)[0] == 300              # the message in progress finished intact


def test_reply_during_a_stream_goes_between_data_messages():
    rig = HokuyoRig(HokuyoSettings(protocol="2.0", link="rs232", baud=115200))
    rig.ask("MD0044072501000", wait=0.372)   # the first data message has just started
    rig.send("II")
    rig.run_for(0.5)
    for m in rig.take():                      # every message is intact: nothing inside another
        if m.echo == b"II":
            assert m.parameters()["LASR"] == "ON"
        else:
            assert m.scan(3)[0] >= 0


def test_second_md_replaces_the_stream():
    rig = HokuyoRig()
    rig.ask("MD0044072501000", wait=0.25)
    msgs = rig.ask("MS0100020001000", wait=0.4)
    assert msgs[0].echo == b"MS0100020001000" and msgs[0].status == b"00"
    assert all(m.echo == b"MS0100020001000" for m in msgs[1:]) and len(msgs) >= 3


def test_gd_answers_with_the_latest_complete_scan():
    rig = HokuyoRig(HokuyoSettings(protocol="2.0", timer_start_ms=0))
    rig.ask("BM")
    rig.run_until(0.33)                         # scan 3 started at 0.3
    rig.send("GD0044072501")
    rig.send("GD0044010001")
    rig.run_for(0.005)
    first, second = rig.take()
    assert first.scan(3)[0] == 200               # step 725 of scan 3 is measured only at 0.371
    assert second.scan(3)[0] == 300              # steps 44-100 of scan 3 were done by 0.31


def test_motor_speed_level_slows_the_scans():
    rig = HokuyoRig(HokuyoSettings(protocol="2.0", timer_start_ms=0))
    rig.ask("CR05")
    msgs = rig.ask("MD0044072501000", wait=1.2)[1:]
    stamps = [m.scan(3)[0] for m in msgs]
    steps = [b - a for a, b in zip(stamps, stamps[1:])]
    assert all(105 <= s <= 106 for s in steps[1:])     # 570 rpm: 105.26 ms per scan


def test_rs_restarts_the_timer_and_switches_the_laser_off():
    rig = HokuyoRig(HokuyoSettings(protocol="2.0", timer_start_ms=5000))
    rig.ask("BM")
    rig.run_until(1.0)
    rig.ask("RS")
    assert not rig.fw.laser
    assert rig.fw.timer_ms(rig.t) < 100


def test_timer_wraps_at_24_bits():
    rig = HokuyoRig(HokuyoSettings(protocol="2.0", timer_start_ms=(1 << 24) - 250))
    stamps = [m.scan(3)[0] for m in rig.ask("MD0380038801000", wait=0.6)[1:]]
    assert stamps[0] > (1 << 24) - 200 and min(stamps) < 500


# ------------------------------------------------------------------ ranges


def test_ranges_become_millimetres_and_error_codes():
    def scene(a, t):
        step = round((a - 90.0) / STEP_DEG + 384)
        return {380: 1.5, 381: math.inf, 382: 7.0, 383: 0.01, 384: 4.2}.get(step, 1.0)
    rig = HokuyoRig(source=FixedLaser(scene))
    rig.ask("BM")
    rig.run_until(0.2)
    _, gd = rig.ask("GD0380038401")[0].scan(3)
    _, gs = rig.ask("GS0380038401")[0].scan(2)
    assert gd == [1500, 0, 0, 19, 4200]          # no echo and beyond 5.6 m: 0; too close: 19
    assert gs == [1500, 0, 0, 19, 4095]          # 2 characters: capped at 4095


def test_step_angles_and_measuring_times_follow_the_geometry():
    laser = FixedLaser(lambda a, t: 2.0)
    rig = HokuyoRig(source=laser)
    rig.ask("MD0044072501001", wait=0.2)
    first, last = laser.calls[0], laser.calls[-1]
    assert first[0] == pytest.approx(90.0 + (44 - 384) * STEP_DEG)     # step 44: -119.53 deg from ahead
    assert first[1] == pytest.approx(STEP_DEG)
    assert sum(c[2] for c in laser.calls) == 682
    assert first[3] == pytest.approx(0.1 + (44 + 15.5) * STEP_TIME)     # middle of the first 32 steps
    assert last[3] > first[3] + 0.06


def test_grouping_in_the_firmware_takes_the_nearest():
    rig = HokuyoRig(source=FixedLaser(lambda a, t: 1.0 + (a - 90.0) / 100.0))
    rig.ask("BM")
    rig.run_until(0.2)
    _, v = rig.ask("GD0380038803")[0].scan(3)
    assert v == [round(1000 + (380 - 384) * STEP_DEG * 10), round(1000 + (383 - 384) * STEP_DEG * 10),
                 round(1000 + (386 - 384) * STEP_DEG * 10)]


# ------------------------------------------------------------------ faults and links


def test_corrupt_every_nth_data_message():
    rig = HokuyoRig(HokuyoSettings(protocol="2.0", faults=HokuyoFaults(corrupt_every=2)))
    msgs = rig.ask("MD0044072501000", wait=0.65)[1:]
    ok = []
    for m in msgs:
        try:
            m.scan(3)
            ok.append(True)
        except AssertionError:
            ok.append(False)
    assert ok == [True, False, True, False, True, False][:len(ok)] and len(ok) >= 5


def test_hardware_error_every_nth_scan():
    rig = HokuyoRig(HokuyoSettings(protocol="2.0", faults=HokuyoFaults(hardware_error_every=3)))
    msgs = rig.ask("MD0044072501000", wait=0.75)[1:]
    assert [m.status for m in msgs][:6] == [b"99", b"99", b"52", b"99", b"99", b"52"]
    assert msgs[2].body == []                    # an error status carries no data


def test_stream_left_running_at_power_on():
    rig = HokuyoRig(HokuyoSettings(faults=HokuyoFaults(stream_at_start=True)))
    rig.run_until(0.3)
    msgs = rig.take()
    assert msgs and all(m.echo == b"MD0044072501000" and m.status == b"99" for m in msgs)
    assert rig.raw_reply("QT", wait=0.2).endswith(b"QT\n00P\n\n")


def test_comment_checksum_quirk_and_stat_text():
    rig = HokuyoRig(HokuyoSettings(protocol="2.0", faults=HokuyoFaults(comment_checksum_quirk=True,
                                                                       stat="Laser malfunction")))
    body = {l.split(b":")[0]: l for l in rig.ask("II")[0].body}
    scsp = body[b"SCSP"]
    assert scsp[-1] == sum_char(b"SCSP:Initial(600[rpm])") != sum_char(scsp[:-2])
    assert body[b"STAT"].startswith(b"STAT:Laser malfunction;")


def test_usb_ignores_the_bit_rate_and_sends_fast():
    rig = HokuyoRig()
    assert not rig.fw.checks_line_baud and rig.fw.line_baud == USB_PACING_BAUD
    rig.ask("SS115200")
    rig.run_until(0.2)
    rig.send("MD0044072501001")
    rig.run_for(0.3)
    data = rig.take()[1]
    assert data.end_time - (0.3 + 726 * STEP_TIME) < 0.003      # 2.1 kB in under 2 ms
    assert rig.fw.bit_rate == 115200 and rig.fw.line_baud == USB_PACING_BAUD


def test_rs232_switches_the_rate_after_the_reply():
    rig = HokuyoRig(HokuyoSettings(protocol="2.0", link="rs232"))
    assert rig.fw.checks_line_baud and rig.fw.line_baud == 19200
    rig.ask("SS115200")
    assert rig.fw.line_baud == 115200
    rig.ask("RS")
    assert rig.fw.line_baud == 19200


def test_rs232_at_19200_drops_scans_the_wire_cannot_carry():
    rig = HokuyoRig(HokuyoSettings(protocol="2.0", link="rs232"))
    msgs = rig.ask("MD0044072501000", wait=5.0)[1:]
    assert 4 <= len(msgs) <= 5                    # a full scan takes 1.11 s at 19200 bit/s
    gaps = [b.end_time - a.end_time for a, b in zip(msgs, msgs[1:])]
    assert all(1.1 < g < 1.25 for g in gaps)
    assert rig.fw.scans_dropped >= 35
    assert rig.fw.scans_sent - len(msgs) in (0, 1)   # the last one may still be on the wire


def test_snapshot_reports_the_state():
    rig = HokuyoRig()
    rig.ask("MD0044072501000", wait=0.3)
    snap = rig.fw.snapshot()
    assert snap["streaming"] == "MD0044072501000" and snap["laser"] and snap["protocol"] == "2.0"
    assert snap["model"] == "URG-04LX" and snap["scans_sent"] >= 1 and snap["link"] == "usb"
