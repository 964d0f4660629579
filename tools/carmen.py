"""Reading CARMEN log files (laser messages and poses), as the CARMEN logger writes them.

One message per line: ``NAME fields... ipc_timestamp ipc_hostname logger_timestamp``. Laser lines:

- ``FLASER n r1..rn x y theta odom_x odom_y odom_theta ts host logger_ts`` (also ``RLASER``): ``x y
  theta`` is the laser's pose in the world frame (SLAM-corrected in "corrected" logs), ``odom_*`` the
  raw odometry. The beam geometry is not stored; CARMEN's own guess is used: start -90 deg, 181/361
  readings over 180 deg, 180 over 179 deg, 360 over 179.5 deg, 401 over 100 deg, 400 over 99.75 deg,
  otherwise 180 deg.
- ``ROBOTLASER1 type start fov res max_range accuracy remission_mode n r1..rn n_rem rem...
  laser_x laser_y laser_theta robot_x robot_y robot_theta tv rv fwd_safety side_safety turn_axis ts
  host logger_ts``: explicit geometry and both poses.

``PARAM name value`` lines give e.g. ``robot_frontlaser_offset`` (laser position ahead of the robot
centre, m). Other lines are ignored. Gzip-compressed files (``.gz``) are read directly.
"""

from __future__ import annotations

import gzip
import math
from dataclasses import dataclass
from pathlib import Path
from typing import Iterator


class MalformedLine(ValueError):
    """A laser line whose fields do not fit its message type."""


@dataclass
class LaserMessage:
    """One laser reading of a CARMEN log. Ranges in m, angles in rad, poses (x m, y m, theta rad)."""

    kind: str
    line: int
    start_angle: float
    angle_step: float
    max_range_m: float
    ranges_m: list[float]
    laser_pose: tuple[float, float, float]
    robot_pose: tuple[float, float, float] | None
    odometry: tuple[float, float, float] | None
    timestamp: float
    logger_timestamp: float


def guess_geometry(n: int) -> tuple[float, float]:
    """CARMEN's guess of (start angle, angle step) for an FLASER line with n readings."""
    fov_deg = {181: 180.0, 361: 180.0, 180: 179.0, 360: 179.5, 401: 100.0, 400: 99.75}.get(n, 180.0)
    step_deg = {180: 1.0, 181: 1.0, 360: 0.5, 361: 0.5, 400: 0.25, 401: 0.25}.get(n)
    if step_deg is None:
        step_deg = fov_deg / (n - 1) if n > 1 else 1.0
    return -math.pi / 2, math.radians(step_deg)


def _floats(fields: list[str], start: int, count: int, what: str) -> list[float]:
    if start + count > len(fields):
        raise MalformedLine(f"{what}: expected {count} values at field {start}, the line has {len(fields)} fields")
    try:
        return [float(x) for x in fields[start:start + count]]
    except ValueError as e:
        raise MalformedLine(f"{what}: {e}") from None


def _count(fields: list[str], i: int, what: str) -> int:
    try:
        n = int(fields[i])
    except (IndexError, ValueError):
        raise MalformedLine(f"{what}: field {i} is not a reading count") from None
    if n < 0 or n > 100_000:
        raise MalformedLine(f"{what}: implausible reading count {n}")
    return n


def parse_flaser(fields: list[str], line: int) -> LaserMessage:
    kind = fields[0]
    n = _count(fields, 1, kind)
    ranges = _floats(fields, 2, n, kind + " ranges")
    rest = _floats(fields, 2 + n, 6, kind + " poses")
    if len(fields) < 2 + n + 6 + 3:
        raise MalformedLine(f"{kind}: missing timestamps")
    ts = _floats(fields, 2 + n + 6, 1, kind + " timestamp")[0]
    logger_ts = _floats(fields, len(fields) - 1, 1, kind + " logger timestamp")[0]
    start, step = guess_geometry(n)
    return LaserMessage(kind, line, start, step, 80.0, ranges, tuple(rest[0:3]), None, tuple(rest[3:6]), ts,
                        logger_ts)


def parse_robotlaser(fields: list[str], line: int) -> LaserMessage:
    kind = fields[0]
    head = _floats(fields, 1, 7, kind + " geometry")
    start, fov, res, max_range = head[1], head[2], head[3], head[4]
    n = _count(fields, 8, kind)
    ranges = _floats(fields, 9, n, kind + " ranges")
    n_rem = _count(fields, 9 + n, kind + " remissions")
    at = 10 + n + n_rem
    poses = _floats(fields, at, 6, kind + " poses")
    tail = _floats(fields, at + 6, 5, kind + " velocities and safety fields")
    del tail
    if len(fields) < at + 11 + 3:
        raise MalformedLine(f"{kind}: missing timestamps")
    ts = _floats(fields, at + 11, 1, kind + " timestamp")[0]
    logger_ts = _floats(fields, len(fields) - 1, 1, kind + " logger timestamp")[0]
    if not res > 0:
        res = fov / (n - 1) if n > 1 else math.radians(1)
    return LaserMessage(kind, line, start, res, max_range, ranges, tuple(poses[0:3]), tuple(poses[3:6]), None, ts,
                        logger_ts)


PARSERS = {"FLASER": parse_flaser, "RLASER": parse_flaser, "ROBOTLASER1": parse_robotlaser,
           "ROBOTLASER2": parse_robotlaser}


@dataclass
class CarmenLog:
    """What a log holds: laser messages in file order, PARAM values and the lines that were skipped."""

    lasers: list[LaserMessage]
    params: dict[str, str]
    malformed: list[tuple[int, str]]
    lines: int


def open_text(path: Path):
    path = Path(path)
    if path.suffix == ".gz":
        return gzip.open(path, "rt", encoding="utf-8", errors="replace")
    return open(path, encoding="utf-8", errors="replace")


def iter_lines(path: Path) -> Iterator[tuple[int, list[str]]]:
    with open_text(path) as f:
        for number, text in enumerate(f, start=1):
            fields = text.split()
            if fields and not fields[0].startswith("#"):
                yield number, fields


def read_log(path: Path, kinds: tuple[str, ...] = ("FLASER", "ROBOTLASER1")) -> CarmenLog:
    """Reads every laser message of the given kinds; malformed laser lines are collected, not fatal."""
    lasers, params, malformed = [], {}, []
    lines = 0
    for number, fields in iter_lines(path):
        lines = number
        name = fields[0]
        if name == "PARAM" and len(fields) >= 3:
            params[fields[1]] = fields[2]
        elif name in kinds and name in PARSERS:
            try:
                lasers.append(PARSERS[name](fields, number))
            except MalformedLine as e:
                malformed.append((number, str(e)))
    return CarmenLog(lasers, params, malformed, lines)
