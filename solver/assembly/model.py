"""A vehicle assembled from bodies, force elements and wheel/rail contacts.

``VehicleModel.forces(q, q', V)`` is the generalised force of every element on the
coordinates (M q'' = Q); ``VehicleModel.linear_system()`` is its exact Jacobian about
centred running, K = -∂Q/∂q and C(V) = -∂Q/∂q' with C split as the linear analyses need
(suspension, creep ∝ 1/V, gyroscopic ∝ V, ``solver.mechanics.system``), and the mass
matrix M = Σ_bodies Σ_components I·P_cᵀP_c of the kinetic energy ½ Σ I (P_c q')². The
existing eigenvalue scan, critical-speed search and mode tracking run on the result.
A clearance (``solver.assembly.elements``) enters ``forces`` with its characteristic and
``linear_system`` with its slope at centred running (gap open); a Coulomb element enters
both as its linearisation (stuck, or its equivalent viscous damper): its quasi-static
characteristic is the curving equilibrium's (``solver.assembly.curving``).
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass, fields, replace
from functools import cached_property

import numpy as np
from numpy.typing import NDArray

from solver.assembly.bodies import POSE, Body
from solver.assembly.elements import (
    Breakaway,
    Coulomb,
    Deflection,
    SpringDamper,
    WheelRailContact,
)
from solver.mechanics.system import LinearSystem

Array = NDArray[np.float64]
CONTACT_POSE = [POSE.index("lateral"), POSE.index("yaw")]
"""Rows of a wheelset's pose the wheel/rail blocks act on: (y, ψ)."""


