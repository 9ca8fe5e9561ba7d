"""The assembled curving equations in one compiled call (``solver.assembly.curving``).

:func:`equations` evaluates the scaled residuals of ``AssembledCurving`` and their exact
Jacobian: -K(q + κg) + Q_unbalanced, the breakaway elements (force k·δ limited to ±T_b,
rounded as ``solver.curving.smoothing.smooth_clip``), and every wheelset's contact outputs
and block from the compiled wheelset routine of ``solver.curving.wheelset`` scattered onto
its (y, ψ) and own unknowns. The fixed data travel as one tuple (:data:`FIELDS`).
"""

from __future__ import annotations

import numpy as np
from numba import njit

from solver.curving.smoothing import smooth_clip, smooth_clip_slope
from solver.curving.wheelset import _jacobian

FIELDS = ("scales", "rows", "jacobian_scales", "stiffness", "geometry", "external",
          "limited_rows", "limited_stiffness", "limits", "widths", "wheelset_lateral",
          "wheelset_yaw", "per")
"""Order of the data tuple: variable and equation scalings (and their outer product), K of
the linear elements, g, the unbalanced forces, the breakaway rows, stiffnesses, limits and
roundings, the positions of each wheelset's y and ψ in q, and the number of contact
unknowns per wheelset."""


# Untyped on purpose: numba infers the argument types; @njit is untyped to mypy.
@njit(cache=True)
def equations(kernel, data, x, curvature, residual, jac):
    """Scaled residuals at scaled unknowns x into ``residual``, d(residual)/dx into ``jac``."""
    (scales, rows, jacobian_scales, stiffness, geometry, external, limited_rows,
     limited_stiffness, limits, widths, wheelset_lateral, wheelset_yaw, per) = data
    n = stiffness.shape[0]
    u = x * scales
    absolute = u[:n] + curvature * geometry
    residual[:] = 0.0
    jac[:, :] = 0.0
    residual[:n] = external - stiffness @ absolute
    jac[:n, :n] = -stiffness
    for e in range(limits.size):
        row = limited_rows[e]
        stretch = limited_stiffness[e] * (row @ absolute)
        force = smooth_clip(stretch, -limits[e], limits[e], widths[e])
        slope = limited_stiffness[e] * smooth_clip_slope(stretch, -limits[e], limits[e],
                                                         widths[e])
        for i in range(n):
            residual[i] -= row[i] * force
            for j in range(n):
                jac[i, j] -= slope * row[i] * row[j]
    size = 2 + per
    out, block = np.empty(size), np.empty((size, size))
    index = np.empty(size, dtype=np.int64)
    for w in range(wheelset_lateral.size):
        start = n + w * per
        index[0], index[1] = wheelset_lateral[w], wheelset_yaw[w]
        for k in range(per):
            index[2 + k] = start + k
        _jacobian(*kernel, u[index[0]], u[index[1]], u[start:start + per].copy(),  # type: ignore[call-arg]  # mypy sees numba's Dispatcher.__call__ without *args
                  curvature, out, block)
        for a in range(size):
            residual[index[a]] += out[a]
            for b in range(size):
                jac[index[a], index[b]] += block[a, b]
    residual *= rows
    jac *= jacobian_scales


# Untyped on purpose: numba infers the argument types; @njit is untyped to mypy.
@njit(cache=True)
def newton_step(jac, residual):
    """The Newton step -J⁻¹r (LAPACK gesv without numpy's per-call overhead); raises
    numpy.linalg.LinAlgError if J is singular."""
    return np.linalg.solve(jac, -residual)
