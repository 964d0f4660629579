"""``plot``: pictures of recordings.

- ``plot scan FILE OUT.png [--index N]``: one scan of an MCAP recording or a CARMEN log (plain or
  gzip) like the paper's Figures 2 and 3: the range image with its breakpoints (green: first reading
  of a segment, red: last) and the detected objects, the second derivative of the ranges with the
  same breakpoints (a spike that runs off the axis keeps its breakpoint, drawn as a triangle at the
  edge), and the scan's points seen from above with the segments coloured and the fitted circles.
  Breakpoints, segments and objects come from the Java detector (``robot.jar detect``, the reference)
  when a robot.jar and java are found (``--detector auto``, the default); otherwise the breakpoints
  are computed here in numpy (tools/breakpoints.py, the paper's Euclidean rule) and no objects are
  drawn. Readings without a distance are marked along the top of the range image, never at 0.
- ``plot run FILE.mcap OUT.png``: a top view of a run: the scans' points placed with the recorded
  poses (every ``--every``-th scan), the trajectory, the detected objects (objects/vectors in the world
  frame) and the landmarks.
"""

from __future__ import annotations

import argparse
import json
import math
import os
import shutil
import subprocess
import sys
from dataclasses import dataclass, field
from pathlib import Path

import matplotlib

matplotlib.use("Agg")  # files only, no display
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

from . import breakpoints, carmen, foxglove, recording  # noqa: E402

MCAP_MAGIC = b"\x89MCAP0\r\n"
REPO = Path(__file__).resolve().parents[1]


def add_arguments(p: argparse.ArgumentParser):
    sub = p.add_subparsers(dest="what", required=True)
    s = sub.add_parser("scan", help="one scan with its second derivative and breakpoints")
    s.add_argument("file", type=Path)
    s.add_argument("out", type=Path, help="PNG to write")
    s.add_argument("--index", type=int, default=0, help="which scan (0 = first; negative counts from the end)")
    s.add_argument("--topic", default=None, help="scan topic (default: the file's laser-scan topic)")
    s.add_argument("--lambda-deg", type=float, default=10.0, help="ABD incidence angle lambda, deg")
    s.add_argument("--sigma-r-m", type=float, default=None,
                   help="range noise sigma_r, m (default: the Java detector's range-accuracy model; numpy: 0.005)")
    s.add_argument("--breakpoints", choices=("euclidean", "second_derivative"), default="euclidean",
                   help="the Java detector's breakpoint rule (default euclidean)")
    s.add_argument("--detector", choices=("auto", "java", "numpy"), default="auto",
                   help="where breakpoints and objects come from: java = robot.jar detect (the reference), "
                        "numpy = breakpoints only, auto = java when robot.jar and java are found (default)")
    s.add_argument("--robot-jar", type=Path, default=None,
                   help="robot.jar to run (default: $ROBOT_JAR, else robot.jar in the repository root)")
    r = sub.add_parser("run", help="top view: trajectory, scans, objects, landmarks")
    r.add_argument("file", type=Path)
    r.add_argument("out", type=Path, help="PNG to write")
    r.add_argument("--every", type=int, default=10, help="draw the points of every N-th scan (0: none)")
    r.add_argument("--pose-topic", default="robot/pose")


@dataclass
class Detection:
    """What a detector made of one scan: breakpoint indices, [first, last] segments and objects (laser
    frame: x_m, y_m, radius_m, first_beam, last_beam, partly_hidden)."""

    breakpoints: list[int]
    segments: list[tuple[int, int]]
    objects: list[dict] = field(default_factory=list)
    source: str = "numpy"


def numpy_detection(scan: foxglove.Scan, lambda_deg: float = 10.0, sigma_r_m: float = 0.005) -> Detection:
    """The paper's Euclidean breakpoints computed in numpy, for display when no robot.jar is at hand."""
    n = len(scan.ranges_mm)
    r = np.array(scan.ranges_mm, dtype=float) / 1000.0
    valid = np.array([scan.valid(i) for i in range(n)])
    brk = breakpoints.adaptive_breaks(r, valid, scan.angle_step, lambda_deg, sigma_r_m)
    segs = breakpoints.segments(valid, brk)
    points = sorted({i for a, b in segs for i in (a, b)})
    return Detection(points, segs, [], "numpy")


