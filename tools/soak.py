"""``soak``: the simulated mission for an hour, watching for leaks and slow-downs.

``python -m tools soak [--minutes 60]`` starts the emulator (``python -m sim``: the IED course, an
LMS200 on a pseudo-terminal, a P3AT on an ephemeral TCP port) and ``java -jar robot.jar`` on
``config/sim.conf`` (its device lines pointed at that emulator) with the flight recorder on, and
every minute samples

- the heap after a full GC (``jcmd PID GC.run``, then ``jcmd PID GC.heap_info``),
- the process's resident set (``VmRSS`` in ``/proc/PID/status``),
- the laser scan rate and the control rate, averaged over the status lines of that minute
  (``SickLMS200 ACTIVE 4.7Hz ... | control 10.0Hz``), and the modules' CPU shares when the status
  line shows them,
- the size of the recording.

It prints one line per minute and, at the end, a verdict from least-squares fits over the minutes
after the warm-up (``--warmup-minutes``, default 5: class loading, JIT, the first landmarks):

- heap after GC and RSS are flat: no slope that is both significant (more than twice its standard
  error) and material (over an hour, more than 5 % of the median or 2 MiB, whichever is larger);
- the scan and control rates are flat: the same test, 5 % of the median;
- the recording grows linearly: the bytes written per minute are flat by the same test (10 %, as
  the recorder writes whole chunks), and a straight line explains the size (R^2 >= 0.999).

Exit code 0 when every check passes, 1 when one fails, 2 when the run could not be set up. The
samples and the verdict are also written as JSON (``--out DIR``, default ``target/soak``).
"""

from __future__ import annotations

import argparse
import json
import math
import os
import re
import signal
import statistics
import subprocess
import sys
import threading
import time
from dataclasses import asdict, dataclass, field
from pathlib import Path

REPO = Path(__file__).resolve().parents[1]
STATUS_SCAN = re.compile(r"SickLMS200 ACTIVE ([0-9.]+)Hz")
STATUS_CONTROL = re.compile(r"\| control ([0-9.]+)Hz")
STATUS_CPU = re.compile(r" cpu ([0-9.]+)%$")
HEAP_USED = re.compile(r"used (\d+)K")


def add_arguments(p: argparse.ArgumentParser):
    p.add_argument("--minutes", type=float, default=60.0, help="how long the mission runs (default 60)")
    p.add_argument("--interval-s", type=float, default=60.0, help="seconds between samples (default 60)")
    p.add_argument("--warmup-minutes", type=float, default=5.0,
                   help="minutes left out of the trend fits (default 5)")
    p.add_argument("--out", type=Path, default=REPO / "target" / "soak", help="directory for logs, recording, JSON")
    p.add_argument("--jar", type=Path, default=REPO / "robot.jar", help="robot.jar (build it with mvn package)")
    p.add_argument("--config", type=Path, default=REPO / "config" / "sim.conf", help="mission configuration")
    p.add_argument("--world", type=Path, default=REPO / "sim" / "worlds" / "ied_course.world")
    p.add_argument("--seed", type=int, default=1, help="emulator seed (default 1)")
    p.add_argument("--java-opt", action="append", default=[], metavar="OPT",
                   help="JVM option for robot.jar, e.g. --java-opt=-Xmx256m (repeatable)")


# ---------------------------------------------------------------------------------------------
# the analysis (pure functions, tested in tools/tests/test_soak.py)

@dataclass
class Fit:
    """A least-squares line y = intercept + slope * x, with the slope's standard error and R^2."""
    slope: float
    intercept: float
    slope_se: float
    r2: float


def linear_fit(xs: list[float], ys: list[float]) -> Fit:
    n = len(xs)
    if n < 3:
        raise ValueError(f"a trend needs at least 3 samples, got {n}")
    mx, my = sum(xs) / n, sum(ys) / n
    sxx = sum((x - mx) ** 2 for x in xs)
    if sxx == 0:
        raise ValueError("the samples all have the same time")
    sxy = sum((x - mx) * (y - my) for x, y in zip(xs, ys))
    slope = sxy / sxx
    intercept = my - slope * mx
    residuals = [y - (intercept + slope * x) for x, y in zip(xs, ys)]
    sse = sum(r * r for r in residuals)
    syy = sum((y - my) ** 2 for y in ys)
    r2 = 1.0 if syy == 0 else 1 - sse / syy
    slope_se = math.sqrt(sse / (n - 2) / sxx)
    return Fit(slope, intercept, slope_se, r2)


