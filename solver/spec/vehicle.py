"""Spec of a two-truck rail vehicle with the generic truck of the MIT report.

Source: Wormley, Hedrick, Nagurka (1984), Section 2.2.4 (generic truck, Fig. 2.10, Table 2.2)
and Table 2.3 (baseline parameters). Field names follow docs/conventions.md; the report's
symbols are given in each description. All values are SI; strings with units are accepted.
Stiffnesses are per element as Table 2.3 states: primary per axlebox (4 per truck),
secondary lateral per side (2 per truck), secondary yaw per truck.
"""

from __future__ import annotations

from typing import Annotated, ClassVar, Literal, Protocol

from pydantic import Field, ValidationInfo, field_validator, model_validator

from solver.contact.library import check_profile
from solver.contact.table import ConstraintTable
from solver.contact.tables import pair_constraints
from solver.creep.compiled import check_recoverable
from solver.creep.laws import CreepLawName
from solver.spec.base import SpecError, SpecModel, check_trucks_fit
from solver.spec.geometry import Geometry
from solver.spec.quantities import (
    Angle,
    Damping,
    Dimensionless,
    Force,
    ForceArea,
    ForceLength,
    Inertia,
    InverseLength,
    Length,
    Mass,
    RotDamping,
    RotStiffness,
    Stiffness,
    Torque,
)

GRAVITY = 9.80665
"""Standard gravity g, m/s² (used for weights and axle loads)."""


class Carbody(SpecModel):
    """Carbody (Table 2.3 'CARBODY')."""

    mass: Mass = Field(gt=0, description="M_c, carbody mass without payload, kg")
    payload_mass: Mass = Field(
        default=0.0, ge=0, description="Passenger payload carried by the carbody, kg"
    )
    roll_inertia: Inertia = Field(gt=0, description="I_cx, roll moment of inertia, kg·m²")
    pitch_inertia: Inertia = Field(gt=0, description="I_cy, pitch moment of inertia, kg·m²")
    yaw_inertia: Inertia = Field(gt=0, description="I_cz, yaw moment of inertia, kg·m²")
    truck_center_half_distance: Length = Field(
        gt=0, description="l_s (Table 2.3 'Ls'), half the distance between truck centres, m"
    )
    cg_height_above_secondary: Length = Field(
        ge=0, description="h_cs, height of the carbody c.g. above the secondary suspension, m"
    )


class Truck(SpecModel):
    """Truck frame (Table 2.3 'TRUCK', geometry)."""

    mass: Mass = Field(gt=0, description="M_t, truck frame mass (with bolster), kg")
    roll_inertia: Inertia = Field(gt=0, description="I_tx, roll moment of inertia, kg·m²")
    pitch_inertia: Inertia = Field(gt=0, description="I_ty, pitch moment of inertia, kg·m²")
    yaw_inertia: Inertia = Field(gt=0, description="I_tz, yaw moment of inertia, kg·m²")
    half_wheelbase: Length = Field(gt=0, description="b, half the truck wheelbase, m")
    secondary_height: Length = Field(
        description="h_ts, height of the secondary lateral suspension above the truck c.g., m"
    )
    primary_height: Length = Field(
        description="h_tp, height of the truck c.g. above the primary lateral suspension, m"
    )
    cg_height: Length = Field(
        ge=0, description="h_c of Table 2.3 (2.375 ft): truck c.g. height above rail, m"
    )


class Wheelset(SpecModel):
    """Wheelset (Table 2.3 'WHEELSET')."""

    mass: Mass = Field(gt=0, description="M_w, wheelset mass (with motor share), kg")
    roll_inertia: Inertia = Field(gt=0, description="I_wx, roll moment of inertia, kg·m²")
    spin_inertia: Inertia = Field(gt=0, description="I_wy, spin (pitch) moment of inertia, kg·m²")
    yaw_inertia: Inertia = Field(gt=0, description="I_wz, yaw moment of inertia, kg·m²")
    rolling_radius: Length = Field(gt=0, description="r_0, centred rolling radius, m")
    contact_half_distance: Length = Field(
        gt=0, description="a, half the lateral distance between the contact points, m"
    )


