"""``mission-report``: how a run of the IED mission went, against the emulator's ground truth.

``python -m tools mission-report RECORDING.mcap TRUTH.jsonl`` reads the flight recording of a run
(``java -jar robot.jar CONFIG --record RECORDING.mcap``) and the emulator's truth file
(``python -m sim ... --truth TRUTH.jsonl``), places the landmarks the robot posted in the world
frame (odometry starts at the robot's true start pose), matches them to the world's IED cylinders
and prints: a header naming the world (its name and file), one line per IED, the false
landmarks, how far the robot's odometry had drifted from the truth by the end (with the
emulator's odometry model), and last the summary line

    visited N of M targets; F false landmarks; median landmark error E cm

which scripts may parse. In a world with several robots, ``--robot NAME`` says whose run the
recording is (default: the first robot). A mission of several robots on a shared space reports all
of them at once: ``--also NAME=RECORDING.mcap`` for each further robot; then each target's line
says which robot visited it, a line says whether every target was visited exactly once in total,
a line per robot gives its own visited/false/median figures, the summary line counts each target
once over all robots, and a line gives the time until every target was visited, against a one-robot run of the same course
when ``--baseline RECORDING.mcap TRUTH.jsonl`` names one. Exit code 0 whatever the outcome (it is a report); 1
when a file cannot be read.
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
    p.add_argument("--robot", help="the robot whose recording this is, in a world with several (default: the first)")
    p.add_argument("--also", action="append", default=[], metavar="NAME=RECORDING",
                   help="another robot's recording of the same mission (repeat for each robot)")
    p.add_argument("--baseline", nargs=2, type=Path, metavar=("RECORDING", "TRUTH"),
                   help="a one-robot run of the same course, to compare the time to visit every target")


def world_record(truth: Path) -> dict:
    """The first record of a truth file: the world, with the robot's start pose."""
    with open(truth, encoding="utf-8") as f:
        for line in f:
            rec = json.loads(line)
            if rec.get("type") == "world" or "world" in rec:
                return rec
    raise ValueError(f"{truth}: no world record")


def states(truth: Path) -> list[dict]:
    """Every complete state record of a truth file, in order."""
    out = []
    with open(truth, encoding="utf-8") as f:
        for line in f:
            if '"state"' not in line:
                continue
            try:
                rec = json.loads(line)
            except json.JSONDecodeError:         # the emulator was stopped while writing it
                continue
            if rec.get("type") == "state":
                out.append(rec)
    return out


def robot_start(world: dict, robot: str | None) -> tuple[str, dict]:
    """The robot's name and true start pose; ValueError names the robots there are."""
    robots = world.get("robots") or [{"name": "robot1", "start": world["robot_start"]}]
    if robot is None:
        return robots[0]["name"], robots[0]["start"]
    for r in robots:
        if r["name"] == robot:
            return r["name"], r["start"]
    raise ValueError(f"no robot '{robot}' in world {world['name']} (robots: {', '.join(r['name'] for r in robots)})")


def _last_pose_at_rest(poses: list, truth_states: list[dict], robot: str):
    """(time ns, recorded pose, true pose) for the last recorded pose taken while the truth shows
    the robot at rest for 0.3 s around it (so latency between the robot's clock and the truth
    samples does not count as error); the last recorded pose if it never stood still."""
    times = [r.get("wall_time", 0.0) for r in truth_states]
    for t_ns, pose in reversed(poses):
        t = t_ns / 1e9
        near = [r for tr, r in zip(times, truth_states) if abs(tr - t) <= 0.3]
        if near and all(abs(_robot_fields(r, robot).get("velocity", {}).get("v", 1)) < 1e-6
                        and abs(_robot_fields(r, robot).get("velocity", {}).get("w", 1)) < 1e-6 for r in near):
            nearest = min(near, key=lambda r: abs(r.get("wall_time", 0.0) - t))
            return t_ns, pose, _robot_fields(nearest, robot).get("pose")
    t_ns, pose = poses[-1]
    state = min(truth_states, key=lambda r: abs(r.get("wall_time", 0.0) - t_ns / 1e9))
    return t_ns, pose, _robot_fields(state, robot).get("pose")


def _robot_fields(state: dict, robot: str) -> dict:
    return (state.get("robots") or {}).get(robot, state)


