"""The curve a vehicle negotiates: radius, superelevation, speed and cant deficiency.

Degree of curve (docs/conventions.md, US chord definition): D = 2·asin(50 ft / R). Cant deficiency
(App. F.1.1) is the angle between the resultant of the 'centrifugal force' mV²/R and the
weight mg and the normal to the rail plane: φ_d = atan(V²/(gR)) - θ, θ the superelevation
angle; φ_d = 0 is balanced running. The unbalanced lateral force on a body of mass m in
the track plane is taken as m·g·φ_d (small angles, as the B vector of eq. H-6).
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from typing import cast

from solver.spec.vehicle import GRAVITY

CHORD_HALF = 50 * 0.3048
"""Half the 100 ft chord of the degree-of-curve definition, m."""


def radius_from_degree(degree_of_curve: float) -> float:
    """R = 50 ft / sin(D/2), D in degrees; m."""
    if not 0 < degree_of_curve < 180:
        raise ValueError("degree_of_curve must be between 0 and 180 degrees")
    return CHORD_HALF / math.sin(math.radians(degree_of_curve) / 2)


def degree_from_radius(radius: float) -> float:
    """D = 2·asin(50 ft / R) in degrees."""
    return math.degrees(2 * math.asin(CHORD_HALF / radius))


@dataclass(frozen=True)
class Curve:
    """Steady curving condition: radius R (m, ``math.inf`` on tangent track), cant
    deficiency φ_d (rad), speed V (m/s)."""

    radius: float
    cant_deficiency: float
    speed: float

    @property
    def curvature(self) -> float:
        """1/R, 1/m."""
        return 1.0 / self.radius

    @property
    def degree_of_curve(self) -> float:
        return degree_from_radius(self.radius)

    @property
    def tangent(self) -> bool:
        """Straight track (R = ∞)."""
        return math.isinf(self.radius)


def curve(*, degree_of_curve: float | None = None, radius: float | None = None,
          superelevation: float = 0.0, cant_deficiency: float | None = None,
          speed: float | None = None) -> Curve:
    """A :class:`Curve` from degree of curve or radius, and either cant deficiency or speed.

    ``superelevation`` is the track cant angle θ (rad). With ``speed`` the cant deficiency
    follows as atan(V²/(gR)) - θ; with ``cant_deficiency`` the speed is the one that gives
    it (balanced speed when φ_d = 0). Neither: balanced running. ``degree_of_curve=0`` is
    tangent track (R = ∞, φ_d = -θ), which needs the ``speed``.
    """
    if (degree_of_curve is None) == (radius is None):
        raise ValueError("give exactly one of degree_of_curve and radius")
    if degree_of_curve == 0:
        r = math.inf
    else:
        # degree_of_curve is not None when radius is None (exactly one is given, checked above)
        r = radius_from_degree(cast(float, degree_of_curve)) if radius is None else radius
    if r <= 0:
        raise ValueError("radius must be positive")
    if speed is not None and cant_deficiency is not None:
        raise ValueError("give cant_deficiency or speed, not both")
    if speed is not None:
        return Curve(r, math.atan(speed * speed / (GRAVITY * r)) - superelevation, speed)
    if math.isinf(r):
        raise ValueError("on tangent track give the speed (no speed balances a cant "
                         "deficiency there)")
    phi_d = 0.0 if cant_deficiency is None else cant_deficiency
    total = phi_d + superelevation
    if total < 0:
        raise ValueError("cant excess larger than the superelevation needs negative speed")
    return Curve(r, phi_d, math.sqrt(GRAVITY * r * math.tan(total)))
