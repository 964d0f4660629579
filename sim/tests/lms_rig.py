"""A fake-clock harness around the LMS200 firmware, with a host-side resynchronising parser
(lms200-protocol.md §20.2) to read what the device sent."""
from __future__ import annotations

from dataclasses import dataclass, field

from sim.devices.lms200.firmware import Lms200Firmware, Lms200Settings
from sim.devices.uart import TxChunk
from sim.tests.fakes import FixedLaser
from sim.tests.host_parsers import LmsHostParser


@dataclass
class Received:
    """One item the host parsed: 'ACK', 'NAK' or a frame, with the time its last byte arrived."""

    kind: str
    time: float
    frame: bytes = b""
    baud: int = 0

    @property
    def code(self) -> int:
        return self.frame[4] if self.kind == "FRAME" else -1


@dataclass
class LmsRig:
    """Runs the firmware on a fake clock; ``host`` holds everything parsed so far."""

    source: FixedLaser = field(default_factory=lambda: FixedLaser(1.0))
    settings: Lms200Settings = field(default_factory=lambda: Lms200Settings(boot_delay=0.0))
    t: float = 0.0

    def __post_init__(self) -> None:
        self.fw = Lms200Firmware(self.source, self.settings)
        self.fw.power_on(0.0)
        self.raw: list[tuple[float, TxChunk]] = []
        self.host: list[Received] = []
        self._parser = LmsHostParser()
        self._bauds: list[int] = []            # baud of each byte the parser holds
        self.run_until(self.settings.boot_delay + 0.05)
        self.host.clear()

    def send(self, frame: bytes, at: float | None = None) -> None:
        if at is not None:
            self.run_until(at)
        self.fw.receive(frame, self.t)

    def run_until(self, t_end: float) -> None:
        """Advance the fake clock, collecting output exactly at each byte's completion time."""
        while True:
            d = self.fw.next_deadline()
            if d is None or d > t_end:
                break
            self.t = max(self.t, d)
            self._collect(self.fw.take_output(self.t))
        self.t = max(self.t, t_end)
        self._collect(self.fw.take_output(self.t))

    def run_for(self, dt: float) -> None:
        self.run_until(self.t + dt)

    def frames(self, code: int | None = None) -> list[Received]:
        return [r for r in self.host if r.kind == "FRAME" and (code is None or r.code == code)]

    def take(self) -> list[Received]:
        out, self.host = self.host, []
        return out

    def _collect(self, chunks: list[TxChunk]) -> None:
        for c in chunks:
            self.raw.append((self.t, c))
            for i in range(0, len(c.data)):
                self._bauds.append(c.baud)
            for kind, data in self._parser.feed(c.data):
                baud = self._bauds[0]
                del self._bauds[:len(data)]
                self.host.append(Received(kind, self.t, data if kind == "FRAME" else b"", baud))