@dataclass
class Check:
    """One pass/fail verdict with the numbers behind it."""
    name: str
    passed: bool
    detail: str
    first: float = float("nan")
    last: float = float("nan")
    slope_per_hour: float = float("nan")


def flat(name: str, minutes: list[float], values: list[float], fraction: float, floor: float = 0.0,
         unit: str = "", upward_only: bool = False) -> Check:
    """Passes unless the series trends by more than noise: a slope over twice its standard error whose
    change over an hour exceeds ``fraction`` of the median (or ``floor``, whichever is larger)."""
    fit = linear_fit(minutes, values)
    per_hour = fit.slope * 60
    allowed = max(fraction * abs(statistics.median(values)), floor)
    significant = abs(fit.slope) > 2 * fit.slope_se
    trend = per_hour if upward_only else abs(per_hour)
    passed = not (significant and trend > allowed)
    detail = (f"slope {per_hour:+.4g} {unit}/h (standard error {fit.slope_se * 60:.3g}), allowed "
              f"{'+' if upward_only else '±'}{allowed:.4g} {unit}/h; median {statistics.median(values):.4g} {unit}")
    return Check(name, passed, detail, values[0], values[-1], per_hour)


def linear_growth(name: str, minutes: list[float], sizes: list[float], fraction: float = 0.10,
                  min_r2: float = 0.999) -> list[Check]:
    """The recording grows linearly: a straight line explains its size, and the bytes per minute are flat."""
    fit = linear_fit(minutes, sizes)
    line = Check(f"{name} linear", fit.r2 >= min_r2,
                 f"R^2 {fit.r2:.6f} (needs >= {min_r2}), {fit.slope / 1e6:.4g} MB/min", sizes[0], sizes[-1],
                 fit.slope * 60)
    mids = [(a + b) / 2 for a, b in zip(minutes, minutes[1:])]
    rates = [(s1 - s0) / (m1 - m0) / 1e6 for s0, s1, m0, m1 in zip(sizes, sizes[1:], minutes, minutes[1:])]
    return [line, flat(f"{name} MB/min", mids, rates, fraction, unit="MB/min")]


@dataclass
class Sample:
    minute: float
    heap_after_gc_mib: float
    rss_mib: float
    scan_hz: float
    control_hz: float
    recording_mb: float
    cpu_percent: dict = field(default_factory=dict)


def verdict(samples: list[Sample], warmup_minutes: float) -> list[Check]:
    """Every check of the soak over the samples after the warm-up."""
    s = [x for x in samples if x.minute >= warmup_minutes]
    if len(s) < 4:
        return [Check("samples", False, f"only {len(s)} samples after the {warmup_minutes} min warm-up (4 needed)")]
    m = [x.minute for x in s]
    checks = [
        flat("heap after GC", m, [x.heap_after_gc_mib for x in s], 0.05, floor=2.0, unit="MiB", upward_only=True),
        flat("RSS", m, [x.rss_mib for x in s], 0.05, floor=2.0, unit="MiB", upward_only=True),
        flat("scan rate", m, [x.scan_hz for x in s], 0.05, unit="Hz"),
        flat("control rate", m, [x.control_hz for x in s], 0.05, unit="Hz"),
    ]
    checks += linear_growth("recording", m, [x.recording_mb * 1e6 for x in s])
    return checks


