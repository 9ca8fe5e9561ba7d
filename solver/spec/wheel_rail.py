"""Wheel/rail inputs of the linear models shared by the vehicle families.

The linear wheel/rail forces (``solver.stability.wheelrail``, MIT report App. C.2, C.3) need
the contact geometry, Kalker's tread coefficients and the axle load; every family that
carries :class:`LinearWheelRail` (or the MIT ``WheelRail``), a ``Wheelset`` and an
``axle_load`` can use them (:class:`WheelRailVehicle`). Field names are those of the MIT
vehicle, so ``wheel_rail.conicity`` and ``wheel_rail.tread.f11`` mean the same everywhere.
"""

from __future__ import annotations

from typing import Protocol

from pydantic import Field, model_validator

from solver.spec.base import SpecModel
from solver.spec.quantities import Angle, Dimensionless, Force, Length
from solver.spec.vehicle import (
    CreepCoefficients,
    CreepLawChoice,
    LinearTermsChoice,
    WheelRail,
    Wheelset,
    check_creep_law,
)


class LinearWheelRail(SpecModel):
    """Linearised wheel/rail geometry and tread creep (App. C.2, G); no flange, no curving."""

    conicity: Dimensionless = Field(gt=0, lt=1, description="λ, effective conicity (7.5b)")
    conicity_amplitude: Length | None = Field(
        default=None, gt=0,
        description=("If set, use the EN 15302 equivalent conicity of wheel_profile/"
                     "rail_profile at this wheelset amplitude (m) instead of `conicity`"),
    )
    contact_angle: Angle = Field(ge=0, lt=1.5, description="δ0, centred contact angle, rad")
    contact_angle_difference: Dimensionless = Field(
        description="Δ, contact-angle difference coefficient: (δL-δR)/2 = Δ·y/a (C-3); "
                    "the contact-slope parameter ε of Garg & Dukkipati (7.5a) times a"
    )
    roll_coefficient: Dimensionless = Field(
        description="σ, wheelset roll coefficient: φ = σ·y/a (C-5)"
    )
    creep_fraction: Dimensionless = Field(
        gt=0, le=2, description="Multiplier on full Kalker coefficients (0.5 = the MIT report's)"
    )
    nominal_normal_load: Force = Field(
        gt=0, description="Contact-patch normal load at which the coefficients are given, N"
    )
    linear_terms: LinearTermsChoice = "mit-app-c"
    creep_law: CreepLawChoice = "mit-heuristic"
    tread: CreepCoefficients = Field(description="Full-Kalker coefficients, tread patch")
    wheel_profile: str | None = Field(default=None, description="Wheel profile name or file")
    rail_profile: str | None = Field(default=None, description="Rail profile name or file")

    @model_validator(mode="after")
    def _ellipse_for_the_law(self) -> LinearWheelRail:
        check_creep_law(self.creep_law, self.tread)
        return self


class WheelRailVehicle(Protocol):
    """What the linear wheel/rail blocks read from a spec."""

    @property
    def wheel_rail(self) -> LinearWheelRail | WheelRail: ...

    @property
    def wheelset(self) -> Wheelset: ...

    @property
    def axle_load(self) -> float: ...
