"""A fake-clock harness around the LMS200 firmware, with a host-side resynchronising parser
(lms200-protocol.md §20.2) to read what the device sent."""
from __future__ import annotations

from dataclasses import dataclass, field

from sim.devices.lms200.firmware import Lms200Firmware, Lms200Settings
from sim.devices.lms200.telegram import crc16
from sim.devices.uart import TxChunk
from sim.tests.fakes import FixedLaser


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
        self._buf = bytearray()
        self._buf_bauds: list[int] = []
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
            self._buf += c.data
            self._buf_bauds += [c.baud] * len(c.data)
        self._parse()

    def _parse(self) -> None:
        buf = self._buf
        while buf:
            b = buf[0]
            if b != 0x02:
                if b in (0x06, 0x15):
                    self.host.append(Received("ACK" if b == 0x06 else "NAK", self.t, baud=self._buf_bauds[0]))
                else:
                    self.host.append(Received("JUNK", self.t, bytes((b,))))
                self._drop(1)
                continue
            if len(buf) < 4:
                return
            n = buf[2] | buf[3] << 8
            if not buf[1] & 0x80 or not 1 <= n <= 812:
                self.host.append(Received("JUNK", self.t, bytes((b,))))
                self._drop(1)
                continue
            if len(buf) < n + 6:
                return
            frame = bytes(buf[:n + 6])
            if crc16(frame[:n + 4]) == frame[n + 4] | frame[n + 5] << 8:
                self.host.append(Received("FRAME", self.t, frame, self._buf_bauds[0]))
                self._drop(n + 6)
            else:
                self.host.append(Received("CRC_ERROR", self.t, bytes((b,))))
                self._drop(1)

    def _drop(self, n: int) -> None:
        del self._buf[:n]
        del self._buf_bauds[:n]
