"""Nonlinear critical speed of the wagon: the fold of the hunting branch, by continuation
(default) or by ramping the speed down along the limit cycle (``method="ramp"``).

``method="continuation"``: ``solver.nonlinear.continuation.bifurcation_diagram`` follows the
periodic orbits from the Hopf point and returns the lowest speed of a stable orbit — the
fold (saddle-node) where the branch turns up into stable orbits — or the Hopf point if that
is lower. Deterministic: no run length or persistence threshold enters. Where that branch
never restabilises (K_PY 1e6 N/m: it stops at a flange grazing; K_PX ≥ 1e7 N/m: it zig-zags
unstable through grazings), the ramp runs and its lowest persisting cycle (then the next
higher ones) is followed down to the end of its stable orbits by continuation from that
attractor, then the next attractor below. If that finds none, the hunting of the ramp's
lowest persisting cycle is tracked as below, and only if none persists is the ramp's own
figure the result (``method="ramp"``). If the wagon still hunts below the last stable
periodic orbits (K_PX 1e7, 3e7: quasi-periodic or chaotic flange cycles, which shooting
cannot converge), that hunting is tracked down by runs of 32 s in steps of 0.5 m/s to where
it stops (``method="tracking"``, the lowest stretch attached). So is the ramp's hunting
where a fold was found from the Hopf point: tracked from the lowest of its cycles that
persists over a 32-s run, it can outlive that fold (preset: fold 40.37 m/s, the hunting
stops at 39.93), and the critical speed is the lowest speed of sustained hunting.

Every cycle is truck or body hunting (Garg & Dukkipati ch. 7, seed 002; a body-hunting
cycle has most of its kinetic energy in the carbody, ``solver.nonlinear.hunting_kind``).
The critical speed follows one kind: that of the ramp's first cycle, just above the Hopf
point (``hunting_kind``: truck hunting on the preset, body hunting at K_PY 1e6 N/m, where
the carbody-sway mode goes unstable first). A cycle of the other kind neither holds a ramp
nor counts as an attractor below a stretch. It is reported beside the critical speed
(``coexisting``): a release from the least-damped mode 0.1 m/s below the critical speed
that lands on it is tracked down to where it stops (at K_PX 3e7 N/m the 1.6 Hz
carbody-sway flange cycle, ≈26 m/s, below truck hunting that ends at 40.6-41.0 m/s).

``method="ramp"`` (speed ramp-down in steps, a numerical continuation of the stable hunting cycle):
1. at ``speed_start`` the wagon is released from its linear hunting mode shape (least-damped
   eigenvector) scaled so that the largest wheelset excursion is 0.9 y_FC, and run in
   ``duration``-second pieces until it hunts on a limit cycle (the start speed is above the
   linear critical speed, where the centred state is unstable, so it must);
2. the speed is lowered in steps of ``speed_step``; each run starts from the final state and
   contact modes of the previous one and lasts ``duration`` s;
3. when the cycle no longer persists (amplitude below 1 % of y_FC, or shrinking by more than
   5 % from the first to the second half of the run), the interval between the last persisting
   and the first decaying speed is bisected down to ``tolerance``, always starting from the
   last persisting cycle.
Above the linear critical speed the centred state is unstable, so the motion cannot die out:
a run there that leaves the flange cycle has jumped to a smaller cycle (the supercritical
branch of another mode, e.g. at K_PY = 1e6 N/m), and the ramp goes on from it.
The nonlinear critical speed is the lowest speed at which a cycle persists: the fold of the
stable branch of the bifurcation diagram, or the Hopf point if that branch reaches it.
"""

from __future__ import annotations

from collections.abc import Callable, Iterator
from contextlib import contextmanager
from contextvars import ContextVar
from typing import Literal, cast

import numpy as np

