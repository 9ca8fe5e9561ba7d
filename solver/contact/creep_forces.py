"""Creep forces of a wheelset at one position on tangent track, patch by patch.

``creep_forces('s1002/uic60', y=5e-3, yaw=12e-3, normal_load=1e4, speed=2, friction=0.3,
creep_law='fastsim')`` answers what a contact engineer checks (the Manchester contact
benchmark's quantities, Shackleton & Iwnicki 2008): per wheel and patch (tread, flange,
and the second zone where the clearance has another local minimum, ``REGIONS``) the contact
point, contact angle, Hertz semi-axes, creepages, normal force and the creep forces, and
their sums on the wheelset in track axes.

- Geometry: the rigid contact table of the pair (``solver.contact.geometry``) at ``y`` gives
  the wheelset roll φ and, per patch, the rolling radius r, the contact angle δ (wheelset
  frame), the position along the axle, the profile curvatures and the clearance g above the
  wheel's contact,
  interpolated linearly between the table's nodes (``NEAREST_NODE``).
  The yaw ψ moves the patch round the wheel to the azimuth α where the wheel's normal is
  perpendicular to the track (n_x = 0; the same condition as ``solver.curving.contact`` at
  curvature 0), solved by Newton's method: n_x = -cos ψ cos δ sin α + sin ψ sin φ cos δ
  cos α ± sin ψ cos φ sin δ (+ left wheel). The table's points are those of the unyawed
  wheelset (the yaw's effect on where the wheel touches the rail, second order in ψ, is
  not tabulated).
- Loads: each wheel carries the vertical load Q (N) given; a region touches when its
  clearance is smaller than the wheel's approach d and carries the Hertz load
  N_i = K_i ((d - g_i) n_z,i)^{3/2} (the normal approach of an inclined patch), with
  K_i from the Hertz ellipse at unit load (approach δ = p0 b K(e)/E*, b the minor semi-axis:
  Johnson, Contact Mechanics, 1985, §4.2); d solves Σ N_i n_z,i = Q. The vertical parts of
  the creep forces are not fed back into the load split.
- Kinematics (per unit speed V, rigid wheelset, pitch rate Ω = (1 - ξ0) V/r0 with r0 the
  mean rolling radius of the centred wheelset and ξ0 the ``longitudinal_creepage``, 0 for
  pure rolling): slip of the wheel material at the patch
  s = e_x + (Ω/V) e_a × P, creepages ξ = s·t1, η = s·t2 along t1 = e_x and t2 = n × t1, spin
  φ_n = (Ω/V) e_a·n (1/m).
- Forces: the creep law chosen (``solver.creep``) on the loaded ellipse; the force on the
  wheel of a patch is N n + F_x t1 + F_s t2 and its moment M_n n.
"""

from __future__ import annotations

import math
from functools import lru_cache
from typing import Literal

import numpy as np
from numba import njit
from numpy.typing import NDArray
from pydantic import BaseModel, Field
from scipy.special import ellipk

from solver.contact.geometry import LEFT, RIGHT, ZONE_SEPARATION, ContactTable
from solver.contact.hertz import contact_ellipse, wheel_longitudinal_curvature
from solver.contact.patches import at_displacement, points_at
from solver.contact.report import PairNames, pair_table
from solver.creep import creep_law as law_named

Array = NDArray[np.float64]
SHEAR_MODULUS = 8.2e10
"""Shear modulus of wheel and rail steel (Pa), the Manchester benchmark's 82 GPa."""
POISSON = 0.28
"""Poisson's ratio of the Manchester benchmark."""
NEAREST_NODE = 0.5
"""A region has a patch where it holds a genuine minimum at the table node nearer to y (its
interpolated interior flag ≥ 0.5): within half a table step of a jump of the contact point
its geometry is interpolated across the jump."""
_SIDE_SIGN = np.array([[1.0], [-1.0]])
REGIONS = ("tread", "flange", "second-zone")
"""Patches of a wheel: its tread and flange regions' points and the second contact zone
(``ContactPoints.second_zone``: tread and throat of S1002/UIC60 near y = 5 mm)."""
_FIELDS = ("wheel_position", "rail_position", "lateral_position", "rolling_radius",
           "contact_angle")
_AZIMUTH_ITERATIONS = 6
"""Newton steps on n_x(α) = 0 from α = 0 (|α| ≲ ψ tan δ: converged to rounding)."""
_APPROACH_ITERATIONS = 60
_APPROACH_TOLERANCE = 1.0e-10
"""Relative tolerance on the vertical load balance of a wheel in two-region contact."""


