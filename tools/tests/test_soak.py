"""The soak's analysis: trend fits, the pass/fail checks and the parsing of jcmd and status lines."""

from __future__ import annotations

import math
import random

import pytest

from tools import soak

STATUS = ("15:17:03.412 INFO  robot.status     DCS ACTIVE cpu 0.0% | P3ATSonar ACTIVE 10.0Hz cpu 0.1% | "
          "SickLMS200 ACTIVE 4.8Hz cpu 0.3% | ObjectSensor ACTIVE 4.8Hz cpu 0.2% | control 24.6Hz cpu 0.7% | "
          "device p3at cpu 1.4% | last committed: sequence(driveTo(3505, 3427 mm)) from ObjectAdvisor")

G1_HEAP_INFO = """12345:
 garbage-first heap   total 65536K, used 12800K [0x00000000c0000000, 0x0000000100000000)
  region size 1024K, 2 young (2048K), 0 survivors (0K)
 Metaspace       used 30000K, committed 30500K, reserved 1114112K
  class space    used 3500K, committed 3700K, reserved 1048576K
"""


def test_a_line_is_fitted_exactly():
    fit = soak.linear_fit([0, 1, 2, 3], [1, 3, 5, 7])
    assert fit.slope == pytest.approx(2)
    assert fit.intercept == pytest.approx(1)
    assert fit.r2 == pytest.approx(1)
    assert fit.slope_se == pytest.approx(0)


def test_a_fit_needs_three_samples():
    with pytest.raises(ValueError, match="at least 3"):
        soak.linear_fit([0, 1], [0, 1])


def test_noise_around_a_flat_level_passes():
    rng = random.Random(1)
    minutes = list(range(5, 61))
    heap = [40 + rng.gauss(0, 0.5) for _ in minutes]
    assert soak.flat("heap", minutes, heap, 0.05, floor=2.0, upward_only=True).passed


def test_a_steady_leak_fails():
    rng = random.Random(2)
    minutes = list(range(5, 61))
    heap = [40 + 0.2 * m + rng.gauss(0, 0.5) for m in minutes]   # 12 MiB an hour
    check = soak.flat("heap", minutes, heap, 0.05, floor=2.0, upward_only=True)
    assert not check.passed
    assert check.slope_per_hour == pytest.approx(12, abs=1)


def test_a_shrinking_heap_is_no_leak():
    minutes = list(range(5, 61))
    heap = [60 - 0.2 * m for m in minutes]
    assert soak.flat("heap", minutes, heap, 0.05, floor=2.0, upward_only=True).passed


def test_a_falling_rate_fails():
    minutes = list(range(5, 61))
    rates = [37.5 - 0.05 * m for m in minutes]   # 3 Hz an hour, 8 % of the median
    assert not soak.flat("scan rate", minutes, rates, 0.05).passed


def test_a_recording_written_at_a_steady_rate_grows_linearly():
    rng = random.Random(3)
    minutes = list(range(5, 61))
    sizes = [2.2e6 * m + rng.uniform(-3e5, 3e5) for m in minutes]   # whole chunks make it jumpy
    assert all(c.passed for c in soak.linear_growth("recording", minutes, sizes))


def test_a_recording_that_grows_faster_and_faster_fails():
    minutes = list(range(5, 61))
    sizes = [2.2e6 * m + 2e4 * m * m for m in minutes]
    assert not all(c.passed for c in soak.linear_growth("recording", minutes, sizes))


def test_too_few_samples_after_the_warm_up_fail_the_soak():
    samples = [soak.Sample(m, 40, 200, 4.7, 24.7, m * 1.0) for m in (1, 2, 3, 4, 5, 6)]
    checks = soak.verdict(samples, warmup_minutes=5)
    assert len(checks) == 1 and not checks[0].passed


def test_heap_in_use_is_read_from_gc_heap_info():
    assert soak.heap_used_mib(G1_HEAP_INFO) == pytest.approx(12800 / 1024)


def test_heap_info_without_a_heap_line_is_an_error():
    with pytest.raises(ValueError):
        soak.heap_used_mib(" Metaspace       used 30000K, committed 30500K\n")


def test_rates_and_cpu_shares_are_read_from_status_lines():
    scan, control, cpu = soak.status_rates([STATUS, STATUS.replace("4.8Hz", "4.6Hz")])
    assert scan == pytest.approx(4.7)
    assert control == pytest.approx(24.6)
    assert cpu["SickLMS200"] == pytest.approx(0.3)
    assert cpu["control"] == pytest.approx(0.7)
    assert cpu["device p3at"] == pytest.approx(1.4)


def test_no_status_line_gives_unknown_rates():
    scan, control, cpu = soak.status_rates([])
    assert math.isnan(scan) and math.isnan(control) and cpu == {}


def test_the_mission_configuration_is_pointed_at_the_emulator(tmp_path):
    conf = tmp_path / "sim.conf"
    conf.write_text("ISensor=edu.robotics.SickLMS200\np3at.port=tcp://127.0.0.1:8101\nlms200.port=/tmp/x\n")
    text = soak.mission_config(conf, "tcp://127.0.0.1:4321", "/run/ttyLMS200")
    assert "p3at.port=tcp://127.0.0.1:4321\n" in text
    assert "lms200.port=/run/ttyLMS200\n" in text
    assert text.startswith("ISensor=edu.robotics.SickLMS200\n")
