"""Initial values of each rod: Eq. (6) at the coil (rod 4) and Eq. (7) across the hinges (rods 3..1).

theta is continuous at every hinge (the hinge clamps both rod ends: theta_i(0) = theta_{i+1}(t), Eq. (7a)).
The slope:
  * ``exit_slope = eq6``: dtheta_4/ds(0) = (theta_deploy - theta_coil) / (3 t), the paper's linear estimate
    ((N - 1) t for a zone of N segments);
    ``zero``: dtheta_4/ds(0) = 0, a smooth exit from the uniform coiled helix.
  * ``slope_rule = eq7``: dtheta_i/ds(0) (m_i - 3 sin(2 theta)/(2R)) = dtheta_{i+1}/ds(t) (m_{i+1} - ...),
    the continuity of the radial shear force Q_r = -A theta' (m - 3 sin 2theta / (2R)) (docs/analytic.md);
    ``continuous``: dtheta/ds continuous, i.e. the bending moment about the cylinder normal is continuous.
"""

from __future__ import annotations

import math

from numba import njit

EQ6, ZERO_SLOPE = 0, 1
EXIT_CODES = {"eq6": EQ6, "zero": ZERO_SLOPE}
EQ7, CONTINUOUS = 0, 1
SLOPE_CODES = {"eq7": EQ7, "continuous": CONTINUOUS}

#: |m - 3 sin(2 theta)/(2R)| below this times 1/R makes Eq. (7) singular (reported, never divided by)
SINGULAR_TOL = 1e-9


@njit(cache=True)
def exit_slope(theta_coil: float, theta_deploy: float, pitch: float, rule: int, segments: int = 4) -> float:
    """Eq. (6b) (rule EQ6) or a smooth exit (rule ZERO_SLOPE): dtheta_N/ds at s = 0 of the rod at the coil.

    (6) assumes theta linear over segments 2..N (segment 1 at theta_deploy): slope over (N - 1) t, 3 t for N = 4."""
    if rule == EQ6:
        return (theta_deploy - theta_coil) / ((segments - 1) * pitch)
    return 0.0


@njit(cache=True)
def shear_factor(m: float, theta: float, R: float) -> float:
    """The factor m - 3 sin(2 theta) / (2R) of Eq. (7)."""
    return m - 1.5 * math.sin(2.0 * theta) / R


@njit(cache=True)
def slope_transfer(dtheta_prev_end: float, m_prev: float, m: float, theta: float, R: float, rule: int) -> float:
    """Eq. (7b) (rule EQ7) or continuity (CONTINUOUS): dtheta_i/ds(0) from rod i+1 at s = t. NaN if singular."""
    if rule == CONTINUOUS:
        return dtheta_prev_end
    den = shear_factor(m, theta, R)
    if abs(den) * R < SINGULAR_TOL:
        return math.nan
    return dtheta_prev_end * shear_factor(m_prev, theta, R) / den
