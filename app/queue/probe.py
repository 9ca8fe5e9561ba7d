"""``noop``, the queue's own probe job: it holds its claim for ``payload["seconds"]`` and
returns (in a local worker, or on a Dask worker through the executor bridge). It is never
created by the HTTP API; the queue tests and the queue-overhead benchmark enqueue it directly
to measure and exercise the queue without the solver."""

from __future__ import annotations

import time
from typing import Any

from app.db.engine import Database
from app.queue.jobs import Claim
from app.queue.worker import Split, Task


def load_noop(claim: Claim, db: Database) -> float:
    """The probe's only input: how long to hold the claim, s."""
    return float(claim.payload.get("seconds", 0.0))


def compute_noop(seconds: float) -> None:
    """Sleep ``seconds`` (the probe's whole computation)."""
    if seconds > 0:
        time.sleep(seconds)


def finish_noop(claim: Claim, _: None) -> dict[str, Any]:
    return {"job": claim.job_id, "attempt": claim.attempt, "worker": claim.worker}


TASKS = {"noop": Task.of(Split(load_noop, compute_noop, finish_noop))}
