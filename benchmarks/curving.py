"""Curving speed: one truck, the vehicle (front and rear truck, issue 10 target ≤ 10 ms on a
quiet machine), 20-point sweeps of the vehicle along k_px and along the curve from tangent
track at every point (cold) and from the previous point (warm, ``solver.curving.analysis.
Sweep``, as studies run them), and a 4 curves × 20 k_px study of the front truck; each also
as a ratio to a bare numpy yardstick measured in the same run (the machine is shared, so
ratios compare runs)."""

from __future__ import annotations

import time
from collections.abc import Callable

import numpy as np

from benchmarks.timing import median_seconds
from solver import curving, presets
from solver.curving.analysis import Sweep, contact_model
from solver.curving.track import curve
from solver.curving.truck import TruckCurving
from solver.spec import VehicleSpec

YARDSTICK = "1000 × numpy.linalg.solve of a 17×17 system (the truck's Newton step)"
STIFFNESSES = np.linspace(5e5, 1e7, 20)
"""k_px of the sweeps, N/m."""
DEGREES = np.linspace(1.0, 20.0, 20)


def _yardstick() -> Callable[[], None]:
    matrix = np.random.default_rng(0).standard_normal((17, 17)) + 17 * np.eye(17)
    vector = np.ones(17)

    def solves() -> None:
        for _ in range(1000):
            np.linalg.solve(matrix, vector)
    return solves


def _timed(case: str, func: Callable[[], object], repeat: int,
           target: float | None) -> dict:
    """Median wall-clock and CPU time of one case (CPU time: see ``median_seconds``)."""
    return {"case": case, "median_s": median_seconds(func, repeat=repeat),
            "cpu_median_s": median_seconds(func, repeat=repeat, clock=time.process_time),
            "target_s": target}


def _sweep(points: list[tuple[VehicleSpec, float]], warm: bool) -> Callable[[], None]:
    def run() -> None:
        sweep = Sweep() if warm else None
        for spec, degree in points:
            curving.analyze(spec, degree_of_curve=degree, sweep=sweep)
    return run


def run() -> list[dict]:
    spec = presets.load("mit-conventional-new-loaded")
    ten = curve(degree_of_curve=10)
    model = contact_model(spec, ten)
    rows = [_timed(YARDSTICK, _yardstick(), 7, None),
            _timed("one truck, 10° curve, new wheels (two-point contact)",
                   lambda: TruckCurving(spec, ten, 1, model).solve(), 21, 0.005),
            _timed("vehicle (front + rear truck), 10° curve",
                   lambda: curving.analyze(spec, degree_of_curve=10), 21, 0.01)]
    axes = {"k_px 5e5..1e7 N/m at 10°": [(spec.with_overrides(
                {"primary.longitudinal_stiffness": k}), 10.0) for k in STIFFNESSES],
            "curve 1..20°": [(spec, float(d)) for d in DEGREES]}
    for name, points in axes.items():
        for warm in (False, True):
            rows.append(_timed(f"20-point vehicle sweep, {name}, "
                               f"{'warm (Sweep)' if warm else 'cold'}",
                               _sweep(points, warm), 7, None))
    start = time.perf_counter()
    for kpx in STIFFNESSES:
        varied = spec.with_overrides({"primary.longitudinal_stiffness": kpx})
        for degree in (2.5, 5, 10, 20):
            condition = curve(degree_of_curve=degree)
            TruckCurving(varied, condition, 1, contact_model(varied, condition)).solve()
    rows.append({"case": "4 curves × 20 k_px, front truck", "median_s": time.perf_counter() - start,
                 "target_s": 5.0})
    yardstick, cpu_yardstick = rows[0]["median_s"], rows[0]["cpu_median_s"]
    for row in rows:
        row["ratio_to_yardstick"] = row["median_s"] / yardstick
        if "cpu_median_s" in row:
            row["cpu_ratio_to_yardstick"] = row["cpu_median_s"] / cpu_yardstick
    return rows
