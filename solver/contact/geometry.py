"""Rigid wheel/rail contact geometry of a wheelset on a track: the contact functions.

For a wheelset displaced laterally by ``y`` (positive towards the left rail, MIT report
Fig. 2.1) on tangent track, the wheelset's roll ``φ`` (positive raising the left wheel) and
height are those at which both wheels touch their rails with no penetration (rigid contact,
MIT report App. F.1.2). On each wheel the gap between wheel and rail is searched separately
on the **tread** (wheel slope below 45°) and on the **flange** (steeper) so that the flanging
wheel's two contact points of App. F.1.3.2 are both available; a wheel is in two-point
contact when both regions hold a genuine (interior) minimum within a tolerance of each other.

The contact functions are tabulated once per profile pair on a grid of ``y``
(``contact_table``) and interpolated (``ContactTable``).

Frames: track frame (Y left, Z up); wheelset frame rotated by φ about the wheelset centre.
A left-wheel surface point at profile coordinate ``u`` sits at (e + u, -r0 + z_w(u)) in the
wheelset frame (``e`` = lateral position of the profile origin); the right wheel is its
mirror image (its own profile when the wheelset carries different wheels, and with its own
nominal radius when the wheel diameters differ). Rails are placed so that their gauge points
(``gauge_depth`` below the top of the inclined rail, on the gauge face) are ``gauge/2`` from
the track centre line.
"""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass, replace

import numpy as np
from numpy.typing import ArrayLike, NDArray

from solver.contact.profiles import Profile

FloatArray = NDArray[np.float64]
IntArray = NDArray[np.intp]
BoolArray = NDArray[np.bool_]

TREAD, FLANGE = 0, 1
"""Index of the two contact regions of a wheel in the tabulated arrays."""
LEFT, RIGHT = 0, 1
"""Index of the two wheels (sides) in the tabulated arrays."""

_FLANGE_SLOPE = 1.0
"""Wheel slope (tan 45°) that divides the tread region from the flange region (-)."""
_WHEEL_STEP = 1.0e-4
"""Spacing of the wheel surface samples searched for the minimum gap (m)."""
_RAIL_STEP = 5.0e-5
"""Spacing of the rail surface samples used for the gap lookup (m)."""
_NO_RAIL = -np.inf
"""Rail height beyond the ends of the rail table: wheel samples there have an infinite gap,
so no minimum (and no patch) is found over a rail that is not there."""
_ROLL_BRACKET = 0.08
"""Initial bracket for the wheelset roll angle search, ±rad."""
_JUMP = 0.2
"""Contact-angle step between neighbouring table nodes taken as a jump to a separate
contact point (rad); continuous flange climbing moves well under 0.1 rad per 0.1 mm."""
ZONE_SEPARATION = 1.0e-3
"""Least distance along the wheel profile (m) between the contact and another local minimum
of the gap for the two to count as separate contact zones (closer minima are sampling
ripples of one zone)."""
_ROLL_RESIDUAL = 1.0e-10
"""Largest left/right difference of the minimum gaps accepted as both wheels touching (m)."""


@dataclass(frozen=True)
class TrackLayout:
    """How a wheel/rail profile pair is assembled (SI).

    gauge: track gauge between the gauge points (m), e.g. 1.435.
    gauge_depth: depth of the gauge point below the top of the rail (m), 14 mm (EN 13848-1)
        or 5/8 in (AREA).
    inclination: rail inclination (rad), positive tilting the rail head towards the track
        centre (1:40 -> atan(1/40)); applied to the rail profile as given.
    wheel_offset: lateral distance from the wheelset centre to the wheel profile origin (m);
        S1002 on a 1360 mm back-to-back wheelset: 0.680 + 0.070 = 0.750.
    nominal_radius: rolling radius at the wheel profile origin (m), the mean of the two
        wheels when their diameters differ.
    radius_difference: r_L - r_R of the two profile origins (m), half the wheel diameter
        difference; the left wheel's origin radius is nominal_radius + radius_difference/2.
    """

    gauge: float
    gauge_depth: float
    inclination: float
    wheel_offset: float
    nominal_radius: float
    radius_difference: float = 0.0

    def side_radius(self, side: int) -> float:
        """Rolling radius at the profile origin of wheel ``side`` (LEFT or RIGHT), m."""
        sign = 1.0 if side == LEFT else -1.0
        return self.nominal_radius + sign * 0.5 * self.radius_difference