def _edge_clipped(values: np.ndarray, lim: float) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """Values inside [-lim, lim] stay; those outside (a jump's spike) are put on the edge they cross.
    Returns (plotted value, inside mask, above mask)."""
    v = np.nan_to_num(values)
    inside = np.abs(v) <= lim
    edge = 0.96 * lim  # just inside the axis, so the marker is drawn whole
    return np.where(inside, v, np.clip(v, -edge, edge)), inside, v > lim


def scan_figure(scan: foxglove.Scan, lambda_deg: float = 10.0, sigma_r_m: float = 0.005, title: str = "",
                detection: Detection | None = None):
    """The paper's Figures 2 and 3 for one scan; returns (figure, segments)."""
    det = detection or numpy_detection(scan, lambda_deg, sigma_r_m)
    segs = det.segments
    n = len(scan.ranges_mm)
    r = np.array(scan.ranges_mm, dtype=float) / 1000.0
    valid = np.array([scan.valid(i) for i in range(n)])
    idx = np.arange(n)
    d2 = breakpoints.second_derivative(r, valid)
    starts = np.array([a for a, _ in segs], dtype=int)
    ends = np.array([b for _, b in segs], dtype=int)

    fig, (ax1, ax2, ax3) = plt.subplots(3, 1, figsize=(10, 12), gridspec_kw={"height_ratios": [1, 1, 1.4]})
    rr = np.where(valid, r, np.nan)
    ax1.plot(idx, rr, "k-", lw=0.8, label="range")
    if (~valid).any():
        # no distance is not a distance of 0: mark those readings along the top edge, in axes coordinates
        ax1.plot(idx[~valid], np.full((~valid).sum(), 0.98), "|", color="0.55", ms=6,
                 transform=ax1.get_xaxis_transform(), label="no distance")
    ax1.plot(starts, rr[starts], "o", color="green", ms=4, label="segment start")
    ax1.plot(ends, rr[ends], "o", color="red", ms=4, label="segment end")
    for k, o in enumerate(det.objects):
        a, b = int(o["first_beam"]), int(o["last_beam"])
        ax1.axvspan(a - 0.5, b + 0.5, color="orange", alpha=0.3,
                    label="detected object" if k == 0 else None)
    ax1.set_ylabel("range (m)")
    ax1.set_title(title or f"scan {scan.scan_counter}: {n} readings, {len(segs)} segments")
    ax1.legend(loc="upper right", fontsize=8)

    ax2.axhline(0, color="0.8", lw=0.5)
    ax2.plot(idx, d2, "b-", lw=0.8, label="second derivative r[i+1] + r[i-1] - 2 r[i]")
    finite = d2[np.isfinite(d2)]
    lim = max(0.05, float(np.percentile(np.abs(finite), 98)) * 1.5) if finite.size else 0.05
    ax2.set_ylim(-lim, lim)  # a jump's spike runs off the edge, as in the paper's Figure 3
    for marks, colour in ((starts, "green"), (ends, "red")):
        if marks.size == 0:
            continue
        shown, inside, above = _edge_clipped(d2[marks], lim)
        ax2.plot(marks[inside], shown[inside], "o", color=colour, ms=4)
        ax2.plot(marks[~inside & above], shown[~inside & above], "^", color=colour, ms=6)
        ax2.plot(marks[~inside & ~above], shown[~inside & ~above], "v", color=colour, ms=6)
    ax2.set_xlabel("reading index")
    ax2.set_ylabel("second derivative (m)")
    ax2.legend(loc="upper right", fontsize=8)

    ang = np.array([scan.angle(i) for i in range(n)])
    x, y = r * np.cos(ang), r * np.sin(ang)
    colours = plt.cm.tab10(np.arange(max(len(segs), 1)) % 10)
    for k, (a, b) in enumerate(segs):
        ax3.plot(x[a:b + 1], y[a:b + 1], ".", color=colours[k], ms=3)
    for k, o in enumerate(det.objects):
        ax3.add_patch(plt.Circle((o["x_m"], o["y_m"]), o["radius_m"], fill=False, color="orange", lw=1.5,
                                 ls="--" if o.get("partly_hidden") else "-",
                                 label="detected object" if k == 0 else None))
    ax3.plot([0], [0], "k^", ms=8)
    ax3.set_aspect("equal")
    ax3.set_xlabel("x (m, forward)")
    ax3.set_ylabel("y (m, left)")
    if det.objects:
        ax3.legend(loc="upper right", fontsize=8)
    ax3.text(0.01, 0.01, f"breakpoints and objects: {det.source}", transform=ax3.transAxes, fontsize=7,
             color="0.4")
    fig.tight_layout()
    return fig, segs


