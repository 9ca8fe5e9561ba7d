"""Issue 26 speed target: a 1,000-point curving study of the six-axle locomotive (whole
assembled vehicle on S1002/UIC60, ``solver.curving.assembled``) through `raildyn serve
--workers 2` on SQLite, submit to done, ≤ 30 s on 2 cores. The same points evaluated in
this process (``solver.studies.evaluate``, one core) are reported beside it, so that a
loaded machine's service figure can be read against the solver's own cost."""

from __future__ import annotations

import tempfile
import time
from pathlib import Path

import httpx

from benchmarks.service import _server, _wait
from benchmarks.studies import _study
from solver import presets
from solver.curving import CurveCondition
from solver.studies.evaluate import evaluate
from solver.studies.options import StudyOptions

POINTS = 1000
CONDITION = {"radius": "300 m", "cant_deficiency": "0.05 rad"}
STUDY = {"kind": "curving", "base": {"preset": "locomotive-6axle"},
         "options": {"curving": CONDITION},
         "axes": [{"field": "curve.radius", "start": "250 m", "stop": "2000 m",
                   "num": POINTS}]}


def _in_process() -> float:
    """Seconds for the study's points in this process (kernels compiled beforehand)."""
    spec = presets.load("locomotive-6axle")
    options = StudyOptions(curving=CurveCondition(**CONDITION))
    radii = [250 + (2000 - 250) * k / (POINTS - 1) for k in range(POINTS)]
    evaluate("curving", spec, [{"curve.radius": radii[0]}], options)
    start = time.perf_counter()
    rows = evaluate("curving", spec, [{"curve.radius": r} for r in radii], options)
    elapsed = time.perf_counter() - start
    failed = [row["error"] for row in rows if row["error"]]
    if failed:
        raise RuntimeError(f"{len(failed)} points failed, e.g. {failed[0]}")
    return elapsed


def run() -> list[dict]:
    rows = [{"case": f"{POINTS}-point curving study, six-axle locomotive, in process (1 core)",
             "median_s": _in_process(), "target_s": None}]
    with tempfile.TemporaryDirectory(prefix="raildyn-bench-") as tmp:
        directory = Path(tmp)
        with _server(f"sqlite:///{directory / 'curving.db'}", directory, workers=2) as url:
            _wait(lambda: httpx.get(f"{url}/ready").json().get("workers") == 2, 60)
            elapsed, progress = _study(url, STUDY)
    rows.append({"case": f"{POINTS}-point curving study, six-axle locomotive, 2 workers, "
                         "SQLite", "median_s": elapsed, "target_s": 30.0, **progress})
    return rows
