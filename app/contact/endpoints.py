"""Routes of /contact: contact report of a wheelset on a track (issues 4 and 11).

Synchronous (one contact table, ~0.2-0.5 s): the equivalent conicity as EN 15302 defines it
at the requested amplitudes, the equilibrium offset, the contact at equilibrium and the
start of flange contact.

- ``GET /contact/{wheel}/{rail}``: built-in profiles by name.
- ``POST /contact``: the wheelset in the body: each of the four profiles (left/right wheel
  and rail) a built-in name, an inline point list or the text of a profile file
  (SIMPACK, CSV, MiniProf; size-limited); or a Δr(y) table instead of profiles. Uploaded
  profiles are parsed from the body in memory and never touch the server's file system.
"""

from __future__ import annotations

from typing import TYPE_CHECKING, Annotated, Literal

import numpy as np
from fastapi import APIRouter, Query, Request
from pydantic import BaseModel, ConfigDict, Field, model_validator

from app.api.compute import compute_pool
from app.api.problems import SERVER_ERRORS, responses
from app.api.quantities import BoundedQuantity
from app.contact.forces import ContactForcesReport, ForcesRequest, with_forces
from app.errors import InvalidInput, NotFound
from solver.contact import library
from solver.contact.delta_r import checked_points, parse_delta_r_csv
from solver.contact.geometry import TrackLayout
from solver.contact.library import STANDARD_GAUGE
from solver.contact.profiles import Kind, Profile, validated
from solver.contact.report import (
    DEFAULT_AMPLITUDES,
    GRID_STEP,
    ContactReport,
    Wheelset,
    contact_report,
    delta_r_report,
    table_report,
)
from solver.units import to_si

router = APIRouter(prefix="/contact", tags=["contact"], responses=SERVER_ERRORS)
GAUGE_RANGE = (1.40, 1.47)
"""Gauges (m) around standard gauge for which the built-in profiles are laid out."""
MAX_PROFILE_CHARACTERS = 60_000
"""Largest profile file text or Δr CSV accepted in a body (characters): four times the
benchmark S1002 file (14,500), and small enough that one such field, even JSON-escaped,
stays under the body limit (RAILDYN_MAX_BODY_BYTES, 1 MB by default)."""
MAX_POINTS = 5_000
"""Largest inline point list (points)."""

FiniteFloat = Annotated[float, Field(allow_inf_nan=False)]
Point = tuple[FiniteFloat, FiniteFloat]

MIN_AMPLITUDE = GRID_STEP
"""Smallest amplitude, m: one node spacing of the contact table (EN 15302 asks for 1-6 mm)."""
# to mypy each is the float it validates to (BoundedQuantity builds an Annotated type at
# run time, as solver.spec.quantities does)
if TYPE_CHECKING:
    Amplitude = float
    Gauge = float
    Inclination = float
    GaugeDepth = float
    BackToBack = float
    DiameterDifference = float
else:
    Amplitude = BoundedQuantity("m", minimum=MIN_AMPLITUDE, maximum=0.05,
                                what="a wheelset amplitude (0.1 mm to 50 mm)")
    Gauge = BoundedQuantity("m", minimum=GAUGE_RANGE[0], maximum=GAUGE_RANGE[1],
                            what="the gauges the built-in profiles are laid out for")
    Inclination = BoundedQuantity(
        "rad", minimum=-0.1, maximum=0.1,
        what="a rail inclination (track standards use 1/20 to 1/40, i.e. 0.05 to 0.025 rad)")
    GaugeDepth = BoundedQuantity(
        "m", exclusive_minimum=0.0, maximum=0.03,
        what="a gauge point below the rail top (EN 13848: 14 mm; AAR: 5/8 in)")
    BackToBack = BoundedQuantity(
        "m", minimum=1.30, maximum=1.42,
        what="a back-to-back distance near standard gauge (EN 13260: 1357-1363 mm)")
    DiameterDifference = BoundedQuantity(
        "m", minimum=-0.02, maximum=0.02,
        what="a left-right wheel diameter difference on one axle (at most 20 mm)")


