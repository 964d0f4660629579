import json
import math
import subprocess
import sys

import pytest
from mcap.reader import make_reader

from tools import foxglove, import_carmen
from tools.tests.conftest import REPO, flaser_line, robotlaser_line, wall_ranges


def messages(path, topic):
    with open(path, "rb") as f:
        return [(ch, m) for _, ch, m in make_reader(f, validate_crcs=True).iter_messages(topics=[topic])]


def test_every_scan_becomes_a_foxglove_laser_scan_with_exact_states(carmen_log, tmp_path):
    out = tmp_path / "run.mcap"
    summary = import_carmen.convert(carmen_log, out)
    assert summary["scans"] == 5 and summary["malformed_lines"] == 1
    scans = messages(out, "laser/scan")
    assert len(scans) == 5
    scan = foxglove.decode_scan(scans[2][1].data)
    assert scan.scan_counter == 2
    assert len(scan.ranges_mm) == 361
    assert scan.angle_step == pytest.approx(math.radians(0.5))
    assert scan.start_angle == pytest.approx(-math.pi / 2)
    assert scan.ranges_mm[180] == 2000 and scan.states[180] == "VALID"
    # 81.91 m is SICK's "no return": NO_ECHO with range 0, never a distance
    assert scan.states[0] == "NO_ECHO" and scan.ranges_mm[0] == 0
    raw = json.loads(scans[2][1].data)
    assert raw["ranges"][0] == 0 and 0 in raw["laser_range_scan"]["range_states"]["NO_ECHO"]


def test_the_robot_pose_is_the_laser_pose_less_the_front_laser_offset(carmen_log, tmp_path):
    out = tmp_path / "run.mcap"
    import_carmen.convert(carmen_log, out)
    poses = [foxglove.decode_transform(m.data) for _, m in messages(out, "robot/pose")]
    assert len(poses) == 5
    assert (poses[3].parent, poses[3].child) == ("world", "base_link")
    assert poses[3].pose.x_mm == pytest.approx(300.0)
    mount = foxglove.decode_transform(messages(out, "transforms/laser")[0][1].data)
    assert (mount.parent, mount.child) == ("base_link", "laser")
    assert mount.pose.x_mm == pytest.approx(250.0)


def test_increasing_timestamps_are_kept_as_log_times(carmen_log, tmp_path):
    out = tmp_path / "run.mcap"
    summary = import_carmen.convert(carmen_log, out)
    assert summary["timing"] == "log timestamps"
    times = [m.log_time for _, m in messages(out, "laser/scan")]
    assert times == [int(round((100.0 + 0.2 * k) * 1e9)) for k in range(5)]
    scan_stamp = foxglove.decode_scan(messages(out, "laser/scan")[1][1].data).timestamp_ns
    assert scan_stamp == times[1]


def test_rounded_timestamps_are_replaced_by_the_given_rate(tmp_path):
    log = tmp_path / "rounded.log"
    log.write_text("\n".join(flaser_line(wall_ranges(), (0, 0, 0), (0, 0, 0), 1.13486e9) for _ in range(4)) + "\n")
    out = tmp_path / "run.mcap"
    summary = import_carmen.convert(log, out, rate=5.0)
    assert summary["timing"] == "synthesised at 5.0 Hz"
    times = [m.log_time for _, m in messages(out, "laser/scan")]
    assert [b - a for a, b in zip(times, times[1:])] == [200_000_000] * 3
    with pytest.raises(ValueError, match="do not strictly increase"):
        import_carmen.convert(log, tmp_path / "x.mcap", timing="log")


def test_robotlaser1_mounting_comes_from_the_two_poses(tmp_path):
    log = tmp_path / "rl.log"
    # robot at (1, 2) facing +y; laser 0.2 m ahead of it, i.e. at (1, 2.2)
    log.write_text(robotlaser_line(wall_ranges(), (1.0, 2.2, math.pi / 2), (1.0, 2.0, math.pi / 2), 10.0) + "\n")
    out = tmp_path / "rl.mcap"
    assert import_carmen.convert(log, out)["kind"] == "ROBOTLASER1"
    mount = foxglove.decode_transform(messages(out, "transforms/laser")[0][1].data).pose
    assert mount.x_mm == pytest.approx(200.0, abs=1e-3)  # the line holds 6 decimals
    assert mount.y_mm == pytest.approx(0.0, abs=1e-3)
    pose = foxglove.decode_transform(messages(out, "robot/pose")[0][1].data).pose
    assert (pose.x_mm, pose.y_mm) == pytest.approx((1000.0, 2000.0))


def test_a_log_without_laser_lines_is_an_error(tmp_path):
    log = tmp_path / "empty.log"
    log.write_text("PARAM a b 1 host 1\n")
    with pytest.raises(ValueError, match="no FLASER messages"):
        import_carmen.convert(log, tmp_path / "x.mcap")


def test_the_command_line_prints_a_summary_and_exits_zero(carmen_log, tmp_path):
    out = tmp_path / "cli.mcap"
    r = subprocess.run([sys.executable, "-m", "tools", "import-carmen", str(carmen_log), str(out)], cwd=REPO,
                       capture_output=True, text=True, timeout=60)
    assert r.returncode == 0, r.stderr
    assert "5 FLASER scans" in r.stdout
    assert f"{carmen_log}:5: skipped" in r.stderr
    assert "5/5 scans" in r.stderr  # the progress line


def test_the_csail_log_imports_all_406_scans(shared_carmen, tmp_path):
    out = tmp_path / "csail.mcap"
    summary = import_carmen.convert(shared_carmen / "csail-corrected.log.gz", out)
    assert summary["scans"] == 406
    assert summary["timing"].startswith("synthesised")  # the published timestamps are rounded
    with open(out, "rb") as f:
        stats = make_reader(f).get_summary().statistics
    assert stats.message_count == 406 * 3 + 1  # scan, pose and odometry per line, one mounting
