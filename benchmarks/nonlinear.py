"""Issue 6 speed targets: 10 s of simulated running in ≤ 1 s of wall time on one core, a
nonlinear critical speed in ≤ 30 s, and a 10-point sweep of nonlinear critical speed through
the service on both cores (freight wagon, ``indian-freight-empty``)."""

from __future__ import annotations

import json
import tempfile
from pathlib import Path

import httpx
import numpy as np

from benchmarks.service import _server, _wait
from benchmarks.studies import _study
from benchmarks.timing import median_seconds
from solver import presets
from solver.nonlinear import critical_speed, linear_critical_speed, linearize, simulate
from solver.nonlinear import parameters as P
from solver.nonlinear.critical_speed import hunting_disturbance
from solver.nonlinear.model import derivatives
from solver.nonlinear.simulation import centred_state

EXAMPLES = Path(__file__).resolve().parents[1] / "examples"


POLL_S = 0.25
"""Status polls of the sweep; at the 50 ms of the other studies' benchmarks the API server
took a share of the two cores from the workers (jobs ran ≈1.4× slower)."""


def service_sweep() -> list[dict]:
    """The first two K_px values of examples/kanoje-fig-1b.json (5 K_py × 2 K_px = 10 nonlinear
    critical speeds) by the ramp-down, submit to done, with one and with two worker processes
    (SQLite). It measures the queue's scaling over long CPU-bound jobs of unequal length, as
    in issue 6; the default continuation's points (≈20 s to minutes each: tracking below the
    fold, the other kind's probe) took 7.5 min for 5 points on one worker, and their own cost
    is measured by benchmarks/continuation.py."""
    body = json.loads((EXAMPLES / "kanoje-fig-1b.json").read_text())
    body["axes"][1]["values"] = body["axes"][1]["values"][:2]
    body["options"]["stability"]["nonlinear_method"] = "ramp"
    rows, elapsed = [], {}
    for workers in (1, 2):
        with tempfile.TemporaryDirectory(prefix="raildyn-bench-") as tmp:
            directory = Path(tmp)
            with _server(f"sqlite:///{directory / 'sweep.db'}", directory, workers) as url:
                _wait(lambda url=url, workers=workers:
                      httpx.get(f"{url}/ready").json().get("workers") == workers, 60)
                elapsed[workers], progress = _study(url, body, POLL_S)
        rows.append({"case": f"10-point nonlinear critical-speed sweep (ramp-down), "
                             f"{workers} worker(s)",
                     "median_s": elapsed[workers], "target_s": None, **progress})
    rows[-1]["speedup_vs_1_worker"] = elapsed[1] / elapsed[2]
    return rows


def run() -> list[dict]:
    spec = presets.load("indian-freight-empty")
    p = P.pack(spec, 20.0)
    x = centred_state(p)
    mode = np.zeros(8, dtype=np.int64)
    hunting = hunting_disturbance(spec, 50.0)
    tread = simulate(spec, 20.0, 10.0)
    flange = simulate(spec, 50.0, 10.0, initial_state=hunting)
    nonlinear = critical_speed(spec, method="ramp")
    return [
        {"case": "right-hand side, 42 states (one call)",
         "median_s": median_seconds(lambda: derivatives(x, p, mode), repeat=2000),
         "target_s": None},
        {"case": "10 s at 20 m/s, tread contact (decaying)",
         "median_s": median_seconds(lambda: simulate(spec, 20.0, 10.0), repeat=5),
         "target_s": 1.0, "flange_contacts": 0 if not tread.flange_events else
         sum(e.kind == "onset" for e in tread.flange_events)},
        {"case": "10 s at 50 m/s, flange-contact limit cycle",
         "median_s": median_seconds(
             lambda: simulate(spec, 50.0, 10.0, initial_state=hunting), repeat=3, warmup=1),
         "target_s": 1.0,
         "flange_contacts": sum(e.kind == "onset" for e in flange.flange_events)},
        {"case": "linearize (42 × 42 Jacobian) at 40 m/s",
         "median_s": median_seconds(lambda: linearize(spec, 40.0), repeat=50),
         "target_s": None},
        {"case": "linear critical speed (20-speed scan + Brent)",
         "median_s": median_seconds(lambda: linear_critical_speed(spec), repeat=10),
         "target_s": None},
        {"case": "nonlinear critical speed (ramp-down + bisection)",
         "median_s": median_seconds(lambda: critical_speed(spec, method="ramp"), repeat=1,
                                    warmup=0),
         "target_s": 30.0, "critical_speed_mps": nonlinear.critical_speed,
         "runs": len(nonlinear.branch)},
        *service_sweep(),
    ]