@dataclass(frozen=True)
class ContactPoints:
    """Contact data per lateral displacement, wheel (LEFT, RIGHT) and region (TREAD, FLANGE).

    Every array has shape (n, 2, 2). Lengths in m, angles in rad, curvatures in 1/m.
    wheel_position: profile coordinate u of the point on the wheel.
    rail_position: profile coordinate of the point on the (inclined) rail.
    lateral_position: track-frame lateral coordinate of the point, towards the field side
        of that wheel (so left and right read alike).
    rolling_radius: distance from the wheelset axis to the point, r0 - z_w(u).
    contact_angle: δ = atan(dz_w/du), measured in the wheelset frame as in App. F
        (positive towards the flange on both wheels; the contact plane is inclined δ ± φ
        to the track plane).
    wheel_curvature, rail_curvature: profile curvatures at the points, positive when the
        surface is convex towards the other body.
    gap: vertical clearance at the region's best point above the wheel's contact (m, ≥ 0;
        inf where the region lies beyond the rail).
    interior: the region's minimum is a genuine local minimum (not at the region's edge nor
        next to the end of the rail).
    second_gap: shape (n, 2): clearance above the wheel's contact of the lowest other
        local minimum of the gap along the whole wheel, at least ``ZONE_SEPARATION`` away
        on the wheel (a second contact zone: tread + throat of S1002/UIC60 both lie in the
        tread region); inf if there is none.
    second_zone: that zone's point (``SecondZone``), NaN where there is none.
    """

    wheel_position: NDArray[np.float64]
    rail_position: NDArray[np.float64]
    lateral_position: NDArray[np.float64]
    rolling_radius: NDArray[np.float64]
    contact_angle: NDArray[np.float64]
    wheel_curvature: NDArray[np.float64]
    rail_curvature: NDArray[np.float64]
    gap: NDArray[np.float64]
    interior: NDArray[np.bool_]
    second_gap: NDArray[np.float64]
    second_zone: SecondZone


@dataclass(frozen=True)
class SecondZone:
    """The point of each wheel's second contact zone (``ContactPoints.second_gap``), shape
    (n, 2), the fields and units of ``ContactPoints``; NaN where there is no such zone."""

    wheel_position: NDArray[np.float64]
    rail_position: NDArray[np.float64]
    lateral_position: NDArray[np.float64]
    rolling_radius: NDArray[np.float64]
    contact_angle: NDArray[np.float64]
    wheel_curvature: NDArray[np.float64]
    rail_curvature: NDArray[np.float64]


