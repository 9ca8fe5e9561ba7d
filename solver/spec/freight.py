"""Spec of a freight wagon on two three-piece bogies (Kanoje, Sharma, Harsha 2017).

Source: seed 001, Sections 2-5 and Table 1 (after Anant Mohan's formulation). All values SI;
strings with units are accepted. Element counts follow the paper's equations: primary springs
per axlebox (the "2 K_PY" of Section 4 = two per wheelset), secondary lateral and vertical
springs per side ("2 K_SY" = two per bogie), secondary yaw spring/damper and centre-plate
friction per bogie. Every reading of the OCR text is listed in docs/validation.md
("Nonlinear hunting of the freight wagon").
"""

from __future__ import annotations

from typing import ClassVar, Literal

from pydantic import Field, model_validator

from solver.contact import two_zone
from solver.contact.two_zone import TwoZoneProfile
from solver.spec.base import SpecModel
from solver.spec.geometry import Geometry
from solver.spec.quantities import (
    Angle,
    Damping,
    Dimensionless,
    Force,
    ForceArea,
    ForceLength,
    Inertia,
    Length,
    Mass,
    RotDamping,
    RotStiffness,
    Stiffness,
    Torque,
)
from solver.spec.vehicle import CreepLawChoice, check_creep_law


class FreightCarbody(SpecModel):
    """Carbody: lateral, yaw and roll degrees of freedom (Section 5)."""

    mass: Mass = Field(gt=0, description="m_C, carbody mass, kg")
    roll_inertia: Inertia = Field(gt=0, description="I_CX, roll moment of inertia, kg·m²")
    yaw_inertia: Inertia = Field(gt=0, description="I_CZ, yaw moment of inertia, kg·m²")
    truck_center_half_distance: Length = Field(
        gt=0, description="l_s, carbody c.g. to either bogie centre, m"
    )
    cg_height_above_secondary: Length = Field(
        ge=0, description="h_CS, carbody c.g. above the secondary lateral springs, m"
    )


class Bolster(SpecModel):
    """Bolster: yaw only (Section 4, eqs. 5-6); its lateral motion is not a DOF of the paper."""

    yaw_inertia: Inertia = Field(gt=0, description="I_BZ, yaw moment of inertia, kg·m²")


class SideFrames(SpecModel):
    """Truck frame (the side-frame pair) of a three-piece bogie: lateral and yaw (Section 4)."""

    mass: Mass = Field(gt=0, description="m_F, truck frame mass, kg")
    yaw_inertia: Inertia = Field(gt=0, description="I_FZ, yaw moment of inertia, kg·m²")
    half_wheelbase: Length = Field(gt=0, description="b, half the bogie wheelbase, m")


class FreightWheelset(SpecModel):
    """Wheelset: lateral and yaw DOF; roll follows from the contact geometry (Section 2)."""

    mass: Mass = Field(gt=0, description="m_W, wheelset mass, kg")
    spin_inertia: Inertia = Field(gt=0, description="I_WY, spin (pitch) inertia, kg·m²")
    yaw_inertia: Inertia = Field(gt=0, description="I_WZ, yaw moment of inertia, kg·m²")
    rolling_radius: Length = Field(gt=0, description="r_0, centred rolling radius, m")
    contact_half_distance: Length = Field(
        gt=0, description="a, half the lateral distance between the contact points, m"
    )
    axle_load: Force = Field(
        gt=0, description="N, vertical load of one wheelset on the rails (both wheels), N"
    )


class FreightPrimary(SpecModel):
    """Primary suspension, per axlebox (2 per wheelset, Section 4)."""

    longitudinal_stiffness: Stiffness = Field(ge=0, description="K_PX per axlebox, N/m")
    lateral_stiffness: Stiffness = Field(ge=0, description="K_PY per axlebox, N/m")
    longitudinal_damping: Damping = Field(ge=0, description="C_PX per axlebox, N·s/m")
    lateral_damping: Damping = Field(ge=0, description="C_PY per axlebox, N·s/m")
    half_spacing: Length = Field(
        gt=0, description="d_p, half the lateral spacing of the primary springs, m"
    )


class FreightSecondary(SpecModel):
    """Secondary suspension and centre-plate friction, per bogie (Sections 4-5)."""

    lateral_stiffness: Stiffness = Field(ge=0, description="K_SY per side (2 per bogie), N/m")
    lateral_damping: Damping = Field(ge=0, description="C_SY per side, N·s/m")
    vertical_stiffness: Stiffness = Field(ge=0, description="K_SZ per side, N/m")
    vertical_damping: Damping = Field(ge=0, description="C_SZ per side, N·s/m")
    half_spacing: Length = Field(
        gt=0, description="d_s, half the lateral spacing of the secondary vertical springs, m"
    )
    yaw_stiffness: RotStiffness = Field(
        ge=0, description="K_Sψ, bolster-carbody yaw stiffness per bogie, N·m/rad"
    )
    yaw_damping: RotDamping = Field(
        ge=0, description="C_Sψ, bolster-carbody yaw damping per bogie, N·m·s/rad"
    )
    yaw_breakaway_torque: Torque = Field(
        ge=0, description="T_0, centre-plate (truck frame-bolster) breakaway torque, N·m"
    )
    yaw_friction_viscous_band: RotDamping = Field(
        ge=0, description="C_0, slope of the viscous band of the centre-plate friction, N·m·s/rad"
    )


