"""Coulomb and clearance elements of the assembled model (``solver.assembly.elements``):
their characteristic in ``VehicleModel.forces`` and their linearisation about centred
running in ``linear_system`` (stuck; gap open), and the named-spring breakaway."""

from __future__ import annotations

from dataclasses import fields

import numpy as np
import pytest

from solver.assembly import (
    Body,
    Breakaway,
    Clearance,
    Coulomb,
    SpringDamper,
    VehicleModel,
    ground,
    spring_damper,
)
from solver.assembly.elements import Y

BODY = Body("body", ("lateral",), {"lateral": 10.0})
TRACK = ground()
STIFFNESS, DAMPING = 2.0e6, 3.0e3


def _model(element: SpringDamper) -> VehicleModel:
    return VehicleModel((BODY, TRACK), (element,), ())


def _as(kind: type[SpringDamper], element: SpringDamper, **extra: float) -> SpringDamper:
    return kind(**{f.name: getattr(element, f.name) for f in fields(SpringDamper)}, **extra)


SPRING = spring_damper("stop", BODY.point(), TRACK.point(), Y, STIFFNESS, DAMPING)


def _force(model: VehicleModel, y: float) -> float:
    return float(model.forces(np.array([y]), np.zeros(1), 1.0)[0])


def test_coulomb_sticks_then_slides_at_its_limit():
    """f = clip(k·s, -F, F): the spring while |k·s| ≤ F, exactly ±F beyond; the model's
    forces take it at its linearisation (stuck: k·s)."""
    limit = 4.0e3
    element = _as(Coulomb, SPRING, limit=limit)
    assert isinstance(element, Coulomb)
    assert element.spring_force(1e-3) == pytest.approx(STIFFNESS * 1e-3)
    for s in (3e-3, 1e-2, -5e-2):
        assert element.spring_force(s) == np.sign(s) * limit
    assert element.sliding(3e-3) and not element.sliding(1e-3)
    assert _force(_model(element), 3e-3) == pytest.approx(-STIFFNESS * 3e-3)


def test_clearance_touches_only_past_its_gap():
    """f = -(k_0·y + k_s·(y - clip(y, -g, g))): k_0 alone inside ±g, the stop beyond."""
    gap, inner = 5e-3, 1.0e5
    model = _model(Clearance("stop", SPRING.deflection, inner, gap=gap,
                             stop_stiffness=STIFFNESS))
    for y in (0.0, 2e-3, -gap):
        assert _force(model, y) == pytest.approx(-inner * y)
    assert _force(model, 8e-3) == pytest.approx(-inner * 8e-3 - STIFFNESS * 3e-3)
    assert _force(model, -8e-3) == pytest.approx(inner * 8e-3 + STIFFNESS * 3e-3)


def test_a_parallel_friction_surface_is_its_damper_in_the_linear_model():
    """Linearised sliding: no stiffness, the damper (c_eq) alone."""
    friction = _as(Coulomb, SPRING, limit=10.0, stuck_in_linear_model=False)
    linear = _model(friction).linear_system()
    np.testing.assert_array_equal(linear.stiffness, np.zeros((1, 1)))
    assert linear.damping_suspension[0, 0] == DAMPING


@pytest.mark.parametrize("element", [
    _as(Coulomb, SPRING, limit=10.0),
    _as(Clearance, SPRING, gap=1e-3, stop_stiffness=5 * STIFFNESS),
])
def test_linearisation_about_centred_running(element: SpringDamper):
    """Stuck Coulomb: its stick stiffness and its damper (the spec's equivalent viscous
    damping), bitwise the spring/damper pair's; open clearance: its inner stiffness and
    damper; a clearance without a gap has its stop engaged."""
    linear = _model(element).linear_system()
    spring = _model(SPRING).linear_system()
    np.testing.assert_array_equal(linear.damping_suspension, spring.damping_suspension)
    np.testing.assert_array_equal(linear.stiffness, spring.stiffness)
    if isinstance(element, Clearance):
        closed = _as(Clearance, SPRING, gap=0.0, stop_stiffness=5 * STIFFNESS)
        assert _model(closed).linear_system().stiffness[0, 0] == 6 * STIFFNESS


def test_breakaway_turns_a_named_spring_into_a_coulomb_element():
    model = _model(SPRING).with_breakaways([Breakaway("stop", 50.0)])
    (element,) = model.elements
    assert isinstance(element, Coulomb) and element.limit == 50.0
    assert element.damping == DAMPING and element.stiffness == STIFFNESS
    with pytest.raises(ValueError, match=r"breakaway elements not in the model: \['none'\]"):
        _model(SPRING).with_breakaways([Breakaway("none", 1.0)])


def test_invalid_limits_are_refused():
    with pytest.raises(ValueError, match="limit must be >= 0"):
        _as(Coulomb, SPRING, limit=-1.0)
    with pytest.raises(ValueError, match="gap and stop stiffness must be >= 0"):
        _as(Clearance, SPRING, gap=-1.0)
