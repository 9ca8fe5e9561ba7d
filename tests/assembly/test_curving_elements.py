"""Curving with the Coulomb and clearance elements (``solver.assembly.elements``) at their
state: the physics of tests/assembly/test_curving_physics.py for the families with every
element (mirror symmetry, tangent track at zero curvature, the power balance), a
Coulomb element sliding at exactly ±F and the equilibrium continuous as F → ∞, a clearance
closing only past its gap, and the elements reported in the curving result."""

from __future__ import annotations

import math

import numpy as np
import pytest

from solver import presets
from solver.assembly import Clearance, Coulomb, three_piece
from solver.assembly.curving import CLEARANCE_SMOOTHING, CurvingState
from solver.curving import CurveCondition, analyze
from tests.assembly.curving_cases import (
    BUMP_STOPS,
    ELEMENT_CASES,
    FamilyCase,
    mirror_names,
)

CASES = list(ELEMENT_CASES)
FLANGING = 300.0


def _elements(case: FamilyCase) -> dict[str, Coulomb | Clearance]:
    return {e.name: e for e in case.model(case.spec()).elements
            if isinstance(e, Coulomb | Clearance)}


@pytest.mark.parametrize("name", CASES)
def test_mirror_symmetry(name: str) -> None:
    """The left-hand curve is the mirror image, the elements' states and force magnitudes
    with it (a left element's on the right)."""
    case = ELEMENT_CASES[name]
    right, left = (case.solve(FLANGING, 0.05, direction) for direction in (1, -1))
    for coordinate, mirrored_name in mirror_names(case).items():
        value, mirrored = right.coordinates[coordinate], left.coordinates[mirrored_name]
        expected = value if coordinate.endswith(".longitudinal") else -value
        assert mirrored == pytest.approx(expected, abs=1e-9, rel=1e-6), coordinate

    def summary(state: CurvingState) -> list[tuple[str, float]]:
        return sorted((e.state, round(abs(e.force), 3)) for e in state.elements)

    assert summary(left) == summary(right)
    assert {e.state for e in right.elements} >= {"sliding" if "freight" in name else "closed"}


@pytest.mark.parametrize("name", CASES)
def test_zero_curvature_is_tangent_track(name: str) -> None:
    """κ = 0: every body centred, every friction surface stuck and every clearance open,
    no element force."""
    tangent = ELEMENT_CASES[name].solve(math.inf)
    assert max(abs(v) for v in tangent.coordinates.values()) < 1e-12
    assert {e.state for e in tangent.elements} <= {"stuck", "open"}
    assert max(abs(e.force) for e in tangent.elements) < 1e-6


@pytest.mark.parametrize("cant_deficiency", [0.0, 0.1])
@pytest.mark.parametrize("radius", [600.0, 300.0])
@pytest.mark.parametrize("name", CASES)
def test_power_balance(name: str, radius: float, cant_deficiency: float) -> None:
    state = ELEMENT_CASES[name].solve(radius, cant_deficiency)
    assert state.power_balance_error <= 1e-9
    assert state.residual < 1e-9


def test_coulomb_elements_slide_at_exactly_their_limit() -> None:
    """Garg's car at 300 m, 0.1 rad: the wedges and centre plates slide at exactly ±F, the
    warp below its breakaway moment is the spring k_w·δ exactly (stuck), above it ±M_w."""
    case = ELEMENT_CASES["freight-three-piece+warp"]
    elements = _elements(case)
    state = case.solve(FLANGING, 0.1)
    assert {e.state for e in state.elements} == {"stuck", "sliding"}
    for e in state.elements:
        element = elements[e.name]
        assert isinstance(element, Coulomb)
        if e.state == "sliding":
            assert abs(e.force) == element.limit
            assert abs(element.stiffness * e.stretch) > element.limit
        else:
            assert e.force == pytest.approx(element.stiffness * e.stretch, rel=1e-12)
            assert abs(e.force) < element.limit


def test_stuck_is_the_linear_spring_as_the_limit_grows() -> None:
    """A breakaway limit far above its torque is the linear warp spring: the same
    equilibrium as without it (to round-off), and continuously so."""
    linear = FamilyCase("freight-three-piece").solve(FLANGING, 0.1)
    q = np.array(list(linear.coordinates.values()))
    for limit in (1e6, 1e8, 1e9):
        stuck = FamilyCase("freight-three-piece",
                           (("secondary.warp_breakaway_moment", limit),)).solve(FLANGING, 0.1)
        np.testing.assert_allclose(list(stuck.coordinates.values()), q, rtol=1e-9,
                                   atol=1e-12 * np.abs(q).max())
        assert {e.state for e in stuck.elements if e.name.endswith("warp")} == {"stuck"}


def test_a_rigid_stick_is_rigid() -> None:
    """A tenth of the wedges' and centre plate's stuck deflection (three_piece.RIGID_STICK)
    moves no result beyond 1e-4 of it: the penalty stiffness is rigid."""
    base = FamilyCase("freight-three-piece").solve(600.0)
    original = three_piece.RIGID_STICK
    try:
        three_piece.RIGID_STICK = original / 10
        stiffer = FamilyCase("freight-three-piece").solve(600.0)
    finally:
        three_piece.RIGID_STICK = original
    q, q_stiff = (np.array(list(s.coordinates.values())) for s in (base, stiffer))
    assert np.abs(q - q_stiff).max() < 1e-4 * max(np.abs(q).max(), 1e-3)
    assert stiffer.flanging_wheel_work == pytest.approx(base.flanging_wheel_work, rel=1e-4)


