"""Curves of both directions (issue 26): ``CurveCondition.direction``. A left-hand curve is
the mirror image of the right-hand one with the mirrored misalignment, for every family:
the assembled families solve it (``solver.assembly.curving.AssembledCurving`` with
direction -1), App. H's truck model reflects its right-hand solve
(``solver.curving.mirror``), which the assembled MIT half vehicle checks."""

from __future__ import annotations

from dataclasses import replace
from typing import Any

import numpy as np
import pytest
from pydantic import ValidationError

from solver import curving, presets
from solver.assembly import mit
from solver.assembly.curving import AssembledCurving
from solver.assembly.elements import Breakaway
from solver.curving import CurveCondition, CurvingResult
from solver.curving.analysis import contact_model
from solver.curving.mirror import mirrored_result
from solver.curving.track import curve
from solver.studies.evaluate import evaluate
from solver.studies.options import StudyOptions
from tests.assembly.curving_cases import mit_spec

PRESETS = ("mit-conventional-new", "locomotive-4axle", "locomotive-6axle",
           "freight-three-piece", "indian-freight-empty")
MISALIGNMENT = {"lead_lateral": 1e-3, "lead_yaw": 2e-3, "trailing_lateral": -0.5e-3,
                "trailing_yaw": -1e-3}
MIRRORED = {name: -value for name, value in MISALIGNMENT.items()}


def _flat(value: Any, prefix: str = "") -> dict[str, Any]:
    """A result's JSON as {path: leaf}."""
    if isinstance(value, dict):
        return {k: v for name, item in value.items() for k, v in _flat(item, f"{prefix}.{name}"
                                                                        ).items()}
    if isinstance(value, list):
        return {k: v for i, item in enumerate(value) for k, v in _flat(item, f"{prefix}[{i}]"
                                                                       ).items()}
    return {prefix: value}


def _assert_mirror_image(left: CurvingResult, right: CurvingResult) -> None:
    """The reflection y → -y, stated quantity by quantity: the flanging wheel is the right
    one, its work the right-hand curve's; positions and lateral forces change sign; the
    wheels of each wheelset swap."""
    assert (left.direction, left.outer_side) == ("left", "right")
    assert (right.direction, right.outer_side) == ("right", "left")
    assert left.flanging_wheel_work == pytest.approx(right.flanging_wheel_work, rel=1e-9)
    assert left.flanging_wheel().side == "right"
    assert left.flanging_wheel().work == pytest.approx(right.flanging_wheel().work, rel=1e-9)
    assert left.flanging_wheel().l_over_v == pytest.approx(right.flanging_wheel().l_over_v,
                                                           rel=1e-9)
    for t_left, t_right in zip(left.trucks, right.trucks, strict=True):
        assert t_left.flanging_wheel_work == pytest.approx(t_right.flanging_wheel_work,
                                                           rel=1e-9)
        assert t_left.total_work == pytest.approx(t_right.total_work, rel=1e-9)
        assert t_left.truck_lateral == pytest.approx(-t_right.truck_lateral, rel=1e-8, abs=1e-12)
        assert t_left.truck_yaw == pytest.approx(-t_right.truck_yaw, rel=1e-8, abs=1e-12)
        for w_left, w_right in zip(t_left.wheelsets, t_right.wheelsets, strict=True):
            assert w_left.lateral_excursion == pytest.approx(-w_right.lateral_excursion,
                                                             rel=1e-8, abs=1e-12)
            assert w_left.angle_of_attack == pytest.approx(-w_right.angle_of_attack,
                                                           rel=1e-8, abs=1e-12)
        for wheel, image in zip(t_left.wheels, t_right.wheels, strict=True):
            partner = next(w for w in t_right.wheels
                           if w.wheelset == wheel.wheelset and w.side != wheel.side)
            assert (wheel.wheelset, wheel.side) == (image.wheelset, image.side)
            assert wheel.work == pytest.approx(partner.work, rel=1e-8, abs=1e-9)
            assert wheel.vertical_force == pytest.approx(partner.vertical_force, rel=1e-9)
            assert wheel.lateral_force == pytest.approx(-partner.lateral_force, rel=1e-8,
                                                        abs=1e-6)
            assert wheel.contact == partner.contact


def _assert_elements_mirrored(left: CurvingResult, right: CurvingResult) -> None:
    """Each element of the left-hand curve has an image on the right-hand one of its type
    and state, with a deflection and force of the same size (which one and its sign are
    the model's: wedges left and right swap, lateral and yaw deflections change sign)."""
    def sizes(result: CurvingResult) -> list[tuple[str, str, float, float]]:
        return sorted((e.type, e.state, abs(e.force), abs(e.deflection))
                      for e in result.elements or [])
    for image, element in zip(sizes(left), sizes(right), strict=True):
        assert image[:2] == element[:2]
        assert image[2:] == pytest.approx(element[2:], rel=1e-8, abs=1e-12)


