"""The assembled curving equations in one compiled call (``solver.assembly.curving``).

:func:`equations` evaluates the scaled residuals of ``AssembledCurving`` and their exact
Jacobian: -K(q + κg - q_m) + Q_unbalanced, the nonlinear elements by type code
(:func:`element_force`), and every wheelset's contact outputs and block from the compiled
wheelset routine of ``solver.curving.wheelset`` scattered onto its (y, ψ) and own unknowns
(:func:`residuals`: the residuals alone); :func:`newton` is Newton's method on them with
the lateral step cap and backtracking line search of
``solver.curving.truck_kernel.newton``, iterates off the contact table rejected. The fixed
data travel as one tuple (:data:`FIELDS`).

The nonlinear elements (``solver.assembly.elements``) by type code (an integer, not a
function argument: numba would compile a kernel taking a function afresh in every process;
``solver.assembly.nonlinear_kernel``):
- :data:`COULOMB`: stick stiffness k in series with a slider of limit F entered
  quasi-statically from s = 0, f = clip(k·s, -F, F) (MIT Fig. H.7), its corners rounded
  over a force width w as ``solver.curving.smoothing.compact_clip``: exactly k·s while
  |k·s| ≤ F - w/2 (stuck), exactly ±F beyond F + w/2 (sliding), whatever F;
- :data:`CLEARANCE`: the stop of a clearance, f = k_s·(s - clip(s, -g, g)), with
  ``solver.curving.smoothing.compact_ramp`` over a width past each end of the gap: exactly
  zero while |s| ≤ g (the inner stiffness k_0 is linear and stays in K).
"""

from __future__ import annotations

import numpy as np
from numba import njit

from solver.curving.contact import FIELDS as CONTACT_FIELDS
from solver.curving.smoothing import (
    compact_clip,
    compact_clip_slope,
    compact_ramp,
    compact_ramp_slope,
)
from solver.curving.truck_kernel import _decreases
from solver.curving.wheelset import _jacobian, _outputs

FIELDS = ("scales", "rows", "jacobian_scales", "stiffness", "geometry", "offset", "external",
          "element_rows", "element_kinds", "element_stiffness", "element_limits",
          "element_widths", "wheelset_lateral", "wheelset_yaw", "per")
"""Order of the data tuple: variable and equation scalings (and their outer product), K of
the linear elements, g, the resting offsets q_m (misalignment), the unbalanced forces, the
nonlinear elements' rows, type codes, stiffnesses, limits and roundings, the positions of
each wheelset's y and ψ in q, and the number of contact unknowns per wheelset."""

COULOMB, CLEARANCE = 0, 1
"""Type codes of the nonlinear elements (module docstring)."""


# Untyped on purpose: numba infers the argument types; @njit is untyped to mypy.
@njit(cache=True)
def element_force(kind, stretch, stiffness, limit, width):
    """(f, df/ds) of the element of type ``kind`` at stretch s: ``stiffness`` k (Coulomb) or
    k_s (clearance), ``limit`` F or g, ``width`` the rounding (module docstring)."""
    if kind == COULOMB:
        v = stiffness * stretch
        return (compact_clip(v, -limit, limit, width),
                stiffness * compact_clip_slope(v, -limit, limit, width))
    return (stiffness * (compact_ramp(stretch - limit, width)
                         - compact_ramp(-stretch - limit, width)),
            stiffness * (compact_ramp_slope(stretch - limit, width)
                         + compact_ramp_slope(-stretch - limit, width)))


# Untyped on purpose: numba infers the argument types; @njit is untyped to mypy.
@njit(cache=True)
def equations(kernel, data, x, curvature, residual, jac):
    """Scaled residuals at scaled unknowns x into ``residual``, d(residual)/dx into ``jac``."""
    _evaluate(kernel, data, x, curvature, residual, jac, True)


# Untyped on purpose: numba infers the argument types; @njit is untyped to mypy.
@njit(cache=True)
def residuals(kernel, data, x, curvature, residual):
    """The scaled residuals of :func:`equations` alone (the wheelsets' outputs without their
    tangents, about a quarter of the cost), bitwise the same."""
    _evaluate(kernel, data, x, curvature, residual, np.empty((0, 0)), False)


