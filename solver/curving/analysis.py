"""``analyze``: steady-state curving of a vehicle's front and rear truck (MIT Ch. 4)."""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass, field, replace
from functools import cached_property
from typing import Any, cast

import numpy as np

from solver.contact.patches import patches
from solver.contact.table import JUMP, ConstraintTable
from solver.contact.tables import pair_table
from solver.creep.compiled import law_index
from solver.curving.condition import CurveCondition, Misalignment
from solver.curving.contact import ContactArrays, CreepCoefficientSet
from solver.curving.mirror import mirrored_coefficients, mirrored_result, mirrored_table
from solver.curving.result import (
    ContactType,
    CurvingResult,
    PatchResult,
    TruckResult,
    WheelResult,
    WheelsetResult,
)
from solver.curving.track import Curve, curve
from solver.curving.truck import (
    CurvingConvergenceError,
    TruckCurving,
    TruckInputs,
    TruckState,
)
from solver.curving.wheelset import WheelsetContactModel, WheelsetState
from solver.spec import SpecError, VehicleSpec
from solver.spec.geometry import ProfilePair
from solver.spec.vehicle import GRAVITY, WheelRail

COUPLER_REACH = 1.25
"""Default coupler distance from the carbody centre in units of l_s (truck centres at ±l_s;
a transit car's ends lie about a quarter of l_s beyond them)."""
REGIONS = ("tread", "flange")
SIDES = ("left", "right")
LOADED = 1e-6
"""Share of the wheel load below which a patch counts as unloaded (not reported)."""
CONTACT_SHARE = 0.01
"""Share of the wheel load a region must carry to count in the wheel's contact type."""


def creep_coefficient_set(spec: VehicleSpec, table: ConstraintTable) -> CreepCoefficientSet:
    """Patch coefficients at the nominal load, × creep_fraction, over the table's y grid.

    ``wheel_rail.creep_coefficient_source``: "table" takes the spec's tread and flange
    coefficients (MIT Table 2.3) for every tread and flange patch; "hertz" computes them
    from the Hertz ellipse of each patch's profile curvatures (solver.contact.patches,
    Kalker's table), filling regions without a patch from the nearest y that has one; it
    needs a profile pair (a contact table has no curvatures).
    """
    wr = spec.wheel_rail
    if wr.creep_coefficient_source == "hertz":
        pair = ((wr.geometry.wheel, wr.geometry.rail) if isinstance(wr.geometry, ProfilePair)
                else (wr.wheel_profile, wr.rail_profile))
        if not pair[0] or not pair[1]:
            raise SpecError([("wheel_rail.creep_coefficient_source",
                              "'hertz' needs a profile pair (wheel_rail.wheel_profile and "
                              "rail_profile, or wheel_rail.geometry of source 'profiles')")])
        return hertz_coefficient_set(pair[0], pair[1], table, wr.nominal_normal_load,
                                     wr.creep_fraction)
    shape = table.rolling_radius.shape

    def field(name: str) -> np.ndarray:
        values = np.array([getattr(wr.tread, name), getattr(wr.flange, name)])
        return wr.creep_fraction * np.broadcast_to(values, shape)
    f11, f12, f22, f33 = (field(n) for n in ("f11", "f12", "f22", "f33"))
    return CreepCoefficientSet(f11, f12, f22, f33, nominal_load=wr.nominal_normal_load)


def hertz_coefficient_set(wheel: str, rail: str, table: ConstraintTable, nominal_load: float,
                          creep_fraction: float = 1.0) -> CreepCoefficientSet:
    """Kalker's coefficients (× ``creep_fraction``) of each patch's Hertz ellipse at
    ``nominal_load`` (N) over the table's y grid, for the built-in or file profile pair;
    regions without a patch take the nearest y that has one."""
    hertz = patches(pair_table(wheel, rail), table.y, nominal_load).creep
    f11, f12, f22, f33 = (creep_fraction * _fill_missing(table.y, getattr(hertz, n))
                          for n in ("f11", "f12", "f22", "f33"))
    return CreepCoefficientSet(f11, f12, f22, f33, nominal_load=nominal_load)


def _fill_missing(y: np.ndarray, values: np.ndarray) -> np.ndarray:
    """NaN entries (no patch at that y) replaced by interpolation from the valid ones."""
    filled = values.copy()
    for side in (0, 1):
        for region in (0, 1):
            column = filled[:, side, region]
            valid = np.isfinite(column)
            column[~valid] = np.interp(y[~valid], y[valid], column[valid]) if valid.any() else 0.0
    return filled