class PatchForces(BaseModel):
    """One contact patch of one wheel (SI; forces and moment on the wheel)."""

    side: Literal["left", "right"] = Field(description="Wheel the patch is on")
    region: Literal["tread", "flange", "second-zone"] = Field(
        description="Contact region of the wheel, or its second contact zone (a second "
                    "local minimum of the clearance, e.g. tread and throat)")
    wheel_position: float = Field(description="Profile coordinate of the point on the wheel, m")
    rail_position: float = Field(description="Profile coordinate of the point on the rail, m")
    lateral_position: float = Field(
        description="Track-frame lateral coordinate of the point, towards that wheel's field "
                    "side from the track centre line, m")
    longitudinal_position: float = Field(
        description="Patch centre ahead of the wheelset centre (yaw's lead), m")
    rolling_radius: float = Field(description="Rolling radius at the point, m")
    contact_angle: float = Field(description="δ in the wheelset frame, rad")
    contact_plane_angle: float = Field(
        description="Inclination of the contact plane to the track plane (δ ± roll), rad")
    semi_axis_longitudinal: float = Field(description="Hertz semi-axis a (rolling), m")
    semi_axis_lateral: float = Field(description="Hertz semi-axis b (lateral), m")
    longitudinal_creepage: float = Field(description="ξ, -")
    lateral_creepage: float = Field(description="η in the contact plane, -")
    spin_creepage: float = Field(description="φ about the normal, 1/m")
    normal_force: float = Field(description="FN, N")
    longitudinal_force: float = Field(description="FX along the rolling direction, N")
    lateral_force: float = Field(description="FS lateral in the contact plane, N")
    spin_moment: float = Field(description="MN about the normal, N·m")
    force: list[float] = Field(description="Total patch force in track axes (x, y, z), N")


class WheelForces(BaseModel):
    """The sum over one wheel's patches in track axes (N)."""

    side: Literal["left", "right"] = Field(description="Wheel")
    longitudinal: float = Field(description="X (forward), N")
    lateral: float = Field(description="Y (towards the left rail), N")
    vertical: float = Field(description="Z (up), N")
    lateral_to_vertical: float = Field(description="Y/Q of the wheel (L/V), -")


class WheelsetForces(BaseModel):
    """Creep forces of a wheelset at one position (module docstring), SI."""

    y: float = Field(description="Lateral displacement, m, positive towards the left rail")
    yaw: float = Field(description="Yaw angle, rad, positive counter-clockwise from above")
    roll: float = Field(description="Wheelset roll from the contact geometry, rad")
    vertical_load: list[float] = Field(description="Vertical load of the left and right wheel, N")
    speed: float = Field(description="Rolling speed, m/s")
    friction: float = Field(description="Coefficient of friction, -")
    creep_law: str = Field(description="Creep law the forces were computed with")
    longitudinal_creepage: float = Field(description="Imposed ξ0 at the nominal radius, -")
    patches: list[PatchForces] = Field(description="Loaded patches, left wheel first")
    wheels: list[WheelForces] = Field(description="Sums per wheel, left then right")
    force: list[float] = Field(description="Sum on the wheelset in track axes (x, y, z), N")
    moment: list[float] = Field(
        description="Moment about the wheelset centre in track axes (x, y, z), N·m")


@lru_cache(maxsize=16)
def _pair(pair: str) -> ContactTable:
    return pair_table(PairNames.parse(pair))


@lru_cache(maxsize=16)
def _pair_radius(pair: str) -> float:
    return centred_rolling_radius(_pair(pair))


def _cross(u: Array, v: Array) -> Array:
    """u × v over the last axis (length 3), broadcast (cheaper than np.cross on 2×2×3)."""
    return np.stack([u[..., 1] * v[..., 2] - u[..., 2] * v[..., 1],
                     u[..., 2] * v[..., 0] - u[..., 0] * v[..., 2],
                     u[..., 0] * v[..., 1] - u[..., 1] * v[..., 0]], axis=-1)


def centred_rolling_radius(table: ContactTable) -> float:
    """Mean rolling radius of the two wheels' contacts at y = 0 (m): pure rolling's r0."""
    centre = int(np.argmin(np.abs(table.y)))
    p = table.points
    region = np.argmin(np.where(p.interior[centre], p.gap[centre], np.inf), axis=1)
    return float(p.rolling_radius[centre, (LEFT, RIGHT), region].mean())


