"""The MIT generic-truck vehicle assembled from bodies and elements (App. C, D, E).

``truck6``: the 6-DOF truck on an inertial carbody (App. C with the App. D linkages);
``vehicle15``: two trucks and the carbody (App. E). The App. C.1 assumptions the
hand-derived models make are made here by the choice of bodies and elements:
- wheelsets and truck frames carry lateral and yaw inertia only; the truck rolls with the
  mean roll of its wheelsets, φT = σ(y1 + y2)/(2a) (a constraint, App. C.1, E-2), and no
  truck or wheelset roll inertia enters (the primary vertical springs are rigid, so there
  is no primary vertical element);
- in ``truck6`` the carbody is a fixed reference and the truck does not roll;
- the carbody's weight above the secondary suspension is a negative roll stiffness (E-16);
- wheel/rail forces are the App. C blocks of ``solver.stability.wheelrail`` with its
  ``Assumptions`` (the report's approximations: no roll-rate creepage, constant wheel
  loads, creep coefficients at the nominal load).
Heights: the wheelset centre at r0, the truck c.g. at ``truck.cg_height`` (Table 2.3's
h_c), the primary lateral springs h_tp below it, the secondary h_ts above it and the
carbody c.g. h_cs above the secondary. The leading wheelset sits at x = +b, the front
truck under x = +l_s (sign s = +1), the rear one under x = -l_s (s = -1).
"""

from __future__ import annotations

from solver.assembly.bodies import Body, Coordinate, ground
from solver.assembly.elements import (
    Deflection,
    SpringDamper,
    WheelRailContact,
    Y,
    Z,
    displacement,
    gravity_roll,
    rotation,
)
from solver.assembly.model import VehicleModel
from solver.assembly.suspension import axlebox_pair, secondary_suspension
from solver.mechanics.assembly import WheelsetForceBlocks
from solver.spec import VehicleSpec
from solver.spec.vehicle import GRAVITY
from solver.stability.wheelrail import (
    DEFAULT_ASSUMPTIONS,
    Assumptions,
    linear_geometry,
    wheelset_force_blocks,
)


def truck6(spec: VehicleSpec, truck: str = "front",
           assumptions: Assumptions = DEFAULT_ASSUMPTIONS) -> VehicleModel:
    """The front (s = +1) or rear (s = -1) truck on an inertial carbody (App. C, D)."""
    carbody = ground("carbody", height=_carbody_height(spec))
    wheelsets, frame, elements = _generic_truck(spec, "", 1 if truck == "front" else -1,
                                                carbody, rolls=False)
    return VehicleModel((*wheelsets, frame, carbody), tuple(elements),
                        _contacts(wheelsets, wheelset_force_blocks(spec, assumptions)))


def vehicle15(spec: VehicleSpec, assumptions: Assumptions = DEFAULT_ASSUMPTIONS
              ) -> VehicleModel:
    """Two generic trucks under a carbody with lateral, yaw and roll (App. E)."""
    body = spec.carbody
    carbody = Body("carbody", ("lateral", "yaw", "roll"),
                   {"lateral": body.mass + body.payload_mass, "yaw": body.yaw_inertia,
                    "roll": body.roll_inertia}, height=_carbody_height(spec))
    bodies: list[Body] = []
    all_wheelsets: list[Body] = []
    elements: list[SpringDamper] = []
    for prefix, sign in (("truck1.", 1), ("truck2.", -1)):
        wheelsets, frame, truck_elements = _generic_truck(spec, prefix, sign, carbody,
                                                          rolls=True)
        bodies += [*wheelsets, frame]
        all_wheelsets += wheelsets
        elements += truck_elements
    weight = (body.mass + body.payload_mass) * GRAVITY
    elements.append(gravity_roll("carbody.gravity", carbody, weight,
                                 body.cg_height_above_secondary))
    return VehicleModel((*bodies, carbody), tuple(elements),
                        _contacts(all_wheelsets, wheelset_force_blocks(spec, assumptions)))


def half_vehicle(spec: VehicleSpec, truck: str = "front",
                 assumptions: Assumptions = DEFAULT_ASSUMPTIONS) -> VehicleModel:
    """The App. H.1.1 curving model as an assembly: one truck (no roll) under half the
    carbody, whose lateral is free and whose yaw is held along the vehicle's chord (the
    carbody body at x = 0 has a lateral coordinate only); front (s = +1) or rear truck."""
    body = spec.carbody
    carbody = Body("carbody", ("lateral",), {"lateral": 0.5 * (body.mass + body.payload_mass)},
                   height=_carbody_height(spec))
    wheelsets, frame, elements = _generic_truck(spec, "", 1 if truck == "front" else -1,
                                                carbody, rolls=False)
    return VehicleModel((*wheelsets, frame, carbody), tuple(elements),
                        _contacts(wheelsets, wheelset_force_blocks(spec, assumptions)))


def _carbody_height(spec: VehicleSpec) -> float:
    return (spec.truck.cg_height + spec.truck.secondary_height
            + spec.carbody.cg_height_above_secondary)


def _contacts(wheelsets: list[Body], blocks: WheelsetForceBlocks
              ) -> tuple[WheelRailContact, ...]:
    return tuple(WheelRailContact(w.name, blocks) for w in wheelsets)


