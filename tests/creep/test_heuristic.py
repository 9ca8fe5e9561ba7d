"""App. G heuristic saturation: hand-computed values and the μN bound."""

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from solver.creep.heuristic import (
    creep_forces,
    saturation,
    saturation_coefficient,
    saturation_slope,
)


@pytest.mark.parametrize(
    "beta, epsilon",
    [
        pytest.param(0.0, 1.0, id="G-11-zero"),
        pytest.param(1.5, 1 - 0.5 + 2.25 / 27, id="G-11-1.5"),
        pytest.param(3.0, 1 / 3, id="G-11-knee"),
        pytest.param(6.0, 1 / 6, id="G-11-sliding"),
    ],
)
def test_saturation_coefficient_table(beta, epsilon):
    assert saturation_coefficient(beta) == pytest.approx(epsilon, rel=1e-12)


def test_saturation_continuous_at_knee():
    below, above = saturation_coefficient([3 - 1e-9, 3 + 1e-9])
    assert below == pytest.approx(above, rel=1e-8)


@settings(deadline=None)
@given(
    xi_x=st.floats(-0.1, 0.1), xi_y=st.floats(-0.1, 0.1), xi_sp=st.floats(-3.0, 3.0),
    load=st.floats(1.0, 2e5), mu=st.floats(0.05, 1.0),
)
def test_saturated_force_never_exceeds_adhesion(xi_x, xi_y, xi_sp, load, mu):
    fx, fy, _ = creep_forces(xi_x, xi_y, xi_sp, load, 1e7, 1e4, 50.0, 1e7, mu)
    assert np.hypot(fx, fy) <= mu * load * (1 + 1e-12)


def test_small_creepage_gives_kalker_linear_forces():
    fx, fy, mz = creep_forces(1e-7, -2e-7, 1e-6, 5e4, 1e7, 2e4, 60.0, 1.1e7, 0.3)
    assert fx == pytest.approx(-1.1e7 * 1e-7, rel=1e-3)
    assert fy == pytest.approx(-1e7 * -2e-7 - 2e4 * 1e-6, rel=1e-3)
    assert mz == pytest.approx(2e4 * -2e-7 - 60.0 * 1e-6, rel=1e-3)


def test_unloaded_patch_transmits_nothing():
    assert creep_forces(0.01, 0.01, 0.1, 0.0, 1e7, 1e4, 50.0, 1e7, 0.3) == (0.0, 0.0, 0.0)


def test_negative_beta_rejected():
    with pytest.raises(ValueError):
        saturation_coefficient(-1.0)


@pytest.mark.parametrize("beta", [0.0, 0.7, 2.9, 3.1, 8.0])
def test_saturation_slope_is_the_derivative_of_g_11(beta):
    h = 1e-6
    low = max(beta - h, 0.0)
    central = (saturation(beta + h) - saturation(low)) / (beta + h - low)
    assert saturation_slope(beta) == pytest.approx(central, rel=1e-6)
