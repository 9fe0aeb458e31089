"""Integration of one rod of the transition zone on [0, t]: Eq. (2) with the quadratures the method needs.

State y = (theta, dtheta/ds, psi, z, w): psi from Eq. (1) (dpsi/ds = sin theta / R, so psi(t) = alpha of
Eq. (10)), z the axial height (z(t) = l_v of Eq. (10)) and w = int sin theta cos theta / R ds (Eq. (5)).

Two paths: :func:`integrate_rod` is a fixed-step classical Runge-Kutta (order 4) compiled with numba, used by
the solver; :func:`integrate_rod_reference` is scipy's adaptive DOP853, the reference the tests compare with.
"""

from __future__ import annotations

import math

import numpy as np
from numba import njit
from scipy.integrate import solve_ivp

from analytic.kirchhoff import theta_second_derivative_sc

#: RK4 steps per rod (batten pitch t); tests/analytic/test_rod.py shows the 4th-order convergence and that
#: SSS-1's F_L changes by about 1e-7 N when this is quadrupled (48 -> 192).
STEPS_PER_ROD = 48

#: indices of the result vector of integrate_rod
THETA, DTHETA, ALPHA, HEIGHT, TWIST_INTEGRAL, THETA_MIN, THETA_MAX = range(7)
RESULT_SIZE = 7


@njit(cache=True)
def _rk4_step(y, h, p, l0, m, R, k1, k2, k3, k4, tmp):
    _derivs(y, p, l0, m, R, k1)
    for j in range(5):
        tmp[j] = y[j] + 0.5 * h * k1[j]
    _derivs(tmp, p, l0, m, R, k2)
    for j in range(5):
        tmp[j] = y[j] + 0.5 * h * k2[j]
    _derivs(tmp, p, l0, m, R, k3)
    for j in range(5):
        tmp[j] = y[j] + h * k3[j]
    _derivs(tmp, p, l0, m, R, k4)
    for j in range(5):
        y[j] += h / 6.0 * (k1[j] + 2.0 * k2[j] + 2.0 * k3[j] + k4[j])


@njit(cache=True)
def _derivs(y, p, l0, m, R, out):
    st = math.sin(y[0])
    ct = math.cos(y[0])
    out[0] = y[1]
    out[1] = theta_second_derivative_sc(st, ct, p, l0, m, R)
    out[2] = st / R
    out[3] = ct
    out[4] = st * ct / R


@njit(cache=True)
def _slopes(theta, dtheta, p, l0, m, R):
    """Right-hand side of the state y: (dtheta, Eq. (2), Eq. (1), cos theta, Eq. (5) integrand)."""
    st = math.sin(theta)
    ct = math.cos(theta)
    return dtheta, theta_second_derivative_sc(st, ct, p, l0, m, R), st / R, ct, st * ct / R


@njit(cache=True)
def integrate_rod(theta0: float, dtheta0: float, p: float, l0: float, m: float, R: float, length: float,
                  n_steps: int, out: np.ndarray) -> None:
    """RK4 over [0, length]; writes theta, dtheta, alpha, l_v, w at s = length and min/max theta into out.

    Scalar state (no arrays) so the loop stays in registers; the same scheme as integrate_rod_path."""
    th, dth, psi, z, w = theta0, dtheta0, 0.0, 0.0, 0.0
    lo = theta0
    hi = theta0
    h = length / n_steps
    for _ in range(n_steps):
        a0, a1, a2, a3, a4 = _slopes(th, dth, p, l0, m, R)
        b0, b1, b2, b3, b4 = _slopes(th + 0.5 * h * a0, dth + 0.5 * h * a1, p, l0, m, R)
        c0, c1, c2, c3, c4 = _slopes(th + 0.5 * h * b0, dth + 0.5 * h * b1, p, l0, m, R)
        d0, d1, d2, d3, d4 = _slopes(th + h * c0, dth + h * c1, p, l0, m, R)
        th += h / 6.0 * (a0 + 2.0 * b0 + 2.0 * c0 + d0)
        dth += h / 6.0 * (a1 + 2.0 * b1 + 2.0 * c1 + d1)
        psi += h / 6.0 * (a2 + 2.0 * b2 + 2.0 * c2 + d2)
        z += h / 6.0 * (a3 + 2.0 * b3 + 2.0 * c3 + d3)
        w += h / 6.0 * (a4 + 2.0 * b4 + 2.0 * c4 + d4)
        if th < lo:
            lo = th
        if th > hi:
            hi = th
    out[THETA], out[DTHETA], out[ALPHA], out[HEIGHT], out[TWIST_INTEGRAL] = th, dth, psi, z, w
    out[THETA_MIN] = lo
    out[THETA_MAX] = hi


@njit(cache=True)
def integrate_rod_path(theta0: float, dtheta0: float, p: float, l0: float, m: float, R: float, length: float,
                       n_steps: int) -> np.ndarray:
    """RK4 as above, returning the whole path, shape (n_steps + 1, 5): theta, dtheta, psi, z, w."""
    path = np.zeros((n_steps + 1, 5))
    y = np.zeros(5)
    k1 = np.empty(5)
    k2 = np.empty(5)
    k3 = np.empty(5)
    k4 = np.empty(5)
    tmp = np.empty(5)
    y[0] = theta0
    y[1] = dtheta0
    path[0, :] = y
    h = length / n_steps
    for i in range(n_steps):
        _rk4_step(y, h, p, l0, m, R, k1, k2, k3, k4, tmp)
        path[i + 1, :] = y
    return path


def integrate_rod_reference(theta0: float, dtheta0: float, p: float, l0: float, m: float, R: float,
                            length: float, rtol: float = 1e-12) -> np.ndarray:
    """The same quantities as :func:`integrate_rod` from scipy's adaptive DOP853 (reference path)."""

    def rhs(_s: float, y: np.ndarray) -> list[float]:
        st, ct = math.sin(y[0]), math.cos(y[0])
        d2 = -(l0 * ct - m * math.cos(2.0 * y[0])) / R + (0.5 * p + 2.0 * ct * st * st / (R * R)) * st
        return [y[1], d2, st / R, ct, st * ct / R]

    sol = solve_ivp(rhs, (0.0, length), [theta0, dtheta0, 0.0, 0.0, 0.0], method="DOP853",
                    rtol=rtol, atol=1e-14, dense_output=True)
    s = np.linspace(0.0, length, 2001)
    theta = sol.sol(s)[0]
    out = np.empty(RESULT_SIZE)
    out[:5] = sol.y[:, -1]
    out[THETA_MIN], out[THETA_MAX] = theta.min(), theta.max()
    return out
