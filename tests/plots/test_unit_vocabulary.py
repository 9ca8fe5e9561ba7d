"""One unit vocabulary (issue 30): a dimensionless quantity is "-" in every label, no
negative zero is printed, legends carry no trailing " -", and a study row carries only the
outputs of its kind."""

from __future__ import annotations

import json
from types import SimpleNamespace

import pytest

from app.cli.choices import Units
from app.cli.output import Column
from app.plots.study import Field
from app.plots.units import number, pretty
from app.studies.service import OUTPUTS, result_row


@pytest.mark.parametrize("unit", ["1", "dimensionless", "-"])
def test_a_dimensionless_unit_is_a_dash(unit):
    assert pretty(unit) == "-"
    assert Column("L/V", unit).header(Units.si) == "L/V [-]"


@pytest.mark.parametrize(("value", "spec", "text"), [
    (-2e-5, ".3f", "0.000"), (-0.0, ".3f", "0.000"), (-0.0004, ".4g", "-0.0004"),
    (-0.012, ".3f", "-0.012"), (0.0, ".2f", "0.00")])
def test_no_negative_zero(value, spec, text):
    assert number(value, spec) == text
    assert Column("ζ", "1", digits=spec).cell(value, Units.si) == text


def test_a_dimensionless_legend_entry_has_no_unit():
    axis = Field("wheel_rail.conicity", "dimensionless").axis([0.05, 0.1], "si")
    assert axis.value_label(0.05).endswith("= 0.05")
    stiffness = Field("primary.lateral_stiffness", "N/m").axis([1e6, 2e6], "si")
    assert stiffness.value_label(1e6).endswith("= 1 MN/m")


@pytest.mark.parametrize("kind", list(OUTPUTS))
def test_a_study_row_carries_only_its_kind_s_outputs(kind):
    names = [name for name, _ in OUTPUTS[kind]]
    everything = {name: 1.0 for table in OUTPUTS.values() for name, _ in table}
    point = SimpleNamespace(index=3, point={"wheel_rail.conicity": 0.1},
                            outputs={**everything, names[0]: None}, error=None)
    row = json.loads(result_row(point, names).model_dump_json())
    assert set(row) == {"index", "point", "error", *names}
    assert row[names[0]] is None  # a null output of its own kind stays (e.g. stable)
