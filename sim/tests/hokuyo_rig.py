"""A fake-clock harness around the Hokuyo firmware: send host lines, run time forward, and read
what the device sent, as raw bytes with their wire times and as host-split messages."""
from __future__ import annotations

from sim.devices.hokuyo.firmware import HokuyoFirmware, HokuyoSettings
from sim.tests.fakes import FixedLaser
from sim.tests.scip_host import Message, MessageSplitter


class HokuyoRig:
    """Runs the firmware from power-on at ``t0`` on a fake clock."""

    def __init__(self, settings: HokuyoSettings | None = None, source: FixedLaser | None = None,
                 t0: float = 0.0) -> None:
        self.source = source or FixedLaser(1.0)
        self.fw = HokuyoFirmware(self.source, settings or HokuyoSettings(protocol="2.0"))
        self.t = t0
        self.fw.power_on(t0)
        self.raw: list[tuple[float, bytes]] = []
        self.messages: list[Message] = []
        self._splitter = MessageSplitter()

    def send(self, line: bytes | str, terminator: bytes = b"\n") -> None:
        data = line.encode("ascii") if isinstance(line, str) else line
        self.fw.receive(data + terminator, self.t)

    def run_until(self, t_end: float) -> None:
        """Advance, collecting output at each byte's completion time."""
        while True:
            d = self.fw.next_deadline()
            if d is None or d > t_end:
                break
            self.t = max(self.t, d)
            self._collect()
        self.t = max(self.t, t_end)
        self._collect()

    def run_for(self, dt: float) -> None:
        self.run_until(self.t + dt)

    def ask(self, line: bytes | str, wait: float = 0.05) -> list[Message]:
        """Send a line, run ``wait`` seconds, return the messages that arrived meanwhile."""
        self.take()
        self.send(line)
        self.run_for(wait)
        return self.take()

    def raw_reply(self, line: bytes | str, wait: float = 0.05, terminator: bytes = b"\n") -> bytes:
        """The exact bytes the device sent in answer to one request."""
        self.take()
        mark = len(self.raw)
        self.send(line, terminator)
        self.run_for(wait)
        self.take()
        return b"".join(d for _, d in self.raw[mark:])

    def take(self) -> list[Message]:
        out, self.messages = self.messages, []
        return out

    def _collect(self) -> None:
        for c in self.fw.take_output(self.t):
            if c.data:
                self.raw.append((self.t, c.data))
                self.messages += self._splitter.feed(c.data, self.t)
