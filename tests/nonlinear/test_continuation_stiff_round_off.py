"""K_PX 1e7 N/m under a 1e-12 relative change (test_continuation_stiff.py has the unperturbed
case). Its own file, so that pytest-xdist computes the perturbed critical speed on one worker
while the other computes the unperturbed one (``solver_results`` shares it: this test asks
for it only after its own computation, by when the other file has usually stored it)."""

import pytest

from solver.nonlinear import critical_speed


@pytest.mark.slow
def test_stiff_kpx_result_is_insensitive_to_round_off(wagon, stiff_kpx_wagon, solver_results):
    """A 1e-12 relative change of K_PX (which sent session 5's ramp to other attractors:
    its lowest persisting cycle 51.53 instead of 52.47 m/s; the issue's 49.2 against 52.5)
    gives the same result: the same stable stretch, if one is found, and a tracking that
    stops at the same speed to within its transients (0.03 m/s measured in session 5)."""
    perturbed = critical_speed(wagon.with_overrides(
        {"primary.longitudinal_stiffness": 1e7 * (1.0 + 1e-12)}))
    stiff_kpx = solver_results(critical_speed, stiff_kpx_wagon)
    assert (perturbed.fold_speed is None) == (stiff_kpx.fold_speed is None)
    if stiff_kpx.fold_speed is not None:
        assert perturbed.fold_speed == pytest.approx(stiff_kpx.fold_speed, abs=0.05)
    assert perturbed.critical_speed == pytest.approx(stiff_kpx.critical_speed, abs=0.1)
