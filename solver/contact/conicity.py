"""Equivalent conicity tan γe of a wheelset on a track from its rolling radius difference Δr(y).

EN 15302 (Railway applications - Method for determining the equivalent conicity; the text
itself is not in the stored corpora, only its scope and table of contents) defines tan γe at
amplitude ŷ as the conicity of the coned wheelset whose kinematic (Klingel) oscillation has
the same wavelength λ as the wheelset's own. Its informative Annex B computes λ by
integrating the nonlinear kinematic equation; we follow the procedure as the public
benchmark implementation criogenox/B_ECC-Equivalent-Conicity-Calculation (README and
src/.../PreCalc.java, PreAcon.java, Calc.java, validated there against Annex E) lays it out:

a) the equilibrium position y0 where Δr(y0) = 0 (not y = 0 when Δr(0) ≠ 0: different wheel
   diameters or left/right profiles);
b) the potential V(y) = ∫_{y0}^{y} Δr dy (the standard's S(y) = -V);
c) the oscillation of amplitude ŷ between the turning points y1 < y0 < y2 with
   V(y1) = V(y2) = C and ŷ = (y2 - y1)/2 (not centred on y0 when Δr is not odd about y0);
d) the kinematic equation y'' = -Δr(y)/(2 e r0) integrated once, y'² = (C - V(y))/(e r0),
   gives λ = 2 √(e r0) ∫_{y1}^{y2} dy / √(C - V(y));
e) Klingel: tan γe = e r0 (2π/λ)², so e and r0 cancel:

    tan γe(ŷ) = (π / I)²,   I = ∫_{y1}^{y2} dy / √(C - V(y)).

For a coned wheelset (Δr = 2 γ y) I = π/√γ and tan γe = γ exactly.

Numerics (choices recorded in docs/validation.md, "Equivalent conicity as EN 15302 defines
it"): Δr is piecewise linear between the tabulated points, and a jump is two points at the
same y (left and right values); zeros of Δr are inserted as nodes, so V is exact (piecewise
quadratic) and its extrema are nodes. The turning points solve V = C exactly on their
segment; C for a given ŷ by bisection (ŷ(C) is monotone). I is the sum of two halves
[y1, y0] and [y0, y2], each with y = y0 ∓ u sin θ and Gauss-Legendre in θ, which removes the
inverse-square-root end singularities. An amplitude whose oscillation would leave the
table is an error that names the range; nothing is extrapolated.

``method="harmonic"`` is the labelled alternative: the first-harmonic (describing function)
gain of Δr over y = y0 + ŷ sin θ,

    tan γe = 1/(2 π ŷ) ∫₀^{2π} Δr(y0 + ŷ sin θ) sin θ dθ,

also exact for a cone, close to EN 15302 where Δr is nearly linear over the amplitude.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Literal, Protocol

import numpy as np
from numpy.typing import ArrayLike, NDArray

Vector = NDArray[np.float64]
"""A float array (m, or - for conicities)."""
Method = Literal["en15302", "harmonic"]
METHODS: tuple[Method, ...] = ("en15302", "harmonic")

_HALF_NODES = 128
"""Gauss-Legendre nodes on each half of the oscillation (θ from 0 to π/2)."""
_LEGENDRE = np.polynomial.legendre.leggauss(_HALF_NODES)
"""(nodes, weights) on [-1, 1], computed once (an eigenvalue problem of size _HALF_NODES)."""
_FALSI_STEPS = 12
"""Regula falsi (Illinois) steps on √C inside the bracketing segment pair."""
_PHASES = 2048
"""Points per cycle of the harmonic method's trapezoidal rule."""


AMPLITUDE_TOLERANCE = 5.0e-7
"""Amplitudes up to this much (m, half the 0.001 mm the refusal prints) beyond the largest a
table holds are evaluated at the largest: the limit computed from the table is rounded in
the message (and carries floating-point error), and the value printed must be accepted."""


class DeltaRTable(Protocol):
    """Anything tabulating Δr over the wheelset lateral displacement (a contact table)."""

    @property
    def y(self) -> Vector: ...

    def rolling_radius_difference(self) -> Vector: ...


class ConicityError(ValueError):
    """A Δr table or amplitude for which the equivalent conicity is not defined."""


@dataclass(frozen=True)
class Oscillation:
    """Kinematic oscillations of one Δr(y) at several amplitudes (m; conicity -)."""

    equilibrium: float
    amplitude: Vector
    left_turning_point: Vector
    right_turning_point: Vector
    conicity: Vector


_Half = tuple[Vector, Vector, Vector, Vector]
"""One side of y0: distance u, dV/du, V and the running maximum of V at the nodes."""