class PrimarySuspension(SpecModel):
    """Primary suspension, per axlebox (4 per truck)."""

    longitudinal_stiffness: Stiffness = Field(ge=0, description="k_px per axlebox, N/m")
    lateral_stiffness: Stiffness = Field(ge=0, description="k_py per axlebox, N/m")
    vertical_stiffness: Stiffness = Field(ge=0, description="k_pz per axlebox, N/m")
    longitudinal_damping: Damping = Field(ge=0, description="c_px per axlebox, N·s/m")
    lateral_damping: Damping = Field(ge=0, description="c_py per axlebox, N·s/m")
    vertical_damping: Damping = Field(ge=0, description="c_pz per axlebox, N·s/m")
    half_spacing: Length = Field(
        gt=0, description="d_p, half the lateral spacing of the primary springs, m"
    )
    lateral_breakpoints: tuple[Length, Length] | None = Field(
        default=None,
        description="DY1, DY2 of the trilinear lateral spring (Fig. H.4), m; null = linear",
    )
    lateral_stiffnesses_beyond: tuple[Stiffness, Stiffness] | None = Field(
        default=None, description="KPY2, KPY3: lateral rates beyond DY1 and DY2, N/m"
    )
    longitudinal_breakpoint: Length | None = Field(
        default=None, gt=0,
        description="DX1 of the bilinear longitudinal spring (Fig. H.5), m; null = linear",
    )
    longitudinal_stiffness_beyond: Stiffness | None = Field(
        default=None, ge=0, description="KPX2: longitudinal rate beyond DX1, N/m"
    )

    @model_validator(mode="after")
    def _piecewise_complete(self) -> PrimarySuspension:
        if (self.lateral_breakpoints is None) != (self.lateral_stiffnesses_beyond is None):
            raise ValueError("lateral_breakpoints and lateral_stiffnesses_beyond go together")
        if (self.lateral_breakpoints
                and not 0 < self.lateral_breakpoints[0] < self.lateral_breakpoints[1]):
            raise ValueError("lateral_breakpoints must satisfy 0 < DY1 < DY2")
        if (self.longitudinal_breakpoint is None) != (self.longitudinal_stiffness_beyond is None):
            raise ValueError(
                "longitudinal_breakpoint and longitudinal_stiffness_beyond go together")
        return self


class SecondarySuspension(SpecModel):
    """Secondary suspension between truck and carbody (lateral per side, yaw per truck)."""

    lateral_stiffness: Stiffness = Field(ge=0, description="k_sy per side (2 per truck), N/m")
    vertical_stiffness: Stiffness = Field(ge=0, description="k_sz per side, N/m")
    yaw_stiffness: RotStiffness = Field(ge=0, description="k_sψ per truck, N·m/rad")
    lateral_damping: Damping = Field(ge=0, description="c_sy per side, N·s/m")
    vertical_damping: Damping = Field(ge=0, description="c_sz per side, N·s/m")
    yaw_damping: RotDamping = Field(ge=0, description="c_sψ per truck, N·m·s/rad")
    yaw_breakaway_torque: Torque = Field(
        ge=0, description="T_b, breakaway torque of the centre-plate friction, N·m"
    )
    half_spacing: Length = Field(
        gt=0, description="d_s, half the lateral spacing of the secondary vertical springs, m"
    )


class Interaxle(SpecModel):
    """Interaxle (wheelset-to-wheelset) connection of self- and forced-steered trucks."""

    bending_stiffness: RotStiffness = Field(
        default=0.0, ge=0, description="k_b2, interaxle bending (relative yaw) stiffness, N·m/rad"
    )
    shear_stiffness: Stiffness = Field(
        default=0.0, ge=0, description="k_s2, interaxle shear (relative lateral) stiffness, N/m"
    )
    bending_damping: RotDamping = Field(
        default=0.0, ge=0, description="c_b2, damper parallel to k_b2, N·m·s/rad"
    )
    shear_damping: Damping = Field(
        default=0.0, ge=0, description="c_s2, damper parallel to k_s2, N·s/m"
    )