def wheel_loads(spec: VehicleSpec, condition: Curve) -> np.ndarray:
    """Static wheel loads (V_L, V_R) with the cant-deficiency load shift, N (H-18..H-24).

    The unbalanced lateral forces m·g·φ_d of the bodies of one truck and its half carbody,
    acting at their centres of gravity, overturn the vehicle about the rail plane; each of
    the truck's two axles carries half of that moment as ±ΔV on its wheels 2a apart.
    Heights above the rail: wheelset r0, truck h_c, carbody h_c + h_ts + h_cs.
    """
    body, truck, ws = spec.carbody, spec.truck, spec.wheelset
    carbody_height = truck.cg_height + truck.secondary_height + body.cg_height_above_secondary
    moment = GRAVITY * condition.cant_deficiency * (
        2 * ws.mass * ws.rolling_radius + truck.mass * truck.cg_height
        + 0.5 * (body.mass + body.payload_mass) * carbody_height)
    shift = moment / 2 / (2 * ws.contact_half_distance)
    loads = spec.axle_load / 2 + np.array([shift, -shift])
    if loads.min() <= 0:
        raise ValueError(f"cant deficiency {condition.cant_deficiency:.4g} rad unloads a wheel "
                         f"completely (load shift {shift:.0f} N per wheel)")
    return loads


@dataclass(frozen=True)
class ContactGeometry:
    """What the wheelset contact model takes from ``wheel_rail`` alone (built once per
    wheel_rail and reused while it stays the same): the constraint table, the creep
    coefficients over its y grid, the kernel's arrays and the flange clearance y_sw."""

    wheel_rail: WheelRail
    table: ConstraintTable
    coefficients: CreepCoefficientSet
    arrays: ContactArrays
    switch_excursion: float | None

    @classmethod
    def of(cls, spec: VehicleSpec, previous: ContactGeometry | None = None) -> ContactGeometry:
        """The geometry of ``spec.wheel_rail``: ``previous`` if it was built for an equal
        one, else built anew."""
        if previous is not None and previous.wheel_rail == spec.wheel_rail:
            return previous
        table = spec.wheel_rail.constraint_table()
        return cls(spec.wheel_rail, table, creep_coefficient_set(spec, table),
                   ContactArrays.of(table), table.flange_contact_displacement())

    @cached_property
    def mirrored(self) -> ContactGeometry:
        """The mirror image (``solver.curving.mirror``): the right wheel at y the left
        wheel at -y; a left-hand curve on this geometry is the mirror of a right-hand one
        on that."""
        table = mirrored_table(self.table)
        return ContactGeometry(self.wheel_rail, table, mirrored_coefficients(self.coefficients),
                               ContactArrays.of(table), table.flange_contact_displacement())


def contact_model(spec: VehicleSpec, condition: Curve | None = None,
                  drive_torque: float = 0.0,
                  geometry: ContactGeometry | None = None) -> WheelsetContactModel:
    """Wheelset contact model from the spec's geometry (profiles or contact table), creep
    coefficients and loads; ``geometry`` is reused if it was built for the same
    ``wheel_rail``."""
    wr = spec.wheel_rail
    geometry = ContactGeometry.of(spec, geometry)
    return WheelsetContactModel(
        table=geometry.table, coefficients=geometry.coefficients,
        friction=wr.friction_coefficient,
        wheel_loads=np.full(2, spec.axle_load / 2) if condition is None
        else wheel_loads(spec, condition),
        drive_torque=drive_torque,
        rail_stiffness=wr.rail_lateral_stiffness,
        switch_excursion=geometry.switch_excursion,
        arrays=geometry.arrays,
        creep_law=law_index(wr.creep_law),
    )


@dataclass
class Sweep:
    """What consecutive analyses along a study axis share (issue 10): the contact geometry
    while ``wheel_rail`` stays the same, and each truck's last equilibrium, from which the
    next point's Newton solve starts (:meth:`TruckCurving.solve` ``start``; the
    continuation from tangent track runs only if that fails). Where the equilibrium is not
    unique (a fold), a warm start stays on the branch of the previous point."""

    geometry: ContactGeometry | None = None
    starts: dict[int, np.ndarray] = field(default_factory=dict)
    """Scaled unknowns of the last equilibrium per truck sign (+1 front, -1 rear; 0 the
    whole assembled vehicle, ``solver.curving.assembled``)."""
    contacts: dict[tuple[float, float, str], WheelsetContactModel] = field(default_factory=dict)
    """The assembled families' profile contact per (axle load, load shift, creep law)
    (``solver.curving.assembled``)."""


