"""LMS200 scan geometry and measured-value encoding (lms200-protocol.md §10-§13).

The mirror turns at 75 Hz (13.32 ms per rotation) and measures a 1 deg raster per rotation.
Finer resolutions interlace rotations: at 0.5 deg, value i comes from rotation ``i % 2`` of the
scan (even indices: integer degrees, first rotation; odd: half degrees, 13.32 ms later); at
0.25 deg from rotation ``i % 4``.
"""
from __future__ import annotations

import math
from dataclasses import dataclass

ROTATION_PERIOD = 0.01332     # s, TL §3.4

UNIT_CM = 0
UNIT_MM = 1

# Measuring modes (77h block D) the emulator supports: mode -> distance-bit mask (§12.3).
DISTANCE_MASKS = {0x00: 0x1FFF, 0x01: 0x1FFF, 0x02: 0x1FFF, 0x03: 0x3FFF, 0x04: 0x3FFF,
                  0x05: 0x7FFF, 0x06: 0x7FFF}

# Special values are (mask - k) (§12.4).
CODE_NO_ECHO = 0          # mask - 0: measured value not valid (no stop signal)
CODE_TOO_FAR = 8          # mask - 8: measured value > maximum value


@dataclass(frozen=True)
class Variant:
    """Scanning angle (deg) and angular resolution (1/100 deg), as in command 3Bh."""

    angle: int
    resolution: int

    @property
    def count(self) -> int:
        """Values per complete scan: 181, 361, 101, 201 or 401."""
        return self.angle * 100 // self.resolution + 1

    @property
    def rotations(self) -> int:
        """Mirror rotations per complete scan (1, 2 or 4)."""
        return 100 // self.resolution

    @property
    def first_angle(self) -> float:
        """Sensor-frame angle of value 0: 0 deg for 180 deg variants, 40 deg for 100 deg."""
        return (180 - self.angle) / 2.0

    @property
    def step_deg(self) -> float:
        """Angular step between consecutive values."""
        return self.resolution / 100.0

    @property
    def scan_time(self) -> float:
        """Seconds per complete scan: 13.32, 26.64 or 53.28 ms."""
        return self.rotations * ROTATION_PERIOD

    def raster(self, r: int) -> tuple[float, int]:
        """(first angle, value count) measured by rotation ``r`` (0-based) of a scan, 1 deg apart."""
        first = self.first_angle + r * self.step_deg
        count = len(range(r, self.count, self.rotations))
        return first, count


DEFAULT_VARIANT = Variant(180, 50)
VALID_VARIANTS = frozenset({Variant(180, 100), Variant(180, 50), Variant(100, 100),
                            Variant(100, 50), Variant(100, 25)})


def encode_range(r_m: float, unit: int, mode: int) -> int:
    """One value word for a range in metres (``math.inf`` = no echo), no flag bits set."""
    mask = DISTANCE_MASKS[mode]
    if r_m == math.inf or r_m != r_m:
        return mask - CODE_NO_ECHO
    v = int(round(r_m * (1000.0 if unit == UNIT_MM else 100.0)))
    return min(max(v, 0), mask - CODE_TOO_FAR)


def count_word(n: int, unit: int, partial_raster: int | None = None) -> int:
    """B0h count word: bits 0-9 count, bit 13 partial scan, bits 11-12 raster, bits 14-15 unit."""
    w = (n & 0x03FF) | (unit << 14)
    if partial_raster is not None:
        w |= (1 << 13) | ((partial_raster & 3) << 11)
    return w


def words(values: list[int]) -> bytes:
    """Little-endian 16-bit words."""
    out = bytearray()
    for v in values:
        out += bytes((v & 0xFF, (v >> 8) & 0xFF))
    return bytes(out)


def b0_payload(values: list[int], unit: int, partial_raster: int | None = None,
               indices: tuple[int, int] | None = None) -> bytes:
    """Payload of a B0h telegram without the status byte: ``B0 count values [scan# telegram#]``."""
    c = count_word(len(values), unit, partial_raster)
    body = bytes((0xB0, c & 0xFF, c >> 8)) + words(values)
    if indices is not None:
        body += bytes((indices[0] & 0xFF, indices[1] & 0xFF))
    return body
