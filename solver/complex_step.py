"""Complex-step differentiation for compiled (numba) laws.

For a function f real-analytic at x, f(x + i h) = f(x) + i h f'(x) - h² f''(x)/2 + O(h³), so

    f'(x) = Im f(x + i h) / h + O(h²)

with no difference of nearby values: at h = :data:`STEP` the truncation is below round-off
and the derivative is exact to the precision of f itself (Squire & Trapp, *Using complex
variables to estimate derivatives of real functions*, SIAM Review 40 (1998) 110-112;
Martins, Sturdza & Alonso, *The complex-step derivative approximation*, ACM TOMS 29 (2003)
245-262). A law evaluates in complex arithmetic if every operation is analytic and every
branch is decided on real parts (the derivative is then that of the branch taken); |x| and
max(x, 0) are not analytic and are replaced by :func:`real_abs` and :func:`positive_part`,
which equal them for real x.
"""

from __future__ import annotations

from numba import njit

STEP = 1e-30
"""Imaginary step h, in the SI unit of the differentiated argument: the truncation
h² f‴/(6 f′) is below round-off unless f varies on a scale below 1e-22 of that unit, and
h·f′ and the products of two imaginary parts (≈ h²) stay far above the smallest double."""


# Untyped on purpose: numba infers the argument types; @njit is untyped to mypy.
@njit(cache=True)
def real_abs(x):  # type: ignore[no-untyped-def]  # numba kernel: numba infers its types at compile time
    """|x| for real x, continued as x·sign(Re x) for complex x (Martins et al. 2003, Table 1)."""
    return -x if x.real < 0.0 else x


# Untyped on purpose: numba infers the argument types; @njit is untyped to mypy.
@njit(cache=True)
def positive_part(x):  # type: ignore[no-untyped-def]  # numba kernel: numba infers its types at compile time
    """max(x, 0) for real x (x itself unless x < 0, then +0), decided on Re x for complex x."""
    return x - x if x.real < 0.0 else x
