"""Mode tracking: every eigenvalue branch followed across the speed scan, and named.

Sorting eigenvalues by damping (as the critical-speed scan does) mixes modes: the least
damped root at 10 m/s is a carbody sway at 0.6 Hz, at 60 m/s the truck's hunting at 5 Hz.
Here each root is followed from one scan speed to the next by the continuity of its
eigenvector, measured by the modal assurance criterion

    MAC(φ, ψ) = |φᴴψ|² / ((φᴴφ)(ψᴴψ))     (Allemang & Brown 1982),

between the state eigenvectors at neighbouring speeds. Two roots that cross (or pass close)
can have similar shapes near the crossing and a conjugate pair has equal |φ|, so MAC alone
is ambiguous there; the fallback is the distance of each root from the branch's linear
extrapolation from the two previous speeds. The cost of joining branch b to root j is

    (1 − MAC) + |s_pred,b − s_j| / (|s_pred,b| + |s_j|),

and the joins at each speed are the assignment of least total cost (Hungarian algorithm,
``scipy.optimize.linear_sum_assignment``), so every root belongs to exactly one branch.

Branches are reported in the upper half plane (a root's conjugate is the same mode); purely
real branches (creep-dominated, overdamped) are left out unless they go unstable. A branch
is named from its kinetic-energy distribution over the coordinates, T_i ∝ m_i |q_i|² (m_i
the diagonal mass or inertia of coordinate i), averaged over the scan, by the first
:class:`ModeClass` of its family that holds the largest share; the truck-side branch that
goes unstable first (or, if none does, the least damped one whose frequency grows with
speed) is the hunting (kinematic) mode, MIT report Section 2.3.1. The classes are data: a
new model family adds its table to :data:`FAMILIES`.
"""

from __future__ import annotations

import re
from dataclasses import dataclass
from functools import lru_cache

import numpy as np
from scipy.interpolate import CubicSpline
from scipy.optimize import brentq, linear_sum_assignment

from solver.mechanics.system import LinearModel
from solver.stability.modal import (
    NEGLIGIBLE_EIGENVALUE,
    damping_ratios,
    frequencies,
    least_damped,
)

HUNTING = "hunting (kinematic)"
"""Name of the truck-side branch that goes unstable first (else the least damped one whose
frequency grows with speed)."""

BODY_HUNTING = "body hunting"
"""Prefix of the name of a carbody branch that goes unstable."""

SPEED_TOLERANCE = 1e-4
"""Absolute tolerance on a branch's refined crossing speed, m/s (as the scan's)."""


@dataclass(frozen=True)
class ModeClass:
    """A kind of mode of one family: the coordinates (regular expression on the coordinate
    names) whose kinetic-energy share identifies it, and its names. When several branches
    fall in one class they are named in order of increasing mean frequency from ``names``
    (e.g. lower sway below upper sway), extra ones numbered. ``truck_side`` classes are the
    candidates for the hunting mode."""

    names: tuple[str, ...]
    coordinates: str
    truck_side: bool = False


def _truck_classes(prefix: str) -> tuple[ModeClass, ...]:
    """Truck-side classes; coordinates a family lacks simply hold no energy."""
    return (
        ModeClass(("wheelset yaw",), rf"^{prefix}wheelset\d+\.yaw$", truck_side=True),
        ModeClass(("wheelset lateral",), rf"^{prefix}wheelset\d+\.lateral$", truck_side=True),
        ModeClass(("truck yaw",), rf"^{prefix}truck\d*\.yaw$", truck_side=True),
        ModeClass(("truck lateral",), rf"^{prefix}truck\d*\.lateral$", truck_side=True),
        ModeClass(("truck roll",), rf"^{prefix}truck\d*\.roll$", truck_side=True),
        ModeClass(("bolster yaw",), rf"^{prefix}bolster\d*\.yaw$", truck_side=True),
        ModeClass(("bolster lateral",), rf"^{prefix}bolster\d*\.lateral$", truck_side=True),
        ModeClass(("bolster roll",), rf"^{prefix}bolster\d*\.roll$", truck_side=True),
        ModeClass(("side frame lateral",), rf"^{prefix}side_frame\d+\.lateral$",
                  truck_side=True),
        ModeClass(("side frame warp",), rf"^{prefix}side_frame\d+\.longitudinal$",
                  truck_side=True),
    )


