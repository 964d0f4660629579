"""Test doubles: range sources with known answers."""
from __future__ import annotations

import math
from typing import Callable


class FixedLaser:
    """A laser range source returning ``fn(angle_deg, t)`` for every beam, and recording calls."""

    def __init__(self, fn: Callable[[float, float], float] | float = 1.0) -> None:
        self.fn = fn if callable(fn) else (lambda a, t, v=fn: v)
        self.calls: list[tuple[float, float, int, float]] = []

    def measure_raster(self, first_deg: float, step_deg: float, count: int, t: float) -> list[float]:
        self.calls.append((first_deg, step_deg, count, t))
        return [self.fn(first_deg + i * step_deg, t) for i in range(count)]


class FixedSonar:
    """A sonar source returning the same range for every disc (metres; inf = no echo)."""

    def __init__(self, r: float = math.inf) -> None:
        self.r = r
        self.fired: list[tuple[int, float]] = []

    def measure(self, disc: int, t: float) -> float:
        self.fired.append((disc, t))
        return self.r