def odometry_line(world_rec: dict, truth_states: list[dict], run: recording.Run, start: dict, robot: str
                  ) -> str | None:
    """How far the robot's own pose had drifted from the truth by the end of the run: its last
    recorded ``robot/pose`` (placed through the start pose) against the true pose at that wall
    time; without recorded poses, the emulator's odometry against the truth. With the
    emulator's odometry model, the distance travelled and how often the base session restarted."""
    if not truth_states:
        return None
    model = world_rec.get("odometry_model") or {}
    described = ", ".join(f"{k.replace('_', ' ')} {v:g}" for k, v in model.items()) or "not recorded"
    last = _robot_fields(truth_states[-1], robot)
    travelled = f"{last['travelled']:.1f} m travelled" if "travelled" in last else "distance not recorded"
    if run.poses:
        t_ns, pose, true = _last_pose_at_rest(run.poses, truth_states, robot)
        if true is None:
            return None
        x, y = odometry_to_world(start, pose.x_mm / 1000, pose.y_mm / 1000)
        off = math.hypot(x - true["x"], y - true["y"])
        turn = math.remainder(pose.heading + start["theta"] - true["theta"], 2 * math.pi)
        whose = "the robot's own pose the last time it stood still"
    elif "odometry_error" in last:
        off, turn = last["odometry_error"]["distance"], last["odometry_error"]["theta"]
        whose = "the emulator's odometry at the end"
    else:
        return None
    sessions = (last.get("devices") or {}).get("p3at", {}).get("sessions", 1)
    restarts = f"; the base session restarted {sessions - 1} times" if sessions > 1 else ""
    return (f"  odometry ({described}): {travelled}; {whose} was {off * 100:.0f} cm and "
            f"{math.degrees(turn):.1f} deg from the truth{restarts}")


def odometry_to_world(start: dict, x: float, y: float) -> tuple[float, float]:
    """Odometry starts at (0, 0, 0) where the robot really starts: rotate and shift by the start pose."""
    c, s = math.cos(start["theta"]), math.sin(start["theta"])
    return start["x"] + c * x - s * y, start["y"] + s * x + c * y


