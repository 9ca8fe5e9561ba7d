"""Polach (1999, 2005): linear limit, adhesion limit, spin and the falling friction."""

from __future__ import annotations

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from solver.creep.kalker import creep_coefficients
from solver.creep.polach import falling_friction, polach

G, NU, LOAD, MU = 8.2e10, 0.28, 1.0e4, 0.3
PATCHES = [pytest.param(6e-3, 4e-3, id="a/b=1.5"), pytest.param(3e-3, 6e-3, id="a/b=0.5"),
           pytest.param(8e-3, 1e-3, id="a/b=8")]


def _forces(xi, eta, phi, a, b, **options):
    return polach(xi, eta, phi, LOAD, a, b, friction=MU, shear_modulus=G, poisson=NU,
                  **options)


@pytest.mark.parametrize("a, b", PATCHES)
def test_linear_limit_is_kalkers_linear_theory(a, b):
    """k_A = k_S = 1: F tends to G ab c_jj s and the spin term to G (ab)^{3/2} C23 φ."""
    c = creep_coefficients(a, b, G, NU)
    small = 1e-8
    assert _forces(small, 0, 0, a, b)[0] == pytest.approx(-c.f33 * small, rel=1e-3)
    assert _forces(0, small, 0, a, b)[1] == pytest.approx(-c.f11 * small, rel=1e-3)
    assert _forces(0, 0, small, a, b)[1] == pytest.approx(-c.f12 * small, rel=1e-3)


@pytest.mark.parametrize("a, b", PATCHES)
def test_large_creepage_reaches_mu_n_against_the_creepage(a, b):
    fx, fy, mz = _forces(0.3, -0.4, 0.0, a, b)
    assert np.hypot(fx, fy) == pytest.approx(MU * LOAD, rel=1e-3)
    assert fx / fy == pytest.approx(0.3 / -0.4, rel=1e-12)
    assert mz == 0.0


def test_reduction_factors_scale_the_initial_slope_by_their_mean():
    """Polach 2005: the slope at zero creep is (k_A + k_S)/2 of Kalker's."""
    a, b = 6e-3, 4e-3
    full = _forces(1e-8, 0, 0, a, b)[0]
    reduced = _forces(1e-8, 0, 0, a, b, k_a=0.6, k_s=0.2)[0]
    assert reduced / full == pytest.approx(0.4, rel=1e-4)


def test_friction_falls_to_a_mu0_with_slip_velocity():
    assert falling_friction(0.4, 0.0, 0.4, 0.6) == pytest.approx(0.4)
    assert falling_friction(0.4, 1.0, 0.4, 0.6) == pytest.approx(
        0.4 * (0.6 * np.exp(-0.6) + 0.4))
    fx, _, _ = _forces(0.5, 0, 0, 6e-3, 4e-3, speed=100.0, friction_ratio=0.4,
                       friction_decay=0.6)
    assert -fx == pytest.approx(0.4 * MU * LOAD, rel=1e-3)  # w = 50 m/s: μ → A μ0


def test_spin_pushes_the_wheel_to_minus_y_and_falls_beyond_the_linear_range():
    a, b = 6e-3, 4e-3
    c = creep_coefficients(a, b, G, NU)
    for phi in (0.1, 1.0, 5.0):
        _, fy, _ = _forces(0.0, 0.0, phi, a, b)
        assert -c.f12 * phi <= fy < 0.0
        assert -fy <= MU * LOAD


def test_bad_options_are_refused():
    with pytest.raises(ValueError, match="reduction"):
        _forces(0.01, 0, 0, 5e-3, 5e-3, k_a=0.2, k_s=0.5)
    with pytest.raises(ValueError, match="falling"):
        _forces(0.01, 0, 0, 5e-3, 5e-3, friction_ratio=1.5)


@settings(deadline=None, max_examples=80)
@given(xi=st.floats(-0.05, 0.05), eta=st.floats(-0.05, 0.05), a=st.floats(1e-3, 1e-2),
       ratio=st.floats(0.2, 5.0))
def test_force_without_spin_never_exceeds_the_adhesion_limit(xi, eta, a, ratio):
    """F = (2μN/π)[ε/(1+ε²) + arctan ε] rises monotonically to μN."""
    fx, fy, _ = polach(xi, eta, 0.0, LOAD, a, a / ratio, friction=MU, shear_modulus=G,
                       poisson=NU)
    assert np.hypot(fx, fy) <= MU * LOAD * (1 + 1e-9)
