"""The registry's linear models (``stability.build_model``, now the assembled configurations)
against the frozen hand-derived models of ``tests/reference``, under every reading of App. C
that ``Assumptions`` offers (the assumptions reach the assembled wheel/rail contacts
unchanged)."""

from __future__ import annotations

from collections.abc import Callable
from typing import Any

import numpy as np
import pytest

from solver import presets, stability
from solver.mechanics.system import LinearSystem
from solver.stability.wheelrail import Assumptions
from tests.assembly.configurations import in_order_of
from tests.reference import freight25, locomotive, truck6, vehicle15

READINGS = [Assumptions(), Assumptions(creep_load="wheel_load"), Assumptions(f12_sign=-1.0),
            Assumptions(gyroscopic_sign=0.0), Assumptions(gravitational=False)]
HAND_DERIVED: dict[str, Callable[[Any, str, Assumptions], LinearSystem]] = {
    "truck6": truck6.model,
    "vehicle15": lambda spec, _truck, a: vehicle15.model(spec, a),
    "loco17": lambda spec, _truck, a: locomotive.model(spec, a),
    "loco21": lambda spec, _truck, a: locomotive.model(spec, a),
    "freight25": lambda spec, _truck, a: freight25.model(spec, a),
}
CASES = [("truck6", "mit-fsr2-heumann", "rear"), ("vehicle15", "mit-fsr1-new", "front"),
         ("loco17", "locomotive-4axle", "front"), ("loco21", "locomotive-6axle", "front"),
         ("freight25", "freight-three-piece", "front")]


@pytest.mark.parametrize(("model", "preset", "truck"), CASES)
@pytest.mark.parametrize("assumptions", READINGS, ids=str)
def test_registered_model_equals_the_frozen_hand_derived_one(model, preset, truck,
                                                             assumptions):
    spec = presets.load(preset)
    assembled = stability.build_model(spec, model, truck, assumptions)
    hand = HAND_DERIVED[model](spec, truck, assumptions)
    assert assembled.dofs == hand.dofs
    for name, matrix in in_order_of(assembled, hand.dofs).items():
        reference = getattr(hand, name)
        assert np.abs(matrix - reference).max() <= 1e-10 * (np.abs(reference).max() or 1.0)
