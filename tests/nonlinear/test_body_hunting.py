"""The preset with K_PX 3e7 N/m, where truck hunting and body hunting coexist (issue 16,
session 9; docs/validation.md). Its own file, so that pytest-xdist runs this long
computation (~4-7 min) beside the other nonlinear tests."""

import pytest

from solver.nonlinear import critical_speed


@pytest.mark.slow
def test_truck_hunting_sets_the_critical_speed_and_body_hunting_coexists_below(wagon):
    """The 2 Hz truck hunting that a ramp brings down from above the Hopf point (83.8 m/s)
    stops at 40.49 m/s (session 9). The release 0.1 m/s below it lands on the 1.6 Hz
    carbody-sway flange cycle, with the carbody ≈53 mm out, which the search took for a
    lower attractor before this session (26.32 m/s); it is reported beside the critical
    speed, tracked down to ≈26.4 m/s."""
    result = critical_speed(wagon.with_overrides({"primary.longitudinal_stiffness": 3e7}))
    assert result.hunting_kind == "truck" and result.method == "tracking"
    assert 40.0 < result.critical_speed < 41.0
    assert all(p.kind == "truck" for p in result.branch if p.persistent)
    body = result.coexisting
    assert body.kind == "body"
    assert body.found_at == pytest.approx(result.critical_speed - 0.1)
    assert body.frequency == pytest.approx(1.62, abs=0.05) and body.carbody_amplitude > 0.04
    assert 25.0 < body.lowest_speed < 30.0
    hunting = [p for p in body.branch if p.persistent]
    assert all(p.kind == "body" for p in hunting)
    # at the release the carbody swings far wider than the wheelsets at their flanges
    assert hunting[0].speed == body.found_at
    assert hunting[0].carbody_amplitude > 4 * hunting[0].amplitude
    assert min(p.speed for p in hunting) == body.lowest_speed