CARBODY_CLASSES = (
    ModeClass(("carbody yaw",), r"^carbody\.yaw$"),
    ModeClass(("lower sway", "upper sway"), r"^carbody\.(lateral|roll)$"),
    ModeClass(("bounce",), r"^carbody\.(bounce|vertical)$"),
    ModeClass(("pitch",), r"^carbody\.pitch$"),
)


@dataclass(frozen=True)
class ModeFamily:
    """Naming table of one model family: its mode classes and, for vehicles with two
    trucks, the coordinates of each truck (a truck-side mode with two thirds of its energy
    in one truck is called after it, e.g. 'rear truck yaw')."""

    classes: tuple[ModeClass, ...]
    trucks: tuple[tuple[str, str], ...] = ()


FAMILIES: dict[str, ModeFamily] = {
    "truck6": ModeFamily(_truck_classes("")),
    "vehicle15": ModeFamily(_truck_classes(r"truck\d\.") + CARBODY_CLASSES,
                            (("front", r"^truck1\."), ("rear", r"^truck2\."))),
    "wagon42": ModeFamily(_truck_classes("") + CARBODY_CLASSES,
                          (("front", r"^(wheelset[12]|truck1|bolster1)\."),
                           ("rear", r"^(wheelset[34]|truck2|bolster2)\."))),
    "freight25": ModeFamily(_truck_classes("") + CARBODY_CLASSES,
                            (("front", r"^(wheelset[12]|side_frame[12]|bolster1)\."),
                             ("rear", r"^(wheelset[34]|side_frame[34]|bolster2)\."))),
    "loco17": ModeFamily(_truck_classes("") + CARBODY_CLASSES,
                         (("front", r"^(wheelset[12]|truck1)\."),
                          ("rear", r"^(wheelset[34]|truck2)\."))),
    "loco21": ModeFamily(_truck_classes("") + CARBODY_CLASSES,
                         (("front", r"^(wheelset[123]|truck1)\."),
                          ("rear", r"^(wheelset[456]|truck2)\."))),
}
"""Mode naming per linear model family (``StabilityResult.model``); a new family adds its
table here."""


@dataclass(frozen=True)
class Branch:
    """One tracked root over the scan speeds (upper half plane), with its name."""

    name: str
    eigenvalues: np.ndarray  # complex, (S,)
    critical_speed: float | None
    dominant_dof: str

    @property
    def damping_ratio(self) -> np.ndarray:
        return damping_ratios(self.eigenvalues)

    @property
    def frequency(self) -> np.ndarray:
        return frequencies(self.eigenvalues)


def mac(a: np.ndarray, b: np.ndarray) -> np.ndarray:
    """MAC between the columns of ``a`` (n, p) and of ``b`` (n, q): a (p, q) array in [0, 1]."""
    cross = np.abs(a.conj().T @ b) ** 2
    norms = np.outer(np.sum(np.abs(a) ** 2, axis=0), np.sum(np.abs(b) ** 2, axis=0))
    result: np.ndarray = cross / np.where(norms > 0, norms, 1.0)
    return result


def follow(speeds: np.ndarray, values: np.ndarray, vectors: np.ndarray) -> np.ndarray:
    """Branch order: ``order[k, b]`` is the root of speed k that continues branch b.

    ``values`` (S, R) and ``vectors`` (S, R, R) are the eigen-decompositions at the scan
    speeds (columns of ``vectors[k]`` the eigenvectors).
    """
    n_speeds, n_roots = values.shape
    order = np.empty((n_speeds, n_roots), dtype=int)
    order[0] = np.arange(n_roots)
    for k in range(1, n_speeds):
        previous = values[k - 1, order[k - 1]]
        predicted = previous
        if k >= 2:
            slope = (previous - values[k - 2, order[k - 2]]) / (speeds[k - 1] - speeds[k - 2])
            predicted = previous + slope * (speeds[k] - speeds[k - 1])
        shape = mac(vectors[k - 1][:, order[k - 1]], vectors[k])
        gap = np.abs(predicted[:, None] - values[k][None, :])
        scale = np.abs(predicted)[:, None] + np.abs(values[k])[None, :]
        cost = (1.0 - shape) + gap / np.where(scale > 0, scale, 1.0)
        _, order[k] = linear_sum_assignment(cost)
    return order


