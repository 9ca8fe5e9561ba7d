"""25-DOF freight car on three-piece trucks (Garg & Dukkipati Sec. 7.3, eqs. 7.4-7.17).

Frozen reference (issue 25): the hand-derived model as it stood before the assembled model
(``solver.assembly``) replaced it; ``tests/assembly`` checks that the assembly reproduces it.

Coordinates in the book's order (7.12-7.17, as far as legible): wheelset lateral y_w1-4,
side-frame lateral y_s1-4, bolster lateral y_b1-2, carbody lateral y_c, side-frame
longitudinal x_s1-4, wheelset yaw ψ_w1-4, bolster yaw ψ_b1-2, bolster roll φ_b1-2, carbody
yaw ψ_c and roll φ_c. Side frames 1, 2 are the left (+y) and right side of the front truck,
3, 4 of the rear one; wheelsets 1, 2 lead and trail in the front truck. Conventions as the
MIT models: y to the left, ψ counter-clockwise from above, the front truck at x = +L, the
leading wheelset of a truck at x = +b; a point at lateral offset +d of a body yawing ψ moves
longitudinally by -dψ.

Reading of the side frames (docs/validation.md, "Ch. 7 families"): a side frame has no yaw
coordinate; resting on the two adapters of its truck, it yaws with the chord of the truck's
wheelsets, χ = (y_w1 - y_w2)/(2b), and its longitudinal coordinate x_s carries the yaw of
the wheelsets and of the bolster through the adapters and spring nests. The warp
(parallelogramming) restraint is the bolster yaw relative to the side frames, ψ_b - χ: with
it the truck is rigid (the wheelsets' yaw equals their chord), without it the wheelsets
yaw together but their chord is free (the low warp stiffness of Sec. 7.3).

Elements, each a spring (and damper) on a deflection row (SystemBuilder), per truck:
    adapter (per axlebox σ = ±1, per wheelset at x_i): lateral y_wi - y_sσ - x_i·χ,
        longitudinal -σ·d·ψ_wi - x_sσ, yaw ψ_wi - χ;
    spring nest (per side): lateral y_b - y_sσ, longitudinal -σ·d·ψ_b - x_sσ,
        vertical σ·d·φ_b (the side frames do not roll);
    warp ψ_b - χ; centre-plate yaw ψ_b - ψ_c; centre-plate lateral
        y_b - (y_c ± L·ψ_c + h_c·φ_c); side bearers σ·d_sb·(φ_b - φ_c);
and the carbody's weight above the centre plate, -W_c·h_c on φ_c (as E-16 of the MIT
report). Wheel/rail forces per wheelset: ``solver.stability.wheelrail`` (the creep and
gravitational terms of 7.4, 7.5 in the MIT App. C form).
"""

from __future__ import annotations

import numpy as np

from solver.mechanics.assembly import SystemBuilder
from solver.mechanics.system import LinearSystem
from solver.spec.three_piece import ThreePieceFreightCarSpec
from solver.spec.vehicle import GRAVITY
from solver.stability.wheelrail import DEFAULT_ASSUMPTIONS, Assumptions, wheelset_force_blocks

SIDES = (1, -1)
"""σ of the left and right side frame."""
Row = np.ndarray


def coordinates() -> list[str]:
    """The 25 coordinate names in the book's order."""
    return (
        [f"wheelset{i}.lateral" for i in range(1, 5)]
        + [f"side_frame{j}.lateral" for j in range(1, 5)]
        + ["bolster1.lateral", "bolster2.lateral", "carbody.lateral"]
        + [f"side_frame{j}.longitudinal" for j in range(1, 5)]
        + [f"wheelset{i}.yaw" for i in range(1, 5)]
        + ["bolster1.yaw", "bolster2.yaw", "bolster1.roll", "bolster2.roll",
           "carbody.yaw", "carbody.roll"]
    )


def model(spec: ThreePieceFreightCarSpec,
          assumptions: Assumptions = DEFAULT_ASSUMPTIONS) -> LinearSystem:
    """M, C(V), K of the freight car over :func:`coordinates`."""
    builder = SystemBuilder(coordinates())
    blocks = wheelset_force_blocks(spec, assumptions)
    for truck, sign in ((1, 1), (2, -1)):
        _add_truck(builder, spec, truck, sign)
        for k in (1, 2):
            i = 2 * (truck - 1) + k
            builder.add_wheelset(f"wheelset{i}.lateral", f"wheelset{i}.yaw", blocks)
    _add_carbody(builder, spec)
    return builder.build()


