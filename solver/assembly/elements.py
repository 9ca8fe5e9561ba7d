"""Force elements of an assembled vehicle: spring/damper pairs on deflections, and wheel/rail.

Every suspension and linkage element is a spring k and a parallel damper c on a deflection
δ, a linear combination of measurements of the bodies' poses: the displacement of an
attachment point along x, y or z (``displacement``) or a body's rotation about one of
them (``rotation``). With small-rotation kinematics (``solver.assembly.bodies``) a
measurement is m = g·p with g = (n, r × n) for a point at r measured along the unit vector
n, and g = (0, e) for a rotation about e; its force f acts on the body as the wrench f·g
(force f·n at r and moment r × f·n), so the generalised force is Q = Pᵀ g f.

The MIT steering linkages (App. D, Fig. 2.10) are springs in series with geometric
offsets: the spring acts on δ - Δ with Δ the offset of the steering laws (2-12), (2-13)
(D-5, D-14), while the damper acts on δ alone (D-2). Potential ½k(δ - Δ)² and dissipation
½c δ'² give the element's force -k(δ - Δ) along δ - Δ and -c δ' along δ; its linear
matrices are K += k·eeᵀ and C += c·dd ᵀ with e, d the rows of δ - Δ and δ over q.

Two nonlinear characteristics are spring/damper pairs too, so that the linear analyses take
them at their linearisation about centred running (δ = 0) with nothing else to know:
- :class:`Coulomb`, a stick stiffness k in series with a Coulomb slider of limit F (an
  elastic-perfectly-plastic element; MIT Fig. H.7's secondary yaw breakaway, a centre plate,
  friction wedges), with a parallel damper c. Entered quasi-statically from δ = 0 (a curve
  entered from tangent track) its force is k·δ clipped to ±F: stuck while |k·δ| ≤ F,
  sliding at ±F beyond. Linearised at centred running a breakaway (a spring of the linear
  models given a limit: MIT's secondary yaw, the wagon's centre plate) is stuck, k and c;
  a friction surface in parallel with the suspension (``stuck_in_linear_model`` False: a
  three-piece truck's wedges, a centre plate without a yaw spring, whose stick stiffness is
  the rigid contact's) is sliding: no stiffness and its equivalent viscous damper, c_eq =
  4F/(πAω) at the spec's amplitude and frequency (harmonic balance,
  ``solver.mechanics.friction``). Either way the linear models have the springs and
  dampers they had before the element had a limit, and their critical speeds do not move.
- :class:`Clearance`, an inner stiffness k_0 with a gap ±g past which a stop of stiffness
  k_s engages (a bump stop, an axle's lateral play): force k_0·δ + k_s·(δ - clip(δ, -g, g)).
  Linearised at centred running the gap is open (g > 0): k_0 alone (with g = 0 the stop
  is engaged from the start: k_0 + k_s).
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field

import numpy as np
from numpy.typing import NDArray

from solver.assembly.bodies import Body, Point
from solver.mechanics.assembly import WheelsetForceBlocks

Axis = int
"""0, 1, 2: x (longitudinal), y (lateral), z (vertical)."""
X, Y, Z = 0, 1, 2


@dataclass(frozen=True)
class Measurement:
    """One pose measurement of one body: g with m = g·p (see the module docstring)."""

    body: str
    gradient: NDArray[np.float64]


@dataclass(frozen=True)
class Deflection:
    """A linear combination Σ cᵢ mᵢ of pose measurements (units of the measurements)."""

    terms: tuple[tuple[float, Measurement], ...] = ()

    def __add__(self, other: Deflection) -> Deflection:
        return Deflection(self.terms + other.terms)

    def __sub__(self, other: Deflection) -> Deflection:
        return self + (-1.0) * other

    def __neg__(self) -> Deflection:
        return (-1.0) * self

    def __rmul__(self, factor: float) -> Deflection:
        if factor == 0:
            return NONE
        return Deflection(tuple((factor * c, m) for c, m in self.terms))

    def __truediv__(self, divisor: float) -> Deflection:
        return (1.0 / divisor) * self


NONE = Deflection()
"""The empty combination (no steering offset)."""


def displacement(point: Point, axis: Axis) -> Deflection:
    """Displacement of ``point`` along x, y or z: g = (n, r × n)."""
    rx, ry, rz = point.offset
    moment = ((0.0, rz, -ry), (-rz, 0.0, rx), (ry, -rx, 0.0))[axis]
    gradient = np.zeros(6)
    gradient[axis] = 1.0
    gradient[3:] = moment
    return Deflection(((1.0, Measurement(point.body, gradient)),))


def rotation(body: Body, axis: Axis) -> Deflection:
    """Rotation of ``body`` about x (roll), y (pitch) or z (yaw): g = (0, e)."""
    gradient = np.zeros(6)
    gradient[3 + axis] = 1.0
    return Deflection(((1.0, Measurement(body.name, gradient)),))


@dataclass(frozen=True)
class SpringDamper:
    """Spring ``stiffness`` on ``deflection`` - ``offset`` and damper ``damping`` on
    ``deflection`` (N/m and N·s/m, or N·m/rad and N·m·s/rad for rotations)."""

    name: str
    deflection: Deflection
    stiffness: float
    damping: float = 0.0
    offset: Deflection = field(default=NONE)

    @property
    def spring_deflection(self) -> Deflection:
        return self.deflection - self.offset if self.offset.terms else self.deflection

    @property
    def linear_stiffness(self) -> float:
        """Slope of the spring force at centred running, δ - Δ = 0 (the linear models')."""
        return self.stiffness

    def spring_force(self, stretch: float) -> float:
        """Force along δ - Δ at stretch s = δ - Δ (tension positive; the element pulls the
        measured bodies back with -f): k·s."""
        return self.stiffness * stretch


@dataclass(frozen=True)
class Coulomb(SpringDamper):
    """Stick stiffness ``stiffness`` in series with a slider of limit ``limit`` (N or N·m),
    and the damper ``damping`` in parallel (the module docstring): force k·s up to ±F."""

    limit: float = math.inf
    stuck_in_linear_model: bool = True
    """True: a breakaway, linearised stuck (k); False: a parallel friction surface,
    linearised sliding (no stiffness, its damper c_eq)."""

    def __post_init__(self) -> None:
        if not self.limit >= 0:
            raise ValueError(f"Coulomb element {self.name!r}: limit must be >= 0, got "
                             f"{self.limit}")

    @property
    def linear_stiffness(self) -> float:
        """k stuck, or none for a parallel friction surface (the module docstring)."""
        return self.stiffness if self.stuck_in_linear_model else 0.0

    def spring_force(self, stretch: float) -> float:
        """k·s clipped to ±F (the quasi-static characteristic entered from s = 0)."""
        return min(max(self.stiffness * stretch, -self.limit), self.limit)

    def sliding(self, stretch: float) -> bool:
        """Whether the slider slips at stretch s: |k·s| > F."""
        return abs(self.stiffness * stretch) > self.limit


@dataclass(frozen=True)
class Clearance(SpringDamper):
    """Inner stiffness ``stiffness`` (k_0, often 0), a gap ±``gap`` (m or rad) and a stop of
    stiffness ``stop_stiffness`` (k_s) past it, the damper ``damping`` in parallel (the
    module docstring)."""

    gap: float = 0.0
    stop_stiffness: float = 0.0

    def __post_init__(self) -> None:
        if not (self.gap >= 0 and self.stop_stiffness >= 0):
            raise ValueError(f"clearance {self.name!r}: gap and stop stiffness must be >= 0")

    @property
    def linear_stiffness(self) -> float:
        """k_0 with the gap open, k_0 + k_s with none (g = 0)."""
        return self.stiffness + (self.stop_stiffness if self.gap == 0 else 0.0)

    def spring_force(self, stretch: float) -> float:
        """k_0·s + k_s·(s - clip(s, -g, g))."""
        return (self.stiffness * stretch
                + self.stop_stiffness * (stretch - min(max(stretch, -self.gap), self.gap)))

    def closed(self, stretch: float) -> bool:
        """Whether the stop is engaged at stretch s: |s| > g."""
        return abs(stretch) > self.gap


@dataclass(frozen=True)
class Breakaway:
    """A request to limit the force of the model's spring ``element`` to ±``limit``:
    ``VehicleModel.with_breakaways`` turns that element into a :class:`Coulomb` element
    (MIT Fig. H.7's secondary yaw breakaway torque, given beside a model that has the
    spring only)."""

    element: str
    limit: float


def spring_damper(name: str, a: Point, b: Point, axis: Axis, stiffness: float,
                  damping: float = 0.0) -> SpringDamper:
    """A spring/damper pair along x, y or z between point ``a`` and point ``b``:
    δ = u_a - u_b along the axis."""
    return SpringDamper(name, displacement(a, axis) - displacement(b, axis), stiffness,
                        damping)


def rotational_spring_damper(name: str, a: Body, b: Body, axis: Axis, stiffness: float,
                             damping: float = 0.0) -> SpringDamper:
    """A torsional spring/damper about x, y or z between bodies: δ = θ_a - θ_b."""
    return SpringDamper(name, rotation(a, axis) - rotation(b, axis), stiffness, damping)


def gravity_roll(name: str, body: Body, weight: float, height: float) -> SpringDamper:
    """The weight W (N) of ``body`` acting ``height`` (m) above the centre it rolls about:
    the overturning moment W·h·φ, a negative roll stiffness -W·h (MIT E-16)."""
    return SpringDamper(name, rotation(body, X), -weight * height)


@dataclass(frozen=True)
class WheelRailContact:
    """The linear wheel/rail forces of one wheelset over its (y, ψ): the blocks of
    ``solver.stability.wheelrail`` (creep ∝ 1/V, gyroscopic ∝ V, gravitational and creep
    stiffness), Q = -(K w + (C_creep/V + V·C_gyro) w') with w = (y, ψ). App. C's or, with
    ``wheel_rail.linear_terms = "full"``, with the roll rate and the load transfer: both act
    through the wheelset's kinematic roll φ = σy/a (C-5), so (y, ψ) carries them."""

    wheelset: str
    blocks: WheelsetForceBlocks


def bushing(name: str, a: Point, b: Point, stiffness: tuple[float, float, float],
            damping: tuple[float, float, float] = (0.0, 0.0, 0.0)) -> list[SpringDamper]:
    """Spring/damper pairs along x, y and z between two points (an axlebox, an air spring):
    ``stiffness`` and ``damping`` per axis, N/m and N·s/m; an axis with neither is left out
    (a free direction)."""
    return [spring_damper(f"{name}.{'xyz'[axis]}", a, b, axis, k, c)
            for axis, (k, c) in enumerate(zip(stiffness, damping)) if k or c]