def analyze(spec: Any, condition: CurveCondition | None = None, *,
            sweep: Sweep | None = None, **keywords: Any) -> CurvingResult:
    """Steady-state curving of ``spec`` on ``condition``, by the spec's family
    (``solver.families``: the MIT generic truck by App. H's front and rear truck models,
    :func:`truck_curving`; the locomotives and Garg's freight car as whole assembled
    vehicles, ``solver.curving.assembled``).

    The keyword form ``analyze(spec, degree_of_curve=10, ...)`` takes the fields of
    :class:`CurveCondition` as SI numbers (``misalignment`` also as the tuple
    (y1m, ψ1m, y2m, ψ2m)) and builds the condition from them. ``sweep`` carries what one
    point of a study hands to the next (:class:`Sweep`; it is updated). Raises
    :class:`solver.families.UnsupportedAnalysis` for a family without curving, SpecError
    for a condition field the family's solver does not take and
    :class:`solver.curving.truck.CurvingConvergenceError` if no equilibrium is found.
    """
    from solver import families

    if condition is None:
        condition = _keyword_condition(keywords)
    elif keywords:
        raise TypeError(f"give the condition or keywords, not both ({', '.join(keywords)})")
    check_condition(spec, condition)
    backend = families.require(spec, "curving").curving
    # require() has checked that the family supports curving: it has a backend
    return cast(CurvingResult, cast(families.CurvingBackend, backend)(
        spec, condition, Sweep() if sweep is None else sweep))


def check_condition(spec: Any, condition: CurveCondition) -> None:
    """The spec's family must run curving (:class:`solver.families.UnsupportedAnalysis`)
    and take every field of ``condition`` away from its default (``Family.curving_fields``;
    SpecError naming each field it does not take)."""
    from solver import families

    found = families.require(spec, "curving")
    if found.curving_fields is None:
        return
    taken = found.curving_fields | {"kind"}
    errors = [(name, f"curving of the {found.title} does not take {name} yet (the "
                     f"{families.FAMILIES[families.DEFAULT_KIND].title} does); leave it at "
                     f"its default {info.get_default(call_default_factory=True)!r}")
              for name, info in CurveCondition.model_fields.items()
              if name not in taken
              and getattr(condition, name) != info.get_default(call_default_factory=True)]
    if errors:
        raise SpecError(errors)


def _keyword_condition(keywords: dict[str, Any]) -> CurveCondition:
    """The :class:`CurveCondition` of :func:`analyze`'s keyword form."""
    misalignment = keywords.get("misalignment")
    if isinstance(misalignment, (tuple, list)):
        keywords = {**keywords, "misalignment": dict(zip(Misalignment.model_fields,
                                                         misalignment, strict=True))}
    return CurveCondition(**keywords)


def coupler_force(spec: Any, condition: CurveCondition, track: Curve) -> float:
    """App. H's coupler force at each carbody end, N (+ towards the outer rail): a buff
    force F_b (compressive +) in couplers at L_c from the carbody centre (``coupler_distance``,
    default ``COUPLER_REACH`` × the truck-centre half distance) lying along the chord to
    identical neighbours pushes each end outwards by F_b·L_c·κ (a half-carbody truck model
    takes one end's; on the whole carbody of an assembled vehicle the two ends' forces add
    to 2·F_b·L_c·κ on its lateral, their yaw moments cancel). App. H has no carbody roll, so
    they act at the carbody's centre height, as ``carbody_lateral_force``."""
    reach = (COUPLER_REACH * spec.carbody.truck_center_half_distance
             if condition.coupler_distance is None else condition.coupler_distance)
    return float(condition.buff_force * reach * track.curvature)


