"""``plot``: pictures of recordings.

- ``plot scan FILE.mcap OUT.png [--index N]``: one scan like the paper's Figures 2 and 3: the range
  image with its breakpoints (green: first reading of a segment, red: last), the second derivative of
  the ranges with the same breakpoints, and the scan's points seen from above with the segments
  coloured. The breakpoints are computed here in numpy (tools/breakpoints.py) for display; the Java
  detector is the reference.
- ``plot run FILE.mcap OUT.png``: a top view of a run: the scans' points placed with the recorded
  poses (every ``--every``-th scan), the trajectory, the detected objects (objects/vectors in the world
  or map frame) and the landmarks. With a localiser in the run (``localiser/pose``) the scans are placed
  with its corrected poses over its map (``localiser/map``), and the odometry is drawn dashed.
"""

from __future__ import annotations

import argparse
import math
import sys
from pathlib import Path

import matplotlib

matplotlib.use("Agg")  # files only, no display
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

from . import breakpoints, foxglove, recording  # noqa: E402


def add_arguments(p: argparse.ArgumentParser):
    sub = p.add_subparsers(dest="what", required=True)
    s = sub.add_parser("scan", help="one scan with its second derivative and breakpoints")
    s.add_argument("file", type=Path)
    s.add_argument("out", type=Path, help="PNG to write")
    s.add_argument("--index", type=int, default=0, help="which scan (0 = first; negative counts from the end)")
    s.add_argument("--topic", default=None, help="scan topic (default: the file's laser-scan topic)")
    s.add_argument("--lambda-deg", type=float, default=10.0, help="ABD incidence angle lambda, deg")
    s.add_argument("--sigma-r-m", type=float, default=0.005, help="ABD range noise sigma_r, m")
    r = sub.add_parser("run", help="top view: trajectory, scans, objects, landmarks")
    r.add_argument("file", type=Path)
    r.add_argument("out", type=Path, help="PNG to write")
    r.add_argument("--every", type=int, default=10, help="draw the points of every N-th scan (0: none)")
    r.add_argument("--pose-topic", default="robot/pose")


def scan_figure(scan: foxglove.Scan, lambda_deg: float = 10.0, sigma_r_m: float = 0.005, title: str = ""):
    n = len(scan.ranges_mm)
    r = np.array(scan.ranges_mm, dtype=float) / 1000.0
    valid = np.array([scan.valid(i) for i in range(n)])
    idx = np.arange(n)
    d2 = breakpoints.second_derivative(r, valid)
    brk = breakpoints.adaptive_breaks(r, valid, scan.angle_step, lambda_deg, sigma_r_m)
    segs = breakpoints.segments(valid, brk)
    starts = np.array([a for a, _ in segs], dtype=int)
    ends = np.array([b for _, b in segs], dtype=int)

    fig, (ax1, ax2, ax3) = plt.subplots(3, 1, figsize=(10, 12), gridspec_kw={"height_ratios": [1, 1, 1.4]})
    rr = np.where(valid, r, np.nan)
    ax1.plot(idx, rr, "k-", lw=0.8, label="range")
    ax1.plot(idx[~valid], np.zeros((~valid).sum()), "x", color="0.6", ms=3, label="no distance")
    ax1.plot(starts, rr[starts], "o", color="green", ms=4, label="segment start")
    ax1.plot(ends, rr[ends], "o", color="red", ms=4, label="segment end")
    ax1.set_ylabel("range (m)")
    ax1.set_title(title or f"scan {scan.scan_counter}: {n} readings, {len(segs)} segments")
    ax1.legend(loc="upper right", fontsize=8)

    ax2.axhline(0, color="0.8", lw=0.5)
    ax2.plot(idx, d2, "b-", lw=0.8, label="second derivative r[i+1] + r[i-1] - 2 r[i]")
    ax2.plot(starts, np.nan_to_num(d2[starts]), "o", color="green", ms=4)
    ax2.plot(ends, np.nan_to_num(d2[ends]), "o", color="red", ms=4)
    finite = d2[np.isfinite(d2)]
    if finite.size:
        lim = max(0.05, float(np.percentile(np.abs(finite), 98)) * 1.5)
        ax2.set_ylim(-lim, lim)  # a jump's spike runs off the edge, as in the paper's Figure 3
    ax2.set_xlabel("reading index")
    ax2.set_ylabel("second derivative (m)")
    ax2.legend(loc="upper right", fontsize=8)

    ang = np.array([scan.angle(i) for i in range(n)])
    x, y = r * np.cos(ang), r * np.sin(ang)
    colours = plt.cm.tab10(np.arange(max(len(segs), 1)) % 10)
    for k, (a, b) in enumerate(segs):
        ax3.plot(x[a:b + 1], y[a:b + 1], ".", color=colours[k], ms=3)
    ax3.plot([0], [0], "k^", ms=8)
    ax3.set_aspect("equal")
    ax3.set_xlabel("x (m, forward)")
    ax3.set_ylabel("y (m, left)")
    fig.tight_layout()
    return fig, segs


