"""The twist constant m of Eqs. (3b), (4) and (5).

Kirchhoff: with no distributed torque, the twisting moment C omega is constant along a rod (Eq. (4)). The
hinges clamp both ends of each rod with the same orientation relative to the cylinder, so the net torsion
angle int dphi/ds ds over [0, t] vanishes, and Eq. (5) gives the constant twist as the mean of the
geodesic torsion:  omega t = int_0^t sin(theta) cos(theta) / R ds.  Because theta(s) depends on m, m is
a fixed point (``twist_rule = per_rod``); ``common`` takes one mean over the whole transition zone,
``zero`` sets m = 0.
"""

from __future__ import annotations

from numba import njit

PER_ROD, COMMON, ZERO = 0, 1, 2
CODES = {"per_rod": PER_ROD, "common": COMMON, "zero": ZERO}

#: fixed-point tolerance on m (1/m) and iteration cap
TWIST_TOL = 1e-10
TWIST_MAX_ITER = 200


@njit(cache=True)
def twist_from_integral(twist_integral: float, length: float, A: float, C: float) -> float:
    """Eqs. (3b) and (5): m = (C/A) omega with omega = (1/length) int sin cos / R ds."""
    return C / A * twist_integral / length
