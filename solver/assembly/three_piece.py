"""The freight car on three-piece trucks assembled from bodies and elements (Garg &
Dukkipati Sec. 7.3; the hand-derived ``freight25``).

Bodies per truck: two wheelsets (lateral, yaw), two side frames at ±d (lateral,
longitudinal; each yaws with the chord of the truck's wheelsets, χ = (y_lead - y_trail)/(2b),
a constraint: the reading recorded in docs/validation.md, "Ch. 7 families") and the bolster
(lateral, yaw, roll); and the carbody (lateral, yaw, roll). Elements per truck:
- adapter per axlebox: a bushing (k_px, k_py) between the wheelset at ±d and the side frame
  above the axle, and the adapter yaw k_pψ between wheelset and side frame;
- spring nest per side: a bushing (k_sx, k_sy, k_sz) between the bolster end and the side
  frame centre (snubber friction as equivalent viscous damping, ``solver.mechanics.friction``);
- warp k_w: bolster yaw relative to the side frames;
- centre plate: lateral pin to the carbody h_c below its c.g., yaw (centre-plate friction as
  equivalent damping); side bearers at ±d_sb between bolster and carbody, vertical;
and the carbody's weight above the centre plate as -W_c·h_c on its roll (MIT E-16).
Friction (docs/validation.md, "Coulomb and clearance elements"), as Coulomb elements of
``solver.assembly.elements`` that the linear models take as the spec's equivalent viscous
dampers c_eq (the elements carry them; the wedges' vertical c_eq stays in the nests'
vertical dampers), the curving equilibrium at their stick/slip state and the nonlinear
kernel, with ``NonlinearContact.friction_velocity``, as regularised Coulomb friction: the
snubber wedges' friction F per nest in the nest's lateral path (bolster end against side
frame, in parallel with k_sy), the centre-plate friction torque between bolster and
carbody (in parallel with k_sψ), both rigid while they stick (:data:`RIGID_STICK`); with
``secondary.warp_breakaway_moment`` the warp k_w in series with the wedges' slip at M_w.
Heights: the spec gives only h_c, so the trucks' elements are at one height and the carbody
c.g. h_c above it. Wheel/rail: the App. C blocks of ``solver.stability.wheelrail``.
"""

from __future__ import annotations

from solver.assembly.bodies import Body
from solver.assembly.elements import (
    Coulomb,
    SpringDamper,
    WheelRailContact,
    X,
    Y,
    Z,
    bushing,
    gravity_roll,
    rotational_spring_damper,
    spring_damper,
)
from solver.assembly.model import VehicleModel
from solver.assembly.suspension import SIDES, side
from solver.spec.three_piece import ThreePieceFreightCarSpec
from solver.spec.vehicle import GRAVITY
from solver.stability.wheelrail import DEFAULT_ASSUMPTIONS, Assumptions, wheelset_force_blocks

RIGID_STICK = 1e-5
"""Deflection (m, or rad) of a rigid friction surface's contact at its friction limit: the
stick stiffness F/RIGID_STICK of the wedges and the centre plate, a penalty stiff against
every other element (their stuck deflections are ≥ 1e-4; a test checks that a tenth of it
moves no result)."""

BOOK_ORDER = (
    *(f"wheelset{i}.lateral" for i in range(1, 5)),
    *(f"side_frame{j}.lateral" for j in range(1, 5)),
    "bolster1.lateral", "bolster2.lateral", "carbody.lateral",
    *(f"side_frame{j}.longitudinal" for j in range(1, 5)),
    *(f"wheelset{i}.yaw" for i in range(1, 5)),
    "bolster1.yaw", "bolster2.yaw", "bolster1.roll", "bolster2.roll", "carbody.yaw",
    "carbody.roll",
)
"""The 25 coordinates in the book's order (7.12-7.17, as far as legible)."""


def freight_car(spec: ThreePieceFreightCarSpec,
                assumptions: Assumptions = DEFAULT_ASSUMPTIONS) -> VehicleModel:
    """The 25-DOF freight car as an assembly, coordinates in :data:`BOOK_ORDER`."""
    body = spec.carbody
    carbody = Body("carbody", ("lateral", "yaw", "roll"),
                   {"lateral": body.mass, "yaw": body.yaw_inertia, "roll": body.roll_inertia},
                   height=body.cg_height_above_secondary)
    bodies: list[Body] = []
    wheelsets: list[Body] = []
    elements: list[SpringDamper] = []
    for truck, sign in ((1, 1), (2, -1)):
        truck_wheelsets, truck_bodies, truck_elements = _truck(spec, truck, sign, carbody)
        bodies += truck_wheelsets + truck_bodies
        wheelsets += truck_wheelsets
        elements += truck_elements
    elements.append(gravity_roll("carbody.gravity", carbody, body.mass * GRAVITY,
                                 body.cg_height_above_secondary))
    blocks = wheelset_force_blocks(spec, assumptions)
    return VehicleModel((*bodies, carbody), tuple(elements),
                        tuple(WheelRailContact(w.name, blocks) for w in wheelsets), BOOK_ORDER)


