"""The emulator's SCIP codec against the shared vectors: every checksummed line, every encoding and
every scan reply is rebuilt byte for byte from its decoded content."""
from __future__ import annotations

import pytest

from sim.devices.hokuyo.scip import (HostLineReader, data_blocks, encode, group_values, parameter_line,
                                     scan_message, split_tag, status_reply, tag_status, with_sum)
from sim.tests.scip_host import MessageSplitter, load_scip_vectors, sum_char


def one_message(raw: bytes):
    msgs = MessageSplitter().feed(raw)
    assert len(msgs) == 1
    return msgs[0]


def test_every_encoding_vector_round_trips():
    v = load_scip_vectors()
    names = [n for n in v if n.startswith("enc")]
    assert len(names) >= 11
    for n in names:
        width, number = int(n[3]), int(n.split("_")[1])
        assert encode(number, width) == v[n], n


def test_every_checksummed_line_is_rebuilt():
    v = load_scip_vectors()
    for n in (k for k in v if k.startswith("line_")):
        line = v[n][:-1]
        if b":" in line:
            name, _, rest = line[:-2].partition(b":")
            assert parameter_line(name.decode(), rest.decode()) == line, n
        else:
            assert with_sum(line[:-1]) == line, n


def test_error_status_replies_are_rebuilt():
    v = load_scip_vectors()
    for n, raw in v.items():
        if not (n.startswith("sensor_") or n.startswith("real_")):
            continue
        m = one_message(raw)
        if len(m.lines) == 2 and len(m.lines[1]) == 3:
            assert status_reply(m.echo, m.status.decode()) == raw, n


SCANS = {  # scan replies in the vector file: command width
    "sensor_gd_small": 3, "sensor_gs_small": 2, "sensor_gd_cluster3": 3, "sensor_gd_straddle": 3,
    "sensor_gd_three_full_blocks": 3, "sensor_gs_one_full_block": 2, "sensor_md_scan_1_of_2": 3,
    "sensor_md_scan_2_of_2": 3, "sensor_ms_tag_scan": 2, "real_urg04lx_gd_full": 3,
}


@pytest.mark.parametrize("name", sorted(SCANS))
def test_scan_replies_are_rebuilt_from_their_values(name):
    raw = load_scip_vectors()[name]
    m = one_message(raw)
    stamp, values = m.scan(SCANS[name])
    assert scan_message(m.echo, m.status.decode(), stamp, values, SCANS[name]) == raw


def test_grouping_keeps_the_nearest_valid_value():
    v = load_scip_vectors()
    _, nine = one_message(v["sensor_gd_small"]).scan(3)
    _, three = one_message(v["sensor_gd_cluster3"]).scan(3)
    assert group_values(nine, 3, min_valid=20) == three == [1000, 1010, 20]


def test_grouping_wiki_example_and_uneven_groups():
    # scip2-protocol.md §9 (WIKI): 30 31 32 33 32 31 grouped by 2 and 3
    assert group_values([30, 31, 32, 33, 32, 31], 2, 20) == [30, 32, 31]
    assert group_values([30, 31, 32, 33, 32, 31], 3, 20) == [30, 31]
    assert group_values([30, 31, 32, 33, 34], 2, 20) == [30, 32, 34]
    assert group_values([30, 31, 32, 33, 34], 2, 20, uneven="floor") == [30, 32]
    assert group_values([7, 0, 1000], 2, 20) == [7, 1000]          # all-error group: its first value


def test_data_blocks_are_64_characters_except_the_last():
    blocks = data_blocks(b"0" * 130)
    assert [len(b) for b in blocks] == [65, 65, 3]
    assert all(b[-1] == sum_char(b[:-1]) for b in blocks)


def test_tags_are_checked_as_the_sensor_does():
    assert split_tag(b"VV;id42") == (b"VV", b"id42")
    assert split_tag(b"VV") == (b"VV", None)
    assert tag_status(b"abcdefghijklmnopq") == "0G"
    assert tag_status(b"a#b") == "0H"
    assert tag_status(b"A z.9_+@") is None


def test_line_reader_takes_lf_cr_and_crlf_even_split_across_reads():
    r = HostLineReader()
    assert r.feed(b"QT\r") == [b"QT"]
    assert r.feed(b"\nVV\n") == [b"VV"]          # the LF of the CR LF pair is not a second line
    assert r.feed(b"PP\rII\r\n") == [b"PP", b"II"]
    assert r.feed(b"\n") == [b""]                # a bare LF is an empty line