class GenericGains(SpecModel):
    """Steering-law gains of eqs. (2-12), (2-13); G3 and H-terms sense lateral motion."""

    g1: float = Field(default=0.0, description="G1: wheelset-pair mean yaw vs carbody")
    g2: float = Field(default=0.0, description="G2: wheelset-pair chord angle vs carbody")
    g3: InverseLength = Field(default=0.0, description="G3: wheelset-pair lateral vs truck, 1/m")
    g4: float = Field(default=0.0, description="G4: truck yaw vs carbody")
    g5: float = Field(default=0.0, description="G5: wheelset-pair mean yaw vs truck")
    g6: float = Field(default=0.0, description="G6: wheelset-pair chord angle vs truck")
    h1: float = Field(default=0.0, description="H1: wheelset-pair lateral vs carbody")
    h2: float = Field(default=0.0, description="H2: truck lateral vs carbody")
    h3: float = Field(default=0.0, description="H3: wheelset-pair lateral vs truck")


class Steering(SpecModel):
    """Forced-steering linkages of the generic truck (Section 2.2.4, Table 2.2, App. A).

    ``prototype`` selects where ``curvature_gain`` G acts (Table 2.2): S -> G1, L -> G2
    (with the secondary gain G3 of App. A.2), U -> G4; ``generic`` uses ``gains`` as given.
    """

    prototype: Literal["none", "S", "L", "U", "generic"] = Field(
        default="none", description="Forced-steering prototype of Fig. 2.7, or none"
    )
    curvature_gain: float = Field(default=0.0, description="G, curvature steering gain")
    secondary_gain: InverseLength = Field(
        default=0.0, description="G3 of the L prototype (App. A eq. A-33), 1/m"
    )
    cant_deficiency_gain: float = Field(default=0.0, description="H, cant-deficiency gain")
    wheelset_truck_bending_stiffness: RotStiffness = Field(
        default=0.0, ge=0, description="k_b3, wheelset-to-truck bending stiffness, N·m/rad"
    )
    wheelset_truck_shear_stiffness: Stiffness = Field(
        default=0.0, ge=0, description="k_s3, wheelset-to-truck shear stiffness, N/m"
    )
    gains: GenericGains = Field(
        default_factory=GenericGains, description="Explicit gains, used when prototype=generic"
    )

    def effective_gains(self) -> GenericGains:
        """Gains G1..G6, H1..H3 of eqs. (2-12), (2-13) implied by the prototype."""
        if self.prototype == "generic":
            return self.gains
        if self.prototype == "none":
            return GenericGains()
        slot = {"S": "g1", "L": "g2", "U": "g4"}[self.prototype]
        values = {slot: self.curvature_gain, "h1": self.cant_deficiency_gain}
        if self.prototype == "L":
            values["g3"] = self.secondary_gain
        return GenericGains(**values)


class CreepCoefficients(SpecModel):
    """Kalker linear creep coefficients of one contact patch at the nominal load."""

    f11: Force = Field(gt=0, description="f11, lateral creep coefficient, N")
    f12: ForceLength = Field(description="f12, lateral/spin creep coefficient, N·m")
    f22: ForceArea = Field(ge=0, description="f22, spin creep coefficient, N·m²")
    f33: Force = Field(gt=0, description="f33, longitudinal creep coefficient, N")


class PatchCoefficients(Protocol):
    """Any spec group holding a patch's f11, f12, f22."""

    @property
    def f11(self) -> float: ...

    @property
    def f12(self) -> float: ...

    @property
    def f22(self) -> float: ...


