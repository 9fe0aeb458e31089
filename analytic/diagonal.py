"""The diagonal cable of a segment, Eq. (10): its geometry on the cylinder and its tension.

A segment's diagonal runs from the upper hinge of one longeron to the lower hinge of the next one; the
rod itself winds by alpha_i = int sin(theta)/R ds over the segment, so the diagonal spans the angle
2 pi/3 + alpha_i about the axis (Figure 9). Its components at the upper hinge are l_h (circumferential),
l_v = int cos(theta) ds (axial) and l_r (radial, taken by the cylinder constraint). Eq. (10a) fixes only
the direction of the tension F_l: ``diagonal = none`` sets F_l = 0; ``elastic`` F_l = max(0, T_0 + k (l - l_d))
with l_d = sqrt(t^2 + 3 R^2) the deployed length and T_0 the deployed pretension; ``inextensible``
l <= l_d with F_l >= 0 (complementarity). The paper observes slack diagonals in segments 3 and 4.
"""

from __future__ import annotations

import math

from numba import njit

from analytic.design import MastDesign

NONE, ELASTIC, INEXTENSIBLE = 0, 1, 2
CODES = {"none": NONE, "elastic": ELASTIC, "inextensible": INEXTENSIBLE}

#: segments whose diagonals carry tension (paper Section 2.3: segments 3 and 4 were seen slack)
TENSIONED_SEGMENTS = (1, 2)


@njit(cache=True)
def components(alpha: float, height: float, R: float) -> tuple[float, float, float, float]:
    """Eq. (10): (l_h, l_v, l_r, l) of the diagonal of a segment with winding alpha and axial height l_v."""
    half = math.pi / 3.0 + 0.5 * alpha
    l_h = 2.0 * R * math.cos(half) * math.sin(half)
    l_r = 2.0 * R * math.sin(half) ** 2
    return l_h, height, l_r, math.sqrt(l_h * l_h + height * height + l_r * l_r)


def deployed_length(R: float, pitch: float) -> float:
    """Length of a diagonal in the deployed zone (theta = 0, alpha = 0): sqrt(t^2 + 3 R^2)."""
    return math.sqrt(pitch * pitch + 3.0 * R * R)


def design_stiffness(design: MastDesign) -> float:
    """Axial stiffness E A / l_d of the design's diagonal cable (N/m)."""
    area = math.pi * design.diagonal_diameter_m**2 / 4.0
    return design.diagonal_youngs_modulus_Pa * area / deployed_length(design.coil_radius_m, design.batten_pitch_m)


@njit(cache=True)
def elastic_tension(length: float, deployed: float, stiffness: float, pretension: float) -> float:
    """Tension of an elastic cable that only pulls: max(0, T_0 + k (l - l_d))."""
    return max(0.0, pretension + stiffness * (length - deployed))
