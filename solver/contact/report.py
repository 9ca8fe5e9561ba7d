"""Contact report of a wheelset on a track: what engineers quote for it (result object, SI).

``contact_report('s1002/uic60')`` tabulates the pair's contact functions
(``solver.contact.geometry``) and returns the equivalent conicity as EN 15302 defines it
(``solver.contact.conicity``, with the harmonic linearisation alongside) at several
amplitudes, the equilibrium offset, the nominal conicity, the contact at equilibrium and how
flange contact begins. Wheelsets may carry different left and right wheels, run on different
left and right rails and have different wheel diameters. ``delta_r_report`` gives the
conicity part of the same report for a measured Δr(y) table. ``raildyn contact`` and
``raildyn conicity`` print them; ``POST /contact`` answers them.
"""

from __future__ import annotations

from dataclasses import dataclass
from functools import lru_cache
from typing import Literal

import numpy as np
from numpy.typing import ArrayLike
from pydantic import BaseModel, Field

from solver.contact import library
from solver.contact.conicity import (
    equilibrium_offset,
    equivalent_conicity_from_delta_r,
    kinematic_oscillation,
    largest_amplitude,
    nominal_conicity,
    nominal_conicity_from_delta_r,
)
from solver.contact.geometry import LEFT, RIGHT, ContactTable, TrackLayout, contact_table
from solver.contact.profiles import Profile

DEFAULT_AMPLITUDES = (0.001, 0.002, 0.003, 0.004, 0.005, 0.006)
"""Wheelset amplitudes (m) at which the equivalent conicity is reported; EN 15302 engineers
usually quote 3 mm."""
DEFAULT_Y_MAX = 0.012
"""Half-width of the tabulated lateral displacements (m)."""
DEFAULT_NODES = 241
"""Nodes of the contact table (0.1 mm apart over ±12 mm)."""
GRID_STEP = 1.0e-4
"""Spacing of the tabulated lateral displacements (m), as in the curving tables."""


def grid_nodes(y_max: float) -> int:
    """Nodes of a table over ±``y_max`` every ``GRID_STEP`` (odd: y = 0 is a node); with
    y_max = 15 mm it is the grid curving tabulates the built-in pairs on."""
    return 2 * round(y_max / GRID_STEP) + 1


class EquivalentConicity(BaseModel):
    """tan γe (-) at wheelset amplitude ``amplitude`` (m): ``value`` as EN 15302 defines it
    (wavelength of the kinematic oscillation), ``harmonic`` the first-harmonic linearisation
    of Δr about the equilibrium, and the oscillation's turning points (m)."""

    amplitude: float = Field(description="Wheelset lateral amplitude ŷ = (y2 - y1)/2, m")
    value: float = Field(description="tan γe as EN 15302 defines it (kinematic wavelength), -")
    harmonic: float = Field(description="tan γe by harmonic linearisation of Δr, -")
    left_turning_point: float = Field(description="Turning point y1 of the oscillation, m")
    right_turning_point: float = Field(description="Turning point y2 of the oscillation, m")


class CentredContact(BaseModel):
    """Contact of the wheelset at its equilibrium position, left wheel.

    rolling_radius (m), contact_angle (rad), lateral_position (m from the track centre,
    the contact half distance a), wheel_curvature and rail_curvature (1/m, positive convex
    towards the other body)."""

    rolling_radius: float = Field(description="Rolling radius r0, m")
    contact_angle: float = Field(description="Contact angle δ0, rad")
    lateral_position: float = Field(description="Contact point from the track centre (a), m")
    wheel_curvature: float = Field(description="Wheel profile curvature at the contact, 1/m")
    rail_curvature: float = Field(description="Rail profile curvature at the contact, 1/m")


class ContactFunctions(BaseModel):
    """The tabulated contact functions at the primary contact of each wheel (SI).

    y (m), roll (rad), rolling_radius_left/right (m), contact_angle_left/right (rad)."""

    y: list[float] = Field(description="Wheelset lateral displacement, m")
    roll: list[float] = Field(description="Wheelset roll angle, rad")
    rolling_radius_left: list[float] = Field(description="Left rolling radius, m")
    rolling_radius_right: list[float] = Field(description="Right rolling radius, m")
    contact_angle_left: list[float] = Field(description="Left contact angle, rad")
    contact_angle_right: list[float] = Field(description="Right contact angle, rad")