# Untyped on purpose: numba infers the argument types; @njit is untyped to mypy.
@njit(cache=True)
def _kinematics_kernel(radius, axial, angle, roll, yaw, omega, out):  # type: ignore[no-untyped-def]  # numba kernel: numba infers its types at compile time
    """Per patch [side, region]: point, normal, t1, t2 (track axes) and ξ, η, φ into
    ``out[side, region, 0:15]`` (module docstring's kinematics)."""
    cy, sy, cr, sr = math.cos(yaw), math.sin(yaw), math.cos(roll), math.sin(roll)
    rot = np.array([[cy, -sy * cr, sy * sr], [sy, cy * cr, -cy * sr], [0.0, sr, cr]])
    for side in range(2):
        sign = 1.0 if side == 0 else -1.0
        for region in range(angle.shape[1]):
            cd, sd = math.cos(angle[side, region]), math.sin(angle[side, region])
            p_coef, q_coef, r_coef = -cy * cd, sy * sr * cd, sign * sy * cr * sd
            alpha = 0.0
            for _ in range(_AZIMUTH_ITERATIONS):
                f = p_coef * math.sin(alpha) + q_coef * math.cos(alpha) + r_coef
                alpha -= f / (p_coef * math.cos(alpha) - q_coef * math.sin(alpha))
            sa, ca = math.sin(alpha), math.cos(alpha)
            r = radius[side, region]
            pw = (r * sa, axial[side, region], -r * ca)
            nw = (-cd * sa, -sign * sd, cd * ca)
            o = out[side, region]
            for k in range(3):
                o[k] = rot[k, 0] * pw[0] + rot[k, 1] * pw[1] + rot[k, 2] * pw[2]
                o[3 + k] = rot[k, 0] * nw[0] + rot[k, 1] * nw[1] + rot[k, 2] * nw[2]
            # slip = e_x + (Ω/V) e_a × P with e_a = rot[:, 1]
            slip = (1.0 + omega * (rot[1, 1] * o[2] - rot[2, 1] * o[1]),
                    omega * (rot[2, 1] * o[0] - rot[0, 1] * o[2]),
                    omega * (rot[0, 1] * o[1] - rot[1, 1] * o[0]))
            t1 = (1.0 - o[3] * o[3], -o[3] * o[4], -o[3] * o[5])
            size = math.sqrt(t1[0] ** 2 + t1[1] ** 2 + t1[2] ** 2)
            o[6], o[7], o[8] = t1[0] / size, t1[1] / size, t1[2] / size
            o[9] = o[4] * o[8] - o[5] * o[7]
            o[10] = o[5] * o[6] - o[3] * o[8]
            o[11] = o[3] * o[7] - o[4] * o[6]
            o[12] = slip[0] * o[6] + slip[1] * o[7] + slip[2] * o[8]
            o[13] = slip[0] * o[9] + slip[1] * o[10] + slip[2] * o[11]
            o[14] = omega * (rot[0, 1] * o[3] + rot[1, 1] * o[4] + rot[2, 1] * o[5])


def _kinematics(radius: Array, axial: Array, angle: Array, roll: float, yaw: float,
                omega: float) -> dict[str, Array]:
    """Point, normal, axes and creepages of the patches (module docstring); inputs
    (2 sides, regions), vectors (2, regions, 3) in track axes."""
    out = np.empty((*angle.shape, 15))
    _kinematics_kernel(np.ascontiguousarray(radius), np.ascontiguousarray(axial),
                       np.ascontiguousarray(angle), roll, yaw, omega, out)
    return {"point": out[..., 0:3], "normal": out[..., 3:6], "t1": out[..., 6:9],
            "t2": out[..., 9:12], "xi": out[..., 12], "eta": out[..., 13], "phi": out[..., 14]}


def _zones(table: ContactTable, y: float, youngs: float, poisson: float
           ) -> tuple[dict[str, Array], Array, Array, Array]:
    """Per side and ``REGIONS`` (2, 3): the point fields, the clearance above the wheel's
    contact and the unit-load Hertz semi-axes (NaN where no patch can form: a region
    without a genuine minimum at the nearer node, ``NEAREST_NODE``, or surfaces not convex
    towards each other). The second zone counts where it lies apart (``ZONE_SEPARATION``
    along the wheel) from the regions' points, so that no point is taken twice."""
    names = (*_FIELDS, "wheel_curvature", "rail_curvature")
    regions = points_at(table, y, (*names, "gap", "interior"))
    zone = points_at(table, y, names, table.points.second_zone)
    zone_gap = at_displacement(table, y, table.points.second_gap)
    fields = {n: np.column_stack([regions[n], zone[n]]) for n in names}
    apart = np.all((np.abs(regions["wheel_position"] - zone["wheel_position"][:, None])
                    >= ZONE_SEPARATION) | (regions["interior"] < NEAREST_NODE), axis=1)
    exists = np.column_stack([regions["interior"] >= NEAREST_NODE,
                              apart & np.isfinite(zone_gap)])
    lateral = fields["wheel_curvature"] + fields["rail_curvature"]
    valid = exists & np.isfinite(lateral) & (lateral > 0)
    longitudinal = wheel_longitudinal_curvature(np.where(valid, fields["rolling_radius"], 1.0),
                                                np.where(valid, fields["contact_angle"], 0.0))
    a, b = contact_ellipse(np.ones(valid.shape), longitudinal, np.where(valid, lateral, 1.0),
                           youngs, poisson)
    gap = np.column_stack([regions["gap"], zone_gap])
    return fields, gap, np.where(valid, a, np.nan), np.where(valid, b, np.nan)