@dataclass(frozen=True)
class _Potential:
    """Δr on nodes (zeros inserted) and V = ∫_{y0} Δr dy at the nodes, both halves seen from
    y0 outwards: u = |y - y0| increasing, f = dV/du, V, and the running maximum of V."""

    y: Vector
    delta_r: Vector
    equilibrium: float
    halves: tuple[_Half, ...]

    def turning_point(self, side: int, energy: Vector) -> Vector:
        """Distance u from y0 at which V first reaches ``energy`` on ``side`` (0 left, 1
        right): the smallest root of V = C on the segment where the running maximum
        crosses C."""
        u, f, v, envelope = self.halves[side]
        j = np.clip(np.searchsorted(envelope, energy, side="left"), 1, u.size - 1)
        h = u[j] - u[j - 1]
        slope = (f[j] - f[j - 1]) / np.where(h > 0, h, 1.0)
        rise = np.maximum(energy - v[j - 1], 0.0)
        root = np.sqrt(np.maximum(f[j - 1] ** 2 + 2.0 * slope * rise, 0.0))
        denominator = f[j - 1] + root
        t = np.where(denominator > 0, 2.0 * rise / np.where(denominator > 0, denominator, 1.0), h)
        return np.asarray(u[j - 1] + np.clip(t, 0.0, h), dtype=np.float64)

    def energy_at(self, side: int, distance: Vector) -> Vector:
        """V at distance ``distance`` from y0 on ``side`` (exact, piecewise quadratic)."""
        u, f, v, _ = self.halves[side]
        j = np.clip(np.searchsorted(u, distance, side="right") - 1, 0, u.size - 2)
        h = u[j + 1] - u[j]
        slope = (f[j + 1] - f[j]) / np.where(h > 0, h, 1.0)
        t = distance - u[j]
        return v[j] + f[j] * t + 0.5 * slope * t * t

    def largest_amplitude(self) -> float:
        """Largest ŷ whose oscillation stays inside the table: the energy at which the
        first side runs out of table."""
        top = min(self.halves[0][3][-1], self.halves[1][3][-1])
        energy = np.array([top])
        return float(0.5 * (self.turning_point(0, energy) + self.turning_point(1, energy))[0])


def equivalent_conicity_from_delta_r(y: ArrayLike, delta_r: ArrayLike, amplitude: ArrayLike, *,
                                     method: Method = "en15302") -> Vector:
    """tan γe (-) at each wheelset amplitude ``amplitude`` (m) from Δr(y) = r_L - r_R (m)
    tabulated at lateral displacements ``y`` (m, non-decreasing; a repeated y is a jump).

    ``method``: "en15302" (module docstring, the value raildyn reports) or "harmonic"."""
    amplitude_array = np.asarray(amplitude, dtype=float)
    potential = _potential(y, delta_r)
    flat = _check_amplitudes(potential, amplitude_array.ravel(), method)
    values = _en15302(potential, flat)[2] if method == "en15302" else _harmonic(potential, flat)
    return values.reshape(amplitude_array.shape)


def kinematic_oscillation(y: ArrayLike, delta_r: ArrayLike, amplitude: ArrayLike) -> Oscillation:
    """The EN 15302 oscillations themselves: equilibrium y0, turning points and tan γe at each
    amplitude (for reports and plots)."""
    potential = _potential(y, delta_r)
    flat = _check_amplitudes(potential, np.atleast_1d(np.asarray(amplitude, dtype=float)).ravel(),
                             "en15302")
    left, right, conicity = _en15302(potential, flat)
    return Oscillation(equilibrium=potential.equilibrium, amplitude=flat,
                       left_turning_point=potential.equilibrium - left,
                       right_turning_point=potential.equilibrium + right, conicity=conicity)


def equilibrium_offset(y: ArrayLike, delta_r: ArrayLike) -> float:
    """y0 (m): where Δr changes sign from negative to positive, the one nearest y = 0; the
    middle of a Δr = 0 plateau; a jump's position when Δr jumps across zero."""
    return _potential(y, delta_r).equilibrium


def largest_amplitude(y: ArrayLike, delta_r: ArrayLike) -> float:
    """Largest amplitude (m) whose EN 15302 oscillation stays inside the Δr table."""
    return _potential(y, delta_r).largest_amplitude()


def equivalent_conicity(table: DeltaRTable, amplitude: ArrayLike, *,
                        method: Method = "en15302") -> Vector:
    """tan γe at ``amplitude`` (m) of a contact table (its Δr(y)); see the module docstring."""
    return equivalent_conicity_from_delta_r(table.y, table.rolling_radius_difference(),
                                            amplitude, method=method)


def nominal_conicity(table: DeltaRTable) -> float:
    """``nominal_conicity_from_delta_r`` of a contact table."""
    return nominal_conicity_from_delta_r(table.y, table.rolling_radius_difference())


