"""The creep-law registry: one signature, the same linear limit for every law."""

from __future__ import annotations

import numpy as np
import pytest

from solver.creep import CREEP_LAW_NAMES, creep_law
from solver.creep.heuristic import creep_forces as heuristic_patch
from solver.creep.kalker import creep_coefficients

G, NU, MU = 8.2e10, 0.28, 0.3
A, B, LOAD = np.array([6e-3, 3e-3]), np.array([4e-3, 6e-3]), np.array([1e4, 2e4])


def test_registry_names_are_the_spec_names():
    assert CREEP_LAW_NAMES == ("kalker-linear", "mit-heuristic", "fastsim", "polach")
    with pytest.raises(ValueError, match="one of kalker-linear"):
        creep_law("carter")


@pytest.mark.parametrize("name", ["kalker-linear", "mit-heuristic", "fastsim", "polach"])
def test_every_law_has_kalkers_linear_limit(name):
    """Per patch (vectorised over two) and per creepage, F_x, F_y within 1 % of Kalker's
    linear theory (Polach's method weights combined creepages by one stiffness c_jj, so
    each creepage is taken alone)."""
    law = creep_law(name)
    c = creep_coefficients(A, B, G, NU)
    for xi, eta, phi in ((1e-8, 0.0, 0.0), (0.0, -2e-8, 0.0), (0.0, 0.0, 1e-7)):
        fx, fy, _ = law(xi, eta, phi, LOAD, A, B, friction=MU, shear_modulus=G, poisson=NU)
        np.testing.assert_allclose(fx, -c.f33 * xi, rtol=0.01, atol=1e-15)
        np.testing.assert_allclose(fy, -c.f11 * eta - c.f12 * phi, rtol=0.01, atol=1e-15)


def test_mit_heuristic_is_the_app_g_kernel_patch_by_patch():
    c = creep_coefficients(A, B, G, NU)
    xi, eta, phi = 2e-3, 1e-3, 0.5
    law = creep_law("mit-heuristic")
    fx, fy, mz = law(xi, eta, phi, LOAD, A, B, friction=MU, shear_modulus=G, poisson=NU)
    for k in range(2):
        expected = heuristic_patch(xi, eta, phi, LOAD[k], c.f11[k], c.f12[k], c.f22[k],
                                   c.f33[k], MU)
        np.testing.assert_allclose((fx[k], fy[k], mz[k]), expected, rtol=1e-12)


def test_options_are_bound_by_name():
    coarse = creep_law("fastsim", grid=(4, 4))
    fine = creep_law("fastsim")
    args = (1e-3, 0.0, 0.0, LOAD, A, B)
    kw = dict(friction=MU, shear_modulus=G, poisson=NU)
    assert not np.allclose(coarse(*args, **kw)[0], fine(*args, **kw)[0], rtol=1e-4)


@pytest.mark.parametrize("name", ["mit-heuristic", "fastsim", "polach"])
def test_unloaded_patches_transmit_nothing(name):
    fx, fy, mz = creep_law(name)(0.01, 0.01, 1.0, np.array([0.0, 1e4]), A, B, friction=MU,
                                 shear_modulus=G, poisson=NU)
    assert (fx[0], fy[0], mz[0]) == (0.0, 0.0, 0.0)
    assert fx[1] < 0.0
