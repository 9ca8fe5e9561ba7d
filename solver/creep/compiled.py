"""The creep laws in the compiled consumers' per-patch form (coefficients at the patch).

The curving and nonlinear kernels carry each patch's linear coefficients at its load, not
its Hertz ellipse (MIT report eq. G-1, G-2, G-10; ``solver.creep.kalker``):

    law(ξx, ξy, ξsp, N, f11, f12, f22, f33, μ, index) -> (F_x, F_y, M_z)

with f33 = G ab C11, f11 = G ab C22, f12 = G (ab)^{3/2} C23, f22 = G (ab)² C33 (times the
spec's creep fraction), forces on the wheel with the signs of ``solver.creep.laws``.
``index`` picks the law in :data:`COMPILED_LAWS`; the heuristic is index 0 so that a
parameter vector of zeros keeps the MIT report's App. G law.

FASTSIM and Polach need the semi-axes a (rolling), b (lateral). They are recovered from the
coefficients as Kalker's table relates them (:func:`semi_axes`):

    q = f12² / (f11 f22) = C23(a/b)² / (C22(a/b) C33(a/b))     gives a/b,
    (ab)^{1/2} = (|f12| / f11) · C22(a/b) / C23(a/b)            gives the size,

ratios free of G and of the creep fraction, so coefficients that were computed from a
Hertz ellipse with Kalker's table give that ellipse back (at ν = :data:`POISSON`; q rises
monotonically from 0.01 at a/b = 0.1 to 30 at a/b = 10, and a q beyond that range takes the
end's a/b, as the laws clip a/b to ``ASPECT_RANGE``). Scaled to the patch load by the
consumers' (G-10) rules (f11, f33 ∝ N^{2/3}, f12 ∝ N, f22 ∝ N^{4/3}), q is unchanged and
(ab)^{1/2} ∝ N^{1/3}, Hertz's law: the shape ((a/b)^{1/2}, C22/C23 and Polach's K_S,
:func:`ellipse_shape`) depends on q alone, so a consumer that scales one coefficient set
with the load packs it once (:func:`shaped_patch_creep`; the wagon). Both laws then use the
coefficients themselves for their stiffness, so that their linear limit is the consumer's
``kalker-linear`` exactly whatever the recovered shape: FASTSIM's flexibilities (Kalker
1982; ``solver.creep.fastsim``)

    L1 = 8a / (3 C11 G) = 8a²b / (3 f33),   L2 = 8a²b / (3 f11),   L3 = π a³ b / (4 f12),

and Polach's G ab c_jj s = |(f33 ξ, f11 η)|, G b (ab)^{1/2} C23 = f12/a
(``solver.creep.polach.patch_forces``). FASTSIM's spin moment is its own (its three
flexibilities do not hold C33); Polach gives none (M_z = 0). A patch whose f12 or f22 is
zero has no recoverable ellipse: :func:`check_recoverable` refuses it before a kernel runs.
"""

from __future__ import annotations

import numpy as np
from numba import njit

from solver.complex_step import real_abs
from solver.creep import fastsim, heuristic, polach
from solver.creep.kalker import kalker_coefficient

COMPILED_LAWS = ("mit-heuristic", "kalker-linear", "fastsim", "polach")
"""Names of the laws :func:`patch_creep` dispatches to, by index."""
POISSON = 0.28
"""Poisson's ratio of the wheel and rail steel at which the semi-axes are recovered (the
value ``solver.contact.creep_forces`` uses)."""
FASTSIM_GRID = fastsim.DEFAULT_GRID
"""(strips, elements) of the compiled FASTSIM: the grid of ``solver.creep.fastsim``."""

_RATIO = np.logspace(-1.0, 1.0, 201)
_C22, _C23, _C33 = (kalker_coefficient(name, _RATIO, POISSON) for name in ("C22", "C23", "C33"))
_SPIN_RATIO = _C23 ** 2 / (_C22 * _C33)
"""q(a/b) on the grid :data:`_RATIO` (increasing; tests/creep/test_compiled.py)."""
_SIZE_FACTOR = _C22 / _C23
"""C22/C23 on the same grid."""
_ROOT_RATIO = np.sqrt(_RATIO)
"""(a/b)^{1/2} on the same grid (interpolated in q: a = (ab)^{1/2} (a/b)^{1/2})."""


def check_recoverable(f11: float, f12: float, f22: float) -> None:
    """Raise ValueError unless f11 > 0, f12 ≠ 0 and f22 > 0 (the semi-axes need all three)."""
    if not (f11 > 0.0 and f12 != 0.0 and f22 > 0.0):
        raise ValueError("FASTSIM and Polach recover the contact ellipse from f11, f12 and "
                         "f22: they need f11 > 0, f12 != 0 and f22 > 0")


# Untyped on purpose: numba infers the argument types; @njit is untyped to mypy.
@njit(cache=True)
def ellipse_shape(f11, f12, f22):  # type: ignore[no-untyped-def]  # numba kernel: numba infers its types at compile time
    """The load-free part of :func:`semi_axes`: ((a/b)^{1/2}, C22/C23 at that a/b, Polach's
    K_S) from q = f12²/(f11 f22) (module docstring). Under the consumers' load scaling q does
    not change, so a consumer may compute this once per coefficient set
    (:func:`shaped_patch_creep`)."""
    q = min(max(f12 * f12 / (f11 * f22), _SPIN_RATIO[0]), _SPIN_RATIO[-1])
    k = min(max(np.searchsorted(_SPIN_RATIO, q) - 1, 0), _SPIN_RATIO.size - 2)
    w = (q - _SPIN_RATIO[k]) / (_SPIN_RATIO[k + 1] - _SPIN_RATIO[k])
    root_ratio = _ROOT_RATIO[k] * (1.0 - w) + _ROOT_RATIO[k + 1] * w
    size_factor = _SIZE_FACTOR[k] * (1.0 - w) + _SIZE_FACTOR[k + 1] * w
    return root_ratio, size_factor, polach.spin_factor(root_ratio, 1.0 / root_ratio)