class ProfileInput(BaseModel):
    """One profile: inline points (y towards the field side, z up) or a file's text."""

    model_config = ConfigDict(extra="forbid")

    format: Literal["points", "simpack", "csv", "miniprof"] = Field(
        description="points: `points` below; simpack (.prw/.prr), csv (y, z in mm, z up) or "
                    "miniprof (.whl/.ban): the file's text in `text`")
    points: list[Point] | None = Field(
        default=None, max_length=MAX_POINTS,
        description="(y, z) pairs in `unit`, y towards the field side, z up; for a wheel the "
                    "origin (0, 0) is where the rolling radius is the nominal radius")
    unit: str = Field(default="mm", description="Length unit of `points`")
    text: str | None = Field(default=None, max_length=MAX_PROFILE_CHARACTERS,
                             description="The profile file's content")
    name: str = Field(default="upload", max_length=80, description="Label for messages")

    @model_validator(mode="after")
    def _one_source(self) -> ProfileInput:
        if (self.format == "points") != (self.points is not None) or (
                self.format != "points") != (self.text is not None):
            raise ValueError("format 'points' takes `points`; a file format takes `text`")
        return self


class DeltaRInput(BaseModel):
    """A rolling radius difference table Δr(y) = r_L - r_R: points or a CSV's text."""

    model_config = ConfigDict(extra="forbid")

    points: list[Point] | None = Field(
        default=None, max_length=MAX_POINTS,
        description="(y, Δr) pairs in `unit`, y increasing; a jump is two points at one y")
    csv: str | None = Field(default=None, max_length=MAX_PROFILE_CHARACTERS,
                            description="CSV text of y, Δr columns in `unit`")
    unit: str = Field(default="mm", description="Length unit of the table")

    @model_validator(mode="after")
    def _one_source(self) -> DeltaRInput:
        if (self.points is None) == (self.csv is None):
            raise ValueError("give exactly one of `points` and `csv`")
        return self


ProfileField = str | ProfileInput


class ContactRequest(BaseModel):
    """A wheelset on a track, or its Δr table. Lengths are numbers in m or unit strings."""

    model_config = ConfigDict(extra="forbid")

    wheel: ProfileField | None = Field(
        default=None, description="Left wheel (and right unless given): a built-in name or "
                                  "a profile")
    rail: ProfileField | None = Field(default=None, description="Left rail (and right)")
    wheel_right: ProfileField | None = Field(default=None, description="Right wheel")
    rail_right: ProfileField | None = Field(default=None, description="Right rail")
    delta_r: DeltaRInput | None = Field(
        default=None, description="Δr(y) instead of profiles (then no layout fields)")
    amplitude: list[Amplitude] | None = Field(
        default=None, max_length=200,
        description="Wheelset amplitudes for the equivalent conicity (default 1-6 mm), each "
                    f"at least {MIN_AMPLITUDE * 1e3:g} mm (one step of the contact table)")
    gauge: Gauge = Field(default=STANDARD_GAUGE, description="Track gauge, m (1.435)")
    inclination: Inclination | None = Field(
        default=None, description="Rail inclination, rad (default: the rail's; files 0)")
    gauge_depth: GaugeDepth | None = Field(
        default=None, description="Gauge point below the rail top (default: the rail's)")
    back_to_back: BackToBack | None = Field(
        default=None, description="Back-to-back distance (default 1360 mm for S1002/files)")
    wheel_diameter_difference: DiameterDifference = Field(
        default=0.0, description="Left minus right wheel diameter, m")
    include_functions: bool = Field(default=False, description="Include the contact table")
    forces: ForcesRequest | None = Field(
        default=None, description="Also the creep forces at one position (profiles only)")

    @model_validator(mode="after")
    def _profiles_or_delta_r(self) -> ContactRequest:
        if self.delta_r is None and (self.wheel is None or self.rail is None):
            raise ValueError("give `wheel` and `rail` (profiles) or `delta_r`")
        if self.delta_r is not None and any(
                v is not None for v in (self.wheel, self.rail, self.wheel_right,
                                        self.rail_right)):
            raise ValueError("`delta_r` replaces the profiles; give one or the other")
        if self.delta_r is not None and self.forces is not None:
            raise ValueError("`forces` needs profiles, not `delta_r`")
        return self


@router.get("/{wheel}/{rail}", responses=responses(401, 404, 422, 503))
async def get_contact(
    wheel: str, rail: str, request: Request,
    amplitude: Annotated[list[Amplitude] | None, Query(
        description="Wheelset amplitudes for the equivalent conicity, m or with units "
                    "(\"3 mm\"); repeat the parameter for several (default 1-6 mm). Each "
                    "must also fit in the pair's contact table (its largest_amplitude, "
                    "about 6-12 mm), else 422 naming the range")] = None,
    gauge: Annotated[Gauge, Query(description="Track gauge, with units")] = STANDARD_GAUGE,
) -> ContactReport:
    """Contact report of the built-in pair WHEEL/RAIL (e.g. s1002/uic60, aar-1-20-new/worn-rail)."""
    known = library.names()
    if wheel not in known["wheel"]:
        raise NotFound("wheel profile", wheel)
    if rail not in known["rail"]:
        raise NotFound("rail profile", rail)
    try:
        return await compute_pool(request).run(
            contact_report, f"{wheel}/{rail}", amplitudes=_amplitudes(amplitude), gauge=gauge)
    except ValueError as exc:
        raise InvalidInput([("amplitude", str(exc))]) from None


