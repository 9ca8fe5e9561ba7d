"""Tabulated wheel/rail constraint functions: the geometry a curving or stability model needs,
with or without the profiles that produced it.

The MIT report's curving program did not work from profiles: it read the constraint
functions of each wheel tabulated against the wheelset's lateral excursion (App. F.1.2,
Figs. F.3, F.4 and 4.2, from its ref. [22]). :class:`ConstraintTable` is that table:

* ``y``: wheelset lateral excursion relative to the track (m, increasing, with a y = 0 node),
  positive towards the left rail (Fig. 2.1);
* ``roll``: wheelset roll relative to the track plane (rad), positive raising the left wheel;
* per wheel (LEFT, RIGHT) and region (TREAD, FLANGE), arrays of shape (n, 2, 2):
  ``rolling_radius`` r (m), ``contact_angle`` δ (rad, in the wheelset frame, positive
  towards the flange on both wheels as in App. F), ``lateral_position`` (m, distance of the
  point from the wheelset centre along the axle, positive outwards on both wheels) and
  ``gap`` (m, vertical clearance of the region's point above the wheel's contact: 0 where
  the wheel touches). The flange point exists only where the flange region holds a genuine
  contact candidate; elsewhere its four values are NaN. The tread point always exists.
* ``symmetric``: the right wheel at y is the left wheel at -y (mirrored profiles), or not
  (``symmetric=False``: worn or different left/right profiles).

The table is built from a profile pair (:meth:`ConstraintTable.of`) or read from a file or
inline arrays (:mod:`solver.contact.table_io`); both paths are validated the same way
(:func:`validate`), and a table written and read back is the same table to the last bit.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
from numpy.typing import NDArray

from solver.contact.conicity import equilibrium_offset
from solver.contact.geometry import FLANGE, LEFT, RIGHT, TREAD, ContactTable, flange_onset

FIELDS = ("rolling_radius", "contact_angle", "lateral_position", "gap")
"""The per-wheel, per-region quantities of a constraint table."""
SIDES = {"left": LEFT, "right": RIGHT}
REGIONS = {"tread": TREAD, "flange": FLANGE}
SYMMETRY_TOLERANCE = 1.0e-6
"""Largest |right(y) - left(-y)| (m or rad) accepted in a table declared symmetric."""
JUMP = 0.2
"""Contact-angle step between neighbouring nodes taken as a jump to a separate flange point
(rad), as in ``solver.contact.geometry``."""


class TableError(ValueError):
    """A constraint table breaks a rule; ``column`` names the offending column."""

    def __init__(self, column: str, message: str):
        self.column = column
        super().__init__(f"column {column!r}: {message}")


def column_name(field: str, side: int, region: int) -> str:
    """File column of one per-wheel field, e.g. 'left_tread_rolling_radius'."""
    return f"{_name(SIDES, side)}_{_name(REGIONS, region)}_{field}"


def _name(names: dict[str, int], index: int) -> str:
    return next(k for k, v in names.items() if v == index)


@dataclass(frozen=True)
class CentreCoefficients:
    """λ, δ0 (rad), Δ, σ of the linear models (MIT Table 2.3, App. C.2)."""

    conicity: float
    contact_angle: float
    contact_angle_difference: float
    roll_coefficient: float


@dataclass(frozen=True)
class ConstraintTable:
    """Constraint functions of a wheelset over its lateral excursion (module docstring)."""

    y: NDArray[np.float64]
    roll: NDArray[np.float64]
    rolling_radius: NDArray[np.float64]
    contact_angle: NDArray[np.float64]
    lateral_position: NDArray[np.float64]
    gap: NDArray[np.float64]
    symmetric: bool = True
    name: str = ""

    def __post_init__(self) -> None:
        validate(self)

    def __eq__(self, other: object) -> bool:
        """Same nodes and values (a missing flange point, NaN, equals a missing one), same
        symmetry and name. The generated dataclass equality compared the arrays as a tuple,
        which raised for two tables read separately (e.g. from one file, point after point
        of a study)."""
        if not isinstance(other, ConstraintTable):
            return NotImplemented
        return (self.symmetric == other.symmetric and self.name == other.name
                and all(np.array_equal(getattr(self, f), getattr(other, f), equal_nan=True)
                        for f in ("y", "roll", *FIELDS)))

    @classmethod
    def of(cls, table: ContactTable, name: str = "") -> ConstraintTable:
        """The constraint functions of a profile pair's contact table: each region's point
        of least clearance over the rail (the flange point is missing where the flange
        hangs beyond the rail table or the wheel has no flange), the lateral position in
        the wheelset frame (wheel offset + profile coordinate)."""
        p = table.points
        exists = np.isfinite(p.gap) & np.isfinite(p.rolling_radius)
        exists[..., TREAD] = True
        values = {
            "rolling_radius": p.rolling_radius,
            "contact_angle": p.contact_angle,
            "lateral_position": table.layout.wheel_offset + p.wheel_position,
            "gap": p.gap,
        }
        fields = {k: np.where(exists, v, np.nan) for k, v in values.items()}
        mirrored = _mirrored(table.y, table.roll, fields)
        return cls(y=table.y.copy(), roll=table.roll.copy(), **fields, symmetric=mirrored,
                   name=name)

    def flange_exists(self) -> NDArray[np.bool_]:
        """Where each wheel has a flange point, shape (n, 2)."""
        return np.isfinite(self.gap[..., FLANGE])

    def primary_region(self) -> NDArray[np.int64]:
        """Region (TREAD or FLANGE) of each wheel's contact (the smaller gap), shape (n, 2)."""
        gap = np.where(np.isfinite(self.gap), self.gap, np.inf)
        result: NDArray[np.int64] = np.argmin(gap, axis=2)
        return result

    def primary(self, name: str) -> NDArray[np.float64]:
        """A per-wheel field at each wheel's contact point, shape (n, 2)."""
        values = getattr(self, name)
        return np.take_along_axis(values, self.primary_region()[..., None], axis=2)[..., 0]

    def rolling_radius_difference(self) -> NDArray[np.float64]:
        """Δr(y) = r_L - r_R at the contact points (m), the input of the conicity routines."""
        r = self.primary("rolling_radius")
        return r[:, LEFT] - r[:, RIGHT]

    def centre_index(self) -> int:
        """Index of the y = 0 node."""
        return int(np.flatnonzero(self.y == 0.0)[0])

    def centre_coefficients(self, half_distance: float) -> CentreCoefficients:
        """The linear profile coefficients of MIT Section 2.5 / App. C from the table's
        centre (the linearisation "about the centered wheelset position" of Section 2.5),
        by central differences over ± the node spacing h about the equilibrium position y0,
        ``half_distance`` = a (m):

            λ  = ½ dΔr/dy                        (C-1: r_L,R = r0 ± λy)
            δ0 = ½ (δ_L + δ_R) at y0
            Δ  = (a/2) d(δ_L - δ_R)/dy           (C-3: (δ_L - δ_R)/2 = Δ y/a)
            σ  = a dφ/dy                         (C-5: φ = σ y/a)

        with r, δ of each wheel's contact point (``primary``). y0 is where Δr changes sign
        (``solver.contact.conicity.equilibrium_offset``, as the nominal conicity takes it):
        y = 0 for a symmetric table, the centred position of a wheelset whose wheels differ
        (asymmetric table), about which the linear models' y is measured."""
        delta_r = self.rolling_radius_difference()
        y0 = equilibrium_offset(self.y, delta_r)
        h = float(np.median(np.diff(self.y)))
        angle = self.primary("contact_angle")
        at = np.array([y0 - h, y0, y0 + h])

        def sampled(values: NDArray[np.float64]) -> NDArray[np.float64]:
            result: NDArray[np.float64] = np.interp(at, self.y, values)
            return result
        angle_difference = sampled(angle[:, LEFT] - angle[:, RIGHT])
        return CentreCoefficients(
            conicity=float(0.25 * np.diff(sampled(delta_r)[::2])[0] / h),
            contact_angle=float(0.5 * (sampled(angle[:, LEFT]) + sampled(angle[:, RIGHT]))[1]),
            contact_angle_difference=float(
                0.25 * half_distance * (angle_difference[2] - angle_difference[0]) / h),
            roll_coefficient=float(0.5 * half_distance * np.diff(sampled(self.roll)[::2])[0] / h),
        )

    def flange_contact_displacement(self) -> float | None:
        """Smallest y > 0 at which the left wheel's flange gap reaches the tread gap (m): the
        flange clearance y_fc of App. F.1.2 for a two-point profile. Linear extrapolation
        of (flange gap - tread gap) from the last two nodes before the sign change where
        the flange point exists (the difference has a kink there); None if never."""
        positive = (self.y > 0) & self.flange_exists()[:, LEFT]
        return flange_onset(self.y[positive], self.gap[positive, LEFT, FLANGE]
                            - self.gap[positive, LEFT, TREAD])

    def flange_contact_type(self) -> str | None:
        """'two-point' if the left wheel's contact angle jumps by more than ``JUMP`` where
        the contact passes onto the flange, 'single-point' if it runs on continuously, None
        if it stays on the tread within the table."""
        region = self.primary_region()[:, LEFT]
        onto = np.flatnonzero((region[1:] == FLANGE) & (region[:-1] == TREAD) & (self.y[1:] > 0))
        if onto.size == 0:
            return None
        angle = self.primary("contact_angle")[:, LEFT]
        return "two-point" if angle[onto[0] + 1] - angle[onto[0]] > JUMP else "single-point"

    def filled(self, name: str) -> NDArray[np.float64]:
        """A per-wheel field with missing flange values filled from the nearest nodes that
        have a flange point (for interpolation in a kernel that weights them by a zero
        flange load there); a wheel without any flange point takes its tread values."""
        values: NDArray[np.float64] = getattr(self, name).copy()
        for side in (LEFT, RIGHT):
            column = values[:, side, FLANGE]
            valid = np.isfinite(column)
            column[~valid] = (np.interp(self.y[~valid], self.y[valid], column[valid])
                              if valid.any() else values[~valid, side, TREAD])
        return values