# Untyped on purpose: numba infers the argument types; @njit is untyped to mypy.
@njit(cache=True)
def semi_axes(f11, f12, f22):  # type: ignore[no-untyped-def]  # numba kernel: numba infers its types at compile time
    """(a, b) in m of the Hertz ellipse whose Kalker coefficients are f11, f12, f22 (module
    docstring; the sign of f12 is the consumer's convention and does not enter)."""
    root_ratio, size_factor, _ = ellipse_shape(f11, f12, f22)
    return _sized(f11, f12, root_ratio, size_factor)


# Untyped on purpose: numba infers the argument types; @njit is untyped to mypy.
@njit(cache=True)
def _sized(f11, f12, root_ratio, size_factor):  # type: ignore[no-untyped-def]  # numba kernel: numba infers its types at compile time
    """(a, b) m from the shape of :func:`ellipse_shape`: (ab)^{1/2} = |f12|/f11 · C22/C23
    (|f12| by ``real_abs``: the coefficients may carry a complex step)."""
    root_area = real_abs(f12) / f11 * size_factor
    return root_area * root_ratio, root_area / root_ratio


# Untyped on purpose: numba infers the argument types; @njit is untyped to mypy.
@njit(cache=True)
def patch_creep(xi_x, xi_y, xi_sp, load, f11, f12, f22, f33, friction, law):  # type: ignore[no-untyped-def]  # numba kernel: numba infers its types at compile time
    """(F_x N, F_y N, M_z N·m) on the wheel of one patch by the law of index ``law`` in
    :data:`COMPILED_LAWS` (module docstring); arguments as
    ``solver.creep.heuristic.creep_forces``."""
    return patch_creep_on_grid(xi_x, xi_y, xi_sp, load, f11, f12, f22, f33, friction, law,
                               FASTSIM_GRID[0], FASTSIM_GRID[1])


# Untyped on purpose: numba infers the argument types; @njit is untyped to mypy.
@njit(cache=True)
def patch_creep_on_grid(xi_x, xi_y, xi_sp, load, f11, f12, f22, f33, friction, law, strips,  # type: ignore[no-untyped-def]  # numba kernel: numba infers its types at compile time
                        elements):
    """:func:`patch_creep` with FASTSIM on a grid of ``strips`` × ``elements`` (the other
    laws ignore it)."""
    if law >= 2 and load > 0.0:
        root_ratio, size_factor, k_spin = ellipse_shape(f11, f12, f22)
    else:  # App. G and Kalker linear need no ellipse
        root_ratio, size_factor, k_spin = 1.0, 1.0, 1.0
    return _patch_creep(xi_x, xi_y, xi_sp, load, f11, f12, f22, f33, friction, law, strips,
                        elements, root_ratio, size_factor, k_spin)


# Untyped on purpose: numba infers the argument types; @njit is untyped to mypy.
@njit(cache=True)
def shaped_patch_creep(xi_x, xi_y, xi_sp, load, f11, f12, f22, f33, friction, law, shape):  # type: ignore[no-untyped-def]  # numba kernel: numba infers its types at compile time
    """:func:`patch_creep` with the :func:`ellipse_shape` of the patch's coefficients given
    (``shape``, three values; ignored by App. G and Kalker linear): for a consumer that
    scales one coefficient set with the load, so that q, and with it the shape, is fixed."""
    return _patch_creep(xi_x, xi_y, xi_sp, load, f11, f12, f22, f33, friction, law,
                        FASTSIM_GRID[0], FASTSIM_GRID[1], shape[0], shape[1], shape[2])


# Untyped on purpose: numba infers the argument types; @njit is untyped to mypy.
@njit(cache=True)
def _patch_creep(xi_x, xi_y, xi_sp, load, f11, f12, f22, f33, friction, law, strips,  # type: ignore[no-untyped-def]  # numba kernel: numba infers its types at compile time
                 elements, root_ratio, size_factor, k_spin):
    if law == 0:
        return heuristic.creep_forces(xi_x, xi_y, xi_sp, load, f11, f12, f22, f33, friction)
    if load.real <= 0.0:
        return 0.0, 0.0, 0.0
    if law == 1:
        return -f33 * xi_x, -f11 * xi_y - f12 * xi_sp, f12 * xi_y - f22 * xi_sp
    a, b = _sized(f11, f12, root_ratio, size_factor)
    if law == 2:
        scale = 8.0 * a * a * b / 3.0
        return fastsim.patch_forces(xi_x, xi_y, xi_sp, load, a, b, friction, scale / f33,
                                    scale / f11, np.pi * a ** 3 * b / (4.0 * f12),
                                    strips, elements, fastsim.PARABOLIC)
    if law == 3:
        fx, fy = polach.shaped_patch_forces(xi_x, xi_y, xi_sp, load, a, friction, f11, f12,
                                            f33, 0.0, 1.0, 1.0, 1.0, 0.0, k_spin)
        return fx, fy, 0.0
    raise ValueError("unknown creep law index")


def law_index(name: str) -> int:
    """Index of the law ``name`` in :data:`COMPILED_LAWS` (ValueError naming the choices)."""
    if name not in COMPILED_LAWS:
        raise ValueError(f"unknown creep law {name!r}; one of {', '.join(COMPILED_LAWS)}")
    return COMPILED_LAWS.index(name)
