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
Clearances (``solver.assembly.elements``, docs/validation.md "Coulomb and clearance
elements"), absent unless the spec gives them: with ``primary.middle_axle_lateral_play`` the
middle wheelset of a three-axle truck has lateral play ±g in its axleboxes (per axlebox no
lateral spring within it, ``middle_axle_play_stiffness``, default k_py, past it); with
``secondary.lateral_bump_stop_gap`` a lateral bump stop per truck between the frame centre
and the carbody at the secondary height. The linear models see both open: the middle
wheelset free laterally of its frame (its dampers kept), no bump stop.
Heights: the spec gives relative heights only, so the stack starts at the wheelset centre
r0 with the primary springs at axle height (immaterial: the wheelsets do not roll).
"""

from __future__ import annotations

from solver.assembly.bodies import Body, Coordinate, Point
from solver.assembly.elements import (
    Clearance,
    SpringDamper,
    WheelRailContact,
    Y,
    gravity_roll,
    spring_damper,
)
from solver.assembly.model import VehicleModel
from solver.assembly.suspension import SIDES, axlebox_pair, secondary_suspension, side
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
            play = p.middle_axle_lateral_play if x == 0.0 else None
            elements += axlebox_pair(wheelset, frame, x, primary_height, p.half_spacing,
                                     (p.longitudinal_stiffness,
                                      p.lateral_stiffness if play is None else 0.0,
                                      p.vertical_stiffness),
                                     (p.longitudinal_damping, p.lateral_damping,
                                      p.vertical_damping))
            if play is not None:
                stiffness = (p.lateral_stiffness if p.middle_axle_play_stiffness is None
                             else p.middle_axle_play_stiffness)
                elements += [_clearance(
                    f"{wheelset.name}.axlebox{side(sign)}.play",
                    wheelset.point(0.0, sign * p.half_spacing, primary_height),
                    frame.point(x, sign * p.half_spacing, primary_height), play, stiffness)
                    for sign in SIDES]
        elements += secondary_suspension(frame, carbody, centre, secondary_height,
                                         spec.secondary)
        s = spec.secondary
        if s.lateral_bump_stop_gap is not None and s.lateral_bump_stop_stiffness is not None:
            elements.append(_clearance(f"{frame.name}.bump_stop",
                                       frame.point(0.0, 0.0, secondary_height),
                                       carbody.point(centre, 0.0, secondary_height),
                                       s.lateral_bump_stop_gap, s.lateral_bump_stop_stiffness))
    elements.append(gravity_roll("carbody.gravity", carbody, body.mass * GRAVITY,
                                 body.cg_height_above_secondary))
    blocks = wheelset_force_blocks(spec, assumptions)
    order = ([w.dof("lateral") for w in wheelsets] + [w.dof("yaw") for w in wheelsets]
             + [b.dof(c) for b in (*trucks, carbody) for c in BODY_COORDINATES])
    return VehicleModel((*wheelsets, *trucks, carbody), tuple(elements),
                        tuple(WheelRailContact(w.name, blocks) for w in wheelsets), tuple(order))


def _clearance(name: str, a: Point, b: Point, gap: float, stiffness: float) -> Clearance:
    """A lateral clearance ±``gap`` between points a and b, ``stiffness`` past it."""
    path = spring_damper(name, a, b, Y, 0.0)
    return Clearance(name, path.deflection, 0.0, gap=gap, stop_stiffness=stiffness)
