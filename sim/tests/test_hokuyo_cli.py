"""The --hokuyo command-line options: bad values are command-line errors (exit 2)."""
from __future__ import annotations

import pytest

from sim.cli import main


@pytest.fixture
def world(tmp_path):
    w = tmp_path / "ok.world"
    w.write_text("robot 0 0 0\n")
    return str(w)


@pytest.mark.parametrize("extra, message", [
    (["--hokuyo-fault", "corrupt-every=x"], "needs a positive whole number"),
    (["--hokuyo-fault", "explode"], "unknown --hokuyo-fault 'explode'"),
    (["--hokuyo-fault", "stream-at-start=1"], "takes no value"),
    (["--hokuyo-mount", "0.1,0"], "--hokuyo-mount needs X,Y,HEADING_DEG"),
    (["--hokuyo-model", "utm-30lx", "--hokuyo-protocol", "1.1"], "has no SCIP 1.1"),
])
def test_bad_hokuyo_options_are_command_line_errors(world, capsys, extra, message):
    assert main(["--world", world, "--hokuyo", "tcp://127.0.0.1:0", *extra]) == 2
    assert message in capsys.readouterr().err


def test_hokuyo_endpoint_needs_a_tcp_port(world, capsys):
    assert main(["--world", world, "--hokuyo", "tcp://127.0.0.1"]) == 1
    assert "give a port" in capsys.readouterr().err
