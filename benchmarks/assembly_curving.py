"""Issue 26 speed targets: a vehicle curving solve of the assembled MIT truck (front and
rear half-vehicle reductions, ``solver.assembly.mit.half_vehicle``) ≤ 2× today's App. H
solve (``solver.curving.truck.TruckCurving``, front and rear) on the same contact model, and
a locomotive or freight-car solve (whole vehicle on S1002/UIC60) ≤ 5× the assembled MIT
vehicle's. All cases are timed interleaved in one run (the machine is shared), model
assembly included, the contact model (table, creep coefficients) built once beforehand as
``solver.curving.analysis.Sweep`` does."""

from __future__ import annotations

from collections.abc import Callable

from benchmarks.assembly import _interleaved
from solver import presets
from solver.assembly import locomotive, mit, three_piece
from solver.assembly.curving import AssembledCurving, Breakaway, load_shift, profile_contact
from solver.assembly.model import VehicleModel
from solver.curving.analysis import contact_model
from solver.curving.track import curve
from solver.curving.truck import TruckCurving

FRICTION = 0.3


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


def _vehicle(preset: str, build: Callable[..., VehicleModel]) -> Callable[[], object]:
    spec = presets.load(preset)
    condition = curve(radius=300.0, cant_deficiency=0.1)
    shift = load_shift(build(spec), condition.cant_deficiency,
                       spec.wheelset.contact_half_distance)
    contact = profile_contact("s1002", "uic60", spec.axle_load, shift, friction=FRICTION)
    return lambda: AssembledCurving(build(spec), contact, condition).solve()


def run() -> list[dict]:
    app_h, assembled = _mit()
    cases = {"six-axle locomotive, 300 m, 0.1 rad, S1002/UIC60":
             _vehicle("locomotive-6axle", locomotive.locomotive),
             "four-axle locomotive, 300 m, 0.1 rad, S1002/UIC60":
             _vehicle("locomotive-4axle", locomotive.locomotive),
             "three-piece freight car, 300 m, 0.1 rad, S1002/UIC60":
             _vehicle("freight-three-piece", three_piece.freight_car)}
    times = _interleaved([app_h, assembled, *cases.values()])
    rows = [{"case": "MIT vehicle (front + rear truck), 10°, App. H solver",
             "median_s": times[0], "target_s": None},
            {"case": "MIT vehicle (front + rear truck), 10°, assembled reduction",
             "median_s": times[1], "target_s": 2 * times[0], "ratio_to_app_h": times[1] / times[0]}]
    for (case, _), seconds in zip(cases.items(), times[2:]):
        rows.append({"case": case, "median_s": seconds, "target_s": 5 * times[1],
                     "ratio_to_assembled_mit": seconds / times[1]})
    return rows
