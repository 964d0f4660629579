"""``replay``: an MCAP recording to LMS200 telegrams on a serial port, a pty or TCP.

Two sources:

- ``scans`` (the recording's laser scans): the emulator's LMS200 firmware runs behind the endpoint,
  so a driver talks to it exactly as to a real unit (power-on message, mode and baud changes,
  continuous output), and every scan it measures is a recorded one. At ``--speed S`` > 0 the scan
  measured at time t is the newest recorded scan due by then (S = 1: the recorded pace); at 0 each
  recorded scan is measured for one link period (the time one full telegram takes at the current
  baud, rounded up to whole scans), so each is sent about once, as fast as the link allows.
- ``raw`` (the ``lms200/raw`` channel, device bytes as recorded): the bytes are sent as they are,
  host input is ignored, at the recorded pace (``--speed``) or, at 0, back to back at ``--baud``.

The recording starts when the host asks for continuous output (``20 24``). ``auto`` takes raw bytes
when the file has them, else scans. Like the emulator, the command prints
``ENDPOINT lms200 URI`` and ``READY`` on standard output; it ends at the end of the recording (or
runs forever with ``--loop``), on SIGINT or SIGTERM.
"""

from __future__ import annotations

import argparse
import logging
import math
import select
import signal
import sys
import time
from pathlib import Path

from mcap.reader import make_reader

from sim.devices.base import DeviceFirmware
from sim.devices.lms200.firmware import Lms200Firmware, Lms200Settings
from sim.devices.uart import wire_time
from sim.endpoints.base import Connected
from sim.endpoints.pseudo_terminal import PtyEndpoint
from sim.endpoints.serial_port import SerialPortEndpoint
from sim.endpoints.spec import EndpointSpecError, parse_endpoint
from sim.endpoints.tcp import TcpServerEndpoint
from sim.runtime import DeviceBinding

from . import recording
from .lms200_link import RecordedLaser

log = logging.getLogger("tools.replay")


def add_arguments(p: argparse.ArgumentParser):
    p.add_argument("file", type=Path, help="the MCAP recording")
    p.add_argument("endpoint", help="tcp://HOST:PORT (port 0: any), pty:PATH or a serial device")
    p.add_argument("--source", choices=("auto", "scans", "raw"), default="auto")
    p.add_argument("--speed", type=float, default=1.0, help="1 = recorded pace, 0 = as fast as the link allows")
    p.add_argument("--loop", action="store_true", help="start again at the end (scans only)")
    p.add_argument("--topic", default=None, help="scan topic (default: the file's laser-scan topic)")
    p.add_argument("--raw-topic", default="lms200/raw")
    p.add_argument("--baud", type=int, default=38400, help="raw source: line rate at --speed 0 and for serial ports")
    p.add_argument("--boot-delay", type=float, default=0.5, help="scans source: power-on to 90h message, s")
    p.add_argument("--log-level", default="WARNING")


class RawPlayback(DeviceFirmware):
    """Sends recorded device bytes at their recorded times (or back to back), ignoring the host."""

    device_name = "lms200"

    def __init__(self, chunks: list[tuple[int, bytes]], speed: float, baud: int) -> None:
        super().__init__(baud)
        self.chunks = chunks
        self.speed = speed
        self.sent = 0
        self.end_time = math.inf

    def power_on(self, now: float) -> None:
        self.sent = 0
        t0 = self.chunks[0][0]
        last = now
        for log_time, data in self.chunks:
            at = now + (log_time - t0) / 1e9 / self.speed if self.speed > 0 else now
            self.timers.schedule(at, lambda t, d=data: self._send(d, t))
            last = max(last, at)
        total = sum(len(d) for _, d in self.chunks)
        self.end_time = last + wire_time(total if self.speed == 0 else len(self.chunks[-1][1]), self.tx.baud)

    def _send(self, data: bytes, t: float) -> None:
        self.tx.send(data, t)
        self.sent += 1

    def _on_bytes(self, data: bytes, now: float) -> None:
        pass  # a recording does not answer


def load_raw(path: Path, topic: str) -> list[tuple[int, bytes]]:
    with open(path, "rb") as f:
        return [(m.log_time, m.data) for _, _, m in make_reader(f).iter_messages(topics=[topic])]