class ContactReport(BaseModel):
    """Contact properties of a wheelset on a track (SI), from profiles or from a Δr table.

    From profiles (``source`` "profiles"): the four profiles' names, the layout (gauge,
    gauge_depth, wheel_offset, nominal_radius, wheel_diameter_difference in m; inclination
    in rad), the contact at equilibrium and flange contact. From a Δr table ("delta_r")
    those are null and only the conicity part is filled in.
    flange_contact_displacement: lateral displacement (m) at which the left wheel's contact
    reaches the flange (the flange clearance for a two-point profile), None if not within
    the table. flange_contact: 'two-point' (jump to a separate flange point) or
    'single-point'.
    """

    source: Literal["profiles", "delta_r"] = Field(
        default="profiles", description="What the report was computed from")
    conicity_method: Literal["en15302"] = Field(
        default="en15302", description="Definition of equivalent_conicity[].value")
    wheel: str | None = Field(default=None, description="Left wheel profile")
    rail: str | None = Field(default=None, description="Left rail profile")
    wheel_right: str | None = Field(default=None, description="Right wheel profile")
    rail_right: str | None = Field(default=None, description="Right rail profile")
    gauge: float | None = Field(default=None, description="Track gauge, m")
    gauge_depth: float | None = Field(
        default=None, description="Depth of the gauge point below the rail top, m")
    inclination: float | None = Field(default=None, description="Rail inclination, rad")
    wheel_offset: float | None = Field(
        default=None, description="Wheelset centre to wheel profile origin, m")
    nominal_radius: float | None = Field(
        default=None, description="Mean rolling radius at the profile origins, m")
    wheel_diameter_difference: float | None = Field(
        default=None, description="Left minus right wheel diameter at the profile origins, m")
    equilibrium_offset: float = Field(
        description="Lateral displacement y0 at which Δr = 0 (the oscillations' centre), m")
    largest_amplitude: float = Field(
        description="Largest amplitude whose oscillation stays inside the table, m")
    nominal_conicity: float = Field(description="λ = ½ dΔr/dy at the equilibrium, -")
    equivalent_conicity: list[EquivalentConicity] = Field(
        description="Equivalent conicity at each amplitude")
    centred: CentredContact | None = Field(
        default=None, description="Contact at the equilibrium position (left wheel)")
    flange_contact_displacement: float | None = Field(
        default=None,
        description="Lateral displacement at which the flange touches, m; null if not in range")
    flange_contact: Literal["two-point", "single-point"] | None = Field(
        default=None,
        description="How flange contact begins: a jump to two-point or a single moving point")
    functions: ContactFunctions | None = Field(
        default=None, description="The tabulated contact functions (on request)")


@dataclass(frozen=True)
class Wheelset:
    """The four profiles of a wheelset on a track; right ones default to the left ones."""

    wheel: Profile
    rail: Profile
    wheel_right: Profile | None = None
    rail_right: Profile | None = None

    def table(self, layout: TrackLayout, *, y_max: float = DEFAULT_Y_MAX,
              n: int = DEFAULT_NODES) -> ContactTable:
        """The contact table of this wheelset on ``layout``."""
        return contact_table(self.wheel, self.rail, layout, y_max=y_max, n=n,
                             wheel_right=self.wheel_right, rail_right=self.rail_right)


def conicity_rows(y: ArrayLike, delta_r: ArrayLike, amplitudes: tuple[float, ...]
                  ) -> list[EquivalentConicity]:
    """EN 15302 and harmonic tan γe with the turning points at each amplitude (m)."""
    if not amplitudes:
        return []
    amplitude = np.asarray(amplitudes, dtype=float)
    oscillation = kinematic_oscillation(y, delta_r, amplitude)
    harmonic = equivalent_conicity_from_delta_r(y, delta_r, amplitude, method="harmonic")
    return [EquivalentConicity(amplitude=float(a), value=float(v), harmonic=float(h),
                               left_turning_point=float(y1), right_turning_point=float(y2))
            for a, v, h, y1, y2 in zip(amplitude, oscillation.conicity, harmonic,
                                       oscillation.left_turning_point,
                                       oscillation.right_turning_point, strict=True)]


def table_report(table: ContactTable, names: tuple[str, str, str, str], *,
                 amplitudes: tuple[float, ...] = DEFAULT_AMPLITUDES,
                 include_functions: bool = False) -> ContactReport:
    """The ``ContactReport`` of a contact table; ``names`` of the left wheel, left rail,
    right wheel and right rail."""
    delta_r = table.rolling_radius_difference()
    rows = conicity_rows(table.y, delta_r, amplitudes)
    y0 = equilibrium_offset(table.y, delta_r)
    centred = CentredContact(**{
        name: float(table.interpolate(name, y0)[LEFT]) for name in (
            "rolling_radius", "contact_angle", "lateral_position", "wheel_curvature",
            "rail_curvature")})
    layout = table.layout
    return ContactReport(
        source="profiles", wheel=names[0], rail=names[1], wheel_right=names[2],
        rail_right=names[3], gauge=layout.gauge, gauge_depth=layout.gauge_depth,
        inclination=layout.inclination, wheel_offset=layout.wheel_offset,
        nominal_radius=layout.nominal_radius,
        wheel_diameter_difference=2.0 * layout.radius_difference, equilibrium_offset=y0,
        largest_amplitude=largest_amplitude(table.y, delta_r),
        nominal_conicity=nominal_conicity(table), equivalent_conicity=rows, centred=centred,
        flange_contact_displacement=table.flange_contact_displacement(),
        flange_contact=table.flange_contact_type(),
        functions=_functions(table) if include_functions else None)


