"""Critical speeds of the freight wagon and the parameter trends of Kanoje et al. (2017) S6.

The trends compare nonlinear critical speeds of the ramp-down (the paper's figures come from
simulation; docs/validation.md tabulates them next to the linear ones and the continuation's
folds); tests/nonlinear/test_continuation.py covers the default method.
"""

import importlib
from types import SimpleNamespace

import numpy as np
import pytest

from solver.nonlinear import critical_speed, linear_critical_speed
from solver.nonlinear.continuation import Attractor
from solver.nonlinear.options import DEFAULT_OPTIONS
from solver.nonlinear.result import BranchPoint, NonlinearCriticalSpeed
from solver.stability import StabilityResult

_RAMPS: dict[str, NonlinearCriticalSpeed] = {}
"""The ramp-down's results by spec (its JSON), so that a spec that several tests compare is
run once per worker: the preset (trends, the flange-cycle test) and K_PY 1e6 N/m."""


def _ramp(spec, **overrides) -> NonlinearCriticalSpeed:
    changed = spec.with_overrides(overrides) if overrides else spec
    key = changed.model_dump_json()
    if key not in _RAMPS:
        _RAMPS[key] = critical_speed(changed, method="ramp")
    return _RAMPS[key]


def _nonlinear(spec, **overrides):
    return _ramp(spec, **overrides).critical_speed


@pytest.fixture(scope="module")
def preset_speed(wagon):
    """Nonlinear critical speed of the preset (39.82 m/s)."""
    return _nonlinear(wagon)


def test_linear_critical_speed_exists(wagon):
    result = linear_critical_speed(wagon)
    assert 20.0 < result.critical_speed < 100.0
    assert 2.0 < result.frequency_at_critical < 6.0


@pytest.mark.slow
def test_flange_cycle_persists_below_the_hopf_point(wagon):
    """Subcritical hunting: the flange-contact cycle outlives the linear critical speed. The
    paper's optimum (K_PX 3.6e6, K_PY 3.6e7 N/m, the preset) is stable at 35 m/s."""
    result = _ramp(wagon)
    assert 35.0 < result.critical_speed < result.linear_critical_speed - 2.0
    persistent = [b for b in result.branch if b.persistent]
    decaying = [b for b in result.branch if not b.persistent]
    assert persistent and decaying
    assert min(b.speed for b in persistent) == pytest.approx(result.critical_speed)
    assert max(b.speed for b in decaying) < result.critical_speed
    assert all(b.amplitude > 0.007 and b.flange_contacts > 0 for b in persistent)


def test_kpx_above_1e7_lowers_the_critical_speed(wagon):
    """S6: 'the value of Kpx and Kpy more than 1e7 decreases the critical speed' (Kpx)."""
    assert _nonlinear(wagon, **{"primary.longitudinal_stiffness": 3e7}) < _nonlinear(
        wagon, **{"primary.longitudinal_stiffness": 1e7}) - 2.0


@pytest.mark.xfail(strict=True, reason="this model, preset K_px: V_c rises slightly from "
                   "Kpy 1e7 to 1e8 (39.3 -> 39.8 m/s; docs/validation.md, trends)")
def test_kpy_above_1e7_lowers_the_critical_speed(wagon):
    assert _nonlinear(wagon, **{"primary.lateral_stiffness": 1e8}) < _nonlinear(
        wagon, **{"primary.lateral_stiffness": 1e7})


@pytest.mark.xfail(strict=True, reason="this model: V_c falls with C_px (docs/validation.md)")
def test_critical_speed_grows_with_cpx(wagon, preset_speed):
    """S6, Fig. 2."""
    assert _nonlinear(wagon, **{"primary.longitudinal_damping": 1e5}) > preset_speed


@pytest.mark.xfail(strict=True, reason="this model: C_py has no effect on V_c "
                   "(docs/validation.md)")
def test_critical_speed_grows_with_cpy(wagon, preset_speed):
    """S6, Figs. 3-4."""
    assert _nonlinear(wagon, **{"primary.lateral_damping": 3.6e4}) > preset_speed + 0.5


