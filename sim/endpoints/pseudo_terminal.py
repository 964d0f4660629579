"""A pseudo-terminal endpoint: the host opens the symlink (``pty:PATH``) like a serial port.

The emulator keeps only the master side open, so it can tell whether a host has the slave open:
the master reports a hang-up (POLLHUP) while nobody does. Output while no host is attached is
dropped, as a real UART's would be. A pty has no baud rate; the firmware paces the output, and
the host's configured speed (visible from the master) can be checked against the device's.
"""
from __future__ import annotations

import errno
import os
import select
import termios
import tty

from sim.devices.uart import TxChunk
from sim.endpoints.base import Connected, Disconnected, Endpoint, EndpointEvent, Received

_SPEEDS = {getattr(termios, f"B{n}"): n for n in
           (50, 75, 110, 134, 150, 200, 300, 600, 1200, 1800, 2400, 4800, 9600, 19200, 38400, 57600, 115200,
            230400, 460800, 500000, 576000, 921600, 1000000, 1152000, 1500000, 2000000)
           if hasattr(termios, f"B{n}")}


class PtyEndpoint(Endpoint):
    """Creates a pty and a symlink to its slave at ``path``."""

    kind = "pty"
    power_cycles_with_connection = False

    def __init__(self, device: str, path: str) -> None:
        super().__init__(device)
        self.path = os.path.abspath(path)
        self._master: int | None = None
        self.slave_name = ""
        self._poller = select.poll()

    @property
    def uri(self) -> str:
        """``pty:PATH`` (the symlink)."""
        return f"pty:{self.path}"

    def open(self) -> list[EndpointEvent]:
        """Create the pty (raw mode) and the symlink."""
        parent = os.path.dirname(self.path)
        if not os.path.isdir(parent):
            raise OSError(errno.ENOENT, f"{self.device}: directory for pty symlink does not exist: {parent}")
        if os.path.lexists(self.path):
            if not os.path.islink(self.path):
                raise OSError(errno.EEXIST, f"{self.device}: {self.path} exists and is not a symlink; not replacing it")
            self.log.warning("replacing stale symlink %s -> %s", self.path, os.readlink(self.path))
            os.unlink(self.path)
        master, slave = os.openpty()
        tty.setraw(slave)
        attrs = termios.tcgetattr(slave)
        attrs[4] = attrs[5] = termios.B9600      # a fresh serial port's usual speed
        termios.tcsetattr(slave, termios.TCSANOW, attrs)
        self.slave_name = os.ttyname(slave)
        os.close(slave)                          # only the host holds the slave open
        os.set_blocking(master, False)
        self._master = master
        self._poller.register(master, select.POLLIN | select.POLLHUP)
        os.symlink(self.slave_name, self.path)
        self.log.info("pty %s -> %s", self.path, self.slave_name)
        return []

    def close(self) -> None:
        """Close the master and remove the symlink if it is still ours."""
        if self._master is not None:
            try:
                self._poller.unregister(self._master)
            except KeyError:
                pass
            os.close(self._master)
            self._master = None
        try:
            if os.path.islink(self.path) and os.readlink(self.path) == self.slave_name:
                os.unlink(self.path)
        except OSError as e:
            self.log.warning("could not remove %s: %s", self.path, e)
        self.connected = False

    def read_fds(self) -> list[int]:
        """The master while a host is attached (a hung-up master is always readable)."""
        return [self._master] if self._master is not None and self.connected else []

    def poll(self) -> list[EndpointEvent]:
        """Detect a host opening or closing the slave. When the host has closed it, what it wrote
        last is still readable from the master (a robot's STOP and CLOSE, say): that is read and
        reported before the hang-up, as a real line would have delivered it."""
        if self._master is None:
            return []
        hup = any(ev & select.POLLHUP for _, ev in self._poller.poll(0))
        if hup and self.connected:
            events: list[EndpointEvent] = [Received(d) for d in self._drain()]
            self.connected = False
            self.log.info("host closed %s", self.path)
            return events + [Disconnected("host closed the pty")]
        if not hup and not self.connected:
            self.connected = True
            self.log.info("host opened %s", self.path)
            return [Connected(self.slave_name)]
        return []

    def _drain(self) -> list[bytes]:
        """Everything readable from the master now (after a hang-up: what the host wrote before it)."""
        chunks = []
        while True:
            try:
                data = os.read(self._master, 65536)
            except (BlockingIOError, InterruptedError):
                break
            except OSError as e:
                if e.errno == errno.EIO:         # nothing more: the host is gone
                    break
                raise
            if not data:
                break
            chunks.append(data)
        return chunks

    def on_readable(self, fd: int) -> list[EndpointEvent]:
        """Read host bytes."""
        try:
            data = os.read(fd, 65536)
        except (BlockingIOError, InterruptedError):
            return []
        except OSError as e:
            if e.errno == errno.EIO:             # the host closed the slave
                return self.poll()
            raise
        return [Received(data)] if data else []

    def write(self, chunks: list[TxChunk]) -> None:
        """Write to the host; drop (and count) while nobody has the pty open or it is full."""
        data = b"".join(c.data for c in chunks)
        if not data:
            return
        if self._master is None or not self.connected:
            self.bytes_dropped += len(data)
            return
        try:
            n = os.write(self._master, data)
        except (BlockingIOError, InterruptedError):
            n = 0
        except OSError as e:
            if e.errno != errno.EIO:
                raise
            n = 0
        if n < len(data):
            self.bytes_dropped += len(data) - n
            self.log.debug("host is not reading: dropped %d bytes", len(data) - n)

    def host_baud(self) -> int | None:
        """The output speed the host set on the slave (None if not a standard rate)."""
        if self._master is None:
            return None
        try:
            attrs = termios.tcgetattr(self._master)
        except termios.error:
            return None
        return _SPEEDS.get(attrs[5])
