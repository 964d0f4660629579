"""The P3AT body: skid-steer motion in the world, collisions, bumpers, stall and odometry.

The body integrates whatever velocities its drive controller asks for at each physics step and
refuses to move into obstacles: a step that would overlap an obstacle is cut back (bisection) to
the last collision-free fraction, the body's velocity becomes zero and both wheels report a
stall. Bumper segments are pressed while an obstacle is within ``contact_margin`` of the
footprint in their sector (the P3AT bumper rings cover +/-67.5 deg at the front and rear; side
contacts stall the robot but press no bumper).
"""
from __future__ import annotations

import math
import random
from dataclasses import dataclass

from sim.physics.kinematics import integrate_arc, wheel_speeds
from sim.world.model import Pose2D, normalize_angle
from sim.world.queries import WorldQueries

# ARIA p3at.p: DiffConvFactor 0.0034 rad/s per mm/s of wheel speed difference / 2, i.e. the
# skid-steer base turns like a differential base with a virtual half-track of 1/0.0034 mm.
DIFF_CONV_FACTOR_PER_MM = 0.0034
EFFECTIVE_HALF_TRACK_M = 1.0 / DIFF_CONV_FACTOR_PER_MM / 1000.0

# Bumper segment centres, degrees from the robot's forward axis, index 0 = leftmost (ARIA
# ArBumpers: +54 .. -54 over a 135 deg span). Rear segments are the same angles + 180 deg.
BUMPER_CENTRES_DEG = (54.0, 27.0, 0.0, -27.0, -54.0)
BUMPER_HALF_SPAN_DEG = 67.5


@dataclass(frozen=True)
class P3atGeometry:
    """Footprint and drive geometry (ARIA params/p3at.p: 626 x 505 mm, centre mid-length)."""

    length_front: float = 0.313
    length_rear: float = 0.313
    width: float = 0.505
    half_track: float = EFFECTIVE_HALF_TRACK_M
    contact_margin: float = 0.005

    def footprint(self, pose: Pose2D, inflate: float = 0.0) -> list[tuple[float, float]]:
        """Footprint corners in the world frame, counter-clockwise."""
        f, r, h = self.length_front + inflate, self.length_rear + inflate, self.width / 2.0 + inflate
        local = [(f, h), (-r, h), (-r, -h), (f, -h)]
        c, s = math.cos(pose.theta), math.sin(pose.theta)
        return [(pose.x + c * u - s * v, pose.y + s * u + c * v) for u, v in local]


@dataclass(frozen=True)
class OdometryErrorModel:
    """Odometry errors. ``scale_error``: fractional error of the measured distance (0.01 reads
    1 % long); ``drift_deg_per_m``: systematic heading drift per metre travelled; ``noise``:
    standard deviation of a random per-step error as a fraction of the step's motion."""

    scale_error: float = 0.0
    drift_deg_per_m: float = 0.0
    noise: float = 0.0

    @property
    def is_perfect(self) -> bool:
        """True when odometry equals the true motion."""
        return self.scale_error == 0.0 and self.drift_deg_per_m == 0.0 and self.noise == 0.0


@dataclass
class BumperState:
    """Pressed bumper segments as bit masks, bit i = segment i from the left."""

    front: int = 0
    rear: int = 0