def nominal_conicity_from_delta_r(y: ArrayLike, delta_r: ArrayLike) -> float:
    """λ = ½ dΔr/dy at the equilibrium position y0 (y = 0 on symmetric pairs): the 'linear
    profile coefficient' of the MIT report Section 2.5 (eq. C-1), a central difference over
    ± the table's median spacing about y0; dimensionless."""
    y, delta_r = _checked_table(y, delta_r)
    y0 = _potential(y, delta_r).equilibrium
    h = float(np.median(np.diff(y)))
    ahead, behind = np.interp([y0 + h, y0 - h], y, delta_r)
    return float(0.25 * (ahead - behind) / h)


def _potential(y: ArrayLike, delta_r: ArrayLike) -> _Potential:
    y, delta_r = _checked_table(y, delta_r)
    y, delta_r = _with_zeros(y, delta_r)
    y0, k0 = _equilibrium(y, delta_r)
    step = np.diff(y)
    v = np.concatenate([[0.0], np.cumsum(0.5 * (delta_r[1:] + delta_r[:-1]) * step)])
    v = v - v[k0]
    halves = []
    for u, f, vv in ((y0 - y[k0::-1], -delta_r[k0::-1], v[k0::-1]),
                     (y[k0:] - y0, delta_r[k0:], v[k0:])):
        if u.size < 2:
            raise ConicityError(f"the equilibrium position y0 = {y0 * 1e3:.3f} mm lies at the "
                                "end of the Δr table; no oscillation fits")
        halves.append((u, f, vv, np.maximum.accumulate(vv)))
    return _Potential(y=y, delta_r=delta_r, equilibrium=y0, halves=tuple(halves))


def _checked_table(y: ArrayLike, delta_r: ArrayLike) -> tuple[Vector, Vector]:
    y = np.asarray(y, dtype=float)
    delta_r = np.asarray(delta_r, dtype=float)
    if y.ndim != 1 or y.shape != delta_r.shape:
        raise ConicityError(f"y and Δr must be 1-D arrays of equal length, got shapes "
                            f"{y.shape} and {delta_r.shape}")
    if y.size < 3:
        raise ConicityError(f"the Δr table needs at least 3 points, got {y.size}")
    if not (np.all(np.isfinite(y)) and np.all(np.isfinite(delta_r))):
        raise ConicityError("the Δr table holds a value that is not a finite number")
    step = np.diff(y)
    if np.any(step < 0):
        i = int(np.flatnonzero(step < 0)[0])
        raise ConicityError(f"y must not decrease (point {i + 2}: {y[i + 1]:.6g} m after "
                            f"{y[i]:.6g} m)")
    if np.any((step[1:] == 0) & (step[:-1] == 0)):
        raise ConicityError("a jump in Δr is two points at the same y, not three or more")
    return y, delta_r


def _with_zeros(y: Vector, delta_r: Vector) -> tuple[Vector, Vector]:
    """Insert the zeros of the piecewise-linear Δr inside its segments as nodes."""
    a, b = delta_r[:-1], delta_r[1:]
    crossing = (a * b < 0) & (y[1:] > y[:-1])
    i = np.flatnonzero(crossing)
    if i.size == 0:
        return y, delta_r
    y_zero = y[i] - a[i] * (y[i + 1] - y[i]) / (b[i] - a[i])
    return np.insert(y, i + 1, y_zero), np.insert(delta_r, i + 1, 0.0)