@router.post("", responses=responses(400, 401, 413, 422, 503))
async def post_contact(body: ContactRequest, request: Request) -> ContactForcesReport:
    """Contact report of the wheelset in the body (profiles by name, points or file text),
    or the conicity part of it for a Δr table; with `forces`, also the creep forces of the
    wheelset at that position, patch by patch. Computed in the server's bounded pool of
    synchronous work: 503 with Retry-After when it is full."""
    return await compute_pool(request).run(_report, body)


def _report(request: ContactRequest) -> ContactForcesReport:
    amplitudes = _amplitudes(request.amplitude)
    if request.delta_r is not None:
        y, delta_r = _delta_r(request.delta_r)
        try:
            return with_forces(delta_r_report(y, delta_r, amplitudes=amplitudes), None, None)
        except ValueError as exc:
            raise InvalidInput([("amplitude", str(exc))]) from None
    names, profiles = {}, {}
    for field in ("wheel", "rail", "wheel_right", "rail_right"):
        value = getattr(request, field)
        if value is not None:
            names[field], profiles[field] = _profile(value, field)
    layout = _layout(request, names)
    wheelset = Wheelset(profiles["wheel"], profiles["rail"], profiles.get("wheel_right"),
                        profiles.get("rail_right"))
    try:
        table = wheelset.table(layout)
    except ValueError as exc:
        raise InvalidInput([("(root)", str(exc))]) from None
    all_names = (names["wheel"], names["rail"], names.get("wheel_right", names["wheel"]),
                 names.get("rail_right", names["rail"]))
    try:
        report = table_report(table, all_names, amplitudes=amplitudes,
                              include_functions=request.include_functions)
    except ValueError as exc:
        raise InvalidInput([("amplitude", str(exc))]) from None
    return with_forces(report, table, request.forces)


def _amplitudes(values: list[float] | None) -> tuple[float, ...]:
    return tuple(values) if values else DEFAULT_AMPLITUDES


def _profile(value: ProfileField, field: str) -> tuple[str, Profile]:
    """(label, profile) of a body field; built-in names only, never paths."""
    kind: Kind = "wheel" if field.startswith("wheel") else "rail"
    if isinstance(value, str):
        if value not in library.names()[kind]:
            message = f"unknown built-in {kind} {value!r}; built-in: {library.names()[kind]}"
            raise InvalidInput([(f"{field}", message)])
        return value, library.profile(value)
    label = f"{value.name} ({field})"
    try:
        if value.format == "points":
            scale = to_si(f"1 {value.unit}", "m")
            points = np.asarray(value.points, dtype=float).reshape(-1, 2) * scale
            labels = [f"point {i + 1}" for i in range(points.shape[0])]
            return label, validated(points[:, 0], points[:, 1], labels, kind=kind, name=label)
        return label, library.parse_profile(value.text or "", value.format, kind, name=label)
    except ValueError as exc:
        raise InvalidInput([(f"{field}", str(exc))]) from None


def _delta_r(value: DeltaRInput) -> tuple[np.ndarray, np.ndarray]:
    try:
        scale = to_si(f"1 {value.unit}", "m")
        if value.csv is not None:
            return parse_delta_r_csv(value.csv, name="delta_r.csv", unit=scale)
        points = np.asarray(value.points, dtype=float).reshape(-1, 2) * scale
        checked_points(points[:, 0], points[:, 1], name="delta_r.points")
        return points[:, 0], points[:, 1]
    except ValueError as exc:
        raise InvalidInput([("delta_r", str(exc))]) from None


def _layout(request: ContactRequest, names: dict[str, str]) -> TrackLayout:
    """Track layout: defaults from the left wheel and rail when they are built-in (uploads
    take the file defaults of ``solver.contact.library``), then the body's values."""
    builtin = library.names()
    wheel = names["wheel"] if names["wheel"] in builtin["wheel"] else ""
    rail = names["rail"] if names["rail"] in builtin["rail"] else ""
    try:
        return library.layout(wheel, rail, gauge=request.gauge,
                              inclination=request.inclination,
                              gauge_depth=request.gauge_depth,
                              back_to_back=request.back_to_back,
                              wheel_diameter_difference=request.wheel_diameter_difference)
    except ValueError as exc:
        raise InvalidInput([("back_to_back", str(exc))]) from None
