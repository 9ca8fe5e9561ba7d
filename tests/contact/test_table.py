"""Constraint tables (solver.contact.table, table_io): built from profiles, written and read
back bit-identically, and refused with the offending column named when they break a rule."""

from __future__ import annotations

import numpy as np
import pytest

from solver.contact import table_io
from solver.contact.conicity import equivalent_conicity
from solver.contact.geometry import FLANGE, LEFT, RIGHT, TREAD
from solver.contact.table import FIELDS, ConstraintTable, TableError
from solver.contact.tables import pair_table

ARRAYS = ("y", "roll", *FIELDS)


@pytest.fixture(scope="module")
def new_wheel():
    return ConstraintTable.of(pair_table("aar-1-20-new", "worn-rail"), "aar-1-20-new/worn-rail")


def assert_same(a: ConstraintTable, b: ConstraintTable) -> None:
    for name in ARRAYS:
        np.testing.assert_array_equal(getattr(a, name), getattr(b, name), err_msg=name)
    assert a.symmetric == b.symmetric and a.name == b.name


@pytest.mark.parametrize("suffix", [".csv", ".json"])
def test_written_and_read_back_bit_identical(new_wheel, tmp_path, suffix):
    path = tmp_path / f"table{suffix}"
    table_io.write(new_wheel, path)
    assert_same(table_io.read(path), new_wheel)


def test_the_profile_pair_and_its_table_agree(new_wheel):
    contact = pair_table("aar-1-20-new", "worn-rail")
    np.testing.assert_array_equal(new_wheel.rolling_radius_difference(),
                                  contact.rolling_radius_difference())
    assert new_wheel.flange_contact_displacement() == contact.flange_contact_displacement()
    assert new_wheel.flange_contact_type() == "two-point"
    assert equivalent_conicity(new_wheel, 0.003) == equivalent_conicity(contact, 0.003)


def test_units_in_the_header_are_converted_to_si(new_wheel):
    columns = table_io.to_columns(new_wheel)
    scaled = {}
    for header, values in columns.items():
        unit = "mm" if header.endswith("[m]") else "deg"
        factor = 1e3 if unit == "mm" else 180 / np.pi
        scaled[header.split(" [")[0] + f" [{unit}]"] = [
            None if v is None else v * factor for v in values]
    back = table_io.from_columns(scaled, name=new_wheel.name)
    for name in ARRAYS:
        np.testing.assert_allclose(getattr(back, name), getattr(new_wheel, name),
                                   rtol=1e-12, atol=1e-15)


def _columns(table: ConstraintTable) -> dict[str, list]:
    return table_io.to_columns(table)


@pytest.mark.parametrize("edit, column", [
    (lambda c: c.update({"y [m]": [v + 1e-4 for v in c["y [m]"]]}), "y"),
    (lambda c: c["y [m]"].__setitem__(3, c["y [m]"][5]), "y"),
    (lambda c: c["left_tread_rolling_radius [m]"].__setitem__(7, None),
     "left_tread_rolling_radius"),
    (lambda c: c["roll [rad]"].__setitem__(7, float("inf")), "roll [rad]"),
    (lambda c: c.pop("right_tread_gap [m]"), "right_tread_gap"),
    (lambda c: c.update({"y [kg]": c.pop("y [m]")}), "y [kg]"),
    (lambda c: c.update({"y": c.pop("y [m]")}), "y"),
    (lambda c: c["right_tread_contact_angle [rad]"].__setitem__(
        10, c["right_tread_contact_angle [rad]"][10] + 1e-3), "right_*_contact_angle"),
])
def test_a_broken_rule_names_the_column(new_wheel, edit, column):
    columns = _columns(new_wheel)
    edit(columns)
    with pytest.raises(TableError) as info:
        table_io.from_columns(columns)
    assert info.value.column == column


def test_an_asymmetric_table_must_say_so(new_wheel):
    columns = _columns(new_wheel)
    columns["right_tread_rolling_radius [m]"] = [
        v + 1e-4 for v in columns["right_tread_rolling_radius [m]"]]
    with pytest.raises(TableError, match="declare the table asymmetric"):
        table_io.from_columns(columns)
    table = table_io.from_columns(columns, symmetry="asymmetric")
    assert not table.symmetric
    loaded = table_io.loads_csv(table_io.dumps_csv(table))
    assert not loaded.symmetric


def test_a_flange_point_has_all_four_values_or_none(new_wheel):
    columns = _columns(new_wheel)
    i = int(np.flatnonzero(new_wheel.flange_exists()[:, LEFT])[0])
    columns["left_flange_contact_angle [rad]"][i] = None
    with pytest.raises(TableError) as info:
        table_io.from_columns(columns)
    assert info.value.column == "left_flange_contact_angle"


