"""Shared fixtures: small CARMEN logs written by the tests, and the reference data directory."""

from __future__ import annotations

import math
from pathlib import Path

import pytest

REPO = Path(__file__).resolve().parents[2]
SHARED_CARMEN = REPO.parent / "shared" / "data" / "carmen"


def flaser_line(ranges, laser_pose, odom, ts, logger_ts=None) -> str:
    fields = ["FLASER", str(len(ranges))] + [f"{r:.3f}" for r in ranges]
    fields += [f"{v:.6f}" for v in (*laser_pose, *odom)]
    fields += [f"{ts:.6f}", "host", f"{(logger_ts if logger_ts is not None else ts):.6f}"]
    return " ".join(fields)


def robotlaser_line(ranges, laser_pose, robot_pose, ts, start=-math.pi / 2, fov=math.pi,
                    res=math.radians(0.5), max_range=81.9) -> str:
    fields = ["ROBOTLASER1", "0", f"{start:.6f}", f"{fov:.6f}", f"{res:.9f}", f"{max_range}", "0.01", "0",
              str(len(ranges))] + [f"{r:.3f}" for r in ranges] + ["0"]
    fields += [f"{v:.6f}" for v in (*laser_pose, *robot_pose)]
    fields += ["0.3", "0.1", "0.5", "0.2", "0.0", f"{ts:.6f}", "host", f"{ts:.6f}"]
    return " ".join(fields)


def wall_ranges(n=361, d=2.0, step=math.radians(0.5)):
    """A wall d metres ahead: r = d / cos(angle), capped at 81.91 (no return) beyond 20 m."""
    out = []
    for i in range(n):
        a = -math.pi / 2 + i * step
        c = math.cos(a)
        r = d / c if c > 1e-9 else 81.91
        out.append(81.91 if r > 20 else r)
    return out


@pytest.fixture
def carmen_log(tmp_path) -> Path:
    """Five FLASER scans 0.2 s apart, driving along x, plus PARAM, ODOM and a malformed line."""
    lines = ["# CARMEN log", "PARAM robot_frontlaser_offset 0.25 100.0 host 100.0"]
    for k in range(5):
        x = 0.1 * k
        lines.append("ODOM 0 0 0 0 0 0 100.0 host 100.0")
        lines.append(flaser_line(wall_ranges(), (x + 0.25, 0.0, 0.0), (x, 0.0, 0.0), 100.0 + 0.2 * k))
    lines.insert(4, "FLASER 361 1.0 2.0")  # cut short
    path = tmp_path / "run.log"
    path.write_text("\n".join(lines) + "\n")
    return path


@pytest.fixture
def shared_carmen() -> Path:
    if not SHARED_CARMEN.is_dir():
        pytest.skip(f"reference data {SHARED_CARMEN} is absent (a clone without ../shared)")
    return SHARED_CARMEN
