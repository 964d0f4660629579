"""``import-carmen``: CARMEN laser logs (FLASER, ROBOTLASER1) to an MCAP recording with poses.

Writes ``laser/scan`` (foxglove.LaserScan, frame ``laser``), ``robot/pose`` (world -> base_link, the
log's corrected pose), ``robot/odometry`` (odom -> odometry_base_link, the raw odometry of FLASER
lines), ``transforms/laser`` (base_link -> laser: ``robot_frontlaser_offset`` for FLASER, the
difference of the two poses for ROBOTLASER1), and metadata ``carmen_import`` and ``carmen_params``.

Readings: r >= ``--no-return-m`` (default 81.9, SICK's 81.91 m "no return") are NO_ECHO, r <= 0 are
INVALID, r above the laser's maximum range (80 m for FLASER, the line's own for ROBOTLASER1) TOO_FAR.

Timing: many published logs have timestamps rounded to 6 digits (1.13486e+09), useless for timing.
``--timing auto`` (default) uses the ipc timestamps when they strictly increase and otherwise spaces
the scans at ``--rate`` Hz from the first timestamp; ``log`` and ``rate`` force either.
"""

from __future__ import annotations

import argparse
import math
import sys
from pathlib import Path

from . import carmen, foxglove
from .recording import RecordingWriter

NS = 1_000_000_000


def add_arguments(p: argparse.ArgumentParser):
    p.add_argument("log", type=Path, help="CARMEN log (.log or .log.gz)")
    p.add_argument("out", type=Path, help="MCAP file to write")
    p.add_argument("--kind", choices=("FLASER", "ROBOTLASER1", "auto"), default="auto",
                   help="laser message type to import (auto: ROBOTLASER1 if present, else FLASER)")
    p.add_argument("--timing", choices=("auto", "log", "rate"), default="auto",
                   help="log times from the ipc timestamps (log), from --rate (rate), or log when usable (auto)")
    p.add_argument("--rate", type=float, default=4.5,
                   help="scan rate for synthesised times, Hz (default 4.5: an LMS200 at 38400 Bd)")
    p.add_argument("--no-return-m", type=float, default=81.9,
                   help="ranges at or above this are 'no return' (NO_ECHO), m (default 81.9)")
    p.add_argument("--limit", type=int, default=0, help="import at most this many scans (0: all)")
    p.add_argument("--compression", choices=("zstd", "lz4", "none"), default="zstd")


def usable_log_times(lasers: list[carmen.LaserMessage]) -> bool:
    times = [m.timestamp for m in lasers]
    return len(times) > 0 and all(b > a for a, b in zip(times, times[1:])) and times[0] >= 0


def range_states(ranges_m, max_range_m: float, no_return_m: float) -> tuple[list[int], list[str]]:
    mm, states = [], []
    for r in ranges_m:
        if not math.isfinite(r) or r <= 0:
            states.append("INVALID")
        elif r >= no_return_m:
            states.append("NO_ECHO")
        elif r > max_range_m:
            states.append("TOO_FAR")
        else:
            states.append("VALID")
        mm.append(int(round(r * 1000)) if states[-1] == "VALID" else 0)
    return mm, states


def robot_and_mount(m: carmen.LaserMessage, front_offset_m: float):
    """(robot pose in the world, laser pose on the robot), both as foxglove.Pose (mm, rad)."""
    lx, ly, lth = m.laser_pose
    if m.robot_pose is not None:
        rx, ry, rth = m.robot_pose
        dx, dy = lx - rx, ly - ry
        c, s = math.cos(-rth), math.sin(-rth)
        mount = foxglove.Pose((c * dx - s * dy) * 1000, (s * dx + c * dy) * 1000,
                              math.atan2(math.sin(lth - rth), math.cos(lth - rth)))
        return foxglove.Pose(rx * 1000, ry * 1000, rth), mount
    robot = foxglove.Pose((lx - front_offset_m * math.cos(lth)) * 1000, (ly - front_offset_m * math.sin(lth)) * 1000,
                          lth)
    return robot, foxglove.Pose(front_offset_m * 1000, 0, 0)


