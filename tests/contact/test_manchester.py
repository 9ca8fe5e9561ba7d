"""The Manchester contact benchmark A-2.2 set-up runs for every case and both wheels."""

from __future__ import annotations

import numpy as np
import pytest

from solver.contact import manchester


def test_grid_is_the_benchmarks():
    assert len(manchester.LATERAL) == 21 and manchester.LATERAL[-1] == pytest.approx(0.010)
    assert len(manchester.YAW) == 21 and manchester.YAW[-1] == pytest.approx(0.024)


@pytest.mark.parametrize("law", ["fastsim", "polach", "mit-heuristic"])
def test_flange_contact_at_8_mm_pushes_the_wheelset_back(law):
    r = manchester.case(0.008, 0.0, law)
    assert [p.region for p in r.patches] == ["flange", "tread"]
    assert r.force[1] < -1.0e4


@pytest.mark.slow
@pytest.mark.parametrize("law", ["fastsim", "polach", "mit-heuristic"])
def test_every_case_gives_finite_forces_on_both_wheels_within_the_adhesion_limit(law):
    for r in manchester.cases(law):
        assert {p.side for p in r.patches} == {"left", "right"}
        for p in r.patches:
            assert np.isfinite([p.normal_force, p.longitudinal_force, p.lateral_force]).all()
            assert np.hypot(p.longitudinal_force, p.lateral_force) <= (
                manchester.FRICTION * p.normal_force * (1 + 1e-9))


def test_two_contact_zones_on_the_flanging_wheel_at_5_mm():
    """A-2.2: at y = 5 mm the left wheel touches at the throat and on the tread (the
    second zone, 0.03 mm above the first in the rigid geometry) and both carry load at
    10 kN; one approach holds them (solver.contact.creep_forces)."""
    r = manchester.case(0.005, 0.0)
    left = [p for p in r.patches if p.side == "left"]
    assert [p.region for p in left] == ["tread", "second-zone"]
    throat, tread = left
    assert throat.contact_angle > 0.25 > tread.contact_angle
    assert abs(throat.wheel_position - tread.wheel_position) > 5e-3
    assert 0 < tread.normal_force < throat.normal_force
    vertical = sum(p.normal_force * np.cos(p.contact_plane_angle) for p in left)
    assert vertical == pytest.approx(manchester.LOAD, rel=1e-9)
    assert [p.region for p in manchester.case(0.0055, 0.0).patches] == ["tread", "tread"]
