"""A mis-assembled model is refused with a message naming what is wrong."""

from __future__ import annotations

import numpy as np
import pytest

from solver.assembly import Body, VehicleModel, WheelRailContact, ground, spring_damper
from solver.assembly.elements import Y
from solver.mechanics.assembly import WheelsetForceBlocks

WHEELSET = Body("wheelset1", ("lateral", "yaw"), {"lateral": 1.0, "yaw": 1.0})
TRACK = ground()
BLOCKS = WheelsetForceBlocks(np.eye(2), np.zeros((2, 2)), np.eye(2))


def test_unknown_body_of_an_element():
    spring = spring_damper("primary", WHEELSET.point(), Body("frame").point(), Y, 1.0)
    with pytest.raises(ValueError, match="element 'primary' measures unknown bodies"):
        VehicleModel((WHEELSET,), (spring,), ())


def test_contact_needs_lateral_and_yaw():
    with pytest.raises(ValueError, match="wheel/rail contact on 'track'"):
        VehicleModel((WHEELSET, TRACK), (), (WheelRailContact("track", BLOCKS),))


def test_constraint_on_unknown_coordinate():
    frame = Body("truck", ("lateral",), constraints={"roll": {"wheelset9.lateral": 1.0}})
    with pytest.raises(ValueError, match=r"truck\.roll is constrained to unknown"):
        VehicleModel((WHEELSET, frame), (), ())


def test_duplicate_body_names_and_a_wrong_order():
    with pytest.raises(ValueError, match="body names must be unique"):
        VehicleModel((WHEELSET, WHEELSET), (), ())
    with pytest.raises(ValueError, match="order must name each coordinate once"):
        _ = VehicleModel((WHEELSET,), (), (), order=("wheelset1.lateral",)).dofs
