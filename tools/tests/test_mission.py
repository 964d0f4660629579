"""mission-report: landmarks of a recording placed in the world and matched against the truth."""

import json
import math
import re

import pytest

from tools import mission
from tools.foxglove import Pose, Transform
from tools.recording import RecordingWriter


def write_truth(path, start, robots=None, states=None):
    world = {"name": "test_world", "source": "sim/worlds/test.world", "robot_start": start, "objects": [
        {"id": 1, "kind": "cylinder", "name": "ied_a", "tag": "ied", "x": 3.0, "y": 1.0, "diameter": 0.3},
        {"id": 2, "kind": "cylinder", "name": "ied_b", "tag": "ied", "x": 1.0, "y": 4.0, "diameter": 0.2},
        {"id": 3, "kind": "cylinder", "name": "leg", "tag": "clutter", "x": 5.0, "y": 5.0, "diameter": 0.03},
        {"id": 4, "kind": "wall", "name": "w", "tag": "", "x1": 0, "y1": 0, "x2": 9, "y2": 0},
    ]}
    if robots:
        world["robots"] = robots
    with open(path, "w", encoding="utf-8") as f:
        f.write(json.dumps({"type": "world", "t": 0.0, "world": world,
                            "odometry_model": {"scale_error": 0.0075, "rot_error": 0.05}}) + "\n")
        for state in states or [{"type": "state", "t": 0.1}]:
            f.write(json.dumps(state) + "\n")
        f.write('{"type": "state", "t": 9.9, "pose": {"x"')           # cut short: the emulator was stopped


def write_landmarks(path, marks, poses=()):
    """Landmarks (id, x, y, r) and robot poses (unix seconds, x m, y m, heading rad), odometry frame."""
    with RecordingWriter(path) as w:
        for t, x, y, heading in poses:
            ns = int(t * 1e9)
            w.transform("robot/pose", ns, Transform(ns, "odom", "base_link", Pose(x * 1000, y * 1000, heading)))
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
    args = type("A", (), {"recording": tmp_path / "run.mcap", "truth": tmp_path / "truth.jsonl", "tag": "ied",
                          "robot": None})
    assert mission.main(args) == 1
    assert "no world record" in capsys.readouterr().err


SUMMARY = re.compile(r"^visited (\d+) of (\d+) targets; (\d+) false landmarks; median landmark error ([\d.]+|nan) cm$")


def test_the_report_names_the_world_and_its_file_and_ends_with_the_summary_line(tmp_path):
    start = {"x": 1.0, "y": 1.0, "theta": 0.0}
    end = {"type": "state", "t": 5.0, "wall_time": 1000.0, "travelled": 12.34, "pose": {"x": 4.0, "y": 1.0, "theta": 0.0},
           "odometry_error": {"distance": 0.42, "theta": -0.1}, "devices": {"p3at": {"sessions": 1}}}
    write_truth(tmp_path / "truth.jsonl", start, states=[{"type": "state", "t": 0.1, "wall_time": 995.1}, end])
    write_landmarks(tmp_path / "run.mcap", [("object-1", *odometry(start, 3.02, 1.0), 0.15)])
    lines, summary = mission.report(tmp_path / "run.mcap", tmp_path / "truth.jsonl")
    assert "in world test_world (sim/worlds/test.world)" in lines[0] and summary["world"] == "test_world"
    m = SUMMARY.match(lines[-1])
    assert m and m.groups() == ("1", "2", "0", "2.0")
    odo = lines[-2]
    assert "odometry (scale error 0.0075, rot error 0.05): 12.3 m travelled" in odo
    assert "the emulator's odometry at the end was 42 cm and -5.7 deg from the truth" in odo   # no poses recorded


