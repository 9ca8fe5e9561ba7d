"""The wagon on a contact table (issue 10): the two-zone profile measured on a table."""

from __future__ import annotations

import math

import numpy as np
import pytest

from solver.contact import table_io, two_zone
from solver.contact.geometry import FLANGE, LEFT, RIGHT, TREAD
from solver.contact.table import ConstraintTable
from solver.contact.tables import pair_constraints
from solver.nonlinear import parameters as P
from solver.spec.base import SpecError


def idealised_table(wagon) -> ConstraintTable:
    """The paper's own idealised wheel (Section 2) written as a constraint table: a cone of
    conicity λ at δ_T = atan λ up to y_FC, a flange point at δ_F and r_F whose vertical gap
    closes as (y_FC - y) tan δ_F, roll λ y / a."""
    wr, ws = wagon.wheel_rail, wagon.wheelset
    profile = wr.two_zone_profile(ws)
    lam, a, r0 = wr.conicity, ws.contact_half_distance, ws.rolling_radius
    y = np.round(np.arange(-120, 121) * 1e-4, 10)
    shape = (y.size, 2, 2)
    radius, angle = np.full(shape, np.nan), np.full(shape, np.nan)
    position, gap = np.full(shape, np.nan), np.full(shape, np.nan)
    for side, excursion in ((LEFT, y), (RIGHT, -y)):
        lead = (wr.flange_clearance - excursion) * math.tan(wr.flange_contact_angle)
        radius[:, side, TREAD] = r0 + lam * excursion
        angle[:, side, TREAD] = profile.tread_contact_angle
        position[:, side, TREAD] = a
        gap[:, side, TREAD] = np.maximum(-lead, 0.0)
        flanged = excursion > 0
        radius[flanged, side, FLANGE] = profile.flange_radius
        angle[flanged, side, FLANGE] = wr.flange_contact_angle
        position[flanged, side, FLANGE] = a - 0.02
        gap[flanged, side, FLANGE] = np.maximum(lead[flanged], 0.0)
    return ConstraintTable(y=y, roll=lam * y / a, rolling_radius=radius, contact_angle=angle,
                           lateral_position=position, gap=gap, name="idealised")


def on_table(wagon, table: ConstraintTable, tmp_path, **overrides):
    path = tmp_path / "table.json"
    table_io.write(table, path)
    return wagon.with_overrides({"wheel_rail.geometry": {"source": "table", "file": str(path)},
                                 **overrides})


def test_idealised_profile_is_the_papers(wagon):
    """Without a table: δ_T = atan λ and r_F = r_0 + λ y_FC + y_FCTOL tan δ_F (Section 3.4)."""
    profile = wagon.wheel_rail.two_zone_profile(wagon.wheelset)
    assert profile.tread_contact_angle == math.atan(0.125)
    assert profile.flange_radius == pytest.approx(0.5 + 0.125 * 0.008 + 0.001 * math.tan(
        math.radians(70)), abs=1e-12)


def test_wagon_on_a_table_of_its_own_idealised_wheel_is_the_same_wagon(wagon, tmp_path):
    """Read back from a file, the table gives the model the same five numbers, so the same
    parameter vector."""
    tabled = on_table(wagon, idealised_table(wagon), tmp_path)
    assert np.allclose(P.pack(tabled, 40.0), P.pack(wagon, 40.0), rtol=1e-9, atol=1e-12)


def test_a_profile_pair_gives_the_tables_centre_and_flange_point(wagon):
    """S1002 on UIC60 (r_0 0.46 m): λ, δ_T from the centre, y_FC where the flange touches,
    δ_F and r_F of the flange point there."""
    spec = wagon.with_overrides({
        "wheelset.rolling_radius": "0.46 m",
        "wheel_rail.geometry": {"source": "profiles", "wheel": "s1002", "rail": "uic60"}})
    table = pair_constraints("s1002", "uic60")
    profile = spec.wheel_rail.two_zone_profile(spec.wheelset)
    centre = table.centre_coefficients(spec.wheelset.contact_half_distance)
    assert profile.conicity == centre.conicity
    assert profile.tread_contact_angle == centre.contact_angle
    assert profile.flange_clearance == table.flange_contact_displacement()
    assert 0.9 < profile.flange_contact_angle < 1.3  # 54°: the flange root, where it touches
    assert profile.flange_radius > spec.wheelset.rolling_radius + 0.005
    p = P.pack(spec, 40.0)
    assert p[P.CONICITY] == profile.conicity and p[P.FLANGE_CLEARANCE] == profile.flange_clearance


@pytest.mark.parametrize(("overrides", "message"), [
    ({"wheel_rail.geometry": {"source": "profiles", "wheel": "s1002", "rail": "uic60"}},
     "differs from wheelset.rolling_radius"),
])
def test_a_table_of_another_wheel_is_refused_naming_the_field(wagon, overrides, message):
    with pytest.raises(SpecError, match=rf"wheel_rail\.geometry: .*{message}"):
        wagon.with_overrides(overrides)


def test_tables_the_two_zone_wheel_cannot_stand_for_are_refused(wagon):
    table = idealised_table(wagon)
    no_flange = ConstraintTable(
        y=table.y, roll=table.roll, rolling_radius=table.rolling_radius,
        contact_angle=table.contact_angle, lateral_position=table.lateral_position,
        gap=np.where(np.isfinite(table.gap[..., FLANGE])[..., None] & (np.arange(2) == FLANGE),
                     np.maximum(table.gap, 1.0), table.gap))
    r0 = wagon.wheelset.rolling_radius
    with pytest.raises(ValueError, match="no flange contact"):
        two_zone.from_table(no_flange, r0, wagon.wheelset.contact_half_distance)
    lopsided = ConstraintTable(
        y=table.y, roll=table.roll, rolling_radius=table.rolling_radius + np.where(
            np.arange(2)[:, None] == RIGHT, 1e-4, 0.0), contact_angle=table.contact_angle,
        lateral_position=table.lateral_position, gap=table.gap, symmetric=False)
    with pytest.raises(ValueError, match="asymmetric"):
        two_zone.from_table(lopsided, r0, wagon.wheelset.contact_half_distance)