def truck_curving(spec: VehicleSpec, condition: CurveCondition,
                  sweep: Sweep | None = None) -> CurvingResult:
    """Front and rear truck equilibrium on a curve (half-carbody models, App. H.1.1).

    The curve is the condition's degree of curve or radius, the running condition its
    cant deficiency or speed with the superelevation; neither means balanced running.
    ``drive_torque`` (N·m, traction positive) acts on every wheelset,
    ``carbody_lateral_force`` (N) on each half carbody. ``buff_force`` (N, compressive
    positive) in couplers at ``coupler_distance`` (m) from the carbody centre (default:
    1.25 × l_s) pushes each carbody end outwards by F_b·L_c/R: between cars on a curve the
    coupler lies along the chord, turned L_c/R from the carbody axis (small angles,
    identical neighbours). ``misalignment`` offsets the wheelsets of both trucks
    (Fig. H.8). ``coupled`` iterates the front/rear coupling through the carbody
    (H-1..H-3) instead of the decoupled half-carbody solution. ``sweep`` carries the
    contact geometry and the last equilibria from one point of a study to the next
    (:class:`Sweep`; it is updated). Raises
    :class:`solver.curving.truck.CurvingConvergenceError` if no equilibrium is found.

    App. H's model curves right; a left-hand curve is the exact mirror image
    (``solver.curving.mirror``): the right-hand curve solved with the mirrored misalignment
    on the mirrored contact geometry, its result reflected.
    """
    right = condition if condition.sign > 0 else condition.mirrored()
    track = curve(degree_of_curve=condition.degree_of_curve, radius=condition.radius,
                  superelevation=condition.superelevation,
                  cant_deficiency=condition.cant_deficiency, speed=condition.speed)
    sweep = Sweep() if sweep is None else sweep
    sweep.geometry = ContactGeometry.of(spec, sweep.geometry)
    model = contact_model(spec, track, condition.drive_torque,
                          sweep.geometry if condition.sign > 0 else sweep.geometry.mirrored)
    inputs = TruckInputs(misalignment=right.misalignment.as_tuple(),
                         carbody_lateral_force=condition.carbody_lateral_force
                         + coupler_force(spec, condition, track))
    solve = _coupled_states if condition.coupled else _decoupled_states
    states = solve(spec, track, model, inputs, sweep.starts)
    sweep.starts.update({1: states[0].unknowns, -1: states[1].unknowns})
    trucks = [_truck_result(spec, track, position, state, model.drive_torque)
              for position, state in zip(("front", "rear"), states)]
    result = CurvingResult(
        radius=None if track.tangent else track.radius,
        degree_of_curve=track.degree_of_curve,
        cant_deficiency=track.cant_deficiency, speed=track.speed,
        flanging_wheel_work=trucks[0].flanging_wheel_work, total_work=trucks[0].total_work,
        trucks=trucks,
    )
    return result if condition.sign > 0 else mirrored_result(result)


def _decoupled_states(spec: VehicleSpec, condition: Curve, model: WheelsetContactModel,
                      inputs: TruckInputs, starts: dict[int, np.ndarray]) -> list[TruckState]:
    return [TruckCurving(spec, condition, sign, model, inputs).solve(start=starts.get(sign))
            for sign in (1, -1)]


def _coupled_states(spec: VehicleSpec, condition: Curve, model: WheelsetContactModel,
                    inputs: TruckInputs, starts: dict[int, np.ndarray],
                    tolerance: float = 1e-7, max_iterations: int = 30) -> list[TruckState]:
    """Front/rear coupling through the rigid carbody (H-1..H-3), by fixed-point iteration.

    The carbody yaw beyond the chord is ψc = (y_cs1 - y_cs2)/(2 l_s) (H-1), and carbody yaw
    equilibrium under the two secondary torques τ1, τ2 (on the trucks) needs equal and
    opposite lateral forces ±(τ1 + τ2)/(2 l_s) on the front and rear half (H-2, H-3).
    """
    ls = spec.carbody.truck_center_half_distance
    yaw, force = 0.0, 0.0
    for _ in range(max_iterations):
        states = [
            TruckCurving(spec, condition, sign, model, replace(
                inputs, carbody_yaw=yaw,
                carbody_lateral_force=inputs.carbody_lateral_force + sign * force)
            ).solve(start=starts.get(sign))
            for sign in (1, -1)
        ]
        new_yaw = (states[0].carbody_lateral - states[1].carbody_lateral) / (2 * ls)
        new_force = (states[0].secondary_torque + states[1].secondary_torque) / (2 * ls)
        if (abs(new_yaw - yaw) < tolerance
                and abs(new_force - force) < tolerance * model.wheel_loads.mean()):
            return states
        yaw, force = new_yaw, new_force
    raise CurvingConvergenceError("front/rear coupling iteration did not converge",
                                  abs(new_yaw - yaw))


