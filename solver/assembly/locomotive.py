"""The road locomotive assembled from bodies and elements (Garg & Dukkipati Sec. 7.4).

``locomotive(spec)`` is loco17 (two-axle trucks) or loco21 (three-axle trucks, middle axle
at the truck centre) by ``spec.axles_per_truck``. Bodies: wheelsets (lateral, yaw), two
truck frames and the carbody (lateral, roll, yaw). The wheelsets follow the rails
vertically and do not roll, so the primary vertical springs see the truck roll alone
(7.46); the traction motors are lumped into the wheelset and truck inertias
(``solver.spec.locomotive``). Elements: per axlebox a primary bushing (k_px, k_py, k_pz)
at ±d_p, h_tp below the truck c.g.; per side a secondary bushing (k_sy, k_sz) at ±d_s,
h_ts above the truck c.g. and h_c below the carbody c.g.; per truck the secondary yaw
k_sψ; the carbody's weight above the secondary as -W_c·h_c on its roll (MIT E-16).
Wheel/rail: the App. C blocks of ``solver.stability.wheelrail`` on every wheelset.
Heights: the spec gives relative heights only, so the stack starts at the wheelset centre
r0 with the primary springs at axle height (immaterial: the wheelsets do not roll).
"""

from __future__ import annotations

from solver.assembly.bodies import Body, Coordinate
from solver.assembly.elements import SpringDamper, WheelRailContact, gravity_roll
from solver.assembly.model import VehicleModel
from solver.assembly.suspension import axlebox_pair, secondary_suspension
from solver.spec.locomotive import LocomotiveSpec
from solver.spec.vehicle import GRAVITY
from solver.stability.wheelrail import DEFAULT_ASSUMPTIONS, Assumptions, wheelset_force_blocks

BODY_COORDINATES: tuple[Coordinate, ...] = ("lateral", "roll", "yaw")


def locomotive(spec: LocomotiveSpec, assumptions: Assumptions = DEFAULT_ASSUMPTIONS
               ) -> VehicleModel:
    """The locomotive as an assembly (17 or 21 DOF), coordinates in the order of the
    hand-derived model: wheelset lateral, wheelset yaw, then trucks and carbody."""
    ws, tr, body, p = spec.wheelset, spec.truck, spec.carbody, spec.primary
    primary_height = ws.rolling_radius
    truck_height = primary_height + tr.primary_height
    secondary_height = truck_height + tr.secondary_height
    carbody = Body("carbody", BODY_COORDINATES,
                   {"lateral": body.mass, "roll": body.roll_inertia, "yaw": body.yaw_inertia},
                   height=secondary_height + body.cg_height_above_secondary)
    wheelsets: list[Body] = []
    trucks: list[Body] = []
    elements: list[SpringDamper] = []
    b = tr.half_wheelbase
    axles = (b, -b) if spec.axles_per_truck == 2 else (b, 0.0, -b)
    for t, sign in ((1, 1), (2, -1)):
        centre = sign * body.truck_center_half_distance
        frame = Body(f"truck{t}", BODY_COORDINATES,
                     {"lateral": tr.mass, "roll": tr.roll_inertia, "yaw": tr.yaw_inertia},
                     height=truck_height, location=(centre, 0.0))
        trucks.append(frame)
        for x in axles:
            wheelset = Body(f"wheelset{len(wheelsets) + 1}", ("lateral", "yaw"),
                            {"lateral": ws.mass, "yaw": ws.yaw_inertia},
                            height=ws.rolling_radius, location=(centre + x, 0.0))
            wheelsets.append(wheelset)
            elements += axlebox_pair(wheelset, frame, x, primary_height, p.half_spacing,
                                     (p.longitudinal_stiffness, p.lateral_stiffness,
                                      p.vertical_stiffness),
                                     (p.longitudinal_damping, p.lateral_damping,
                                      p.vertical_damping))
        elements += secondary_suspension(frame, carbody, centre, secondary_height,
                                         spec.secondary)
    elements.append(gravity_roll("carbody.gravity", carbody, body.mass * GRAVITY,
                                 body.cg_height_above_secondary))
    blocks = wheelset_force_blocks(spec, assumptions)
    order = ([w.dof("lateral") for w in wheelsets] + [w.dof("yaw") for w in wheelsets]
             + [b.dof(c) for b in (*trucks, carbody) for c in BODY_COORDINATES])
    return VehicleModel((*wheelsets, *trucks, carbody), tuple(elements),
                        tuple(WheelRailContact(w.name, blocks) for w in wheelsets), tuple(order))
