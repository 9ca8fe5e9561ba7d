"""17- and 21-DOF locomotive (Garg & Dukkipati Sec. 7.4, Tables 7.2, 7.3, eqs. 7.37-7.65).

Frozen reference (issue 25): the hand-derived model as it stood before the assembled model
(``solver.assembly``) replaced it; ``tests/assembly`` checks that the assembly reproduces it.

Coordinates: lateral and yaw of every wheelset (y_i, ψ_i), lateral, roll and yaw of both
trucks (y_tj, φ_tj, ψ_tj) and of the carbody (y_c, φ_c, ψ_c); 4·2 + 9 = 17 for two-axle
trucks (``loco17``), 6·2 + 9 = 21 for three-axle trucks (``loco21``, middle axle at the truck
centre). No bounce or pitch; the wheelsets follow the rails vertically (they do not roll),
so the primary vertical springs see the truck roll alone (7.46: K_φw·φ_t). M q'' + C q' +
K q = S Q (7.37) with the wheel/rail forces Q of the MIT App. C (7.38-7.40): here they are
the per-wheelset blocks of ``solver.stability.wheelrail``, added to C and K.

Elements (conventions of the MIT models: front truck at x = +L, axles at x_i = +b, (0,) -b,
h_tp the truck c.g. above the primary lateral springs, h_ts the secondary above the truck
c.g., h_c the carbody c.g. above the secondary), per truck:
    primary per axlebox: lateral y_i - (y_t + x_i·ψ_t + h_tp·φ_t), longitudinal
        d_p·(ψ_i - ψ_t), vertical d_p·φ_t;
    secondary per side: lateral (y_t - h_ts·φ_t) - (y_c ± L·ψ_c + h_c·φ_c), vertical
        d_s·(φ_c - φ_t); per truck: yaw ψ_t - ψ_c;
and the carbody's weight above the secondary, -W_c·h_c on φ_c (MIT E-16; not legible in
7.49). Traction motors are lumped into the wheelset and truck inertias (``solver.spec.
locomotive``).
"""

from __future__ import annotations

from solver.mechanics.assembly import SystemBuilder
from solver.mechanics.system import LinearSystem
from solver.spec.locomotive import LocomotiveSpec
from solver.spec.vehicle import GRAVITY
from solver.stability.wheelrail import DEFAULT_ASSUMPTIONS, Assumptions, wheelset_force_blocks

BODY_COORDINATES = ("lateral", "roll", "yaw")


def axle_positions(spec: LocomotiveSpec) -> tuple[float, ...]:
    """x of each axle relative to its truck centre, leading first, m."""
    b = spec.truck.half_wheelbase
    return (b, -b) if spec.axles_per_truck == 2 else (b, 0.0, -b)


def coordinates(spec: LocomotiveSpec) -> list[str]:
    """Wheelset lateral, wheelset yaw, then trucks and carbody (lateral, roll, yaw)."""
    n = spec.axle_count
    return (
        [f"wheelset{i}.lateral" for i in range(1, n + 1)]
        + [f"wheelset{i}.yaw" for i in range(1, n + 1)]
        + [f"{body}.{c}" for body in ("truck1", "truck2", "carbody") for c in BODY_COORDINATES]
    )


def model(spec: LocomotiveSpec, assumptions: Assumptions = DEFAULT_ASSUMPTIONS) -> LinearSystem:
    """M, C(V), K of the locomotive over :func:`coordinates` (17 or 21 DOF)."""
    builder = SystemBuilder(coordinates(spec))
    blocks = wheelset_force_blocks(spec, assumptions)
    for truck, sign in ((1, 1), (2, -1)):
        for k, x in enumerate(axle_positions(spec)):
            i = (truck - 1) * spec.axles_per_truck + k + 1
            builder.add_wheelset(f"wheelset{i}.lateral", f"wheelset{i}.yaw", blocks)
            _add_wheelset(builder, spec, i, truck, x)
        _add_truck(builder, spec, truck, sign)
    body = spec.carbody
    for name, inertia in zip(BODY_COORDINATES, (body.mass, body.roll_inertia, body.yaw_inertia)):
        builder.add_inertia(f"carbody.{name}", inertia)
    builder.add_spring(builder.unit("carbody.roll"),
                       -body.mass * GRAVITY * body.cg_height_above_secondary)
    return builder.build()


def _add_wheelset(builder: SystemBuilder, spec: LocomotiveSpec, i: int, truck: int,
                  x: float) -> None:
    """Wheelset inertia and its two axleboxes' primary springs."""
    u, p, t = builder.unit, spec.primary, f"truck{truck}"
    yt, phit, psit = (u(f"{t}.{c}") for c in BODY_COORDINATES)
    y, psi = u(f"wheelset{i}.lateral"), u(f"wheelset{i}.yaw")
    builder.add_inertia(f"wheelset{i}.lateral", spec.wheelset.mass)
    builder.add_inertia(f"wheelset{i}.yaw", spec.wheelset.yaw_inertia)
    lateral = y - (yt + x * psit + spec.truck.primary_height * phit)
    builder.add_spring(lateral, 2 * p.lateral_stiffness, 2 * p.lateral_damping)
    builder.add_spring(p.half_spacing * (psi - psit), 2 * p.longitudinal_stiffness,
                       2 * p.longitudinal_damping)
    builder.add_spring(p.half_spacing * phit, 2 * p.vertical_stiffness, 2 * p.vertical_damping)


def _add_truck(builder: SystemBuilder, spec: LocomotiveSpec, truck: int, sign: int) -> None:
    """Truck inertia and its secondary suspension to the carbody."""
    u, s, t = builder.unit, spec.secondary, f"truck{truck}"
    yt, phit, psit = (u(f"{t}.{c}") for c in BODY_COORDINATES)
    yc, phic, psic = (u(f"carbody.{c}") for c in BODY_COORDINATES)
    tr, body = spec.truck, spec.carbody
    for name, inertia in zip(BODY_COORDINATES, (tr.mass, tr.roll_inertia, tr.yaw_inertia)):
        builder.add_inertia(f"{t}.{name}", inertia)
    lateral = (yt - tr.secondary_height * phit) - (
        yc + sign * body.truck_center_half_distance * psic + body.cg_height_above_secondary * phic)
    builder.add_spring(lateral, 2 * s.lateral_stiffness, 2 * s.lateral_damping)
    builder.add_spring(s.half_spacing * (phic - phit), 2 * s.vertical_stiffness,
                       2 * s.vertical_damping)
    builder.add_spring(psit - psic, s.yaw_stiffness, s.yaw_damping)