from solver.families import require_backend
from solver.nonlinear import parameters as P
from solver.nonlinear import states as S
from solver.nonlinear.continuation import (
    CRITICAL_SPEED_FOUND,
    Attractor,
    BifurcationDiagram,
    bifurcation_diagram,
)
from solver.nonlinear.hunting_kind import HuntingKind
from solver.nonlinear.limit_cycle import Oscillation
from solver.nonlinear.linear_model import linear_critical_speed
from solver.nonlinear.linearization import least_damped_mode, linearize
from solver.nonlinear.options import DEFAULT_OPTIONS, NonlinearOptions
from solver.nonlinear.result import BranchPoint, CoexistingHunting, NonlinearCriticalSpeed
from solver.nonlinear.shooting import ShootingError
from solver.nonlinear.simulation import SimulationResult, centred_state, simulate
from solver.spec.freight import FreightWagonSpec


def hunting_disturbance(spec: FreightWagonSpec, speed: float) -> np.ndarray:
    """Centred state plus the least-damped mode shape, largest wheelset excursion 0.9 y_FC."""
    a, _ = linearize(spec, speed)
    _, vector = least_damped_mode(a)
    shape = (vector / vector[np.argmax(np.abs(vector[S.WHEELSET_LATERAL:4]))]).real
    p = P.pack(spec, speed)
    scale = 0.9 * p[P.FLANGE_CLEARANCE] / np.max(np.abs(shape[:4]))
    result: np.ndarray = centred_state(p) + scale * shape
    return result


def _cycle(run: SimulationResult) -> Oscillation:
    """The run's oscillation; never None here (only a zero-length run has none)."""
    return cast(Oscillation, run.limit_cycle)


def settle_on_limit_cycle(
    spec: FreightWagonSpec, speed: float, chunk: float = 2.0, max_duration: float = 16.0
) -> tuple[SimulationResult, float]:
    """Run from ``hunting_disturbance`` in ``chunk``-second pieces until the leading wheelset
    is on a persisting cycle or ``max_duration`` s have passed. Above the Hopf point the
    first flange impacts can throw the wagon back near the centre, from where the hunting
    mode regrows at Re λ; hence the repeated pieces. Returns the last piece and the time run."""
    run = simulate(spec, speed, chunk, initial_state=hunting_disturbance(spec, speed),
                   window=0.5 * chunk)
    elapsed = chunk
    while not _cycle(run).persistent and not run.climbed and elapsed < max_duration:
        run = simulate(spec, speed, chunk, initial_state=run.final_state,
                       initial_mode=run.final_mode, window=0.5 * chunk)
        elapsed += chunk
    return run, elapsed


def _point(run: SimulationResult, persistent: bool) -> BranchPoint:
    cycle = _cycle(run)
    carbody = run.carbody_cycle
    return BranchPoint(speed=run.speed, amplitude=cycle.amplitude, frequency=cycle.frequency,
                       persistent=persistent,
                       flange_contacts=sum(e.kind == "onset" for e in run.flange_events),
                       carbody_amplitude=None if carbody is None else carbody.amplitude,
                       carbody_energy_share=run.carbody_energy_share, kind=run.hunting_kind)