def report(recording_path: Path, truth_path: Path, tag: str = "ied", robot: str | None = None
           ) -> tuple[list[str], dict]:
    """The report lines and a summary dict (for tests)."""
    world_rec = world_record(truth_path)
    world = world_rec["world"]
    robot_name, start = robot_start(world, robot)
    targets = [o for o in world["objects"] if o["kind"] == "cylinder" and o.get("tag") == tag]
    run = recording.read_run(recording_path)
    marks = {lid: (*odometry_to_world(start, x, y), r) for lid, (x, y, r) in run.landmarks.items()}
    source = f" ({world['source']})" if world.get("source") else ""
    whose = f", robot {robot_name}" if len(world.get("robots") or []) > 1 else ""
    lines = [f"mission report: {len(targets)} targets ({tag}) in world {world['name']}{source}{whose},"
             f" {len(marks)} landmarks posted, {len(run.poses)} poses recorded"]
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
    odometry = odometry_line(world_rec, states(truth_path), run, start, robot_name)
    if odometry:
        lines.append(odometry)
    errors.sort()
    median = errors[len(errors) // 2] if errors else float("nan")
    lines.append(f"visited {visited} of {len(targets)} targets; {len(unmatched)} false landmarks;"
                 f" median landmark error {median * 100:.1f} cm")
    return lines, {"targets": len(targets), "visited": visited, "false": len(unmatched), "median_error_m": median,
                   "world": world["name"]}


def _visits(world: dict, robot: str, run: recording.Run) -> list[tuple[str, float, float, float, int]]:
    """The robot's landmarks in the world frame: (id, x, y, radius, log time)."""
    _, start = robot_start(world, robot)
    return [(lid, *odometry_to_world(start, x, y), r, run.landmark_times.get(lid, 0))
            for lid, (x, y, r) in run.landmarks.items()]


def time_to_all(targets: list[dict], visits: list[tuple[str, str, float, float, float, int]], start_ns: int
                ) -> float | None:
    """Seconds from the start until the last target got its first landmark; None if one never did."""
    firsts = []
    for t in targets:
        times = [v[5] for v in visits if math.hypot(v[2] - t["x"], v[3] - t["y"]) <= MATCH_RADIUS_M]
        if not times:
            return None
        firsts.append(min(times))
    return (max(firsts) - start_ns) / 1e9 if firsts else None


def fleet_report(runs: list[tuple[str, Path]], truth_path: Path, tag: str = "ied",
                 baseline: tuple[Path, Path] | None = None) -> tuple[list[str], dict]:
    """The report of several robots' mission on one course: which robot visited which target, whether
    every target was visited once in total, each robot's own figures, and the time until all were
    visited (against a one-robot baseline run when given). The last line is the usual summary over all
    robots together: a target two robots visited counts once there (its error is its first visitor's),
    and is named on the "visited once in total" line."""
    world_rec = world_record(truth_path)
    world = world_rec["world"]
    targets = [o for o in world["objects"] if o["kind"] == "cylinder" and o.get("tag") == tag]
    visits = []                                     # (robot, id, x, y, r, time)
    starts = []
    for robot, path in runs:
        run = recording.read_run(path)
        if run.first_time is not None:
            starts.append(run.first_time)
        visits += [(robot, *v) for v in _visits(world, robot, run)]
    source = f" ({world['source']})" if world.get("source") else ""
    counts = ", ".join(f"{r} {sum(1 for v in visits if v[0] == r)} landmarks" for r, _ in runs)
    lines = [f"mission report: {len(targets)} targets ({tag}) in world {world['name']}{source}, "
             f"{len(runs)} robots ({counts})"]
    start_ns = min(starts) if starts else 0
    used = set()
    matched = []                                    # (robot, distance) of each robot's landmark of a target
    errors = []                                     # per target: its first visitor's distance
    twice = []
    visited = 0
    for t in targets:
        near = [v for v in visits if (v[0], v[1]) not in used and math.hypot(v[2] - t["x"], v[3] - t["y"]) <= MATCH_RADIUS_M]
        head = f"  {t['name']:<10} at ({t['x']:.2f}, {t['y']:.2f}) d={t['diameter'] * 100:.0f} cm:"
        if not near:
            lines.append(f"{head} not visited")
            continue
        visited += 1
        by_robot = {}
        for v in sorted(near, key=lambda v: math.hypot(v[2] - t["x"], v[3] - t["y"])):
            by_robot.setdefault(v[0], v)
        for v in by_robot.values():
            used.add((v[0], v[1]))
            matched.append((v[0], math.hypot(v[2] - t["x"], v[3] - t["y"])))
        first = min(by_robot.values(), key=lambda v: v[5])
        d = math.hypot(first[2] - t["x"], first[3] - t["y"])
        errors.append(d)
        who = " and ".join(f"{v[0]} (landmark {v[1]}, {math.hypot(v[2] - t['x'], v[3] - t['y']) * 100:.1f} cm off, "
                           f"at {(v[5] - start_ns) / 1e9:.0f} s)" for v in sorted(by_robot.values(), key=lambda v: v[5]))
        if len(by_robot) > 1:
            twice.append(t["name"])
        lines.append(f"{head} visited by {who}")
    false = [v for v in visits if (v[0], v[1]) not in used]
    for v in false:
        lines.append(f"  false landmark {v[0]}/{v[1]} at ({v[2]:.2f}, {v[3]:.2f}), diameter {2 * v[4] * 100:.0f} cm")
    per_robot = {}
    for robot, _ in runs:
        mine = sorted(d for r, d in matched if r == robot)
        mine_false = sum(1 for v in false if v[0] == robot)
        per_robot[robot] = {"visited": len(mine), "false": mine_false, "median_error_m": _median(mine)}
        lines.append(f"  {robot}: visited {len(mine)} of {len(targets)} targets; {mine_false} false landmarks;"
                     f" median landmark error {_median(mine) * 100:.1f} cm")
    once = visited == len(targets) and not twice
    lines.append(f"  every target visited once in total: {'yes' if once else 'no'}"
                 + (f" (visited by more than one robot: {', '.join(twice)})" if twice else "")
                 + ("" if visited == len(targets) else f" ({len(targets) - visited} not visited)"))
    elapsed = time_to_all(targets, visits, start_ns)
    timing = (f"{len(runs)} robots {elapsed:.0f} s" if elapsed is not None
              else f"{len(runs)} robots did not visit all of them")
    base_elapsed = None
    if baseline is not None:
        base_rec = world_record(baseline[1])
        base_world = base_rec["world"]
        base_run = recording.read_run(baseline[0])
        base_robot = (base_world.get("robots") or [{"name": "robot1"}])[0]["name"]
        base_visits = [(base_robot, *v) for v in _visits(base_world, base_robot, base_run)]
        base_elapsed = time_to_all(targets, base_visits, base_run.first_time or 0)
        timing += (f"; one robot {base_elapsed:.0f} s" if base_elapsed is not None
                   else "; one robot did not visit all of them") + f" ({baseline[0]})"
        if (base_rec.get("odometry_model") or {}) != (world_rec.get("odometry_model") or {}):
            timing += "; not comparable: the one-robot run had another odometry model"
    lines.append(f"  time to visit all {len(targets)} targets: {timing}")
    median = _median(sorted(errors))
    lines.append(f"visited {visited} of {len(targets)} targets; {len(false)} false landmarks;"
                 f" median landmark error {median * 100:.1f} cm")
    return lines, {"targets": len(targets), "visited": visited, "false": len(false), "twice": twice,
                   "once": once, "elapsed_s": elapsed, "baseline_s": base_elapsed, "world": world["name"],
                   "median_error_m": median, "robots": per_robot}


def _median(sorted_values: list[float]) -> float:
    """The median as the one-robot report takes it (the upper middle); NaN for none."""
    return sorted_values[len(sorted_values) // 2] if sorted_values else float("nan")


def main(args) -> int:
    try:
        also = getattr(args, "also", []) or []
        if also:
            runs = [(args.robot or robot_start(world_record(args.truth)["world"], None)[0], args.recording)]
            for a in also:
                name, sep, path = a.partition("=")
                if not sep or not name or not path:
                    raise ValueError(f"--also {a}: expected NAME=RECORDING.mcap")
                runs.append((name, Path(path)))
            lines, _ = fleet_report(runs, args.truth, args.tag, getattr(args, "baseline", None))
            print("\n".join(lines))
            return 0
        lines, _ = report(args.recording, args.truth, args.tag, getattr(args, "robot", None))
    except (OSError, ValueError, KeyError) as e:
        print(f"mission-report: {e}", file=sys.stderr)
        return 1
    print("\n".join(lines))
    return 0
