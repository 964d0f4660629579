"""Ray casting and collision queries against closed forms and a brute-force reference."""
from __future__ import annotations

import math
import random

import pytest

from sim.world.model import Box, Cylinder, Pose2D, Wall, World
from sim.world.queries import WorldQueries


def world_of(*objs) -> WorldQueries:
    return WorldQueries(World("t", Pose2D(0, 0, 0), list(objs)))


@pytest.mark.parametrize("angle_deg", [0, 10, 30, 45, 60, -20, -45])
def test_distance_to_a_wall_at_a_known_angle_is_d_over_cos(angle_deg):
    # wall x = 2 (from y=-10 to 10); ray from the origin at angle a hits at 2 / cos(a)
    q = world_of(Wall(0, 2, -10, 2, 10))
    a = math.radians(angle_deg)
    assert q.cast_ray(0, 0, a, 30) == pytest.approx(2 / math.cos(a), abs=1e-12)
    fan = q.cast_fan(0, 0, a, math.radians(1), 1, 30)
    assert fan[0] == pytest.approx(2 / math.cos(a), abs=1e-12)


@pytest.mark.parametrize("d, R, a_deg", [(2.0, 0.15, 0), (2.0, 0.15, 3), (1.0, 0.2, 10), (3.5, 0.1, -1.5)])
def test_distance_to_a_cylinder_matches_the_closed_form(d, R, a_deg):
    # cylinder centre on +x at distance d; r_hit = d cos(a) - sqrt(R^2 - d^2 sin^2 a)
    q = world_of(Cylinder(0, d, 0, 2 * R))
    a = math.radians(a_deg)
    expected = d * math.cos(a) - math.sqrt(R * R - d * d * math.sin(a) ** 2)
    assert q.cast_ray(0, 0, a, 30) == pytest.approx(expected, abs=1e-12)
    assert q.cast_fan(0, 0, a, 0.01, 1, 30)[0] == pytest.approx(expected, abs=1e-12)


def test_ray_beside_a_cylinder_misses_it():
    q = world_of(Cylinder(0, 2, 0, 0.3))
    miss = math.asin(0.15 / 2) + 1e-6
    assert q.cast_ray(0, 0, miss, 30) == math.inf
    assert q.cast_ray(0, 0, math.pi, 30) == math.inf       # behind the origin


def test_nearest_surface_wins_and_max_range_gives_inf():
    q = world_of(Wall(0, 5, -1, 5, 1), Cylinder(1, 3, 0, 0.2))
    assert q.cast_ray(0, 0, 0, 30) == pytest.approx(2.9)
    assert q.cast_ray(0, 0, 0, 2.5) == math.inf
    assert q.cast_fan(0, 0, 0, 0.1, 1, 2.5) == [math.inf]


def test_box_outline_is_hit_on_its_near_face():
    q = world_of(Box(0, 3, 0, 1.0, 0.5))       # faces at x = 2.5 and 3.5
    assert q.cast_ray(0, 0, 0, 30) == pytest.approx(2.5)
    assert q.cast_ray(3, 0, math.pi / 2, 30) == pytest.approx(0.25)   # from inside: the wall above


def _brute_fan(q: WorldQueries, ox, oy, start, step, n, max_range):
    return [q.cast_ray(ox, oy, start + i * step, max_range) for i in range(n)]


@pytest.mark.parametrize("seed", range(6))
def test_fan_equals_brute_force_on_random_worlds(seed):
    rng = random.Random(seed)
    objs = []
    for i in range(25):
        if rng.random() < 0.5:
            x, y = rng.uniform(-6, 6), rng.uniform(-6, 6)
            a, L = rng.uniform(0, math.tau), rng.uniform(0.1, 4)
            objs.append(Wall(i, x, y, x + L * math.cos(a), y + L * math.sin(a)))
        else:
            objs.append(Cylinder(i, rng.uniform(-6, 6), rng.uniform(-6, 6), rng.uniform(0.05, 0.5)))
    q = world_of(*objs)
    for _ in range(5):
        ox, oy = rng.uniform(-1, 1), rng.uniform(-1, 1)
        start = rng.uniform(-math.pi, math.pi)
        fan = q.cast_fan(ox, oy, start, math.radians(0.5), 361, 8.0)
        ref = _brute_fan(q, ox, oy, start, math.radians(0.5), 361, 8.0)
        for f, r in zip(fan, ref):
            assert f == r or f == pytest.approx(r, abs=1e-9)


def test_full_circle_fan_wraps_past_two_pi():
    # walls all round: a 360-ray fan starting anywhere must see them all
    q = world_of(Wall(0, -3, -3, 3, -3), Wall(1, 3, -3, 3, 3), Wall(2, 3, 3, -3, 3), Wall(3, -3, 3, -3, -3))
    fan = q.cast_fan(0.5, 0.2, math.radians(170), math.radians(1), 360, 30)
    assert all(math.isfinite(r) for r in fan)
    assert fan == pytest.approx(_brute_fan(q, 0.5, 0.2, math.radians(170), math.radians(1), 360, 30))


def test_beam_through_a_segment_end_point_is_counted():
    q = world_of(Wall(0, 2, 0, 2, 1))
    fan = q.cast_fan(0, 0, 0, math.radians(45), 2, 10)
    assert fan[0] == pytest.approx(2.0)
    assert fan[1] == math.inf        # 45 deg passes (2,2), above the wall's end (2,1)


def test_footprint_contacts_find_overlaps_and_report_the_nearest_point():
    q = world_of(Wall(0, 1, -5, 1, 5), Cylinder(1, -1.2, 0, 0.5))
    square = [(1.05, 0.3), (-0.3, 0.3), (-0.3, -0.3), (1.05, -0.3)]
    contacts = q.footprint_contacts(square, 0, 0)
    assert [c.object_id for c in contacts] == [0]
    assert (contacts[0].x, contacts[0].y) == pytest.approx((1.0, 0.0))
    assert q.footprint_contacts([(0.5, 0.3), (-0.3, 0.3), (-0.3, -0.3), (0.5, -0.3)], 0, 0) == []
    reach_cyl = [(0.5, 0.3), (-0.96, 0.3), (-0.96, -0.3), (0.5, -0.3)]
    c = q.footprint_contacts(reach_cyl, 0, 0)
    assert [x.object_id for x in c] == [1] and (c[0].x, c[0].y) == pytest.approx((-0.95, 0.0))


def test_segment_entirely_inside_the_footprint_is_a_contact():
    q = world_of(Wall(0, 0.1, 0.1, 0.2, 0.1))
    assert q.footprint_contacts([(1, 1), (-1, 1), (-1, -1), (1, -1)], 0, 0)