def is_mcap(path: Path) -> bool:
    with open(path, "rb") as f:
        return f.read(len(MCAP_MAGIC)) == MCAP_MAGIC


def carmen_scans(path: Path, no_return_m: float = 81.9) -> list[tuple[int, foxglove.Scan]]:
    """(line, scan) of every FLASER and ROBOTLASER1 message of a CARMEN log, in file order (as the
    Java reader reads them). Readings at or beyond the no-return range or the laser's maximum, and
    those <= 0, have no distance."""
    log = carmen.read_log(path)
    out = []
    for k, m in enumerate(log.lasers):
        limit = min(m.max_range_m, no_return_m)
        states = ["VALID" if 0 < v < limit else "NO_ECHO" for v in m.ranges_m]
        mm = [int(round(v * 1000)) if st == "VALID" else 0 for v, st in zip(m.ranges_m, states)]
        out.append((m.line, foxglove.Scan(int(round(m.timestamp * 1e9)), m.start_angle, m.angle_step, mm, states,
                                          scan_counter=k, max_range_mm=int(round(limit * 1000)))))
    return out


def find_robot_jar(given: Path | None = None) -> Path | None:
    for candidate in (given, os.environ.get("ROBOT_JAR"), REPO / "robot.jar"):
        if candidate and Path(candidate).is_file():
            return Path(candidate)
    return None


def java_detection(jar: Path, file: Path, index: int, origin_line: int | None, topic: str | None,
                   lambda_deg: float, sigma_r_m: float | None, rule: str) -> Detection:
    """Runs ``robot.jar detect`` over the file and takes scan ``index`` (MCAP) or the scan of CARMEN
    line ``origin_line``."""
    cmd = ["java", "-jar", str(jar), "detect", "--lambda-deg", str(lambda_deg), "--breakpoints", rule]
    if sigma_r_m is not None:
        cmd += ["--sigma-r-m", str(sigma_r_m)]
    if topic:
        cmd += ["--topic", topic]
    cmd.append(str(file))
    r = subprocess.run(cmd, capture_output=True, text=True, timeout=600)
    if r.returncode != 0:
        raise RuntimeError(f"robot.jar detect failed ({r.returncode}): {r.stderr.strip()}")
    for text in r.stdout.splitlines():
        line = json.loads(text)
        origin = line.get("origin", "")
        if origin_line is not None:
            if origin.rsplit(":", 1)[-1] != str(origin_line):
                continue
        elif line["scan"] != index:
            continue
        return Detection(list(line["breakpoints"]), [tuple(s) for s in line["segments"]], list(line["objects"]),
                         "Java detector (robot.jar detect, " + rule + ")")
    raise RuntimeError(f"robot.jar detect reported no scan {index} of {file}")


def _compose(pose: foxglove.Pose, mount: foxglove.Pose | None):
    """World pose of the laser (m, rad) from the robot pose (mm) and the mounting (mm)."""
    x, y, h = pose.x_mm / 1000, pose.y_mm / 1000, pose.heading
    if mount is None:
        return x, y, h
    c, s = math.cos(h), math.sin(h)
    mx, my = mount.x_mm / 1000, mount.y_mm / 1000
    return x + c * mx - s * my, y + s * mx + c * my, h + mount.heading