def test_the_odometry_line_compares_the_robots_last_recorded_pose_with_the_truth_at_that_time(tmp_path):
    start = {"x": 1.0, "y": 1.0, "theta": math.pi / 2}
    rest = {"v": 0.0, "w": 0.0}
    states = [{"type": "state", "t": 0.9, "wall_time": 999.9, "velocity": rest, "pose": {"x": 1.0, "y": 2.0, "theta": 1.5}},
              {"type": "state", "t": 1.0, "wall_time": 1000.0, "travelled": 1.0, "velocity": rest,
               "pose": {"x": 1.0, "y": 2.0, "theta": math.pi / 2}},
              {"type": "state", "t": 1.1, "wall_time": 1000.1, "velocity": rest, "pose": {"x": 1.0, "y": 2.0, "theta": 1.6}},
              {"type": "state", "t": 5.0, "wall_time": 1004.0, "velocity": {"v": 0.3, "w": 0.0},
               "pose": {"x": 3.0, "y": 3.0, "theta": 0}},
              {"type": "state", "t": 9.0, "wall_time": 1008.0, "travelled": 9.0, "pose": {"x": 5.0, "y": 5.0, "theta": 0},
               "devices": {"p3at": {"sessions": 3}}}]
    write_truth(tmp_path / "truth.jsonl", start, states=states)
    # at rest around t = 1000.02 s the robot believes it went 1.1 m straight ahead (world +y) and
    # turned 10 deg left; later, while it drives (t = 1004), its pose is not used
    write_landmarks(tmp_path / "run.mcap", [], poses=[(999.5, 0.5, 0.0, 0.0), (1000.02, 1.1, 0.0, math.radians(10)),
                                                      (1004.0, 5.0, 5.0, 1.0)])
    lines, _ = mission.report(tmp_path / "run.mcap", tmp_path / "truth.jsonl")
    assert "9.0 m travelled; the robot's own pose the last time it stood still was 10 cm and 10.0 deg from the truth" \
        in lines[-2]
    assert lines[-2].endswith("; the base session restarted 2 times")


def test_with_a_localiser_the_report_says_how_far_its_corrected_pose_was_from_the_truth(tmp_path):
    start = {"x": 1.0, "y": 1.0, "theta": math.pi / 2}
    rest = {"v": 0.0, "w": 0.0}
    states = [{"type": "state", "t": 1.0, "wall_time": 1000.0, "travelled": 1.0, "velocity": rest,
               "pose": {"x": 1.0, "y": 2.0, "theta": math.pi / 2}}]
    write_truth(tmp_path / "truth.jsonl", start, states=states)
    write_landmarks(tmp_path / "run.mcap", [], poses=[(1000.0, 1.5, 0.0, 0.0)])
    # the odometry believes 1.5 m ahead; the localiser 1.03 m ahead and 2 deg left; one scan was lost
    with RecordingWriter(tmp_path / "loc.mcap") as w:
        ns = int(1000.0 * 1e9)
        w.transform("robot/pose", ns, Transform(ns, "odom", "base_link", Pose(1500, 0, 0)))
        ch = w.channel("localiser/pose", "LocalisedPose", {"type": "object"})
        for i, quality in enumerate(["INITIALISING", "LOST", "MATCHED"]):
            rec = {"map_pose": {"x_mm": 1030.0, "y_mm": 0.0, "heading_rad": math.radians(2)}, "quality": quality}
            w.write(ch, ns - 2 + i, json.dumps(rec).encode())
    lines, _ = mission.report(tmp_path / "loc.mcap", tmp_path / "truth.jsonl")
    assert lines[-3] == ("  localiser (3 scans: 1 matched, 1 lost): its pose the last time the robot stood still was"
                         " 3.0 cm and 2.0 deg from the truth")
    assert "was 50 cm and 0.0 deg from the truth" in lines[-2]      # the odometry line is still there
    plain, _ = mission.report(tmp_path / "run.mcap", tmp_path / "truth.jsonl")
    assert not any("localiser" in line for line in plain)


def test_with_several_robots_the_report_uses_the_named_robots_start_and_end(tmp_path):
    a = {"x": 1.0, "y": 1.0, "theta": 0.0}
    b = {"x": 5.0, "y": 5.0, "theta": math.pi / 2}
    robots = [{"name": "alpha", "start": a}, {"name": "beta", "start": b}]
    end = {"type": "state", "t": 5.0, "wall_time": 5.0, "robots": {
        "alpha": {"travelled": 1.0, "odometry_error": {"distance": 0.01, "theta": 0.0}},
        "beta": {"travelled": 2.0, "odometry_error": {"distance": 0.30, "theta": 0.1}}}}
    write_truth(tmp_path / "truth.jsonl", a, robots=robots, states=[end])
    write_landmarks(tmp_path / "run.mcap", [("object-1", *odometry(b, 3.0, 1.0), 0.15)])
    lines, summary = mission.report(tmp_path / "run.mcap", tmp_path / "truth.jsonl", robot="beta")
    assert summary["visited"] == 1 and "robot beta" in lines[0] and "2.0 m travelled; the emulator's odometry at the end was 30 cm" in lines[-2]
    _, as_alpha = mission.report(tmp_path / "run.mcap", tmp_path / "truth.jsonl")
    assert as_alpha["visited"] == 0 and as_alpha["false"] == 1
    with pytest.raises(ValueError, match="robots: alpha, beta"):
        mission.report(tmp_path / "run.mcap", tmp_path / "truth.jsonl", robot="gamma")
