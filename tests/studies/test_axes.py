"""Study axes on optional fields and groups (``app.studies.axes``): an optional number or
a field of an optional group that the base sets can be varied; a field of a group the base
leaves unset gets a 422 naming the axis field."""

import pytest

from app.errors import InvalidInput
from app.studies.axes import resolve, resolve_solve_for
from app.studies.schemas import Axis
from solver import presets
from solver.studies import SolveFor


@pytest.fixture(scope="module")
def freight():
    return presets.load("freight-three-piece")


def test_a_field_of_an_optional_group_set_in_the_base_is_an_axis(freight):
    axes = resolve([Axis(field="secondary.snubber.friction_force", values=["4 kN", "8 kN"])],
                   freight)
    assert (axes[0].unit, axes[0].values) == ("N", [4000.0, 8000.0])


def test_an_optional_number_unset_in_the_base_is_an_axis():
    axes = resolve([Axis(field="wheel_rail.conicity_amplitude", values=["2 mm", "3 mm"])],
                   presets.load("mit-conventional-new"))
    assert (axes[0].unit, axes[0].values) == ("m", [0.002, 0.003])


def test_a_field_of_an_unset_group_gets_422_naming_it(freight):
    data = freight.model_dump()
    data["secondary"]["snubber"] = None
    base = type(freight).parse(data)
    with pytest.raises(InvalidInput) as axis_error:
        resolve([Axis(field="secondary.snubber.friction_force", values=["4 kN"])], base)
    with pytest.raises(InvalidInput) as solve_error:
        resolve_solve_for(SolveFor(field="secondary.snubber.friction_force",
                                   bracket=(1e3, 1e4)), base)
    for error, where in ((axis_error, "axes.0.field"), (solve_error, "options.solve_for.field")):
        (field, message), = error.value.errors
        assert field == where
        assert "secondary.snubber is not set" in message
        assert "secondary.snubber.friction_force" in message
