"""Eigenvalues, damping ratios, frequencies and mode shapes of a linear system.

For M q'' + C q' + K q = 0 the first-order form x' = A x, x = (q, q'), has eigenvalues
s = -ζω ± iω√(1-ζ²); a mode's damping ratio is ζ = -Re(s)/|s| and its frequency
f = |Im(s)|/(2π) (MIT report Section 2.3.1: the critical speed is where the least-damped
eigenvalue has zero damping). Eigenvalues below ``NEGLIGIBLE_EIGENVALUE`` in magnitude carry
no damping information and are left out of the least-damped mode; so are neutral modes
(|ζ| < ``NEUTRAL_DAMPING``, an undamped mode's round-off), unless no other mode is left.
"""

from __future__ import annotations

from typing import Any

import numpy as np
from numpy.typing import NDArray

from solver.mechanics.system import LinearModel

Eigenvalues = NDArray[np.inexact[Any]]
"""Eigenvalue arrays: complex, or real when numpy finds every eigenvalue real."""

NEGLIGIBLE_EIGENVALUE = 1e-6
"""|s| below this (1/s) is treated as a neutral rigid-body root, not a mode."""
NEUTRAL_DAMPING = 1e-9
"""|ζ| below this is read as ζ = 0, a neutral mode. An undamped mode's eigenvalues are ±iω;
LAPACK returns Re s of the order of ε·‖A‖ instead, so ζ ~ ε·ω (±1e-16 on a 33-Hz
undamped side-frame mode, ~1e-11 on a 1-kg body on a 1e10 N/m spring), whose sign is
noise and read as an instability. A true crossing passes this band within
1e-9/(dζ/dV) ≈ 1e-6 m/s, far below ``SPEED_TOLERANCE``."""


def damping_ratios(eigenvalues: Eigenvalues) -> NDArray[np.float64]:
    """ζ = -Re(s)/|s| elementwise (dimensionless); +inf where |s| is negligible, 0 where
    |ζ| < ``NEUTRAL_DAMPING``."""
    magnitude = np.abs(eigenvalues)
    ok = magnitude > NEGLIGIBLE_EIGENVALUE
    zeta = np.where(ok, -eigenvalues.real / np.where(ok, magnitude, 1.0), np.inf)
    return np.where(np.abs(zeta) < NEUTRAL_DAMPING, 0.0, zeta)


def frequencies(eigenvalues: Eigenvalues) -> NDArray[np.float64]:
    """Damped natural frequency |Im(s)|/(2π), Hz."""
    result: NDArray[np.float64] = np.abs(eigenvalues.imag) / (2 * np.pi)
    return result


def least_damped(eigenvalues: Eigenvalues
                 ) -> tuple[NDArray[np.float64], NDArray[np.float64]]:
    """(ζ_min, f at ζ_min) along the last axis of an eigenvalue array: the least damped of
    the modes that are not neutral, or (0, the neutral mode's f) when only neutral modes
    are left, so that an undamped mode neither reads as unstable nor hides the crossing
    of a damped one."""
    zeta = damping_ratios(eigenvalues)
    ranked = np.where(zeta == 0.0, np.inf, zeta)
    index = np.argmin(ranked, axis=-1)
    only_neutral = np.isinf(np.take_along_axis(ranked, index[..., None], axis=-1)[..., 0])
    index = np.where(only_neutral, np.argmin(zeta, axis=-1), index)
    pick = np.take_along_axis(eigenvalues, index[..., None], axis=-1)[..., 0]
    return np.take_along_axis(zeta, index[..., None], axis=-1)[..., 0], frequencies(pick)


def eigenvalues(system: LinearModel, speeds: NDArray[np.float64]) -> Eigenvalues:
    """Eigenvalues of A(V) for each speed (batched LAPACK call), shape (len(speeds), 2N)."""
    return np.linalg.eigvals(system.state_matrices(speeds))


def least_damped_ratio(system: LinearModel, speed: float) -> float:
    """ζ_min at one speed (the function whose zeros are the critical speeds)."""
    return float(least_damped(eigenvalues(system, np.array([speed])))[0][0])


def modes(system: LinearModel, speed: float) -> list[dict[str, Any]]:
    """All oscillatory modes at ``speed``, least damped first, with normalised shapes.

    A shape lists each degree of freedom's amplitude (largest = 1) and phase (rad) of the
    position part of the eigenvector.
    """
    a = system.state_matrices(np.array([speed]))[0]
    values, vectors = np.linalg.eig(a)
    n = system.size
    result = []
    for k in np.argsort(damping_ratios(values)):
        s = values[k]
        if s.imag < 0 or abs(s) <= NEGLIGIBLE_EIGENVALUE:
            continue
        shape = vectors[:n, k]
        shape = shape / shape[np.argmax(np.abs(shape))]
        result.append({
            "eigenvalue_real": float(s.real),
            "eigenvalue_imag": float(s.imag),
            "damping_ratio": float(damping_ratios(np.array([s]))[0]),
            "frequency": float(frequencies(np.array([s]))[0]),
            "dominant_dof": system.dofs[int(np.argmax(np.abs(shape)))],
            "shape": [
                {"dof": dof, "amplitude": float(abs(c)), "phase": float(np.angle(c))}
                for dof, c in zip(system.dofs, shape)
            ],
        })
    return result
