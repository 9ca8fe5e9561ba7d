"""Equilibrium of one wheelset in steady curving (MIT report App. F.1.3, F.1.4).

Unknowns of a wheelset (besides its lateral position y and angle of attack ψ, which the
truck model owns): the normal load N of each wheel, the share λ of it carried by the flange
patch, the spin perturbation β (Ω = (1+β)V/r0) and, for flexible rails, the lateral
displacement of each rail. Equations (F-12..F-19, F-22..F-29):

* vertical, each wheel: Σ F_z = V_wheel (F-20, F-21: the roll moment is carried in the
  track plane, so each wheel's vertical force balances its own load);
* spin: e_a · Σ (P × F + M n) + T_d = 0 (F-16, F-26);
* contact mode, each wheel (a complementarity condition that switches between single-point
  tread contact, two-point tread/flange contact and single-point flange contact, App.
  F.1.2): λ = Π_[0,1](λ - (y_sw - u)/ℓ_ref) (corners smoothed over 1e-2), u the net
  excursion towards that wheel's
  flange and y_sw the excursion at which its flange touches (flange clearance);
* rails (F-10, F-11, F-18, F-19): k_rail·y_rail = lateral force of the wheel on the rail.
The lateral force and yaw moment that the suspension must supply follow from the truck
equations; the work is Σ -(F_x ξx + F_y ξy + M ξsp) over the patches (F-32).
"""

from __future__ import annotations

from dataclasses import dataclass
from functools import cached_property
from typing import Any

import numpy as np
from numba import njit

from solver.contact.table import ConstraintTable
from solver.curving.contact import (
    FIELDS,
    FORCE,
    MOMENT,
    ContactArrays,
    CreepCoefficientSet,
    PatchState,
    _patches,
    wheelset_contact,
)
from solver.curving.smoothing import smooth_clip, smooth_clip_slope
from solver.curving.tangents import patch_tangents

EXCURSION_REFERENCE = 1e-3
"""Length that scales the contact-mode condition (m): 1 mm."""
MODE_SMOOTHING = 1e-2
"""Width of the smoothed corners of the contact-mode projection (in units of λ and of
EXCURSION_REFERENCE): moves λ by at most ~1e-2 (u by 10 µm) next to a mode change, and lets Newton's
method cross from tread to two-point contact without stalling on the corner."""


@dataclass(frozen=True)
class WheelsetContactModel:
    """Everything fixed about a wheelset's contact: table, coefficients, loads, rails."""

    table: ConstraintTable
    coefficients: CreepCoefficientSet
    friction: float
    wheel_loads: np.ndarray  # (2,) V_L, V_R, N
    drive_torque: float
    rail_stiffness: float | None  # N/m per rail, None = rigid
    switch_excursion: float | None  # y_sw, m; None: the flange never touches in the table
    arrays: ContactArrays
    creep_law: int = 0  # index in solver.creep.compiled.COMPILED_LAWS (0: App. G)

    @cached_property
    def nominal_radius(self) -> float:
        """Centred rolling radius r0 of the table (tread of the left wheel at y = 0), m."""
        return float(self.table.rolling_radius[self.table.centre_index(), 0, 0])

    @cached_property
    def load_scale(self) -> float:
        """Mean static wheel load, the scale of the force residuals, N."""
        return float(self.wheel_loads.mean())

    @property
    def unknowns(self) -> int:
        """N_L, N_R, λ_L, λ_R, β (+ y_rail,L, y_rail,R for flexible rails)."""
        return 5 if self.rail_stiffness is None else 7

    @cached_property
    def kernel(self) -> tuple[Any, ...]:
        """The fixed arguments of the compiled wheelset functions (:func:`outputs`)."""
        a, c = self.arrays, self.coefficients
        return (a.y, a.lateral_position, a.rolling_radius, a.contact_angle, a.roll,
                c.f11, c.f12, c.f22, c.f33, c.nominal_load, self.friction,
                self.nominal_radius, np.ascontiguousarray(self.wheel_loads, dtype=float),
                self.drive_torque, self.rail_stiffness or 0.0,
                np.nan if self.switch_excursion is None else self.switch_excursion,
                self.load_scale, self.creep_law)


@dataclass(frozen=True)
class WheelsetState:
    """Solved contact of one wheelset: kinematics, forces and the derived quantities."""

    lateral: float
    yaw: float
    spin: float
    nominal_radius: float
    flange_share: np.ndarray  # (2,) λ
    rail_displacement: np.ndarray  # (2,) m
    patches: PatchState

    @property
    def force(self) -> np.ndarray:
        """Total contact force on the wheelset (track frame), N."""
        return np.asarray(self.patches.force.sum(axis=(0, 1)))

    @property
    def moment(self) -> np.ndarray:
        """Total contact moment about the wheelset centre, N·m."""
        return np.asarray(self.patches.moment.sum(axis=(0, 1)))


