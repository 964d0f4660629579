"""mission-report: landmarks of a recording placed in the world and matched against the truth."""

import json
import math

from tools import mission
from tools.recording import RecordingWriter


def write_truth(path, start):
    world = {"name": "test_world", "robot_start": start, "objects": [
        {"id": 1, "kind": "cylinder", "name": "ied_a", "tag": "ied", "x": 3.0, "y": 1.0, "diameter": 0.3},
        {"id": 2, "kind": "cylinder", "name": "ied_b", "tag": "ied", "x": 1.0, "y": 4.0, "diameter": 0.2},
        {"id": 3, "kind": "cylinder", "name": "leg", "tag": "clutter", "x": 5.0, "y": 5.0, "diameter": 0.03},
        {"id": 4, "kind": "wall", "name": "w", "tag": "", "x1": 0, "y1": 0, "x2": 9, "y2": 0},
    ]}
    with open(path, "w", encoding="utf-8") as f:
        f.write(json.dumps({"type": "world", "t": 0.0, "world": world}) + "\n")
        f.write(json.dumps({"type": "state", "t": 0.1}) + "\n")


def write_landmarks(path, marks):
    with RecordingWriter(path) as w:
        for i, (lid, x, y, r) in enumerate(marks):
            ch = w.channel(f"landmarks/{lid}", "MapLandmark", {"type": "object"})
            w.write(ch, 1_000_000_000 + i, json.dumps({"id": lid, "x_m": x, "y_m": y, "radius_m": r}).encode())


def odometry(start, wx, wy):
    """World to odometry: the inverse of the start pose transform."""
    dx, dy = wx - start["x"], wy - start["y"]
    c, s = math.cos(start["theta"]), math.sin(start["theta"])
    return c * dx + s * dy, -s * dx + c * dy


def test_landmarks_in_the_odometry_frame_are_matched_to_the_world_targets(tmp_path):
    start = {"x": 1.0, "y": 1.0, "theta": math.radians(35)}
    write_truth(tmp_path / "truth.jsonl", start)
    a = odometry(start, 3.01, 1.0)      # 1 cm off ied_a
    stray = odometry(start, 8.0, 2.0)   # nothing there
    write_landmarks(tmp_path / "run.mcap", [("object-1", *a, 0.15), ("object-2", *stray, 0.1)])
    lines, summary = mission.report(tmp_path / "run.mcap", tmp_path / "truth.jsonl")
    assert summary["targets"] == 2          # the clutter cylinder is not a target
    assert summary["visited"] == 1
    assert summary["false"] == 1
    assert abs(summary["median_error_m"] - 0.01) < 1e-6
    text = "\n".join(lines)
    assert "ied_a" in text and "visited, landmark object-1 1.0 cm off" in text
    assert "ied_b" in text and "not visited" in text
    assert "false landmark object-2" in text


def test_an_unreadable_truth_file_is_a_clear_error(tmp_path, capsys):
    (tmp_path / "truth.jsonl").write_text('{"type": "state"}\n')
    write_landmarks(tmp_path / "run.mcap", [])
    args = type("A", (), {"recording": tmp_path / "run.mcap", "truth": tmp_path / "truth.jsonl", "tag": "ied"})
    assert mission.main(args) == 1
    assert "no world record" in capsys.readouterr().err
