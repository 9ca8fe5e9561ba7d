"""Linearised wheel/rail forces on one wheelset (MIT report App. C.2, C.3, eqs. C-1..C-27).

Every spec family with the wheel/rail inputs of ``solver.spec.wheel_rail.WheelRailVehicle``
(the MIT vehicle, the three-piece freight car, the locomotive) uses these blocks.
Per wheelset, over (y, ψ): lateral creep, spin and longitudinal creep forces from Kalker's
linear law, the gravitational stiffness and yaw moment, and the gyroscopic coupling.
Conventions (docs/conventions.md): y positive towards the left rail, ψ counter-clockwise from above.
Contact geometry: r_L,R = r0 ± λy (C-1), (δL-δR)/2 = Δy/a (C-3), wheelset roll φ = σy/a (C-5).

Creepages of one wheel (C-6, C-7), in the contact plane:
    ξx = ∓(aψ'/V + λy/r0),  ξy = y'/V - ψ,  ξsp = ψ'/V ∓ δ/r0   (upper sign left wheel),
Kalker's law per wheel: Fx = -f33 ξx, Fy = -f11 ξy - f12 ξsp, Mz = f12 ξy - f22 ξsp
(C-8..C-10). Summed over both wheels this gives (C-22), (C-25):
    F_cr = -2f11(y'/V - ψ) - 2f12 ψ'/V + 2f12 Δ y/(a r0)
    T_cr = -2a f33(λy/r0 + aψ'/V) + 2f12(y'/V - ψ) - 2f22 ψ'/V + 2f22 Δ y/(a r0)
Gravitational stiffness and moment, N the axle load (C-23, C-26):
    F_g = -(N/a)(Δ + σ) y,   T_g = N a δ0 ψ
Gyroscopic coupling of the spinning wheelset (spin V/r0, roll rate σy'/a) (C-24, C-27):
    F_j = (V I_wy σ/(a r0)) ψ',   T_j = -(V I_wy σ/(a r0)) y'
The signs of the f12 and gyroscopic terms and the loads are interpretations of the OCR text;
the alternatives live in :class:`Assumptions` and their effect is tabulated in
docs/validation.md.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Literal

import numpy as np

from solver.contact.conicity import equivalent_conicity
from solver.contact.table import CentreCoefficients, ConstraintTable
from solver.contact.tables import pair_constraints
from solver.mechanics.assembly import WheelsetForceBlocks
from solver.spec import SpecError
from solver.spec.vehicle import WheelRail
from solver.spec.wheel_rail import WheelRailVehicle

CreepLoad = Literal["wheel_load", "nominal"]


@dataclass(frozen=True)
class Assumptions:
    """Readings of the garbled App. C text; the defaults are the ones validation supports.

    creep_load: scale the nominal-load creep coefficients to the static wheel load with
        f11, f33 ∝ N^(2/3), f12 ∝ N, f22 ∝ N^(4/3) (C-11, G-10), or use them unscaled.
    f12_sign: +1 as in the docstring above, -1 reverses every f12 term.
    gyroscopic_sign: +1 as above, -1 reversed, 0 omits the gyroscopic coupling.
    gravitational: include F_g and T_g.
    """

    creep_load: CreepLoad = "nominal"
    f12_sign: float = 1.0
    gyroscopic_sign: float = 1.0
    gravitational: bool = True


DEFAULT_ASSUMPTIONS = Assumptions()


def wheel_load(spec: WheelRailVehicle) -> float:
    """Static normal load of one wheel: axle load / 2, N."""
    return spec.axle_load / 2


def tread_creep_coefficients(
    spec: WheelRailVehicle, assumptions: Assumptions = DEFAULT_ASSUMPTIONS
) -> tuple[float, float, float, float]:
    """(f11, f12, f22, f33) of one tread contact: Kalker × creep_fraction × load scaling.

    Load scaling (C-11): f11,f33 ∝ (N/N_n)^(2/3), f12 ∝ N/N_n, f22 ∝ (N/N_n)^(4/3); units
    N, N·m, N·m², N.
    """
    wr = spec.wheel_rail
    scaled = assumptions.creep_load == "wheel_load"
    ratio = wheel_load(spec) / wr.nominal_normal_load if scaled else 1.0
    fraction = wr.creep_fraction
    return (
        fraction * wr.tread.f11 * ratio ** (2 / 3),
        fraction * wr.tread.f12 * ratio,
        fraction * wr.tread.f22 * ratio ** (4 / 3),
        fraction * wr.tread.f33 * ratio ** (2 / 3),
    )


def effective_conicity(spec: WheelRailVehicle) -> float:
    """λ of the linear models: ``wheel_rail.conicity``, or the EN 15302 equivalent conicity
    of the spec's geometry (profile pair or contact table) at
    ``wheel_rail.conicity_amplitude`` when that is set, or the table centre's λ with
    ``linear_from_geometry``."""
    wr = spec.wheel_rail
    if wr.conicity_amplitude is None:
        return linear_geometry(spec).conicity
    table = _constraint_table(spec, "wheel_rail.conicity_amplitude")
    try:
        return float(equivalent_conicity(table, wr.conicity_amplitude))
    except ValueError as exc:
        raise SpecError([("wheel_rail.conicity_amplitude", str(exc))]) from None


def linear_geometry(spec: WheelRailVehicle) -> CentreCoefficients:
    """λ, δ0, Δ, σ of the linear models: the spec's fields, or with
    ``wheel_rail.linear_from_geometry`` (MIT ``WheelRail``) the centre of its constraint
    table (:meth:`solver.contact.table.ConstraintTable.centre_coefficients`, a = the spec's
    contact half distance)."""
    wr = spec.wheel_rail
    if isinstance(wr, WheelRail) and wr.linear_from_geometry:
        table = _constraint_table(spec, "wheel_rail.linear_from_geometry")
        return table.centre_coefficients(spec.wheelset.contact_half_distance)
    return CentreCoefficients(wr.conicity, wr.contact_angle, wr.contact_angle_difference,
                              wr.roll_coefficient)


def _constraint_table(spec: WheelRailVehicle, needed_by: str) -> ConstraintTable:
    """The spec's constraint table (``wheel_rail.geometry`` or the profile pair; families
    with a ``LinearWheelRail`` have only the pair); a missing geometry is reported against
    ``needed_by``."""
    wr = spec.wheel_rail
    try:
        if isinstance(wr, WheelRail):
            return wr.constraint_table()
        if not wr.wheel_profile or not wr.rail_profile:
            raise SpecError([(needed_by, "needs wheel_rail.wheel_profile and rail_profile")])
        return pair_constraints(wr.wheel_profile, wr.rail_profile)
    except KeyError as exc:
        raise SpecError([("wheel_rail.wheel_profile", str(exc).strip("'\""))]) from None
    except SpecError as exc:
        if exc.errors[0][0] == needed_by:
            raise
        raise SpecError([(needed_by, f"needs a wheel/rail geometry: {exc}")]) from None


def wheelset_force_blocks(
    spec: WheelRailVehicle, assumptions: Assumptions = DEFAULT_ASSUMPTIONS
) -> WheelsetForceBlocks:
    """Left-hand-side blocks of eqs. (C-22)..(C-27) for one wheelset (see module docstring)."""
    f11, f12, f22, f33 = tread_creep_coefficients(spec, assumptions)
    f12 *= assumptions.f12_sign
    ws = spec.wheelset
    a, r0 = ws.contact_half_distance, ws.rolling_radius
    centre = linear_geometry(spec)
    lam, delta0, big_delta, sigma = (
        effective_conicity(spec), centre.contact_angle, centre.contact_angle_difference,
        centre.roll_coefficient,
    )
    axle_load = spec.axle_load if assumptions.gravitational else 0.0
    gyro = assumptions.gyroscopic_sign * ws.spin_inertia * sigma / (a * r0)

    damping_creep = np.array([
        [2 * f11, 2 * f12],
        [-2 * f12, 2 * a * a * f33 + 2 * f22],
    ])
    damping_gyro = np.array([
        [0.0, -gyro],
        [gyro, 0.0],
    ])
    stiffness = np.array([
        [-2 * f12 * big_delta / (a * r0) + axle_load * (big_delta + sigma) / a, -2 * f11],
        [2 * a * f33 * lam / r0 - 2 * f22 * big_delta / (a * r0), 2 * f12 - axle_load * a * delta0],
    ])
    return WheelsetForceBlocks(damping_creep, damping_gyro, stiffness)


__all__ = [
    "DEFAULT_ASSUMPTIONS",
    "Assumptions",
    "WheelsetForceBlocks",
    "effective_conicity",
    "linear_geometry",
    "tread_creep_coefficients",
    "wheel_load",
    "wheelset_force_blocks",
]