def _bump_stop_case(gap: float) -> FamilyCase:
    return FamilyCase("locomotive-4axle", (("secondary.lateral_bump_stop_gap", gap),
                                           BUMP_STOPS[1]))


def test_a_clearance_closes_only_past_its_gap() -> None:
    """The four-axle locomotive at 300 m, 0.1 rad: with the gap beyond the free truck-
    carbody deflection δ_0 the stops stay open, with no force, and the equilibrium is the
    one without them (to round-off); with the gap inside δ_0 they close, |δ| > g, and
    carry k_s·(|δ| - g - w/2) (w: the rounded corner past the gap, CLEARANCE_SMOOTHING·g)."""
    free = FamilyCase("locomotive-4axle").solve(FLANGING, 0.1)
    wide = _bump_stop_case(0.2).solve(FLANGING, 0.1)
    deflections = [abs(e.stretch) for e in wide.elements]
    assert {e.state for e in wide.elements} == {"open"}
    for gap, expected in ((1.2 * max(deflections), "open"), (0.5 * min(deflections), "closed")):
        state = _bump_stop_case(gap).solve(FLANGING, 0.1)
        assert {e.state for e in state.elements} == {expected}
        if expected == "open":
            assert all(e.force == 0.0 for e in state.elements)
            np.testing.assert_allclose(list(state.coordinates.values()),
                                       list(free.coordinates.values()), rtol=1e-9, atol=1e-14)
            continue
        stiffness = BUMP_STOPS[1][1]
        for e in state.elements:
            assert abs(e.stretch) > gap
            corner = CLEARANCE_SMOOTHING * gap
            assert abs(e.force) == pytest.approx(stiffness * (abs(e.stretch) - gap - corner / 2),
                                                 rel=1e-9)
            assert abs(e.stretch) < max(deflections)


def test_the_curving_result_reports_the_elements() -> None:
    """``curving.analyze`` of Garg's car lists its wedges and centre plates with their
    state; a locomotive without clearances lists none."""
    spec = presets.load("freight-three-piece")
    result = analyze(spec, CurveCondition(radius=300.0, cant_deficiency=0.1))
    assert result.elements is not None
    assert {e.name for e in result.elements} == set(_elements(FamilyCase("freight-three-piece")))
    assert {e.state for e in result.elements} == {"sliding"}
    assert analyze(presets.load("locomotive-6axle"),
                   CurveCondition(radius=300.0)).elements == []


def test_side_bearer_friction_slides_at_its_limit_and_linearises_to_its_damper() -> None:
    """``secondary.side_bearer_friction`` (constant-contact side bearers): in the linear
    model its c_eq on each bearer's longitudinal slip, ∓d·ψ of the bolster-carbody yaw, adds
    exactly 2·d²·c_eq of yaw damping between bolster and carbody and no stiffness; on a
    300 m curve, where the truck turns under the carbody, each bearer slides at ±F, the two
    of a truck in opposite senses (a moment 2·F·d against the turn)."""
    from solver.spec.three_piece import FrictionDamper

    spec = presets.load("freight-three-piece")
    bearing = {"friction_force": 4000.0, "amplitude": 0.002, "frequency": 1.5}
    with_bearers = spec.with_overrides({"secondary.side_bearer_friction": bearing})
    plain = three_piece.freight_car(spec).linear_system()
    rubbing = three_piece.freight_car(with_bearers).linear_system()
    assert np.array_equal(rubbing.stiffness, plain.stiffness)
    d = spec.secondary.side_bearer_half_spacing
    c = 2 * d**2 * FrictionDamper(**bearing).equivalent_damping
    change = rubbing.damping_suspension - plain.damping_suspension
    index = {name: k for k, name in enumerate(plain.dofs)}
    expected = np.zeros_like(change)
    for bolster in ("bolster1.yaw", "bolster2.yaw"):
        b, body = index[bolster], index["carbody.yaw"]
        expected[b, b] += c
        expected[body, body] += c
        expected[b, body] -= c
        expected[body, b] -= c
    np.testing.assert_allclose(change, expected, rtol=0, atol=1e-9 * c)
    assert not [e for e in analyze(spec, CurveCondition(radius=FLANGING)).elements or []
                if "side_bearer" in e.name]
    result = analyze(with_bearers, CurveCondition(radius=FLANGING))
    bearers = [e for e in result.elements or [] if "side_bearer" in e.name]
    assert len(bearers) == 4 and {e.state for e in bearers} == {"sliding"}
    assert {abs(e.force) for e in bearers} == {4000.0}
    for truck in ("bolster1", "bolster2"):
        left, right = (next(e.force for e in bearers if e.name == f"{truck}.side_bearer{s}"
                            "_friction") for s in "LR")
        assert left == -right
