"""One vehicle model assembled from bodies and elements (issue 25).

- ``bodies``: rigid bodies, their coordinates (own or constrained), inertias and
  attachment points with small-rotation kinematics;
- ``elements``: spring/damper pairs on deflections (point-to-point along x, y, z;
  rotational; the MIT steering linkages with their geometric offsets; the carbody's
  gravity roll term), Coulomb elements (a stick stiffness in series with a slider) and
  clearances (a gap, a stop past it), and the per-wheelset linear wheel/rail contact;
- ``model``: ``VehicleModel``, the generalised forces Q(q, q', V) and their exact
  Jacobian as a ``LinearSystem`` for the linear analyses;
- ``suspension``: the axlebox pair and secondary suspension several families share;
- ``mit``, ``locomotive``, ``three_piece``: one assembly function per family
  configuration (truck6, vehicle15; loco17/loco21; freight25);
- ``linear``: those configurations under the linear-model names, with the builder
  signature of ``solver.stability.families``.
"""

from solver.assembly.bodies import Body, Point, ground
from solver.assembly.elements import (
    Breakaway,
    Clearance,
    Coulomb,
    Deflection,
    SpringDamper,
    WheelRailContact,
    bushing,
    displacement,
    gravity_roll,
    rotation,
    rotational_spring_damper,
    spring_damper,
)
from solver.assembly.model import VehicleModel

__all__ = [
    "Body",
    "Breakaway",
    "Clearance",
    "Coulomb",
    "Deflection",
    "Point",
    "SpringDamper",
    "VehicleModel",
    "WheelRailContact",
    "bushing",
    "displacement",
    "gravity_roll",
    "ground",
    "rotation",
    "rotational_spring_damper",
    "spring_damper",
]
