"""The assembled model reproduces the hand-derived truck6, vehicle15, loco17, loco21 and
freight25 (issue 25): the same M, C, K up to a permutation of the coordinates, and the
same linear critical speed for every preset and for 24 random specs per configuration."""

from __future__ import annotations

import numpy as np
import pytest

from solver import presets
from solver.stability.critical_speed import SpeedGrid, first_crossings, scan
from solver.stability.tracking import track
from tests.assembly.configurations import (
    BY_NAME,
    CONFIGURATIONS,
    MATRICES,
    PRESET_CASES,
    in_order_of,
    random_specs,
)

MATRIX_TOLERANCE = 1e-10
"""Largest entry difference relative to the largest entry of the hand-derived matrix."""
SPEED_TOLERANCE = 1e-3


def _assert_same_matrices(spec, configuration) -> None:
    hand = configuration.hand_derived(spec)
    assembled = configuration.assembled(spec).linear_system()
    assert sorted(assembled.dofs) == sorted(hand.dofs)
    permuted = in_order_of(assembled, hand.dofs)
    for name in MATRICES:
        reference = getattr(hand, name)
        scale = np.abs(reference).max() or 1.0
        assert np.abs(permuted[name] - reference).max() <= MATRIX_TOLERANCE * scale, name


@pytest.mark.parametrize(("configuration", "preset"), PRESET_CASES)
def test_matrices_equal_hand_derived_for_every_preset(configuration, preset):
    _assert_same_matrices(presets.load(preset), BY_NAME[configuration])


@pytest.mark.parametrize("configuration", CONFIGURATIONS, ids=lambda c: c.name)
def test_matrices_equal_hand_derived_for_random_specs(configuration):
    for spec in random_specs(configuration):
        _assert_same_matrices(spec, configuration)


@pytest.mark.parametrize(("configuration", "preset"), PRESET_CASES)
def test_critical_speed_of_every_preset(configuration, preset):
    spec, c = presets.load(preset), BY_NAME[configuration]
    hand = scan(c.hand_derived(spec)).critical_speed
    assembled = scan(c.assembled(spec).linear_system()).critical_speed
    assert (hand is None) == (assembled is None)
    if hand is not None:
        assert assembled == pytest.approx(hand, rel=SPEED_TOLERANCE)


@pytest.mark.parametrize("configuration", CONFIGURATIONS, ids=lambda c: c.name)
def test_critical_speed_of_random_specs(configuration):
    specs = random_specs(configuration)
    hand = first_crossings([configuration.hand_derived(s) for s in specs])
    assembled = first_crossings([configuration.assembled(s).linear_system() for s in specs])
    np.testing.assert_array_equal(np.isnan(hand), np.isnan(assembled))
    finite = np.isfinite(hand)
    assert finite.sum() >= len(specs) // 2, "most random specs should hunt within range"
    np.testing.assert_allclose(assembled[finite], hand[finite], rtol=SPEED_TOLERANCE)


@pytest.mark.parametrize(("configuration", "preset"), [
    ("truck6-front", "mit-fsr1-new"), ("vehicle15", "mit-conventional-new"),
    ("loco17", "locomotive-4axle"), ("loco21", "locomotive-6axle"),
    ("freight25", "freight-three-piece")])
def test_mode_tracking_runs_unchanged_and_names_the_same_branches(configuration, preset):
    """The tracking of ``stability.analyze`` on the assembled system: the same named
    branches go unstable at the same speeds. (Which of two modes shared by identical front
    and rear trucks gets which name, and even how many branches a pair of equal
    frequencies splits into, is decided by rounding: freight25 gives 16 or 17 branches for
    matrices equal to 1e-16. So the stable branches are not compared; the matrices are,
    in test_matrices_equal_*.)"""
    spec, c = presets.load(preset), BY_NAME[configuration]
    family = configuration.split("-")[0]

    def branches(system):
        speeds = SpeedGrid().speeds()
        values, vectors = np.linalg.eig(system.state_matrices(speeds))
        return track(system, speeds, values, vectors, family)

    hand, assembled = branches(c.hand_derived(spec)), branches(c.assembled(spec).linear_system())
    unstable = [{b.name: b.critical_speed for b in found if b.critical_speed is not None}
                for found in (hand, assembled)]
    assert unstable[0].keys() == unstable[1].keys()
    for name, speed in unstable[0].items():
        assert unstable[1][name] == pytest.approx(speed, rel=SPEED_TOLERANCE), name