def critical_speed(
    spec: FreightWagonSpec,
    options: NonlinearOptions = DEFAULT_OPTIONS,
    *,
    method: Literal["continuation", "ramp"] | None = None,
) -> NonlinearCriticalSpeed:
    """Nonlinear critical speed (m/s) of ``spec`` with ``options`` (the
    :class:`NonlinearOptions` the service stores; ``method`` replaces its
    ``nonlinear_method``): the ramp's options are those of :func:`ramp_critical_speed`
    (used by the ramp, and by the continuation's fallback). A spec of a family without
    nonlinear hunting is ``solver.families.UnsupportedAnalysis``.

    When the continuation from the Hopf point ends without reaching a stable orbit
    (``bifurcation.stopped`` says why: e.g. at K_PX ≥ 1e7 N/m the symmetric branch zig-zags
    through flange grazings without restabilising, docs/validation.md), the ramp runs and
    the branch of its lowest persisting cycle is followed down until it loses stability, at
    its fold or at a grazing contact, then the next attractor below, and so on
    (``_fold_from_attractors``; ``bifurcation`` is the lowest stretch, ``origin ==
    "attractor"``, the ramp's branch attached). If no attractor's orbit converges stable,
    the lowest of the ramp's cycles that persists is tracked (``method="tracking"``), else
    the result is the ramp's (``method="ramp"``); both with the partial diagram from the
    Hopf point attached (an unstable branch does not bound the critical speed). If a run below the
    lowest stretch still hunts, stable orbits do not bound it either: that hunting is
    followed down by ``track_hunting`` (``method="tracking"``, the stretch attached).

    The ramp runs in every case. Where the fold is reached from the Hopf point, the
    ramp's hunting is tracked down by long runs (``_lowest_hunting``): if it persists below
    the fold, that attractor outlives the orbits followed and sets the critical speed
    (``method="tracking"``, ``fold_speed`` still the fold). From the ramp's cycles, the
    stretches and the tracking below them already start at its lowest cycles."""
    require_backend(spec, "wagon")
    chosen = method or options.nonlinear_method
    if chosen == "ramp":
        return ramp_critical_speed(spec, **options.ramp_arguments())
    if chosen != "continuation":
        raise ValueError("method must be 'continuation' or 'ramp'")
    with shared_releases():
        return _continuation(spec, options)


_RELEASES: ContextVar[dict[float, SimulationResult] | None] = ContextVar("releases",
                                                                          default=None)
"""The releases settled so far in this :func:`shared_releases` block, by speed (None
outside one)."""


@contextmanager
def shared_releases() -> Iterator[None]:
    """Within the block, a release at a speed where one has run already (``_release_below``
    of one spec) reuses that run instead of repeating it: where the tracked hunting stops,
    ``track_hunting`` releases ``release_offset`` below it looking for its own kind, and
    ``coexisting_hunting`` releases at the same speed looking for the other kind (the same
    16-s settling, ≈1 s of CPU). The runs are deterministic, so every result is the same to
    the last bit."""
    token = _RELEASES.set({})
    try:
        yield
    finally:
        _RELEASES.reset(token)


def _continuation(spec: FreightWagonSpec, options: NonlinearOptions
                  ) -> NonlinearCriticalSpeed:
    """:func:`critical_speed`'s ``method="continuation"``."""
    ramp_options = options.ramp_arguments()
    try:
        diagram = bifurcation_diagram(spec, stop_at_critical_speed=True, stability="folds")
    except ValueError as exc:  # no Hopf point to start from, or its first orbit failed
        return NonlinearCriticalSpeed(critical_speed=None, linear_critical_speed=None,
                                      method="continuation",
                                      declined={"hopf-continuation": str(exc)})
    seeds: list[Attractor] = []
    ramp = ramp_critical_speed(spec, seeds=seeds, **ramp_options)
    hopf_fold = NonlinearCriticalSpeed(
        critical_speed=diagram.critical_speed, linear_critical_speed=diagram.hopf_speed,
        branch=ramp.branch, method="continuation", fold_speed=diagram.fold_speed,
        bifurcation=diagram) if diagram.stopped.startswith(CRITICAL_SPEED_FOUND) else None
    declined = {} if hopf_fold else {
        "hopf-continuation": f"the branch from the Hopf point found no stable orbit: "
                             f"{diagram.stopped}"}
    kind = ramp.hunting_kind
    if kind is None:  # the ramp found no cycle, so there is nothing to follow below
        return hopf_fold or ramp.model_copy(update={
            "fold_speed": diagram.fold_speed, "bifurcation": diagram,
            "declined": {**declined, **ramp.declined}})
    seeds.sort(key=lambda seed: seed.speed)
    result = (_lowest_hunting(spec, hopf_fold, seeds, kind, options) if hopf_fold
              else _from_ramp(spec, diagram, ramp, seeds, kind, options))
    coexisting = (None if result.critical_speed is None
                  else coexisting_hunting(spec, result.critical_speed, OTHER_KIND[kind],
                                          options))
    return result.model_copy(update={"hunting_kind": kind, "coexisting": coexisting,
                                     "declined": {**declined, **result.declined}})