def run_figure(run: recording.Run, every: int = 10, title: str = ""):
    fig, ax = plt.subplots(figsize=(10, 10))
    pose_times = np.array([t for t, _ in run.poses], dtype=np.int64)
    if every > 0 and run.poses:
        for k, (t, scan) in enumerate(run.scans[::every]):
            i = int(np.searchsorted(pose_times, t, side="right")) - 1
            if i < 0:
                continue
            lx, ly, lh = _compose(run.poses[i][1], run.laser_mount)
            n = len(scan.ranges_mm)
            keep = [j for j in range(n) if scan.valid(j)]
            r = np.array([scan.ranges_mm[j] for j in keep]) / 1000.0
            a = np.array([scan.angle(j) for j in keep]) + lh
            ax.plot(lx + r * np.cos(a), ly + r * np.sin(a), ".", color="0.7", ms=1,
                    label="scan points" if k == 0 else None)
    if run.poses:
        xs = [p.x_mm / 1000 for _, p in run.poses]
        ys = [p.y_mm / 1000 for _, p in run.poses]
        ax.plot(xs, ys, "b-", lw=1.2, label="trajectory")
        ax.plot(xs[:1], ys[:1], "go", label="start")
        ax.plot(xs[-1:], ys[-1:], "rs", label="end")
    first = True
    for _, cylinders in run.objects:
        for c in cylinders:
            if c.frame_id != "world":
                continue
            ax.add_patch(plt.Circle((c.x_m, c.y_m), c.radius_m, color="orange", alpha=0.25,
                                    label="detected objects" if first else None))
            first = False
    for i, (name, (x, y, radius)) in enumerate(run.landmarks.items()):
        ax.plot([x], [y], "*", color="purple", ms=14, label="landmarks" if i == 0 else None)
        ax.annotate(name, (x, y), textcoords="offset points", xytext=(6, 6), fontsize=8)
    ax.set_aspect("equal")
    ax.set_xlabel("x (m, world)")
    ax.set_ylabel("y (m, world)")
    ax.set_title(title or f"{len(run.scans)} scans, {len(run.poses)} poses, {len(run.landmarks)} landmarks")
    ax.legend(loc="best", fontsize=8)
    ax.autoscale_view()
    fig.tight_layout()
    return fig


def main(args: argparse.Namespace) -> int:
    try:
        if args.what == "scan":
            mcap = is_mcap(args.file)
            if mcap:
                scans = [(None, scan) for _, scan in recording.iter_scans(args.file, args.topic)]
            else:
                if args.topic:
                    print(f"plot: {args.file} is a CARMEN log: it has no topics", file=sys.stderr)
                    return 1
                scans = carmen_scans(args.file)
            if not scans:
                print(f"plot: {args.file} has no laser scans", file=sys.stderr)
                return 1
            if not -len(scans) <= args.index < len(scans):
                print(f"plot: --index {args.index} is outside 0..{len(scans) - 1}", file=sys.stderr)
                return 1
            index = args.index % len(scans)
            line, scan = scans[index]
            detection = None
            jar = find_robot_jar(args.robot_jar)
            if args.detector == "java" or (args.detector == "auto" and jar and shutil.which("java")):
                if jar is None:
                    print("plot: --detector java needs a robot.jar (build it: mvn -q -DskipTests package, or "
                          "--robot-jar / $ROBOT_JAR)", file=sys.stderr)
                    return 1
                detection = java_detection(jar, args.file, index, line, args.topic, args.lambda_deg, args.sigma_r_m,
                                           args.breakpoints)
            else:
                if args.breakpoints != "euclidean":
                    print("plot: the numpy breakpoints know only the euclidean rule; use --detector java",
                          file=sys.stderr)
                    return 1
                if args.detector == "auto":
                    print("plot: no robot.jar or java: breakpoints from numpy, no objects", file=sys.stderr)
            where = f"line {line}" if line is not None else f"scan {index} of {len(scans)}"
            fig, segs = scan_figure(scan, args.lambda_deg, args.sigma_r_m if args.sigma_r_m is not None else 0.005,
                                    f"{args.file.name}, {where}", detection)
            fig.savefig(args.out, dpi=100)
            objects = len(detection.objects) if detection else 0
            print(f"{args.out}: {where}, {len(segs)} segments, {objects} objects")
        else:
            run = recording.read_run(args.file, pose_topic=args.pose_topic)
            if not run.scans and not run.poses:
                print(f"plot: {args.file} has neither scans nor poses", file=sys.stderr)
                return 1
            fig = run_figure(run, args.every, args.file.name)
            fig.savefig(args.out, dpi=100)
            print(f"{args.out}: {len(run.scans)} scans, {len(run.poses)} poses, {len(run.objects)} object updates,"
                  f" {len(run.landmarks)} landmarks")
    except (OSError, ValueError, RuntimeError, subprocess.SubprocessError) as e:
        print(f"plot: {e}", file=sys.stderr)
        return 1
    return 0
