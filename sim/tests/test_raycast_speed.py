"""Ray-casting cost per LMS200 scan in the IED course (prints the figure).

The budget is the scan period at 500 kBd: a 361-value scan must be cast in well under 26.64 ms,
or the emulator cannot stream every scan in real time. This is the one test whose result
depends on the machine; the bound is the real-time requirement, not a tuned number.
"""
from __future__ import annotations

import time
from pathlib import Path

from sim.simulation import Simulation
from sim.sensors import WorldLaser
from sim.world.loader import load_world

WORLD = Path(__file__).resolve().parents[1] / "worlds" / "ied_course.world"


def test_a_361_beam_scan_casts_well_within_the_500k_scan_period(capsys):
    sim = Simulation(load_world(WORLD))
    laser = WorldLaser(sim, noise_sigma=0.005)
    laser.measure_raster(0, 1, 181, 0.0)           # warm-up
    n = 200
    t0 = time.perf_counter()
    for i in range(n):
        laser.measure_raster(0.0 if i % 2 == 0 else 0.5, 1.0, 181 if i % 2 == 0 else 180, 0.0)
    per_scan = (time.perf_counter() - t0) / n * 2        # two rotations per 361-value scan
    with capsys.disabled():
        print(f"\n[ray casting] 361 beams, IED course: {per_scan * 1000:.2f} ms per scan")
    assert per_scan < 0.02664 / 2
