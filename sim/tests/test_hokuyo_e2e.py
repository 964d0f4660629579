"""End-to-end: the emulated URG-04LX over a pty, read with pyserial in real time: the SCIP 1.1
switch, identification, a stream at 10 Hz with valid checksums, and ranges that match the room."""
from __future__ import annotations

import statistics
import time
from pathlib import Path

import serial

from sim.tests.emulator_process import EmulatorProcess
from sim.tests.scip_host import MessageSplitter

WORLD = str(Path(__file__).resolve().parents[1] / "worlds" / "empty_room.world")


class ScipSerialClient:
    """Sends a line, collects messages until one with the wanted echo arrives."""

    def __init__(self, port: serial.Serial) -> None:
        self.port = port
        self.splitter = MessageSplitter()
        self.seen = []

    def read_for(self, seconds: float):
        end = time.monotonic() + seconds
        out = []
        while time.monotonic() < end:
            data = self.port.read(self.port.in_waiting or 1)
            if data:
                out += self.splitter.feed(data, time.monotonic())
        return out

    def request(self, line: str, timeout: float = 2.0):
        self.port.write(line.encode() + b"\n")
        end = time.monotonic() + timeout
        while time.monotonic() < end:
            for m in self.read_for(0.05):
                if m.echo == line.encode():
                    return m
        raise AssertionError(f"no reply to {line}")


def test_urg04lx_over_a_pty_switches_protocol_and_streams_the_room(tmp_path):
    link = tmp_path / "ttyURG"
    with EmulatorProcess("--world", WORLD, "--hokuyo", f"pty:{link}", "--seed", "2", "--hokuyo-noise-mm", "0",
                         "--pty-baud-check", "strict") as emu:
        assert emu.endpoints["hokuyo"] == f"pty:{link}"
        port = serial.Serial(str(link), 19200, timeout=0.05)   # any nominal rate: USB ignores it
        host = ScipSerialClient(port)
        assert host.request("QT").status == b"E"              # powers up in SCIP 1.1
        assert host.request("SCIP2.0").status == b"0"
        assert host.request("QT").status == b"00"
        pp = host.request("PP").parameters()
        assert (pp["ARES"], pp["AMIN"], pp["AMAX"], pp["AFRT"]) == ("1024", "44", "725", "384")
        assert host.request("MD0044072501000").status == b"00"
        msgs = [m for m in host.read_for(2.2) if m.status == b"99"]
        host.request("QT")
        port.close()
    assert len(msgs) >= 18
    scans = [m.scan(3) for m in msgs]
    assert all(len(v) == 682 for _, v in scans)
    periods = [b[0] - a[0] for a, b in zip(scans, scans[1:])]
    assert statistics.median(periods) == 100
    # robot at (3, 2.5) facing +x, laser 0.16 m ahead: the east wall at x = 6 is 2.84 m straight
    # ahead (step 384), the north and south walls 2.5 m to the left and right (steps 640 and 128)
    _, v = scans[-1]
    assert abs(v[384 - 44] - 2840) <= 2
    assert abs(v[640 - 44] - 2500) <= 2 and abs(v[128 - 44] - 2500) <= 2
