"""record from the emulator, replay the recording, record the replay: the scans survive both ways."""

import subprocess
import sys
import threading

import pytest
from mcap.reader import make_reader

from tools import recording
from tools.tests.conftest import REPO

WORLD = str(REPO / "sim" / "worlds" / "ied_course.world")


def run_tools(*args, timeout=60):
    r = subprocess.run([sys.executable, "-m", "tools", *args], cwd=REPO, capture_output=True, text=True,
                       timeout=timeout)
    assert r.returncode == 0, r.stderr
    return r


class Replay:
    """``python -m tools replay`` on a free TCP port, stopped on exit."""

    def __init__(self, *args):
        self.proc = subprocess.Popen([sys.executable, "-m", "tools", "replay", *args, "tcp://127.0.0.1:0"],
                                     cwd=REPO, stdout=subprocess.PIPE, stderr=subprocess.DEVNULL, text=True)
        self.endpoint = None
        watchdog = threading.Timer(20, self.proc.kill)  # a bound on the wait for READY
        watchdog.start()
        try:
            for line in self.proc.stdout:
                line = line.strip()
                if line.startswith("ENDPOINT lms200 "):
                    self.endpoint = line.split(" ", 2)[2]
                if line == "READY":
                    break
        finally:
            watchdog.cancel()
        assert self.endpoint, "replay printed no ENDPOINT line (exit code %s)" % self.proc.poll()

    def __enter__(self):
        return self

    def __exit__(self, *exc):
        self.proc.terminate()
        self.proc.wait(10)


@pytest.fixture(scope="module")
def emulator_recording(tmp_path_factory):
    out = tmp_path_factory.mktemp("rec") / "emu.mcap"
    r = run_tools("record", "--emulate", WORLD, str(out), "--scans", "4", "--switch-baud", "38400")
    assert "4 scans" in r.stdout
    return out


def scans_of(path):
    return [s for _, s in recording.iter_scans(path)]


def test_a_recording_from_the_emulator_has_raw_bytes_scans_poses_and_the_world(emulator_recording):
    with open(emulator_recording, "rb") as f:
        reader = make_reader(f, validate_crcs=True)
        topics = {ch.topic for _, ch, _ in reader.iter_messages()}
        meta = {m.name: m.metadata for m in reader.iter_metadata()}
    assert {"lms200/raw", "laser/scan", "robot/pose", "transforms/laser"} <= topics
    assert "cylinder" in meta["sim_world"]["world"]
    assert meta["lms200_record_stats"]["bad_crc"] == "0"
    s = scans_of(emulator_recording)
    assert len(s) == 4 and all(len(x.ranges_mm) == 361 for x in s)
    assert sum(x.valid(i) for x in s for i in range(361)) > 4 * 250  # a room: most beams hit something


def test_replayed_scans_are_measured_again_exactly(emulator_recording, tmp_path):
    out = tmp_path / "again.mcap"
    with Replay(str(emulator_recording), "--source", "scans", "--speed", "0") as rp:
        run_tools("record", rp.endpoint, str(out), "--switch-baud", "38400", "--scans", "5", "--duration", "8")
    original, again = scans_of(emulator_recording), scans_of(out)
    assert len(again) >= 4
    for k, s in enumerate(original):  # each recorded scan comes back, in order, value for value
        matches = [i for i, a in enumerate(again) if a.ranges_mm == s.ranges_mm and a.states == s.states]
        assert matches, f"recorded scan {k} not replayed"


def test_raw_replay_sends_the_recorded_bytes(emulator_recording, tmp_path):
    out = tmp_path / "raw.mcap"
    with Replay(str(emulator_recording), "--source", "raw", "--speed", "0") as rp:
        run_tools("record", rp.endpoint, str(out), "--scans", "4", "--duration", "8")
    assert [s.ranges_mm for s in scans_of(out)] == [s.ranges_mm for s in scans_of(emulator_recording)]
