"""World-backed laser and sonar: mount offset, beam directions, noise, pose at measuring time."""
from __future__ import annotations

import math
import random
import statistics

import pytest

from sim.sensors import WorldLaser, WorldSonar
from sim.simulation import Simulation
from sim.world.loader import parse_world

ROOM = "robot 3 2.5 0\nwall 0 0 6 0\nwall 6 0 6 5\nwall 6 5 0 5\nwall 0 5 0 0\n"


def test_laser_is_160_mm_ahead_and_sweeps_right_to_left():
    sim = Simulation(parse_world(ROOM))
    r = WorldLaser(sim, noise_sigma=0.0).measure_raster(0.0, 1.0, 181, 0.0)
    sx, sy = 3.16, 2.5                                   # sensor position
    assert r[90] == pytest.approx(6.0 - sx)              # 90 deg: straight ahead (+x)
    assert r[0] == pytest.approx(sy - 0.0)               # 0 deg: right (-y)
    assert r[180] == pytest.approx(5.0 - sy)             # 180 deg: left (+y)
    a = math.radians(30)                                 # 60 deg sensor = 30 deg right of ahead
    assert r[60] == pytest.approx(min((6 - sx) / math.cos(a), sy / math.sin(a)))


def test_laser_noise_has_the_configured_sigma_and_no_bias():
    sim = Simulation(parse_world(ROOM))
    laser = WorldLaser(sim, noise_sigma=0.005, rng=random.Random(7))
    errs = []
    for _ in range(40):
        errs += [x - (6.0 - 3.16) for x in laser.measure_raster(90.0, 1.0, 1, 0.0)]
        errs += [x - (2.5) for x in laser.measure_raster(0.0, 1.0, 1, 0.0)]
    assert abs(statistics.mean(errs)) < 0.002
    assert statistics.stdev(errs) == pytest.approx(0.005, rel=0.3)


def test_no_echo_beyond_max_range():
    sim = Simulation(parse_world("robot 0 0 0\nwall 10 -1 10 1\n"))
    laser = WorldLaser(sim, noise_sigma=0.0, max_range=5.0)
    assert laser.measure_raster(90.0, 1.0, 1, 0.0) == [math.inf]


def test_laser_uses_the_pose_at_the_measuring_time():
    class Spin:
        def command(self, dt, body):
            return 0.0, math.pi / 2      # quarter turn per second

        def blocked(self):
            pass
    sim = Simulation(parse_world(ROOM), start_time=0.0)
    sim.drive = Spin()
    laser = WorldLaser(sim, noise_sigma=0.0)
    ahead_at_1s = laser.measure_raster(90.0, 1.0, 1, 1.0)[0]      # facing +y after 1 s
    assert ahead_at_1s == pytest.approx(5.0 - 2.66, abs=1e-6)
    ahead_at_0 = laser.measure_raster(90.0, 1.0, 1, 0.0)[0]       # history still has t = 0
    assert ahead_at_0 == pytest.approx(6.0 - 3.16, abs=1e-6)


def test_sonar_cone_reports_the_nearest_echo_inside_the_beam():
    sim = Simulation(parse_world(ROOM))
    narrow = WorldSonar(sim, rays=1, noise_sigma=0.0).measure(3, 0.0)
    cone = WorldSonar(sim, rays=5, cone_deg=15.0, noise_sigma=0.0).measure(3, 0.0)
    # disc 3 faces 10 deg; the cone's edge at 2.5 deg hits the east wall sooner
    assert narrow == pytest.approx((6 - 3.245) / math.cos(math.radians(10)))
    assert cone == pytest.approx((6 - 3.245) / math.cos(math.radians(2.5)))
    assert WorldSonar(sim, noise_sigma=0.0, max_range=1.0).measure(3, 0.0) == math.inf