def _compose(pose: foxglove.Pose, mount: foxglove.Pose | None):
    """World pose of the laser (m, rad) from the robot pose (mm) and the mounting (mm)."""
    x, y, h = pose.x_mm / 1000, pose.y_mm / 1000, pose.heading
    if mount is None:
        return x, y, h
    c, s = math.cos(h), math.sin(h)
    mx, my = mount.x_mm / 1000, mount.y_mm / 1000
    return x + c * mx - s * my, y + s * mx + c * my, h + mount.heading


def run_figure(run: recording.Run, every: int = 10, title: str = ""):
    """The top view. With a localiser in the recording the scans are placed with its corrected poses (the pose
    it made of each scan) over its map, and both trajectories are drawn; without one, with the odometry."""
    fig, ax = plt.subplots(figsize=(10, 10))
    if run.grid is not None:
        x0, y0, cell, rows = run.grid
        if rows and rows[0]:
            img = np.array(rows, dtype=float)
            occupied = np.where(img > 50, 1.0, np.nan)
            ax.imshow(occupied, origin="lower", cmap="Greys", vmin=0, vmax=1.6, interpolation="nearest",
                      extent=(x0, x0 + cell * img.shape[1], y0, y0 + cell * img.shape[0]), zorder=0)
            ax.plot([], [], "s", color="0.35", ms=5, label="localiser's map")
    pose_times = np.array([t for t, _ in run.poses], dtype=np.int64)
    localised = bool(run.localised)
    if every > 0 and (run.poses or localised):
        for k, (t, scan) in enumerate(run.scans[::every]):
            pose = run.localised_pose(t, scan.scan_counter) if localised else None
            if pose is None:
                if localised:
                    continue
                i = int(np.searchsorted(pose_times, t, side="right")) - 1
                if i < 0:
                    continue
                pose = run.poses[i][1]
            lx, ly, lh = _compose(pose, run.laser_mount)
            n = len(scan.ranges_mm)
            keep = [j for j in range(n) if scan.valid(j)]
            r = np.array([scan.ranges_mm[j] for j in keep]) / 1000.0
            a = np.array([scan.angle(j) for j in keep]) + lh
            ax.plot(lx + r * np.cos(a), ly + r * np.sin(a), ".", color="0.7", ms=1,
                    label=("scan points (localised poses)" if localised else "scan points") if k == 0 else None)
    if localised:
        xs = [rec["map_pose"]["x_mm"] / 1000 for _, rec in run.localised]
        ys = [rec["map_pose"]["y_mm"] / 1000 for _, rec in run.localised]
        ax.plot(xs, ys, "b-", lw=1.2, label="trajectory (localiser, map frame)")
        ax.plot(xs[:1], ys[:1], "go", label="start")
        ax.plot(xs[-1:], ys[-1:], "rs", label="end")
        if run.poses:
            ax.plot([p.x_mm / 1000 for _, p in run.poses], [p.y_mm / 1000 for _, p in run.poses], "--",
                    color="tab:cyan", lw=0.8, label="odometry")
    elif run.poses:
        xs = [p.x_mm / 1000 for _, p in run.poses]
        ys = [p.y_mm / 1000 for _, p in run.poses]
        ax.plot(xs, ys, "b-", lw=1.2, label="trajectory")
        ax.plot(xs[:1], ys[:1], "go", label="start")
        ax.plot(xs[-1:], ys[-1:], "rs", label="end")
    first = True
    for _, cylinders in run.objects:
        for c in cylinders:
            if c.frame_id not in ("world", "map"):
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
            scans = list(recording.iter_scans(args.file, args.topic))
            if not scans:
                print(f"plot: {args.file} has no laser scans", file=sys.stderr)
                return 1
            if not -len(scans) <= args.index < len(scans):
                print(f"plot: --index {args.index} is outside 0..{len(scans) - 1}", file=sys.stderr)
                return 1
            t, scan = scans[args.index]
            fig, segs = scan_figure(scan, args.lambda_deg, args.sigma_r_m,
                                    f"{args.file.name}, scan {args.index % len(scans)} of {len(scans)}")
            fig.savefig(args.out, dpi=100)
            print(f"{args.out}: scan {args.index % len(scans)}, {len(segs)} segments")
        else:
            run = recording.read_run(args.file, pose_topic=args.pose_topic)
            if not run.scans and not run.poses:
                print(f"plot: {args.file} has neither scans nor poses", file=sys.stderr)
                return 1
            fig = run_figure(run, args.every, args.file.name)
            fig.savefig(args.out, dpi=100)
            print(f"{args.out}: {len(run.scans)} scans, {len(run.poses)} poses, {len(run.objects)} object updates,"
                  f" {len(run.landmarks)} landmarks")
    except (OSError, ValueError, RuntimeError) as e:
        print(f"plot: {e}", file=sys.stderr)
        return 1
    return 0
