"""The LMS200 side of ``record`` and ``replay``, built on the emulator's LMS200 code (``sim``).

- Framing, CRC and command telegrams: ``sim.devices.lms200.telegram`` (the emulator's codec).
- Value encoding, masks and special codes: ``sim.devices.lms200.scan``.
- ``replay``: the emulator's own firmware (``Lms200Firmware``) answers the driver, and
  :class:`RecordedLaser` feeds it recorded ranges instead of a simulated world.
- ``record``: :func:`decode_b0` turns a received B0h payload into a :class:`tools.foxglove.Scan`;
  it is the inverse of the emulator's ``b0_payload`` (the emulator itself never needs to decode).
"""

from __future__ import annotations

import math

from sim.devices.lms200 import scan as lms_scan
from sim.devices.lms200.telegram import build_telegram

from . import foxglove

# Host commands (lms200-protocol.md): 20h mode change; 24h = continuous output of all values.
CMD_STREAM_ALL = bytes((0x20, 0x24))
CMD_STOP_STREAM = bytes((0x20, 0x25))
BAUD_COMMANDS = {9600: bytes((0x20, 0x42)), 19200: bytes((0x20, 0x41)), 38400: bytes((0x20, 0x40))}

# value - mask offset -> RangeState (lms200-protocol.md §12.4; mask - 0 = no stop signal)
SPECIAL_CODES = {0: "NO_ECHO", 1: "DAZZLED", 2: "OVERFLOW", 4: "LOW_SIGNAL", 5: "INVALID", 8: "TOO_FAR"}

# a range the firmware encodes as "measured value > maximum" in every unit and mode
TOO_FAR_M = 1.0e6

# readings per scan -> (first angle deg in the sensor frame, step deg), for the five variants
GEOMETRY = {181: (0.0, 1.0), 361: (0.0, 0.5), 101: (40.0, 1.0), 201: (40.0, 0.5), 401: (40.0, 0.25)}


def host_telegram(body: bytes, address: int = 0) -> bytes:
    """A host-to-device telegram (the emulator's framing)."""
    return build_telegram(address, body)


def decode_b0(payload: bytes, timestamp_ns: int, counter: int, mode: int = 0) -> foxglove.Scan:
    """A B0h payload (``B0 count values... [status]``, from a telegram's RSP byte on) to a scan.

    Readings at or above ``mask - 8`` are device codes, never distances (§12.4). ``mode`` is the
    measuring mode (00h: 13-bit distances, the default)."""
    if len(payload) < 3 or payload[0] != 0xB0:
        raise ValueError("not a B0h measured-values telegram")
    count_word = payload[1] | payload[2] << 8
    n = count_word & 0x03FF
    unit = count_word >> 14
    if n not in GEOMETRY:
        raise ValueError(f"B0h with {n} values (partial or unknown variant)")
    if len(payload) < 3 + 2 * n:
        raise ValueError(f"B0h declares {n} values but carries {(len(payload) - 3) // 2}")
    mask = lms_scan.DISTANCE_MASKS[mode]
    per_mm = 1 if unit == lms_scan.UNIT_MM else 10
    ranges, states = [], []
    for i in range(n):
        v = (payload[3 + 2 * i] | payload[4 + 2 * i] << 8) & mask
        code = mask - v
        if code <= lms_scan.CODE_TOO_FAR:
            ranges.append(0)
            states.append(SPECIAL_CODES.get(code, "INVALID"))
        else:
            ranges.append(v * per_mm)
            states.append("VALID")
    first_deg, step_deg = GEOMETRY[n]
    interlace = int(lms_scan.ROTATION_PERIOD * 1e9) if step_deg < 1 else 0
    return foxglove.Scan(timestamp_ns, math.radians(first_deg - 90), math.radians(step_deg), ranges, states,
                         "laser", counter, (mask - lms_scan.CODE_TOO_FAR - 1) * per_mm, 0, interlace)


class RecordedLaser:
    """A ``LaserRangeSource`` (sim/sensors.py) that measures recorded scans instead of a world.

    At ``speed`` > 0 the scan measured at emulator time t is the newest recorded scan whose log time,
    replayed from ``start`` at that speed, is due by t. At speed 0 each recorded scan is measured for
    ``hold`` seconds (set it to the link's scan period so that every scan is sent about once).
    Ranges between recorded beams take the nearest beam; angles outside the recording read no echo.
    TOO_FAR readings are sent as the too-far code, every other non-VALID state as no echo.
    """

    def __init__(self, scans: list[tuple[int, foxglove.Scan]], start: float, speed: float = 1.0,
                 hold: float = 0.21312, loop: bool = False) -> None:
        if not scans:
            raise ValueError("the recording has no scans")
        self.scans = scans
        self.start = start
        self.speed = speed
        self.hold = hold
        self.loop = loop
        self.t0 = scans[0][0]
        self.index = 0
        self.finished = False

    def restart(self, start: float) -> None:
        """Plays the recording from its first scan, starting at time ``start``."""
        self.start = start
        self.index = 0
        self.finished = False

    def _current(self, t: float) -> foxglove.Scan:
        elapsed = max(0.0, t - self.start)
        n = len(self.scans)
        if self.speed > 0:
            span = (self.scans[-1][0] - self.t0) / 1e9 / self.speed
            if self.loop:
                elapsed %= span + (span / max(n - 1, 1) if n > 1 else 1.0)  # one mean interval between passes
            due = self.t0 + elapsed * self.speed * 1e9
            if due < self.scans[self.index][0]:
                self.index = 0  # a new pass
            while self.index + 1 < n and self.scans[self.index + 1][0] <= due:
                self.index += 1
            self.finished = not self.loop and self.index == n - 1
        else:
            k = int(elapsed / self.hold)
            self.index = k % n if self.loop else min(k, n - 1)
            self.finished = not self.loop and k >= n
        return self.scans[self.index][1]

    def measure_raster(self, first_deg: float, step_deg: float, count: int, t: float) -> list[float]:
        scan = self._current(t)
        out = []
        for i in range(count):
            a = math.radians(first_deg + i * step_deg - 90)   # sensor frame (0 deg right) to laser frame
            j = int(round((a - scan.start_angle) / scan.angle_step))
            if 0 <= j < len(scan.ranges_mm) and scan.valid(j):
                out.append(scan.ranges_mm[j] / 1000.0)
            elif 0 <= j < len(scan.ranges_mm) and scan.states[j] == "TOO_FAR":
                out.append(TOO_FAR_M)  # beyond every mode's maximum: the firmware sends the too-far code
            else:
                out.append(math.inf)  # no echo (other device codes are not reproduced)
        return out