def delta_r_report(y: ArrayLike, delta_r: ArrayLike, *,
                   amplitudes: tuple[float, ...] = DEFAULT_AMPLITUDES) -> ContactReport:
    """The conicity part of a ``ContactReport`` for a Δr(y) table (m)."""
    rows = conicity_rows(y, delta_r, amplitudes)
    return ContactReport(
        source="delta_r", equilibrium_offset=equilibrium_offset(y, delta_r),
        largest_amplitude=largest_amplitude(y, delta_r),
        nominal_conicity=nominal_conicity_from_delta_r(y, delta_r), equivalent_conicity=rows)


@dataclass(frozen=True)
class PairNames:
    """A wheelset given by profile names or file paths; right ones default to the left."""

    wheel: str
    rail: str
    wheel_right: str | None = None
    rail_right: str | None = None

    @classmethod
    def parse(cls, pair: str, *, wheel_right: str | None = None,
              rail_right: str | None = None) -> PairNames:
        """From 'WHEEL/RAIL' (``library.split_pair``) and optional right-side names."""
        wheel, rail = library.split_pair(pair)
        return cls(wheel, rail, wheel_right, rail_right)

    def all(self) -> tuple[str, str, str, str]:
        """(left wheel, left rail, right wheel, right rail)."""
        return (self.wheel, self.rail, self.wheel_right or self.wheel,
                self.rail_right or self.rail)

    def wheelset(self) -> Wheelset:
        """The profiles (built-in or read from their files)."""
        wl, rl, wr, rr = self.all()
        return Wheelset(library.resolve_profile(wl, "wheel"), library.resolve_profile(rl, "rail"),
                        library.resolve_profile(wr, "wheel"), library.resolve_profile(rr, "rail"))


def pair_table(names: PairNames, *, y_max: float = DEFAULT_Y_MAX, n: int = DEFAULT_NODES,
               **layout_options: float | None) -> ContactTable:
    """Contact table of ``names``; ``layout_options`` as ``library.layout`` (gauge,
    inclination, gauge_depth, wheel_offset, nominal_radius, back_to_back,
    wheel_diameter_difference), defaults from the left wheel and rail."""
    options = {k: v for k, v in layout_options.items() if v is not None}
    layout = library.layout(names.wheel, names.rail, **options)
    return names.wheelset().table(layout, y_max=y_max, n=n)


def contact_report(pair: str | PairNames, *, amplitudes: tuple[float, ...] = DEFAULT_AMPLITUDES,
                   include_functions: bool = False, **options: float | None) -> ContactReport:
    """The ``ContactReport`` of 'WHEEL/RAIL' (or ``PairNames``); keyword arguments as
    ``pair_table``."""
    names = pair if isinstance(pair, PairNames) else PairNames.parse(pair)
    # ``options`` carries y_max and n as well as the layout options, by keyword
    table = pair_table(names, **options)  # type: ignore[arg-type]  # options are pair_table's keywords (see above)
    return table_report(table, names.all(), amplitudes=amplitudes,
                        include_functions=include_functions)


def _functions(table: ContactTable) -> ContactFunctions:
    radius = table.primary("rolling_radius")
    angle = table.primary("contact_angle")
    return ContactFunctions(
        y=table.y.tolist(), roll=table.roll.tolist(),
        rolling_radius_left=radius[:, LEFT].tolist(),
        rolling_radius_right=radius[:, RIGHT].tolist(),
        contact_angle_left=angle[:, LEFT].tolist(), contact_angle_right=angle[:, RIGHT].tolist())


@lru_cache(maxsize=64)
def pair_conicity(pair: str, amplitude: float = 0.003,
                  gauge: float = library.STANDARD_GAUGE) -> float:
    """Equivalent conicity as EN 15302 defines it of 'WHEEL/RAIL' at ``amplitude`` (m) on its
    default layout: the value a linear stability model can take as ``wheel_rail.conicity``."""
    report = contact_report(pair, amplitudes=(amplitude,), gauge=gauge)
    return report.equivalent_conicity[0].value
