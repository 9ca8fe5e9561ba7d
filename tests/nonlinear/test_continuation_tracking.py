"""The nonlinear critical speed where a fold and the hunting around it decide it: a fold
and a grazing 0.02 m/s apart, hunting that outlives the fold, and the preset's hunting
followed down by long runs against its fold (solver.nonlinear.critical_speed,
.continuation). Apart from test_continuation.py, so that pytest-xdist runs these three
critical speeds and tracks (~65 s CPU) beside that file's preset fold and perturbations
(~75 s); the preset's critical speed itself is computed once for both
(``solver_results``)."""

import pytest

from solver.nonlinear import critical_speed
from solver.nonlinear.continuation import Attractor
from solver.nonlinear.critical_speed import settle_on_limit_cycle, track_hunting


@pytest.mark.slow
def test_secant_continuation_turns_at_a_sharp_flange_fold(wagon):
    """C_PX 30 kN·s/m, K_PY 3.6e6 N/m: the grazing (0 → 2 flange onsets) and the fold lie
    0.02 m/s apart (38.84 and 38.825 m/s, every orbit with a full Jacobian). The secant
    steps of the critical-speed search crossed that corner onto the stable orbits, came back
    along the unstable ones to the Hopf point (41.08 m/s) and returned it as a supercritical
    critical speed; the amplitude grows along the branch, so such a reversal is a failed
    step now (the ramp hunts down to 38.5 m/s)."""
    result = critical_speed(wagon.with_overrides({"primary.longitudinal_damping": 30e3,
                                                  "primary.lateral_stiffness": 3.6e6}))
    assert result.fold_speed == pytest.approx(38.825, abs=0.05)
    assert result.critical_speed < result.linear_critical_speed - 2.0


@pytest.mark.slow
def test_hunting_that_outlives_the_fold_sets_the_critical_speed(wagon):
    """K_SY 1e6 N/m: the symmetric orbits fold at 39.85 m/s, but the hunting the ramp
    brings from above persists down to 38.87 m/s over 32-s runs (session 7, f22 corrected;
    with the old scaling a ramp of 32-s runs in 0.5 m/s steps from 1.15 V_H gave 38.91,
    docs/validation.md). The critical speed is where that hunting stops, not the fold
    (which is 0.98 m/s above it)."""
    result = critical_speed(wagon.with_overrides({"secondary.lateral_stiffness": 1e6}))
    assert result.method == "tracking"
    assert result.fold_speed == pytest.approx(39.85, abs=0.05)
    assert result.critical_speed == pytest.approx(38.87, abs=0.5)
    assert result.critical_speed < result.fold_speed - 0.5
    assert result.branch and not result.branch[-1].persistent


@pytest.mark.slow
def test_long_runs_from_above_stop_near_the_fold(wagon, solver_results):
    """The issue's cross-check against long-run ramps: the preset's hunting, followed down
    from 46 m/s by 32-s runs in 0.5 m/s steps (``track_hunting``), stops within 0.5 m/s of
    the continuation's fold (39.94 against 40.37 m/s: the ramp's attractor outlives the
    symmetric orbit's fold, docs/validation.md), and where the critical speed's own
    tracking from the 8-s ramp's cycles stops (39.93; session 7, f22 corrected)."""
    run, _ = settle_on_limit_cycle(wagon, 46.0)
    tracked = track_hunting(wagon, Attractor(run.final_state, run.final_mode, 46.0),
                            "truck")
    # asked for after the tracking, so that test_continuation.py on the other worker has
    # usually stored it by then (the preset_fold fixture)
    preset_fold = solver_results(critical_speed, wagon)
    assert tracked.method == "tracking"
    assert tracked.critical_speed == pytest.approx(preset_fold.fold_speed, abs=0.5)
    assert tracked.critical_speed == pytest.approx(preset_fold.critical_speed, abs=0.1)
    above = [point for point in tracked.branch if point.speed >= tracked.critical_speed]
    below = [point for point in tracked.branch if point.speed < tracked.critical_speed]
    assert all(point.persistent for point in above) and below
    assert not any(point.persistent for point in below)
