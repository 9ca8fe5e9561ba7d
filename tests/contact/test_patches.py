"""Contact patches: Hertz + Kalker per tread/flange patch, against MIT Table 2.3."""

from __future__ import annotations

import numpy as np
import pytest

from solver.contact import library
from solver.contact.geometry import FLANGE, LEFT, TREAD, contact_table
from solver.contact.patches import (
    FLANGE_ASPECT_LIMIT,
    STEEL_POISSON_RATIO,
    STEEL_YOUNGS_MODULUS,
    patches,
)
from solver.creep.kalker import kalker_coefficient

LBF = 4.4482216152605
INCH = library.INCH
NOMINAL_LOAD = 15000 * LBF
"""Table 2.3 note: coefficients at a nominal contact patch normal load of 15,000 lb."""


@pytest.fixture(scope="module")
def new_wheel():
    return contact_table(library.profile("aar-1-20-new"), library.profile("worn-rail"),
                         library.layout("aar-1-20-new", "worn-rail"), y_max=0.6 * INCH, n=241)


@pytest.mark.parametrize("name, published", [
    pytest.param("f11", 1.09e6, id="T2.3-new-tread-f11"),
    pytest.param("f33", 1.18e6, id="T2.3-new-tread-f33"),
])
def test_new_wheel_tread_coefficients_near_table_2_3(new_wheel, name, published):
    """Half-Kalker tread coefficients at 15,000 lb within 20 % of Table 2.3; the rail crown
    radius of the reconstruction (10 in) is ours, the report's came from its ref. [22]."""
    half = patches(new_wheel, 0.0, NOMINAL_LOAD).creep.scaled(0.5)
    assert getattr(half, name)[LEFT, TREAD] / LBF == pytest.approx(published, rel=0.20)


def test_flange_patch_is_capped_at_a_over_b_10(new_wheel):
    at_flange = patches(new_wheel, 0.33 * INCH, NOMINAL_LOAD)
    a, b = at_flange.a[LEFT, FLANGE], at_flange.b[LEFT, FLANGE]
    assert a / b > FLANGE_ASPECT_LIMIT  # Hertz gives a longer patch; Kalker sees a/b = 10
    shear_modulus = STEEL_YOUNGS_MODULUS / (2 * (1 + STEEL_POISSON_RATIO))
    expected = shear_modulus * a * b * kalker_coefficient("C22", 10.0, STEEL_POISSON_RATIO)
    assert at_flange.creep.f11[LEFT, FLANGE] == pytest.approx(expected, rel=1e-12)


def test_no_patch_where_the_region_does_not_touch(new_wheel):
    """Before flange contact the flange region's closest point is not a local minimum of the
    clearance (it lies on the region's edge): no ellipse is formed there."""
    displaced = patches(new_wheel, 0.2 * INCH, NOMINAL_LOAD)
    assert np.isnan(displaced.a[LEFT, FLANGE])


def test_one_displacement_interpolates_as_np_interp():
    """The one-bracket path (creep_forces asks one y at a time) gives np.interp's values to
    the last bit, at nodes, between them, beyond the ends and where values are infinite."""
    from solver.contact import tables
    from solver.contact.patches import at_displacement, points_at

    table = tables.pair_table("s1002", "uic60")
    ys = np.concatenate([np.linspace(-0.016, 0.016, 97), table.y[::10]])
    names = ("gap", "wheel_position", "contact_angle", "interior")
    for y in ys:
        one, many = points_at(table, y, names), points_at(table, np.array([y]), names)
        for name in names:
            np.testing.assert_array_equal(one[name], many[name][0])
        np.testing.assert_array_equal(at_displacement(table, y, table.points.gap),
                                      at_displacement(table, np.array([y]),
                                                      table.points.gap)[0])
