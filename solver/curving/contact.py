"""Wheel/rail contact of one wheelset on a curve: patch geometry, creepages and forces.

MIT report App. F.1 and App. G, written in 3-D vector form so that the kinematics are
exact for a wheelset with yaw ψ (angle of attack) and roll φ on a curve of curvature κ:

* Each wheel has a tread and a flange patch (indexed [side, region], side 0 = left,
  region 0 = tread, geometry from :class:`solver.contact.table.ConstraintTable` at the net
  wheel/rail excursion of that wheel). A patch lies at the azimuth α on the wheel (a surface
  of revolution) where the wheel's normal meets the vertical axis of the curve, which is
  the axis of revolution of the rails: there the two surfaces share their normal (for
  κ → 0 the condition is n_x = 0; α ≈ ψ tan δ gives the contact-patch lead of eq. G-9).
* Slip in the frame turning with the track (rate -κV about the curve centre), per unit V:
  wheel material (1+β)/r0 · e_a × P, rail material κ e_z × (P - O); relative spin
  (1+β)/r0 e_a - κ e_z. Creepages (G-3..G-8) are their components along the contact-plane
  axes t1 (longitudinal), t2 = n × t1 (lateral) and along n (spin). Both surfaces turn
  about their own axes, so the slip lies exactly in the common tangent plane and normal
  forces do no work: the power balance (F-30..F-33) holds to solver accuracy.
* Creep forces: the law ``wheel_rail.creep_law`` names, by its index in
  ``solver.creep.compiled.COMPILED_LAWS`` (App. G's heuristic,
  :func:`solver.creep.heuristic.creep_forces`, by default), with the patch's coefficients
  scaled to its normal load (G-10).

The per-patch arithmetic is one numba-compiled kernel (the curving solver evaluates it
hundreds of times per truck); :func:`wheelset_contact` wraps its output in named arrays.
The kernel calls the creep law as a global, not as an argument: a dispatcher passed as an
argument is typed by its address, which differs per process, so every process would miss
numba's on-disk cache, recompile and add another cache file (tests/curving/test_cache.py).
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
from numba import njit
from numpy.typing import NDArray

from solver.contact.table import ConstraintTable
from solver.creep.compiled import patch_creep

Array = NDArray[np.float64]

# Layout of the kernel's output per patch (last axis of a (2, 2, FIELDS) array).
POSITION, NORMAL, LONGITUDINAL, LATERAL, CREEPAGE, CREEP, FORCE, MOMENT = (
    slice(3 * i, 3 * i + 3) for i in range(8))
WORK, RADIUS, ANGLE, LOAD, AZIMUTH = 24, 25, 26, 27, 28
FIELDS = 29


@dataclass(frozen=True)
class CreepCoefficientSet:
    """Kalker coefficients (f11 N, f12 N·m, f22 N·m², f33 N) of every patch at
    ``nominal_load`` (N), already multiplied by the creep fraction, tabulated like the
    contact table: arrays of shape (n, 2 wheels, 2 regions) over its y grid. The kernel
    interpolates them at each wheel's excursion and scales them to the patch load as in
    (G-10): f11, f33 ∝ N^(2/3), f12 ∝ N, f22 ∝ N^(4/3) (Hertz: ab ∝ N^(2/3))."""

    f11: Array
    f12: Array
    f22: Array
    f33: Array
    nominal_load: float


@dataclass(frozen=True)
class ContactArrays:
    """A constraint table's fields as plain arrays for the kernel (built once per table);
    missing flange points filled from their neighbours (the kernel loads them only in
    flange contact). ``lateral_position``: along the axle from the wheelset centre, m."""

    y: Array
    lateral_position: Array
    rolling_radius: Array
    contact_angle: Array
    roll: Array

    @classmethod
    def of(cls, table: ConstraintTable) -> ContactArrays:
        def filled(name: str) -> Array:
            return np.ascontiguousarray(table.filled(name))
        return cls(np.ascontiguousarray(table.y), filled("lateral_position"),
                   filled("rolling_radius"), filled("contact_angle"),
                   np.ascontiguousarray(table.roll))


@dataclass(frozen=True)
class PatchState:
    """Kernel output with names; vectors (2, 2, 3) in the track frame, scalars (2, 2).

    position: patch centre relative to the wheelset centre, m. normal: into the wheel.
    longitudinal, lateral: contact-plane axes t1, t2. creepage: (ξx, ξy, ξsp [1/m]).
    creep: (F_x', F_y' [N], M_z' [N·m]) on the wheel in contact-plane axes. force, moment:
    total patch force on the wheel and its moment about the wheelset centre. work: J/m.
    radius, angle: rolling radius (m) and contact angle δ in the wheelset frame (rad).
    normal_load: N. azimuth: α of the patch on the wheel circle, rad.
    """

    data: Array
    axle: Array  # (3,) direction of the wheelset axle in the track frame

    @property
    def position(self) -> Array:
        return self.data[..., POSITION]

    @property
    def normal(self) -> Array:
        return self.data[..., NORMAL]

    @property
    def longitudinal(self) -> Array:
        return self.data[..., LONGITUDINAL]

    @property
    def lateral(self) -> Array:
        return self.data[..., LATERAL]

    @property
    def creepage(self) -> Array:
        return self.data[..., CREEPAGE]

    @property
    def creep(self) -> Array:
        return self.data[..., CREEP]

    @property
    def force(self) -> Array:
        return self.data[..., FORCE]

    @property
    def moment(self) -> Array:
        return self.data[..., MOMENT]

    @property
    def work(self) -> Array:
        return self.data[..., WORK]

    @property
    def radius(self) -> Array:
        return self.data[..., RADIUS]

    @property
    def angle(self) -> Array:
        return self.data[..., ANGLE]

    @property
    def normal_load(self) -> Array:
        return self.data[..., LOAD]

    @property
    def azimuth(self) -> Array:
        return self.data[..., AZIMUTH]


def wheelset_contact(arrays: ContactArrays, excursions: Array, lateral: float, yaw: float,
                     spin: float, curvature: float, nominal_radius: float, loads: Array,
                     coefficients: CreepCoefficientSet, friction: float, law: int = 0
                     ) -> PatchState:
    """All four patches of a wheelset (module docstring).

    ``excursions``: net wheel/rail lateral excursion of the left and right wheel (m, clipped
    to the table); ``lateral``: wheelset centre offset from the track centre line (m);
    ``yaw``: angle of attack (rad); ``spin``: β with Ω = (1+β)V/r0; ``loads``: normal
    load of each patch (2, 2), N; ``law``: index of the creep law in
    ``solver.creep.compiled.COMPILED_LAWS`` (0 = App. G's heuristic).
    """
    out, axle = np.empty((2, 2, FIELDS)), np.empty(3)
    _patches(arrays.y, arrays.lateral_position, arrays.rolling_radius, arrays.contact_angle,
             arrays.roll, excursions, lateral, yaw, spin, curvature,
             nominal_radius, loads, coefficients.f11, coefficients.f12, coefficients.f22,
             coefficients.f33, coefficients.nominal_load, friction, law, out, axle)
    return PatchState(out, axle)


# Untyped on purpose: numba infers the argument types; @njit is untyped to mypy.
@njit(cache=True)
def _interp_row(y, x):  # type: ignore[no-untyped-def]  # numba kernel: numba types the arguments at compile time
    """Index and weight of linear interpolation at x on the increasing grid y (clipped)."""
    x = min(max(x, y[0]), y[-1])
    i = min(max(np.searchsorted(y, x) - 1, 0), y.size - 2)
    return i, (x - y[i]) / (y[i + 1] - y[i])


# Untyped on purpose: numba infers the argument types; @njit is untyped to mypy.
@njit(cache=True)
def _surface(radius, axial, angle, side_sign, azimuth, rot, point, normal):  # type: ignore[no-untyped-def]  # numba kernel: numba types the arguments at compile time
    """Track-frame point and inward normal at ``azimuth`` on a wheel circle."""
    sa, ca = np.sin(azimuth), np.cos(azimuth)
    pw = (radius * sa, axial, -radius * ca)
    cd, sd = np.cos(angle), np.sin(angle)
    nw = (-cd * sa, -side_sign * sd, cd * ca)
    for r in range(3):
        point[r] = rot[r, 0] * pw[0] + rot[r, 1] * pw[1] + rot[r, 2] * pw[2]
        normal[r] = rot[r, 0] * nw[0] + rot[r, 1] * nw[1] + rot[r, 2] * nw[2]


# Untyped on purpose: numba infers the argument types; @njit is untyped to mypy.
@njit(cache=True)
def _azimuth_condition(radius, axial, angle, side_sign, azimuth, rot, lateral, curvature,  # type: ignore[no-untyped-def]  # numba kernel: numba types the arguments at compile time
                       point, normal):
    _surface(radius, axial, angle, side_sign, azimuth, rot, point, normal)
    return (normal[0] * (1.0 + curvature * (lateral + point[1]))
            - curvature * normal[1] * point[0])


# Untyped on purpose: numba infers the argument types; @njit is untyped to mypy.
@njit(cache=True)
def _cross(a, b, out):  # type: ignore[no-untyped-def]  # numba kernel: numba types the arguments at compile time
    out[0] = a[1] * b[2] - a[2] * b[1]
    out[1] = a[2] * b[0] - a[0] * b[2]
    out[2] = a[0] * b[1] - a[1] * b[0]


# Untyped on purpose: numba infers the argument types; @njit is untyped to mypy.
@njit(cache=True)
def _patches(y, lateral_position, rolling_radius, contact_angle, roll_table, excursions,  # type: ignore[no-untyped-def]  # numba kernel: numba types the arguments at compile time
             lateral, yaw, spin, curvature, r0, loads, f11, f12, f22, f33, nominal_load,
             friction, law, out, axle):
    mean_i, mean_w = _interp_row(y, 0.5 * (excursions[0] + excursions[1]))
    roll = roll_table[mean_i] * (1 - mean_w) + roll_table[mean_i + 1] * mean_w
    cy, sy, cr, sr = np.cos(yaw), np.sin(yaw), np.cos(roll), np.sin(roll)
    rot = np.array([[cy, -sy * cr, sy * sr], [sy, cy * cr, -cy * sr], [0.0, sr, cr]])
    axle[:] = rot[:, 1]
    omega = (1.0 + spin) / r0
    point, normal, trial_p, trial_n = np.empty(3), np.empty(3), np.empty(3), np.empty(3)
    t1, t2, slip, tmp, force = np.empty(3), np.empty(3), np.empty(3), np.empty(3), np.empty(3)
    for side in range(2):
        sign = 1.0 if side == 0 else -1.0
        i, w = _interp_row(y, excursions[side])
        for region in range(2):
            radius = (rolling_radius[i, side, region] * (1 - w)
                      + rolling_radius[i + 1, side, region] * w)
            angle = (contact_angle[i, side, region] * (1 - w)
                     + contact_angle[i + 1, side, region] * w)
            axial = sign * (lateral_position[i, side, region] * (1 - w)
                            + lateral_position[i + 1, side, region] * w)
            azimuth = 0.0
            for _ in range(3):
                f0 = _azimuth_condition(radius, axial, angle, sign, azimuth, rot, lateral,
                                        curvature, trial_p, trial_n)
                f1 = _azimuth_condition(radius, axial, angle, sign, azimuth + 1e-6, rot,
                                        lateral, curvature, trial_p, trial_n)
                azimuth -= f0 * 1e-6 / (f1 - f0)
            _surface(radius, axial, angle, sign, azimuth, rot, point, normal)
            # slip = ω e_a × P - (κ e_z × (P + C) - e_x), C = (0, lateral, 0)
            _cross(axle, point, slip)
            slip[0] = omega * slip[0] + curvature * (point[1] + lateral) + 1.0
            slip[1] = omega * slip[1] - curvature * point[0]
            slip[2] = omega * slip[2]
            t1[0], t1[1], t1[2] = (1.0 - normal[0] * normal[0], -normal[0] * normal[1],
                                   -normal[0] * normal[2])
            t1 /= np.sqrt(t1[0] ** 2 + t1[1] ** 2 + t1[2] ** 2)
            _cross(normal, t1, t2)
            xi_x = slip[0] * t1[0] + slip[1] * t1[1] + slip[2] * t1[2]
            xi_y = slip[0] * t2[0] + slip[1] * t2[1] + slip[2] * t2[2]
            xi_sp = (omega * (axle[0] * normal[0] + axle[1] * normal[1] + axle[2] * normal[2])
                     - curvature * normal[2])
            load = max(loads[side, region], 0.0)
            ratio = load / nominal_load
            r23 = ratio ** (2.0 / 3.0)
            a11 = r23 * (f11[i, side, region] * (1 - w) + f11[i + 1, side, region] * w)
            a12 = ratio * (f12[i, side, region] * (1 - w) + f12[i + 1, side, region] * w)
            a22 = r23 * r23 * (f22[i, side, region] * (1 - w) + f22[i + 1, side, region] * w)
            a33 = r23 * (f33[i, side, region] * (1 - w) + f33[i + 1, side, region] * w)
            fx, fy, mz = patch_creep(xi_x, xi_y, xi_sp, load, a11, a12, a22, a33, friction,
                                     law)
            nl = loads[side, region]
            for r in range(3):
                force[r] = nl * normal[r] + fx * t1[r] + fy * t2[r]
            _cross(point, force, tmp)
            o = out[side, region]
            o[0:3] = point
            o[3:6] = normal
            o[6:9] = t1
            o[9:12] = t2
            o[12] = xi_x
            o[13] = xi_y
            o[14] = xi_sp
            o[15] = fx
            o[16] = fy
            o[17] = mz
            o[18:21] = force
            o[21:24] = tmp + mz * normal
            o[WORK] = -(fx * xi_x + fy * xi_y + mz * xi_sp)
            o[RADIUS] = radius
            o[ANGLE] = angle
            o[LOAD] = nl
            o[AZIMUTH] = azimuth