OTHER_KIND: dict[HuntingKind, HuntingKind] = {"truck": "body", "body": "truck"}


def coexisting_hunting(spec: FreightWagonSpec, speed: float, kind: HuntingKind,
                       options: NonlinearOptions = DEFAULT_OPTIONS
                       ) -> CoexistingHunting | None:
    """Hunting of ``kind`` reached by a release from the least-damped mode
    ``options.release_offset`` m/s below
    ``speed`` (the critical speed, whose hunting is of the other kind), tracked down to
    where it stops (``track_hunting``); None if the release decays, climbs the flange or
    hunts with the other kind, or the first long run leaves ``kind``.

    The same probe as the one that looks for a lower attractor below a stable stretch or a
    tracking (``_release_below``); within :func:`critical_speed` a release that the
    tracking ran at the same speed is reused (:func:`shared_releases`). It is
    not a search over disturbances: on the preset this release climbs the flange while a
    carbody-sway release of 40–60 mm reaches body hunting from 20.86 m/s up
    (docs/validation.md, "Body hunting below the critical speed")."""
    release = _release_below(spec, speed, kind, options)
    if release is None:
        return None
    tracked = track_hunting(spec, release, kind, options)
    if tracked.critical_speed is None:
        return None
    found = tracked.branch[0]
    return CoexistingHunting(kind=kind, lowest_speed=tracked.critical_speed,
                             found_at=found.speed, frequency=found.frequency,
                             carbody_amplitude=cast(float, found.carbody_amplitude),
                             branch=tracked.branch)


def _lowest_hunting(spec: FreightWagonSpec, result: NonlinearCriticalSpeed,
                    seeds: list[Attractor], kind: HuntingKind,
                    options: NonlinearOptions) -> NonlinearCriticalSpeed:
    """``result``, unless the hunting that the ramp brings from above persists below its
    critical speed: then that hunting tracked down (``_track_from_seeds``: from the lowest
    of the ramp's cycles that persists over a 32-s run), with ``result``'s fold and diagram
    attached, if it stops more than ``options.tracking_tolerance`` (its resolution) lower.

    A fold bounds its own branch of orbits only. The attractor the ramp descends on can
    outlive it: at K_SY 1e6 N/m the symmetric orbits fold at 39.85 m/s while 32-s runs
    hunt down to 38.87 (docs/validation.md); the preset's fold is 40.37 m/s and the ramp's
    hunting stops at 39.93. The nonlinear critical speed is the lowest speed at which the
    wagon keeps hunting, so the lower figure is the result (``method="tracking"``). The
    8-s ramp's lowest cycles often decay over 32 s (its criterion is biased low next to a
    fold), so the tracking may start above the fold, as a long-run ramp would."""
    limit = cast(float, result.critical_speed)
    tracked = _track_from_seeds(spec, seeds, kind, options)
    if tracked is None or cast(float, tracked.critical_speed) >= (
            limit - options.tracking_tolerance):
        return result
    return tracked.model_copy(update={"fold_speed": result.fold_speed,
                                      "bifurcation": result.bifurcation})


