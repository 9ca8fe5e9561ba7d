"""Issue 29: the Dask executor bridge's overhead per chunk against a local worker's, as a
fraction of the default chunk time (goal ≤ 5 %).

The same queue of ``CHUNKS`` probe jobs that each hold their claim ``CHUNK_S`` s is drained
once by ``raildyn worker -c 1`` and once by ``raildyn worker --executor dask`` on a
LocalCluster of one single-threaded worker process, both on a SQLite file and with
``--exit-when-idle``. One slot makes every chunk pay its whole round trip (claim, load,
submit, result back, fenced completion) in series: nothing hides it behind another chunk.
Overhead per chunk = (first claim to last completion) / ``CHUNKS`` - ``CHUNK_S``.
"""

from __future__ import annotations

import tempfile
import time
from pathlib import Path

from sqlalchemy import func, select

from app.db.engine import Database
from app.db.migrations import upgrade
from app.db.tables import Job
from app.queue import jobs
from app.settings import Settings
from benchmarks.queue import _exit
from benchmarks.service import _process

CHUNKS = 20
CHUNK_S = 1.0
TARGET_FRACTION = 0.05


def _drain(url: str, args: list[str], log: Path) -> dict:
    """Enqueue the probe chunks, run the worker command until idle, time the drain."""
    db = Database(url)
    with db.write_session() as session:
        session.query(Job).delete()
        for _ in range(CHUNKS):
            jobs.enqueue(session, "noop", payload={"seconds": CHUNK_S}, max_attempts=1,
                         timeout=60.0, priority=jobs.PRIORITY_STUDY)
    with _process("worker", *args, "--exit-when-idle", "2", "--database-url", url,
                  log=log) as proc:
        status = _exit(proc, 600)
    with db.read_session() as session:
        first, last, done = session.execute(select(
            func.min(Job.started_at), func.max(Job.finished_at),
            func.count().filter(Job.state == jobs.SUCCEEDED))).one()
    db.dispose()
    return {"overhead_per_chunk_s": (last - first) / CHUNKS - CHUNK_S, "succeeded": done,
            "exit_status": status}


def run() -> list[dict]:
    from distributed import LocalCluster

    chunk_seconds = Settings().study_chunk_seconds
    with tempfile.TemporaryDirectory(prefix="raildyn-bench-") as tmp:
        directory = Path(tmp)
        url = f"sqlite:///{directory / 'bridge.db'}"
        upgrade(url)
        local = _drain(url, ["--concurrency", "1"], directory / "local.log")
        with LocalCluster(n_workers=1, threads_per_worker=1, processes=True,
                          dashboard_address=None) as cluster:
            time.sleep(1.0)
            dask = _drain(url, ["--executor", "dask", "--scheduler", cluster.scheduler_address],
                          directory / "dask.log")
    extra = dask["overhead_per_chunk_s"] - local["overhead_per_chunk_s"]
    return [
        {"case": f"local worker, {CHUNKS} chunks of {CHUNK_S:g} s, one slot, SQLite", **local},
        {"case": f"Dask bridge, {CHUNKS} chunks of {CHUNK_S:g} s, one 1-thread worker process",
         **dask},
        {"case": f"Dask overhead per chunk beyond a local worker's, over the default "
                 f"{chunk_seconds:g} s chunk", "fraction": extra / chunk_seconds,
         "extra_s": extra, "target": TARGET_FRACTION},
    ]


if __name__ == "__main__":
    for row in run():
        print(row)
