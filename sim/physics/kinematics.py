"""Kinematic building blocks: exact arc integration and acceleration-limited ramps."""
from __future__ import annotations

import math

from sim.world.model import Pose2D

_STRAIGHT_EPS = 1e-9


def integrate_arc(pose: Pose2D, v: float, w: float, dt: float) -> Pose2D:
    """Pose after moving for ``dt`` seconds at constant linear velocity ``v`` (m/s) and angular
    velocity ``w`` (rad/s). Exact for constant (v, w): the path is a circular arc of radius
    v/w (a straight line when w is 0), so the result does not depend on how dt is split."""
    th = pose.theta
    if abs(w) < _STRAIGHT_EPS:
        return Pose2D(pose.x + v * dt * math.cos(th), pose.y + v * dt * math.sin(th), th)
    th2 = th + w * dt
    r = v / w
    return Pose2D(pose.x + r * (math.sin(th2) - math.sin(th)),
                  pose.y - r * (math.cos(th2) - math.cos(th)),
                  th2)


def ramp(current: float, target: float, accel: float, decel: float, dt: float) -> float:
    """Move ``current`` toward ``target`` by at most ``accel * dt`` when speeding up (same sign,
    larger magnitude) and by at most ``decel * dt`` when slowing down or reversing."""
    if target == current:
        return current
    speeding_up = (current == 0.0 or (current > 0) == (target > 0)) and abs(target) > abs(current)
    step = (accel if speeding_up else decel) * dt
    if target > current:
        return min(target, current + step)
    return max(target, current - step)


def wheel_speeds(v: float, w: float, half_track: float) -> tuple[float, float]:
    """Left and right wheel speeds of a differential/skid-steer base for (v, w)."""
    return v - w * half_track, v + w * half_track
