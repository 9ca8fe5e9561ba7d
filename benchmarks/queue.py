"""Issue 29: the queue on PostgreSQL as a cluster sees it — trivial-job throughput with 1, 2
and 4 ``raildyn worker`` processes (duplicates counted), and the database queries an idle
worker makes per second with LISTEN/NOTIFY (goal ≤ 0.1) against the 0.2 s poll it replaced.

Real processes on a throw-away schema of database ``test`` at 127.0.0.1:5432 (skipped if
unreachable). Queries are counted on the server, per schema, so other users of the database
do not count: ``pg_stat_user_tables`` scans (sequential + index) of the queue's tables, one per
statement that reads or updates a row (a claim check, a liveness renewal).
"""

from __future__ import annotations

import tempfile
import time
from pathlib import Path

import psycopg
from sqlalchemy import func, select

from app.db.engine import Database
from app.db.tables import Job, Worker
from app.queue import jobs
from benchmarks.service import _enqueue_noops, _postgres_schema, _process

THROUGHPUT_JOBS = 2000
IDLE_WORKERS = 4
IDLE_WINDOW_S = 60.0
STATS_SETTLE_S = 12.0
"""PostgreSQL 15 backends flush their table statistics within 10 s of going idle."""


def _exit(proc, timeout: float) -> int:
    deadline = time.monotonic() + timeout
    while proc.poll() is None:
        if time.monotonic() > deadline:
            raise TimeoutError("the workers did not exit")
        time.sleep(0.1)
    return int(proc.returncode)


def throughput(url: str, workers: int, directory: Path) -> dict:
    """``raildyn worker -c N --exit-when-idle 2`` drains 2000 noop jobs: jobs/s from the first
    claim to the last completion; every job once."""
    db = Database(url)
    with db.write_session() as session:
        session.query(Job).delete()
    db.dispose()
    _enqueue_noops(url, THROUGHPUT_JOBS)
    with _process("worker", "--concurrency", str(workers), "--exit-when-idle", "2",
                  "--database-url", url, log=directory / f"throughput-{workers}.log") as proc:
        status = _exit(proc, 600)
    db = Database(url)
    with db.read_session() as session:
        first, last, count, repeated = session.execute(select(
            func.min(Job.started_at), func.max(Job.finished_at),
            func.count().filter(Job.state == jobs.SUCCEEDED),
            func.count().filter(Job.attempt > 1))).one()
    db.dispose()
    return {"case": f"noop jobs drained by {workers} PostgreSQL worker process(es)",
            "jobs_per_s": count / (last - first), "succeeded": count,
            "jobs": THROUGHPUT_JOBS, "duplicates": repeated, "exit_status": status}


def _scans(schema_url: str) -> int:
    schema = schema_url.rsplit("search_path%3D", 1)[1]
    with psycopg.connect(host="127.0.0.1", port=5432, dbname="test", user="postgres") as conn:
        conn.execute("SELECT pg_stat_clear_snapshot()")
        row = conn.execute(
            "SELECT coalesce(sum(coalesce(seq_scan, 0) + coalesce(idx_scan, 0)), 0) "
            "FROM pg_stat_user_tables WHERE schemaname = %s", (schema,)).fetchone()
    return int(row[0]) if row else 0


def _registered(url: str, count: int) -> None:
    db = Database(url)
    deadline = time.monotonic() + 300
    while time.monotonic() < deadline:
        with db.read_session() as session:
            if session.scalar(select(func.count()).select_from(Worker).where(
                    Worker.stopped_at.is_(None))) == count:
                break
        time.sleep(0.5)
    db.dispose()


def idle_queries(url: str, directory: Path, env: dict[str, str], name: str, label: str) -> dict:
    """Statements per idle worker per second over ``IDLE_WINDOW_S``, ``IDLE_WORKERS``
    workers started on an empty queue."""
    import os

    saved = {k: os.environ.get(k) for k in env}
    os.environ.update(env)
    try:
        with _process("worker", "--concurrency", str(IDLE_WORKERS), "--database-url", url,
                      log=directory / f"idle-{name}.log"):
            _registered(url, IDLE_WORKERS)
            time.sleep(STATS_SETTLE_S)  # start-up and its first claims are not idle
            before = _scans(url)
            time.sleep(IDLE_WINDOW_S)
            after = _scans(url)
    finally:
        for key, value in saved.items():
            if value is None:
                os.environ.pop(key, None)
            else:
                os.environ[key] = value
    return {"case": f"idle queries per worker per second, {IDLE_WORKERS} workers, {label}",
            "queries_per_worker_s": (after - before) / (IDLE_WORKERS * IDLE_WINDOW_S),
            "target": 0.1 if "LISTEN" in label else None}


def run() -> list[dict]:
    with tempfile.TemporaryDirectory(prefix="raildyn-bench-") as tmp, \
            _postgres_schema() as url:
        if url is None:
            return [{"case": "queue on PostgreSQL", "skipped": "no PostgreSQL at 127.0.0.1"}]
        directory = Path(tmp)
        rows = [throughput(url, n, directory) for n in (1, 2, 4)]
        with Database(url).write_session() as session:
            session.query(Job).delete()
        rows.append(idle_queries(url, directory, {}, "listen", "LISTEN/NOTIFY (default)"))
        rows.append(idle_queries(url, directory, {"RAILDYN_IDLE_POLL_SECONDS": "0.2"},
                                 "poll", "0.2 s poll (the former behaviour)"))
    return rows


if __name__ == "__main__":
    for row in run():
        print(row)
