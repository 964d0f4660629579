"""The recording config/replay.conf ships with (config/recordings/ied-course.mcap) opens with the
independent Python readers: the `mcap` package reads its zstd chunks and summary, and
`mcap-protobuf-support` decodes its foxglove.LaserScan and FrameTransform messages."""

import math

import pytest
from mcap.reader import make_reader

from pathlib import Path

SHIPPED = Path(__file__).resolve().parents[2] / "config" / "recordings" / "ied-course.mcap"

pytest.importorskip("mcap_protobuf", reason="mcap-protobuf-support is not installed (pip install -r requirements.txt)")
from mcap_protobuf.decoder import DecoderFactory  # noqa: E402


def test_the_shipped_recording_is_small():
    assert SHIPPED.stat().st_size < 1_000_000


def test_the_shipped_recording_has_an_indexed_summary_of_zstd_chunks():
    with open(SHIPPED, "rb") as f:
        reader = make_reader(f)
        summary = reader.get_summary()
        assert summary is not None and summary.statistics is not None
        assert {c.compression for c in summary.chunk_indexes} == {"zstd"}
        topics = {c.topic: c for c in summary.channels.values()}
        assert summary.schemas[topics["laser/scan"].schema_id].name == "foxglove.LaserScan"
        assert topics["laser/scan"].message_encoding == "protobuf"
        assert {"robot/pose", "transforms/laser", "objects/vectors", "lms200/raw"} <= topics.keys()
        metadata = {m.name: m.metadata for m in reader.iter_metadata()}
        assert metadata["flight_recorder"]["format"] == "foxglove"
        # the configuration the run was made with is attached
        assert any(a.name.endswith("sim.conf") for a in reader.iter_attachments())


def test_the_shipped_scans_decode_as_0_5_degree_lms200_scans_with_poses():
    with open(SHIPPED, "rb") as f:
        reader = make_reader(f, decoder_factories=[DecoderFactory()])
        scans = [m for _, _, _, m in reader.iter_decoded_messages(topics=["laser/scan"])]
        f.seek(0)
        poses = [m for _, _, _, m in make_reader(f, decoder_factories=[DecoderFactory()])
                 .iter_decoded_messages(topics=["robot/pose"])]
    assert len(scans) >= 100  # 25 s at 4.7 scans/s (38400 Bd)
    for s in scans:
        assert len(s.ranges) == 361
        assert s.start_angle == pytest.approx(-math.pi / 2)
        assert s.end_angle == pytest.approx(math.pi / 2)
        assert s.frame_id == "laser"
    finite = [r for s in scans for r in s.ranges if math.isfinite(r)]
    assert len(finite) > 0.9 * 361 * len(scans)
    assert 0.05 < min(finite) and max(finite) < 8.2  # mode 00h: 8 m
    assert len(poses) >= 200  # the P3AT's SIPs, 10 Hz
    assert poses[0].parent_frame_id == "world" and poses[0].child_frame_id == "base_link"
    # the robot drove: the mission moved it by metres
    moved = max(math.hypot(p.translation.x, p.translation.y) for p in poses)
    assert moved > 1.0