@dataclass(frozen=True)
class ContactTable:
    """Contact functions of one profile pair tabulated over the lateral displacement.

    y: wheelset lateral displacement relative to the track (m), increasing, symmetric grid
        (the equilibrium of an asymmetric wheelset is not at y = 0:
        ``solver.contact.conicity.equilibrium_offset``).
    roll: wheelset roll angle relative to the track plane (rad), positive left wheel up.
    points: tread and flange points of both wheels (``ContactPoints``).
    layout: the assembly that produced the table.
    """

    y: NDArray[np.float64]
    roll: NDArray[np.float64]
    points: ContactPoints
    layout: TrackLayout

    def primary_region(self) -> NDArray[np.int64]:
        """Region (TREAD or FLANGE) carrying each wheel's contact, shape (n, 2)."""
        gap = np.where(self.points.interior, self.points.gap, np.inf)
        result: NDArray[np.int64] = np.argmin(gap, axis=2)
        return result

    def primary(self, name: str) -> NDArray[np.float64]:
        """A ``ContactPoints`` field at each wheel's contact point, shape (n, 2)."""
        values = getattr(self.points, name)
        return np.take_along_axis(values, self.primary_region()[..., None], axis=2)[..., 0]

    def two_point(self, tolerance: float = 1.0e-4) -> NDArray[np.bool_]:
        """Two-point contact per wheel, shape (n, 2): besides the contact, another local
        minimum of the gap anywhere on the wheel (``second_gap``: tread and flange, or two
        zones of one region) has a clearance within ``tolerance`` (m)."""
        p = self.points
        both = p.interior[..., TREAD] & p.interior[..., FLANGE]
        regions = both & (np.abs(p.gap[..., TREAD] - p.gap[..., FLANGE]) <= tolerance)
        return regions | (p.second_gap <= tolerance)

    def rolling_radius_difference(self) -> NDArray[np.float64]:
        """Δr(y) = r_L - r_R at the contact points (m)."""
        r = self.primary("rolling_radius")
        return r[:, LEFT] - r[:, RIGHT]

    def interpolate(self, name: str, y: ArrayLike) -> NDArray[np.float64]:
        """Linear interpolation of a primary-contact field (or 'roll') at displacements ``y``;
        shape y.shape + (2,) for per-wheel fields. Raises ValueError outside the table."""
        y = np.asarray(y, dtype=float)
        if np.any(y < self.y[0]) or np.any(y > self.y[-1]):
            raise ValueError(
                f"lateral displacement outside the table [{self.y[0]:.4g}, {self.y[-1]:.4g}] m;"
                " build the table with a larger y_max")
        if name == "roll":
            result: NDArray[np.float64] = np.interp(y, self.y, self.roll)
            return result
        values = self.primary(name)
        return np.stack([np.interp(y, self.y, values[:, s]) for s in (LEFT, RIGHT)], axis=-1)

    def flange_contact_type(self) -> str | None:
        """How the left wheel's contact reaches the flange as y grows: 'two-point' when the
        contact angle jumps by more than ``_JUMP`` between neighbouring nodes where the
        flange takes over (a separate flange point touches while the tread still does,
        App. F.1.3.2: new AAR wheel, S1002), 'single-point' when it runs continuously onto
        the flange (Heumann), None if it stays on the tread within the table."""
        region = self.primary_region()[:, LEFT]
        onto_flange = np.flatnonzero((region[1:] == FLANGE) & (region[:-1] == TREAD)
                                     & (self.y[1:] > 0))
        if onto_flange.size == 0:
            return None
        i = onto_flange[0]
        angle = self.primary("contact_angle")[:, LEFT]
        return "two-point" if angle[i + 1] - angle[i] > _JUMP else "single-point"

    def flange_contact_displacement(self) -> float | None:
        """Smallest y > 0 at which the left wheel's contact passes from tread to flange (m),
        where the flange clearance minus the tread clearance reaches zero, extrapolated
        linearly from the two nodes before the change of sign (the difference has a kink
        there); None if it never happens within the table.

        For a two-point profile (new AAR wheel) this is the flange clearance y_fc of
        App. F.1.2, at which tread and flange touch together."""
        positive = self.y > 0
        gap = self.points.gap[positive, LEFT]
        return flange_onset(self.y[positive], gap[:, FLANGE] - gap[:, TREAD])


def rail_in_track(rail: Profile, layout: TrackLayout) -> tuple[Profile, float]:
    """The rail profile inclined by ``layout.inclination`` and the profile coordinate of its
    gauge point (m): the gauge-side point ``gauge_depth`` below the top of the inclined rail."""
    inclined = rail.transformed(rotate=layout.inclination)
    top = int(np.argmax(inclined.z))
    gauge_side_y = inclined.y[: top + 1]
    gauge_side_z = inclined.z[: top + 1]
    level = inclined.z[top] - layout.gauge_depth
    below = np.flatnonzero(gauge_side_z <= level)
    if below.size == 0:
        raise ValueError(
            f"rail {rail.name!r} does not reach {layout.gauge_depth * 1e3:.1f} mm below its top"
            " on the gauge side; give a smaller gauge_depth or a fuller rail table")
    i = below[-1]
    y0, y1, z0, z1 = gauge_side_y[i], gauge_side_y[i + 1], gauge_side_z[i], gauge_side_z[i + 1]
    return inclined, float(y0 + (level - z0) * (y1 - y0) / (z1 - z0))


