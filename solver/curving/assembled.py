"""Curving of the families solved as whole assembled vehicles (locomotives, Garg's freight
car, the Kanoje wagon): the equilibrium of ``solver.assembly.curving.AssembledCurving``
reported as a :class:`solver.curving.result.CurvingResult`, one truck per entry.

The specs of these families carry linearised wheel/rail data only, so the contact is the
built-in S1002/UIC60 pair (1:40, 1435 mm) with Kalker's coefficients of the Hertz ellipses
at the static wheel load and friction :data:`FRICTION`, rigid rails, the cant-deficiency
load shift of ``solver.assembly.curving.load_shift`` (docs/validation.md, "Curving of the
assembled vehicle model"). The condition's misalignment offsets each truck's lead and
trailing wheelset as App. H's (:func:`wheelset_misalignment`); its drive torque acts on
every wheelset's spin equilibrium as App. H's (the contact model's ``drive_torque``), its
buff force at the carbody ends as App. H's (:func:`coupler_force`). The
Kanoje wagon's spec has its own idealised two-zone profile and friction 0.15 for its
hunting model; its curving takes the same pair and friction as the other families, so that
their rows compare. The vehicle curves right (the left wheel outer), as App. H, or left
(``direction``: the equations' curvature, cant deficiency, load shift and outward forces
change sign; the right wheels are the outer, flanging ones).
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import replace
from typing import Any

from solver.assembly.curving import AssembledCurving, CurvingState, load_shift, profile_contact
from solver.assembly.elements import Breakaway
from solver.assembly.model import VehicleModel
from solver.curving.analysis import Sweep, coupler_force, power_balance_error, wheel_result
from solver.curving.condition import CurveCondition, Misalignment
from solver.curving.result import CurvingResult, ElementResult, TruckResult, WheelsetResult
from solver.curving.track import Curve, curve
from solver.curving.wheelset import WheelsetContactModel

WHEEL_PROFILE, RAIL_PROFILE = "s1002", "uic60"
FRICTION = 0.3
"""Wheel/rail friction coefficient of the assembled families' curving contact."""
WHOLE_VEHICLE = 0
"""Key of the whole vehicle's last equilibrium in ``Sweep.starts`` (App. H's trucks are
+1 and -1)."""


def _contact(sweep: Sweep, axle_load: float, shift: float,
             creep_law: str) -> WheelsetContactModel:
    """The profile contact at these wheel loads with the spec's ``wheel_rail.creep_law``,
    built once per sweep (the contact table's Hertz coefficients take a while)."""
    key = (axle_load, shift, creep_law)
    if key not in sweep.contacts:
        sweep.contacts[key] = profile_contact(WHEEL_PROFILE, RAIL_PROFILE, axle_load, shift,
                                              friction=FRICTION, creep_law=creep_law)
    return sweep.contacts[key]


