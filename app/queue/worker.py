"""A worker process: claim a job, run it under a heartbeat-renewed lease, record the outcome.

One process runs one job at a time in its main thread; a heartbeat thread renews the lease and
the worker's liveness row every ``heartbeat_seconds`` (an idle worker renews its liveness row
every two thirds of a lease only, so that a thousand idle workers cost the database little; between
claim attempts it waits as :mod:`app.queue.wakeup` describes). When the heartbeat learns
that the job was cancelled or that the lease was lost, or when the per-job timeout expires
(SIGALRM), the job is interrupted by an exception raised in the main thread between Python
bytecodes. SIGTERM releases the current job back to the queue and stops the process, and so does the
death of the supervising process; SIGINT is left to the supervisor (a Ctrl-C reaches the
whole process group).

The database may go away (a restart, a failover, the network): every database call of the
loop is retried with exponential backoff (:meth:`WorkerProcess._with_database`), recording an
outcome under the same claim, so the fencing still tells this attempt from any later one. The
worker logs one line when the database becomes unreachable and one when it is back.

A worker in a batch allocation ends by itself (:class:`Lifetime`): after ``exit_when_idle``
seconds with nothing to claim (the queue is drained), or at ``claim_until`` (an epoch time:
the allocation's walltime minus the longest job), after which it finishes its running job,
claims nothing new and exits.
"""

from __future__ import annotations

import importlib
import logging
import os
import secrets
import signal
import socket
import threading
import time
from collections.abc import Callable, Mapping
from dataclasses import dataclass
from pathlib import Path
from typing import Any, TypeVar

from sqlalchemy import update
from sqlalchemy.exc import SQLAlchemyError

from app.db.engine import UNAVAILABLE, Database
from app.db.tables import Worker
from app.queue import jobs
from app.queue.failures import classify
from app.queue.wakeup import Wakeup
from app.settings import Settings

log = logging.getLogger("raildyn.worker")

T = TypeVar("T")
BACKOFF_FIRST_SECONDS = 0.25
"""First pause before retrying a database call that failed; doubled up to the cap."""
BACKOFF_CAP_SECONDS = 15.0
"""Longest pause between attempts to reach the database, s."""
IDLE_LIVENESS_FRACTION = 2 / 3
"""An idle worker renews its liveness row every this fraction of ``lease_seconds`` (/ready
counts a worker alive for one lease after its last renewal; the heartbeat thread looks every
``heartbeat_seconds``, so the renewal comes at most one beat later)."""
OUTAGE_GRACE_BEATS = 2
"""Heartbeats after an outage during which expired leases are not reclaimed (their holders
renew them first)."""

Runner = Callable[[jobs.Claim, Database], Any]
"""Runs one job and returns its JSON-ready result, or a :class:`jobs.Completion`."""


@dataclass(frozen=True)
class Split:
    """A job kind's run in three steps, so that its computation can run where the database
    cannot be reached (an executor bridge, :mod:`app.queue.dask_bridge`): ``load(claim, db)``
    reads the inputs, ``compute(inputs)`` is the pure computation (picklable, module-level,
    no database access) and ``finish(claim, output)`` turns its output into the job's result
    or :class:`jobs.Completion`. A local worker runs the three in a row."""

    load: Callable[[jobs.Claim, Database], Any]
    compute: Callable[[Any], Any]
    finish: Callable[[jobs.Claim, Any], Any]

    def run(self, claim: jobs.Claim, db: Database) -> Any:
        return self.finish(claim, self.compute(self.load(claim, db)))