def _sample(profile: Profile, step: float) -> tuple[NDArray[np.float64], NDArray[np.float64]]:
    lo, hi = profile.y_range
    u = np.arange(lo, hi, step)
    return u, profile.height(u)


def _side_gaps(y: FloatArray, roll: FloatArray, side_sign: float, u: FloatArray,
               zw: FloatArray, layout: TrackLayout, rail_y: FloatArray, rail_z: FloatArray,
               gauge_point: float) -> tuple[FloatArray, FloatArray]:
    """Vertical gaps (n, m) between the m wheel samples and the rail of one side, and the
    track-frame field-side coordinate of the samples. ``side_sign`` +1 left, -1 right."""
    yw = layout.wheel_offset + u
    zw = -layout.nominal_radius + zw
    phi = side_sign * roll[:, None]
    cos, sin = np.cos(phi), np.sin(phi)
    lateral = side_sign * y[:, None] + yw * cos - zw * sin
    height = yw * sin + zw * cos
    rail_coordinate = lateral - layout.gauge / 2.0 + gauge_point
    rail_height = np.interp(rail_coordinate, rail_y, rail_z, left=_NO_RAIL, right=_NO_RAIL)
    return height - rail_height, rail_coordinate


def _region_minimum(gap: FloatArray, mask: BoolArray) -> tuple[IntArray, BoolArray]:
    """Index of the minimum gap within the wheel samples in ``mask`` and whether it is an
    interior minimum of that region."""
    masked = np.where(mask[None, :], gap, np.inf)
    k = np.argmin(masked, axis=1)
    region = np.flatnonzero(mask)
    rows = np.arange(gap.shape[0])
    over_rail = (np.isfinite(gap[rows, np.maximum(k - 1, 0)])
                 & np.isfinite(gap[rows, np.minimum(k + 1, gap.shape[1] - 1)]))
    interior = (k > region[0]) & (k < region[-1]) & over_rail
    return k, interior


def _second_zone_gap(gap: FloatArray, u: FloatArray) -> tuple[FloatArray, IntArray]:
    """Per row, the lowest local minimum of ``gap`` at least ``ZONE_SEPARATION`` from the
    row's global minimum along ``u``, relative to the global minimum (inf if none), and its
    sample index (-1 if none)."""
    inner = gap[:, 1:-1]
    local = (inner < gap[:, :-2]) & (inner <= gap[:, 2:]) & np.isfinite(inner)
    contact = u[np.argmin(gap, axis=1)]
    apart = np.abs(u[None, 1:-1] - contact[:, None]) >= ZONE_SEPARATION
    candidates = np.where(local & apart, inner, np.inf)
    k = np.argmin(candidates, axis=1)
    second = candidates[np.arange(gap.shape[0]), k]
    result: FloatArray = second - gap.min(axis=1)
    index: IntArray = np.where(np.isfinite(second), k + 1, -1)
    return result, index


def _gap_and_slope(y: FloatArray, roll: FloatArray, side_sign: float,
                   wheel: tuple[FloatArray, FloatArray], layout: TrackLayout,
                   rail: tuple[FloatArray, FloatArray, float],
                   rail_slope: Callable[[ArrayLike], FloatArray]
                   ) -> tuple[FloatArray, FloatArray]:
    """Minimum gap of one side and its derivative with respect to the wheelset roll,
    taken at the minimising sample (envelope theorem)."""
    u, zw = wheel
    gap, rail_coordinate = _side_gaps(y, roll, side_sign, u, zw, layout, *rail)
    rows = np.arange(y.size)
    k = np.argmin(gap, axis=1)
    yw = layout.wheel_offset + u[k]
    zk = -layout.nominal_radius + zw[k]
    phi = side_sign * roll
    cos, sin = np.cos(phi), np.sin(phi)
    s_rail = rail_slope(rail_coordinate[rows, k])
    d_gap = (yw * cos - zk * sin) + s_rail * (yw * sin + zk * cos)
    return gap[rows, k], side_sign * d_gap