def evaluate(model: WheelsetContactModel, lateral: float, yaw: float, unknowns: np.ndarray,
             curvature: float) -> tuple[WheelsetState, np.ndarray]:
    """Contact state and the wheelset's own residuals (scaled to be O(1)) for one guess."""
    unknowns = np.ascontiguousarray(unknowns, dtype=float)
    share = unknowns[2:4].copy()
    rails = unknowns[5:7].copy() if model.rail_stiffness is not None else np.zeros(2)
    loads = unknowns[:2, None] * np.stack([1.0 - share, share], axis=1)
    patches = wheelset_contact(model.arrays, lateral - rails, lateral, yaw, unknowns[4],
                               curvature, model.nominal_radius, loads, model.coefficients,
                               model.friction, model.creep_law)
    state = WheelsetState(lateral, yaw, unknowns[4], model.nominal_radius, share, rails, patches)
    out = outputs(model, lateral, yaw, unknowns, curvature)
    return state, out[2:]


def outputs(model: WheelsetContactModel, lateral: float, yaw: float, unknowns: np.ndarray,
            curvature: float) -> np.ndarray:
    """[F_y, M_z, own residuals] of one wheelset: the lateral contact force (N) and yaw
    moment (N·m) the truck equations need, then the scaled residuals of the module
    docstring (vertical ×2, spin, contact mode ×2, rails ×2 if flexible)."""
    out = np.empty(2 + unknowns.size)
    # numba's Dispatcher.__call__ is seen by mypy without its *args
    _outputs(*model.kernel, float(lateral), float(yaw), unknowns, curvature, out,  # type: ignore[call-arg]  # numba's Dispatcher is typed without *args
             np.empty((2, 2, FIELDS)), np.empty(3))
    return out


def jacobian(model: WheelsetContactModel, lateral: float, yaw: float, unknowns: np.ndarray,
             curvature: float) -> tuple[np.ndarray, np.ndarray]:
    """:func:`outputs` and its exact Jacobian over (y, ψ, unknowns) in one compiled call
    (the contact block of the truck's Newton solve; derivatives from
    :mod:`solver.curving.tangents`)."""
    n = 2 + unknowns.size
    out, jac = np.empty(n), np.empty((n, n))
    # numba's Dispatcher.__call__ is seen by mypy without its *args
    _jacobian(*model.kernel, float(lateral), float(yaw), unknowns, curvature, out, jac)  # type: ignore[call-arg]  # numba's Dispatcher is typed without *args
    return out, jac


_FORCE, _MOMENT = FORCE.start, MOMENT.start


# Untyped on purpose: numba infers the argument types; @njit is untyped to mypy.
@njit(cache=True)
def _outputs(y, lateral_position, rolling_radius, contact_angle, roll, f11, f12, f22, f33,  # type: ignore[no-untyped-def]  # numba kernel: numba types the arguments at compile time
             nominal_load, friction, r0, wheel_loads, drive_torque, rail_stiffness, switch,
             scale, law, lateral, yaw, unknowns, curvature, out, patches, axle):
    flexible = unknowns.size > 5
    excursions, loads = _kernel_inputs(lateral, unknowns)
    _patches(y, lateral_position, rolling_radius, contact_angle, roll, excursions, lateral,
             yaw, unknowns[4], curvature, r0, loads, f11, f12, f22, f33, nominal_load,
             friction, law, patches, axle)
    moment = np.zeros(3)
    out[0] = 0.0
    for s in range(2):
        vertical, rail_force = 0.0, 0.0
        for r in range(2):
            out[0] += patches[s, r, _FORCE + 1]
            rail_force -= patches[s, r, _FORCE + 1]
            vertical += patches[s, r, _FORCE + 2]
            for k in range(3):
                moment[k] += patches[s, r, _MOMENT + k]
        out[2 + s] = (vertical - wheel_loads[s]) / scale
        share = unknowns[2 + s]
        if np.isnan(switch):
            out[5 + s] = share
        else:
            towards_flange = excursions[s] if s == 0 else -excursions[s]
            margin = (switch - towards_flange) / EXCURSION_REFERENCE
            out[5 + s] = share - smooth_clip(share - margin, 0.0, 1.0, MODE_SMOOTHING)
        if flexible:
            out[7 + s] = (rail_stiffness * unknowns[5 + s] - rail_force) / scale
    out[1] = moment[2]
    out[4] = ((axle[0] * moment[0] + axle[1] * moment[1] + axle[2] * moment[2])
              + drive_torque) / (scale * r0)


# Untyped on purpose: numba infers the argument types; @njit is untyped to mypy.
@njit(cache=True)
def _kernel_inputs(lateral, unknowns):  # type: ignore[no-untyped-def]  # numba kernel: numba types the arguments at compile time
    """Wheel/rail excursion of each wheel and the (2, 2) patch loads N·(1-λ), N·λ."""
    flexible = unknowns.size > 5
    excursions, loads = np.empty(2), np.empty((2, 2))
    for s in range(2):
        excursions[s] = lateral - (unknowns[5 + s] if flexible else 0.0)
        loads[s, 0] = unknowns[s] * (1.0 - unknowns[2 + s])
        loads[s, 1] = unknowns[s] * unknowns[2 + s]
    return excursions, loads