def validate(table: ConstraintTable) -> None:
    """The rules every constraint table obeys, whatever its source; raises
    :class:`TableError` naming the first offending column."""
    y = np.asarray(table.y)
    if y.ndim != 1 or y.size < 3:
        raise TableError("y", "needs at least 3 nodes")
    if not np.all(np.isfinite(y)):
        raise TableError("y", "values must be finite")
    if not np.all(np.diff(y) > 0):
        raise TableError("y", "must increase strictly from row to row")
    if not np.any(y == 0.0):
        raise TableError("y", "needs a node at y = 0 (the centred wheelset)")
    if np.shape(table.roll) != y.shape or not np.all(np.isfinite(table.roll)):
        raise TableError("roll", "one finite value per y")
    for field in FIELDS:
        values = np.asarray(getattr(table, field))
        if values.shape != (*y.shape, 2, 2):
            raise TableError(field, f"shape {values.shape}, expected ({y.size}, 2, 2)")
    flange = np.isfinite(table.gap[..., FLANGE])
    for field in FIELDS:
        values = getattr(table, field)
        for side in (LEFT, RIGHT):
            if not np.all(np.isfinite(values[:, side, TREAD])):
                bad = y[~np.isfinite(values[:, side, TREAD])][0]
                raise TableError(column_name(field, side, TREAD),
                                 f"not finite at y = {bad:.6g} m (the tread point always exists)")
            if not np.array_equal(np.isfinite(values[:, side, FLANGE]), flange[:, side]):
                raise TableError(column_name(field, side, FLANGE),
                                 "missing where the flange gap is given, or given where it is "
                                 "missing: a flange point has all four values or none")
    for side in (LEFT, RIGHT):
        if np.any(table.rolling_radius[:, side, TREAD] <= 0):
            raise TableError(column_name("rolling_radius", side, TREAD), "must be positive")
        if np.any(np.nanmin(table.gap[:, side], axis=1) < -1e-12):
            raise TableError(column_name("gap", side, TREAD), "gaps must not be negative")
    if table.symmetric:
        _check_mirrored(y, np.asarray(table.roll), {f: getattr(table, f) for f in FIELDS})