class FreightCreep(SpecModel):
    """Kalker linear creep coefficients of the tread patch at the nominal normal load."""

    f11: Force = Field(ge=0, description="f11, lateral creep coefficient, N")
    f12: ForceLength = Field(description="f12, lateral/spin creep coefficient, N·m")
    f22: ForceArea = Field(ge=0, description="f22, spin creep coefficient, N·m²")
    f33: Force = Field(ge=0, description="f33, longitudinal creep coefficient, N")


class FreightWheelRail(SpecModel):
    """Idealised wheel/rail contact of Sections 2, 3.1 and 3.4-3.7."""

    conicity: Dimensionless = Field(
        gt=0, lt=1, description="λ, tread conicity (from `geometry` when that is given)")
    flange_clearance: Length = Field(
        gt=0, description="y_FC, flange clearance, m (from `geometry` when that is given)")
    flange_tolerance: Length = Field(
        gt=0,
        description="y_FCTOL, lateral travel of the two-point (tread + flange) region: the "
        "rail deflection beyond which the wheel is taken to climb the flange, m",
    )
    flange_contact_angle: Angle = Field(
        gt=0, lt=1.5,
        description="δ_F, contact angle of the flange patch, rad (from `geometry` when given)"
    )
    geometry: Geometry | None = Field(
        default=None, discriminator="source",
        description=("Constraint functions (a profile pair or a contact table) that the "
                     "two-zone profile is measured on: λ and δ_T at the centre, y_FC where "
                     "the flange touches, δ_F and r_F there; they replace conicity, "
                     "flange_clearance, flange_contact_angle and the idealised δ_T, r_F; "
                     "null = the idealised profile of those fields"),
    )
    friction_coefficient: Dimensionless = Field(gt=0, description="μ, wheel-rail friction")
    creep_fraction: Dimensionless = Field(
        default=1.0, ge=0, description="Multiplier on the creep coefficients (1 = as given)"
    )
    nominal_normal_load: Force = Field(
        gt=0, description="F_N*, patch normal load at which the creep coefficients apply, N"
    )
    creep_law: CreepLawChoice = Field(
        default="mit-heuristic",
        description="Creep law of the nonlinear wagon model (the choices of every wheel/rail "
                    "spec's creep_law; docs/validation.md, \"Creep law of the curving and "
                    "nonlinear models\")")
    creep: FreightCreep

    @model_validator(mode="after")
    def _ellipse_for_the_law(self) -> FreightWheelRail:
        check_creep_law(self.creep_law, self.creep)
        return self

    def two_zone_profile(self, wheelset: FreightWheelset) -> TwoZoneProfile:
        """λ, δ_T, y_FC, δ_F, r_F of the model's wheel: measured on ``geometry`` when it is
        given, the paper's idealisation of the fields otherwise (solver.contact.two_zone)."""
        if self.geometry is None:
            return two_zone.from_parameters(self.conicity, self.flange_clearance,
                                            self.flange_contact_angle,
                                            wheelset.rolling_radius, self.flange_tolerance)
        return two_zone.from_table(self.geometry.table(), wheelset.rolling_radius,
                                   wheelset.contact_half_distance)


class Rail(SpecModel):
    """Massless laterally flexible rail, one per wheel (Section 3): C ẏ + K y = −F."""

    lateral_stiffness: Stiffness = Field(gt=0, description="K_RAIL, effective stiffness, N/m")
    lateral_damping: Damping = Field(
        ge=0, description="C_RAIL, effective damping (0 = quasi-static rail), N·s/m"
    )


class FreightWagonSpec(SpecModel):
    """A wagon: carbody, two three-piece bogies (frame + bolster), four wheelsets, flexible
    rails: the rigid-frame configuration of the three-piece freight family (``truck_frame``
    ``"rigid"``, the default, so that a spec of the family without it is this one)."""

    kind: Literal["three-piece-freight"] = Field(
        default="three-piece-freight",
        description="Spec family: freight car on three-piece trucks (solver.families)")
    truck_frame: Literal["rigid"] = Field(
        default="rigid",
        description="Configuration of the three-piece family: rigid truck frames (each "
                    "side-frame pair one body, lateral and yaw; Kanoje et al.), the default")
    name: str = Field(default="custom", description="Label of the wagon")
    description: str = Field(default="", description="Free text, e.g. the source")
    carbody: FreightCarbody
    bolster: Bolster
    truck: SideFrames
    wheelset: FreightWheelset
    primary: FreightPrimary
    secondary: FreightSecondary
    wheel_rail: FreightWheelRail
    rail: Rail

    damping_pairs: ClassVar[dict[str, str]] = {
        "primary.longitudinal_stiffness": "primary.longitudinal_damping",
        "primary.lateral_stiffness": "primary.lateral_damping",
        "secondary.lateral_stiffness": "secondary.lateral_damping",
        "secondary.vertical_stiffness": "secondary.vertical_damping",
        "secondary.yaw_stiffness": "secondary.yaw_damping",
        "rail.lateral_stiffness": "rail.lateral_damping",
    }

    @property
    def axle_load(self) -> float:
        """N on the rails per wheelset, N: ``wheelset.axle_load`` (Table 1's, as given)."""
        return self.wheelset.axle_load

    @model_validator(mode="after")
    def _geometry_consistent(self) -> FreightWagonSpec:
        if self.truck.half_wheelbase >= self.carbody.truck_center_half_distance:
            raise ValueError(
                "truck.half_wheelbase must be smaller than carbody.truck_center_half_distance"
            )
        try:
            self.wheel_rail.two_zone_profile(self.wheelset)
        except ValueError as exc:
            raise ValueError(f"wheel_rail.geometry: {exc}") from None
        return self