def _equilibrium(y: Vector, delta_r: Vector) -> tuple[float, int]:
    """Stable equilibrium nearest y = 0 and its node index (see ``equilibrium_offset``):
    between a node with Δr < 0 and the next node with Δr > 0 lie the zero nodes (the middle
    one is taken) or, for a jump, nothing (both nodes are at the same y)."""
    sign = np.sign(delta_r)
    nonzero = np.flatnonzero(sign != 0)
    if nonzero.size == 0:
        raise ConicityError("Δr is zero everywhere: no restoring rolling radius difference")
    rises = (sign[nonzero[:-1]] < 0) & (sign[nonzero[1:]] > 0)
    negative, positive = nonzero[:-1][rises], nonzero[1:][rises]
    if negative.size == 0:
        raise ConicityError(
            f"Δr does not change sign from negative to positive within the table "
            f"[{y[0] * 1e3:.3f}, {y[-1] * 1e3:.3f}] mm: the wheelset has no equilibrium "
            "position there (extend the table or check the sign convention Δr = r_L - r_R)")
    node = np.where(positive == negative + 1, negative, (negative + positive) // 2)
    k0 = int(node[np.argmin(np.abs(y[node]))])
    return float(y[k0]), k0


def _check_amplitudes(potential: _Potential, amplitude: Vector, method: Method) -> Vector:
    """The amplitudes to evaluate: ``amplitude`` with those at the table's largest (within
    ``AMPLITUDE_TOLERANCE``, the rounding of the limit the refusal prints) set to it.
    Raises ConicityError beyond it."""
    if method not in METHODS:
        raise ConicityError(f"method must be one of {list(METHODS)}, not {method!r}")
    if amplitude.size == 0:
        return amplitude
    if np.any(~np.isfinite(amplitude)) or np.any(amplitude <= 0):
        raise ConicityError("amplitudes must be positive (m)")
    y0, lo, hi = potential.equilibrium, potential.y[0], potential.y[-1]
    limit = potential.largest_amplitude() if method == "en15302" else min(y0 - lo, hi - y0)
    if np.any(amplitude > limit + AMPLITUDE_TOLERANCE):
        raise ConicityError(
            f"amplitude {amplitude.max() * 1e3:.3f} mm out of range: the Δr table spans "
            f"[{lo * 1e3:.3f}, {hi * 1e3:.3f}] mm with the equilibrium at "
            f"y0 = {y0 * 1e3:.3f} mm, which holds amplitudes up to {limit * 1e3:.3f} mm "
            f"({method}); extend the table")
    return np.minimum(amplitude, limit)


def _en15302(potential: _Potential, amplitude: Vector) -> tuple[Vector, Vector, Vector]:
    """Turning-point distances (left, right) from y0 and tan γe at each amplitude."""
    energy = _energy_for_amplitude(potential, amplitude)
    left = potential.turning_point(0, energy)
    right = potential.turning_point(1, energy)
    integral = _half_integral(potential, 0, left) + _half_integral(potential, 1, right)
    return left, right, (np.pi / integral) ** 2


def _energy_for_amplitude(potential: _Potential, amplitude: Vector) -> Vector:
    """C with (y2 - y1)/2 = ŷ: the width y2 - y1 is monotone in C; it is bracketed between
    two node energies (within which both turning points stay on one segment each and the
    width is smooth in √C), then regula falsi with the Illinois step on s = √C."""
    top = min(potential.halves[0][3][-1], potential.halves[1][3][-1])
    levels = np.unique(np.concatenate([[0.0, top], potential.halves[0][3],
                                       potential.halves[1][3]]))
    levels = levels[levels <= top]
    widths = potential.turning_point(0, levels) + potential.turning_point(1, levels)
    target = 2.0 * amplitude
    k = np.clip(np.searchsorted(widths, target, side="left"), 1, levels.size - 1)
    s_lo, s_hi = np.sqrt(levels[k - 1]), np.sqrt(levels[k])
    f_lo, f_hi = widths[k - 1] - target, widths[k] - target
    side = np.zeros(amplitude.shape, dtype=int)
    for _ in range(_FALSI_STEPS):
        gap = f_hi - f_lo
        s = np.where(gap > 0, s_hi - f_hi * (s_hi - s_lo) / np.where(gap > 0, gap, 1.0), s_lo)
        s = np.clip(s, s_lo, s_hi)
        f = potential.turning_point(0, s * s) + potential.turning_point(1, s * s) - target
        above = f > 0
        f_lo = np.where(above, np.where(side == -1, 0.5 * f_lo, f_lo), f)
        f_hi = np.where(above, f, np.where(side == 1, 0.5 * f_hi, f_hi))
        s_lo, s_hi = np.where(above, s_lo, s), np.where(above, s, s_hi)
        side = np.where(above, -1, 1)
    return np.asarray(s * s, dtype=np.float64)


def _half_integral(potential: _Potential, side: int, reach: Vector) -> Vector:
    """∫₀^reach du / √(C - V(u)) with C = V(reach), u = reach · sin θ (Gauss-Legendre)."""
    nodes, weights = _LEGENDRE
    theta = 0.25 * np.pi * (nodes + 1.0)
    u = reach[:, None] * np.sin(theta)
    drop = potential.energy_at(side, reach)[:, None] - potential.energy_at(side, u)
    integrand = reach[:, None] * np.cos(theta) / np.sqrt(np.maximum(drop, 1e-300))
    return np.asarray(0.25 * np.pi * np.sum(weights * integrand, axis=-1), dtype=np.float64)


def _harmonic(potential: _Potential, amplitude: Vector) -> Vector:
    theta = 2.0 * np.pi * np.arange(_PHASES) / _PHASES
    sin = np.sin(theta)
    y = potential.equilibrium + amplitude[:, None] * sin
    delta_r = np.interp(y, potential.y, potential.delta_r)
    return np.asarray(np.mean(delta_r * sin, axis=-1) / amplitude, dtype=np.float64)
