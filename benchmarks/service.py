"""Issue 3 speed targets: submit latency under 50 concurrent clients (median ≤ 10 ms, p99 ≤
50 ms), queue overhead per job (claim + result write ≤ 5 ms on SQLite), jobs/s drained by two
workers on SQLite and PostgreSQL, and a 10,000-point stability study in ≤ 60 s; /health's
latency while 40 concurrent contact reports compute in the bounded pool (app/api/compute.py;
slowest answer ≤ 0.3 s; tests/service/test_compute_pool.py checks that it answers and that
the excess is refused).

Everything runs as real processes on real databases in a temporary directory (PostgreSQL:
a throw-away schema in database ``test`` on 127.0.0.1:5432, skipped if unreachable).
"""

from __future__ import annotations

import asyncio
import json
import os
import random
import signal
import socket
import statistics
import subprocess
import sys
import tempfile
import threading
import time
import uuid
from collections.abc import Iterator
from contextlib import contextmanager
from pathlib import Path

import httpx
import psycopg
from sqlalchemy import func, select

from app.cli.worker import worker_tasks
from app.db.engine import Database
from app.db.migrations import upgrade
from app.db.tables import Job
from app.queue import jobs
from app.queue.worker import WorkerProcess
from app.settings import Settings

ROOT = Path(__file__).resolve().parents[1]
CLIENTS = 50
SUBMITS_PER_CLIENT = 20
CLIENT_PAUSE_S = 0.2
"""Mean think time of a scripted client before each submission (exponentially distributed;
50 clients then offer about 250 submissions/s; see docs/benchmarks.md)."""
STABILITY = {"preset": "mit-conventional-new"}
CONTACT_BURST = 40
"""Concurrent POST /contact requests of the health-latency case."""
CONTACT = {"wheel": "s1002", "rail": "uic60", "amplitude": ["3 mm"], "back_to_back": "1362 mm"}
HEALTH_TARGET_S = 0.3
"""Slowest /health answer wanted while the contact reports compute, s."""


def _port() -> int:
    with socket.socket() as sock:
        sock.bind(("127.0.0.1", 0))
        return sock.getsockname()[1]


@contextmanager
def _process(*args: str, log: Path) -> Iterator[subprocess.Popen]:
    with log.open("ab") as out:
        proc = subprocess.Popen([sys.executable, "-m", "app.cli", *args], cwd=ROOT,
                                stdout=out, stderr=out, env={**os.environ})
        try:
            yield proc
        finally:
            proc.send_signal(signal.SIGTERM)
            proc.wait(30)


def _wait(predicate, timeout: float, poll: float = 0.05) -> None:
    deadline = time.monotonic() + timeout
    while not predicate():
        if time.monotonic() > deadline:
            raise TimeoutError("benchmark setup timed out")
        time.sleep(poll)


def _up(url: str) -> bool:
    try:
        return httpx.get(f"{url}/health").status_code == 200
    except httpx.TransportError:
        return False


@contextmanager
def _server(database_url: str, directory: Path, workers: int = 0) -> Iterator[str]:
    port = _port()
    with _process("serve", "--port", str(port), "--workers", str(workers), "--no-warmup",
                  "--database-url", database_url, log=directory / "serve.log"):
        url = f"http://127.0.0.1:{port}"
        _wait(lambda: _up(url), 60)
        yield url


class _RawClient:
    """A keep-alive HTTP/1.1 connection speaking just enough HTTP to POST a JSON body.

    httpx costs about 2 ms of CPU per request, as much as the server; on a 2-core machine
    that would measure the load generator. This client costs tens of microseconds.
    """

    def __init__(self, host: str, port: int):
        self.host, self.port = host, port

    async def connect(self) -> None:
        self.reader, self.writer = await asyncio.open_connection(self.host, self.port)

    async def post(self, path: str, body: bytes) -> int:
        self.writer.write(
            f"POST {path} HTTP/1.1\r\nHost: {self.host}\r\nContent-Type: application/json\r\n"
            f"Content-Length: {len(body)}\r\n\r\n".encode() + body
        )
        head = await self.reader.readuntil(b"\r\n\r\n")
        length = next(int(line.split(b":")[1]) for line in head.split(b"\r\n")
                      if line.lower().startswith(b"content-length:"))
        await self.reader.readexactly(length)
        return int(head.split(b" ", 2)[1])

    async def close(self) -> None:
        self.writer.close()
        await self.writer.wait_closed()


