"""Python models with known answers, importable by name (``tests.campaigns.campaign_models:NAME``) so that
process-pool and Dask workers, and the subprocess of the SIGKILL test, can run them."""

from __future__ import annotations

import math
import time

from analytic.errors import NoRootError

ISHIGAMI_A, ISHIGAMI_B = 7.0, 0.1


def ishigami(v: dict) -> float:
    """Ishigami & Homma (1990) test function on [-pi, pi]^3."""
    return (math.sin(v["x1"]) + ISHIGAMI_A * math.sin(v["x2"]) ** 2
            + ISHIGAMI_B * v["x3"] ** 4 * math.sin(v["x1"]))


def ishigami_indices() -> dict[str, tuple[float, float]]:
    """Analytic (S1, ST) of the Ishigami function (Saltelli et al. 2008, Sobol' & Levitan 1999)."""
    a, b, pi = ISHIGAMI_A, ISHIGAMI_B, math.pi
    v1 = 0.5 * (1 + b * pi**4 / 5) ** 2
    v2 = a**2 / 8
    v13 = b**2 * pi**8 * (1 / 18 - 1 / 50)
    var = v1 + v2 + v13
    return {"x1": (v1 / var, (v1 + v13) / var), "x2": (v2 / var, v2 / var), "x3": (0.0, v13 / var)}


def quadratic(v: dict) -> float:
    """A smooth deterministic model of two inputs."""
    return 3.0 + 2.0 * v["x"] + 0.5 * v.get("y", 0.0) ** 2


def slow_quadratic(v: dict) -> float:
    """As ``quadratic``, 20 ms per call, so that a campaign can be killed half-way."""
    time.sleep(0.02)
    return quadratic(v)


def failing_at_negative_x(v: dict) -> float:
    """Raises the solver's own error for x < 0 (as a design without an admissible root would)."""
    if v["x"] < 0:
        raise NoRootError(f"no admissible root for x = {v['x']}")
    return quadratic(v)


def linear(v: dict) -> float:
    """F = 10 + 4 x: under x ~ N(mu, sd) its mean is 10 + 4 mu and its std 4 sd."""
    return 10.0 + 4.0 * v["x"]
