"""FASTSIM: Kalker's simplified theory of rolling contact on an elliptic patch.

J.J. Kalker, *A fast algorithm for the simplified theory of rolling contact*, Vehicle System
Dynamics 11 (1982) 1-13. The surface displacement is taken proportional to the traction,
u = L p, with one flexibility per creepage chosen so that the linear (no-slip) forces equal
Kalker's exact linear theory (``solver.creep.kalker``):

    L1 = 8a / (3 C11 G),   L2 = 8a / (3 C22 G),   L3 = π a^{3/2} / (4 b^{1/2} C23 G).

Rolling along +x, a particle enters the patch at its leading edge x = a(y) traction-free and
is carried to the trailing edge; where it adheres, dp/dx = w/L with the rigid slip
w = (ξ - φ y, η + φ x) (creepages ξ, η, spin φ in 1/m), i.e. marching from the leading edge

    p(x - dx) = p(x) - dx (ξ/L1 - φ y/L3,  η/L2 + φ (x - dx/2)/L3),

and where |p| would exceed the traction bound μ p_z the particle slides with p scaled back
onto the bound. p_z is Kalker's parabolic pressure 2N/(πab) (1 - x²/a² - y²/b²) (FASTSIM's
own choice, the default) or Hertz's elliptic 3N/(2πab) (1 - x²/a² - y²/b²)^{1/2}.

Discretisation: ``strips`` strips of equal width across the patch (y at their centres),
``elements`` equal elements along each strip, tractions at the element centres (the march
goes from centre to centre, the slip taken at the midpoint between them, which integrates
the linear w exactly) and integrated by the midpoint rule, exact for the linear no-slip
traction in x; the discrete pressure is scaled so
that it carries N exactly, so that full sliding gives |F| = μN on any grid. (In full slip the
traction follows (ξ/L1, η/L2), not the creepage, as in Kalker's algorithm: the march never
uses the slip direction.) Forces on the
wheel, signs as ``solver.creep.kalker`` (F_x = -G ab C11 ξ in the linear limit).
"""

from __future__ import annotations

import numpy as np
from numba import njit
from numpy.typing import ArrayLike, NDArray

from solver.creep.kalker import coefficient, coefficient_table
from solver.creep.patches import flat_patches

DEFAULT_GRID = (16, 80)
"""(strips, elements per strip) of the default grid. FASTSIM converges at first order, mostly
through the elements along the rolling direction (where slip begins); on this grid the
resultant lies within 1 % of μN of a grid 4× finer in both directions, and within 1 % of that
grid's force itself for spin up to 0.3 1/m (tests/creep/test_fastsim.py)."""
PARABOLIC, ELLIPTIC = 0, 1
"""Traction bounds: Kalker's parabolic pressure (FASTSIM) and Hertz's elliptic one."""
ASPECT_RANGE = (0.1, 10.0)
"""a/b range of Kalker's coefficient table; a patch beyond it takes the end value's C_ij."""


# Untyped on purpose: numba infers the argument types; @njit is untyped to mypy.
@njit(cache=True)
def _pressure_shape(x, y, a, b, bound):  # type: ignore[no-untyped-def]  # numba kernel: numba infers its types at compile time
    """1 - x²/a² - y²/b² (parabolic) or its square root (elliptic), 0 outside the patch
    (decided on the real part: complex arguments, a complex step, are accepted)."""
    s = 1.0 - (x / a) ** 2 - (y / b) ** 2
    if s.real <= 0.0:
        return s - s  # zero, of the type of s
    return s if bound == PARABOLIC else np.sqrt(s)


# Untyped on purpose: numba infers the argument types; @njit is untyped to mypy.
@njit(cache=True)
def patch_forces(xi, eta, phi, normal_force, a, b, friction, l1, l2, l3, strips, elements,  # type: ignore[no-untyped-def]  # numba kernel: numba infers its types at compile time
                 bound):
    """(F_x N, F_y N, M_z N·m) of one patch by FASTSIM (module docstring): creepages ξ, η (-),
    φ (1/m), N (N), semi-axes a, b (m), μ, flexibilities L1, L2, L3 (m/Pa), grid and bound.
    Every branch (in the patch, sliding) is decided on real parts, so that the march also
    runs in complex arithmetic (a complex step: the derivative of the branch taken)."""
    if normal_force.real <= 0.0 or a.real <= 0.0 or b.real <= 0.0:
        return 0.0, 0.0, 0.0
    dy = 2.0 * b / strips
    total = 0.0
    for j in range(strips):
        y = -b + (j + 0.5) * dy
        half = a * np.sqrt(1.0 - (y / b) ** 2)
        dx = 2.0 * half / elements
        for i in range(elements):
            total += _pressure_shape(half - (i + 0.5) * dx, y, a, b, bound) * dx * dy
    scale = friction * normal_force / total
    fx = fy = mz = 0.0
    for j in range(strips):
        y = -b + (j + 0.5) * dy
        half = a * np.sqrt(1.0 - (y / b) ** 2)
        dx = 2.0 * half / elements
        px = py = 0.0
        step, x_previous = 0.5 * dx, half
        for i in range(elements):
            x = half - (i + 0.5) * dx
            mid = 0.5 * (x + x_previous)
            px -= step * (xi / l1 - phi * y / l3)
            py -= step * (eta / l2 + phi * mid / l3)
            limit = scale * _pressure_shape(x, y, a, b, bound)
            size = np.sqrt(px * px + py * py)
            if size.real > limit.real:
                px *= limit / size
                py *= limit / size
            fx += px * dx * dy
            fy += py * dx * dy
            mz += (x * py - y * px) * dx * dy
            step, x_previous = dx, x
    return fx, fy, mz


