"""The Dask executor bridge: one process feeds a Dask cluster from the job queue.

The queue stays the source of truth and the only thing that writes results. The bridge
claims as many jobs as the cluster has worker threads (:func:`jobs.claim_batch`, one
transaction), reads each job's inputs from the database (``Split.load``), submits the pure
computation (``Split.compute``, the function a local worker runs, with no database access)
to Dask with the job's priority, and records each returned output through the same fenced
completion as a local worker (``Split.finish`` then :func:`jobs.complete`), so a point is
written once. One UPDATE per heartbeat renews all of the bridge's leases
(:func:`jobs.heartbeat_batch`). Only the bridge reaches the database; Dask workers need only
the scheduler (SQLite works too: the bridge is one process on the database's machine).

Failure modes:

- a Dask worker dies: the scheduler re-runs its task on another worker (up to Dask's
  ``distributed.scheduler.allowed-failures``; past it the job fails its attempt and is
  queued again while it has attempts left); the bridge's leases are still renewed meanwhile;
- the bridge dies: nobody renews its leases, they expire and any worker or bridge reclaims
  the jobs (a death each, as for a local worker); the old tasks' results are never recorded;
- a computation raises: a deterministic error fails the job at once, as in a local worker
  (it comes back from the Dask worker as a value, so that Dask does not retry it); an
  ``OSError`` or ``MemoryError`` is retried by Dask ``max_attempts - 1`` times;
- cancellation, a timeout or a lost lease: the job's outcome is recorded (fenced) at once;
  a Dask task cannot be interrupted, so the chunk runs on and its result is discarded when
  it returns, with a log line;
- every Dask worker gone (the allocations ended) for a lease: the jobs in flight are released
  to the queue;
- a Dask worker reaches its lifetime (``worker_lifetime``, like ``dask worker --lifetime``
  but never mid-chunk): it gets no new chunk, and once its running chunk has returned and
  its result is recorded and released, the bridge retires it (``retire_workers``, which
  closes it); a batch system or an adaptive cluster may start another;
- SIGTERM: every running job is released to the queue and the bridge exits;
- the database goes away: claims and records wait with backoff, heartbeats retry on the next
  beat, as in a local worker.
"""

from __future__ import annotations

import logging
import signal
import threading
import time
from collections.abc import Callable, Mapping
from dataclasses import dataclass
from functools import partial
from typing import Any

from distributed import Client, Future, wait
from distributed.scheduler import KilledWorker
from sqlalchemy.exc import SQLAlchemyError

from app.db.engine import Database
from app.queue import jobs
from app.queue.failures import classify
from app.queue.wakeup import Wakeup
from app.queue.worker import (
    CANCELLED,
    LEASE_LOST,
    OUTAGE_GRACE_BEATS,
    TIMED_OUT,
    DatabaseState,
    Lifetime,
    PermanentJobError,
    Task,
    deregister_worker,
    import_task_modules,
    process_started_at,
    register_worker,
    renew_liveness,
    with_database,
    worker_id,
)
from app.settings import Settings

log = logging.getLogger("raildyn.dask")


@dataclass(frozen=True)
class Failed:
    """A computation's deterministic failure, returned by :func:`remote` as a value."""

    error: dict[str, Any]


def remote(compute: Callable[[Any], Any], inputs: Any) -> Any:
    """What a Dask worker runs: ``compute(inputs)``. A deterministic failure is returned as
    :class:`Failed` (retrying would fail the same way); ``OSError`` and ``MemoryError``
    raise, and Dask retries them."""
    try:
        return compute(inputs)
    except PermanentJobError as permanent:
        return Failed(permanent.as_error())
    except Exception as exc:
        if classify(exc) != "deterministic":
            raise
        return Failed({"type": "solver_error", "message": f"{type(exc).__name__}: {exc}"})


@dataclass
class Running:
    """A claimed job whose computation was handed to Dask."""

    claim: jobs.Claim
    task: Task
    future: Future[Any]
    submitted: float
    """When it was submitted (monotonic)."""
    discard: str | None = None
    """Why its result will be discarded (its outcome is already recorded), if it will."""


