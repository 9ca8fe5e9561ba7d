"""Real processes for the service tests: ``raildyn serve`` and ``raildyn worker`` subprocesses."""

from __future__ import annotations

import os
import re
import signal
import socket
import subprocess
import sys
import time
from collections import Counter
from collections.abc import Callable
from pathlib import Path
from typing import TypeVar

import httpx

FAST_QUEUE_ENV = {
    "RAILDYN_LEASE_SECONDS": "2",
    "RAILDYN_HEARTBEAT_SECONDS": "0.5",
    "RAILDYN_POLL_SECONDS": "0.05",
    "RAILDYN_IDLE_POLL_SECONDS": "0.5",
}
"""Short leases so that lease expiry after a crash happens within the test's patience (and a
short fallback poll on PostgreSQL: idle workers find expired leases by polling)."""

T = TypeVar("T")
COMPLETED = re.compile(r"worker (\S+) completed job (\d+) attempt (\d+)")


def free_port() -> int:
    with socket.socket() as sock:
        sock.bind(("127.0.0.1", 0))
        return sock.getsockname()[1]


def wait_until(predicate: Callable[[], T], timeout: float, what: str,
               interval: float = 0.1) -> T:
    deadline = time.monotonic() + timeout
    while time.monotonic() < deadline:
        value = predicate()
        if value:
            return value
        time.sleep(interval)
    raise AssertionError(f"timed out after {timeout} s waiting for {what}")


class Process:
    """A ``python -m app.cli ...`` subprocess whose stderr goes to a log file."""

    def __init__(self, args: list[str], log: Path, env: dict[str, str] | None = None):
        self.log = log
        self.handle = log.open("ab")
        self.popen = subprocess.Popen(
            [sys.executable, "-m", "app.cli", *args], stdout=self.handle, stderr=self.handle,
            env={**os.environ, **FAST_QUEUE_ENV, **(env or {})},
            cwd=Path(__file__).resolve().parents[2],
        )

    def stop(self, timeout: float = 20.0) -> None:
        if self.popen.poll() is None:
            self.popen.send_signal(signal.SIGTERM)
            try:
                self.popen.wait(timeout)
            except subprocess.TimeoutExpired:
                self.popen.kill()
                self.popen.wait()
        self.handle.close()

    def text(self) -> str:
        return self.log.read_text(errors="replace")


class Server(Process):
    """``raildyn serve`` on a free port; ``client`` talks to it."""

    def __init__(self, database_url: str, log: Path, workers: int = 0,
                 env: dict[str, str] | None = None):
        self.port = free_port()
        self.url = f"http://127.0.0.1:{self.port}"
        super().__init__(["serve", "--port", str(self.port), "--workers", str(workers),
                          "--no-warmup", "--database-url", database_url], log, env)
        self.client = httpx.Client(base_url=self.url, timeout=30.0)
        wait_until(self._healthy, 60, f"the API at {self.url} (log {log})")

    def _healthy(self) -> bool:
        if self.popen.poll() is not None:
            raise AssertionError(f"raildyn serve exited:\n{self.text()}")
        try:
            return self.client.get("/health").status_code == 200
        except httpx.TransportError:
            return False

    def stop(self, timeout: float = 20.0) -> None:
        self.client.close()
        super().stop(timeout)


class Workers(Process):
    """``raildyn worker --concurrency N``."""

    def __init__(self, database_url: str, log: Path, concurrency: int = 1,
                 env: dict[str, str] | None = None):
        super().__init__(["worker", "--concurrency", str(concurrency),
                          "--database-url", database_url], log, env)


def completions(*processes: Process) -> Counter[int]:
    """How many times each job id was logged as completed, over the given processes' logs."""
    counts: Counter[int] = Counter()
    for process in processes:
        counts.update(int(m.group(2)) for m in COMPLETED.finditer(process.text()))
    return counts


def wait_terminal(client: httpx.Client, ids: list[str], timeout: float) -> dict[str, dict]:
    """Poll GET /analyses/{id} until every analysis is succeeded, failed or cancelled.

    Each round asks for the unfinished ones in submission order and stops at the first still
    unfinished: workers claim in (priority, id) order, so the others are most likely
    unfinished too, and 200 queued analyses cost one request a round instead of 200."""
    done: dict[str, dict] = {}

    def all_done() -> bool:
        for analysis_id in ids:
            if analysis_id not in done:
                body = client.get(f"/analyses/{analysis_id}").json()
                if body["status"] not in ("succeeded", "failed", "cancelled"):
                    return False
                done[analysis_id] = body
        return True

    wait_until(all_done, timeout, f"{len(ids)} analyses to finish", interval=0.25)
    return done
