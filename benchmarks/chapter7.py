"""Issue 12 speed targets: one freight25 critical speed ≤ 3x the bare eigenvalue calls of its
search, and a 10,000-point freight-car study (warp stiffness x conicity) through
`raildyn serve --workers 2` on SQLite ≤ 60 s."""

from __future__ import annotations

import tempfile
import time
from pathlib import Path

import httpx
import numpy as np

from benchmarks.service import _server, _wait
from benchmarks.studies import _study
from benchmarks.timing import median_seconds
from solver import presets, stability


def _eigvals_share(func) -> tuple[float, float, int]:
    """(total s, s inside numpy.linalg.eigvals, calls) of one ``func()``."""
    original = np.linalg.eigvals
    spent, calls = [0.0], [0]

    def timed(a):
        start = time.perf_counter()
        try:
            return original(a)
        finally:
            spent[0] += time.perf_counter() - start
            calls[0] += 1

    np.linalg.eigvals = timed
    try:
        start = time.perf_counter()
        func()
        total = time.perf_counter() - start
    finally:
        np.linalg.eigvals = original
    return total, spent[0], calls[0]


def single(name: str) -> dict:
    spec = presets.load(name)
    search = lambda: stability.critical_speeds([spec])  # noqa: E731
    median = median_seconds(search, repeat=20)
    shares = [_eigvals_share(search) for _ in range(10)]
    total, inside, calls = min(shares)
    return {"case": f"one {name} critical speed (model + batched search)", "median_s": median,
            "target_s": None, "eigvals_calls": calls, "ratio_to_bare_eigvals": total / inside,
            "ratio_target": 3.0}


def study_10k_freight(directory: Path) -> dict:
    body = {"kind": "stability", "base": {"preset": "freight-three-piece"}, "combine": "grid",
            "axes": [{"field": "secondary.warp_stiffness", "start": "2e5 N*m/rad",
                      "stop": "2e7 N*m/rad", "num": 100, "spacing": "log"},
                     {"field": "wheel_rail.conicity", "start": 0.02, "stop": 0.3, "num": 100}]}
    with _server(f"sqlite:///{directory / 'freight.db'}", directory, workers=2) as url:
        _wait(lambda: httpx.get(f"{url}/ready").json().get("workers") == 2, 60)
        elapsed, progress = _study(url, body, poll=0.5)
    return {"case": "100 x 100 freight25 stability grid, 2 workers, SQLite",
            "median_s": elapsed, "target_s": 60.0, **progress}


def run() -> list[dict]:
    rows = [single("freight-three-piece"), single("locomotive-6axle")]
    with tempfile.TemporaryDirectory(prefix="raildyn-bench-") as tmp:
        rows.append(study_10k_freight(Path(tmp)))
    return rows
