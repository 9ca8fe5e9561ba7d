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

These are App. C's approximations ("the model assumes constant wheel/rail loads", C.2):
``wheel_rail.linear_terms = "full"`` (or :attr:`Assumptions.full_terms`, term by term)
replaces them by the linearisation of the wheelset's own balance, with c = cos δ0,
s = sin δ0, N_p = N/(2c) the patch normal load (Kanoje et al. 2017, Secs. 3.1-3.3;
derivation in docs/validation.md, "Full linear wheel/rail terms"):
    roll_rate      ξy = (y' + r0 φ')/V - ψ with φ' = σ y'/a: the y' terms of F_cr and T_cr
                   × (1 + r0 σ/a);
    load_transfer  the normal loads from the vertical and roll balance of the wheelset,
                   N_L,R = N_p ± n: the lateral creep force × κ = a/(c (a c - r0 s)), the
                   gyroscopic roll moment's lateral force with lever s/(a c - r0 s) for σ/a,
                   F_g = -(N/c)[ε (c + s (a s + r0 c)/(a c - r0 s)) + λ s²/(a c - r0 s)] y
                   with ε = (Δ + σ)/a;
    patch_load     f11 … f33 scaled (C-11) from the nominal load to N_p, not the wheel load;
    contact_lever  T_g = N tan δ0 (a - r0 tan δ0) ψ: the lateral normal components act at the
                   yawed wheel's contact point, a - r0 tan δ0 from the axle centre line
                   (Kanoje 3.3), for App. C's N a δ0.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Literal, get_args

import numpy as np

from solver.contact.conicity import equivalent_conicity
from solver.contact.table import CentreCoefficients, ConstraintTable
from solver.contact.tables import pair_constraints
from solver.mechanics.assembly import WheelsetForceBlocks
from solver.spec import SpecError
from solver.spec.vehicle import WheelRail
from solver.spec.wheel_rail import WheelRailVehicle

CreepLoad = Literal["wheel_load", "nominal"]
FullTerm = Literal["roll_rate", "load_transfer", "patch_load", "contact_lever"]
FULL_TERMS: frozenset[FullTerm] = frozenset(get_args(FullTerm))
"""The terms ``wheel_rail.linear_terms = "full"`` adds to App. C (module docstring)."""


@dataclass(frozen=True)
class Assumptions:
    """Readings of the garbled App. C text; the defaults are the ones validation supports.

    creep_load: scale the nominal-load creep coefficients to the static wheel load with
        f11, f33 ∝ N^(2/3), f12 ∝ N, f22 ∝ N^(4/3) (C-11, G-10), or use them unscaled.
    f12_sign: +1 as in the docstring above, -1 reverses every f12 term.
    gyroscopic_sign: +1 as above, -1 reversed, 0 omits the gyroscopic coupling.
    gravitational: include F_g and T_g.
    full_terms: "full" terms included whatever the spec's ``wheel_rail.linear_terms`` (which
        adds all of them when "full"), to show what each one does; ``patch_load`` overrides
        ``creep_load``.
    """

    creep_load: CreepLoad = "nominal"
    f12_sign: float = 1.0
    gyroscopic_sign: float = 1.0
    gravitational: bool = True
    full_terms: frozenset[FullTerm] = frozenset()


DEFAULT_ASSUMPTIONS = Assumptions()


def wheel_load(spec: WheelRailVehicle) -> float:
    """Static normal load of one wheel: axle load / 2, N."""
    return spec.axle_load / 2


def patch_load(spec: WheelRailVehicle) -> float:
    """Normal load of one centred tread patch, N: the wheel load leaning by the contact
    angle, N/(2 cos δ0) (vertical balance of the wheelset)."""
    return wheel_load(spec) / float(np.cos(linear_geometry(spec).contact_angle))


def full_terms(spec: WheelRailVehicle, assumptions: Assumptions) -> frozenset[FullTerm]:
    """The "full" terms in force: all of them for ``wheel_rail.linear_terms = "full"``,
    else those of ``assumptions.full_terms``."""
    if spec.wheel_rail.linear_terms == "full":
        return FULL_TERMS
    return assumptions.full_terms


