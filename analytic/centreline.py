"""The 3-D longeron centreline of the transition zone from the helical angle, Eq. (1).

On the cylinder of radius R: dpsi/ds = sin(theta)/R (Eq. (1)) and dz/ds = cos(theta); the centreline is
(R cos psi, R sin psi, z). psi and z are integrated with theta by :func:`analytic.rod.integrate_rod_path`.
"""

from __future__ import annotations

import numpy as np


def centreline(psi_rad: np.ndarray, height_m: np.ndarray, R: float) -> np.ndarray:
    """Points (x, y, z) in metres, shape (N, 3): x = R cos psi, y = R sin psi, z along the mast axis."""
    psi = np.asarray(psi_rad, dtype=float)
    return np.column_stack([R * np.cos(psi), R * np.sin(psi), np.asarray(height_m, dtype=float)])
