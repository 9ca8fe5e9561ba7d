"""The MIT geometry rebuilt from the report's statements (solver.contact.mit_tables): the
shipped CSV files are the construction, and each table has what the report states
(Table 2.3 centre values, 14.0 in, 0.32 in two-point jump, single-point Heumann climb, 65°)."""

from __future__ import annotations

import numpy as np
import pytest

from solver import curving, presets
from solver.contact import mit_tables
from solver.contact.table import FIELDS
from solver.spec import SpecError

INCH = 0.0254
TABLE_2_3 = {  # λ, δ0, Δ, σ (Table 2.3, 'WHEEL RAIL INTERACTION PARAMETERS'), and the
    # precision each is met to: the printed digits for the new wheel (its 1:20 cone has λ
    # 0.0521 with the wheelset's roll), exactly for the Heumann wheel (imposed)
    "mit-new-aar-1-20": ((0.05, 0.05, 0.0, 0.05), 0.005),
    "mit-heumann": ((0.20, 0.195, 4.0, 0.17), 1e-9),
}


@pytest.mark.parametrize("name", mit_tables.names())
def test_the_shipped_file_is_the_construction(name):
    built, shipped = mit_tables.build(name), mit_tables.builtin_table(name)
    for field in ("y", "roll", *FIELDS):
        np.testing.assert_array_equal(getattr(shipped, field), getattr(built, field), field)
    assert shipped.symmetric and shipped.name == name


@pytest.mark.parametrize("name", mit_tables.names())
def test_centre_values_are_table_2_3s(name):
    centre = mit_tables.builtin_table(name).centre_coefficients(mit_tables.TABLE_2_3_HALF_DISTANCE)
    got = (centre.conicity, centre.contact_angle, centre.contact_angle_difference,
           centre.roll_coefficient)
    expected, precision = TABLE_2_3[name]
    assert got == pytest.approx(expected, abs=precision)


@pytest.mark.parametrize("name, contact", [("mit-new-aar-1-20", "two-point"),
                                           ("mit-heumann", "single-point")])
def test_the_flange_statements_of_app_f_1_2_hold(name, contact):
    table = mit_tables.builtin_table(name)
    assert table.rolling_radius[table.centre_index(), 0, 0] == pytest.approx(14.0 * INCH, abs=1e-8)
    assert table.flange_contact_type() == contact
    assert np.degrees(np.nanmax(table.contact_angle)) == pytest.approx(65.0, abs=0.01)
    if contact == "two-point":
        assert table.flange_contact_displacement() == pytest.approx(0.32 * INCH, abs=0.001 * INCH)


def test_a_spec_selects_a_builtin_table_by_name_and_curving_runs_on_it():
    spec = presets.load("mit-conventional-heumann-loaded").with_overrides({
        "wheel_rail.wheel_profile": None, "wheel_rail.rail_profile": None,
        "wheel_rail.geometry": {"source": "table", "builtin": "mit-heumann"}})
    assert spec.wheel_rail.constraint_table() is mit_tables.builtin_table("mit-heumann")
    result = curving.analyze(spec, degree_of_curve=10)
    assert result.trucks[0].power_balance_error < 1e-6


def test_an_unknown_builtin_table_names_the_field():
    with pytest.raises(SpecError) as info:
        presets.load("mit-conventional-new").with_overrides({
            "wheel_rail.wheel_profile": None, "wheel_rail.rail_profile": None,
            "wheel_rail.geometry": {"source": "table", "builtin": "mit-old"}})
    field, message = info.value.errors[0]
    assert field.startswith("wheel_rail.geometry") and "mit-heumann" in message


def test_the_linear_models_on_the_heumann_table_are_table_2_3s():
    """λ, δ0, Δ, σ from the table's centre (linear_from_geometry) give the critical speed of
    Table 2.3's coefficients: the stability tables are unaffected by the rebuilt geometry."""
    from solver.stability import analyze
    base = presets.load("mit-conventional-heumann")
    on_table = base.with_overrides({
        "wheel_rail.wheel_profile": None, "wheel_rail.rail_profile": None,
        "wheel_rail.geometry": {"source": "table", "builtin": "mit-heumann"},
        "wheel_rail.linear_from_geometry": True})
    assert analyze(on_table).critical_speed == pytest.approx(analyze(base).critical_speed,
                                                             rel=1e-9)
