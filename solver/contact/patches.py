"""Contact patches of a tabulated profile pair: Hertz ellipse and Kalker coefficients.

At a lateral displacement y the table gives, per wheel and region (tread, flange), the
rolling radius r, contact angle δ and the lateral profile curvatures; with the normal load N
of each patch the Hertz ellipse follows (``solver.contact.hertz``: Σ1/R_x = cos δ / r for the
wheel on tangent rail, Σ1/R_y = wheel + rail profile curvature) and from it Kalker's linear
coefficients (``solver.creep.kalker``). Flange patches have a/b capped at 10 (MIT report,
Table 2.3 note: 'The contact patch ellipse (a/b) ratio for the flange patch is limited to
10'). Coefficients are full Kalker: the caller applies its creep fraction.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
from numpy.typing import ArrayLike, NDArray

from solver.contact.geometry import FLANGE, ContactTable
from solver.contact.hertz import contact_ellipse, wheel_longitudinal_curvature
from solver.creep.kalker import CreepCoefficients, creep_coefficients

FLANGE_ASPECT_LIMIT = 10.0
"""MIT report Table 2.3 note: flange patch a/b limited to 10 (British Rail calculations)."""
STEEL_YOUNGS_MODULUS = 2.07e11
"""Young's modulus of wheel and rail steel, 30e6 psi (Pa)."""
STEEL_POISSON_RATIO = 0.3


@dataclass(frozen=True)
class Patches:
    """Ellipse semi-axes a (rolling), b (lateral) in m and full-Kalker creep coefficients,
    each of shape y.shape + (2 wheels, 2 regions); NaN for a region whose best point is not
    a genuine local minimum of the clearance (no patch can form there)."""

    a: NDArray[np.float64]
    b: NDArray[np.float64]
    creep: CreepCoefficients


def at_displacement(table: ContactTable, y: ArrayLike, values: NDArray[np.float64]
                    ) -> NDArray[np.float64]:
    """A tabulated per-wheel, per-region field (shape (n, 2, 2), e.g. ``table.points.gap``)
    linearly interpolated at displacement(s) ``y`` (m) as ``np.interp`` does (clamped at the
    ends): shape y.shape + (2, 2)."""
    y = np.asarray(y, dtype=float)
    if y.ndim == 0:
        return _at_one(table.y, float(y), values)
    flat = values.reshape(values.shape[0], -1)
    columns = [np.interp(y, table.y, flat[:, j]) for j in range(flat.shape[1])]
    return np.stack(columns, axis=-1).reshape(y.shape + values.shape[1:])


def points_at(table: ContactTable, y: ArrayLike, names: tuple[str, ...],
              source: object | None = None) -> dict[str, NDArray[np.float64]]:
    """``ContactPoints`` fields ``names`` (``interior`` as 0/1) at displacement(s) ``y`` as
    ``at_displacement``, or those of ``source`` (e.g. ``table.points.second_zone``); one
    bracket for all of them when ``y`` is a single value (what ``creep_forces`` asks per
    position)."""
    y = np.asarray(y, dtype=float)
    origin = table.points if source is None else source
    if y.ndim == 0:
        grid = table.y
        j = min(max(int(np.searchsorted(grid, float(y), side="right")) - 1, 0), grid.size - 2)
        rows = np.stack([getattr(origin, n)[j:j + 2].astype(float) for n in names], axis=1)
        values = _at_one(grid[j:j + 2], float(y), rows)
        return dict(zip(names, values))
    return {n: at_displacement(table, y, getattr(origin, n).astype(float)) for n in names}


def _at_one(grid: NDArray[np.float64], y: float, values: NDArray[np.float64]
            ) -> NDArray[np.float64]:
    """``np.interp``'s value at one ``y`` for every column of ``values`` (first axis along
    ``grid``): its formula, its exact node values, and its fallbacks where infinite values
    make the slope NaN."""
    y = min(max(y, float(grid[0])), float(grid[-1]))
    j = min(max(int(np.searchsorted(grid, y, side="right")) - 1, 0), grid.size - 2)
    v0: NDArray[np.float64] = values[j]
    v1: NDArray[np.float64] = values[j + 1]
    if y == grid[j]:
        return v0.copy()
    if y == grid[j + 1]:
        return v1.copy()
    with np.errstate(invalid="ignore"):
        slope = (v1 - v0) / (grid[j + 1] - grid[j])
        result: NDArray[np.float64] = slope * (y - grid[j]) + v0
        if np.all(np.isfinite(result)):
            return result
        again = slope * (y - grid[j + 1]) + v1
    result = np.where(np.isnan(result), again, result)
    out: NDArray[np.float64] = np.where(np.isnan(result) & (v0 == v1), v0, result)
    return out


def ellipses(table: ContactTable, y: ArrayLike, normal_load: ArrayLike, *,
             youngs_modulus: float = STEEL_YOUNGS_MODULUS,
             poisson_ratio: float = STEEL_POISSON_RATIO, least_interior: float = 1.0
             ) -> tuple[NDArray[np.float64], NDArray[np.float64]]:
    """Hertz semi-axes (a rolling, b lateral; m) of the tread and flange patches of both
    wheels at displacement(s) ``y`` (m) under ``normal_load`` (N, broadcast to
    y.shape + (2, 2)); NaN where the region has no patch (``Patches``): where the region's
    interior flag, interpolated, is below ``least_interior`` (1: a genuine minimum at both
    neighbouring nodes; 0.5: at the nearer one)."""
    f = points_at(table, y, ("rolling_radius", "contact_angle", "wheel_curvature",
                             "rail_curvature", "interior"))
    longitudinal = wheel_longitudinal_curvature(f["rolling_radius"], f["contact_angle"])
    lateral = f["wheel_curvature"] + f["rail_curvature"]
    load = np.broadcast_to(np.asarray(normal_load, dtype=float), longitudinal.shape)
    valid = (f["interior"] >= least_interior) & (lateral > 0) & (load > 0)
    a, b = contact_ellipse(np.where(valid, load, 1.0), longitudinal,
                           np.where(valid, lateral, 1.0), youngs_modulus, poisson_ratio)
    return np.where(valid, a, np.nan), np.where(valid, b, np.nan)


def patches(table: ContactTable, y: ArrayLike, normal_load: ArrayLike, *,
            youngs_modulus: float = STEEL_YOUNGS_MODULUS,
            poisson_ratio: float = STEEL_POISSON_RATIO) -> Patches:
    """Tread and flange patches of both wheels at displacement(s) ``y`` (m) under
    ``normal_load`` (N, broadcast to y.shape + (2, 2)). Each region's geometry is linearly
    interpolated in the table (module docstring for the equations)."""
    a, b = ellipses(table, y, normal_load, youngs_modulus=youngs_modulus,
                    poisson_ratio=poisson_ratio)
    valid = np.isfinite(a)
    flange = np.zeros(a.shape, dtype=bool)
    flange[..., FLANGE] = True
    ratio = np.where(flange, np.minimum(a / b, FLANGE_ASPECT_LIMIT), a / b)
    area = a * b
    capped_a = np.where(valid, np.sqrt(area * ratio), 1.0)
    capped_b = np.where(valid, np.sqrt(area / ratio), 1.0)
    shear_modulus = youngs_modulus / (2.0 * (1.0 + poisson_ratio))
    creep = creep_coefficients(capped_a, capped_b, shear_modulus, poisson_ratio)
    creep = CreepCoefficients(*(np.where(valid, v, np.nan) for v in (
        creep.f11, creep.f12, creep.f22, creep.f33)))
    return Patches(a=a, b=b, creep=creep)