@dataclass(frozen=True)
class Task:
    """How workers run one job kind: ``run``, and ``on_failed(claim, error)`` returning the
    rows to write when the job fails for good (in the same transaction), if any; ``split``
    when the run can be split for a remote executor (``run`` is then ``split.run``);
    ``imports``, the modules ``run`` imports when first called, which a worker imports before
    its first claim (:func:`import_task_modules`) so that no lease runs out during them."""

    run: Runner
    on_failed: Callable[[jobs.Claim, dict[str, Any]], jobs.Record | None] | None = None
    split: Split | None = None
    imports: tuple[str, ...] = ()

    @classmethod
    def of(cls, split: Split, on_failed: Callable[[jobs.Claim, dict[str, Any]],
                                                  jobs.Record | None] | None = None,
           imports: tuple[str, ...] = ()) -> Task:
        """The task that runs ``split`` locally, and remotely through an executor bridge."""
        return cls(split.run, on_failed, split, imports)

    def failure_record(self, claim: jobs.Claim, error: dict[str, Any]) -> jobs.Record | None:
        return None if self.on_failed is None else self.on_failed(claim, error)


def import_task_modules(tasks: Mapping[str, Task]) -> None:
    """Import every module the tasks name (the solver: ≈ 4 s of CPU), in the process that runs
    them and before it claims: a process that only hands the tasks on (the supervisor)
    never pays for them, and a job's lease never covers them."""
    for name in sorted({name for task in tasks.values() for name in task.imports}):
        importlib.import_module(name)


class PermanentJobError(Exception):
    """A failure that retrying cannot fix (an invalid spec, an analysis not implemented)."""

    def __init__(self, type_: str, message: str, errors: list[tuple[str, str]] | None = None):
        super().__init__(message)
        self.type, self.message, self.errors = type_, message, errors or []

    def as_error(self) -> dict[str, Any]:
        error: dict[str, Any] = {"type": self.type, "message": self.message}
        if self.errors:
            error["errors"] = [{"field": f, "message": m} for f, m in self.errors]
        return error


class Interrupted(BaseException):
    """Raised in the main thread to stop the running job (not an ``Exception``: never caught
    by a runner's error handling)."""

    def __init__(self, reason: str):
        super().__init__(reason)
        self.reason = reason


CANCELLED, LEASE_LOST, TIMED_OUT, STOPPING = "cancelled", "lease lost", "timed out", "stopping"
ABANDONED = "abandoned (stopping while the database was unreachable)"


class DatabaseState:
    """Whether the database answered the last call; logs one line per change (both threads)."""

    def __init__(self, worker: str):
        self.worker = worker
        self.down_since: float | None = None
        self.up_since: float | None = None
        """When the database answered again after the last outage (monotonic); None if this
        worker has seen none."""
        self._lock = threading.Lock()

    def failed(self, exc: Exception) -> None:
        with self._lock:
            if self.down_since is None:
                self.down_since = time.monotonic()
                reason = str(exc).strip().splitlines()[0] if str(exc).strip() else ""
                log.warning("worker %s: database unreachable (%s: %s); waiting", self.worker,
                            type(exc).__name__, reason[:200])

    def answered(self) -> None:
        with self._lock:
            if self.down_since is not None:
                self.up_since = time.monotonic()
                log.warning("worker %s: database reachable again after %.1f s", self.worker,
                            self.up_since - self.down_since)
                self.down_since = None

    def settled(self, seconds: float) -> bool:
        """True when the database has answered for at least ``seconds`` since the last outage
        (or there was none)."""
        with self._lock:
            return self.down_since is None and (
                self.up_since is None or time.monotonic() - self.up_since >= seconds)


@dataclass(frozen=True)
class Lifetime:
    """When a worker stops by itself (None: never, it runs until SIGTERM)."""

    exit_when_idle: float | None = None
    """Exit after this many seconds in a row with nothing to claim, s."""
    claim_until: float | None = None
    """Claim nothing after this epoch time; finish the running job and exit."""

    def claiming(self, now: float) -> bool:
        return self.claim_until is None or now < self.claim_until

    def idle_over(self, idle_seconds: float) -> bool:
        return self.exit_when_idle is not None and idle_seconds >= self.exit_when_idle

    def longest_wait(self, idle_seconds: float, now: float) -> float:
        """How long an idle worker may wait before it must look at the clock again, s."""
        waits = [float("inf")]
        if self.exit_when_idle is not None:
            waits.append(self.exit_when_idle - idle_seconds)
        if self.claim_until is not None:
            waits.append(self.claim_until - now)
        return max(min(waits), 0.0)