async def _submit_loop(client: _RawClient, latencies: list[float], pause: float,
                       rng: random.Random) -> None:
    """Submit, then think for an exponentially distributed time of mean ``pause`` (independent
    clients, not a lock-step burst of 50)."""
    body = json.dumps(STABILITY).encode()
    for _ in range(SUBMITS_PER_CLIENT):
        if pause:
            await asyncio.sleep(rng.expovariate(1 / pause))
        start = time.perf_counter()
        status = await client.post("/analyses/stability", body)
        latencies.append(time.perf_counter() - start)
        assert status == 202, status


async def _measure(url: str, pauses: list[float]) -> list[tuple[list[float], float]]:
    """50 keep-alive clients (connected first); per pause: sorted latencies, elapsed s."""
    host, port = url.removeprefix("http://").split(":")
    clients = [_RawClient(host, int(port)) for _ in range(CLIENTS)]
    await asyncio.gather(*(c.connect() for c in clients))
    rng = random.Random(3)
    try:
        runs = []
        for pause in pauses:
            latencies: list[float] = []
            start = time.perf_counter()
            await asyncio.gather(*(_submit_loop(c, latencies, pause, rng) for c in clients))
            runs.append((sorted(latencies), time.perf_counter() - start))
        return runs
    finally:
        await asyncio.gather(*(c.close() for c in clients))


def submit_latency(directory: Path) -> list[dict]:
    """POST /analyses/stability → 202 on SQLite, 50 concurrent clients (paced and flat out)."""
    pauses = [CLIENT_PAUSE_S, 0.0]
    with _server(f"sqlite:///{directory / 'submit.db'}", directory) as url:
        asyncio.run(_measure(url, [CLIENT_PAUSE_S]))  # warm-up: pools, caches
        runs = asyncio.run(_measure(url, pauses))
    rows = []
    for pause, (samples, elapsed) in zip(pauses, runs):
        label = (f"mean think time {pause * 1000:.0f} ms (exponential)" if pause
                 else "no think time (saturation)")
        rows.append({
            "case": f"submit latency, {CLIENTS} clients, {label}",
            "median_s": statistics.median(samples),
            "p99_s": samples[int(0.99 * (len(samples) - 1))],
            "requests_per_s": len(samples) / elapsed,
            "target_s": 0.010, "target_p99_s": 0.050,
        })
    return rows


def health_under_contact_burst(directory: Path) -> dict:
    """/health polled every 20 ms while ``CONTACT_BURST`` concurrent POST /contact compute
    in `raildyn serve`'s bounded pool (the pair's tables cached by one report first):
    median and slowest answer, and how many reports were refused with 503."""
    with _server(f"sqlite:///{directory / 'pool.db'}", directory) as url:
        assert httpx.post(f"{url}/contact", json=CONTACT, timeout=60).status_code == 200
        codes: list[int] = []

        def post() -> None:
            with httpx.Client(base_url=url, timeout=60) as client:
                codes.append(client.post("/contact", json=CONTACT).status_code)

        threads = [threading.Thread(target=post) for _ in range(CONTACT_BURST)]
        for thread in threads:
            thread.start()
        latencies = []
        with httpx.Client(base_url=url, timeout=10) as client:
            while any(t.is_alive() for t in threads):
                start = time.perf_counter()
                assert client.get("/health").status_code == 200
                latencies.append(time.perf_counter() - start)
                time.sleep(0.02)
        for thread in threads:
            thread.join()
    return {"case": f"/health during {CONTACT_BURST} concurrent POST /contact (S1002/UIC60)",
            "median_s": statistics.median(latencies), "max_s": max(latencies),
            "target_max_s": HEALTH_TARGET_S, "polls": len(latencies),
            "refused_503": codes.count(503), "answered_200": codes.count(200)}


def _enqueue_noops(database_url: str, count: int) -> None:
    db = Database(database_url)
    with db.write_session() as session:
        for _ in range(count):
            jobs.enqueue(session, "noop", max_attempts=1, timeout=60.0)
    db.dispose()


def queue_overhead(directory: Path, count: int = 2000) -> dict:
    """Claim + result write per trivial job, one in-process worker loop, SQLite file."""
    url = f"sqlite:///{directory / 'overhead.db'}"
    upgrade(url)
    _enqueue_noops(url, count)
    worker = WorkerProcess(Settings(database_url=url, heartbeat_seconds=60), worker_tasks())
    start = time.perf_counter()
    done = worker.run(max_jobs=count)
    per_job = (time.perf_counter() - start) / done
    return {"case": "queue overhead per trivial job (claim + result write), SQLite",
            "mean_s": per_job, "target_s": 0.005, "jobs": done}


