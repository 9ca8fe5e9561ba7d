"""Evaluation of study points for the four study kinds of issue 5.

* ``stability``: critical speed and its frequency, all points in one batched search
  (``solver.stability.critical_speeds``).
* ``curving``: flanging-wheel and total work, lead-wheelset angle of attack, flanging
  wheel's L/V and power of the front truck, and work and power of the rear truck
  (``solver.curving.analyze``, any family that runs curving), per point; the MIT truck's
  solves start from the previous point's equilibrium (a warm start along the study's
  axis), the assembled vehicles' reuse its contact models.
* ``tradeoff``: both of the above at every point (Chapter 5's work vs critical speed).
* ``target``: the value of one spec field that gives the point's target critical speed
  (``solver.stability.solve_for_critical_speed``, how Tables 5.1 and 5.2 were made).

A point that cannot be evaluated (a spec rule broken by its overrides, no curving
equilibrium, an unreachable target) gets an ``error`` and never stops the others.
"""

from __future__ import annotations

import math
from collections.abc import Callable
from typing import TYPE_CHECKING, Any, cast

from solver import curving, stability
from solver.curving.analysis import Sweep
from solver.curving.condition import CONDITION_AXES, CurveCondition
from solver.options import LinearOptions, NonlinearOptions
from solver.spec import SpecError, SpecModel
from solver.studies.options import SolveFor, StudyOptions

if TYPE_CHECKING:
    from solver.nonlinear.result import NonlinearCriticalSpeed

KINDS = ("stability", "curving", "tradeoff", "target")
TARGET_FIELD = "critical_speed"
"""Axis field of a target study: the critical speed to design for, m/s."""
CURVE_FIELDS = {f"curve.{name}": unit for name, unit in CONDITION_AXES.items()}
"""Operating-condition axes and their units (a study axis may vary any of them)."""

Progress = Callable[[int], None]
"""Called with the number of points just finished (one per point, a batch at once)."""


def _ignore(done: int) -> None:
    return None


def check(kind: str, options: StudyOptions) -> None:
    """A study kind's required options; ``ValueError`` naming what is missing."""
    if kind not in KINDS:
        raise ValueError(f"unknown study kind {kind!r}; use one of {', '.join(KINDS)}")
    if kind in ("curving", "tradeoff") and options.curving is None:
        raise ValueError(f"a {kind} study needs options.curving (the curve and condition)")
    if kind == "target" and options.solve_for is None:
        raise ValueError("a target study needs options.solve_for (field and bracket)")
    if kind != "stability" and isinstance(options.stability, NonlinearOptions):
        raise ValueError("the nonlinear method runs stability studies only")


def evaluate(kind: str, base: SpecModel, points: list[dict[str, float]],
             options: StudyOptions = StudyOptions(),
             progress: Progress = _ignore) -> list[dict[str, Any]]:
    """One result row per point: ``{"point", "error", <outputs>}`` (SI).

    Nonlinear stability options find each point's nonlinear critical speed by simulation
    (``solver.nonlinear.critical_speed``: the family's nonlinear backend). ``progress``
    hears of every finished point: after each curving, target or nonlinear point, after the
    one batched search of linear stability points, and at once for points whose overrides
    break a spec rule."""
    check(kind, options)
    rows = [{"point": point, "error": None} for point in points]
    specs = _specs(base, rows, options.hold_damping_ratio)
    if len(specs) < len(rows):
        progress(len(rows) - len(specs))
    method = options.stability
    if isinstance(method, NonlinearOptions):
        _nonlinear(specs, rows, method, progress)
    elif kind in ("stability", "tradeoff"):
        _stability(specs, rows, method, progress if kind == "stability" else _ignore)
    # check() has made sure that curving kinds have options.curving, that a target study
    # has options.solve_for and that only stability studies use the nonlinear method
    if kind in ("curving", "tradeoff"):
        _curving(specs, rows, cast(CurveCondition, options.curving), progress)
    if kind == "target":
        _target(specs, rows, cast(LinearOptions, method), cast(SolveFor, options.solve_for),
                options.hold_damping_ratio, progress)
    return rows


def _specs(base: SpecModel, rows: list[dict[str, Any]], hold: bool) -> dict[int, SpecModel]:
    specs: dict[int, SpecModel] = {}
    for k, row in enumerate(rows):
        overrides = {f: v for f, v in row["point"].items()
                     if f not in CURVE_FIELDS and f != TARGET_FIELD}
        try:
            specs[k] = base.with_overrides(overrides, hold_damping_ratio=hold)
        except SpecError as exc:
            row["error"] = str(exc)
    return specs