def status_rates(lines: list[str]) -> tuple[float, float, dict]:
    """Mean scan rate, control rate and per-module CPU % over status lines (NaN when none)."""
    scans = [float(m.group(1)) for ln in lines if (m := STATUS_SCAN.search(ln))]
    control = [float(m.group(1)) for ln in lines if (m := STATUS_CONTROL.search(ln))]
    cpu: dict[str, list[float]] = {}
    for ln in lines:
        ln = ln.split("robot.status", 1)[-1]  # drop the log line's time, level and logger
        for part in ln.strip().split(" | "):
            m = STATUS_CPU.search(part)
            if m:
                # "SickLMS200 ACTIVE 4.7Hz cpu 0.4%", "control 24.6Hz cpu 0.1%", "device p3at cpu 0.3%"
                words = part.split()
                name = " ".join(words[:2]) if words[0] == "device" else words[0]
                cpu.setdefault(name, []).append(float(m.group(1)))
    mean = lambda v: sum(v) / len(v) if v else float("nan")  # noqa: E731
    return mean(scans), mean(control), {k: round(mean(v), 2) for k, v in cpu.items()}


def heap_used_mib(heap_info: str) -> float:
    """Heap in use from ``jcmd GC.heap_info``: the 'used' of every heap line before Metaspace."""
    total_k = 0
    for line in heap_info.splitlines():
        if "Metaspace" in line or "class space" in line:
            break
        if "region size" in line:
            continue
        m = HEAP_USED.search(line)
        if m:
            total_k += int(m.group(1))
    if total_k == 0:
        raise ValueError("no heap usage in GC.heap_info output:\n" + heap_info)
    return total_k / 1024


# ---------------------------------------------------------------------------------------------
# the run

class StatusTail:
    """Collects robot.jar's output into a log file and keeps the status lines seen since the last take()."""

    def __init__(self, stream, log_path: Path):
        self.lines: list[str] = []
        self.lock = threading.Lock()
        self.active = threading.Event()
        self.thread = threading.Thread(target=self._run, args=(stream, log_path), daemon=True)
        self.thread.start()

    def _run(self, stream, log_path):
        with open(log_path, "w", encoding="utf-8") as log:
            for raw in stream:
                line = raw.decode("utf-8", "replace")
                log.write(line)
                log.flush()
                if "active:" in line and "modules in" in line:
                    self.active.set()
                if "robot.status" in line or STATUS_CONTROL.search(line):
                    with self.lock:
                        self.lines.append(line)

    def take(self) -> list[str]:
        with self.lock:
            out, self.lines = self.lines, []
        return out


def jcmd(pid: int, *args: str) -> str:
    return subprocess.run(["jcmd", str(pid), *args], capture_output=True, text=True, timeout=60, check=True).stdout


def rss_mib(pid: int) -> float:
    for line in Path(f"/proc/{pid}/status").read_text().splitlines():
        if line.startswith("VmRSS:"):
            return int(line.split()[1]) / 1024
    raise ValueError(f"no VmRSS for process {pid}")


def mission_config(config: Path, p3at: str, lms200: str) -> str:
    """The mission's configuration with its device lines pointed at this emulator."""
    out = []
    for line in config.read_text(encoding="utf-8").splitlines():
        if line.startswith("p3at.port="):
            line = f"p3at.port={p3at}"
        elif line.startswith("lms200.port="):
            line = f"lms200.port={lms200}"
        out.append(line)
    return "\n".join(out) + "\n"


def start_emulator(args, out: Path) -> tuple[subprocess.Popen, dict]:
    python = REPO / ".venv" / "bin" / "python"
    cmd = [str(python if python.exists() else sys.executable), "-m", "sim", "--world", str(args.world),
           "--seed", str(args.seed), "--lms200", f"pty:{out / 'ttyLMS200'}", "--p3at", "tcp://127.0.0.1:0",
           "--truth", str(out / "truth.jsonl")]
    emu = subprocess.Popen(cmd, cwd=REPO, stdout=subprocess.PIPE, stderr=open(out / "emulator.log", "w"), text=True)
    endpoints = {}
    deadline = time.monotonic() + 30
    for line in emu.stdout:
        if line.startswith("ENDPOINT "):
            _, device, uri = line.rstrip("\n").split(" ", 2)
            endpoints[device] = uri
        if line.startswith("READY") or time.monotonic() > deadline:
            break
    if "lms200" not in endpoints or "p3at" not in endpoints:
        emu.kill()
        raise RuntimeError(f"the emulator did not get ready (log: {out / 'emulator.log'})")
    return emu, endpoints


def _stop_on_sigterm(signum, frame):
    raise SystemExit(f"soak: stopped by signal {signum}")