def process_started_at() -> float:
    """Wall-clock time (s since the epoch) at which this process started, so that
    --stop-claiming-after (and a Dask worker's lifetime) counts from the process's start
    and not from the end of its imports (seconds on a loaded node): on Linux,
    /proc/self/stat's start time (field 22, clock ticks after boot) against the clock since
    boot (CLOCK_BOOTTIME), to a clock tick. Elsewhere: now."""
    try:
        fields = Path("/proc/self/stat").read_text().rsplit(")", 1)[1].split()
        since_start = (time.clock_gettime(time.CLOCK_BOOTTIME)
                       - int(fields[19]) / os.sysconf("SC_CLK_TCK"))
    except (OSError, ValueError, IndexError, AttributeError):
        return time.time()
    return time.time() - since_start


def _unknown_kind(claim: jobs.Claim, db: Database) -> Any:
    raise PermanentJobError("unknown_kind", f"no runner for job kind {claim.kind!r}")


UNKNOWN_KIND = Task(_unknown_kind)


def worker_id() -> str:
    """``host:pid:random``: unique per process, and names the process to operators."""
    return f"{socket.gethostname()}:{os.getpid()}:{secrets.token_hex(3)}"


def with_database(call: Callable[[], T], database: DatabaseState,
                  stop: threading.Event) -> T | None:
    """``call()``, retried with exponential backoff while the database is unreachable;
    None if ``stop`` is set before the database answers. A statement the database refuses
    is not retried. (A transition whose commit reached the database but whose answer was
    lost is retried too; the fenced UPDATE then matches no row, so the outcome is still
    written once.)"""
    delay = BACKOFF_FIRST_SECONDS
    while True:
        try:
            result = call()
        except UNAVAILABLE as exc:
            database.failed(exc)
            if stop.wait(delay):
                return None
            delay = min(2 * delay, BACKOFF_CAP_SECONDS)
        else:
            database.answered()
            return result


def register_worker(db: Database, worker: str) -> None:
    """The worker's liveness row (/ready counts the live ones)."""
    now = time.time()
    with db.write_session() as session:
        session.merge(Worker(id=worker, hostname=socket.gethostname(), pid=os.getpid(),
                             started_at=now, heartbeat_at=now))


def renew_liveness(db: Database, worker: str) -> None:
    with db.write_session() as session:
        session.execute(update(Worker).where(Worker.id == worker)
                        .values(heartbeat_at=time.time()))


def deregister_worker(db: Database, worker: str) -> None:
    """Record the worker's stop; if the database is away, the row ages out of /ready."""
    try:
        with db.write_session() as session:
            session.execute(
                update(Worker).where(Worker.id == worker).values(stopped_at=time.time())
            )
    except SQLAlchemyError as exc:
        log.warning("worker %s: could not record its stop: %s", worker, type(exc).__name__)