def _from_ramp(spec: FreightWagonSpec, hopf_branch: BifurcationDiagram,
               ramp: NonlinearCriticalSpeed, seeds: list[Attractor], kind: HuntingKind,
               options: NonlinearOptions = DEFAULT_OPTIONS) -> NonlinearCriticalSpeed:
    """The continuation from the ramp's cycles (``seeds``, lowest first;
    ``_fold_from_attractors``). If the wagon still hunts below the lowest stretch without a
    stable periodic orbit (quasi-periodic or chaotic flange cycles), that hunting is
    followed down by a long-run ramp (``track_hunting``): the critical speed is where it
    stops (``method="tracking"``, the stretch attached as ``bifurcation``, the tracking runs
    as ``branch``). Without a stretch, the hunting of the lowest of the ramp's cycles that
    persists is tracked the same way (``_track_from_seeds``, the branch from the Hopf point
    attached), else the ramp's own result stands. Where the hunting below the stretch decays
    (within that run, or over the tracking's first long run: C_PX 10 kN·s/m, K_PX 3e7 N/m),
    a release from the least-damped mode below its end looks for another attractor of the
    same ``kind`` (``_release_below``). ``options``: the stretches' stability cadence, the
    seeds, releases and tracking (``NonlinearOptions``)."""
    diagram, below = _fold_from_attractors(spec, seeds, kind, options)
    if diagram is None:
        tracked = _track_from_seeds(spec, seeds, kind, options)
        shown = {"fold_speed": hopf_branch.fold_speed, "bifurcation": hopf_branch}
        return (ramp if tracked is None else tracked).model_copy(update=shown)
    tracked = (None if below is None
               else track_hunting(spec, _end_of(below, below.speed), kind, options))
    if tracked is None or tracked.critical_speed is None:
        # the hunting below decayed, within the run or over the tracking's first long run
        release = _release_below(spec, diagram.critical_speed, kind, options)
        tracked = None if release is None else track_hunting(spec, release, kind, options)
    if tracked is None or tracked.critical_speed is None:
        return NonlinearCriticalSpeed(
            critical_speed=min(diagram.critical_speed, diagram.hopf_speed),
            linear_critical_speed=diagram.hopf_speed, branch=ramp.branch,
            method="continuation", fold_speed=diagram.fold_speed, bifurcation=diagram)
    return tracked.model_copy(update={"fold_speed": diagram.fold_speed,
                                      "bifurcation": diagram})


def track_hunting(spec: FreightWagonSpec, start: Attractor, kind: HuntingKind,
                  options: NonlinearOptions = DEFAULT_OPTIONS) -> NonlinearCriticalSpeed:
    """Follow the hunting that ``start`` is on down in speed by a long-run ramp: runs of
    ``options.tracking_duration`` s in steps of ``options.tracking_step`` m/s, each from the
    end of the last, the last persisting and the first decaying speed bisected to
    ``options.tracking_tolerance``
    (``ramp_critical_speed`` from ``start`` instead of a release). Used below the lowest
    stretch of stable periodic orbits where the wagon still hunts on quasi-periodic or
    chaotic flange cycles, which shooting cannot converge (K_PX 1e7 and 3e7 N/m,
    docs/validation.md); the steps are small and the runs long so that the ramp stays on
    that attractor instead of falling onto another.

    Where the tracked hunting stops, the wagon is released ``options.release_offset`` m/s
    lower from its
    least-damped mode as at the ramp's start (``settle_on_limit_cycle``); if it hunts there
    with the same ``kind`` (another attractor), that hunting is tracked in turn, at most
    ``options.max_releases`` times. A release onto the other kind ends the track: at K_PX
    3e7 N/m the release below the 2.0 Hz truck hunting that stops at 40.70 m/s lands on the 1.6 Hz
    carbody-sway flange cycle (``coexisting_hunting``). Every run holds only on a cycle of
    ``kind`` (``ramp_critical_speed``). Returns ``method="tracking"``, the runs of every
    track as ``branch``."""
    tracked = _long_run_ramp(spec, start, kind, options)
    for _ in range(options.max_releases):
        if tracked.critical_speed is None:
            break
        release = _release_below(spec, tracked.critical_speed, kind, options)
        if release is None:
            break
        lower = _long_run_ramp(spec, release, kind, options)
        if lower.critical_speed is None or lower.critical_speed >= tracked.critical_speed:
            break
        tracked = lower.model_copy(update={"branch": tracked.branch + lower.branch})
    return tracked.model_copy(update={"method": "tracking"})