def tread_creep_coefficients(
    spec: WheelRailVehicle, assumptions: Assumptions = DEFAULT_ASSUMPTIONS
) -> tuple[float, float, float, float]:
    """(f11, f12, f22, f33) of one tread contact: Kalker × creep_fraction × load scaling.

    Load scaling (C-11): f11,f33 ∝ (N/N_n)^(2/3), f12 ∝ N/N_n, f22 ∝ (N/N_n)^(4/3) with N
    the patch load (the "full" term ``patch_load``), the wheel load (``creep_load``) or
    none; units N, N·m, N·m², N.
    """
    wr = spec.wheel_rail
    if "patch_load" in full_terms(spec, assumptions):
        ratio = patch_load(spec) / wr.nominal_normal_load
    elif assumptions.creep_load == "wheel_load":
        ratio = wheel_load(spec) / wr.nominal_normal_load
    else:
        ratio = 1.0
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
    """Left-hand-side blocks of eqs. (C-22)..(C-27) for one wheelset, with the "full" terms
    of :func:`full_terms` (see the module docstring)."""
    f11, f12, f22, f33 = tread_creep_coefficients(spec, assumptions)
    f12 *= assumptions.f12_sign
    ws = spec.wheelset
    a, r0 = ws.contact_half_distance, ws.rolling_radius
    centre = linear_geometry(spec)
    lam, big_delta, sigma = (effective_conicity(spec), centre.contact_angle_difference,
                             centre.roll_coefficient)
    terms = full_terms(spec, assumptions)
    balance = _RollBalance(a, r0, centre.contact_angle, "load_transfer" in terms)
    axle_load = spec.axle_load if assumptions.gravitational else 0.0
    spin = assumptions.gyroscopic_sign * ws.spin_inertia / r0
    roll_rate = 1 + r0 * sigma / a if "roll_rate" in terms else 1.0
    kappa = balance.lateral_creep_factor
    yaw_gravity = (balance.yaw_gravity_lever if "contact_lever" in terms
                   else a * centre.contact_angle)

    damping_creep = np.array([
        [2 * f11 * kappa * roll_rate, 2 * f12 * kappa],
        [-2 * f12 * roll_rate, 2 * a * a * f33 + 2 * f22],
    ])
    damping_gyro = np.array([
        [0.0, -spin * balance.roll_moment_lever(sigma)],
        [spin * sigma / a, 0.0],
    ])
    stiffness = np.array([
        [-2 * f12 * kappa * big_delta / (a * r0)
         + axle_load * balance.gravity_stiffness(lam, big_delta, sigma), -2 * f11 * kappa],
        [2 * a * f33 * lam / r0 - 2 * f22 * big_delta / (a * r0),
         2 * f12 - axle_load * yaw_gravity],
    ])
    return WheelsetForceBlocks(damping_creep, damping_gyro, stiffness)


@dataclass(frozen=True)
class _RollBalance:
    """Lateral force on a wheelset from its roll balance (docs/validation.md, "Full linear
    wheel/rail terms"): with ``load_transfer`` the normal loads N_p ± n that balance the
    roll moments about the axle centre (Kanoje Sec. 3.2, linearised about the centred
    state, contact points at ±a, r0 below the axle), else App. C's constant loads with the
    roll moments on the kinematic roll φ = σy/a (virtual work, C-24)."""

    half_distance: float
    rolling_radius: float
    contact_angle: float
    load_transfer: bool

    @property
    def _arm(self) -> float:
        """a c - r0 s, m: the roll lever of a patch's normal load per unit load."""
        a, r0, d = self.half_distance, self.rolling_radius, self.contact_angle
        return float(a * np.cos(d) - r0 * np.sin(d))

    @property
    def lateral_creep_factor(self) -> float:
        """κ: the lateral creep force on the wheelset per patch creep force × 2, -."""
        if not self.load_transfer:
            return 1.0
        return float(self.half_distance / (np.cos(self.contact_angle) * self._arm))

    def roll_moment_lever(self, sigma: float) -> float:
        """Lateral force per roll moment on the wheelset, 1/m: σ/a, or s/(a c - r0 s)."""
        if not self.load_transfer:
            return sigma / self.half_distance
        return float(np.sin(self.contact_angle) / self._arm)

    def gravity_stiffness(self, conicity: float, big_delta: float, sigma: float) -> float:
        """Lateral gravitational stiffness per axle load, 1/m: (Δ + σ)/a (C-23), or
        [ε (c + s (a s + r0 c)/(a c - r0 s)) + λ s²/(a c - r0 s)]/c, ε = (Δ + σ)/a."""
        a, r0 = self.half_distance, self.rolling_radius
        epsilon = (big_delta + sigma) / a
        if not self.load_transfer:
            return epsilon
        c, s = float(np.cos(self.contact_angle)), float(np.sin(self.contact_angle))
        return (epsilon * (c + s * (a * s + r0 * c) / self._arm)
                + conicity * s * s / self._arm) / c

    @property
    def yaw_gravity_lever(self) -> float:
        """T_g/(N ψ), m: tan δ0 (a - r0 tan δ0)."""
        t = float(np.tan(self.contact_angle))
        return t * (self.half_distance - self.rolling_radius * t)


__all__ = [
    "DEFAULT_ASSUMPTIONS",
    "FULL_TERMS",
    "Assumptions",
    "FullTerm",
    "WheelsetForceBlocks",
    "effective_conicity",
    "full_terms",
    "linear_geometry",
    "patch_load",
    "tread_creep_coefficients",
    "wheel_load",
    "wheelset_force_blocks",
]