class P3atBody:
    """The robot body in the world. Velocities in m/s and rad/s, poses in metres/radians."""

    def __init__(self, queries: WorldQueries, start: Pose2D, geometry: P3atGeometry | None = None,
                 odometry_errors: OdometryErrorModel | None = None, rng: random.Random | None = None) -> None:
        self.queries = queries
        self.geometry = geometry or P3atGeometry()
        self.odometry_errors = odometry_errors or OdometryErrorModel()
        self.rng = rng or random.Random(0)
        self.pose = start
        self.odometry = Pose2D(0.0, 0.0, 0.0)
        self.v = 0.0
        self.w = 0.0
        self.stalled = False
        self.bumpers = BumperState()
        self.left_travel = 0.0    # metres each wheel has rolled (encoder ground truth)
        self.right_travel = 0.0
        self.collisions = 0
        overlap = self.queries.footprint_contacts(self.geometry.footprint(start), start.x, start.y)
        if overlap:
            obj = queries.world.objects[overlap[0].object_id]
            where = f" (line {obj.line})" if obj.line else ""
            raise ValueError(f"robot start pose ({start.x:.3f}, {start.y:.3f}) overlaps "
                             f"{obj.kind} {obj.name or obj.id}{where}")
        self._update_bumpers()

    def reset_odometry(self, pose: Pose2D | None = None) -> None:
        """Set the odometry pose (ARCOS SETO, and on OPEN)."""
        self.odometry = pose or Pose2D(0.0, 0.0, 0.0)

    def wheel_speeds(self) -> tuple[float, float]:
        """Actual left and right wheel speeds, m/s."""
        return wheel_speeds(self.v, self.w, self.geometry.half_track)

    def step(self, dt: float, v_cmd: float, w_cmd: float) -> bool:
        """Advance one physics step with the commanded velocities. Returns True if an obstacle
        blocked the motion (the body then stops and reports a stall)."""
        blocked = False
        frac = 1.0
        if v_cmd != 0.0 or w_cmd != 0.0:
            candidate = integrate_arc(self.pose, v_cmd, w_cmd, dt)
            if self._collides(candidate):
                blocked = True
                frac = self._free_fraction(v_cmd, w_cmd, dt)
                candidate = integrate_arc(self.pose, v_cmd, w_cmd, frac * dt)
            self._advance_odometry(v_cmd * frac * dt, w_cmd * frac * dt)
            self.pose = candidate
            lw, rw = wheel_speeds(v_cmd, w_cmd, self.geometry.half_track)
            self.left_travel += lw * frac * dt
            self.right_travel += rw * frac * dt
        if blocked:
            self.collisions += 1
            self.v = self.w = 0.0
            self.stalled = True
        else:
            self.v, self.w = v_cmd, w_cmd
            self.stalled = False
        self._update_bumpers()
        return blocked

    # ------------------------------------------------------------------ internals

    def _collides(self, pose: Pose2D) -> bool:
        return bool(self.queries.footprint_contacts(self.geometry.footprint(pose), pose.x, pose.y))

    def _free_fraction(self, v: float, w: float, dt: float) -> float:
        lo, hi = 0.0, 1.0
        for _ in range(10):              # resolves the contact to dt*v/1024 (< 1 mm at 1.2 m/s, 5 ms)
            mid = (lo + hi) / 2.0
            if self._collides(integrate_arc(self.pose, v, w, mid * dt)):
                hi = mid
            else:
                lo = mid
        return lo

    def _advance_odometry(self, ds: float, dth: float) -> None:
        e = self.odometry_errors
        if not e.is_perfect:
            ds_meas = ds * (1.0 + e.scale_error)
            dth_meas = dth + math.radians(e.drift_deg_per_m) * abs(ds)
            if e.noise > 0.0:
                ds_meas += self.rng.gauss(0.0, e.noise * abs(ds))
                dth_meas += self.rng.gauss(0.0, e.noise * (abs(dth) + abs(ds)))
            ds, dth = ds_meas, dth_meas
        o = self.odometry
        mid = o.theta + dth / 2.0        # midpoint rule: exact enough for a 5 ms step
        self.odometry = Pose2D(o.x + ds * math.cos(mid), o.y + ds * math.sin(mid),
                               normalize_angle(o.theta + dth))

    def _update_bumpers(self) -> None:
        g = self.geometry
        contacts = self.queries.footprint_contacts(g.footprint(self.pose, g.contact_margin), self.pose.x, self.pose.y)
        front = rear = 0
        for c in contacts:
            phi = math.degrees(normalize_angle(math.atan2(c.y - self.pose.y, c.x - self.pose.x) - self.pose.theta))
            if abs(phi) <= BUMPER_HALF_SPAN_DEG:
                front |= 1 << _nearest_segment(phi)
            elif abs(phi) >= 180.0 - BUMPER_HALF_SPAN_DEG:
                rear |= 1 << _nearest_segment(math.degrees(normalize_angle(math.radians(phi - 180.0))))
        self.bumpers = BumperState(front, rear)


def _nearest_segment(phi_deg: float) -> int:
    return min(range(len(BUMPER_CENTRES_DEG)), key=lambda i: abs(phi_deg - BUMPER_CENTRES_DEG[i]))
