"""Rigid bodies of an assembled vehicle: their coordinates, inertias and attachment points.

A body's small motion is its pose p = (x, y, z, φ, θ, ψ): longitudinal, lateral and vertical
displacement of its centre of gravity and roll, pitch and yaw (MIT report conventions: x
forward, y to the left rail, z up, rotations right-handed about them). Each pose component
is an own degree of freedom of the body, a fixed linear combination of other bodies'
degrees of freedom (a kinematic constraint, e.g. the MIT truck rolling with the mean roll
of its wheelsets, φT = σ(y1 + y2)/(2a), App. C.1), or held at zero. Over the system's
coordinates q this is p = P q with P the body's 6×n motion matrix.

A point at offset r = (rx, ry, rz) from the centre of gravity moves by t + θ × r for small
rotations θ = (φ, θ, ψ):
    u_x = x + θ·rz - ψ·ry,   u_y = y + ψ·rx - φ·rz,   u_z = z + φ·ry - θ·rx,
which is how roll couples lateral springs through their heights (MIT E-2, E-6).
"""

from __future__ import annotations

from collections.abc import Mapping
from dataclasses import dataclass, field
from typing import Literal

import numpy as np
from numpy.typing import NDArray

Coordinate = Literal["longitudinal", "lateral", "vertical", "roll", "pitch", "yaw"]
POSE: tuple[Coordinate, ...] = ("longitudinal", "lateral", "vertical", "roll", "pitch", "yaw")
"""Order of the pose components (x, y, z, φ, θ, ψ)."""


@dataclass(frozen=True)
class Body:
    """A rigid body: its own coordinates, the constrained ones, inertias and c.g. height.

    ``inertia`` maps a pose component to the mass (kg) or moment of inertia (kg·m²) that
    moves with it; a component absent from it carries none (e.g. the App. C truck roll,
    whose inertia the MIT models neglect). ``constraints`` maps a pose component to
    {degree of freedom name: coefficient}. ``height`` is the c.g. height above the rail
    plane, m: attachment points are given by their height above the rail (:meth:`point`).
    ``location`` is the c.g.'s (x, y) in the vehicle, m: where the body sits (a rigid
    motion of the whole vehicle moves it by ``VehicleModel.rigid_motion``).
    """

    name: str
    dofs: tuple[Coordinate, ...] = ()
    inertia: Mapping[Coordinate, float] = field(default_factory=dict)
    height: float = 0.0
    location: tuple[float, float] = (0.0, 0.0)
    constraints: Mapping[Coordinate, Mapping[str, float]] = field(default_factory=dict)

    def dof(self, coordinate: Coordinate) -> str:
        """System name of one of the body's own coordinates, e.g. ``truck1.yaw``."""
        return f"{self.name}.{coordinate}"

    def dof_names(self) -> list[str]:
        return [self.dof(c) for c in self.dofs]

    def point(self, x: float = 0.0, y: float = 0.0, height: float | None = None) -> Point:
        """The point at longitudinal x and lateral y from the c.g. and ``height`` above the
        rail (default: the c.g. height), m."""
        z = 0.0 if height is None else height - self.height
        return Point(self.name, np.array([x, y, z]))

    def motion(self, dofs: tuple[str, ...]) -> NDArray[np.float64]:
        """The 6×n motion matrix P with pose = P q over the system coordinates ``dofs``."""
        matrix = np.zeros((len(POSE), len(dofs)))
        for row, component in enumerate(POSE):
            if component in self.dofs:
                matrix[row, dofs.index(self.dof(component))] = 1.0
            for name, coefficient in self.constraints.get(component, {}).items():
                matrix[row, dofs.index(name)] += coefficient
        return matrix


def ground(name: str = "track", height: float = 0.0) -> Body:
    """A body that does not move: the track, or the MIT 6-DOF model's carbody (App. C.1: a
    constant-speed inertial reference)."""
    return Body(name, height=height)


@dataclass(frozen=True)
class Point:
    """An attachment point: the body it belongs to and its offset r from the c.g., m."""

    body: str
    offset: NDArray[np.float64]
