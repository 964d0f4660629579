"""A deterministic timer queue for sans-IO firmware."""
from __future__ import annotations

import heapq
import itertools
from typing import Callable


class TimerQueue:
    """Callbacks scheduled at absolute times; ``run_due(now)`` fires them in time order (ties in
    scheduling order). A callback receives the time it was due, not ``now``, so behaviour does
    not depend on how late the caller polls."""

    def __init__(self) -> None:
        self._heap: list[tuple[float, int, str, Callable[[float], None]]] = []
        self._seq = itertools.count()

    def schedule(self, t: float, action: Callable[[float], None], name: str = "") -> None:
        """Run ``action(t)`` at time ``t``."""
        heapq.heappush(self._heap, (t, next(self._seq), name, action))

    def cancel(self, name: str) -> None:
        """Drop every pending timer with this name."""
        self._heap = [e for e in self._heap if e[2] != name]
        heapq.heapify(self._heap)

    def pending(self, name: str) -> bool:
        """True if a timer with this name is scheduled."""
        return any(e[2] == name for e in self._heap)

    def clear(self) -> None:
        """Drop all timers."""
        self._heap.clear()

    def next_time(self) -> float | None:
        """When the earliest timer is due."""
        return self._heap[0][0] if self._heap else None

    def run_due(self, now: float) -> None:
        """Fire every timer due at or before ``now`` (including ones scheduled while firing)."""
        while self._heap and self._heap[0][0] <= now + 1e-12:
            t, _, _, action = heapq.heappop(self._heap)
            action(t)