def _release_below(spec: FreightWagonSpec, speed: float, kind: HuntingKind,
                   options: NonlinearOptions) -> Attractor | None:
    """The end of a release from the least-damped mode ``options.release_offset`` m/s below
    ``speed`` (where a
    tracked hunting or a stable stretch ended), if it hunts there with ``kind``: another
    attractor; else None. At K_PX 3e7 N/m the release below the 2 Hz truck cycle's stretch
    (which ends at 40.8 m/s) lands on a 1.6 Hz flange cycle of the carbody's sway mode,
    body hunting, which goes on down to ≈26 m/s (``coexisting_hunting``). Inside
    :func:`shared_releases` a release already settled at that speed is reused."""
    at = speed - options.release_offset
    settled = _RELEASES.get()
    release = settled.get(at) if settled is not None else None
    if release is None:
        release, _ = settle_on_limit_cycle(spec, at)
        if settled is not None:
            settled[at] = release
    return _end_of(release, release.speed) if _hunts(release, kind) else None


def _track_from_seeds(spec: FreightWagonSpec, seeds: list[Attractor], kind: HuntingKind,
                      options: NonlinearOptions) -> NonlinearCriticalSpeed | None:
    """``track_hunting`` from the lowest of the ramp's cycles whose hunting persists over a
    first long run (next to the 8-s ramp's end a slowly decaying run passes for a cycle:
    C_PX 10 kN·s/m, K_PX 1e7 N/m, where no stable periodic orbit converges), or None."""
    tracks = (track_hunting(spec, seed, kind, options) for seed in seeds)
    return next((track for track in tracks if track.critical_speed is not None), None)


def _long_run_ramp(spec: FreightWagonSpec, start: Attractor, kind: HuntingKind,
                   options: NonlinearOptions) -> NonlinearCriticalSpeed:
    return ramp_critical_speed(spec, speed_step=options.tracking_step,
                               tolerance=options.tracking_tolerance,
                               duration=options.tracking_duration, start=start, kind=kind)


def _stable_branch(spec: FreightWagonSpec, seed: Attractor, kind: HuntingKind,
                   options: NonlinearOptions
                   ) -> tuple[BifurcationDiagram | None, SimulationResult]:
    """The branch of the periodic orbit next to the cycle that an ``options.seed_settle``-s
    run from
    ``seed`` (at its speed) hunts on, followed down until a stretch of stable orbits ends;
    with that run. The orbit Newton finds may be unstable (at K_PX 1e7, 52.47 m/s, after a
    round-off change of the spec: the run hunts on another attractor next to it); its
    branch is then followed down until it turns stable and ends. The diagram is None if the
    run decays or climbs, Newton fails or no stable orbit is met. The Floquet multipliers
    are computed at every ``options.stability_interval``-th orbit, at grazings and folds
    and by bisection where the stable orbits end (``bifurcation_diagram``'s)."""
    settled = simulate(spec, seed.speed, options.seed_settle, initial_state=seed.state,
                       initial_mode=seed.mode)
    if not _hunts(settled, kind):
        return None, settled  # no cycle here (a ramp run of 8 s can be a slow decay)
    start = _end_of(settled, seed.speed)
    try:
        diagram = bifurcation_diagram(spec, stop_at_critical_speed=True, start=start,
                                      stability_interval=options.stability_interval)
    except (ShootingError, ValueError):
        return None, settled
    if not diagram.stopped.startswith(CRITICAL_SPEED_FOUND):
        return None, settled
    return diagram, settled


def _hunts(run: SimulationResult, kind: HuntingKind) -> bool:
    """The run ends on a persisting cycle of ``kind`` (truck or body hunting,
    ``solver.nonlinear.hunting_kind``) without a flange climb."""
    return run.hunting_kind == kind