@pytest.mark.xfail(strict=True, reason="this model: V_c rises again with excess K_sy "
                   "(docs/validation.md)")
def test_excess_ksy_lowers_the_critical_speed(wagon, preset_speed):
    """S6, Fig. 5."""
    assert _nonlinear(wagon, **{"secondary.lateral_stiffness": 3e7}) < preset_speed


def test_critical_speed_never_exceeds_the_hopf_point(wagon):
    """At K_PY = 1e6 N/m the flange cycle folds above the Hopf point (18.9 m/s); between the
    two the motion falls onto a small cycle, so the critical speed is near the Hopf point
    (slightly below: there the small cycle decays slower than the criterion resolves)."""
    result = _ramp(wagon, **{"primary.lateral_stiffness": 1e6})
    hopf = result.linear_critical_speed
    assert hopf - 1.0 < result.critical_speed < hopf + 0.25


@pytest.mark.slow
def test_kpy_above_1e7_lowers_the_critical_speed_with_stiff_kpx(wagon):
    """S6 holds for the K_PX = 3e7 N/m family (Fig. 1): 46.1 m/s at K_PY 1e7, 40.4 at 1e8."""
    stiff = {"primary.longitudinal_stiffness": 3e7}
    assert _nonlinear(wagon, **stiff, **{"primary.lateral_stiffness": 1e8}) < _nonlinear(
        wagon, **stiff, **{"primary.lateral_stiffness": 1e7}) - 2.0


@pytest.mark.slow
def test_cpy_raises_the_critical_speed_with_soft_kpy(wagon):
    """Figs. 3-4 hold for K_PY = 1e6 N/m: 18.2 m/s at C_PY 3.6e3, 33.5 at 3.6e4."""
    soft = {"primary.lateral_stiffness": 1e6}
    assert _nonlinear(wagon, **soft, **{"primary.lateral_damping": 3.6e4}) > _nonlinear(
        wagon, **soft) + 5.0


def test_ramp_from_an_explicit_start_on_a_linearly_stable_wagon(wagon, monkeypatch):
    """With ``speed_start`` given and no linear critical speed (stable over the scan grid),
    only a persisting cycle holds: the ramp must end at the lowest persisting speed instead
    of comparing a speed with None. The linear scan is replaced by 'stable everywhere' so
    that the preset (whose flange cycle persists from 45 m/s down to ≈40 m/s) can serve."""
    module = importlib.import_module("solver.nonlinear.critical_speed")  # the package
    # re-exports a function of the same name
    monkeypatch.setattr(module, "linear_critical_speed",
                        lambda spec: StabilityResult.model_construct(critical_speed=None))
    result = module.ramp_critical_speed(wagon, speed_start=45.0, tolerance=1.0, duration=4.0)
    assert result.linear_critical_speed is None
    assert 37.0 < result.critical_speed < 42.0
    decaying = [b for b in result.branch if not b.persistent]
    assert decaying and max(b.speed for b in decaying) < result.critical_speed


