"""The creep laws by name, all with one vectorised signature (``CreepLaw``).

    law(ξ, η, φ, N, a, b, *, friction, shear_modulus, poisson, speed) -> (F_x, F_y, M_z)

Creepages ξ (longitudinal), η (lateral, in the contact plane) (-) and spin φ (1/m); normal
force N (N); Hertz semi-axes a (rolling direction), b (lateral) (m); friction μ (-); shear
modulus G (Pa) and Poisson's ratio ν of both bodies; rolling speed V (m/s, used by laws whose
friction falls with the slip velocity). Returns the forces on the wheel along the contact
plane's longitudinal and lateral axes (N) and the moment about its normal (N·m), arrays of the
broadcast shape; a patch with N ≤ 0 transmits nothing. Signs follow Kalker's linear theory:
F_x = -G ab C11 ξ, F_y = -G ab C22 η - G (ab)^{3/2} C23 φ, M_z = G (ab)^{3/2} C23 η -
G (ab)² C33 φ for small creepage (``solver.creep.kalker``).

- ``kalker-linear``: those linear forces, unbounded (Kalker 1967).
- ``mit-heuristic``: the same scaled by the MIT report's saturation ε(β) (App. G, G-11).
- ``fastsim``: Kalker's simplified theory (``solver.creep.fastsim``; options ``grid``,
  ``bound``).
- ``polach``: Polach's closed form with spin (``solver.creep.polach``; options ``k_a``,
  ``k_s``, ``friction_ratio``, ``friction_decay``).
"""

from __future__ import annotations

from collections.abc import Callable
from functools import partial
from typing import Literal, Protocol, cast, get_args

import numpy as np
from numpy.typing import ArrayLike, NDArray

from solver.creep.fastsim import ASPECT_RANGE, fastsim
from solver.creep.heuristic import saturation_coefficient
from solver.creep.kalker import CreepCoefficients, creep_coefficients
from solver.creep.polach import polach

Array = NDArray[np.float64]
CreepLawName = Literal["kalker-linear", "mit-heuristic", "fastsim", "polach"]
CREEP_LAW_NAMES: tuple[str, ...] = get_args(CreepLawName)


class CreepLaw(Protocol):
    """The creep-law signature of the module docstring."""

    def __call__(self, xi: ArrayLike, eta: ArrayLike, phi: ArrayLike,
                 normal_force: ArrayLike, a: ArrayLike, b: ArrayLike, *,
                 friction: ArrayLike, shear_modulus: float, poisson: float,
                 speed: float = 0.0) -> tuple[Array, Array, Array]: ...


def _linear(xi: ArrayLike, eta: ArrayLike, phi: ArrayLike, normal_force: ArrayLike,
            a: ArrayLike, b: ArrayLike, shear_modulus: float, poisson: float
            ) -> tuple[Array, Array, Array, Array]:
    """Kalker's linear forces of loaded patches (zero elsewhere) and the loads."""
    xi, eta, phi, load, a, b = np.broadcast_arrays(*(np.asarray(v, dtype=float) for v in (
        xi, eta, phi, normal_force, a, b)))
    loaded = load > 0.0
    a, b = np.where(loaded, a, 1.0), np.where(loaded, b, 1.0)
    ratio = np.clip(a / b, *ASPECT_RANGE)
    area = a * b  # the coefficients at the clipped a/b, keeping the patch area
    c: CreepCoefficients = creep_coefficients(np.sqrt(area * ratio), np.sqrt(area / ratio),
                                              shear_modulus, poisson)
    fx = np.where(loaded, -c.f33 * xi, 0.0)
    fy = np.where(loaded, -c.f11 * eta - c.f12 * phi, 0.0)
    mz = np.where(loaded, c.f12 * eta - c.f22 * phi, 0.0)
    return fx, fy, mz, load


def kalker_linear(xi: ArrayLike, eta: ArrayLike, phi: ArrayLike, normal_force: ArrayLike,
                  a: ArrayLike, b: ArrayLike, *, friction: ArrayLike, shear_modulus: float,
                  poisson: float, speed: float = 0.0) -> tuple[Array, Array, Array]:
    """Kalker's linear creep forces (module docstring); ``friction`` and ``speed`` unused."""
    del friction, speed
    fx, fy, mz, _ = _linear(xi, eta, phi, normal_force, a, b, shear_modulus, poisson)
    return fx, fy, mz


def mit_heuristic(xi: ArrayLike, eta: ArrayLike, phi: ArrayLike, normal_force: ArrayLike,
                  a: ArrayLike, b: ArrayLike, *, friction: ArrayLike, shear_modulus: float,
                  poisson: float, speed: float = 0.0) -> tuple[Array, Array, Array]:
    """Kalker's linear forces scaled by ε(β), β = |(F_x, F_y)|/(μN) (MIT report App. G,
    G-11..G-13; ``solver.creep.heuristic``); ``speed`` unused."""
    del speed
    fx, fy, mz, load = _linear(xi, eta, phi, normal_force, a, b, shear_modulus, poisson)
    limit = np.asarray(friction, dtype=float) * load
    beta = np.where(limit > 0.0, np.hypot(fx, fy) / np.where(limit > 0.0, limit, 1.0), 0.0)
    eps = np.where(limit > 0.0, saturation_coefficient(beta), 0.0)
    return eps * fx, eps * fy, eps * mz


CREEP_LAWS: dict[str, CreepLaw] = {
    "kalker-linear": kalker_linear, "mit-heuristic": mit_heuristic, "fastsim": fastsim,
    "polach": polach,
}


def creep_law(name: str, **options: object) -> CreepLaw:
    """The law ``name`` (one of ``CREEP_LAW_NAMES``) with its options bound (FASTSIM:
    ``grid``, ``bound``; Polach: ``k_a``, ``k_s``, ``friction_ratio``, ``friction_decay``)."""
    if name not in CREEP_LAWS:
        raise ValueError(f"unknown creep law {name!r}; one of {', '.join(CREEP_LAW_NAMES)}")
    law = CREEP_LAWS[name]
    if not options:
        return law
    return cast(CreepLaw, partial(cast(Callable[..., object], law), **options))
