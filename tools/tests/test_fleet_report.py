"""mission-report with several robots: who visited which target, once in total, and the time to all."""

import math

from tools import mission
from tools.tests.test_mission import odometry, write_landmarks, write_truth

R1 = {"x": 1.0, "y": 1.0, "theta": math.radians(35)}
R2 = {"x": 8.0, "y": 1.0, "theta": math.radians(135)}
ROBOTS = [{"name": "robot1", "line": 2, "start": R1}, {"name": "robot2", "line": 3, "start": R2}]


def test_each_target_names_the_robot_that_visited_it_and_all_were_visited_once(tmp_path):
    write_truth(tmp_path / "truth.jsonl", R1, robots=ROBOTS)
    write_landmarks(tmp_path / "r1.mcap", [("object-1", *odometry(R1, 3.02, 1.0), 0.15)])
    write_landmarks(tmp_path / "r2.mcap", [("object-4", *odometry(R2, 1.0, 4.01), 0.1)])
    lines, summary = mission.fleet_report([("robot1", tmp_path / "r1.mcap"), ("robot2", tmp_path / "r2.mcap")],
                                          tmp_path / "truth.jsonl")
    text = "\n".join(lines)
    assert summary["visited"] == 2 and summary["once"] and summary["twice"] == []
    assert "ied_a" in text and "visited by robot1 (landmark object-1, 2.0 cm off" in text
    assert "visited by robot2 (landmark object-4, 1.0 cm off" in text
    assert "every target visited once in total: yes" in text
    assert "  robot1: visited 1 of 2 targets; 0 false landmarks; median landmark error 2.0 cm" in lines
    assert "  robot2: visited 1 of 2 targets; 0 false landmarks; median landmark error 1.0 cm" in lines
    assert lines[-1].startswith("visited 2 of 2 targets; 0 false landmarks; median landmark error")


def test_a_target_two_robots_visited_is_reported_twice(tmp_path):
    write_truth(tmp_path / "truth.jsonl", R1, robots=ROBOTS)
    write_landmarks(tmp_path / "r1.mcap", [("object-1", *odometry(R1, 3.0, 1.0), 0.15)])
    write_landmarks(tmp_path / "r2.mcap", [("object-2", *odometry(R2, 3.05, 1.02), 0.15)])
    lines, summary = mission.fleet_report([("robot1", tmp_path / "r1.mcap"), ("robot2", tmp_path / "r2.mcap")],
                                          tmp_path / "truth.jsonl")
    assert summary["twice"] == ["ied_a"] and not summary["once"]
    assert "visited by more than one robot: ied_a" in "\n".join(lines)
    assert "(1 not visited)" in "\n".join(lines)
    assert summary["false"] == 0
    # the fleet counts the cylinder once; each robot counts its own visit
    assert summary["visited"] == 1
    assert summary["robots"]["robot1"]["visited"] == 1 and summary["robots"]["robot2"]["visited"] == 1
    assert lines[-1].startswith("visited 1 of 2 targets; 0 false landmarks; median landmark error 0.0 cm")


def test_a_robots_second_landmark_of_the_same_target_is_false_for_that_robot_only(tmp_path):
    write_truth(tmp_path / "truth.jsonl", R1, robots=ROBOTS)
    write_landmarks(tmp_path / "r1.mcap", [("object-1", *odometry(R1, 3.0, 1.0), 0.15),
                                           ("object-2", *odometry(R1, 3.3, 1.0), 0.15)])
    write_landmarks(tmp_path / "r2.mcap", [("object-1", *odometry(R2, 1.0, 4.0), 0.1)])
    lines, summary = mission.fleet_report([("robot1", tmp_path / "r1.mcap"), ("robot2", tmp_path / "r2.mcap")],
                                          tmp_path / "truth.jsonl")
    assert summary["visited"] == 2 and summary["once"] and summary["false"] == 1
    mine = summary["robots"]["robot1"]
    assert (mine["visited"], mine["false"]) == (1, 1) and mine["median_error_m"] < 1e-9
    assert summary["robots"]["robot2"]["false"] == 0
    assert any(line.startswith("  false landmark robot1/object-2 at (3.30, 1.00)") for line in lines)


