"""Eq. (10): diagonal geometry on the cylinder and the cable law."""

import math

import pytest

from analytic import load_preset
from analytic.diagonal import components, deployed_length, design_stiffness, elastic_tension

R, T = 0.075, 0.095


def test_deployed_diagonal_is_the_chord_of_120_degrees_and_the_pitch():
    l_h, l_v, l_r, l = components(0.0, T, R)
    assert l == pytest.approx(deployed_length(R, T))
    assert math.hypot(l_h, l_r) == pytest.approx(math.sqrt(3.0) * R)  # chord of 2 pi / 3


@pytest.mark.parametrize("alpha", [0.1, 0.5, 1.2])
def test_components_are_the_chord_of_the_spanned_angle(alpha):
    """The diagonal spans 2 pi/3 + alpha: its horizontal part is the chord 2 R sin(pi/3 + alpha/2)."""
    l_h, _, l_r, _ = components(alpha, 0.05, R)
    beta = 2 * math.pi / 3 + alpha
    assert l_h == pytest.approx(R * math.sin(beta))
    assert l_r == pytest.approx(R * (1 - math.cos(beta)))


def test_cable_only_pulls():
    assert elastic_tension(0.15, 0.16, 1e4, 0.0) == 0.0
    assert elastic_tension(0.161, 0.16, 1e4, 0.0) == pytest.approx(10.0)
    assert elastic_tension(0.16, 0.16, 1e4, 2.0) == pytest.approx(2.0)


def test_design_stiffness_is_EA_over_l():
    d = load_preset("sss1")
    area = math.pi * d.diagonal_diameter_m**2 / 4
    assert design_stiffness(d) == pytest.approx(d.diagonal_youngs_modulus_Pa * area / deployed_length(R, T))