# Untyped on purpose: numba infers the argument types; @njit is untyped to mypy.
@njit(cache=True)
def patch_flexibilities(a, b, shear_modulus, table):  # type: ignore[no-untyped-def]  # numba kernel: numba infers its types at compile time
    """(L1, L2, L3) m/Pa of one patch with semi-axes a, b (m) from Kalker's C11, C22, C23 at
    a/b clipped to ``ASPECT_RANGE`` (``table``: ``solver.creep.kalker.coefficient_table``),
    Kalker (1982), module docstring."""
    ratio = min(max(a / b, ASPECT_RANGE[0]), ASPECT_RANGE[1])
    c11 = coefficient(table, 0, ratio)
    c22 = coefficient(table, 1, ratio)
    c23 = coefficient(table, 2, ratio)
    return (8.0 * a / (3.0 * c11 * shear_modulus), 8.0 * a / (3.0 * c22 * shear_modulus),
            np.pi * a ** 1.5 / (4.0 * np.sqrt(b) * c23 * shear_modulus))


# Untyped on purpose: numba infers the argument types; @njit is untyped to mypy.
@njit(cache=True)
def on_ellipse(xi, eta, phi, normal_force, a, b, friction, shear_modulus, table, strips,  # type: ignore[no-untyped-def]  # numba kernel: numba infers its types at compile time
               elements, bound):
    """:func:`patch_forces` of a patch given by its semi-axes a, b (m), G (Pa) and Kalker's
    table at ν (:func:`patch_flexibilities`)."""
    if normal_force <= 0.0:
        return 0.0, 0.0, 0.0
    l1, l2, l3 = patch_flexibilities(a, b, shear_modulus, table)
    return patch_forces(xi, eta, phi, normal_force, a, b, friction, l1, l2, l3, strips,
                        elements, bound)


# Untyped on purpose: numba infers the argument types; @njit is untyped to mypy.
@njit(cache=True)
def _each_patch(xi, eta, phi, normal_force, a, b, friction, shear_modulus, table, strips,  # type: ignore[no-untyped-def]  # numba kernel: numba infers its types at compile time
                elements, bound, out):
    for k in range(xi.size):
        out[k, 0], out[k, 1], out[k, 2] = on_ellipse(
            xi[k], eta[k], phi[k], normal_force[k], a[k], b[k], friction[k], shear_modulus,
            table, strips, elements, bound)


# Untyped on purpose: numba infers the argument types; @njit is untyped to mypy.
@njit(cache=True)
def _each_flexibility(a, b, shear_modulus, table, out):  # type: ignore[no-untyped-def]  # numba kernel: numba infers its types at compile time
    for k in range(a.size):
        out[k, 0], out[k, 1], out[k, 2] = patch_flexibilities(a[k], b[k], shear_modulus, table)


def flexibilities(a: NDArray[np.float64], b: NDArray[np.float64], shear_modulus: float,
                  poisson: float) -> tuple[NDArray[np.float64], ...]:
    """L1, L2, L3 (m/Pa) of patches with semi-axes a, b (m) (:func:`patch_flexibilities`),
    arrays of the broadcast shape."""
    a, b = np.broadcast_arrays(np.asarray(a, dtype=float), np.asarray(b, dtype=float))
    out = np.empty((a.size, 3))
    _each_flexibility(np.ascontiguousarray(a.ravel()), np.ascontiguousarray(b.ravel()),
                      float(shear_modulus), coefficient_table(poisson), out)
    return tuple(out[:, k].reshape(a.shape) for k in range(3))


def grid_and_bound(grid: tuple[int, int], bound: str) -> tuple[int, int, int]:
    """(strips, elements, bound index) of the FASTSIM options; ValueError if unusable."""
    if bound not in ("parabolic", "elliptic"):
        raise ValueError("bound must be 'parabolic' or 'elliptic'")
    strips, elements = grid
    if strips < 2 or elements < 2:
        raise ValueError("the FASTSIM grid needs at least 2 strips and 2 elements per strip")
    return int(strips), int(elements), PARABOLIC if bound == "parabolic" else ELLIPTIC


def fastsim(xi: ArrayLike, eta: ArrayLike, phi: ArrayLike, normal_force: ArrayLike,
            a: ArrayLike, b: ArrayLike, *, friction: ArrayLike, shear_modulus: float,
            poisson: float, speed: float = 0.0, grid: tuple[int, int] = DEFAULT_GRID,
            bound: str = "parabolic"
            ) -> tuple[NDArray[np.float64], NDArray[np.float64], NDArray[np.float64]]:
    """FASTSIM forces (F_x, F_y N, M_z N·m) on the wheel of each patch (module docstring).

    Arguments broadcast together; ``speed`` (m/s) is part of the creep-law interface and
    unused (FASTSIM's friction does not depend on the slip velocity). ``grid`` = (strips,
    elements per strip); ``bound`` 'parabolic' (Kalker) or 'elliptic' (Hertz)."""
    del speed
    strips, elements, bound_index = grid_and_bound(grid, bound)
    shape, flat = flat_patches(xi, eta, phi, normal_force, a, b, friction)
    out = np.zeros((flat[0].size, 3))
    _each_patch(*flat, float(shear_modulus), coefficient_table(poisson), strips, elements,  # type: ignore[call-arg]  # mypy sees numba's Dispatcher.__call__ without *args
                bound_index, out)
    return out[:, 0].reshape(shape), out[:, 1].reshape(shape), out[:, 2].reshape(shape)
