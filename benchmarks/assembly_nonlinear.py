"""Issue 25 speed target: a 10 s nonlinear run of a locomotive assembled from bodies and
elements (``solver.assembly.nonlinear``, one kernel for every family) ≤ 2× the freight
wagon's 10 s run (``solver.nonlinear.simulate``, its hand-written kernel), measured in one
process, interleaved so that load from other processes hits both alike. Two pairs: decaying
runs below the critical speed, and flange-contact hunting above it (both released from
their least-damped mode shape at 0.9 y_fc), on the linear geometry (constant conicity,
like the wagon's idealised profile) and on S1002/UIC60. The six-axle locomotive has 21
coordinates, 42 states, as many as the wagon."""

from __future__ import annotations

from benchmarks.timing import interleaved_medians
from solver import presets
from solver.assembly.nonlinear import NonlinearContact, NonlinearVehicle, simulate
from solver.assembly.nonlinear_critical_speed import hunting_disturbance
from solver.contact.tables import pair_constraints
from solver.nonlinear import simulate as simulate_wagon
from solver.nonlinear.critical_speed import hunting_disturbance as wagon_disturbance
from solver.stability.critical_speed import scan

REPEAT = 5
DURATION = 10.0
RELEASE = 0.005
"""m: the decaying runs start with every body shifted laterally, as the wagon's default."""


def run() -> list[dict]:
    wagon = presets.load("indian-freight-empty")
    wagon_start = wagon_disturbance(wagon, 50.0)
    spec = presets.load("locomotive-6axle")
    rows = []
    for geometry, name in (("linear", "linear geometry, y_fc 8 mm"),
                           (pair_constraints("s1002", "uic60"), "S1002/UIC60")):
        locomotive = NonlinearVehicle.of(spec, NonlinearContact(geometry=geometry))
        critical = scan(locomotive.linear_system()).critical_speed
        assert critical is not None
        below, above = 0.8 * critical, 1.15 * critical
        loco_start = hunting_disturbance(locomotive, above)
        pairs = (
            ("decaying", 20.0, below,
             lambda: simulate_wagon(wagon, 20.0, DURATION),
             lambda v=locomotive, speed=below: simulate(v, speed, DURATION,
                                                        initial_lateral_displacement=RELEASE)),
            ("hunting", 50.0, above,
             lambda: simulate_wagon(wagon, 50.0, DURATION, initial_state=wagon_start),
             lambda v=locomotive, speed=above, start=loco_start: simulate(
                 v, speed, DURATION, initial_state=start)))
        for label, wagon_speed, loco_speed, wagon_run, loco_run in pairs:
            wagon_s, loco_s = interleaved_medians([wagon_run, loco_run], REPEAT)
            rows += [
                {"case": f"10 s wagon run, {label} ({wagon_speed:.1f} m/s)",
                 "median_s": wagon_s, "target_s": None},
                {"case": f"10 s locomotive-6axle run, {name}, {label} ({loco_speed:.1f} m/s)",
                 "median_s": loco_s, "target_s": 2 * wagon_s, "ratio_to_wagon": loco_s / wagon_s},
            ]
    return rows