def drain_rate(database_url: str, label: str, directory: Path, count: int = 2000) -> dict:
    """Trivial jobs per second drained by `raildyn worker --concurrency 2`."""
    _enqueue_noops(database_url, count)
    db = Database(database_url)

    def drained() -> bool:
        with db.read_session() as session:
            return session.scalar(select(func.count()).select_from(Job).where(
                Job.state == jobs.QUEUED)) == 0 and session.scalar(
                select(func.count()).select_from(Job).where(Job.state == jobs.RUNNING)) == 0

    with _process("worker", "--concurrency", "2", "--database-url", database_url,
                  log=directory / f"drain-{label}.log"):
        _wait(drained, 300)
    with db.read_session() as session:
        first, last = session.execute(select(func.min(Job.started_at),
                                             func.max(Job.finished_at))).one()
    db.dispose()
    return {"case": f"trivial jobs drained by 2 workers, {label}",
            "jobs_per_s": count / (last - first),
            "jobs": count}


@contextmanager
def _postgres_schema() -> Iterator[str | None]:
    dsn = {"host": "127.0.0.1", "port": 5432, "dbname": "test", "user": "postgres"}
    schema = f"raildyn_bench_{uuid.uuid4().hex[:8]}"
    try:
        with psycopg.connect(**dsn, autocommit=True, connect_timeout=3) as conn:
            conn.execute(f'CREATE SCHEMA "{schema}"')
    except psycopg.Error:
        yield None
        return
    url = f"postgresql+psycopg://postgres@127.0.0.1:5432/test?options=-csearch_path%3D{schema}"
    try:
        upgrade(url)
        yield url
    finally:
        with psycopg.connect(**dsn, autocommit=True) as conn:
            conn.execute(f'DROP SCHEMA "{schema}" CASCADE')


def study_10k(directory: Path) -> dict:
    """100 k_px × 100 conicity grid through `raildyn serve --workers 2`, submit to done."""
    body = {"kind": "stability", "base": STABILITY, "combine": "grid", "axes": [
        {"field": "primary.longitudinal_stiffness", "start": "1e4 lbf/ft", "stop": "1e6 lbf/ft",
         "num": 100, "spacing": "log"},
        {"field": "wheel_rail.conicity", "start": 0.02, "stop": 0.4, "num": 100}]}
    with _server(f"sqlite:///{directory / 'study.db'}", directory, workers=2) as url:
        _wait(lambda: httpx.get(f"{url}/ready").status_code == 200
              and httpx.get(f"{url}/ready").json()["workers"] == 2, 60)
        start = time.perf_counter()
        response = httpx.post(f"{url}/studies", json=body, timeout=60)
        location = url + response.headers["location"]
        progress_only = {"limit": 0}  # issue 13: a poll reads no rows
        _wait(lambda: httpx.get(location, params=progress_only, timeout=60).json()["status"]
              in ("succeeded", "failed"), 600)
        elapsed = time.perf_counter() - start
        progress = httpx.get(location, params=progress_only, timeout=60).json()["progress"]
    return {"case": "10,000-point 6-DOF stability study, 2 workers, SQLite",
            "median_s": elapsed, "target_s": 60.0, **progress}


def run() -> list[dict]:
    with tempfile.TemporaryDirectory(prefix="raildyn-bench-") as tmp:
        directory = Path(tmp)
        rows = submit_latency(directory)
        rows.append(health_under_contact_burst(directory))
        rows.append(queue_overhead(directory))
        sqlite_url = f"sqlite:///{directory / 'drain.db'}"
        upgrade(sqlite_url)
        rows.append(drain_rate(sqlite_url, "SQLite", directory))
        with _postgres_schema() as pg_url:
            if pg_url is None:
                rows.append({"case": "trivial jobs drained by 2 workers, PostgreSQL",
                             "skipped": "no PostgreSQL at 127.0.0.1:5432/test"})
            else:
                rows.append(drain_rate(pg_url, "PostgreSQL", directory))
        rows.append(study_10k(directory))
    return rows


if __name__ == "__main__":
    for row in run():
        print(row)