class WorkerProcess:
    """The claim-run-record loop of one OS process."""

    def __init__(self, settings: Settings, tasks: Mapping[str, Task],
                 parent_pid: int | None = None, lifetime: Lifetime | None = None):
        """``tasks``: job kind -> task (built by the command that starts the workers);
        ``parent_pid``: the supervisor; the worker stops if it is re-parented (orphaned);
        ``lifetime``: when it stops by itself."""
        self.settings, self.tasks, self.parent_pid = settings, tasks, parent_pid
        self.lifetime = lifetime or Lifetime()
        self.db = Database(settings.database_url)
        self.id = worker_id()
        self._claim: jobs.Claim | None = None
        self._interrupt: str | None = None
        self._in_runner = False
        self._stop = threading.Event()
        self._main = threading.main_thread()
        self.database = DatabaseState(self.id)
        self.wakeup = Wakeup(self.db, self._stop, settings.poll_seconds,
                             settings.idle_poll_seconds)
        self._liveness_at = -float("inf")
        """When the liveness row was last renewed (monotonic)."""

    def run(self, max_jobs: int | None = None) -> int:
        """Loop until SIGTERM (or ``max_jobs`` jobs); returns the number of jobs run."""
        import_task_modules(self.tasks)
        signal.signal(signal.SIGUSR1, self._on_interrupt)
        signal.signal(signal.SIGALRM, lambda *_: self._raise(TIMED_OUT))
        signal.signal(signal.SIGTERM, lambda *_: self._raise(STOPPING))
        self._with_database(self._register)
        beat = threading.Thread(target=self._heartbeat_loop, daemon=True, name="heartbeat")
        beat.start()
        done = 0
        idle_since = time.monotonic()
        try:
            while not self._stop.is_set() and (max_jobs is None or done < max_jobs):
                if not self.lifetime.claiming(time.time()):
                    log.info("worker %s: claiming time is over; stopping", self.id)
                    break
                if self._run_next():
                    done += 1
                    idle_since = time.monotonic()
                    continue
                idle = time.monotonic() - idle_since
                if self.lifetime.idle_over(idle):
                    log.info("worker %s: nothing to claim for %.1f s; stopping", self.id, idle)
                    break
                self.wakeup.wait(min(self.wakeup.poll_seconds,
                                     self.lifetime.longest_wait(idle, time.time())))
        finally:
            self._stop.set()
            beat.join()
            self.wakeup.close()
            self._deregister()
            self.db.dispose()
        return done

    def _with_database(self, call: Callable[[], T]) -> T | None:
        return with_database(call, self.database, self._stop)

    def _run_next(self) -> bool:
        """Claim and run one job. For ``OUTAGE_GRACE_BEATS`` heartbeats after an outage the
        worker claims queued jobs only: the leases that expired while nobody could renew
        them belong to live workers, which renew them on their next beat (an outage longer
        than the lease would otherwise count a death for every running job)."""
        grace = OUTAGE_GRACE_BEATS * self.settings.heartbeat_seconds
        claim = self._with_database(lambda: jobs.claim(
            self.db, self.id, lease_seconds=self.settings.lease_seconds,
            max_deaths=self.settings.max_deaths, reclaim=self.database.settled(grace)))
        if claim is None:
            return False
        self._claim = claim
        log.info("worker %s claimed job %d attempt %d", self.id, claim.job_id, claim.attempt)
        try:
            outcome = self._execute(claim)
        finally:
            self._claim = None
        log.info("worker %s %s job %d attempt %d", self.id, outcome, claim.job_id, claim.attempt)
        return True

    def _execute(self, claim: jobs.Claim) -> str:
        """Run the claim's job and record the outcome; returns a word for the log."""
        task = self.tasks.get(claim.kind, UNKNOWN_KIND)
        try:
            result = self._interruptible(task.run, claim)
        except Interrupted as stop:
            reason = stop.reason
            self._record(lambda: self._interrupted(claim, reason, task))
            return reason
        except PermanentJobError as permanent:
            error = permanent.as_error()
            return self._record(lambda: jobs.fail(
                self.db, claim, error, retry=False, record=task.failure_record(claim, error)),
                "failed")
        except Exception as exc:  # classified: retried only if transient
            return self._unexpected(claim, exc, task)
        done = result if isinstance(result, jobs.Completion) else jobs.Completion(result)
        return self._record(lambda: jobs.complete(self.db, claim, done.result,
                                                  record=done.record), "completed")

    def _record(self, transition: Callable[[], bool | None], done: str = "recorded") -> str:
        """Apply a fenced transition, waiting out database outages; a word for the log."""
        recorded = self._with_database(transition)
        if recorded is None:
            return ABANDONED
        return done if recorded else LEASE_LOST

    def _unexpected(self, claim: jobs.Claim, exc: Exception, task: Task) -> str:
        """A runner raised something untyped: give the job back if the database failed,
        retry it after a machine fault, fail it at once otherwise (the solver is
        deterministic: the same input fails the same way)."""
        failure = classify(exc)
        if failure == "database":
            self.database.failed(exc)
            return self._record(lambda: jobs.release(self.db, claim), "released")
        log.exception("job %d raised (%s)", claim.job_id, failure)
        error = {"type": "internal" if failure == "infrastructure" else "solver_error",
                 "message": f"{type(exc).__name__}: {exc}"}
        retry = failure == "infrastructure"
        return self._record(lambda: jobs.fail(self.db, claim, error, retry=retry,
                                              record=task.failure_record(claim, error)),
                            "errored")

    def _interruptible(self, runner: Runner, claim: jobs.Claim) -> Any:
        """Call the runner with the timeout armed and interruptions enabled."""
        self._in_runner = True
        signal.setitimer(signal.ITIMER_REAL, claim.timeout)
        try:
            return runner(claim, self.db)
        finally:
            self._in_runner = False
            signal.setitimer(signal.ITIMER_REAL, 0)

    def _interrupted(self, claim: jobs.Claim, reason: str, task: Task) -> bool:
        if reason == CANCELLED:
            return jobs.cancelled(self.db, claim)
        if reason == TIMED_OUT:
            error = {"type": "timeout",
                     "message": f"the job ran longer than its limit of {claim.timeout:g} s "
                                "(setting RAILDYN_JOB_TIMEOUT)"}
            return jobs.fail(self.db, claim, error, retry=False,
                             record=task.failure_record(claim, error))
        if reason == STOPPING:
            return jobs.release(self.db, claim)
        return False

    def _raise(self, reason: str) -> None:
        """Signal handler body: stop the loop on STOPPING; interrupt a running job."""
        if reason == STOPPING:
            self._stop.set()
        if self._in_runner:
            raise Interrupted(reason)

    def _on_interrupt(self, *_: Any) -> None:
        reason, self._interrupt = self._interrupt, None
        if reason is not None:
            self._raise(reason)

    def _heartbeat_loop(self) -> None:
        while not self._stop.wait(self.settings.heartbeat_seconds):
            if self.parent_pid is not None and os.getppid() != self.parent_pid:
                log.warning("worker %s: supervisor %d is gone; stopping", self.id,
                            self.parent_pid)
                self._signal_main(STOPPING)
                return
            try:
                self._beat()
            except SQLAlchemyError as exc:  # the database is away: retry on the next beat
                self.database.failed(exc)
            else:
                self.database.answered()

    def _signal_main(self, reason: str) -> None:
        self._interrupt = reason
        ident = self._main.ident
        assert ident is not None  # the main thread has started: this runs while it runs
        signal.pthread_kill(ident, signal.SIGUSR1)

    def _beat(self) -> None:
        """Renew the liveness row (every beat while a job runs, every 2/3 lease when idle)
        and the running job's lease (on the database's clock, see :mod:`app.queue.jobs`)."""
        claim = self._claim
        idle_period = IDLE_LIVENESS_FRACTION * self.settings.lease_seconds
        if claim is None and time.monotonic() - self._liveness_at < idle_period:
            return
        renew_liveness(self.db, self.id)
        self._liveness_at = time.monotonic()
        if claim is None:
            return
        lease = jobs.heartbeat(self.db, claim, lease_seconds=self.settings.lease_seconds)
        reason = CANCELLED if lease.cancel_requested else None if lease.held else LEASE_LOST
        if reason is not None and self._claim is claim:
            self._signal_main(reason)

    def _register(self) -> None:
        register_worker(self.db, self.id)
        self._liveness_at = time.monotonic()

    def _deregister(self) -> None:
        deregister_worker(self.db, self.id)
