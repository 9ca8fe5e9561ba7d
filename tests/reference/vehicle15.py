"""15-DOF vehicle: two generic trucks and the carbody (MIT report App. E, with App. D terms).

Frozen reference (issue 25): the hand-derived model as it stood before the assembled model
(``solver.assembly``) replaced it; ``tests/assembly`` checks that the assembly reproduces it.

Degrees of freedom (Table E.1): lateral and yaw of the four wheelsets and the two truck
frames, and carbody lateral, yaw and roll. Each truck rolls with the mean roll of its two
wheelsets, φT = σ(y1 + y2)/(2a) (App. C.1 assumption), which couples the primary and
secondary lateral springs through their heights h_tp, h_ts (E-2, E-6). The carbody roll
carries the secondary vertical springs and the destabilising gravity moment -W_c·h_cs·φc
of its weight acting above the secondary suspension (E-16).
"""

from __future__ import annotations

from solver.mechanics.assembly import SystemBuilder
from solver.mechanics.system import LinearSystem
from solver.mechanics.truck import TruckCoordinates, add_truck, truck_dofs
from solver.spec import VehicleSpec
from solver.spec.vehicle import GRAVITY
from solver.stability.wheelrail import (
    DEFAULT_ASSUMPTIONS,
    Assumptions,
    linear_geometry,
    wheelset_force_blocks,
)

CARBODY_DOFS = ["carbody.lateral", "carbody.yaw", "carbody.roll"]


def model(spec: VehicleSpec, assumptions: Assumptions = DEFAULT_ASSUMPTIONS) -> LinearSystem:
    """Linear system of the whole vehicle, eqs. (E-1)..(E-16); truck1 is the front truck."""
    builder = SystemBuilder(truck_dofs("truck1.") + truck_dofs("truck2.") + CARBODY_DOFS)
    u = builder.unit
    blocks = wheelset_force_blocks(spec, assumptions)
    roll_per_lateral = (linear_geometry(spec).roll_coefficient
                        / (2 * spec.wheelset.contact_half_distance))
    ls = spec.carbody.truck_center_half_distance
    yc, psic, phic = (u(name) for name in CARBODY_DOFS)
    for prefix, sign in (("truck1.", 1), ("truck2.", -1)):
        names = truck_dofs(prefix)
        y1, psi1, y2, psi2, yt, psit = (u(name) for name in names)
        coords = TruckCoordinates(
            sign=sign, y1=y1, psi1=psi1, y2=y2, psi2=psi2, yt=yt, psit=psit,
            truck_roll=roll_per_lateral * (y1 + y2),
            carbody_lateral=yc + sign * ls * psic, carbody_yaw=psic, carbody_roll=phic,
        )
        add_truck(builder, prefix, coords, spec, blocks)
    body = spec.carbody
    builder.add_inertia("carbody.lateral", body.mass + body.payload_mass)
    builder.add_inertia("carbody.yaw", body.yaw_inertia)
    builder.add_inertia("carbody.roll", body.roll_inertia)
    weight = (body.mass + body.payload_mass) * GRAVITY
    builder.add_spring(phic, -weight * body.cg_height_above_secondary)
    return builder.build()
