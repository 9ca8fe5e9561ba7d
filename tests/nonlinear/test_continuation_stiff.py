"""Continuation at K_PX 1e7 N/m, where the branch from the Hopf point never restabilises and
the stable hunting starts from the ramp's cycles (solver.nonlinear.continuation), and below
whose stable periodic orbits the wagon still hunts (tracked by long runs). Its own file, so
that pytest-xdist runs these two long computations (~2-4 min each) beside the rest of
test_continuation.py instead of after it."""

import pytest

from solver.nonlinear import critical_speed

STIFF_KPX = {"primary.longitudinal_stiffness": 1e7}


@pytest.fixture(scope="module")
def stiff_kpx(wagon):
    return critical_speed(wagon.with_overrides(STIFF_KPX))


@pytest.mark.slow
def test_stiff_kpx_hunting_is_tracked_below_the_stable_orbits(stiff_kpx):
    """K_PX 1e7 N/m: the R-symmetric branch from the Hopf point (72.9 m/s) never
    restabilises; from the ramp's cycles (not R-symmetric: full-period shooting) the stable
    orbits are followed down, stretch after stretch, to the fold that ends the lowest
    (50.38 m/s). Below it the wagon still hunts without a stable periodic orbit; that
    hunting, tracked by 32-s runs in 0.5 m/s steps, stops at 49.4-49.5 m/s
    (docs/validation.md)."""
    diagram = stiff_kpx.bifurcation
    assert stiff_kpx.method == "tracking" and diagram.origin == "attractor"
    assert diagram.points[-1].stable is False and any(p.stable for p in diagram.points)
    assert stiff_kpx.fold_speed == pytest.approx(diagram.critical_speed)
    assert all(point.residual <= 1e-4 for point in diagram.points)
    assert stiff_kpx.critical_speed < stiff_kpx.fold_speed - 0.3
    hunting = [point for point in stiff_kpx.branch if point.persistent]
    assert min(point.speed for point in hunting) == stiff_kpx.critical_speed
    assert any(not point.persistent for point in stiff_kpx.branch)


@pytest.mark.slow
def test_stiff_kpx_result_is_insensitive_to_round_off(wagon, stiff_kpx):
    """A 1e-12 relative change of K_PX sends the ramp to other attractors (its lowest
    persisting cycle 51.53 instead of 52.47 m/s; the issue's 49.2 against 52.5), but the
    continuation ends on the same lowest stable stretch, and the tracking below it stops at
    the same speed to within its transients (0.03 m/s measured)."""
    perturbed = critical_speed(wagon.with_overrides(
        {"primary.longitudinal_stiffness": 1e7 * (1.0 + 1e-12)}))
    assert perturbed.fold_speed == pytest.approx(stiff_kpx.fold_speed, abs=0.05)
    assert perturbed.critical_speed == pytest.approx(stiff_kpx.critical_speed, abs=0.1)