def convert(log_path: Path, out: Path, kind: str = "auto", timing: str = "auto", rate: float = 4.5,
            no_return_m: float = 81.9, limit: int = 0, compression: str = "zstd", progress=None) -> dict:
    """Converts a log; returns a summary (scans, poses, malformed lines, timing used)."""
    log = carmen.read_log(log_path)
    if kind == "auto":
        kind = "ROBOTLASER1" if any(m.kind == "ROBOTLASER1" for m in log.lasers) else "FLASER"
    lasers = [m for m in log.lasers if m.kind == kind]
    if limit > 0:
        lasers = lasers[:limit]
    if not lasers:
        raise ValueError(f"{log_path}: no {kind} messages ({log.lines} lines read)")
    if timing == "log" and not usable_log_times(lasers):
        raise ValueError(f"{log_path}: the {kind} timestamps do not strictly increase (rounded?); use --timing rate")
    use_log = timing == "log" or (timing == "auto" and usable_log_times(lasers))
    if not rate > 0:
        raise ValueError("--rate must be positive")
    base = max(0, int(round(lasers[0].timestamp * NS)))
    front_offset = float(log.params.get("robot_frontlaser_offset", 0) or 0)
    mounted = False
    with RecordingWriter(out, compression, library="robot tools import-carmen") as w:
        for k, m in enumerate(lasers):
            t = int(round(m.timestamp * NS)) if use_log else base + int(round(k * NS / rate))
            robot, mount = robot_and_mount(m, front_offset)
            if not mounted:
                w.transform("transforms/laser", t, foxglove.Transform(t, "base_link", "laser", mount))
                mounted = True
            w.transform("robot/pose", t, foxglove.Transform(t, "world", "base_link", robot))
            if m.odometry is not None:
                ox, oy, oth = m.odometry
                w.transform("robot/odometry", t, foxglove.Transform(t, "odom", "odometry_base_link",
                                                                     foxglove.Pose(ox * 1000, oy * 1000, oth)))
            mm, states = range_states(m.ranges_m, m.max_range_m, no_return_m)
            w.scan("laser/scan", t, foxglove.Scan(t, m.start_angle, m.angle_step, mm, states, "laser", k,
                                                  int(round(min(m.max_range_m, no_return_m) * 1000))))
            if progress is not None and (k % 200 == 0 or k == len(lasers) - 1):
                progress(k + 1, len(lasers))
        summary = {"source": str(log_path), "kind": kind, "scans": len(lasers), "lines": log.lines,
                   "malformed_lines": len(log.malformed),
                   "timing": "log timestamps" if use_log else f"synthesised at {rate} Hz",
                   "front_laser_offset_m": front_offset}
        w.metadata("carmen_import", summary)
        if log.params:
            w.metadata("carmen_params", log.params)
    summary["malformed"] = log.malformed
    return summary


def main(args: argparse.Namespace) -> int:
    def progress(done, total):
        print(f"\rimport-carmen: {done}/{total} scans", end="", file=sys.stderr, flush=True)

    try:
        summary = convert(args.log, args.out, args.kind, args.timing, args.rate, args.no_return_m, args.limit,
                          args.compression, progress)
    except (OSError, ValueError) as e:
        print(f"import-carmen: {e}", file=sys.stderr)
        return 1
    print(file=sys.stderr)
    for line, why in summary["malformed"][:10]:
        print(f"import-carmen: {args.log}:{line}: skipped: {why}", file=sys.stderr)
    if len(summary["malformed"]) > 10:
        print(f"import-carmen: ... and {len(summary['malformed']) - 10} more malformed lines", file=sys.stderr)
    print(f"{args.out}: {summary['scans']} {summary['kind']} scans with poses ({summary['timing']};"
          f" {summary['malformed_lines']} malformed lines skipped)")
    return 0