def analyze(spec: Any, model: VehicleModel, condition: CurveCondition, *,
            truck_frame: str, sweep: Sweep | None = None,
            breakaways: Sequence[Breakaway] = ()) -> CurvingResult:
    """The whole-vehicle equilibrium of ``model`` (``spec``'s assembly) on ``condition``;
    ``truck_frame`` is the prefix of the body numbered per truck whose lateral and yaw are
    reported as the truck's (e.g. ``truck`` → truck1, truck2). The condition's fields
    away from their defaults must be among the family's ``curving_fields``
    (``solver.families``; ``solver.curving.analyze`` has checked them). Raises
    CurvingConvergenceError without an equilibrium; ``sweep`` keeps the contact models and
    the equilibrium for the next point of a study (its Newton solve starts there);
    ``breakaways`` the model's force-limited elements (the wagon's centre plate)."""
    track = curve(**condition.model_dump(include={"degree_of_curve", "radius",
                                                  "superelevation", "cant_deficiency",
                                                  "speed"}))
    sweep = Sweep() if sweep is None else sweep
    sign = condition.sign
    shift = load_shift(model, track.cant_deficiency, spec.wheelset.contact_half_distance)
    contact = _contact(sweep, spec.axle_load, sign * shift, spec.wheel_rail.creep_law)
    if condition.drive_torque:
        contact = replace(contact, drive_torque=condition.drive_torque)
    half_carbody = condition.carbody_lateral_force + coupler_force(spec, condition, track)
    extra = {"carbody.lateral": 2 * sign * half_carbody} if half_carbody else None
    state = AssembledCurving(model, contact, track, sign, breakaways=breakaways,
                             extra_forces=extra,
                             misalignment=wheelset_misalignment(model, condition.misalignment)
                             ).solve(start=sweep.starts.get(WHOLE_VEHICLE))
    if state.unknowns is not None:
        sweep.starts[WHOLE_VEHICLE] = state.unknowns
    per_truck = len(model.contacts) // 2
    trucks = [_truck_result(state, track, position, truck_frame, t, per_truck,
                            contact.drive_torque, sign)
              for t, position in ((1, "front"), (2, "rear"))]
    return CurvingResult(
        family=spec.kind, direction=condition.direction,
        radius=None if track.tangent else track.radius,
        degree_of_curve=track.degree_of_curve, cant_deficiency=track.cant_deficiency,
        speed=track.speed, flanging_wheel_work=trucks[0].flanging_wheel_work,
        total_work=trucks[0].total_work, trucks=trucks,
        elements=[ElementResult(name=e.name, type=e.kind, state=e.state, deflection=e.stretch,
                                force=e.force) for e in state.elements])


def wheelset_misalignment(model: VehicleModel, misalignment: Misalignment
                          ) -> dict[str, float]:
    """App. H's misalignment (Fig. H.8: y1m, ψ1m of the lead, y2m, ψ2m of the trailing
    wheelset, the same in both trucks) as resting offsets of the model's wheelset
    coordinates: in each truck (the first and second half of the contacts, front to back)
    the first wheelset is the lead one, the last the trailing one; a three-axle truck's
    middle wheelset is aligned."""
    per_truck = len(model.contacts) // 2
    offsets: dict[str, float] = {}
    for truck in range(2):
        wheelsets = model.contacts[truck * per_truck:(truck + 1) * per_truck]
        for contact, (lateral, yaw) in (
                (wheelsets[0], (misalignment.lead_lateral, misalignment.lead_yaw)),
                (wheelsets[-1], (misalignment.trailing_lateral, misalignment.trailing_yaw))):
            offsets[f"{contact.wheelset}.lateral"] = lateral
            offsets[f"{contact.wheelset}.yaw"] = yaw
    return offsets


def _truck_result(state: CurvingState, track: Curve, position: str, frame: str, truck: int,
                  per_truck: int, drive_torque: float, sign: int) -> TruckResult:
    """One truck's wheelsets (lead first) of the whole-vehicle equilibrium; the truck's
    lateral and yaw are its frame body's track-relative coordinates; ``sign`` the curve
    direction (+1 right: the left wheel outer)."""
    outer = 0 if sign > 0 else 1
    wheelsets = state.wheelsets[(truck - 1) * per_truck:truck * per_truck]
    total = float(sum(w.patches.work.sum() for w in wheelsets))
    return TruckResult(
        position=position,
        flanging_wheel_work=float(wheelsets[0].patches.work[outer].sum()),
        total_work=total, power=total * track.speed,
        truck_lateral=state.coordinates[f"{frame}{truck}.lateral"],
        truck_yaw=state.coordinates[f"{frame}{truck}.yaw"],
        secondary_yaw_torque=None,
        wheelsets=[WheelsetResult(
            lateral_excursion=w.lateral, angle_of_attack=w.yaw, spin_perturbation=w.spin,
            rail_displacement=w.rail_displacement.tolist(), primary_lateral_stroke=None,
            primary_longitudinal_stroke=None) for w in wheelsets],
        wheels=[wheel_result(FRICTION, w, index + 1, side)
                for index, w in enumerate(wheelsets) for side in (0, 1)],
        power_balance_error=power_balance_error(wheelsets, sign * track.curvature,
                                                drive_torque),
        continuation_steps=state.continuation_steps)