def _fold_from_attractors(spec: FreightWagonSpec, seeds: list[Attractor], kind: HuntingKind,
                          options: NonlinearOptions
                          ) -> tuple[BifurcationDiagram | None, SimulationResult | None]:
    """The lowest stretch of stable hunting orbits reached from the ramp's cycles.

    The branch of the ramp's lowest persisting cycle (or of the next higher ones, if its run
    decays or its orbit does not converge) is followed down by continuation
    (full-period shooting: at K_PX 1e7 N/m that cycle is not R-symmetric; Floquet
    multipliers at every ``options.stability_interval``-th orbit, at grazings and folds,
    and by bisection where the stable orbits end) until it loses stability — at its fold,
    or at a grazing contact. A run from that cycle ``options.release_offset`` m/s below the
    end then looks for the next attractor, whose stretch is followed in turn (the stable
    orbits at K_PX 1e7 form a staircase of short stretches, and which ones the ramp visits
    depends on round-off).
    Returns (the lowest stretch, or None if no seed gives one; the run below it if that
    still hunts without a stable periodic orbit to follow — K_PX 1e7 below 50.38 m/s;
    K_PX 3e7 below 40.83 m/s, where it is a modulated, quasi-periodic flange cycle — else
    None: the run decayed and the stretch's end is the critical speed)."""
    branches = (_stable_branch(spec, seed, kind, options)
                for seed in seeds[:options.seed_tries])
    found = next((branch for branch in branches if branch[0] is not None), None)
    if found is None:
        return None, None
    diagram, settled = cast(BifurcationDiagram, found[0]), found[1]
    for _ in range(options.max_releases):
        below = _end_of(settled, diagram.critical_speed - options.release_offset)
        lower, run = _stable_branch(spec, below, kind, options)
        if lower is None:
            return diagram, run if _hunts(run, kind) else None
        if lower.critical_speed >= diagram.critical_speed:
            return diagram, run
        diagram, settled = lower, run
    return diagram, settled  # max_releases stretches: track the hunting from the last one


def _end_of(run: SimulationResult, speed: float) -> Attractor:
    """The final state and contact modes of ``run``, as a start at ``speed``."""
    return Attractor(cast(np.ndarray, run.final_state), cast(np.ndarray, run.final_mode), speed)


def _add_seed(seeds: list[Attractor], run: SimulationResult, kind: HuntingKind) -> None:
    """Append the end of ``run`` to ``seeds`` if it is on a persisting cycle of ``kind``."""
    if _hunts(run, kind):
        seeds.append(_end_of(run, run.speed))


def ramp_critical_speed(
    spec: FreightWagonSpec,
    speed_start: float | None = DEFAULT_OPTIONS.speed_start,
    speed_step: float = DEFAULT_OPTIONS.speed_step,
    tolerance: float = DEFAULT_OPTIONS.tolerance,
    duration: float = DEFAULT_OPTIONS.duration,
    settle: float = DEFAULT_OPTIONS.settle,
    speed_min: float = DEFAULT_OPTIONS.speed_min,
    seeds: list[Attractor] | None = None,
    start: Attractor | None = None,
    kind: HuntingKind | None = None,
) -> NonlinearCriticalSpeed:
    """Nonlinear critical speed (m/s) and the stable branch of the bifurcation diagram by the
    speed ramp-down.

    ``speed_start`` defaults to 1.15 × the linear critical speed; at most ``settle`` s are run
    there (``settle_on_limit_cycle``) before the ramp-down. Next to the fold a cycle decays
    slowly, so short runs place the fold too low: for the preset 39.35, 39.51, 39.82, 39.94,
    40.02 m/s with ``duration`` 2, 4, 8, 16, 32 s (default 8 s). Given ``seeds``, the end
    state of every persisting cycle is appended to it (starts for the continuation). Given
    ``start``, the ramp begins with a run of ``duration`` s from that state at its speed
    instead of a release from the hunting mode (``track_hunting``).

    Only cycles of one ``kind`` hold (``solver.nonlinear.hunting_kind``; default: the kind
    of the first cycle, ``hunting_kind`` of the result): a truck-hunting ramp that lands on
    body hunting below the Hopf point has reached its end; above the Hopf point every run
    without a flange climb holds, as the centred state is unstable there. A ramp from
    ``start`` with ``kind`` given must begin on a cycle of that kind.
    """
    seeds = [] if seeds is None else seeds
    linear = linear_critical_speed(spec).critical_speed
    top = start.speed if start else speed_start or (1.15 * linear if linear else None)
    if top is None:
        return NonlinearCriticalSpeed(critical_speed=None, linear_critical_speed=linear,
                                      declined={"ramp": "linearly stable over the scan and "
                                                        "no speed_start: no speed to start "
                                                        "the ramp-down from"})
    first = (simulate(spec, top, duration, initial_state=start.state, initial_mode=start.mode,
                      window=0.5 * duration) if start
             else settle_on_limit_cycle(spec, top, duration, settle)[0])
    followed: HuntingKind | None = kind or first.hunting_kind
    started = first.hunting_kind == followed if start else _cycle(first).persistent

    def run_from(last: SimulationResult, speed: float) -> SimulationResult:
        return simulate(spec, speed, duration, initial_state=last.final_state,
                        initial_mode=last.final_mode, window=0.5 * duration)

    return ramp_down(first, started, followed, linear, run_from, speed_step, tolerance,
                     speed_min, seeds, from_state=start is not None)