def _add_truck(builder: SystemBuilder, spec: ThreePieceFreightCarSpec, truck: int,
               sign: int) -> None:
    u = builder.unit
    b, d = spec.truck.half_wheelbase, spec.side_frame.half_spacing
    p, s = spec.primary, spec.secondary
    lead, trail = 2 * truck - 1, 2 * truck
    chord = (u(f"wheelset{lead}.lateral") - u(f"wheelset{trail}.lateral")) / (2 * b)
    yb, psib, phib = (u(f"bolster{truck}.{c}") for c in ("lateral", "yaw", "roll"))
    for wheelset in (lead, trail):
        builder.add_inertia(f"wheelset{wheelset}.lateral", spec.wheelset.mass)
        builder.add_inertia(f"wheelset{wheelset}.yaw", spec.wheelset.yaw_inertia)
    for offset, side in enumerate(SIDES):
        frame = f"side_frame{2 * (truck - 1) + offset + 1}"
        ys, xs = u(f"{frame}.lateral"), u(f"{frame}.longitudinal")
        builder.add_inertia(f"{frame}.lateral", spec.side_frame.mass)
        builder.add_inertia(f"{frame}.longitudinal", spec.side_frame.mass)
        builder.add_inertia_on(chord, spec.side_frame.yaw_inertia)
        for wheelset, x in ((lead, b), (trail, -b)):
            yw, psiw = u(f"wheelset{wheelset}.lateral"), u(f"wheelset{wheelset}.yaw")
            builder.add_spring(yw - ys - x * chord, p.lateral_stiffness, p.lateral_damping)
            builder.add_spring(-side * d * psiw - xs, p.longitudinal_stiffness,
                               p.longitudinal_damping)
            builder.add_spring(psiw - chord, p.yaw_stiffness, p.yaw_damping)
        builder.add_spring(yb - ys, s.lateral_stiffness, s.nest_lateral_damping)
        builder.add_spring(-side * d * psib - xs, s.longitudinal_stiffness,
                           s.longitudinal_damping)
        builder.add_spring(side * d * phib, s.vertical_stiffness, s.nest_vertical_damping)
    builder.add_inertia(f"bolster{truck}.lateral", spec.bolster.mass)
    builder.add_inertia(f"bolster{truck}.yaw", spec.bolster.yaw_inertia)
    builder.add_inertia(f"bolster{truck}.roll", spec.bolster.roll_inertia)
    builder.add_spring(psib - chord, s.warp_stiffness, s.warp_damping)
    _add_center_plate(builder, spec, yb, psib, phib, sign)


def _add_center_plate(builder: SystemBuilder, spec: ThreePieceFreightCarSpec, yb: Row,
                      psib: Row, phib: Row, sign: int) -> None:
    """Centre plate (lateral pin, yaw with friction) and side bearers of one truck."""
    u, s, body = builder.unit, spec.secondary, spec.carbody
    yc, psic, phic = u("carbody.lateral"), u("carbody.yaw"), u("carbody.roll")
    carbody_at_plate = yc + sign * body.truck_center_half_distance * psic \
        + body.cg_height_above_secondary * phic
    builder.add_spring(yb - carbody_at_plate, s.center_plate_lateral_stiffness)
    builder.add_spring(psib - psic, s.yaw_stiffness, s.center_plate_yaw_damping)
    for side in SIDES:
        builder.add_spring(side * s.side_bearer_half_spacing * (phib - phic),
                           s.side_bearer_vertical_stiffness, s.side_bearer_vertical_damping)


def _add_carbody(builder: SystemBuilder, spec: ThreePieceFreightCarSpec) -> None:
    body = spec.carbody
    builder.add_inertia("carbody.lateral", body.mass)
    builder.add_inertia("carbody.yaw", body.yaw_inertia)
    builder.add_inertia("carbody.roll", body.roll_inertia)
    builder.add_spring(builder.unit("carbody.roll"),
                       -body.mass * GRAVITY * body.cg_height_above_secondary)