def _unit_approach(a: Array, b: Array, youngs_modulus: float, poisson: float) -> Array:
    """Hertz approach (m) of ellipses a, b found at unit load: δ = p0 b_min K(e) / E*."""
    minor, major = np.minimum(a, b), np.maximum(a, b)
    e_star = youngs_modulus / (2.0 * (1.0 - poisson ** 2))
    p0 = 3.0 / (2.0 * np.pi * a * b)
    result: Array = p0 * minor * ellipk(1.0 - (minor / major) ** 2) / e_star
    return result


def _wheel_loads(load: float, gap: Array, vertical: Array, unit_approach: Array) -> Array:
    """Normal forces of one wheel's candidate regions (module docstring): ``gap`` (m),
    ``vertical`` n_z and ``unit_approach`` (m at 1 N) per region, NaN/inf where none."""
    forces = np.zeros(gap.shape)
    candidates = [k for k in range(gap.size) if math.isfinite(gap[k])
                  and math.isfinite(unit_approach[k]) and vertical[k] > 0]
    if not candidates:
        return forces
    g = [float(gap[k]) for k in candidates]
    nz = [float(vertical[k]) for k in candidates]
    d1 = [float(unit_approach[k]) for k in candidates]
    primary = g.index(min(g))
    if len(candidates) == 1:
        forces[candidates[0]] = load / nz[0]
        return forces
    # the primary region alone would need this approach; sharing needs less
    d = g[primary] + d1[primary] * (load / nz[primary]) ** (2.0 / 3.0) / nz[primary]
    for _ in range(_APPROACH_ITERATIONS):  # Newton on a convex, rising balance: from above
        pen = [max((d - gi) * ni, 0.0) for gi, ni in zip(g, nz, strict=True)]
        loads = [(p / di) ** 1.5 for p, di in zip(pen, d1, strict=True)]
        residual = sum(f * ni for f, ni in zip(loads, nz, strict=True)) - load
        if abs(residual) <= _APPROACH_TOLERANCE * load:
            break
        slope = sum(1.5 * f / p * ni * ni for f, p, ni in zip(loads, pen, nz, strict=True)
                    if p > 0)
        d -= residual / slope
    for k, gi, ni, di in zip(candidates, g, nz, d1, strict=True):
        forces[k] = (max((d - gi) * ni, 0.0) / di) ** 1.5
    return forces


