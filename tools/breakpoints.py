"""Second derivative and adaptive breakpoints of a scan, in numpy, for display only.

The Java detector (``edu.robotics.detect``, ``ObjectSensor``) is the reference implementation; this
module reproduces the two quantities the paper plots (Figures 2 and 3) so that ``plot`` can draw
them without a JVM:

- the second derivative on ranges, d2[i] = r[i+1] + r[i-1] - 2 r[i], defined only where all three
  readings are valid (NaN elsewhere: an invalid reading would make it explode);
- the Borges-Aldon adaptive breakpoint detector: readings i-1 and i are in different segments when
  the Euclidean distance of their points exceeds r[i-1] sin(dphi) / sin(lambda - dphi) + 3 sigma_r,
  and always on either side of an invalid reading.
"""

from __future__ import annotations

import math

import numpy as np


def second_derivative(ranges_m: np.ndarray, valid: np.ndarray) -> np.ndarray:
    r = np.asarray(ranges_m, dtype=float)
    v = np.asarray(valid, dtype=bool)
    d2 = np.full(r.shape, np.nan)
    if r.size >= 3:
        ok = v[:-2] & v[1:-1] & v[2:]
        inner = r[2:] + r[:-2] - 2 * r[1:-1]
        d2[1:-1] = np.where(ok, inner, np.nan)
    return d2


def adaptive_breaks(ranges_m: np.ndarray, valid: np.ndarray, step_rad: float, lambda_deg: float = 10.0,
                    sigma_r_m: float = 0.005) -> np.ndarray:
    """Boolean array ``b`` with ``b[i]`` True when a segment boundary lies between readings i-1 and i."""
    lam = math.radians(lambda_deg)
    if not lam > step_rad:
        raise ValueError(f"lambda ({lambda_deg} deg) must exceed the angular step ({math.degrees(step_rad)} deg)")
    r = np.asarray(ranges_m, dtype=float)
    v = np.asarray(valid, dtype=bool)
    brk = np.zeros(r.shape, dtype=bool)
    if r.size < 2:
        return brk
    prev, cur = r[:-1], r[1:]
    dist = np.sqrt(np.maximum(prev ** 2 + cur ** 2 - 2 * prev * cur * math.cos(step_rad), 0))
    threshold = prev * math.sin(step_rad) / math.sin(lam - step_rad) + 3 * sigma_r_m
    both = v[:-1] & v[1:]
    brk[1:] = np.where(both, dist > threshold, v[:-1] != v[1:])
    return brk


def segments(valid: np.ndarray, breaks: np.ndarray) -> list[tuple[int, int]]:
    """[first, last] index pairs of the runs of valid readings between breaks."""
    out, start = [], -1
    v = np.asarray(valid, dtype=bool)
    for i in range(v.size):
        if not v[i]:
            if start >= 0:
                out.append((start, i - 1))
                start = -1
            continue
        if start < 0:
            start = i
        elif breaks[i]:
            out.append((start, i - 1))
            start = i
    if start >= 0:
        out.append((start, v.size - 1))
    return out
