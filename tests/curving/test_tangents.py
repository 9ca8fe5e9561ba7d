"""The curving solver's exact contact Jacobian (solver.curving.tangents) against differences.

Every entry of d(outputs)/d(y, ψ, N_L, N_R, λ_L, λ_R, β[, u_L, u_R]) of one wheelset must
match central differences of :func:`solver.curving.wheelset.outputs` to 1e-5 of its
column's largest entry (the differences themselves are good to ~1e-6): tread, two-point
and flange contact on both sides, flexible rails, a drive torque, an excursion beyond the
table and creep coefficients that vary with y (Hertz) all exercise their own terms.
Points sit between table nodes (the tables are linear between nodes).
"""

import numpy as np
import pytest

from solver import presets
from solver.curving.analysis import contact_model
from solver.curving.track import curve
from solver.curving.truck import TruckCurving, TruckInputs
from solver.curving.wheelset import jacobian, outputs

TOLERANCE = 1e-5
LOOSE = 1e-2
"""Tolerance of the zero-load columns (test_unloaded_flange_patch_...)."""
STEP = 1e-6
"""Difference step in units of each variable's scale (mm, mrad, the wheel load, 1)."""


def _model(preset, overrides=None, degree=10.0, drive_torque=0.0):
    spec = presets.load(preset)
    if overrides:
        spec = spec.with_overrides(overrides)
    return contact_model(spec, curve(degree_of_curve=degree), drive_torque)


def _scales(model, n):
    load = model.load_scale
    return np.array([1e-3, 1e-3, load, load, 1.0, 1.0, 1e-3, 1e-3, 1e-3][:n])


def _differences(model, v, curvature, one_sided=False):
    scales, n = _scales(model, v.size), v.size
    jac = np.empty((n, n))
    for j in range(n):
        h = STEP * scales[j]
        up, down = v.copy(), v.copy()
        up[j] += h
        if not one_sided:
            down[j] -= h
        jac[:, j] = ((outputs(model, up[0], up[1], up[2:], curvature)
                      - outputs(model, down[0], down[1], down[2:], curvature))
                     / (up[j] - down[j]))
    return jac


def _point(model, lateral, shares, rails=None):
    load = model.load_scale
    v = [lateral, 4.1e-3, 1.07 * load, 0.94 * load, *shares, 2.3e-4]
    return np.array(v + (list(rails) if rails is not None else []))


def _assert_matches(model, v, curvature, one_sided=False, loose_columns=()):
    """Compared as the truck's Newton solve sees them: rows scaled by the wheel load (force)
    and load × 1 m (moment), columns by the variable scales; each entry to TOLERANCE of the
    largest entry of its row."""
    rows = np.ones(v.size)
    rows[:2] = 1 / model.load_scale
    scale = rows[:, None] * _scales(model, v.size)[None, :]
    _, exact = jacobian(model, v[0], v[1], v[2:], curvature)
    reference = _differences(model, v, curvature, one_sided) * scale
    largest = np.abs(reference).max(axis=1, keepdims=True)
    assert np.all(largest > 0)
    error = np.abs(exact * scale - reference)
    allowed = np.broadcast_to(TOLERANCE * largest, error.shape).copy()
    allowed[:, list(loose_columns)] *= LOOSE / TOLERANCE
    np.testing.assert_array_less(error, allowed)


NEW = "mit-conventional-new-loaded"
KAPPA = curve(degree_of_curve=10).curvature


@pytest.mark.parametrize("lateral, shares", [
    pytest.param(1.03e-3, (0.01, 0.02), id="tread"),
    pytest.param(8.13e-3, (0.4, 0.05), id="two-point-left"),
    pytest.param(10.53e-3, (0.9, 0.1), id="flange-left"),
    pytest.param(-8.27e-3, (0.03, 0.6), id="two-point-right"),
    pytest.param(0.05, (0.97, 0.2), id="beyond-the-table"),
])
def test_rigid_rails_new_wheels(lateral, shares):
    model = _model(NEW)
    _assert_matches(model, _point(model, lateral, shares), KAPPA)


def test_flexible_rails_and_drive_torque():
    model = _model(NEW, {"wheel_rail.rail_lateral_stiffness": 7.3e7}, drive_torque=2.0e3)
    _assert_matches(model, _point(model, 8.43e-3, (0.5, 0.07), rails=(3.13e-4, -0.77e-4)),
                    KAPPA)


def test_heumann_wheels_with_hertz_coefficients_varying_along_y():
    model = _model("mit-conventional-heumann-loaded",
                   {"wheel_rail.creep_coefficient_source": "hertz", "wheel_rail.geometry": {
                       "source": "profiles", "wheel": "heumann", "rail": "worn-rail"}},
                   degree=5.0)
    coefficients = model.coefficients.f11[:, 0, 0]
    assert np.ptp(coefficients) > 0.05 * coefficients.mean()
    _assert_matches(model, _point(model, 6.37e-3, (0.3, 0.04)), KAPPA / 2)


def test_unloaded_flange_patch_has_the_forward_difference_slope():
    """λ = 0: the flange patch carries nothing; the law is saturated at N → 0+, so a
    forward step in λ sees μ·dN along the creep direction (solver.curving.tangents). The
    forward difference approaches that limit only as (step)^(1/3) (the f12·ξsp share of
    F'_y, ∝ N against N^(2/3)), hence the wider tolerance on the λ columns."""
    model = _model(NEW)
    v = _point(model, 2.11e-3, (0.0, 0.0))
    _assert_matches(model, v, KAPPA, one_sided=True, loose_columns=(4, 5))


def test_the_truck_jacobian_matches_differences_with_hardening_springs():
    """The whole truck (solver.curving.truck_kernel): contact blocks, K, the primary
    springs' slopes near their rounded corners, the breakaway slope, misalignment and
    cant deficiency, at the solved equilibrium of a 10° curve moved off it a little."""
    spec = presets.load(NEW).with_overrides({
        "primary.lateral_breakpoints": ["0.2 mm", "0.3 mm"],
        "primary.lateral_stiffnesses_beyond": ["1e7 N/m", "1e9 N/m"],
        "primary.longitudinal_breakpoint": "0.1 mm",
        "primary.longitudinal_stiffness_beyond": "3e7 N/m",
    })
    condition = curve(degree_of_curve=10, cant_deficiency=0.03)
    truck = TruckCurving(spec, condition, -1, contact_model(spec, condition),
                         TruckInputs(misalignment=(1e-4, 1e-3, -1e-4, 5e-4)))
    x = truck.solve().unknowns + np.random.default_rng(3).normal(0.0, 0.05, truck.size)
    _, exact = truck.residual_and_jacobian(x, condition.curvature)
    reference = np.empty_like(exact)
    for j in range(x.size):
        up, down = x.copy(), x.copy()
        up[j] += STEP
        down[j] -= STEP
        reference[:, j] = (truck.residual(up, condition.curvature)
                           - truck.residual(down, condition.curvature)) / (2 * STEP)
    largest = np.abs(reference).max(axis=1, keepdims=True)
    error = np.abs(exact - reference)
    np.testing.assert_array_less(error, np.broadcast_to(TOLERANCE * largest, error.shape))
