"""Continuation at K_PX 1e7 N/m, where the branch from the Hopf point never restabilises and
the stable hunting starts from the ramp's cycles (solver.nonlinear.continuation), and below
whose stable periodic orbits the wagon still hunts (tracked by long runs). Its own file, so
that pytest-xdist runs this long computation (~40 s CPU) beside the rest of
test_continuation.py; the round-off check is another file
(test_continuation_stiff_round_off.py), so the two critical speeds can run on two workers."""

import pytest

from solver.nonlinear import critical_speed


@pytest.mark.slow
def test_stiff_kpx_hunting_is_tracked_below_the_stable_orbits(stiff_kpx_wagon, solver_results):
    """K_PX 1e7 N/m: the R-symmetric branch from the Hopf point (72.9 m/s) never
    restabilises. The ramp's lowest cycles are quasi-periodic flange hunting that shooting
    cannot converge (since session 7's f22 correction the 8-s ramp descends to 49.16 m/s;
    before it stopped at 52.47 on a staircase of stable periodic stretches, the lowest
    ending at 50.38). That hunting, tracked by 32-s runs in 0.5 m/s steps, stops at
    49.4-49.5 m/s, as it did below the stretches (49.43; 64-s runs 49.50;
    docs/validation.md)."""
    stiff_kpx = solver_results(critical_speed, stiff_kpx_wagon)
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
