"""Continuation at K_PX 1e7 N/m, where the branch from the Hopf point never restabilises and
the stable hunting starts from the ramp's cycles (solver.nonlinear.continuation). Its own
file, so that pytest-xdist runs these two long computations (~2-4 min each) beside the rest
of test_continuation.py instead of after it."""

import pytest

from solver.nonlinear import critical_speed

STIFF_KPX = {"primary.longitudinal_stiffness": 1e7}


@pytest.fixture(scope="module")
def stiff_kpx(wagon):
    return critical_speed(wagon.with_overrides(STIFF_KPX))


@pytest.mark.slow
def test_stiff_kpx_stable_orbits_reach_below_the_ramp(stiff_kpx):
    """K_PX 1e7 N/m: the R-symmetric branch from the Hopf point (72.9 m/s) never
    restabilises; from the ramp's cycles (not R-symmetric: full-period shooting) the stable
    orbits are followed down, stretch after stretch, to the fold that ends the lowest
    (50.38 m/s), below the ramp's figure. Below it a run still hunts without a stable
    periodic orbit, so the result stays the ramp's, with that stretch attached
    (docs/validation.md)."""
    diagram = stiff_kpx.bifurcation
    assert stiff_kpx.method == "ramp" and diagram.origin == "attractor"
    assert diagram.points[-1].stable is False and any(p.stable for p in diagram.points)
    assert stiff_kpx.fold_speed == pytest.approx(diagram.critical_speed)
    assert stiff_kpx.fold_speed < stiff_kpx.critical_speed - 0.5
    assert all(point.residual <= 1e-4 for point in diagram.points)


@pytest.mark.slow
def test_stiff_kpx_stable_orbits_are_insensitive_to_round_off(wagon, stiff_kpx):
    """A 1e-12 relative change of K_PX sends the ramp to other attractors (its lowest
    persisting cycle 52.47 instead of 51.53 m/s; the issue's 49.2 against 52.5), but the
    continuation ends on the same lowest stable stretch."""
    perturbed = critical_speed(wagon.with_overrides(
        {"primary.longitudinal_stiffness": 1e7 * (1.0 + 1e-12)}))
    assert perturbed.fold_speed == pytest.approx(stiff_kpx.fold_speed, abs=0.05)
