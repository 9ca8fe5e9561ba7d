"""6-DOF truck on an inertial carbody (MIT report App. C with the linkage terms of App. D).

Frozen reference (issue 25): the hand-derived model as it stood before the assembled model
(``solver.assembly``) replaced it; ``tests/assembly`` checks that the assembly reproduces it.

Degrees of freedom (App. C.1): lateral and yaw of the leading wheelset, the trailing
wheelset and the truck frame. The carbody is a constant-speed reference, so carbody
displacements in the secondary suspension and the steering laws are zero, and the truck
roll terms of App. E are absent (eqs. C-14..C-17 have none).
"""

from __future__ import annotations

from typing import Literal

from solver.mechanics.assembly import SystemBuilder
from solver.mechanics.system import LinearSystem
from solver.mechanics.truck import TruckCoordinates, add_truck, truck_dofs
from solver.spec import VehicleSpec
from solver.stability.wheelrail import (
    DEFAULT_ASSUMPTIONS,
    Assumptions,
    wheelset_force_blocks,
)

TruckPosition = Literal["front", "rear"]


def model(spec: VehicleSpec, truck: TruckPosition = "front",
          assumptions: Assumptions = DEFAULT_ASSUMPTIONS) -> LinearSystem:
    """Linear system of the front (s = +1) or rear (s = -1) truck, eqs. (C-14)..(C-27), (D-1)."""
    builder = SystemBuilder(truck_dofs(""))
    u, zero = builder.unit, builder.zero()
    names = builder.dofs
    coords = TruckCoordinates(
        sign=1 if truck == "front" else -1,
        y1=u(names[0]), psi1=u(names[1]), y2=u(names[2]), psi2=u(names[3]),
        yt=u(names[4]), psit=u(names[5]),
        truck_roll=zero, carbody_lateral=zero, carbody_yaw=zero, carbody_roll=zero,
    )
    add_truck(builder, "", coords, spec, wheelset_force_blocks(spec, assumptions))
    return builder.build()