def track(system: LinearModel, speeds: np.ndarray, values: np.ndarray, vectors: np.ndarray,
          family: str, known_crossings: tuple[float, ...] = ()) -> list[Branch]:
    """Every oscillatory (or unstable) branch of ``system`` over ``speeds``, named.

    ``values`` (S, R) and ``vectors`` (S, R, R) are the eigen-decompositions of the state
    matrices A(V) at ``speeds`` (``numpy.linalg.eig``, shared with the scan);
    ``family`` selects the naming table of :data:`FAMILIES`; ``known_crossings`` are the
    refined destabilizing crossings of the least-damped mode (m/s), reused for the branch
    that is the least damped one there instead of being refined again.
    """
    order = follow(speeds, values, vectors)
    roots = np.take_along_axis(values, order, axis=1)  # (S, branch)
    shapes = np.take_along_axis(vectors[:, :system.size, :], order[:, None, :], axis=2)
    kept = _upper_half_plane(roots)
    energy = _energy_shares(shapes[:, :, kept], _coordinate_mass(system), roots[:, kept])
    branches = [roots[:, b] for b in kept]
    least = least_damped(values)[0]
    critical = [_branch_critical_speed(speeds, roots[:, b], least, known_crossings)
                for b in kept]
    names = _names(family, system.dofs, energy, branches, critical)
    return [
        Branch(name, s, v, system.dofs[int(np.argmax(energy[i]))])
        for i, (name, s, v) in enumerate(zip(names, branches, critical, strict=True))
    ]


def _upper_half_plane(roots: np.ndarray) -> list[int]:
    """Branches that are modes: those that never leave the closed upper half plane (one of
    each conjugate pair), without rigid-body roots and purely real stable ones.

    At low speed some creep-dominated roots are overdamped and pass through exceptional
    points (a complex pair meets on the real axis and splits); a branch that comes out of
    such a point in the lower half plane is the conjugate of one that is kept, and is left
    out. This loses at most the overdamped part of a heavily damped creep mode, never an
    oscillatory one.
    """
    magnitude = np.abs(roots)
    tiny = 1e-9 * np.maximum(magnitude, 1.0)
    upper = np.all(roots.imag >= -tiny, axis=0)
    oscillating = np.any(roots.imag > tiny, axis=0)
    unstable = np.any(roots.real > 0, axis=0)
    rigid = np.any(magnitude <= NEGLIGIBLE_EIGENVALUE, axis=0)
    return [int(b) for b in np.flatnonzero(upper & (oscillating | unstable) & ~rigid)]


def _coordinate_mass(system: LinearModel) -> np.ndarray:
    """Diagonal mass or inertia of each coordinate (kg, kg·m²); ones if unknown."""
    if hasattr(system, "mass"):
        return np.diag(system.mass).astype(float)
    inertia = getattr(system, "coordinate_mass", None)
    return np.ones(system.size) if inertia is None else np.asarray(inertia, dtype=float)


def _energy_shares(shapes: np.ndarray, mass: np.ndarray, roots: np.ndarray) -> np.ndarray:
    """Kinetic-energy share of each coordinate per branch, (B, n): the mean over the speeds
    at which the branch oscillates (over all speeds if it never does)."""
    energy = mass[None, :, None] * np.abs(shapes) ** 2  # (S, n, B)
    energy = energy / np.maximum(energy.sum(axis=1, keepdims=True), 1e-300)
    oscillating = np.abs(roots.imag) > 1e-9 * np.maximum(np.abs(roots), 1.0)  # (S, B)
    weight = np.where(oscillating.any(axis=0), oscillating, True).astype(float)
    shares: np.ndarray = np.einsum("snb,sb->bn", energy, weight) / weight.sum(axis=0)[:, None]
    return shares


def _branch_critical_speed(speeds: np.ndarray, roots: np.ndarray, least: np.ndarray,
                           known_crossings: tuple[float, ...]) -> float | None:
    """First destabilizing zero-damping speed of one branch.

    Where the branch is the least damped root at both ends of its first unstable grid
    interval, that is a crossing the scan has refined already (``known_crossings``);
    otherwise the root of the cubic spline through Re(s) of the branch over the scan (the
    branch is smooth by construction; on the presets this agrees with a Brent refinement
    on the eigenvalues to 3e-5 m/s, below ``SPEED_TOLERANCE``).
    """
    unstable = np.flatnonzero(damping_ratios(roots) < 0)
    if unstable.size == 0:
        return None
    k = int(unstable[0])
    if k == 0:
        return float(speeds[0])
    low, high = speeds[k - 1], speeds[k]
    zeta = damping_ratios(roots)
    if zeta[k - 1] == least[k - 1] and zeta[k] == least[k]:
        known = [v for v in known_crossings if low <= v <= high]
        if known:
            return known[0]
    spline = CubicSpline(speeds, roots.real)
    inside = [float(v) for v in spline.roots(extrapolate=False) if low <= v <= high]
    return inside[0] if inside else float(brentq(spline, low, high, xtol=SPEED_TOLERANCE))