# Untyped on purpose: numba infers the argument types; @njit is untyped to mypy.
@njit(cache=True)
def _input_tangents(unknowns, n):  # type: ignore[no-untyped-def]  # numba kernel: numba types the arguments at compile time
    """Derivatives of the kernel inputs over v = (y, ψ, N_L, N_R, λ_L, λ_R, β[, u_L, u_R]):
    excursions (2, n), lateral, yaw, spin (n,), patch loads (2, 2, n)."""
    d_excursions, d_loads = np.zeros((2, n)), np.zeros((2, 2, n))
    d_lateral, d_yaw, d_spin = np.zeros(n), np.zeros(n), np.zeros(n)
    d_lateral[0], d_yaw[1], d_spin[6] = 1.0, 1.0, 1.0
    for s in range(2):
        d_excursions[s, 0] = 1.0
        if n > 7:
            d_excursions[s, 7 + s] = -1.0
        load, share = unknowns[s], unknowns[2 + s]
        d_loads[s, 0, 2 + s], d_loads[s, 0, 4 + s] = 1.0 - share, -load
        d_loads[s, 1, 2 + s], d_loads[s, 1, 4 + s] = share, load
    return d_excursions, d_lateral, d_yaw, d_spin, d_loads


# Untyped on purpose: numba infers the argument types; @njit is untyped to mypy.
@njit(cache=True)
def _jacobian(y, lateral_position, rolling_radius, contact_angle, roll, f11, f12, f22, f33,  # type: ignore[no-untyped-def]  # numba kernel: numba types the arguments at compile time
              nominal_load, friction, r0, wheel_loads, drive_torque, rail_stiffness, switch,
              scale, law, lateral, yaw, unknowns, curvature, out, jac):
    """:func:`_outputs` and d(out)/dv, v = (y, ψ, unknowns), the rows differentiated as
    :func:`_outputs` builds them from the patch tangents."""
    n = out.size
    patches, axle = np.empty((2, 2, FIELDS)), np.empty(3)
    _outputs(y, lateral_position, rolling_radius, contact_angle, roll, f11, f12, f22, f33,
             nominal_load, friction, r0, wheel_loads, drive_torque, rail_stiffness, switch,
             scale, law, lateral, yaw, unknowns, curvature, out, patches, axle)
    excursions, _ = _kernel_inputs(lateral, unknowns)
    d_excursions, d_lateral, d_yaw, d_spin, d_loads = _input_tangents(unknowns, n)
    d_force, d_moment, d_axle = np.empty((2, 2, 3, n)), np.empty((2, 2, 3, n)), np.empty((3, n))
    patch_tangents(y, lateral_position, rolling_radius, contact_angle, roll, f11, f12, f22,
                   f33, nominal_load, friction, law, r0, excursions, lateral, yaw, unknowns[4],
                   curvature, patches, axle, d_excursions, d_lateral, d_yaw, d_spin, d_loads,
                   d_force, d_moment, d_axle)
    moment = np.zeros(3)
    for s in range(2):
        for r in range(2):
            moment += patches[s, r, _MOMENT:_MOMENT + 3]
    jac[:, :] = 0.0
    for k in range(n):
        for c in range(3):
            jac[4, k] += d_axle[c, k] * moment[c] / (scale * r0)
        for s in range(2):
            for r in range(2):
                jac[0, k] += d_force[s, r, 1, k]
                jac[1, k] += d_moment[s, r, 2, k]
                jac[2 + s, k] += d_force[s, r, 2, k] / scale
                for c in range(3):
                    jac[4, k] += axle[c] * d_moment[s, r, c, k] / (scale * r0)
                if n > 7:
                    jac[7 + s, k] += d_force[s, r, 1, k] / scale
    for s in range(2):
        jac[5 + s, 4 + s] = 1.0
        if not np.isnan(switch):
            towards_flange = excursions[s] if s == 0 else -excursions[s]
            margin = (switch - towards_flange) / EXCURSION_REFERENCE
            slope = smooth_clip_slope(unknowns[2 + s] - margin, 0.0, 1.0, MODE_SMOOTHING)
            # out = λ - Π(λ - margin), d margin = -d(towards flange)/ℓ_ref
            direction = 1.0 if s == 0 else -1.0
            for k in range(n):
                d_margin = -direction * d_excursions[s, k] / EXCURSION_REFERENCE
                jac[5 + s, k] -= slope * ((1.0 if k == 4 + s else 0.0) - d_margin)
        if n > 7:
            jac[7 + s, 7 + s] += rail_stiffness / scale


def initial_unknowns(model: WheelsetContactModel) -> np.ndarray:
    """Centred wheelset on tangent track: static wheel loads, tread contact, no spin change."""
    start = [model.wheel_loads[0], model.wheel_loads[1], 0.0, 0.0, 0.0]
    return np.array(start + ([0.0, 0.0] if model.rail_stiffness is not None else []))