def has_topic(path: Path, topic: str) -> bool:
    with open(path, "rb") as f:
        summary = make_reader(f).get_summary()
    return summary is not None and any(c.topic == topic for c in summary.channels.values())


def link_period(firmware: Lms200Firmware, readings: int) -> float:
    """Seconds between two sent scans: one telegram's wire time rounded up to whole scans."""
    telegram = 2 * readings + 10
    scan_time = 0.01332 * (2 if readings in (361, 201) else 4 if readings == 401 else 1)
    return math.ceil(wire_time(telegram, firmware.line_baud) / scan_time) * scan_time + scan_time


def make_endpoint(text: str, baud: int):
    spec = parse_endpoint(text)
    if spec.kind == "tcp":
        return TcpServerEndpoint("lms200", spec.host, spec.port)
    if spec.kind == "pty":
        return PtyEndpoint("lms200", spec.path)
    return SerialPortEndpoint("lms200", spec.path, baud)


def main(args: argparse.Namespace) -> int:
    logging.basicConfig(level=args.log_level, stream=sys.stderr, format="%(levelname)s %(name)s: %(message)s")
    if args.speed < 0:
        print("replay: --speed must be >= 0", file=sys.stderr)
        return 2
    try:
        source = args.source
        if source == "auto":
            source = "raw" if has_topic(args.file, args.raw_topic) else "scans"
        laser = None
        if source == "raw":
            chunks = load_raw(args.file, args.raw_topic)
            if not chunks:
                print(f"replay: {args.file} has no {args.raw_topic} messages", file=sys.stderr)
                return 1
            firmware: DeviceFirmware = RawPlayback(chunks, args.speed, args.baud)
        else:
            scans = list(recording.iter_scans(args.file, args.topic))
            if not scans:
                print(f"replay: {args.file} has no laser scans", file=sys.stderr)
                return 1
            laser = RecordedLaser(scans, time.monotonic(), args.speed, loop=args.loop)
            firmware = Lms200Firmware(laser, Lms200Settings(boot_delay=args.boot_delay))
        endpoint = make_endpoint(args.endpoint, firmware.line_baud)
        endpoint.open()
    except (OSError, ValueError, EndpointSpecError, RuntimeError) as e:
        print(f"replay: {e}", file=sys.stderr)
        return 1
    binding = DeviceBinding(firmware, endpoint, "off")
    stop = []
    signal.signal(signal.SIGINT, lambda *_: stop.append(1))
    signal.signal(signal.SIGTERM, lambda *_: stop.append(1))
    serial = parse_endpoint(args.endpoint).kind == "serial"
    hosts = 1 if serial else 0          # a serial line has no connect event: the replay starts at once
    finished_at = None

    def handle(events, now):
        nonlocal hosts
        if any(isinstance(e, Connected) for e in events):
            hosts += 1
        binding.handle(events, now)

    now = time.monotonic()
    firmware.power_on(now)
    if laser is not None:
        laser.restart(now)
    print(f"ENDPOINT lms200 {endpoint.uri}", flush=True)
    print("READY", flush=True)
    try:
        while not stop:
            now = time.monotonic()
            handle(endpoint.poll(), now)
            fds = endpoint.read_fds()
            deadline = binding.next_deadline()
            timeout = 0.05 if deadline is None else min(0.05, max(0.0005, deadline - now))
            readable = select.select(fds, [], [], timeout)[0] if fds else []
            if not fds:
                time.sleep(timeout)
            now = time.monotonic()
            for fd in readable:
                handle(endpoint.on_readable(fd), now)
            if laser is not None:
                if not firmware.streaming:
                    laser.restart(now)  # the recording starts when the host asks for continuous output
                if args.speed == 0:
                    laser.hold = link_period(firmware, len(laser.scans[0][1].ranges_mm))  # follows baud changes
            binding.pump(now)
            if hosts == 0:
                continue
            if isinstance(firmware, RawPlayback):
                if firmware.sent == len(firmware.chunks) and now > firmware.end_time + 0.2:
                    break
            elif laser.finished and firmware.streaming and not args.loop:
                finished_at = finished_at or now
                if now - finished_at > max(laser.hold, 0.5):  # the last scan has been measured and sent
                    break
    finally:
        endpoint.close()
    return 0