def ramp_down(
    first: SimulationResult,
    started: bool,
    followed: HuntingKind | None,
    linear: float | None,
    run_from: Callable[[SimulationResult, float], SimulationResult],
    speed_step: float,
    tolerance: float,
    speed_min: float,
    seeds: list[Attractor] | None = None,
    from_state: bool = False,
) -> NonlinearCriticalSpeed:
    """Steps 2-3 of the ramp (module docstring) from the run ``first`` at the start speed,
    for any model whose runs are ``SimulationResult``s: ``run_from(last, speed)`` runs at
    ``speed`` from the end of the last run that held. ``started``: ``first`` holds;
    ``followed``: the hunting kind that holds below the Hopf point ``linear`` (m/s or None);
    the end of every persisting cycle is appended to ``seeds`` when given; ``from_state``:
    ``first`` ran from a given state (``ramp_critical_speed``'s ``start``), which the reason
    for a ramp that does not start names."""

    def holds(run: SimulationResult) -> bool:
        # linear is None with an explicit speed_start on a linearly stable wagon: then only
        # a persisting cycle holds (no speed is known to be above the Hopf point)
        above_hopf = linear is not None and run.speed > linear
        return run.hunting_kind == followed or (above_hopf and not run.climbed)

    branch = [_point(first, started)]
    if not started or followed is None:
        why = ("climbs the flange" if first.climbed else
               f"is not on a persisting {(followed or '') + ' ' if from_state else ''}"
               "hunting cycle")
        return NonlinearCriticalSpeed(
            critical_speed=None, linear_critical_speed=linear, branch=branch,
            declined={"ramp": f"the run at the start speed {first.speed:.3f} m/s {why}"})
    if seeds is not None:
        _add_seed(seeds, first, followed)
    last = first

    def step(speed: float) -> SimulationResult:
        run = run_from(last, speed)
        branch.append(_point(run, holds(run)))
        if seeds is not None:
            _add_seed(seeds, run, followed)
        return run

    upper, lower = first.speed, None
    speed = first.speed - speed_step
    while speed >= speed_min:
        run = step(speed)
        if not holds(run):
            lower = speed
            break
        upper, last = speed, run
        speed -= speed_step
    if lower is None:
        return NonlinearCriticalSpeed(critical_speed=upper, linear_critical_speed=linear,
                                      branch=branch, hunting_kind=followed)
    while upper - lower > tolerance:
        middle = 0.5 * (upper + lower)
        run = step(middle)
        if holds(run):
            upper, last = middle, run
        else:
            lower = middle
    branch.sort(key=lambda point: -point.speed)
    return NonlinearCriticalSpeed(critical_speed=upper, linear_critical_speed=linear,
                                  branch=branch, hunting_kind=followed)
