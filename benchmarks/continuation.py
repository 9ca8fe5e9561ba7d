"""Issue 16 speed targets (freight wagon ``indian-freight-empty``, one core): the fold speed
alone in ≤ 10 s (the critical-speed search of ``bifurcation_diagram``: from the Hopf point
to the first fold into stable flange orbits), and the bifurcation diagram from the Hopf
point through the fold to the upper stable branch in ≤ 60 s. Also timed, without a target:
``critical_speed``, which adds the 8-s ramp, tracks its hunting below the fold and releases
the wagon once below the result to look for hunting of the other kind. The
yardstick measured in the same run is 10 s of flange-contact hunting at 50 m/s (issue 6's
≤ 1 s case), so the figures can be compared across loads of the shared machine."""

from __future__ import annotations

import time

from benchmarks.timing import median_seconds
from solver import presets
from solver.nonlinear import bifurcation_diagram, critical_speed, simulate
from solver.nonlinear.critical_speed import hunting_disturbance

DIAGRAM_RANGE = (38.0, 48.0)
"""m/s: the preset's Hopf point (44.14), fold (40.41) and upper stable stretch (42.0-45.4)."""


def _timed(function):
    start = time.perf_counter()
    result = function()
    return result, time.perf_counter() - start


def run() -> list[dict]:
    spec = presets.load("indian-freight-empty")
    hunting = hunting_disturbance(spec, 50.0)
    yardstick = median_seconds(lambda: simulate(spec, 50.0, 10.0, initial_state=hunting),
                               repeat=3, warmup=1)
    def fold_search():
        return bifurcation_diagram(spec, stop_at_critical_speed=True, stability="folds")

    fold_search()  # loads the shooting kernels from numba's cache (≈0.7 s, once per process)
    fold, fold_s = _timed(fold_search)
    critical, critical_s = _timed(lambda: critical_speed(spec))
    diagram, diagram_s = _timed(lambda: bifurcation_diagram(spec, DIAGRAM_RANGE))
    return [
        {"case": "yardstick: 10 s at 50 m/s, flange-contact limit cycle",
         "median_s": yardstick, "target_s": None},
        {"case": "fold speed by continuation from the Hopf point", "median_s": fold_s,
         "target_s": 10.0, "ratio_to_yardstick": fold_s / yardstick,
         "fold_speed_mps": fold.fold_speed, "orbits": len(fold.points),
         "full_jacobians": fold.full_jacobians},
        {"case": "nonlinear critical speed (fold, 8-s ramp, its hunting tracked below, a "
                 "release below it for the other kind)",
         "median_s": critical_s, "target_s": None, "ratio_to_yardstick": critical_s / yardstick,
         "critical_speed_mps": critical.critical_speed, "method": critical.method,
         "hunting_kind": critical.hunting_kind,
         "coexisting": None if critical.coexisting is None else critical.coexisting.kind},
        {"case": f"bifurcation diagram {DIAGRAM_RANGE[0]:g}-{DIAGRAM_RANGE[1]:g} m/s, "
                 "Floquet multipliers at every orbit", "median_s": diagram_s,
         "target_s": 60.0, "ratio_to_yardstick": diagram_s / yardstick,
         "orbits": len(diagram.points), "full_jacobians": diagram.full_jacobians,
         "folds_mps": [fold.speed for fold in diagram.folds]},
    ]