def _truck(spec: ThreePieceFreightCarSpec, truck: int, sign: int, carbody: Body
           ) -> tuple[list[Body], list[Body], list[SpringDamper]]:
    """Wheelsets, then side frames and bolster, and the elements of one truck."""
    b, d = spec.truck.half_wheelbase, spec.side_frame.half_spacing
    p, s = spec.primary, spec.secondary
    centre = sign * spec.carbody.truck_center_half_distance
    wheelsets = [Body(f"wheelset{i}", ("lateral", "yaw"),
                      {"lateral": spec.wheelset.mass, "yaw": spec.wheelset.yaw_inertia},
                      location=(centre + x, 0.0))
                 for i, x in ((2 * truck - 1, b), (2 * truck, -b))]
    chord = {wheelsets[0].dof("lateral"): 1 / (2 * b), wheelsets[1].dof("lateral"): -1 / (2 * b)}
    frames = [Body(f"side_frame{2 * (truck - 1) + k + 1}", ("lateral", "longitudinal"),
                   {"lateral": spec.side_frame.mass, "longitudinal": spec.side_frame.mass,
                    "yaw": spec.side_frame.yaw_inertia},
                   location=(centre, sigma * d), constraints={"yaw": chord})
              for k, sigma in enumerate(SIDES)]
    bolster = Body(f"bolster{truck}", ("lateral", "yaw", "roll"),
                   {"lateral": spec.bolster.mass, "yaw": spec.bolster.yaw_inertia,
                    "roll": spec.bolster.roll_inertia}, location=(centre, 0.0))
    elements: list[SpringDamper] = []
    for frame, sigma in zip(frames, SIDES):
        for wheelset, x in zip(wheelsets, (b, -b)):
            elements += bushing(f"{wheelset.name}.adapter{side(sigma)}",
                                wheelset.point(0.0, sigma * d), frame.point(x),
                                (p.longitudinal_stiffness, p.lateral_stiffness, 0.0),
                                (p.longitudinal_damping, p.lateral_damping, 0.0))
            elements.append(rotational_spring_damper(
                f"{wheelset.name}.adapter{side(sigma)}.yaw", wheelset, frame, Z,
                p.yaw_stiffness, p.yaw_damping))
        wedges = s.snubber
        elements += bushing(f"{bolster.name}.nest{side(sigma)}", bolster.point(0.0, sigma * d),
                            frame.point(),
                            (s.longitudinal_stiffness, s.lateral_stiffness, s.vertical_stiffness),
                            (s.longitudinal_damping,
                             s.nest_lateral_damping if wedges is None else s.lateral_damping,
                             s.nest_vertical_damping))
        if wedges is not None:
            elements.append(_friction(
                f"{bolster.name}.wedges{side(sigma)}",
                spring_damper("", bolster.point(0.0, sigma * d), frame.point(), Y, 0.0),
                wedges.friction_force, wedges.equivalent_damping))
    warp = rotational_spring_damper(f"{bolster.name}.warp", bolster, frames[0], Z,
                                    s.warp_stiffness, s.warp_damping)
    if s.warp_breakaway_moment is not None:
        warp = Coulomb(warp.name, warp.deflection, warp.stiffness, warp.damping,
                       limit=s.warp_breakaway_moment)
    elements.append(warp)
    return wheelsets, [*frames, bolster], elements + _center_plate(spec, bolster, carbody)


def _friction(name: str, path: SpringDamper, limit: float, damping: float) -> Coulomb:
    """A rigid friction surface of limit ``limit`` on ``path``'s deflection, in parallel
    with the suspension there, with its equivalent viscous damping c_eq."""
    return Coulomb(name, path.deflection, limit / RIGID_STICK, damping, limit=limit,
                   stuck_in_linear_model=False)


def _center_plate(spec: ThreePieceFreightCarSpec, bolster: Body, carbody: Body
                  ) -> list[SpringDamper]:
    """Centre-plate lateral pin and yaw, side bearers of one truck (under the carbody at
    the bolster's x); with ``secondary.side_bearer_friction`` each bearer also a friction
    surface on the longitudinal slip between bolster and carbody at the bearer (∓dψ of a
    relative yaw ψ)."""
    s, x = spec.secondary, bolster.location[0]
    plate = s.center_plate_friction
    elements = [
        spring_damper(f"{bolster.name}.center_plate", bolster.point(), carbody.point(x, 0, 0),
                      Y, s.center_plate_lateral_stiffness),
        rotational_spring_damper(f"{bolster.name}.center_plate_yaw", bolster, carbody, Z,
                                 s.yaw_stiffness, s.yaw_damping),
    ]
    if plate is not None:
        elements.append(_friction(f"{bolster.name}.center_plate_friction", elements[1],
                                  plate.friction_torque, plate.equivalent_damping))
    bearing = s.side_bearer_friction
    for sigma in SIDES:
        name = f"{bolster.name}.side_bearer{side(sigma)}"
        at_bolster = bolster.point(0.0, sigma * s.side_bearer_half_spacing)
        at_carbody = carbody.point(x, sigma * s.side_bearer_half_spacing, 0.0)
        elements.append(spring_damper(name, at_bolster, at_carbody, Z,
                                      s.side_bearer_vertical_stiffness,
                                      s.side_bearer_vertical_damping))
        if bearing is not None:
            slip = spring_damper(f"{name}.slip", at_bolster, at_carbody, X, 0.0)
            elements.append(_friction(f"{name}_friction", slip, bearing.friction_force,
                                      bearing.equivalent_damping))
    return elements