class DaskBridge:
    """The claim-submit-record loop between the queue database and a Dask client."""

    def __init__(self, settings: Settings, tasks: Mapping[str, Task], client: Client,
                 lifetime: Lifetime | None = None, worker_lifetime: float | None = None):
        """``tasks``: job kind -> task; the bridge claims the kinds that have a ``split``;
        ``lifetime``: when the bridge stops by itself; ``worker_lifetime``: retire each Dask
        worker this long after its process started, between two chunks, s."""
        self.settings, self.client = settings, client
        self.tasks = {kind: task for kind, task in tasks.items() if task.split is not None}
        self.lifetime = lifetime or Lifetime()
        self.worker_lifetime = worker_lifetime
        self._worker_started: dict[str, float] = {}
        """Dask worker address -> when its process started (epoch), for ``worker_lifetime``."""
        self._aged: set[str] = set()
        """The Dask workers past their lifetime not retired yet (a chunk of ours running
        there, or a result not yet released): no new chunk goes to their threads."""
        self.db = Database(settings.database_url)
        self.id = worker_id()
        self.running: dict[int, Running] = {}
        self._no_workers_since: float | None = None
        """Since when (monotonic) jobs are in flight on a cluster without workers."""
        self._stop = threading.Event()
        self.database = DatabaseState(self.id)
        self.wakeup = Wakeup(self.db, self._stop, settings.poll_seconds,
                             settings.idle_poll_seconds)

    def capacity(self) -> int:
        """Jobs to keep in flight: the threads of the cluster's workers (it may grow or
        shrink) that have not reached their lifetime."""
        return sum(n for address, n in self.client.nthreads().items()
                   if address not in self._aged)

    def run(self) -> int:
        """Loop until SIGTERM (or the lifetime ends); returns the number of jobs recorded."""
        import_task_modules(self.tasks)
        signal.signal(signal.SIGTERM, lambda *_: self._stop.set())
        with_database(lambda: register_worker(self.db, self.id), self.database, self._stop)
        log.info("bridge %s: %d Dask worker threads; running kinds %s", self.id,
                 self.capacity(), ", ".join(sorted(self.tasks)))
        recorded, idle_since = 0, time.monotonic()
        next_beat = time.monotonic() + self.settings.heartbeat_seconds
        try:
            while not self._stop.is_set():
                claiming = self.lifetime.claiming(time.time())
                if not claiming and not self.running:
                    log.info("bridge %s: claiming time is over; stopping", self.id)
                    break
                on_aged = self._retire_aged_workers()
                claimed = self._fill(on_aged) if claiming else 0
                recorded += self._collect(self._wait_some())
                if time.monotonic() >= next_beat:
                    self._beat()
                    next_beat = time.monotonic() + self.settings.heartbeat_seconds
                self._expire_timeouts()
                self._release_if_no_workers()
                if claimed or self.running:
                    idle_since = time.monotonic()
                elif self.lifetime.idle_over(idle := time.monotonic() - idle_since):
                    log.info("bridge %s: nothing to claim for %.1f s; stopping", self.id, idle)
                    break
        finally:
            self._stop.set()
            self._release_all()
            self.wakeup.close()
            deregister_worker(self.db, self.id)
            self.db.dispose()
        return recorded

    def _retire_aged_workers(self) -> int:
        """Retire the Dask workers past ``worker_lifetime`` that run no chunk of ours and
        hold no result; the others past it are ``_aged`` (their threads take no new chunk)
        until then. Returns the number of chunks in flight on aged workers."""
        if self.worker_lifetime is None:
            return 0
        threads = self.client.nthreads()
        unknown = [address for address in threads if address not in self._worker_started]
        if unknown:  # a worker that left meanwhile answers nothing and is asked again
            self._worker_started.update(self.client.run(process_started_at, workers=unknown,
                                                        on_error="ignore"))
        now = time.time()
        aged = [address for address in threads
                if now - self._worker_started.get(address, now) >= self.worker_lifetime]
        ours = {entry.future.key for entry in self.running.values()}
        processing = self.client.processing(workers=aged) if aged else {}
        held = self.client.has_what(workers=aged) if aged else {}
        before, self._aged, on_aged = self._aged, set(), 0
        for address in aged:
            chunks = len(ours.intersection(processing.get(address, ())))
            if chunks and address not in before:
                log.info("bridge %s: Dask worker %s reached its lifetime (%g s) running a "
                         "chunk; it gets no new one and is retired once it has returned",
                         self.id, address, self.worker_lifetime)
            if chunks or held.get(address):  # a chunk running, or a result not released
                self._aged.add(address)
                on_aged += chunks
                continue
            log.info("bridge %s: Dask worker %s reached its lifetime (%g s) with no chunk "
                     "running; retiring it", self.id, address, self.worker_lifetime)
            if address in self.client.retire_workers(workers=[address], close_workers=True):
                del self._worker_started[address]
            else:  # its results could not move yet (no other worker): tried again next loop
                self._aged.add(address)
        return on_aged

    def _fill(self, on_aged: int = 0) -> int:
        """Claim jobs for the free Dask threads in one transaction and submit them
        (``on_aged``: chunks in flight on workers past their lifetime, whose threads take
        no new chunk)."""
        free = self.capacity() - (len(self.running) - on_aged)
        if free <= 0:
            return 0
        grace = OUTAGE_GRACE_BEATS * self.settings.heartbeat_seconds
        claims = with_database(lambda: jobs.claim_batch(
            self.db, self.id, free, lease_seconds=self.settings.lease_seconds,
            max_deaths=self.settings.max_deaths, reclaim=self.database.settled(grace),
            kinds=self.tasks), self.database, self._stop) or []
        for claim in claims:
            self._submit(claim)
        return len(claims)

    def _submit(self, claim: jobs.Claim) -> None:
        task = self.tasks[claim.kind]
        assert task.split is not None  # the bridge holds split tasks only
        split = task.split
        try:
            inputs = with_database(lambda: split.load(claim, self.db), self.database,
                                   self._stop)
        except PermanentJobError as permanent:
            error = permanent.as_error()
            self._record(claim, "failed", lambda: jobs.fail(
                self.db, claim, error, retry=False, record=task.failure_record(claim, error)))
            return
        if self._stop.is_set():  # stopping during an outage: the lease expires
            return
        # not onto a worker past its lifetime, unless no other is left
        young = ({"workers": [a for a in self.client.nthreads() if a not in self._aged],
                  "allow_other_workers": True} if self._aged else {})
        future = self.client.submit(
            remote, split.compute, inputs, key=f"{claim.kind}-{claim.job_id}-{claim.attempt}",
            priority=-claim.priority,  # the queue runs lower numbers first, Dask higher ones
            pure=False, retries=max(self.settings.max_attempts - 1, 0), **young)
        self.running[claim.job_id] = Running(claim, task, future, time.monotonic())
        log.info("worker %s claimed job %d attempt %d", self.id, claim.job_id, claim.attempt)

    def _wait_some(self) -> list[Running]:
        """The jobs whose Dask task ended within one poll (an idle bridge waits for a
        wake-up instead, at most a heartbeat: its liveness row is renewed on the beat)."""
        if not self.running:
            self.wakeup.wait(min(self.wakeup.poll_seconds, self.settings.heartbeat_seconds))
            return []
        futures = [r.future for r in self.running.values()]
        try:
            wait(futures, timeout=self.settings.poll_seconds, return_when="FIRST_COMPLETED")
        except TimeoutError:
            return []
        return [r for r in self.running.values() if r.future.done()]

    def _collect(self, ended: list[Running]) -> int:
        """Record the outcome of each ended task; the number recorded as completed."""
        completed = 0
        for entry in ended:
            del self.running[entry.claim.job_id]
            claim = entry.claim
            if entry.discard is not None:
                log.info("worker %s discarded the result of job %d attempt %d (%s)",
                         self.id, claim.job_id, claim.attempt, entry.discard)
            else:
                completed += self._record_outcome(entry) == "completed"
            entry.future.release()  # the Dask worker may drop the result now
        return completed

    def _record_outcome(self, entry: Running) -> str:
        claim, task, future = entry.claim, entry.task, entry.future
        assert task.split is not None
        if future.status == "finished":
            output = future.result()
            if isinstance(output, Failed):
                error = output.error
                return self._record(claim, "failed", lambda: jobs.fail(
                    self.db, claim, error, retry=False,
                    record=task.failure_record(claim, error)))
            done = task.split.finish(claim, output)
            done = done if isinstance(done, jobs.Completion) else jobs.Completion(done)
            return self._record(claim, "completed", lambda: jobs.complete(
                self.db, claim, done.result, record=done.record))
        if future.status == "error":
            exc = future.exception()
            kind = "worker_died" if isinstance(exc, KilledWorker) else "internal"
            error = {"type": kind, "message": f"on Dask: {type(exc).__name__}: {exc}"}
            return self._record(claim, "errored", lambda: jobs.fail(
                self.db, claim, error, retry=True, record=task.failure_record(claim, error)))
        return self._record(claim, "released", lambda: jobs.release(self.db, claim))

    def _record(self, claim: jobs.Claim, done: str, transition: Callable[[], bool]) -> str:
        """Apply a fenced transition (waiting out database outages) and log it."""
        recorded = with_database(transition, self.database, self._stop)
        outcome = "abandoned" if recorded is None else done if recorded else LEASE_LOST
        log.info("worker %s %s job %d attempt %d", self.id, outcome, claim.job_id,
                 claim.attempt)
        return outcome

    def _beat(self) -> None:
        """Renew the liveness row and every lease in flight (one UPDATE); honour
        cancellations and lost leases."""
        live = [r for r in self.running.values() if r.discard is None]
        try:
            renew_liveness(self.db, self.id)
            leases = jobs.heartbeat_batch(self.db, self.id, [r.claim for r in live],
                                          lease_seconds=self.settings.lease_seconds)
        except SQLAlchemyError as exc:  # the database is away: retry on the next beat
            self.database.failed(exc)
            return
        self.database.answered()
        for entry in live:
            lease = leases[entry.claim.job_id]
            if lease.cancel_requested:
                self._discard(entry, CANCELLED, partial(jobs.cancelled, self.db, entry.claim))
            elif not lease.held:
                entry.discard = LEASE_LOST

    def _release_if_no_workers(self) -> None:
        """Give the jobs in flight back to the queue once the cluster has had no worker for
        a lease (every allocation ended): others may run them meanwhile."""
        if sum(self.client.nthreads().values()) > 0 or not self.running:
            self._no_workers_since = None
            return
        if self._no_workers_since is None:
            self._no_workers_since = time.monotonic()
        elif time.monotonic() - self._no_workers_since > self.settings.lease_seconds:
            log.warning("bridge %s: the Dask cluster has had no worker for %.0f s; releasing "
                        "%d jobs", self.id, self.settings.lease_seconds, len(self.running))
            self._release_all()
            self._no_workers_since = None

    def _expire_timeouts(self) -> None:
        now = time.monotonic()
        for entry in list(self.running.values()):
            claim = entry.claim
            if entry.discard is None and now - entry.submitted > claim.timeout:
                error = {"type": "timeout",
                         "message": f"the job ran longer than its limit of {claim.timeout:g} s "
                                    "(setting RAILDYN_JOB_TIMEOUT)"}
                self._discard(entry, TIMED_OUT, partial(
                    jobs.fail, self.db, claim, error, retry=False,
                    record=entry.task.failure_record(claim, error)))

    def _discard(self, entry: Running, reason: str, transition: Callable[[], bool]) -> None:
        """Record the job's end now; its running Dask task's result will be discarded."""
        entry.discard = reason
        self._record(entry.claim, reason, transition)
        log.info("worker %s: job %d %s while running on Dask; its result will be discarded "
                 "when it returns", self.id, entry.claim.job_id, reason)

    def _release_all(self) -> None:
        """Give every job in flight back to the queue (the bridge is stopping)."""
        for entry in self.running.values():
            if entry.discard is None:
                try:
                    jobs.release(self.db, entry.claim)
                except SQLAlchemyError:  # its lease expires and it is reclaimed
                    log.warning("bridge %s: could not release job %d", self.id,
                                entry.claim.job_id)
            entry.future.cancel()
        self.running.clear()


def run_bridge(settings: Settings, tasks: Mapping[str, Task], client: Client,
               lifetime: Lifetime | None = None, worker_lifetime: float | None = None) -> int:
    """Run a bridge on ``client``'s cluster until it stops; the number of jobs completed."""
    return DaskBridge(settings, tasks, client, lifetime, worker_lifetime).run()
