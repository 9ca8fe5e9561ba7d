"""Small dense LU factorisation for compiled code (numba): the 25 × 25 iteration matrix of the
integrator and the 2-4 × 2-4 normal-load balance of the contact, factored once and solved
many times without allocation."""

from __future__ import annotations

import numpy as np
from numba import njit


@njit(cache=True)
def lu_factor(a: np.ndarray) -> np.ndarray:
    """In-place LU factorisation with partial pivoting (Doolittle); returns the row order."""
    n = a.shape[0]
    order = np.arange(n)
    for col in range(n):
        pivot = col
        for row in range(col + 1, n):
            if abs(a[row, col]) > abs(a[pivot, col]):
                pivot = row
        if pivot != col:
            for k in range(n):
                a[col, k], a[pivot, k] = a[pivot, k], a[col, k]
            order[col], order[pivot] = order[pivot], order[col]
        inverse_pivot = 1.0 / a[col, col]
        for row in range(col + 1, n):
            factor = a[row, col] * inverse_pivot
            a[row, col] = factor
            if factor != 0.0:
                for k in range(col + 1, n):
                    a[row, k] -= factor * a[col, k]
    return order


@njit(cache=True)
def lu_solve(lu: np.ndarray, order: np.ndarray, b: np.ndarray, x: np.ndarray) -> None:
    """Solve A x = b into ``x`` for the factors of ``lu_factor`` (LU x = b[order])."""
    n = b.size
    for row in range(n):
        total = b[order[row]]
        for k in range(row):
            total -= lu[row, k] * x[k]
        x[row] = total
    for row in range(n - 1, -1, -1):
        total = x[row]
        for k in range(row + 1, n):
            total -= lu[row, k] * x[k]
        x[row] = total / lu[row, row]


@njit(cache=True)
def inverse(a: np.ndarray) -> np.ndarray:
    """A⁻¹ from ``lu_factor`` (for a small matrix applied to many right-hand sides), of the
    dtype of ``a`` (complex for a complex step: the pivots are chosen by modulus)."""
    n = a.shape[0]
    lu = a.copy()
    order = lu_factor(lu)
    result = np.empty_like(lu)
    unit = np.zeros_like(lu[0])
    column = np.empty_like(lu[0])
    for k in range(n):
        unit[k] = 1.0
        lu_solve(lu, order, unit, column)
        result[:, k] = column
        unit[k] = 0.0
    return result