def test_the_time_to_all_targets_is_compared_with_a_one_robot_baseline(tmp_path):
    write_truth(tmp_path / "truth.jsonl", R1, robots=ROBOTS)
    write_truth(tmp_path / "base-truth.jsonl", R1)
    # write_landmarks stamps the i-th landmark 1 s + i ns after the epoch; poses set the first message time
    write_landmarks(tmp_path / "r1.mcap", [("object-1", *odometry(R1, 3.0, 1.0), 0.15)], poses=[(0.5, 0, 0, 0)])
    write_landmarks(tmp_path / "r2.mcap", [("object-2", *odometry(R2, 1.0, 4.0), 0.1)], poses=[(0.5, 0, 0, 0)])
    write_landmarks(tmp_path / "base.mcap", [("object-1", *odometry(R1, 3.0, 1.0), 0.15),
                                             ("object-2", *odometry(R1, 1.0, 4.0), 0.1)], poses=[(0.25, 0, 0, 0)])
    lines, summary = mission.fleet_report([("robot1", tmp_path / "r1.mcap"), ("robot2", tmp_path / "r2.mcap")],
                                          tmp_path / "truth.jsonl",
                                          baseline=(tmp_path / "base.mcap", tmp_path / "base-truth.jsonl"))
    assert abs(summary["elapsed_s"] - 0.5) < 1e-6
    assert abs(summary["baseline_s"] - 0.75) < 1e-6
    assert "time to visit all 2 targets: 2 robots 0 s; one robot 1 s" in "\n".join(lines)


def test_the_command_line_takes_the_other_robots_recordings(tmp_path, capsys):
    write_truth(tmp_path / "truth.jsonl", R1, robots=ROBOTS)
    write_landmarks(tmp_path / "r1.mcap", [("object-1", *odometry(R1, 3.0, 1.0), 0.15)])
    write_landmarks(tmp_path / "r2.mcap", [])
    args = type("A", (), {"recording": tmp_path / "r1.mcap", "truth": tmp_path / "truth.jsonl", "tag": "ied",
                          "robot": None, "also": [f"robot2={tmp_path / 'r2.mcap'}"], "baseline": None})
    assert mission.main(args) == 0
    out = capsys.readouterr().out
    assert "2 robots (robot1 1 landmarks, robot2 0 landmarks)" in out
    args.also = ["robot2"]
    assert mission.main(args) == 1


def test_a_baseline_with_another_odometry_model_is_marked_not_comparable(tmp_path):
    write_truth(tmp_path / "truth.jsonl", R1, robots=ROBOTS)
    write_truth(tmp_path / "base-truth.jsonl", R1)
    lines = (tmp_path / "base-truth.jsonl").read_text().splitlines()
    lines[0] = lines[0].replace('"scale_error": 0.0075', '"scale_error": 0.0')
    (tmp_path / "base-truth.jsonl").write_text("\n".join(lines) + "\n")
    write_landmarks(tmp_path / "r1.mcap", [("object-1", *odometry(R1, 3.0, 1.0), 0.15)])
    write_landmarks(tmp_path / "r2.mcap", [("object-2", *odometry(R2, 1.0, 4.0), 0.1)])
    write_landmarks(tmp_path / "base.mcap", [("object-1", *odometry(R1, 3.0, 1.0), 0.15)])
    runs = [("robot1", tmp_path / "r1.mcap"), ("robot2", tmp_path / "r2.mcap")]
    text = "\n".join(mission.fleet_report(runs, tmp_path / "truth.jsonl",
                                         baseline=(tmp_path / "base.mcap", tmp_path / "base-truth.jsonl"))[0])
    assert "not comparable: the one-robot run had another odometry model" in text
    same = "\n".join(mission.fleet_report(runs, tmp_path / "truth.jsonl",
                                         baseline=(tmp_path / "base.mcap", tmp_path / "truth.jsonl"))[0])
    assert "not comparable" not in same