@pytest.mark.parametrize("lower_kind", ["truck", "body"])
def test_tracking_hops_to_an_attractor_of_its_kind_released_below_where_it_stops(
        monkeypatch, lower_kind):
    """``track_hunting``'s control flow with the simulations replaced: where a tracked
    hunting stops (40.70 m/s), a release 0.1 m/s lower that hunts with the same kind is
    tracked in turn, the runs of both are kept, and a release that does not hunt ends the
    search. A release that lands on the other kind ends it too: at K_PX 3e7 N/m the 2.0 Hz
    truck hunting stops at 40.70 m/s and the release below it body-hunts on the 1.6 Hz
    carbody-sway cycle (down to 26.28), which is not truck hunting."""
    module = importlib.import_module("solver.nonlinear.critical_speed")
    ends = {40.73: 40.70, 40.60: 26.28}
    released = []

    def long_run_ramp(spec, start, kind, options):
        assert kind == "truck"
        end = ends[round(start.speed, 2)]
        branch = [BranchPoint(speed=v, amplitude=0.008 if v >= end else 1e-6, frequency=2.0,
                              persistent=v >= end, flange_contacts=1)
                  for v in (start.speed, end, end - 0.03)]
        return NonlinearCriticalSpeed(critical_speed=end, linear_critical_speed=83.6,
                                      branch=branch)

    def release(spec, speed):
        released.append(round(speed, 2))
        kind = lower_kind if speed > 30.0 else None
        run = SimpleNamespace(speed=speed, final_state=np.zeros(1), final_mode=np.zeros(1),
                              hunting_kind=kind)
        return run, 2.0

    monkeypatch.setattr(module, "_long_run_ramp", long_run_ramp)
    monkeypatch.setattr(module, "settle_on_limit_cycle", release)
    start = Attractor(np.zeros(1), np.zeros(1), 40.73)
    result = module.track_hunting(None, start, "truck")
    assert result.method == "tracking"
    assert [point.speed for point in result.branch][:3] == [40.73, 40.70, 40.67]
    if lower_kind == "truck":
        assert result.critical_speed == 26.28 and released == [40.6, 26.18]
        assert len(result.branch) == 6
    else:
        assert result.critical_speed == 40.70 and released == [40.6]
        assert len(result.branch) == 3


def test_without_a_stable_stretch_the_lowest_persisting_cycle_is_tracked(monkeypatch):
    """No attractor's orbit converges stable (C_PX 10 kN·s/m, K_PX 1e7 N/m): the ramp's
    cycles are tracked from the lowest up, skipping those whose hunting does not outlast a
    first long run (the 8-s ramp's lowest, 50.21 m/s, decays over 32 s; 50.52 persists)."""
    module = importlib.import_module("solver.nonlinear.critical_speed")
    tried = []

    def track(spec, start, kind, options):
        tried.append(start.speed)
        end = None if start.speed < 50.5 else start.speed
        return NonlinearCriticalSpeed(critical_speed=end, linear_critical_speed=76.0,
                                      method="tracking")

    monkeypatch.setattr(module, "track_hunting", track)
    seeds = [Attractor(np.zeros(1), np.zeros(1), v) for v in (50.21, 50.52, 52.71)]
    result = module._track_from_seeds(None, seeds, "truck", DEFAULT_OPTIONS)
    assert result.critical_speed == 50.52 and tried == [50.21, 50.52]
    monkeypatch.setattr(module, "track_hunting",
                        lambda spec, start, kind, options: track(spec, seeds[0], kind,
                                                                 options))
    assert module._track_from_seeds(None, seeds, "truck", DEFAULT_OPTIONS) is None


def test_a_stretch_whose_hunting_below_decays_on_tracking_releases_below_its_end(monkeypatch):
    """``_from_ramp``'s control flow with the simulations replaced (the case that showed it,
    C_PX 10 kN·s/m, K_PX 3e7 N/m, takes 12 minutes: the 2 Hz stretch ends at 40.96 m/s and
    the 32-s run below it still hunts but the tracking's first long run decays). A decay
    over the tracking counts as a decay below the stretch: the release below its end is
    made and, if it truck-hunts, tracked; without it the stretch's end stands. (There the
    release lands on the 1.6 Hz carbody-sway cycle, body hunting, so the stretch's end is
    the critical speed: ``coexisting_hunting`` reports the cycle.)"""
    module = importlib.import_module("solver.nonlinear.critical_speed")
    stretch = SimpleNamespace(critical_speed=40.96, hopf_speed=84.6, fold_speed=None)
    below = SimpleNamespace(speed=40.86, final_state=np.zeros(1), final_mode=np.zeros(1))
    monkeypatch.setattr(module, "_fold_from_attractors",
                        lambda spec, seeds, kind, options: (stretch, below))
    monkeypatch.setattr(module, "NonlinearCriticalSpeed", SimpleNamespace)
    tracked = []

    def track(spec, start, kind, options):
        tracked.append(round(start.speed, 2))
        end = None if len(tracked) == 1 else 26.3  # the run below's track decays
        return NonlinearCriticalSpeed(critical_speed=end, linear_critical_speed=84.6,
                                      method="tracking")

    released = []

    def release(spec, speed, kind):
        released.append(round(speed, 2))
        return Attractor(np.zeros(1), np.zeros(1), speed)

    monkeypatch.setattr(module, "track_hunting", track)
    monkeypatch.setattr(module, "_release_below",
                        lambda spec, speed, kind, options: release(
                            spec, speed - options.release_offset, kind))
    ramp = SimpleNamespace(branch=[])
    result = module._from_ramp(None, None, ramp, [], "truck")
    assert released == [40.86] and tracked == [40.86, 40.86]
    assert result.critical_speed == 26.3 and result.method == "tracking"
    monkeypatch.setattr(module, "_release_below", lambda spec, speed, kind, options: None)
    tracked.clear()
    result = module._from_ramp(None, None, ramp, [], "truck")
    assert tracked == [40.86] and result.critical_speed == 40.96
    assert result.method == "continuation"


