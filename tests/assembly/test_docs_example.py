"""The two-axle wagon of docs/architecture.md ("The assembled vehicle model"), run as
written: a new family from one spec class and one assembly function hunts, and its
suspension does not resist a rigid motion of the vehicle."""

from __future__ import annotations

import re
import sys
import types
from dataclasses import replace
from pathlib import Path

import numpy as np
import pytest

from solver import presets
from solver.stability.critical_speed import scan

ARCHITECTURE = Path(__file__).parents[2] / "docs" / "architecture.md"


@pytest.fixture(scope="module")
def example() -> types.ModuleType:
    """The documented code block executed as a module (pydantic resolves its annotations
    through ``sys.modules``)."""
    text = ARCHITECTURE.read_text(encoding="utf-8")
    code = re.search(r"```python\n(.*?)```", text[text.index("## The assembled vehicle model"):],
                     re.S)
    assert code is not None
    module = types.ModuleType("two_axle_wagon_example")
    sys.modules[module.__name__] = module
    exec(compile(code.group(1), str(ARCHITECTURE), "exec"), module.__dict__)
    yield module
    del sys.modules[module.__name__]


def test_the_documented_family_assembles_and_hunts(example):
    locomotive = presets.load("locomotive-4axle").model_dump(mode="json")
    spec = example.TwoAxleWagonSpec.parse({
        "carbody": {"mass": 20000.0, "roll_inertia": 30000.0, "yaw_inertia": 2.0e5,
                    "half_wheelbase": 4.5, "cg_height_above_primary": 1.2},
        "wheelset": locomotive["wheelset"], "primary": locomotive["primary"],
        "wheel_rail": locomotive["wheel_rail"],
    })
    model = example.two_axle_wagon(spec)
    system = model.linear_system()
    assert system.dofs == ("wheelset1.lateral", "wheelset1.yaw", "wheelset2.lateral",
                           "wheelset2.yaw", "carbody.lateral", "carbody.yaw", "carbody.roll")
    critical = scan(system).critical_speed
    assert critical is not None and 10.0 < critical < 134.0
    suspension = replace(model, contacts=()).linear_system().stiffness
    for lateral, yaw in ((1e-3, 0.0), (0.0, 1e-3)):
        q = model.rigid_motion(lateral, yaw)
        assert np.abs(suspension @ q).max() <= 1e-12 * np.abs(suspension).max() * 1e-3
