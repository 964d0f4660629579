import math

import numpy as np
import pytest

from tools import breakpoints

STEP = math.radians(0.5)


def test_the_second_derivative_is_undefined_next_to_an_invalid_reading():
    r = np.array([1.0, 1.0, 1.0, 1.0, 1.0, 1.0])
    valid = np.array([True, True, True, False, True, True])
    d2 = breakpoints.second_derivative(r, valid)
    assert np.isnan(d2[0]) and np.isnan(d2[-1])  # no neighbour at the ends
    assert d2[1] == 0
    assert np.isnan(d2[2]) and np.isnan(d2[3]) and np.isnan(d2[4])


def test_the_second_derivative_is_nonzero_on_both_sides_of_a_step():
    r = np.array([2.0] * 5 + [4.0] * 5)
    d2 = breakpoints.second_derivative(r, np.ones(10, bool))
    assert d2[4] == pytest.approx(2.0) and d2[5] == pytest.approx(-2.0)
    assert d2[2] == 0 and d2[7] == 0


def test_a_step_beyond_the_adaptive_threshold_is_a_break_and_one_within_it_is_not():
    # at r = 2 m, lambda 10 deg, sigma 5 mm: D_max = 0.0529 * 2 + 0.015 = 0.121 m
    r = np.array([2.0, 2.0, 2.13, 2.13, 2.20])
    b = breakpoints.adaptive_breaks(r, np.ones(5, bool), STEP)
    assert list(b) == [False, False, True, False, False]


def test_invalid_readings_always_break_on_both_sides():
    r = np.array([2.0, 2.0, 0.0, 2.0, 2.0])
    valid = np.array([True, True, False, True, True])
    b = breakpoints.adaptive_breaks(r, valid, STEP)
    assert list(b) == [False, False, True, True, False]
    assert breakpoints.segments(valid, b) == [(0, 1), (3, 4)]


def test_lambda_must_exceed_the_step():
    with pytest.raises(ValueError, match="must exceed"):
        breakpoints.adaptive_breaks(np.ones(3), np.ones(3, bool), math.radians(1), lambda_deg=0.5)