def _solve_roll(y: FloatArray, sides: tuple[_Side, _Side]) -> FloatArray:
    """Roll angle at which the left and right minimum gaps are equal (both wheels touch):
    Newton's method on F(φ) = g_L - g_R, which rises monotonically with φ, safeguarded by
    bisection inside a bracket (F is continuous but has kinks where the contact jumps)."""
    lo = np.full_like(y, -_ROLL_BRACKET)
    hi = np.full_like(y, _ROLL_BRACKET)
    roll = np.zeros_like(y)
    left, right = sides
    for _ in range(60):
        g_left, d_left = _gap_and_slope(y, roll, 1.0, left.wheel_samples, left.layout,
                                        left.rail_args, left.rail.slope)
        g_right, d_right = _gap_and_slope(y, roll, -1.0, right.wheel_samples, right.layout,
                                          right.rail_args, right.rail.slope)
        f = g_left - g_right
        if np.max(np.abs(f)) < _ROLL_RESIDUAL:
            return roll
        lo = np.where(f < 0, roll, lo)
        hi = np.where(f > 0, roll, hi)
        newton = roll - f / (d_left - d_right)
        inside = (newton > lo) & (newton < hi) & np.isfinite(newton)
        roll = np.where(inside, newton, 0.5 * (lo + hi))
    raise ValueError("wheelset roll did not converge: the lateral displacement is too large"
                     " for the profiles (the wheel climbs off the rail); reduce y_max")


@dataclass(frozen=True)
class _Side:
    """What one side contributes: its wheel (and samples), its layout (with that wheel's
    origin radius), its inclined rail, the rail samples and the rail's gauge point."""

    wheel: Profile
    wheel_samples: tuple[FloatArray, FloatArray]
    layout: TrackLayout
    rail: Profile
    rail_args: tuple[FloatArray, FloatArray, float]


def _side(side: int, wheel: Profile, rail: Profile, layout: TrackLayout) -> _Side:
    if wheel.kind != "wheel" or rail.kind != "rail":
        raise ValueError(f"expected a wheel and a rail profile, got {wheel.kind} and {rail.kind}")
    inclined, gauge_point = rail_in_track(rail, layout)
    return _Side(wheel=wheel, wheel_samples=_sample(wheel, _WHEEL_STEP),
                 layout=replace(layout, nominal_radius=layout.side_radius(side),
                                radius_difference=0.0),
                 rail=inclined, rail_args=(*_sample(inclined, _RAIL_STEP), gauge_point))


def contact_table(wheel: Profile, rail: Profile, layout: TrackLayout, *,
                  y_max: float = 0.015, n: int = 301, wheel_right: Profile | None = None,
                  rail_right: Profile | None = None) -> ContactTable:
    """Tabulate the rigid contact functions for |y| ≤ ``y_max`` on ``n`` points (odd, so that
    y = 0 is a node). ``wheel`` and ``rail`` are the left side's and, unless
    ``wheel_right``/``rail_right`` are given, also the right side's (mirrored), as in
    App. F.1.2; ``layout.radius_difference`` sets different wheel diameters."""
    if n < 3 or n % 2 == 0:
        raise ValueError("n must be an odd number ≥ 3 so that the centred position is tabulated")
    sides = (_side(LEFT, wheel, rail, layout),
             _side(RIGHT, wheel_right or wheel, rail_right or rail, layout))
    y = np.linspace(-y_max, y_max, n)
    roll = _solve_roll(y, sides)
    fields = {k: np.full((n, 2, 2), np.nan) for k in (
        "wheel_position", "rail_position", "lateral_position", "rolling_radius",
        "contact_angle", "wheel_curvature", "rail_curvature", "gap")}
    interior = np.zeros((n, 2, 2), dtype=bool)
    second_gap = np.full((n, 2), np.inf)
    second = {k: np.full((n, 2), np.nan) for k in _POINT_FIELDS}
    rows = np.arange(n)
    for side, sign in ((LEFT, 1.0), (RIGHT, -1.0)):
        data = sides[side]
        u, zw = data.wheel_samples
        gap, rail_coordinate = _side_gaps(y, roll, sign, u, zw, data.layout, *data.rail_args)
        contact_gap = gap.min(axis=1)
        second_gap[:, side], k2 = _second_zone_gap(gap, u)
        zone = _point_at(np.maximum(k2, 0), gap, rail_coordinate, data, layout.gauge)
        for name, values in zone.items():
            second[name][:, side] = np.where(k2 >= 0, values, np.nan)
        for region, mask in enumerate(_regions(data.wheel, u)):
            if not np.any(mask):
                fields["gap"][:, side, region] = np.inf
                continue
            k, inside = _region_minimum(gap, mask)
            for name, values in _point_at(k, gap, rail_coordinate, data, layout.gauge).items():
                fields[name][:, side, region] = values
            fields["gap"][:, side, region] = gap[rows, k] - contact_gap
            interior[:, side, region] = inside
    points = ContactPoints(**fields, interior=interior, second_gap=second_gap,
                           second_zone=SecondZone(**second))
    return ContactTable(y=y, roll=roll, points=points, layout=layout)


