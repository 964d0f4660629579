"""Robot packets: the SIP, CONFIGpac, ENCODERpac, IOpac and SYNC2 encoders reproduce the vectors."""
from __future__ import annotations

import pytest

from sim.devices.arcos.packets import (ConfigFields, SipFields, config_packet, encoder_packet, io_packet,
                                       sip_packet, sync2_reply, sync_reply)
from sim.tests.vectors import load_vectors


@pytest.fixture(scope="module")
def v():
    return {k: p for k, (p, _) in load_vectors("arcos-packets.txt").items()}


def test_sync_replies(v):
    assert sync_reply(0) == v["robot_sync0_echo"] and sync_reply(1) == v["robot_sync1_echo"]
    assert sync2_reply("P3AT", "Pioneer", "p3at") == v["robot_sync2_p3at"]
    assert sync2_reply("AMRISim", "Pioneer", "p3at") == v["robot_sync2_amrisim_p3at"]
    with pytest.raises(ValueError):
        sync2_reply("a-name-that-is-far-too-long", "Pioneer", "p3at")


def test_sip_encoder_reproduces_the_three_sip_vectors(v):
    stopped = SipFields(x=1000, y=0x7FF0, th=1024, left_vel=100, right_vel=120, flags=0x1F,
                        sonar=[(0, 1500), (8, 5000)], rot_vel=15)
    assert sip_packet(stopped) == v["robot_sip_stopped_2_sonar"]
    minimal = SipFields(battery=130, flags=0x01)
    assert sip_packet(minimal, optional_fields=False) == v["robot_sip_minimal_no_optional"]
    moving = SipFields(x=500, y=20, th=-100, left_vel=200, right_vel=210, flags=0x01, rot_vel=-30, moving=True)
    assert sip_packet(moving) == v["robot_sip_moving"]


def test_config_encoder_reproduces_the_example(v):
    assert config_packet(ConfigFields()) == v["robot_configpac_example"]


def test_encoder_and_io_packets(v):
    assert encoder_packet(100000, -5) == v["robot_encoderpac"]
    assert io_packet([0xFF, 0, 0, 0], [0xFF], [0] * 5) == v["robot_iopac_5_analogs"]
