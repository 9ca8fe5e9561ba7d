"""``solver.assembly.linear.LINEAR_MODELS`` against the hand-derived models reached through
``stability.build_model``, under every reading of App. C that ``Assumptions`` offers (the
assumptions reach the assembled wheel/rail contacts unchanged)."""

from __future__ import annotations

import numpy as np
import pytest

from solver import presets, stability
from solver.assembly.linear import LINEAR_MODELS
from solver.stability.wheelrail import Assumptions
from tests.assembly.configurations import in_order_of

READINGS = [Assumptions(), Assumptions(creep_load="wheel_load"), Assumptions(f12_sign=-1.0),
            Assumptions(gyroscopic_sign=0.0), Assumptions(gravitational=False)]
CASES = [("truck6", "mit-fsr2-heumann", "rear"), ("vehicle15", "mit-fsr1-new", "front"),
         ("loco17", "locomotive-4axle", "front"), ("loco21", "locomotive-6axle", "front"),
         ("freight25", "freight-three-piece", "front")]


@pytest.mark.parametrize(("model", "preset", "truck"), CASES)
@pytest.mark.parametrize("assumptions", READINGS, ids=str)
def test_assembled_model_equals_the_registered_hand_derived_one(model, preset, truck,
                                                                assumptions):
    spec = presets.load(preset)
    hand = stability.build_model(spec, model, truck, assumptions)
    assembled = LINEAR_MODELS[model](spec, truck, assumptions)
    assert assembled.dofs == hand.dofs
    for name, matrix in in_order_of(assembled, hand.dofs).items():
        reference = getattr(hand, name)
        assert np.abs(matrix - reference).max() <= 1e-10 * (np.abs(reference).max() or 1.0)

