"""Issue 26 speed targets: a vehicle curving solve of the assembled MIT truck (front and
rear half-vehicle reductions, ``solver.assembly.mit.half_vehicle``) ≤ 2× today's App. H
solve (``solver.curving.truck.TruckCurving``, front and rear) on the same contact model, and
a locomotive or freight-car solve (whole vehicle on S1002/UIC60: the locomotives, the
six-axle one with its clearances too, Garg's three-piece car with its friction wedges and
centre plates, the Kanoje wagon with its centre-plate breakaways) ≤ 5× the MIT truck's,
read as the App. H vehicle solve (the ratio to the assembled MIT vehicle is given too). All
cases are timed interleaved in one run (the machine is shared) in CPU time, model
assembly included, the contact model (table, creep coefficients) built once beforehand as
``solver.curving.analysis.Sweep`` does."""

from __future__ import annotations

import time
from collections.abc import Callable

from benchmarks.timing import interleaved_medians
from solver import presets
from solver.assembly import locomotive, mit, three_piece, wagon
from solver.assembly.curving import AssembledCurving, load_shift, profile_contact
from solver.assembly.elements import Breakaway
from solver.assembly.model import VehicleModel
from solver.curving.analysis import contact_model
from solver.curving.track import curve
from solver.curving.truck import TruckCurving

FRICTION = 0.3
REPEAT = 40
ELEMENTS = {"primary.middle_axle_lateral_play": 0.01, "secondary.lateral_bump_stop_gap": 0.02,
            "secondary.lateral_bump_stop_stiffness": 1.0e6}
"""The clearances of tests/assembly/curving_cases.py's element cases."""


def _mit() -> tuple[Callable[[], object], Callable[[], object]]:
    spec = presets.load("mit-conventional-new-loaded")
    ten = curve(degree_of_curve=10)
    contact = contact_model(spec, ten)
    breakaway = [Breakaway("truck.secondary_yaw", spec.secondary.yaw_breakaway_torque)]

    def app_h() -> None:
        for sign in (1, -1):
            TruckCurving(spec, ten, sign, contact).solve()

    def assembled() -> None:
        for truck in ("front", "rear"):
            AssembledCurving(mit.half_vehicle(spec, truck), contact, ten,
                             breakaways=breakaway).solve()
    return app_h, assembled


def _vehicle(preset: str, build: Callable[..., tuple[VehicleModel, list[Breakaway]]],
             overrides: dict[str, float] | None = None) -> Callable[[], object]:
    """One solve of ``preset``'s model (with ``overrides``) and breakaway elements from
    ``build(spec)``."""
    spec = presets.load(preset).with_overrides(overrides or {})
    condition = curve(radius=300.0, cant_deficiency=0.1)
    shift = load_shift(build(spec)[0], condition.cant_deficiency,
                       spec.wheelset.contact_half_distance)
    contact = profile_contact("s1002", "uic60", spec.axle_load, shift, friction=FRICTION)

    def solve() -> object:
        model, breakaways = build(spec)
        return AssembledCurving(model, contact, condition, breakaways=breakaways).solve()
    return solve


def run() -> list[dict]:
    app_h, assembled = _mit()
    cases = {"six-axle locomotive, 300 m, 0.1 rad, S1002/UIC60":
             _vehicle("locomotive-6axle", lambda spec: (locomotive.locomotive(spec), [])),
             "four-axle locomotive, 300 m, 0.1 rad, S1002/UIC60":
             _vehicle("locomotive-4axle", lambda spec: (locomotive.locomotive(spec), [])),
             "three-piece freight car (wedges, centre plates), 300 m, 0.1 rad, S1002/UIC60":
             _vehicle("freight-three-piece", lambda spec: (three_piece.freight_car(spec), [])),
             "six-axle locomotive with middle-axle play and bump stops, same":
             _vehicle("locomotive-6axle", lambda spec: (locomotive.locomotive(spec), []),
                      ELEMENTS),
             "Kanoje wagon (indian-freight-empty), 300 m, 0.1 rad, S1002/UIC60":
             _vehicle("indian-freight-empty", wagon.curving_model)}
    times = interleaved_medians([app_h, assembled, *cases.values()], REPEAT,
                                clock=time.process_time)
    rows = [{"case": "MIT vehicle (front + rear truck), 10°, App. H solver",
             "median_s": times[0], "target_s": None},
            {"case": "MIT vehicle (front + rear truck), 10°, assembled reduction",
             "median_s": times[1], "target_s": 2 * times[0], "ratio_to_app_h": times[1] / times[0]}]
    for (case, _), seconds in zip(cases.items(), times[2:]):
        rows.append({"case": case, "median_s": seconds, "target_s": 5 * times[0],
                     "ratio_to_app_h": seconds / times[0],
                     "ratio_to_assembled_mit": seconds / times[1]})
    return rows
