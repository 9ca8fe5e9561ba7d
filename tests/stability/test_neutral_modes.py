"""Neutral (undamped) modes: round-off on their damping is neither stable nor unstable
(``solver.stability.modal.NEUTRAL_DAMPING``; docs/validation.md, "Neutral modes")."""

from __future__ import annotations

import numpy as np
import pytest

from solver import presets, stability
from solver.stability.modal import NEUTRAL_DAMPING, damping_ratios, least_damped
from tests.stability.chapter7_reductions import rigid_freight_car_from_mit


def test_round_off_on_an_undamped_mode_is_neutral():
    neutral = 10j + np.array([2e-15, -2e-15])
    damped = -0.5 + 3j
    assert damping_ratios(neutral).tolist() == [0.0, 0.0]
    zeta, frequency = least_damped(np.array([neutral[0], neutral[1], damped]))
    assert zeta == pytest.approx(0.5 / abs(damped))
    assert frequency == pytest.approx(3 / (2 * np.pi))
    zeta, frequency = least_damped(neutral)
    assert (zeta, frequency) == (0.0, pytest.approx(10 / (2 * np.pi)))


def test_a_growing_mode_beyond_the_tolerance_stays_unstable():
    unstable = 10j + 10 * NEUTRAL_DAMPING * 10.0  # ζ = -10 tolerances at 10 rad/s
    zeta, _ = least_damped(np.array([unstable, -0.5 + 3j]))
    assert zeta < 0


def test_undamped_stiff_modes_leave_the_critical_speed_unchanged():
    """The check-5 mapping of the MIT car with undamped rigid springs: its kHz side-frame
    modes are neutral (ζ = ±1e-16 read as a kinematic instability at 0.5 m/s before the
    tolerance)."""
    mit = presets.load("mit-conventional-new")
    damped = stability.analyze(rigid_freight_car_from_mit(mit))
    undamped = stability.analyze(rigid_freight_car_from_mit(mit, rigid_damping=0.0))
    assert not undamped.kinematic_instability
    assert undamped.critical_speed == pytest.approx(damped.critical_speed, rel=1e-5)
    assert undamped.frequency_at_critical == pytest.approx(damped.frequency_at_critical,
                                                           rel=1e-5)
