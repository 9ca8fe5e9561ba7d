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
    restabilises. The ramp's lowest cycles are quasi-periodic flange hunting that shooting
    cannot converge (since session 7's f22 correction the 8-s ramp descends to 49.16 m/s;
    before it stopped at 52.47 on a staircase of stable periodic stretches, the lowest
    ending at 50.38). That hunting, tracked by 32-s runs in 0.5 m/s steps, stops at
    49.4-49.5 m/s, as it did below the stretches (49.43; 64-s runs 49.50;
    docs/validation.md)."""
    diagram = stiff_kpx.bifurcation
    assert stiff_kpx.method == "tracking"
    assert 49.3 < stiff_kpx.critical_speed < 49.7
    if diagram.origin == "attractor":  # a stable stretch found above the tracked hunting
        assert stiff_kpx.critical_speed < stiff_kpx.fold_speed - 0.3
    else:
        assert diagram.fold_speed is None and diagram.hopf_speed == pytest.approx(72.9, abs=0.1)
    assert all(point.residual <= 1e-4 for point in diagram.points)
    hunting = [point for point in stiff_kpx.branch if point.persistent]
    assert min(point.speed for point in hunting) == stiff_kpx.critical_speed
    assert any(not point.persistent for point in stiff_kpx.branch)


@pytest.mark.slow
def test_stiff_kpx_result_is_insensitive_to_round_off(wagon, stiff_kpx):
    """A 1e-12 relative change of K_PX (which sent session 5's ramp to other attractors:
    its lowest persisting cycle 51.53 instead of 52.47 m/s; the issue's 49.2 against 52.5)
    gives the same result: the same stable stretch, if one is found, and a tracking that
    stops at the same speed to within its transients (0.03 m/s measured in session 5)."""
    perturbed = critical_speed(wagon.with_overrides(
        {"primary.longitudinal_stiffness": 1e7 * (1.0 + 1e-12)}))
    assert (perturbed.fold_speed is None) == (stiff_kpx.fold_speed is None)
    if stiff_kpx.fold_speed is not None:
        assert perturbed.fold_speed == pytest.approx(stiff_kpx.fold_speed, abs=0.05)
    assert perturbed.critical_speed == pytest.approx(stiff_kpx.critical_speed, abs=0.1)