def check_creep_law(law: str, *patches: PatchCoefficients | None) -> None:
    """ValueError naming ``creep_law`` if FASTSIM or Polach is chosen on coefficients that
    hold no contact ellipse (``solver.creep.compiled.check_recoverable``)."""
    if law not in ("fastsim", "polach"):
        return
    for patch in patches:
        if patch is None:
            continue
        try:
            check_recoverable(patch.f11, patch.f12, patch.f22)
        except ValueError as exc:
            raise ValueError(f"creep_law {law!r}: {exc}") from None


LinearTerms = Literal["mit-app-c", "full"]
"""Which linear wheel/rail terms the stability models carry (``solver.stability.wheelrail``)."""

LinearTermsChoice = Annotated[LinearTerms, Field(
    description=("Linear wheel/rail terms of the stability models: 'mit-app-c' the MIT "
                 "report's App. C approximations (constant wheel loads, no roll rate in "
                 "the lateral creepage, creep coefficients not at the patch load); 'full' adds "
                 "the roll-rate creepage, the load transfer of the wheelset's roll balance, "
                 "the patch-load creep coefficients and the contact-point lever of the yaw "
                 "moment (docs/validation.md, \"Full linear wheel/rail terms\")"))]
"""The ``linear_terms`` field of every wheel/rail spec (default "mit-app-c" there)."""

CreepLawChoice = Annotated[CreepLawName, Field(
    description=("Creep law of curving and the nonlinear models: 'mit-heuristic' (MIT App. G "
                 "saturation, the default), 'kalker-linear' (unsaturated), 'fastsim' "
                 "(Kalker 1982) or 'polach' (Polach 1999); FASTSIM and Polach use the "
                 "contact ellipse recovered from f11, f12, f22 (docs/validation.md, "
                 "\"Creep law of the curving and nonlinear models\")"))]
"""The ``creep_law`` field of every wheel/rail spec (default "mit-heuristic" there)."""


class WheelRail(SpecModel):
    """Wheel/rail interaction: linearised geometry and creep (Table 2.3, App. C.2, G)."""

    conicity: Dimensionless = Field(gt=0, lt=1, description="λ, effective conicity")
    conicity_amplitude: Length | None = Field(
        default=None, gt=0,
        description=("If set, the linear models use the EN 15302 equivalent conicity of "
                     "wheel_profile/rail_profile at this wheelset amplitude (m) instead of "
                     "`conicity`"),
    )
    contact_angle: Angle = Field(ge=0, lt=1.5, description="δ0, centred contact angle, rad")
    contact_angle_difference: Dimensionless = Field(
        description="Δ, contact-angle difference coefficient: (δL-δR)/2 = Δ·y/a (C-3)"
    )
    roll_coefficient: Dimensionless = Field(
        description="σ, wheelset roll coefficient: φ = σ·y/a (C-5)"
    )
    friction_coefficient: Dimensionless = Field(
        gt=0, le=1.5, description="μ, wheel/rail coefficient of friction"
    )
    creep_fraction: Dimensionless = Field(
        gt=0, le=2, description="Multiplier on full Kalker coefficients (0.5 = the report's)"
    )
    nominal_normal_load: Force = Field(
        gt=0, description="Contact-patch normal load at which the coefficients are given, N"
    )
    creep_coefficient_source: Literal["table", "hertz"] = Field(
        default="table",
        description=("Curving: 'table' uses `tread`/`flange` below for every patch (MIT "
                     "Table 2.3); 'hertz' computes each patch's from its Hertz ellipse"),
    )
    linear_terms: LinearTermsChoice = "mit-app-c"
    creep_law: CreepLawChoice = "mit-heuristic"
    tread: CreepCoefficients = Field(description="Full-Kalker coefficients, tread patch")
    flange: CreepCoefficients = Field(description="Full-Kalker coefficients, flange patch")
    rail_lateral_stiffness: Stiffness | None = Field(
        default=None, gt=0,
        description="Lateral stiffness of each rail for curving (F-10, F-11), N/m; null = rigid",
    )
    wheel_profile: str | None = Field(default=None, description="Wheel profile name or file")
    rail_profile: str | None = Field(default=None, description="Rail profile name or file")
    geometry: Geometry | None = Field(
        default=None, discriminator="source",
        description=("Constraint functions for curving and, with `linear_from_geometry`, the "
                     "linear coefficients: a profile pair {source: profiles, wheel, rail} or "
                     "a contact table {source: table, file | columns}; null = the "
                     "wheel_profile/rail_profile pair"),
    )
    linear_from_geometry: bool = Field(
        default=False,
        description=("Linear models take λ, δ0, Δ, σ from the geometry's centre (slopes at "
                     "y = 0, docs/validation.md) instead of the fields above"),
    )

    @model_validator(mode="after")
    def _one_geometry(self) -> WheelRail:
        if self.geometry is not None and (self.wheel_profile or self.rail_profile):
            raise ValueError("give wheel_rail.geometry or wheel_rail.wheel_profile/"
                             "rail_profile, not both")
        check_creep_law(self.creep_law, self.tread, self.flange)
        return self

    def constraint_table(self) -> ConstraintTable:
        """The constraint functions: ``geometry``, or the wheel_profile/rail_profile pair.
        Raises SpecError naming the field if there is none or a profile is unknown."""
        if self.geometry is not None:
            try:
                return self.geometry.table()
            except ValueError as exc:
                raise SpecError([("wheel_rail.geometry", str(exc))]) from None
        if not self.wheel_profile or not self.rail_profile:
            raise SpecError([("wheel_rail.wheel_profile",
                              "needs wheel and rail profiles or wheel_rail.geometry")])
        try:
            return pair_constraints(self.wheel_profile, self.rail_profile)
        except KeyError as exc:
            raise SpecError([("wheel_rail.wheel_profile", str(exc).strip("'\""))]) from None

    @field_validator("wheel_profile", "rail_profile")
    @classmethod
    def _profile_known(cls, value: str | None, info: ValidationInfo) -> str | None:
        """A built-in profile of the right kind, or a readable profile file."""
        kind = "wheel" if info.field_name == "wheel_profile" else "rail"
        return None if value is None else check_profile(value, kind)