def creep_forces(pair_or_table: str | ContactTable, *, y: float, yaw: float = 0.0,
                 normal_load: float | tuple[float, float], speed: float, friction: float,
                 creep_law: str = "fastsim", shear_modulus: float = SHEAR_MODULUS,
                 poisson: float = POISSON, longitudinal_creepage: float = 0.0,
                 law_options: dict[str, object] | None = None) -> WheelsetForces:
    """Creep forces of a wheelset at lateral displacement ``y`` (m) and ``yaw`` (rad) on
    the pair 'WHEEL/RAIL' (default layout) or a contact table (module docstring).

    ``normal_load``: vertical load per wheel (N; one value or (left, right)); ``speed``
    (m/s); ``friction`` μ; ``creep_law`` a name of ``solver.creep.CREEP_LAW_NAMES`` with
    ``law_options``; ``longitudinal_creepage`` ξ0 of the wheelset (0: pure rolling).
    """
    if isinstance(pair_or_table, str):
        table, r0 = _pair(pair_or_table), _pair_radius(pair_or_table)
    else:
        table, r0 = pair_or_table, centred_rolling_radius(pair_or_table)
    if not table.y[0] <= y <= table.y[-1]:
        raise ValueError(f"y = {y * 1e3:.3g} mm lies outside the contact table "
                         f"[{table.y[0] * 1e3:.3g}, {table.y[-1] * 1e3:.3g}] mm")
    loads_q = np.broadcast_to(np.asarray(normal_load, dtype=float), (2,))
    if np.any(loads_q <= 0) or speed <= 0 or friction <= 0:
        raise ValueError("normal_load, speed and friction must be positive")
    law = law_named(creep_law, **(law_options or {}))
    youngs = 2.0 * shear_modulus * (1.0 + poisson)
    roll = float(np.interp(y, table.y, table.roll))
    field, gap, unit_a, unit_b = _zones(table, y, youngs, poisson)
    present = np.isfinite(unit_a) & np.isfinite(gap)
    gap = np.where(present, gap, np.inf)
    gap = gap - np.min(gap, axis=1, keepdims=True)  # the wheel's contact: 0
    axial = _SIDE_SIGN * (table.layout.wheel_offset + field["wheel_position"])  # along e_a
    radius = np.where(np.isfinite(unit_a), field["rolling_radius"], table.layout.nominal_radius)
    angle = np.where(np.isfinite(unit_a), field["contact_angle"], 0.0)
    omega = (1.0 - longitudinal_creepage) / r0
    kin = _kinematics(radius, np.where(np.isfinite(axial), axial, 0.0), angle, roll, yaw,
                      omega)
    approach = _unit_approach(unit_a, unit_b, youngs, poisson)
    normal_force = np.stack([_wheel_loads(float(loads_q[s]), gap[s],
                                          kin["normal"][s, :, 2], approach[s])
                             for s in (LEFT, RIGHT)])
    loaded = normal_force > 0
    scale = np.cbrt(np.where(loaded, normal_force, 1.0))
    a = np.where(loaded, unit_a * scale, 0.0)
    b = np.where(loaded, unit_b * scale, 0.0)
    fx, fs, mn = law(kin["xi"], kin["eta"], kin["phi"], normal_force, a, b, friction=friction,
                     shear_modulus=shear_modulus, poisson=poisson, speed=speed)
    force = (normal_force[..., None] * kin["normal"] + fx[..., None] * kin["t1"]
             + fs[..., None] * kin["t2"])
    moment = _cross(kin["point"], force) + mn[..., None] * kin["normal"]
    rows = [_patch_row(s, r, field, kin, a, b, normal_force, fx, fs, mn, force)
            for s in (LEFT, RIGHT) for r in range(len(REGIONS)) if loaded[s, r]]
    wheels = [WheelForces(side="left" if s == LEFT else "right",
                          longitudinal=float(force[s, :, 0].sum()),
                          lateral=float(force[s, :, 1].sum()),
                          vertical=float(force[s, :, 2].sum()),
                          lateral_to_vertical=float(force[s, :, 1].sum() / force[s, :, 2].sum()))
              for s in (LEFT, RIGHT)]
    return WheelsetForces(
        y=y, yaw=yaw, roll=roll, vertical_load=loads_q.tolist(), speed=speed,
        friction=friction, creep_law=creep_law, longitudinal_creepage=longitudinal_creepage,
        patches=rows, wheels=wheels, force=force.sum(axis=(0, 1)).tolist(),
        moment=moment.sum(axis=(0, 1)).tolist())


def _patch_row(s: int, r: int, field: dict[str, Array], kin: dict[str, Array], a: Array,
               b: Array, normal_force: Array, fx: Array, fs: Array, mn: Array,
               force: Array) -> PatchForces:
    n = kin["normal"][s, r]
    return PatchForces(
        side="left" if s == LEFT else "right", region=REGIONS[r],
        wheel_position=float(field["wheel_position"][s, r]),
        rail_position=float(field["rail_position"][s, r]),
        lateral_position=float(field["lateral_position"][s, r]),
        longitudinal_position=float(kin["point"][s, r, 0]),
        rolling_radius=float(field["rolling_radius"][s, r]),
        contact_angle=float(field["contact_angle"][s, r]),
        contact_plane_angle=float(math.atan2(-_SIDE_SIGN[s, 0] * n[1], n[2])),
        semi_axis_longitudinal=float(a[s, r]), semi_axis_lateral=float(b[s, r]),
        longitudinal_creepage=float(kin["xi"][s, r]), lateral_creepage=float(kin["eta"][s, r]),
        spin_creepage=float(kin["phi"][s, r]), normal_force=float(normal_force[s, r]),
        longitudinal_force=float(fx[s, r]), lateral_force=float(fs[s, r]),
        spin_moment=float(mn[s, r]), force=force[s, r].tolist())
