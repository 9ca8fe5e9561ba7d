"""Heuristic creep saturation of the MIT report, App. G (modified Vermeulen-Johnson).

The linear Kalker forces F'_x = -f33·ξx, F'_y = -f11·ξy - f12·ξsp, M'_z = f12·ξy - f22·ξsp
(G-1, G-2) are scaled by one saturation coefficient ε (G-11..G-13), so that the resultant
creep force never exceeds the adhesion limit μN.
"""

from __future__ import annotations

import numpy as np
from numba import njit
from numpy.typing import ArrayLike, NDArray


@njit(cache=True)
def saturation(beta: float) -> float:
    """ε(β) of eq. (G-11) for one patch, β = F'_r/(μN) the normalised unsaturated resultant.

    ε = 1 - β/3 + β²/27 for β < 3 and ε = 1/β for β ≥ 3 (dimensionless), so that
    ε·β = β - β²/3 + β³/27 rises smoothly to 1 at β = 3 with zero slope. The branch is taken
    on Re β, so that the law also evaluates in complex arithmetic (the complex-step
    derivative of ``solver.nonlinear.contact``).
    """
    if beta.real < 3.0:
        return 1.0 - beta / 3.0 + beta * beta / 27.0
    return 1.0 / beta


@njit(cache=True)
def saturation_slope(beta: float) -> float:
    """dε/dβ of eq. (G-11): -1/3 + 2β/27 for β < 3, -1/β² for β ≥ 3 (both -1/9 at β = 3).

    Not part of the law: the curving solver's exact Jacobian needs it
    (:mod:`solver.curving.tangents`).
    """
    if beta < 3.0:
        return -1.0 / 3.0 + 2.0 * beta / 27.0
    return -1.0 / (beta * beta)


@njit(cache=True)
def _saturation_of_each(beta: np.ndarray) -> np.ndarray:
    out = np.empty(beta.size)
    for k in range(beta.size):
        out[k] = saturation(beta[k])
    return out


def saturation_coefficient(beta: ArrayLike) -> NDArray[np.float64]:
    """:func:`saturation` of each β (≥ 0, -), same shape as ``beta``."""
    b = np.asarray(beta, dtype=np.float64)
    if np.any(b < 0):
        raise ValueError("beta must be non-negative")
    return _saturation_of_each(b.ravel()).reshape(b.shape)


@njit(cache=True)
def creep_forces(xi_x: float, xi_y: float, xi_sp: float, normal_load: float, f11: float,
                 f12: float, f22: float, f33: float, friction: float
                 ) -> tuple[float, float, float]:
    """Saturated creep forces on the wheel of one patch (G-1, G-2, G-11..G-13).

    Creepages ξx, ξy (-) and ξsp (1/m); coefficients at the patch load (N, N·m, N·m², N);
    returns (F_x N, F_y N, M_z N·m): Kalker's linear values scaled by ε(β), β = F'_r/(μN).
    A patch without load transmits nothing. This is the reference implementation of the
    creep-law interface of :mod:`solver.creep`. Complex arguments (a complex step) are
    accepted: the branches look at real parts only.
    """
    fx, fy, mz = -f33 * xi_x, -f11 * xi_y - f12 * xi_sp, f12 * xi_y - f22 * xi_sp
    limit = friction * normal_load
    if limit.real <= 0.0:
        return 0.0, 0.0, 0.0
    eps = saturation(np.sqrt(fx * fx + fy * fy) / limit)
    return eps * fx, eps * fy, eps * mz