@dataclass(frozen=True)
class VehicleModel:
    """Bodies, elements and contacts. The system's coordinates are the bodies' own ones,
    body by body, or ``order`` when given (the same names in a source's order, e.g. Garg &
    Dukkipati's 7.12-7.17 for the freight car)."""

    bodies: tuple[Body, ...]
    elements: tuple[SpringDamper, ...]
    contacts: tuple[WheelRailContact, ...]
    order: tuple[str, ...] = ()

    def __post_init__(self) -> None:
        """Every body named once; every element, constraint and contact refers to a body or
        coordinate of the model (ValueError naming the element otherwise)."""
        names = [body.name for body in self.bodies]
        if len(set(names)) != len(names):
            raise ValueError(f"body names must be unique: {names}")
        coordinates = {name for body in self.bodies for name in body.dof_names()}
        for body in self.bodies:
            for component, terms in body.constraints.items():
                unknown = set(terms) - coordinates
                if unknown:
                    raise ValueError(f"{body.name}.{component} is constrained to unknown "
                                     f"coordinates {sorted(unknown)}")
        for element in self.elements:
            for deflection in (element.deflection, element.offset):
                unknown = {m.body for _, m in deflection.terms} - set(names)
                if unknown:
                    raise ValueError(f"element {element.name!r} measures unknown bodies "
                                     f"{sorted(unknown)}")
        for contact in self.contacts:
            wheelset = next((b for b in self.bodies if b.name == contact.wheelset), None)
            if wheelset is None or not {"lateral", "yaw"} <= set(wheelset.dofs):
                raise ValueError(f"wheel/rail contact on {contact.wheelset!r}: needs a body "
                                 "of the model with lateral and yaw coordinates")

    @cached_property
    def dofs(self) -> tuple[str, ...]:
        natural = tuple(name for body in self.bodies for name in body.dof_names())
        if not self.order:
            return natural
        if sorted(self.order) != sorted(natural):
            raise ValueError(f"order must name each coordinate once: {sorted(natural)}")
        return self.order

    @cached_property
    def motions(self) -> dict[str, Array]:
        """Motion matrix P (6×n) of every body by name."""
        return {body.name: body.motion(self.dofs) for body in self.bodies}

    @cached_property
    def _stacked_motion(self) -> Array:
        """The bodies' motion matrices one under the other, (6·bodies)×n."""
        return np.vstack([self.motions[body.name] for body in self.bodies])

    @cached_property
    def _slots(self) -> dict[str, slice]:
        """Where each body's pose sits in the stacked pose vector."""
        size = len(POSE)
        return {body.name: slice(size * i, size * (i + 1)) for i, body in enumerate(self.bodies)}

    def rows(self, deflections: list[Deflection]) -> Array:
        """∂δ/∂q of each deflection, one row each: Σ c·g·P over its measurements."""
        gradients = np.zeros((len(deflections), self._stacked_motion.shape[0]))
        for i, deflection in enumerate(deflections):
            for coefficient, measurement in deflection.terms:
                gradients[i, self._slots[measurement.body]] += coefficient * measurement.gradient
        result: Array = gradients @ self._stacked_motion
        return result

    def linear_system(self) -> LinearSystem:
        """M, C(V), K over :attr:`dofs` (see the module docstring)."""
        n = len(self.dofs)
        mass = np.zeros((n, n))
        for body in self.bodies:
            motion = self.motions[body.name]
            for component, inertia in body.inertia.items():
                p = motion[POSE.index(component)]
                mass += inertia * np.outer(p, p)
        springs = [e for e in self.elements if e.linear_stiffness]
        dampers = [e for e in self.elements if e.damping]
        e_rows = self.rows([e.spring_deflection for e in springs])
        d_rows = self.rows([e.deflection for e in dampers])
        stiffness = e_rows.T @ (np.array([e.linear_stiffness for e in springs])[:, None]
                                * e_rows)
        damping = d_rows.T @ (np.array([e.damping for e in dampers])[:, None] * d_rows)
        creep, gyro = np.zeros((n, n)), np.zeros((n, n))
        for contact in self.contacts:
            p = self.motions[contact.wheelset][CONTACT_POSE]
            creep += p.T @ contact.blocks.damping_creep @ p
            gyro += p.T @ contact.blocks.damping_gyro @ p
            stiffness += p.T @ contact.blocks.stiffness @ p
        return LinearSystem(self.dofs, mass, damping, creep, gyro, stiffness)

    def with_breakaways(self, breakaways: Sequence[Breakaway]) -> VehicleModel:
        """This model with each named spring a :class:`Coulomb` element of the breakaway's
        limit (its stiffness the stick stiffness, its damper kept); ValueError naming
        elements that are not springs of the model."""
        limits = {b.element: b.limit for b in breakaways}
        springs = {e.name for e in self.elements if e.stiffness}
        unknown = set(limits) - springs
        if unknown:
            raise ValueError(f"breakaway elements not in the model: {sorted(unknown)}")
        if not limits:
            return self
        own = {f.name for f in fields(SpringDamper)}
        elements = tuple(
            Coulomb(**{f: getattr(e, f) for f in own}, limit=limits[e.name])
            if e.name in limits else e for e in self.elements)
        return replace(self, elements=elements)

    def rigid_motion(self, lateral: float, yaw: float) -> Array:
        """Coordinates of the whole vehicle moved rigidly by ``lateral`` (m) and yawed by
        ``yaw`` (rad) about x = y = 0: each body's lateral y + x_b·ψ, longitudinal -y_b·ψ,
        yaw ψ (its own coordinates; constrained ones follow their constraints)."""
        q = np.zeros(len(self.dofs))
        for body in self.bodies:
            x, y = body.location
            for coordinate, value in (("lateral", lateral + x * yaw), ("yaw", yaw),
                                      ("longitudinal", -y * yaw)):
                if coordinate in body.dofs:
                    q[self.dofs.index(body.dof(coordinate))] = value
        return q

    def forces(self, q: Array, rates: Array, speed: float) -> Array:
        """Generalised force Q(q, q', V) of all elements and contacts (M q'' = Q), computed
        body by body: poses p = P q, element forces from the measured deflections, wrenches
        on the bodies, Q = Σ Pᵀ·wrench."""
        poses = {name: motion @ q for name, motion in self.motions.items()}
        velocities = {name: motion @ rates for name, motion in self.motions.items()}
        wrenches = {name: np.zeros(len(POSE)) for name in self.motions}
        for element in self.elements:
            spring = element.spring_deflection
            stretch = _measure(spring, poses)
            _apply(wrenches, spring, -(element.linear_stiffness * stretch
                                       if isinstance(element, Coulomb)
                                       else element.spring_force(stretch)))
            if element.damping:
                _apply(wrenches, element.deflection,
                       -element.damping * _measure(element.deflection, velocities))
        for contact in self.contacts:
            w = poses[contact.wheelset][CONTACT_POSE]
            w_rate = velocities[contact.wheelset][CONTACT_POSE]
            b = contact.blocks
            force = -(b.stiffness @ w + (b.damping_creep / speed + speed * b.damping_gyro)
                      @ w_rate)
            wrenches[contact.wheelset][CONTACT_POSE] += force
        result = np.zeros(len(self.dofs))
        for name, wrench in wrenches.items():
            result += self.motions[name].T @ wrench
        return result


def _measure(deflection: Deflection, poses: dict[str, Array]) -> float:
    """δ = Σ c·g·p of one deflection at the given poses (or rates)."""
    return float(sum(c * (m.gradient @ poses[m.body]) for c, m in deflection.terms))


def _apply(wrenches: dict[str, Array], deflection: Deflection, force: float) -> None:
    """Add the wrench c·g·f of a force f along ``deflection`` to each body it measures."""
    for coefficient, measurement in deflection.terms:
        wrenches[measurement.body] += coefficient * force * measurement.gradient