@pytest.mark.parametrize("misalignment", [{}, MISALIGNMENT], ids=["aligned", "misaligned"])
@pytest.mark.parametrize("preset", PRESETS)
def test_a_left_curve_is_the_mirror_image(preset: str, misalignment: dict[str, float]) -> None:
    """On a flanging curve with cant deficiency (and a buff force: outwards on either
    curve) the left-hand curve with the mirrored misalignment is the right-hand curve
    reflected; every reported number agrees with ``mirrored_result`` of the right-hand
    one (for the assembled families a check of that reflection against their own
    left-hand solve)."""
    spec = presets.load(preset)
    right = curving.analyze(spec, CurveCondition(radius=300, cant_deficiency=0.05,
                                                 buff_force=1e5, misalignment=misalignment))
    left = curving.analyze(spec, CurveCondition(
        radius=300, cant_deficiency=0.05, buff_force=1e5, direction="left",
        misalignment={name: -value for name, value in misalignment.items()}))
    _assert_mirror_image(left, right)
    if right.elements is not None:  # the assembled families' Coulomb and clearance elements
        assert left.elements is not None
        with pytest.raises(ValueError, match="elements"):
            mirrored_result(right)
        _assert_elements_mirrored(left, right)
        left, right = (r.model_copy(update={"elements": None}) for r in (left, right))
    reflected, solved = _flat(mirrored_result(right).model_dump()), _flat(left.model_dump())
    assert reflected.keys() == solved.keys()
    for path, value in solved.items():
        if path.endswith("continuation_steps"):
            continue
        if isinstance(value, float):
            assert value == pytest.approx(reflected[path], rel=1e-8, abs=1e-9), path
        else:
            assert value == reflected[path], path


def test_misalignment_keeps_its_sign_on_either_curve() -> None:
    """The misalignment is the vehicle's (y to the left, yaw counter-clockwise): the same
    offsets on the left-hand curve are not the mirror image of the right-hand curve's."""
    spec = presets.load("mit-conventional-new")
    right, left = (curving.analyze(spec, CurveCondition(radius=300, direction=direction,
                                                        misalignment=MISALIGNMENT))
                   for direction in ("right", "left"))
    lead = (right.trucks[0].wheelsets[0].angle_of_attack,
            left.trucks[0].wheelsets[0].angle_of_attack)
    assert abs(lead[0] + lead[1]) > 1e-5


@pytest.mark.parametrize("misalignment", [(0.0,) * 4, tuple(MIRRORED.values())],
                         ids=["aligned", "misaligned"])
def test_app_h_left_curve_is_the_assembled_half_vehicle_on_the_left(
        misalignment: tuple[float, ...]) -> None:
    """App. H's reflected left-hand curve against the assembled MIT half vehicle solving
    the left-hand curve itself (direction -1, the right wheel loaded by the cant
    deficiency): the same equilibrium within the reduction's 0.5 %
    (tests/assembly/test_curving_reduction.py)."""
    spec = mit_spec()
    track = curve(degree_of_curve=10, cant_deficiency=0.05)
    result = curving.analyze(spec, CurveCondition(
        degree_of_curve=10, cant_deficiency=0.05, direction="left",
        misalignment=dict(zip(MISALIGNMENT, misalignment, strict=True))))
    contact = contact_model(spec, track)
    contact = replace(contact, wheel_loads=contact.wheel_loads[::-1].copy())
    names = ("wheelset1.lateral", "wheelset1.yaw", "wheelset2.lateral", "wheelset2.yaw")
    state = AssembledCurving(
        mit.half_vehicle(spec, "front"), contact, track, -1,
        breakaways=[Breakaway("truck.secondary_yaw", spec.secondary.yaw_breakaway_torque)],
        misalignment=dict(zip(names, misalignment, strict=True))).solve()
    front = result.trucks[0]
    assert state.wheelsets[0].lateral < 0  # flanging on the right rail
    assert front.flanging_wheel_work == pytest.approx(
        float(state.wheelsets[0].patches.work[1].sum()), rel=5e-3)
    for k, (w, w_assembled) in enumerate(zip(front.wheelsets, state.wheelsets, strict=True)):
        assert w.lateral_excursion == pytest.approx(w_assembled.lateral, rel=5e-3, abs=1e-5)
        assert w.angle_of_attack == pytest.approx(w_assembled.yaw, rel=5e-3, abs=1e-5)
        np.testing.assert_allclose([wheel.work for wheel in front.wheels[2 * k:2 * k + 2]],
                                   w_assembled.patches.work.sum(axis=1), rtol=5e-3, atol=1.0)


def test_a_direction_is_right_or_left() -> None:
    assert CurveCondition(degree_of_curve=5).direction == "right"
    with pytest.raises(ValidationError, match="direction"):
        CurveCondition(degree_of_curve=5, direction="up")


@pytest.mark.parametrize("preset", ["mit-conventional-new", "locomotive-4axle"])
def test_a_curving_study_passes_the_direction_through(preset: str) -> None:
    """A study's points curve the base condition's way: the rows of a left-hand study are
    the right-hand study's mirror image (the flanging wheel's work and L/V the same, the
    lead angle of attack negated)."""
    points = [{"curve.radius": r} for r in (600.0, 300.0)]
    rows = {direction: evaluate("curving", presets.load(preset), points, StudyOptions(
        curving=CurveCondition(radius=300, cant_deficiency=0.05, direction=direction)))
        for direction in ("right", "left")}
    for right, left in zip(rows["right"], rows["left"], strict=True):
        assert right["error"] is None and left["error"] is None
        for name in ("flanging_wheel_work", "flanging_wheel_l_over_v", "rear_total_work"):
            assert left[name] == pytest.approx(right[name], rel=1e-9), name
        assert left["lead_angle_of_attack"] == pytest.approx(-right["lead_angle_of_attack"],
                                                             rel=1e-8)
