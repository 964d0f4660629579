"""ARCOS framing against every vector: checksums, argument decoding, robot-side receiver."""
from __future__ import annotations

from sim.devices.arcos.packet import (BadChecksum, Packet, PacketReceiver, Skipped, build_packet, checksum,
                                      int_arg, str_arg, two_byte_arg)
from sim.tests.vectors import load_vectors


def test_every_vector_has_a_valid_checksum_and_rebuilds_byte_for_byte():
    vectors = load_vectors("arcos-packets.txt")
    assert len(vectors) > 40
    for name, (pkt, _) in vectors.items():
        assert pkt[:2] == b"\xFA\xFB" and len(pkt) == pkt[2] + 3, name
        assert checksum(pkt[3:-2]) == (pkt[-2] << 8 | pkt[-1]), name
        assert build_packet(pkt[3], pkt[4:-2]) == pkt, name


def test_every_client_vector_is_received_as_one_packet():
    vectors = load_vectors("arcos-packets.txt")
    rx = PacketReceiver()
    for name, (pkt, _) in vectors.items():
        if name.startswith("client_"):
            assert rx.feed(pkt, 0.0) == [Packet(pkt[3], pkt[4:-2])], name


def test_argument_decoding_of_the_vectors():
    v = {k: p[4:-2] for k, (p, _) in load_vectors("arcos-packets.txt").items()}
    assert int_arg(v["client_vel_200"]) == 200
    assert int_arg(v["client_vel_minus_200"]) == -200
    assert int_arg(v["client_rvel_minus_10"]) == -10
    assert int_arg(v["client_seto_empty_int"]) is None           # 07 3B without value bytes
    assert int_arg(v["client_seto_bare"], default=0) == 0
    assert two_byte_arg(v["client_vel2_minus200_plus200_aria"]) == (-10, 10)
    assert two_byte_arg(v["client_vel2_minus200_plus200_player"]) == (-10, 10)
    assert two_byte_arg(v["client_vel2_plus200_plus200"]) == (10, 10)
    assert str_arg(v["client_tty2_test"]) == b"TEST"


def test_receiver_skips_the_aria_wake_up_string_and_resyncs_after_a_bad_checksum():
    good = bytes.fromhex("FA FB 06 0B 3B C8 00 D3 3B")
    bad = bytearray(good)
    bad[5] ^= 1
    rx = PacketReceiver()
    events = rx.feed(b"WMS2\r" + bytes(bad) + good, 0.0)
    assert events[0] == Skipped(5, "no FA FB header")
    assert BadChecksum(0x0B) in events
    assert events[-1] == Packet(0x0B, good[4:-2])
    assert rx.bad_checksums == 1


def test_receiver_rejects_impossible_counts_and_times_out_partial_packets():
    rx = PacketReceiver()
    assert not any(isinstance(e, Packet) for e in rx.feed(bytes.fromhex("FA FB 02 00"), 0.0))
    assert rx.feed(bytes.fromhex("FA FB 03 00"), 0.0) == []
    events = rx.feed(bytes.fromhex("FA FB 03 00 00 00"), 0.5)          # 500 ms later: old bytes dropped
    assert isinstance(events[0], Skipped) and events[-1] == Packet(0, b"")