def _stability(specs: dict[int, SpecModel], rows: list[dict[str, Any]], options: LinearOptions,
               progress: Progress) -> None:
    if not specs:
        return
    speeds, frequencies = stability.critical_speeds(
        list(specs.values()), model=options.model, truck=options.truck,
        grid=options.batch_grid(), with_frequency=True)
    for k, v, f in zip(specs, speeds, frequencies, strict=True):
        finite = math.isfinite(v)
        rows[k]["critical_speed"] = float(v) if finite else None
        rows[k]["frequency_at_critical"] = float(f) if finite else None
    progress(len(specs))


def _nonlinear(specs: dict[int, SpecModel], rows: list[dict[str, Any]],
               options: NonlinearOptions,
               progress: Progress) -> None:
    from solver import nonlinear

    for k, spec in specs.items():
        result = nonlinear.critical_speed(spec, options)
        rows[k]["critical_speed"] = result.critical_speed
        rows[k]["linear_critical_speed"] = result.linear_critical_speed
        rows[k].update(_hunting_speeds(result))
        if result.critical_speed is None:
            rows[k]["error"] = "; ".join(
                f"{strategy}: {why}" for strategy, why in result.declined.items()
            ) or "no sustained hunting found"
        progress(1)


def _hunting_speeds(result: NonlinearCriticalSpeed) -> dict[str, float | None]:
    """``truck_hunting_speed`` and ``body_hunting_speed``: the lowest speed of each kind of
    hunting found, the critical speed for its ``hunting_kind`` and the coexisting hunting's
    for the other (None where none was met)."""
    speeds: dict[str, float | None] = {"truck_hunting_speed": None, "body_hunting_speed": None}
    if result.hunting_kind is not None:
        speeds[f"{result.hunting_kind}_hunting_speed"] = result.critical_speed
    if result.coexisting is not None:
        speeds[f"{result.coexisting.kind}_hunting_speed"] = result.coexisting.lowest_speed
    return speeds


def _curving(specs: dict[int, SpecModel], rows: list[dict[str, Any]], curve: CurveCondition,
             progress: Progress) -> None:
    """Points in order, each starting from the previous point's equilibrium and reusing its
    contact geometry (:class:`solver.curving.analysis.Sweep`)."""
    sweep = Sweep()
    for k, spec in specs.items():
        changes = {name.split(".", 1)[1]: value for name, value in rows[k]["point"].items()
                   if name in CURVE_FIELDS}
        rows[k].update(_curving_outputs(spec, curve, changes, sweep))
        progress(1)


def _curving_outputs(spec: SpecModel, curve: CurveCondition,
                     changes: dict[str, float], sweep: Sweep) -> dict[str, Any]:
    """The curving outputs of one point, or its error."""
    try:
        result = curving.analyze(spec, curve.at(changes), sweep=sweep)
    except (curving.CurvingConvergenceError, SpecError, ValueError) as exc:
        return {"error": f"curving: {exc}"}
    front, rear = result.trucks
    return dict(
        flanging_wheel_work=result.flanging_wheel_work, total_work=result.total_work,
        lead_angle_of_attack=front.wheelsets[0].angle_of_attack,
        flanging_wheel_l_over_v=result.flanging_wheel().l_over_v, power=front.power,
        rear_flanging_wheel_work=rear.flanging_wheel_work, rear_total_work=rear.total_work,
        rear_power=rear.power,
    )


def _target(specs: dict[int, SpecModel], rows: list[dict[str, Any]], options: LinearOptions,
            solve_for: SolveFor, hold: bool, progress: Progress) -> None:
    for k, spec in specs.items():
        rows[k].update(_target_outputs(spec, rows[k]["point"].get(TARGET_FIELD), options,
                                       solve_for, hold))
        progress(1)


def _target_outputs(spec: SpecModel, target: float | None, options: LinearOptions,
                    solve_for: SolveFor, hold: bool) -> dict[str, Any]:
    if target is None:
        return {"error": f"a target study needs a {TARGET_FIELD!r} axis"}
    result = stability.solve_for_critical_speed(
        spec, solve_for.field, target, solve_for.si_bracket(), model=options.model,
        truck=options.truck, grid=options.grid(), hold_damping_ratio=hold)
    outputs = {"solved_value": result.value, "critical_speed": result.critical_speed}
    return outputs if result.converged else {**outputs, "error": result.message}