_POINT_FIELDS = ("wheel_position", "rail_position", "lateral_position", "rolling_radius",
                 "contact_angle", "wheel_curvature", "rail_curvature")


def _point_at(k: IntArray, gap: FloatArray, rail_coordinate: FloatArray, side: _Side,
              gauge: float) -> dict[str, FloatArray]:
    """``_POINT_FIELDS`` of the point at wheel sample ``k`` of each row, refined to the
    parabola's minimum through its neighbours (``_parabolic_offset``)."""
    rows = np.arange(gap.shape[0])
    u = side.wheel_samples[0]
    offset = _parabolic_offset(gap, k)
    wheel_u = u[k] + offset * _WHEEL_STEP
    rail_u = rail_coordinate[rows, k] + offset * (
        rail_coordinate[rows, np.minimum(k + 1, u.size - 1)] - rail_coordinate[rows, k])
    return {"wheel_position": wheel_u, "rail_position": rail_u,
            "lateral_position": rail_u - side.rail_args[2] + gauge / 2.0,
            "rolling_radius": side.layout.nominal_radius - side.wheel.height(wheel_u),
            "contact_angle": np.arctan(side.wheel.slope(wheel_u)),
            "wheel_curvature": side.wheel.curvature(wheel_u),
            "rail_curvature": -side.rail.curvature(rail_u)}


def _regions(wheel: Profile, u: FloatArray) -> tuple[BoolArray, BoolArray]:
    """Masks of the wheel samples on the tread and on the flange (module docstring)."""
    flange = (wheel.slope(u) > _FLANGE_SLOPE) & (u < 0.0)
    flange_region = np.zeros_like(flange)
    if np.any(flange):
        flange_region[: np.flatnonzero(flange)[-1] + 1] = True
    return ~flange_region, flange_region


def _parabolic_offset(gap: FloatArray, k: IntArray) -> FloatArray:
    """Sub-sample position (in samples, within ±0.5) of the minimum through k-1, k, k+1."""
    rows = np.arange(gap.shape[0])
    km, kp = np.clip(k - 1, 0, gap.shape[1] - 1), np.clip(k + 1, 0, gap.shape[1] - 1)
    g0, g1, g2 = gap[rows, km], gap[rows, k], gap[rows, kp]
    with np.errstate(invalid="ignore"):  # regions beyond the rail: inf - inf
        denominator = g0 - 2.0 * g1 + g2
        finite = np.isfinite(denominator) & (denominator > 0) & (km < k) & (kp > k)
        offset = np.where(finite, 0.5 * (g0 - g2) / np.where(finite, denominator, 1.0), 0.0)
    return np.clip(offset, -0.5, 0.5)


def flange_onset(ys: np.ndarray, lead: np.ndarray) -> float | None:
    """First ``y`` of increasing ``ys`` where ``lead`` (flange gap minus tread gap, m) reaches
    zero, extrapolated linearly from the two nodes before the sign change (the difference
    has a kink there); None if it never does."""
    crossed = np.flatnonzero(lead <= 0.0)
    if crossed.size == 0:
        return None
    i = crossed[0]
    if i < 2:
        return float(ys[i])
    rate = (lead[i - 1] - lead[i - 2]) / (ys[i - 1] - ys[i - 2])
    return float(np.clip(ys[i - 1] - lead[i - 1] / rate, ys[i - 1], ys[i]))