def _truck_result(spec: VehicleSpec, condition: Curve, position: str,
                  state: TruckState, drive_torque: float) -> TruckResult:
    b, dp = spec.truck.half_wheelbase, spec.primary.half_spacing
    kappa = condition.curvature
    total = float(sum(w.patches.work.sum() for w in state.wheelsets))
    wheelsets, wheels = [], []
    for index, (w, x, tangent) in enumerate(zip(state.wheelsets, (b, -b), (-b, b))):
        yaw_in_truck = w.yaw + tangent * kappa
        wheelsets.append(WheelsetResult(
            lateral_excursion=w.lateral, angle_of_attack=w.yaw, spin_perturbation=w.spin,
            rail_displacement=w.rail_displacement.tolist(),
            primary_lateral_stroke=w.lateral - (state.truck_lateral + x * state.truck_yaw),
            primary_longitudinal_stroke=dp * (yaw_in_truck - state.truck_yaw),
        ))
        wheels += [wheel_result(spec.wheel_rail.friction_coefficient, w, index + 1, side)
                   for side in (0, 1)]
    return TruckResult(
        position=position,
        flanging_wheel_work=float(state.wheelsets[0].patches.work[0].sum()),
        total_work=total, power=total * condition.speed,
        truck_lateral=state.truck_lateral, truck_yaw=state.truck_yaw,
        secondary_yaw_torque=state.secondary_torque,
        wheelsets=wheelsets, wheels=wheels,
        power_balance_error=power_balance_error(state.wheelsets, kappa, drive_torque),
        continuation_steps=state.continuation_steps,
    )


def wheel_result(friction: float, w: WheelsetState, wheelset: int, side: int) -> WheelResult:
    """One wheel's report (``side`` 0 left, 1 right); ``friction`` enters Nadal's limit."""
    f = w.patches
    load_share = f.normal_load[side] / max(f.normal_load[side].sum(), 1e-9)
    loaded = [r for r in (0, 1) if load_share[r] > LOADED]
    n = w.patches.normal
    track_angle = np.arctan2(np.abs(n[..., 1]), n[..., 2])
    contact = _contact_type(load_share, track_angle[side])
    lateral = float(f.force[side, :, 1].sum())
    vertical = float(f.force[side, :, 2].sum())
    delta = max((track_angle[side, r] for r in loaded), default=0.0)
    mu = friction
    patches = [
        PatchResult(
            region=REGIONS[r], normal_force=float(f.normal_load[side, r]),
            longitudinal_creepage=float(w.patches.creepage[side, r, 0]),
            lateral_creepage=float(w.patches.creepage[side, r, 1]),
            spin_creepage=float(w.patches.creepage[side, r, 2]),
            longitudinal_creep_force=float(f.creep[side, r, 0]),
            lateral_creep_force=float(f.creep[side, r, 1]),
            spin_creep_moment=float(f.creep[side, r, 2]),
            work=float(f.work[side, r]),
            contact_angle=float(track_angle[side, r]),
            rolling_radius=float(w.patches.radius[side, r]),
        )
        for r in loaded
    ]
    return WheelResult(
        wheelset=wheelset, side=SIDES[side], contact=contact, lateral_force=lateral,
        vertical_force=vertical, l_over_v=abs(lateral) / vertical if vertical > 0 else float("inf"),
        nadal_limit=(np.tan(delta) - mu) / (1 + mu * np.tan(delta)),
        work=float(f.work[side].sum()), patches=patches,
    )


def _contact_type(load_share: np.ndarray, angle: np.ndarray) -> ContactType:
    """'two-point' when both regions carry at least ``CONTACT_SHARE`` of the wheel's load at
    contact angles more than ``JUMP`` apart (two separate points, App. F.1.3.2); otherwise
    the region carrying more. On a single-point profile (Heumann) the one contact point
    passes from the tread region to the flange region with both patches loaded at the
    switch, at nearly the same angle: that is one point, not two."""
    carrying = [r for r in (0, 1) if load_share[r] >= CONTACT_SHARE]
    if len(carrying) == 2 and abs(angle[1] - angle[0]) > JUMP:
        return "two-point"
    return "flange" if load_share[1] > load_share[0] else "tread"


def power_balance_error(wheelsets: Sequence[WheelsetState], curvature: float,
                        drive_torque: float) -> float:
    """Relative error of F-33 summed over ``wheelsets``: work = F_x,ext(1 + κy) - κ M_z,ext
    + T_d·Ω/V per wheelset, Ω/V = (1+β)/r0."""
    work, external = 0.0, 0.0
    for w in wheelsets:
        work += w.patches.work.sum()
        external += (-w.force[0] * (1 + curvature * w.lateral) + curvature * w.moment[2]
                     + drive_torque * (1 + w.spin) / w.nominal_radius)
    return float(abs(work - external) / max(abs(work), 1e-12))