def test_flange_columns_may_be_left_out(new_wheel):
    columns = {k: v for k, v in _columns(new_wheel).items() if "_flange_" not in k}
    table = table_io.from_columns(columns)
    assert not table.flange_exists().any()
    assert table.flange_contact_displacement() is None
    np.testing.assert_array_equal(table.filled("rolling_radius")[..., FLANGE],
                                  table.rolling_radius[..., TREAD])
    assert np.isfinite(table.filled("gap")[:, RIGHT]).all()


def test_centre_coefficients_are_the_central_slopes(new_wheel):
    from solver.contact.conicity import nominal_conicity
    contact = pair_table("aar-1-20-new", "worn-rail")
    centre = new_wheel.centre_coefficients(0.7071)
    assert centre.conicity == pytest.approx(nominal_conicity(contact), rel=1e-12)
    assert centre.contact_angle == pytest.approx(np.arctan(1 / 20), rel=1e-3)
    assert abs(centre.contact_angle_difference) < 1e-9  # a cone: δ is constant
    c = new_wheel.centre_index()
    slope = ((new_wheel.roll[c + 1] - new_wheel.roll[c - 1])
             / (new_wheel.y[c + 1] - new_wheel.y[c - 1]))
    assert centre.roll_coefficient == pytest.approx(0.7071 * slope, rel=1e-12)


def test_linear_models_take_the_coefficients_from_the_geometry():
    from solver import presets
    from solver.stability import analyze
    base = presets.load("mit-conventional-heumann")
    from_table = base.with_overrides({"wheel_rail.linear_from_geometry": True})
    centre = ConstraintTable.of(pair_table("heumann", "worn-rail")).centre_coefficients(
        base.wheelset.contact_half_distance)
    explicit = base.with_overrides({
        "wheel_rail.conicity": centre.conicity, "wheel_rail.contact_angle": centre.contact_angle,
        "wheel_rail.contact_angle_difference": centre.contact_angle_difference,
        "wheel_rail.roll_coefficient": centre.roll_coefficient})
    assert analyze(from_table).critical_speed == pytest.approx(
        analyze(explicit).critical_speed, rel=1e-12)
    assert analyze(from_table).critical_speed != pytest.approx(
        analyze(base).critical_speed, rel=1e-3)


def test_the_cli_writes_an_asymmetric_pair_as_an_asymmetric_table(tmp_path):
    import subprocess
    import sys
    path = tmp_path / "worn-left.csv"
    subprocess.run([sys.executable, "-m", "app.cli", "contact", "aar-1-20-new/worn-rail",
                    "--wheel-right", "heumann", "--table-out", str(path)], check=True,
                   capture_output=True, timeout=300)
    table = table_io.read(path)
    assert not table.symmetric
    assert "# symmetry: asymmetric" in path.read_text()
    assert table.y.size == 241 and table.y[table.centre_index()] == 0.0


def test_centre_coefficients_of_an_asymmetric_table_are_taken_at_its_equilibrium():
    """A table whose Δr crosses zero at y0 ≠ 0 (wheels that differ) is linearised about y0,
    where the nominal conicity is taken, not about y = 0: the Heumann pair shifted by five
    nodes keeps its centre coefficients (on the old code δ0 moved by 5 nodes' worth of Δ)."""
    symmetric = ConstraintTable.of(pair_table("heumann", "worn-rail"))
    moved = ConstraintTable(  # moved(y) = symmetric(y + 5 nodes): Δr = 0 at y0 = -5 nodes
        y=symmetric.y[:-5], symmetric=False,
        **{name: getattr(symmetric, name)[5:] for name in ("roll", *FIELDS)})
    expected, got = symmetric.centre_coefficients(0.7071), moved.centre_coefficients(0.7071)
    for name in ("conicity", "contact_angle", "contact_angle_difference", "roll_coefficient"):
        assert getattr(got, name) == pytest.approx(getattr(expected, name), rel=1e-9), name


def test_tables_read_separately_compare_equal_by_value(new_wheel, tmp_path):
    """Equality by value (NaN flange points equal): a spec re-parsed for every study point
    reads its table file again, and comparing its wheel_rail with the last point's raised."""
    path = tmp_path / "t.json"
    table_io.write(new_wheel, path)
    first, second = table_io.read(path), table_io.read(path)
    assert first is not second and first == second
    shifted = ConstraintTable(y=first.y, roll=first.roll, rolling_radius=first.rolling_radius
                              + 1e-6, contact_angle=first.contact_angle,
                              lateral_position=first.lateral_position, gap=first.gap,
                              name=first.name)
    assert shifted != first and first != "a table"
