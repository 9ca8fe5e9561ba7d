"""The wagon's exact contact Jacobian (``solver.nonlinear.contact.tread_jacobian``, complex
step; issue 25): against Richardson-extrapolated central differences of the same compiled
law, for every creep law, at the centred operating point of wagon42's linearisation, off
centre and in two-point (flange) contact; and the linear critical speed it gives against
the frozen reference's (central differences with a 1e-9 step), crossings refined tightly."""

from __future__ import annotations

import numpy as np
import pytest
from scipy.optimize import brentq

from solver import presets
from solver.assembly.wagon import wagon
from solver.creep.compiled import COMPILED_LAWS
from solver.nonlinear import parameters as P
from solver.nonlinear.contact import tread_jacobian, wheelset_contact
from solver.stability.critical_speed import SpeedGrid, least_damped_ratio, scan
from tests.reference.wagon42 import freight_wagon_model

PRESET = "indian-freight-empty"
STEP = 1e-7
"""Central-difference step in every state (SI): the differences of 2h and h extrapolated,
(4 D(h/2) − D(h))/3, leave O(h⁴) truncation and a round-off ε·|F|/h, ≈ 1e-9 of a row's
largest entry here. A step of 1e-6 crosses a FASTSIM element's adhesion/slip change off
centre (6e-4), one of 1e-8 is round-off-bound (2e-8)."""
AGREEMENT = 1e-8
"""Bound on |exact − extrapolated| over each row's largest entry (measured ≤ 5.9e-9, at
the centred point at 90 m/s; ≤ 3.4e-9 off centre, ≤ 1.3e-10 in two-point contact)."""
CROSSING_TOLERANCE = 1e-10
"""m/s: the crossings of the assembled and reference models are refined this far."""


def _states(p: np.ndarray) -> list[tuple[np.ndarray, int]]:
    """(y_W, ψ_W, ẏ_W, ψ̇_W, y_RL, y_RR), left contact mode: the operating point of the
    linearisation (centred, the rails at their static deflection), a tread state off centre,
    and the left wheel 0.1 mm past the flange clearance in two-point contact."""
    rails = wagon(presets.load(PRESET))._operating_rails(p)
    return [(np.array([0.0, 0.0, 0.0, 0.0, rails[0], rails[1]]), 0),
            (np.array([2e-3, 1e-3, 0.01, 0.005, 3e-5, -3e-5]), 0),
            (np.array([p[P.FLANGE_CLEARANCE] + 1e-4, 1e-3, 0.01, 0.005, 1e-4, -3e-5]), 1)]


def _differences(state: np.ndarray, flange: int, p: np.ndarray, step: float) -> np.ndarray:
    """Central differences of (F_Y, M_Z, F_RL, F_RR) with the loads converged (tolerance 0)."""
    columns = []
    for e in np.eye(6) * step:
        forward = wheelset_contact(*(state + e), flange, 0, p, 0.0)[:4]
        backward = wheelset_contact(*(state - e), flange, 0, p, 0.0)[:4]
        columns.append((np.array(forward) - np.array(backward)) / (2.0 * step))
    return np.array(columns).T


@pytest.mark.parametrize("law", COMPILED_LAWS)
@pytest.mark.parametrize("speed", [10.0, 90.0])
def test_contact_jacobian_is_the_extrapolated_differences(law, speed):
    spec = presets.load(PRESET).with_overrides({"wheel_rail.creep_law": law})
    p = P.pack(spec, speed)
    for state, flange in _states(p):
        exact = tread_jacobian(state, flange, 0, p)
        coarse = _differences(state, flange, p, STEP)
        extrapolated = (4.0 * _differences(state, flange, p, STEP / 2) - coarse) / 3.0
        scale = np.abs(exact).max(axis=1, keepdims=True)
        assert (np.abs(exact - extrapolated) / scale).max() < AGREEMENT, (state, flange)


def test_critical_speed_against_the_reference_with_tight_crossings():
    """Both crossings refined to 1e-10 m/s (not the scan's 1e-4): 44.127142 m/s either way,
    1.8e-8 apart (the reference's round-off)."""
    spec = presets.load(PRESET)
    ours, reference = wagon(spec).linear_model(), freight_wagon_model(spec)
    rough = scan(reference, SpeedGrid()).critical_speed
    assert rough is not None
    crossings = [brentq(lambda v, m=m: least_damped_ratio(m, v), rough - 1e-3, rough + 1e-3,
                        xtol=CROSSING_TOLERANCE) for m in (ours, reference)]
    assert crossings[0] == pytest.approx(crossings[1], rel=1e-7)
    assert crossings[0] == pytest.approx(44.127142, abs=1e-6)
