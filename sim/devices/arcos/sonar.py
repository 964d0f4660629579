"""P3AT sonar firing schedule: each enabled array fires one disc every sonar cycle (40 ms by
default, CONFIGpac SonarCycle) in ring order; the readings since the last SIP go into the next
SIP. Array numbering (an uncertain point, see sim/README.md): array 1 is the front ring (discs
0-7), array 2 the rear ring (discs 8-15); SONAR arguments use bit 0 = on/off and bits 1-3 = the
array number, 0 meaning all arrays.
"""
from __future__ import annotations

import math

from sim.sensors import SonarRangeSource

FRONT_RING = tuple(range(0, 8))
REAR_RING = tuple(range(8, 16))
ARRAYS = {1: FRONT_RING, 2: REAR_RING}
ALL_ARRAYS_MASK = 0b1111          # SIP FLAGS bits 1-4


class SonarScheduler:
    """Fires discs at the sonar cycle and collects readings (mm) for the SIP."""

    def __init__(self, source: SonarRangeSource, cycle: float = 0.040, max_range_mm: int = 5000) -> None:
        self.source = source
        self.cycle = cycle
        self.max_range_mm = max_range_mm
        self.enabled_arrays = ALL_ARRAYS_MASK      # bit (a-1) for array a
        self._next_in_ring = {a: 0 for a in ARRAYS}
        self._pending: dict[int, int] = {}
        self.readings_taken = 0

    def command(self, arg: int) -> None:
        """SONAR command argument: bit 0 on/off, bits 1-3 array number (0 = all)."""
        on = bool(arg & 1)
        array = (arg >> 1) & 0x7
        mask = ALL_ARRAYS_MASK if array == 0 else (1 << (array - 1)) & ALL_ARRAYS_MASK
        self.enabled_arrays = (self.enabled_arrays | mask) if on else (self.enabled_arrays & ~mask)
        if not self.enabled_arrays:
            self._pending.clear()

    def fire(self, t: float) -> None:
        """One sonar cycle at time ``t``: the next disc of every enabled array pings."""
        for a, ring in ARRAYS.items():
            if not self.enabled_arrays & (1 << (a - 1)):
                continue
            disc = ring[self._next_in_ring[a]]
            self._next_in_ring[a] = (self._next_in_ring[a] + 1) % len(ring)
            r = self.source.measure(disc, t)
            mm = self.max_range_mm if r == math.inf else min(self.max_range_mm, int(round(r * 1000.0)))
            self._pending[disc] = mm
            self.readings_taken += 1

    def take_readings(self) -> list[tuple[int, int]]:
        """(disc, range mm) readings since the last call, newest per disc."""
        out = sorted(self._pending.items())
        self._pending.clear()
        return out
