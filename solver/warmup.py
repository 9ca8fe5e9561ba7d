"""Compile every solver kernel into numba's disk cache: ``python -m solver.warmup``.

``make setup`` runs it once after installing, so that the first analysis of a fresh
checkout (a curving request, a nonlinear critical speed) does not wait for numba: compiling
from an empty cache took 32 s for curving and 22 s for the wagon's integrator on the 2-core
machine (2026-12-16). Each step below is the smallest call that reaches a family of
kernels; the cache is keyed by ``solver.compiled_cache``, so after an edit the kernels that
depend on it compile again on first use (or by running this again).
"""

from __future__ import annotations

import time

import numpy as np

from solver import curving, presets
from solver.nonlinear import parameters as P
from solver.nonlinear import shooting
from solver.nonlinear import states as S
from solver.nonlinear.simulation import centred_state, simulate
from solver.spec import VehicleSpec
from solver.spec.freight import FreightWagonSpec


def _curving() -> None:
    """Contact kernel, its tangents and the compiled truck Newton solve."""
    vehicle = presets.load("mit-conventional-new-loaded")
    assert isinstance(vehicle, VehicleSpec)
    curving.analyze(vehicle, degree_of_curve=10)


def _wagon() -> None:
    """The wagon's integrator with flange events, the logged/replayed half-period map of
    the continuation's shooting and its contact-mode check (with these, a fresh process's
    first ``critical_speed`` compiles nothing: checked with ``NUMBA_DEBUG_CACHE=1``)."""
    wagon = presets.load("indian-freight-empty")
    assert isinstance(wagon, FreightWagonSpec)
    simulate(wagon, 40.0, duration=0.05)
    p = P.pack(wagon, 40.0)
    x0 = centred_state(p)
    mode = np.zeros(S.N_RAILS, dtype=np.int64)
    run = shooting.half_period(x0, mode, p, 0.02, 1e-6, 1e-9, 1e-3)
    shooting.replayed(run, x0, p, 0.02)
    shooting.consistent_mode(x0, p, mode)


def main() -> None:
    for name, step in (("curving", _curving), ("nonlinear wagon", _wagon)):
        start = time.perf_counter()
        step()
        print(f"compiled {name} kernels in {time.perf_counter() - start:.1f} s")


if __name__ == "__main__":
    main()
