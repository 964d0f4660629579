"""Command-line errors: clear messages and exit codes, without starting the loop."""
from __future__ import annotations

import pytest

from sim.cli import main
from sim.endpoints.spec import EndpointSpecError, parse_endpoint


def test_bad_world_file_names_file_and_line(tmp_path, capsys):
    w = tmp_path / "bad.world"
    w.write_text("robot 0 0 0\ncylinder 1 1\n")
    assert main(["--world", str(w), "--p3at", "tcp://127.0.0.1:0"]) == 2
    assert f"{w}:2: expected 3 numbers" in capsys.readouterr().err


def test_no_device_is_an_error(tmp_path, capsys):
    w = tmp_path / "ok.world"
    w.write_text("robot 0 0 0\n")
    assert main(["--world", str(w)]) == 2
    assert "nothing to emulate" in capsys.readouterr().err


def test_unusable_endpoint_is_reported(tmp_path, capsys):
    w = tmp_path / "ok.world"
    w.write_text("robot 0 0 0\n")
    assert main(["--world", str(w), "--lms200", "tcp://127.0.0.1"]) == 1
    assert "give a port" in capsys.readouterr().err
    assert main(["--world", str(w), "--lms200", f"pty:{tmp_path}/missing/dir/tty"]) == 1
    assert "does not exist" in capsys.readouterr().err


@pytest.mark.parametrize("text, kind, host, port, path", [
    ("tcp://127.0.0.1:8101", "tcp", "127.0.0.1", 8101, ""),
    ("tcp://localhost", "tcp", "localhost", 8101, ""),
    ("tcp://[::1]:0", "tcp", "::1", 0, ""),
    ("pty:/tmp/ttyLMS", "pty", "", 0, "/tmp/ttyLMS"),
    ("/dev/ttyUSB0", "serial", "", 0, "/dev/ttyUSB0"),
    ("serial:/dev/ttyS1", "serial", "", 0, "/dev/ttyS1"),
])
def test_endpoint_forms(text, kind, host, port, path):
    s = parse_endpoint(text, default_port=8101)
    assert (s.kind, s.host, s.port, s.path) == (kind, host, port, path)


@pytest.mark.parametrize("text", ["tcp://:80", "tcp://h:x", "tcp://h:70000", "pty:", "udp://x:1", ""])
def test_bad_endpoints(text):
    with pytest.raises(EndpointSpecError):
        parse_endpoint(text, default_port=8101)
