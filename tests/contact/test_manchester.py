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