class VehicleSpec(SpecModel):
    """A two-truck vehicle with generic trucks (conventional, self- or forced-steered)."""

    kind: Literal["generic-truck"] = Field(
        default="generic-truck", description="Spec family: the MIT generic-truck vehicle"
    )
    name: str = Field(default="custom", description="Label of the vehicle")
    description: str = Field(default="", description="Free text, e.g. the source")
    carbody: Carbody
    truck: Truck
    wheelset: Wheelset
    primary: PrimarySuspension
    secondary: SecondarySuspension
    interaxle: Interaxle = Field(default_factory=Interaxle)
    steering: Steering = Field(default_factory=Steering)
    wheel_rail: WheelRail

    damping_pairs: ClassVar[dict[str, str]] = {
        "primary.longitudinal_stiffness": "primary.longitudinal_damping",
        "primary.lateral_stiffness": "primary.lateral_damping",
        "primary.vertical_stiffness": "primary.vertical_damping",
        "secondary.lateral_stiffness": "secondary.lateral_damping",
        "secondary.vertical_stiffness": "secondary.vertical_damping",
        "secondary.yaw_stiffness": "secondary.yaw_damping",
        "interaxle.bending_stiffness": "interaxle.bending_damping",
        "interaxle.shear_stiffness": "interaxle.shear_damping",
    }

    @model_validator(mode="after")
    def _geometry_consistent(self) -> VehicleSpec:
        check_trucks_fit(self.truck.half_wheelbase, self.carbody.truck_center_half_distance)
        return self

    @property
    def vehicle_mass(self) -> float:
        """Total mass: carbody + payload + 2 trucks + 4 wheelsets, kg."""
        return (
            self.carbody.mass
            + self.carbody.payload_mass
            + 2 * self.truck.mass
            + 4 * self.wheelset.mass
        )

    @property
    def axle_load(self) -> float:
        """N: vertical load of one wheelset on the rails, vehicle weight / 4, N."""
        return self.vehicle_mass * GRAVITY / 4