def _generic_truck(spec: VehicleSpec, prefix: str, sign: int, carbody: Body, rolls: bool
                   ) -> tuple[list[Body], Body, list[SpringDamper]]:
    """Wheelsets, frame and the elements of one truck (primary, secondary, linkages)."""
    ws, tr = spec.wheelset, spec.truck
    x, b = sign * spec.carbody.truck_center_half_distance, tr.half_wheelbase
    wheelsets = [Body(f"{prefix}wheelset{i}", ("lateral", "yaw"),
                      {"lateral": ws.mass, "yaw": ws.yaw_inertia}, height=ws.rolling_radius,
                      location=(x + offset, 0.0))
                 for i, offset in ((1, b), (2, -b))]
    roll_per_lateral = (linear_geometry(spec).roll_coefficient
                        / (2 * ws.contact_half_distance))
    roll: dict[Coordinate, dict[str, float]] = (
        {"roll": {w.dof("lateral"): roll_per_lateral for w in wheelsets}} if rolls else {})
    frame = Body(f"{prefix}truck", ("lateral", "yaw"),
                 {"lateral": tr.mass, "yaw": tr.yaw_inertia}, height=tr.cg_height,
                 location=(x, 0.0), constraints=roll)
    secondary = secondary_suspension(frame, carbody, x, frame.height + tr.secondary_height,
                                     spec.secondary)
    elements = (_primary(spec, wheelsets, frame) + secondary
                + _linkages(spec, wheelsets, frame, carbody, sign))
    return wheelsets, frame, elements


def _primary(spec: VehicleSpec, wheelsets: list[Body], frame: Body) -> list[SpringDamper]:
    """Per axlebox: longitudinal k_px and lateral k_py at ±d_p, h_tp below the truck c.g.
    (C-18..C-21, E-2)."""
    p, b = spec.primary, spec.truck.half_wheelbase
    height = frame.height - spec.truck.primary_height
    return [element for wheelset, x in zip(wheelsets, (b, -b)) for element in axlebox_pair(
        wheelset, frame, x, height, p.half_spacing,
        (p.longitudinal_stiffness, p.lateral_stiffness, 0.0),
        (p.longitudinal_damping, p.lateral_damping, 0.0))]


def steering_offsets(spec: VehicleSpec, wheelsets: list[Body], frame: Body, carbody: Body,
                     sign: int) -> tuple[Deflection, Deflection]:
    """The geometric offsets (Δψ, Δy) of the steering laws (2-12), (2-13), App. D:
        Δψ = s·{2G1[ψ̄ - ψc] + 2G2[χ - ψc] + 2G4(ψT - ψc) + 2G5[ψ̄ - ψT] + 2G6[χ - ψT]}
             + 2G3[ȳ - yT]
        Δy = 2H1[ȳ - yc] + 2H2(yT - yc) + 2H3[ȳ - yT]
    with ψ̄, ȳ the wheelset pair's mean yaw and lateral, χ = (y1 - y2)/(2b) its chord and
    yc the carbody's lateral displacement above the truck centre."""
    g = spec.steering.effective_gains()
    b = spec.truck.half_wheelbase
    w1, w2 = wheelsets
    yaw1, yaw2 = rotation(w1, Z), rotation(w2, Z)
    y1, y2 = displacement(w1.point(), Y), displacement(w2.point(), Y)
    mean_yaw, mean_lateral, chord = (yaw1 + yaw2) / 2, (y1 + y2) / 2, (y1 - y2) / (2 * b)
    yt, psit = displacement(frame.point(), Y), rotation(frame, Z)
    psic = rotation(carbody, Z)
    yc = displacement(carbody.point(sign * spec.carbody.truck_center_half_distance), Y)
    yaw_sensed = (
        2 * g.g1 * (mean_yaw - psic) + 2 * g.g2 * (chord - psic) + 2 * g.g4 * (psit - psic)
        + 2 * g.g5 * (mean_yaw - psit) + 2 * g.g6 * (chord - psit)
    )
    delta_psi = sign * yaw_sensed + 2 * g.g3 * (mean_lateral - yt)
    delta_y = (2 * g.h1 * (mean_lateral - yc) + 2 * g.h2 * (yt - yc)
               + 2 * g.h3 * (mean_lateral - yt))
    return delta_psi, delta_y


def _linkages(spec: VehicleSpec, wheelsets: list[Body], frame: Body, carbody: Body,
              sign: int) -> list[SpringDamper]:
    """Interaxle bending k_b2 and shear k_s2, wheelset-truck bending k_b3 and shear k_s3,
    each in series with its steering offset (D-5, D-14), dampers without it (D-2). The
    shear deflections are the wheelsets' relative lateral motion at the truck centre."""
    ia, st, b = spec.interaxle, spec.steering, spec.truck.half_wheelbase
    delta_psi, delta_y = steering_offsets(spec, wheelsets, frame, carbody, sign)
    w1, w2 = wheelsets
    yaw1, yaw2, psit = rotation(w1, Z), rotation(w2, Z), rotation(frame, Z)
    at_centre1, at_centre2 = (displacement(w1.point(-b), Y), displacement(w2.point(b), Y))
    yt = displacement(frame.point(), Y)
    name = frame.name
    return [
        SpringDamper(f"{name}.interaxle_bending", yaw1 - yaw2, ia.bending_stiffness,
                     ia.bending_damping, offset=delta_psi),
        SpringDamper(f"{name}.interaxle_shear", at_centre1 - at_centre2, ia.shear_stiffness,
                     ia.shear_damping, offset=delta_y),
        SpringDamper(f"{name}.bending1", yaw1 - psit, st.wheelset_truck_bending_stiffness,
                     offset=delta_psi / 2),
        SpringDamper(f"{name}.bending2", yaw2 - psit, st.wheelset_truck_bending_stiffness,
                     offset=-delta_psi / 2),
        SpringDamper(f"{name}.shear1", at_centre1 - yt, st.wheelset_truck_shear_stiffness,
                     offset=delta_y / 2),
        SpringDamper(f"{name}.shear2", at_centre2 - yt, st.wheelset_truck_shear_stiffness,
                     offset=-delta_y / 2),
    ]