def test_the_release_below_a_tracking_is_shared_with_the_coexisting_search(monkeypatch):
    """Inside ``shared_releases`` (as ``critical_speed`` runs), the release where the
    tracked truck hunting stops (40.70 m/s: at 40.60, body hunting) settles once, for
    ``track_hunting`` (it does not hunt with its kind: the track ends) and for
    ``coexisting_hunting`` (it does: the body hunting is tracked); outside, each settles."""
    module = importlib.import_module("solver.nonlinear.critical_speed")
    released = []

    def release(spec, speed):
        released.append(round(speed, 2))
        return SimpleNamespace(speed=speed, final_state=np.zeros(1), final_mode=np.zeros(1),
                               hunting_kind="body"), 16.0

    def long_run_ramp(spec, start, kind, options):
        end = 40.70 if kind == "truck" else 26.28
        branch = [BranchPoint(speed=v, amplitude=0.008, frequency=2.0, persistent=True,
                              flange_contacts=1, carbody_amplitude=0.05)
                  for v in (start.speed, end)]
        return NonlinearCriticalSpeed(critical_speed=end, linear_critical_speed=83.6,
                                      branch=branch)

    monkeypatch.setattr(module, "settle_on_limit_cycle", release)
    monkeypatch.setattr(module, "_long_run_ramp", long_run_ramp)
    start = Attractor(np.zeros(1), np.zeros(1), 40.73)

    def search() -> float | None:
        tracked = module.track_hunting(None, start, "truck")
        found = module.coexisting_hunting(None, tracked.critical_speed, "body")
        return None if found is None else found.lowest_speed

    assert search() == 26.28 and released == [40.6, 40.6, 26.18]
    released.clear()
    with module.shared_releases():
        assert search() == 26.28
    assert released == [40.6, 26.18]


def test_a_shared_release_is_the_release_run_again_to_the_last_bit(wagon):
    """What makes sharing leave every result unchanged: the run a shared release keeps is
    the release settled again from the same spec and speed, to the last bit, and each kind
    gets from it what its own settling gives (the preset 0.1 m/s below 45.1 m/s: truck
    hunting)."""
    module = importlib.import_module("solver.nonlinear.critical_speed")
    options = DEFAULT_OPTIONS
    at = 45.1 - options.release_offset
    fresh, _ = module.settle_on_limit_cycle(wagon, at)
    with module.shared_releases():
        found = {kind: module._release_below(wagon, 45.1, kind, options)
                 for kind in ("truck", "body")}
        shared = module._RELEASES.get()[at]
    assert shared is not fresh
    for name in ("t", "final_state", "final_mode"):
        assert np.array_equal(getattr(shared, name), getattr(fresh, name)), name
    assert shared.hunting_kind == fresh.hunting_kind == "truck"
    for kind, attractor in found.items():
        if fresh.hunting_kind == kind:
            assert np.array_equal(attractor.state, fresh.final_state)
        else:
            assert attractor is None
