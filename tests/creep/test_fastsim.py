"""FASTSIM (Kalker 1982): the linear limit, full slip, spin and grid convergence."""

from __future__ import annotations

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from solver.creep.fastsim import DEFAULT_GRID, fastsim, flexibilities
from solver.creep.kalker import creep_coefficients

G, NU, LOAD, MU = 8.2e10, 0.28, 1.0e4, 0.3
PATCHES = [pytest.param(6e-3, 4e-3, id="a/b=1.5"), pytest.param(3e-3, 6e-3, id="a/b=0.5"),
           pytest.param(8e-3, 1e-3, id="a/b=8"), pytest.param(1e-3, 8e-3, id="a/b=0.125")]


def _forces(xi, eta, phi, a, b, **options):
    return fastsim(xi, eta, phi, LOAD, a, b, friction=MU, shear_modulus=G, poisson=NU,
                   **options)


@pytest.mark.parametrize("a, b", PATCHES)
def test_linear_limit_is_kalkers_linear_theory(a, b):
    """Small creepage: F_x = -G ab C11 ξ, F_y = -G ab C22 η and the spin's lateral force
    -G (ab)^{3/2} C23 φ within 1 % (the flexibilities are chosen for exactly that)."""
    c = creep_coefficients(a, b, G, NU)
    small = 1e-7
    assert _forces(small, 0, 0, a, b)[0] == pytest.approx(-c.f33 * small, rel=0.01)
    assert _forces(0, small, 0, a, b)[1] == pytest.approx(-c.f11 * small, rel=0.01)
    assert _forces(0, 0, small, a, b)[1] == pytest.approx(-c.f12 * small, rel=0.01)


@pytest.mark.parametrize("bound", ["parabolic", "elliptic"])
@pytest.mark.parametrize("a, b", PATCHES)
def test_full_slip_transmits_mu_n_against_the_creepage(a, b, bound):
    """|F| = μN; its direction is that of -(ξ/L1, η/L2), FASTSIM's traction increment."""
    xi, eta = 0.03, -0.04
    fx, fy, _ = _forces(xi, eta, 0.0, a, b, bound=bound)
    assert np.hypot(fx, fy) == pytest.approx(MU * LOAD, rel=1e-9)
    l1, l2, _ = flexibilities(np.array(a), np.array(b), G, NU)
    assert fx / fy == pytest.approx((xi / l1) / (eta / l2), rel=1e-6)
    assert fx < 0 < fy


@pytest.mark.parametrize("a, b", PATCHES)
def test_pure_spin_gives_a_lateral_force_of_kalkers_sign_below_the_linear_value(a, b):
    """Positive spin pushes the wheel towards -y, as in Kalker's linear theory (-C23 φ);
    beyond the linear range the force falls below the linear value and below μN, and has no
    longitudinal part (the patch is symmetric in y)."""
    c = creep_coefficients(a, b, G, NU)
    for phi in (0.1, 1.0, 5.0):
        fx, fy, mz = _forces(0.0, 0.0, phi, a, b)
        assert -c.f12 * phi <= fy < 0.0
        assert -fy < MU * LOAD
        assert abs(fx) < 1e-9 * LOAD
        assert mz < 0.0


def _cases():
    rows = []
    for a, b in [(6e-3, 4e-3), (3e-3, 6e-3), (8e-3, 1e-3), (2e-3, 8e-3)]:
        for size in (3e-5, 1e-4, 3e-4, 1e-3, 3e-3):
            rows += [(size, 0, 0, a, b), (0, size, 0, a, b), (size, size / 2, 0, a, b),
                     (size, size / 2, 0.3, a, b), (0, 0, size * 1e3, a, b)]
    return np.array(rows).T


def test_default_grid_is_within_one_percent_of_a_grid_four_times_finer():
    """Resultant within 1 % of μN of a grid 4× finer in both directions over creepages
    3e-5 … 3e-3 with spin up to 3 1/m, and within 1 % of the finer grid's force itself for
    spin up to 0.3 1/m (the DEFAULT_GRID docstring)."""
    xi, eta, phi, a, b = _cases()
    coarse = np.hypot(*_forces(xi, eta, phi, a, b)[:2])
    strips, elements = DEFAULT_GRID
    fine = np.hypot(*_forces(xi, eta, phi, a, b, grid=(4 * strips, 4 * elements))[:2])
    assert np.max(np.abs(coarse - fine)) < 0.01 * MU * LOAD
    moderate = phi <= 0.3
    assert np.max(np.abs(coarse - fine)[moderate] / fine[moderate]) < 0.01


def test_unloaded_patch_transmits_nothing_and_bad_options_are_refused():
    zero = fastsim(0.01, 0.01, 1.0, 0.0, 5e-3, 5e-3, friction=MU, shear_modulus=G, poisson=NU)
    assert all(v == 0.0 for v in zero)
    with pytest.raises(ValueError, match="bound"):
        _forces(0.01, 0, 0, 5e-3, 5e-3, bound="square")
    with pytest.raises(ValueError, match="grid"):
        _forces(0.01, 0, 0, 5e-3, 5e-3, grid=(1, 10))


@settings(deadline=None, max_examples=60)
@given(xi=st.floats(-0.05, 0.05), eta=st.floats(-0.05, 0.05), phi=st.floats(-10.0, 10.0),
       a=st.floats(1e-3, 1e-2), ratio=st.floats(0.2, 5.0), mu=st.floats(0.05, 0.8))
def test_traction_never_exceeds_the_adhesion_limit(xi, eta, phi, a, ratio, mu):
    fx, fy, _ = fastsim(xi, eta, phi, LOAD, a, a / ratio, friction=mu, shear_modulus=G,
                        poisson=NU, grid=(8, 16))
    assert np.hypot(fx, fy) <= mu * LOAD * (1 + 1e-9)
