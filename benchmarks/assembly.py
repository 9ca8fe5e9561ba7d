"""Issue 25 speed target: the linear analysis of the assembled truck6 (solver.assembly)
≤ 1.2× that of today's hand-derived truck6, measured in one run. The analysis is what
``stability.analyze`` does with the model it builds: build, eigenvalues on the grid, scan
and refine, modes at the critical speed, mode tracking. Both models are timed
interleaved, so load from other processes on a shared machine hits both alike."""

from __future__ import annotations

from collections.abc import Callable

import numpy as np

from benchmarks.timing import interleaved_medians
from solver import presets
from solver.assembly import mit
from solver.mechanics.system import LinearSystem
from solver.stability.critical_speed import SpeedGrid, scan
from solver.stability.modal import modes
from solver.stability.tracking import track
from tests.reference import truck6

REPEAT = 40


def run() -> list[dict]:
    spec = presets.load("mit-conventional-new")
    hand, assembled = interleaved_medians(
        [lambda: _analysis(lambda: truck6.model(spec)),
         lambda: _analysis(lambda: mit.truck6(spec).linear_system())], REPEAT, warmup=3)
    build_hand, build_assembled = interleaved_medians(
        [lambda: truck6.model(spec), lambda: mit.truck6(spec).linear_system()], REPEAT,
        warmup=3)
    return [
        {"case": "6-DOF linear analysis, hand-derived truck6", "median_s": hand,
         "target_s": None},
        {"case": "6-DOF linear analysis, assembled truck6", "median_s": assembled,
         "target_s": 1.2 * hand, "ratio_to_hand_derived": assembled / hand},
        {"case": "6-DOF model build only, hand-derived", "median_s": build_hand,
         "target_s": None},
        {"case": "6-DOF model build only, assembled", "median_s": build_assembled,
         "target_s": None, "ratio_to_hand_derived": build_assembled / build_hand},
    ]


def _analysis(build: Callable[[], LinearSystem], grid: SpeedGrid = SpeedGrid()) -> None:
    """The steps of ``stability.analyze`` on the model ``build`` returns."""
    system = build()
    values, vectors = np.linalg.eig(system.state_matrices(grid.speeds()))
    result = scan(system, grid, values)
    speed = result.critical_speed or grid.maximum
    modes(system, speed)
    track(system, grid.speeds(), values, vectors, "truck6", tuple(
        c.speed for c in result.crossings if c.direction == "destabilizing"))
