"""The pseudo-terminal endpoint against a real pty: what a host writes just before it closes the
slave (a driver's STOP, ENABLE 0 and CLOSE) still reaches the firmware, however late the link
thread looks (a loaded machine)."""
import os

from sim.endpoints.base import Connected, Disconnected, Received
from sim.endpoints.pseudo_terminal import PtyEndpoint


def test_what_the_host_wrote_before_closing_is_read_before_the_hang_up(tmp_path):
    ep = PtyEndpoint("p3at", str(tmp_path / "ttyP3AT"))
    ep.open()
    try:
        fd = os.open(ep.path, os.O_RDWR | os.O_NOCTTY)
        assert [type(e) for e in ep.poll()] == [Connected]
        os.write(fd, b"STOP|ENABLE 0|CLOSE")
        # the host closes the slave before the emulator has read anything
        os.close(fd)
        events = ep.poll()
        assert [type(e) for e in events] == [Received, Disconnected]
        assert events[0].data == b"STOP|ENABLE 0|CLOSE"
        assert ep.read_fds() == []
    finally:
        ep.close()


def test_a_hang_up_with_nothing_written_is_only_a_hang_up(tmp_path):
    ep = PtyEndpoint("p3at", str(tmp_path / "ttyP3AT"))
    ep.open()
    try:
        fd = os.open(ep.path, os.O_RDWR | os.O_NOCTTY)
        assert [type(e) for e in ep.poll()] == [Connected]
        os.close(fd)
        assert [type(e) for e in ep.poll()] == [Disconnected]
    finally:
        ep.close()