def _mirrored(y: NDArray[np.float64], roll: NDArray[np.float64],
              fields: dict[str, NDArray[np.float64]]) -> bool:
    """Whether a table's values pass :func:`_check_mirrored` (left/right alike)."""
    try:
        _check_mirrored(y, roll, fields)
    except TableError:
        return False
    return True


def _check_mirrored(y: NDArray[np.float64], roll: NDArray[np.float64],
                    fields: dict[str, NDArray[np.float64]]) -> None:
    """A symmetric table: y grid symmetric, roll odd, right wheel at y = left wheel at -y."""
    if y.shape != y[::-1].shape or not np.allclose(y, -y[::-1], rtol=0.0,
                                                   atol=SYMMETRY_TOLERANCE):
        raise TableError("y", "grid not symmetric about 0; declare the table asymmetric")
    if np.max(np.abs(roll + roll[::-1])) > SYMMETRY_TOLERANCE:
        raise TableError("roll", "not odd in y; declare the table asymmetric")
    for field in FIELDS:
        values = fields[field]
        left, right = values[:, LEFT], values[::-1, RIGHT]
        same_nan = np.array_equal(np.isnan(left), np.isnan(right))
        if not same_nan or np.nanmax(np.abs(left - right)) > SYMMETRY_TOLERANCE:
            raise TableError(f"right_*_{field}",
                             "right wheel at y differs from left wheel at -y; declare the "
                             "table asymmetric")
