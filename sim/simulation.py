"""The shared simulated world in time: fixed-step physics and a pose history.

Every device sees the same ``Simulation``. Time is whatever clock the caller uses (the real-time
loop passes monotonic seconds; tests pass a fake clock). ``advance_to(t)`` runs whole physics
steps until the next step would pass ``t``; ``pose_at(t)`` interpolates the recorded poses so
that sensors can ask for the pose at the exact moment they measured (e.g. the two interlaced
LMS200 rotations 13.32 ms apart).
"""
from __future__ import annotations

import bisect
import math
import random
from collections import deque
from typing import Protocol

from sim.physics.p3at_body import OdometryErrorModel, P3atBody, P3atGeometry
from sim.world.model import Pose2D, World, normalize_angle
from sim.world.queries import WorldQueries

DEFAULT_PHYSICS_DT = 0.005
HISTORY_SECONDS = 3.0


class DriveController(Protocol):
    """Whatever commands the base (the ARCOS firmware's motion controller)."""

    def command(self, dt: float, body: P3atBody) -> tuple[float, float]:
        """Velocities (m/s, rad/s) to apply during the next step of ``dt`` seconds."""
        ...

    def blocked(self) -> None:
        """Called after a step in which an obstacle stopped the body."""
        ...


class PoseHistory:
    """Recent (time, pose) samples with linear interpolation (heading interpolated on the circle)."""

    def __init__(self, horizon: float = HISTORY_SECONDS) -> None:
        self.horizon = horizon
        self._times: deque[float] = deque()
        self._poses: deque[Pose2D] = deque()

    def append(self, t: float, pose: Pose2D) -> None:
        """Record the pose at time ``t`` (times must not decrease)."""
        self._times.append(t)
        self._poses.append(pose)
        while len(self._times) > 2 and self._times[0] < t - self.horizon:
            self._times.popleft()
            self._poses.popleft()

    def at(self, t: float) -> Pose2D:
        """Pose at time ``t``; clamps to the oldest/newest sample outside the recorded span."""
        times = self._times
        if not times:
            raise LookupError("no pose recorded yet")
        if t <= times[0]:
            return self._poses[0]
        if t >= times[-1]:
            return self._poses[-1]
        i = bisect.bisect_right(times, t)
        t0, t1 = times[i - 1], times[i]
        p0, p1 = self._poses[i - 1], self._poses[i]
        f = (t - t0) / (t1 - t0) if t1 > t0 else 1.0
        dth = normalize_angle(p1.theta - p0.theta)
        return Pose2D(p0.x + f * (p1.x - p0.x), p0.y + f * (p1.y - p0.y), p0.theta + f * dth)


class Simulation:
    """World geometry, the robot body and the physics clock shared by all devices."""

    def __init__(self, world: World, start_time: float = 0.0, physics_dt: float = DEFAULT_PHYSICS_DT,
                 geometry: P3atGeometry | None = None, odometry_errors: OdometryErrorModel | None = None,
                 rng: random.Random | None = None) -> None:
        if physics_dt <= 0:
            raise ValueError("physics_dt must be positive")
        self.world = world
        self.queries = WorldQueries(world)
        self.rng = rng or random.Random(0)
        self.body = P3atBody(self.queries, world.robot_start, geometry, odometry_errors,
                             random.Random(self.rng.getrandbits(64)))
        self.dt = physics_dt
        self.time = start_time
        self.steps = 0
        self.history = PoseHistory()
        self.history.append(start_time, self.body.pose)
        self.drive: DriveController | None = None

    def advance_to(self, t: float) -> None:
        """Run physics steps until the simulation time is within one step of ``t``."""
        # Long stalls (a debugger, a suspended process) would otherwise replay seconds of
        # physics at once; beyond the history horizon we skip ahead instead.
        if t - self.time > HISTORY_SECONDS:
            skipped = math.floor((t - self.time - HISTORY_SECONDS) / self.dt)
            self.time += skipped * self.dt
        while self.time + self.dt <= t + 1e-12:
            if self.drive is not None:
                v, w = self.drive.command(self.dt, self.body)
            else:
                v, w = 0.0, 0.0
            if self.body.step(self.dt, v, w) and self.drive is not None:
                self.drive.blocked()
            self.time += self.dt
            self.steps += 1
            self.history.append(self.time, self.body.pose)

    def pose_at(self, t: float) -> Pose2D:
        """True robot pose at time ``t`` (interpolated from the physics steps)."""
        return self.history.at(t)

    def next_step_time(self) -> float:
        """When the next physics step is due."""
        return self.time + self.dt
