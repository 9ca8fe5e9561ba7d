"""The loaded MIT twins curve on the geometry docs/validation.md validates (issue 30): the
Heumann twins on the rebuilt ``mit-heumann`` table, said in their source line, with the
profile pair one override away; the unloaded presets (stability) keep their profile pairs."""

from __future__ import annotations

import json

import pytest

from solver import curving, presets
from solver.contact import mit_tables
from solver.contact.tables import pair_constraints
from solver.presets import mit

HEUMANN_TWINS = [f"mit-{design}-heumann-loaded" for design in ("conventional", "ssr", "fsr1",
                                                                 "fsr2")]
PROFILE_PAIR = json.loads(mit.PROFILE_PAIR_OVERRIDE.split("=", 1)[1] % "heumann")


@pytest.mark.parametrize("name", HEUMANN_TWINS)
def test_heumann_twins_are_on_the_rebuilt_table_and_say_so(name):
    preset = presets.get(name)
    spec = preset.spec()
    assert spec.wheel_rail.constraint_table() is mit_tables.builtin_table("mit-heumann")
    assert "rebuilt mit-heumann table" in preset.source
    assert mit.PROFILE_PAIR_OVERRIDE % "heumann" in preset.source
    unloaded = presets.load(name.removesuffix("-loaded"))
    assert unloaded.wheel_rail.wheel_profile == "heumann" and unloaded.wheel_rail.geometry is None


def test_the_profile_pair_is_one_override_away():
    spec = presets.load("mit-conventional-heumann-loaded").with_overrides(
        {"wheel_rail.geometry": PROFILE_PAIR})
    table = spec.wheel_rail.constraint_table()
    assert table is pair_constraints("heumann", "worn-rail")


def test_new_wheel_twins_keep_the_pair_whose_table_is_the_rebuilt_one():
    preset = presets.get("mit-conventional-new-loaded")
    assert preset.spec().wheel_rail.wheel_profile == "aar-1-20-new"
    assert "mit-new-aar-1-20" in preset.source


def test_hertz_coefficients_take_a_profile_pair_geometry():
    """creep_coefficient_source 'hertz' reads the pair from wheel_rail.geometry too."""
    from solver.curving.analysis import creep_coefficient_set

    on_pair = presets.load("mit-conventional-heumann-loaded").with_overrides(
        {"wheel_rail.geometry": PROFILE_PAIR, "wheel_rail.creep_coefficient_source": "hertz"})
    by_names = presets.load("mit-conventional-heumann").with_overrides(
        {"wheel_rail.creep_coefficient_source": "hertz"})
    table = on_pair.wheel_rail.constraint_table()
    assert creep_coefficient_set(on_pair, table).f11 == pytest.approx(
        creep_coefficient_set(by_names, table).f11)


@pytest.mark.slow
def test_the_heumann_twin_curves_as_the_validated_rebuilt_case():
    """The issue's case: 10° curve, baseline conventional truck, loaded, Heumann wheels:
    244 N on the rebuilt table (what docs/validation.md validates), 192 N on the pair."""
    default = curving.analyze(presets.load("mit-conventional-heumann-loaded"), degree_of_curve=10)
    pair = curving.analyze(presets.load("mit-conventional-heumann-loaded").with_overrides(
        {"wheel_rail.geometry": PROFILE_PAIR}), degree_of_curve=10)
    assert default.flanging_wheel_work == pytest.approx(244.2, abs=0.5)
    assert pair.flanging_wheel_work == pytest.approx(191.6, abs=0.5)