# Untyped on purpose: numba infers the argument types; @njit is untyped to mypy.
@njit(cache=True)
def _evaluate(kernel, data, x, curvature, residual, jac, with_jacobian):
    """:func:`equations` (``with_jacobian``) or :func:`residuals`."""
    (scales, rows, jacobian_scales, stiffness, geometry, offset, external, element_rows,
     element_kinds, element_stiffness, element_limits, element_widths, wheelset_lateral,
     wheelset_yaw, per) = data
    n = stiffness.shape[0]
    u = x * scales
    absolute = u[:n] + curvature * geometry - offset
    residual[:] = 0.0
    residual[:n] = external - stiffness @ absolute
    if with_jacobian:
        jac[:, :] = 0.0
        jac[:n, :n] = -stiffness
    for e in range(element_kinds.size):
        row = element_rows[e]
        force, slope = element_force(element_kinds[e], row @ absolute, element_stiffness[e],
                                       element_limits[e], element_widths[e])
        for i in range(n):
            residual[i] -= row[i] * force
        if with_jacobian:
            for i in range(n):
                for j in range(n):
                    jac[i, j] -= slope * row[i] * row[j]
    size = 2 + per
    out, block = np.empty(size), np.empty((size, size))
    patches, axle = np.empty((2, 2, CONTACT_FIELDS)), np.empty(3)
    index = np.empty(size, dtype=np.int64)
    for w in range(wheelset_lateral.size):
        start = n + w * per
        index[0], index[1] = wheelset_lateral[w], wheelset_yaw[w]
        for k in range(per):
            index[2 + k] = start + k
        own = u[start:start + per].copy()
        if with_jacobian:
            _jacobian(*kernel, u[index[0]], u[index[1]], own, curvature, out, block)  # type: ignore[call-arg]  # mypy sees numba's Dispatcher.__call__ without *args
        else:
            _outputs(*kernel, u[index[0]], u[index[1]], own, curvature, out, patches, axle)  # type: ignore[call-arg]  # as above
        for a in range(size):
            residual[index[a]] += out[a]
        if with_jacobian:
            for a in range(size):
                for b in range(size):
                    jac[index[a], index[b]] += block[a, b]
    residual *= rows
    if with_jacobian:
        jac *= jacobian_scales


# Untyped on purpose: numba infers the argument types; @njit is untyped to mypy.
@njit(cache=True)
def newton(kernel, data, x, curvature, laterals, lateral_step, reach, tolerance,
           max_iterations):
    """Newton's method from scaled x: each step's wheelset lateral displacements (positions
    ``laterals``) capped at ``lateral_step`` (scaled), halved until the squared residual
    decreases (Armijo, ``solver.curving.truck_kernel``) with every wheelset within
    ``reach`` (m) of the track centre (on its contact table), given up below 1/1000 of a
    step or on a singular Jacobian; a shortened step's trials are residuals alone (its
    Jacobian evaluated once it is accepted). Returns the last iterate and its largest |residual|."""
    scales = data[0]
    n = x.size
    x = x.copy()
    residual, jac = np.empty(n), np.empty((n, n))
    trial, trial_jac = np.empty(n), np.empty((n, n))
    equations(kernel, data, x, curvature, residual, jac)
    for _ in range(max_iterations):
        if np.abs(residual).max() < tolerance:
            break
        try:
            step = np.linalg.solve(jac, -residual)
        except Exception:  # singular Jacobian: stop where we are
            break
        lateral = np.abs(step[laterals]).max()
        if lateral > lateral_step:
            step *= lateral_step / lateral
        norm, fraction = residual @ residual, 1.0
        candidate = x + step
        equations(kernel, data, candidate, curvature, trial, trial_jac)
        while not (_decreases(trial, norm, fraction)
                   and np.abs(candidate[laterals] * scales[laterals]).max() < reach):
            fraction /= 2
            if fraction < 1e-3:
                return x, np.abs(residual).max()
            candidate = x + fraction * step
            residuals(kernel, data, candidate, curvature, trial)
        x = candidate
        if fraction == 1.0:
            residual[:] = trial
            jac[:, :] = trial_jac
        else:
            equations(kernel, data, x, curvature, residual, jac)
    return x, np.abs(residual).max()
