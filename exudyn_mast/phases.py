"""Automatic detection of the deployment phases of paper Figure 20.

Phase A (the transition zone forms) ends at the first sample with at least one fully deployed bay and
at least one coiled bay, i.e. a complete transition zone between a deployed and a coiled zone. Phase C
(it disappears) starts at the first sample after which no bay is coiled. Phase B statistics use the
whole bay periods (t - h1)/v that fit in between, so the periodic fluctuation does not bias the mean.
"""

from __future__ import annotations

import math

import numpy as np


def detect_phases(time_s: np.ndarray, coiled_bays: np.ndarray, deployed_bays: np.ndarray,
                  period_s: float) -> tuple[float, float, float] | None:
    """(phase_a_end, phase_c_start, phase_b_stats_end) in seconds, or None if phase B is not reached."""
    formed = (deployed_bays >= 1) & (coiled_bays >= 1)
    if not formed.any():
        return None
    a_end = float(time_s[np.argmax(formed)])
    has_coil = np.nonzero(coiled_bays >= 1)[0]
    c_start = float(time_s[min(has_coil[-1] + 1, len(time_s) - 1)])
    whole = math.floor((c_start - a_end) / period_s + 1e-9)
    b_end = a_end + whole * period_s if whole >= 1 else c_start
    return a_end, c_start, b_end


def window_stats(time_s: np.ndarray, values: np.ndarray, start: float, end: float) -> tuple[float, float, float]:
    """min, max and time-weighted mean of a series over [start, end]."""
    sel = (time_s >= start) & (time_s <= end)
    t, v = time_s[sel], values[sel]
    if t.size < 2:
        return math.nan, math.nan, math.nan
    mean = float(np.trapezoid(v, t) / (t[-1] - t[0]))
    return float(v.min()), float(v.max()), mean
