"""``wheel_rail.creep_law`` in the curving solvers (App. H truck and assembled curving):
every law solves with the power balance F-33, Kalker linear is the heuristic's
small-creepage limit, and a law without a contact ellipse is refused by name."""

from __future__ import annotations

from dataclasses import replace

import pytest

from solver import curving, presets
from solver.assembly.curving import AssembledCurving
from solver.creep.compiled import COMPILED_LAWS, law_index
from solver.spec import SpecError
from tests.assembly.curving_cases import FamilyCase, condition


def _mit(law: str, **overrides: object):
    return presets.load("mit-conventional-new").with_overrides(
        {"wheel_rail.creep_law": law, **overrides})


@pytest.mark.parametrize("law", COMPILED_LAWS)
def test_every_law_curves_the_mit_truck_with_the_power_balance(law):
    result = curving.analyze(_mit(law), degree_of_curve=3)
    for truck in result.trucks:
        assert truck.power_balance_error < 1e-6
        assert truck.total_work > 0


@pytest.mark.parametrize("law", COMPILED_LAWS)
def test_every_law_curves_the_assembled_locomotive_with_the_power_balance(law):
    case = FamilyCase("locomotive-4axle")
    equations = case.equations(condition(600.0))
    contact = replace(equations.contact, creep_law=law_index(law))
    state = AssembledCurving(equations.model, contact, equations.curve, 1, []).solve()
    assert state.power_balance_error <= 1e-9
    assert state.residual < 1e-9
    assert state.total_work > 0


@pytest.mark.parametrize("family, radius", [("mit", 10000.0), ("locomotive-4axle", 1500.0)])
def test_kalker_linear_is_the_heuristics_small_creepage_limit(family, radius):
    """ε(β) → 1 as β = F'/(μN) → 0: with a friction so large that no patch saturates, the
    heuristic's equilibrium on a gentle curve (tread contact) is Kalker linear's."""
    equations = FamilyCase(family).equations(condition(radius))
    states = {}
    for law, friction in (("kalker-linear", equations.contact.friction),
                          ("mit-heuristic", 1e6)):
        contact = replace(equations.contact, creep_law=law_index(law), friction=friction)
        states[law] = AssembledCurving(equations.model, contact, equations.curve, 1,
                                       []).solve()
    for w in states["mit-heuristic"].wheelsets:
        assert max(w.flange_share) < 0.02  # tread contact (smoothed corner)
    assert states["kalker-linear"].total_work == pytest.approx(
        states["mit-heuristic"].total_work, rel=1e-4)
    for a, b in zip(states["kalker-linear"].wheelsets, states["mit-heuristic"].wheelsets,
                    strict=True):
        assert a.lateral == pytest.approx(b.lateral, rel=1e-4, abs=1e-8)
        assert a.yaw == pytest.approx(b.yaw, rel=1e-4, abs=1e-9)


def test_fastsim_on_coefficients_without_an_ellipse_is_refused_by_name():
    with pytest.raises(SpecError, match="creep_law"):
        _mit("fastsim", **{"wheel_rail.tread.f22": 0.0})


def test_the_spec_s_creep_law_reaches_a_locomotive_s_curving_through_the_registry():
    """``curving.analyze`` of an assembled family builds its contact with the spec's
    ``wheel_rail.creep_law`` (a law that was not passed on would give the heuristic's
    equilibrium again)."""
    spec = presets.load("locomotive-4axle")
    condition_ = curving.CurveCondition(radius=300.0, cant_deficiency=0.1)
    heuristic = curving.analyze(spec, condition_)
    fastsim = curving.analyze(spec.with_overrides({"wheel_rail.creep_law": "fastsim"}),
                              condition_)
    assert fastsim.trucks[0].flanging_wheel_work != pytest.approx(
        heuristic.trucks[0].flanging_wheel_work, rel=0.01)
