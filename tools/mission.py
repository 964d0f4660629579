"""``mission-report``: how a run of the IED mission went, against the emulator's ground truth.

``python -m tools mission-report RECORDING.mcap TRUTH.jsonl`` reads the flight recording of a run
(``java -jar robot.jar CONFIG --record RECORDING.mcap``) and the emulator's truth file
(``python -m sim ... --truth TRUTH.jsonl``), places the landmarks the robot posted in the world
frame (odometry starts at the robot's true start pose), matches them to the world's IED cylinders
and prints one line per IED, the false landmarks, and a summary. Exit code 0 whatever the outcome
(it is a report); 1 when a file cannot be read.
"""

from __future__ import annotations

import argparse
import json
import math
import sys
from pathlib import Path

from . import recording

MATCH_RADIUS_M = 0.5


def add_arguments(p: argparse.ArgumentParser):
    p.add_argument("recording", type=Path, help="flight recording of the run (MCAP)")
    p.add_argument("truth", type=Path, help="the emulator's truth file (JSON lines)")
    p.add_argument("--tag", default="ied", help="world objects to count as targets (default: ied)")


def world_record(truth: Path) -> dict:
    """The first record of a truth file: the world, with the robot's start pose."""
    with open(truth, encoding="utf-8") as f:
        for line in f:
            rec = json.loads(line)
            if rec.get("type") == "world" or "world" in rec:
                return rec
    raise ValueError(f"{truth}: no world record")


def odometry_to_world(start: dict, x: float, y: float) -> tuple[float, float]:
    """Odometry starts at (0, 0, 0) where the robot really starts: rotate and shift by the start pose."""
    c, s = math.cos(start["theta"]), math.sin(start["theta"])
    return start["x"] + c * x - s * y, start["y"] + s * x + c * y


def report(recording_path: Path, truth_path: Path, tag: str = "ied") -> tuple[list[str], dict]:
    """The report lines and a summary dict (for tests)."""
    world = world_record(truth_path)["world"]
    start = world["robot_start"]
    targets = [o for o in world["objects"] if o["kind"] == "cylinder" and o.get("tag") == tag]
    run = recording.read_run(recording_path)
    marks = {lid: (*odometry_to_world(start, x, y), r) for lid, (x, y, r) in run.landmarks.items()}
    lines = [f"mission report: {len(targets)} targets ({tag}) in {world['name']}, {len(marks)} landmarks posted,"
             f" {len(run.poses)} poses recorded"]
    unmatched = dict(marks)
    errors = []
    visited = 0
    for t in targets:
        best = None
        for lid, (x, y, r) in unmatched.items():
            d = math.hypot(x - t["x"], y - t["y"])
            if d <= MATCH_RADIUS_M and (best is None or d < best[1]):
                best = (lid, d, r)
        if best is None:
            lines.append(f"  {t['name']:<10} at ({t['x']:.2f}, {t['y']:.2f}) d={t['diameter'] * 100:.0f} cm:"
                         f" not visited")
            continue
        lid, d, r = best
        del unmatched[lid]
        visited += 1
        errors.append(d)
        lines.append(f"  {t['name']:<10} at ({t['x']:.2f}, {t['y']:.2f}) d={t['diameter'] * 100:.0f} cm:"
                     f" visited, landmark {lid} {d * 100:.1f} cm off, diameter {2 * r * 100:.0f} cm")
    for lid, (x, y, r) in unmatched.items():
        lines.append(f"  false landmark {lid} at ({x:.2f}, {y:.2f}), diameter {2 * r * 100:.0f} cm")
    errors.sort()
    median = errors[len(errors) // 2] if errors else float("nan")
    lines.append(f"visited {visited} of {len(targets)} targets; {len(unmatched)} false landmarks;"
                 f" median landmark error {median * 100:.1f} cm")
    return lines, {"targets": len(targets), "visited": visited, "false": len(unmatched), "median_error_m": median}


def main(args) -> int:
    try:
        lines, _ = report(args.recording, args.truth, args.tag)
    except (OSError, ValueError, KeyError) as e:
        print(f"mission-report: {e}", file=sys.stderr)
        return 1
    print("\n".join(lines))
    return 0
