import math

import pytest

from tools import carmen
from tools.tests.conftest import flaser_line, robotlaser_line, wall_ranges


def test_flaser_geometry_follows_carmens_guess():
    assert carmen.guess_geometry(361) == pytest.approx((-math.pi / 2, math.radians(0.5)))
    assert carmen.guess_geometry(180) == pytest.approx((-math.pi / 2, math.radians(1.0)))
    assert carmen.guess_geometry(401)[1] == pytest.approx(math.radians(0.25))
    # an unusual count spreads 180 degrees over n - 1 steps
    assert carmen.guess_geometry(91)[1] == pytest.approx(math.radians(2.0))


def test_flaser_fields_are_ranges_laser_pose_odometry_and_timestamps():
    line = flaser_line([1.0, 2.0, 3.0], (1.5, -2.0, 0.3), (1.4, -2.1, 0.29), 1234.5, 1234.6)
    m = carmen.parse_flaser(line.split(), 7)
    assert m.ranges_m == [1.0, 2.0, 3.0]
    assert m.laser_pose == pytest.approx((1.5, -2.0, 0.3))
    assert m.odometry == pytest.approx((1.4, -2.1, 0.29))
    assert m.robot_pose is None
    assert m.timestamp == 1234.5 and m.logger_timestamp == 1234.6
    assert m.line == 7


def test_robotlaser1_carries_explicit_geometry_and_both_poses():
    line = robotlaser_line([1.0] * 181, (0.5, 0.0, 0.0), (0.3, 0.0, 0.0), 50.0, start=-math.pi / 2,
                           fov=math.pi, res=math.radians(1), max_range=30.0)
    m = carmen.parse_robotlaser(line.split(), 1)
    assert len(m.ranges_m) == 181
    assert m.angle_step == pytest.approx(math.radians(1), rel=1e-6)
    assert m.max_range_m == 30.0
    assert m.robot_pose == pytest.approx((0.3, 0.0, 0.0))
    assert m.laser_pose == pytest.approx((0.5, 0.0, 0.0))


def test_a_line_cut_short_is_reported_with_its_number_and_the_rest_is_read(carmen_log):
    log = carmen.read_log(carmen_log)
    assert len(log.lasers) == 5
    assert len(log.malformed) == 1
    number, why = log.malformed[0]
    assert number == 5 and "FLASER" in why
    assert log.params["robot_frontlaser_offset"] == "0.25"


def test_gzip_logs_are_read_directly(tmp_path):
    import gzip

    path = tmp_path / "x.log.gz"
    with gzip.open(path, "wt") as f:
        f.write(flaser_line(wall_ranges(), (0, 0, 0), (0, 0, 0), 1.0) + "\n")
    assert len(carmen.read_log(path).lasers) == 1