def _names(family: str, dofs: tuple[str, ...], energy: np.ndarray, roots: list[np.ndarray],
           critical: list[float | None]) -> list[str]:
    """A name per branch: its mode class (qualified by truck), and the unstable truck-side
    branches named hunting in order of critical speed."""
    table = FAMILIES.get(family, ModeFamily(()))
    classes = table.classes
    chosen = [int(np.argmax([share[_matching(c.coordinates, dofs)].sum() for c in classes]))
              if classes else -1 for share in energy]
    mean_frequency = [float(np.mean(frequencies(s))) for s in roots]
    names = [""] * len(roots)
    for rank, b in enumerate(_hunting_branches(classes, chosen, roots, critical)):
        names[b] = HUNTING if rank == 0 else f"{HUNTING} {rank + 1}"
    groups: dict[tuple[str, int], list[int]] = {}
    for b, (share, c) in enumerate(zip(energy, chosen, strict=True)):
        if not names[b] and c >= 0:
            groups.setdefault((_truck_qualifier(table, dofs, share), c), []).append(b)
    for (qualifier, c), members in groups.items():
        ordinal = classes[c].names
        for rank, b in enumerate(sorted(members, key=lambda b: mean_frequency[b])):
            names[b] = qualifier + (ordinal[rank] if rank < len(ordinal)
                                    else f"{ordinal[-1]} {rank - len(ordinal) + 2}")
    return [_body_hunting(name, critical[b], classes[chosen[b]] if chosen[b] >= 0 else None)
            or f"mode {b + 1}" for b, name in enumerate(names)]


def _body_hunting(name: str, critical: float | None, mode_class: ModeClass | None) -> str:
    """A carbody mode that goes unstable is body hunting ('primary hunting' of the car body,
    Garg & Dukkipati ch. 7, seed 002), and its name says so: 'body hunting (carbody yaw)'."""
    if critical is None or not name or mode_class is None or mode_class.truck_side:
        return name
    return f"{BODY_HUNTING} ({name})"


@lru_cache(maxsize=256)
def _matching(pattern: str, dofs: tuple[str, ...]) -> np.ndarray:
    """Mask of the coordinates whose names match ``pattern``."""
    return np.array([bool(re.search(pattern, dof)) for dof in dofs])


def _truck_qualifier(table: ModeFamily, dofs: tuple[str, ...], share: np.ndarray) -> str:
    """'front ' or 'rear ' when one truck holds two thirds of the branch's energy."""
    for qualifier, pattern in table.trucks:
        if share[_matching(pattern, dofs)].sum() >= 2 / 3:
            return qualifier + " "
    return ""


def _hunting_branches(classes: tuple[ModeClass, ...], chosen: list[int],
                      roots: list[np.ndarray], critical: list[float | None]) -> list[int]:
    """Truck-side branches that go unstable, by critical speed; if none does, the least
    damped truck-side branch with the kinematic signature (its frequency at least doubles
    over the scan, as Klingel's f = V/2π·√(λ/(r₀a)) grows with speed); else none."""
    candidates = [b for b, c in enumerate(chosen) if c >= 0 and classes[c].truck_side]
    speeds = {b: v for b in candidates if (v := critical[b]) is not None}
    if speeds:
        return sorted(speeds, key=speeds.__getitem__)
    kinematic = [b for b in candidates if _kinematic(frequencies(roots[b]))]
    if not kinematic:
        return []
    return [min(kinematic, key=lambda b: float(np.min(damping_ratios(roots[b]))))]


def _kinematic(frequency: np.ndarray) -> bool:
    """Frequency at the highest scan speed positive and at least twice that at the lowest."""
    return bool(frequency[-1] > 0 and frequency[-1] >= 2 * frequency[0])