def main(args) -> int:
    # SIGTERM ends the soak like Ctrl-C: the robot and the emulator are stopped on the way out
    signal.signal(signal.SIGTERM, _stop_on_sigterm)
    out: Path = args.out
    out.mkdir(parents=True, exist_ok=True)
    if not args.jar.exists():
        print(f"soak: {args.jar} is missing: build it first (mvn -B -q -DskipTests package)", file=sys.stderr)
        return 2
    recording = out / "soak.mcap"
    recording.unlink(missing_ok=True)
    try:
        emu, endpoints = start_emulator(args, out)
    except RuntimeError as e:
        print(f"soak: {e}", file=sys.stderr)
        return 2
    lms = endpoints["lms200"].removeprefix("pty:")
    conf = out / "soak.conf"
    conf.write_text(mission_config(args.config, endpoints["p3at"], lms), encoding="utf-8")
    duration = int(args.minutes * 60 + args.interval_s + 30)
    robot = subprocess.Popen(["java", *args.java_opt, "-jar", str(args.jar), str(conf), "--duration", str(duration),
                              "--record", str(recording)], cwd=REPO, stdout=subprocess.PIPE,
                             stderr=subprocess.STDOUT)
    tail = StatusTail(robot.stdout, out / "robot.log")
    samples: list[Sample] = []
    try:
        if not tail.active.wait(60):
            print(f"soak: robot.jar did not become active (log: {out / 'robot.log'})", file=sys.stderr)
            return 2
        start = time.monotonic()
        tail.take()
        print("minute\theap_after_gc_MiB\trss_MiB\tscan_Hz\tcontrol_Hz\trecording_MB\tcpu_%", flush=True)
        k = 1
        while (k - 1) * args.interval_s < args.minutes * 60:
            wake = start + k * args.interval_s
            while time.monotonic() < wake:
                if robot.poll() is not None:
                    print(f"soak: robot.jar exited early ({robot.returncode}); log: {out / 'robot.log'}",
                          file=sys.stderr)
                    return 1
                time.sleep(min(1.0, max(0.0, wake - time.monotonic())))
            jcmd(robot.pid, "GC.run")
            heap = heap_used_mib(jcmd(robot.pid, "GC.heap_info"))
            scan_hz, control_hz, cpu = status_rates(tail.take())
            size = recording.stat().st_size / 1e6 if recording.exists() else 0.0
            sample = Sample(round((time.monotonic() - start) / 60, 3), round(heap, 2), round(rss_mib(robot.pid), 1),
                            round(scan_hz, 2), round(control_hz, 2), round(size, 3), cpu)
            samples.append(sample)
            print(f"{sample.minute:.2f}\t{sample.heap_after_gc_mib:.2f}\t{sample.rss_mib:.1f}\t{sample.scan_hz:.2f}\t"
                  f"{sample.control_hz:.2f}\t{sample.recording_mb:.3f}\t"
                  + " ".join(f"{n}={v}" for n, v in sorted(cpu.items())), flush=True)
            k += 1
    finally:
        if robot.poll() is None:
            robot.send_signal(signal.SIGTERM)
            try:
                robot.wait(30)
            except subprocess.TimeoutExpired:
                robot.kill()
        emu.send_signal(signal.SIGTERM)
        try:
            emu.wait(10)
        except subprocess.TimeoutExpired:
            emu.kill()
        (out / "samples.json").write_text(json.dumps([asdict(s) for s in samples], indent=1), encoding="utf-8")
    checks = verdict(samples, args.warmup_minutes)
    print()
    for c in checks:
        print(f"{'PASS' if c.passed else 'FAIL'}\t{c.name}\tfirst {c.first:.4g} last {c.last:.4g}\t{c.detail}")
    (out / "verdict.json").write_text(json.dumps([asdict(c) for c in checks], indent=1), encoding="utf-8")
    ok = all(c.passed for c in checks)
    print(f"soak: {'passed' if ok else 'FAILED'} ({len(samples)} samples; {out})")
    return 0 if ok else 1


if __name__ == "__main__":
    p = argparse.ArgumentParser(prog="python -m tools.soak")
    add_arguments(p)
    sys.exit(main(p.parse_args()))
