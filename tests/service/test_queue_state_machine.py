"""The queue against a model of itself: enqueue, claim, crash, lease expiry, cancel, complete.

Invariants after every step: the database agrees with the model job by job (so nothing is
lost and the counts per state add up), no job completes twice, and a stale claim (a worker
presumed dead, or an attempt that was superseded) can never change a job.
"""

from __future__ import annotations

from dataclasses import dataclass, field

from hypothesis import settings
from hypothesis import strategies as st
from hypothesis.stateful import Bundle, RuleBasedStateMachine, invariant, precondition, rule
from sqlalchemy import select

from app.db.engine import Database
from app.db.tables import Base, Job
from app.queue import jobs

LEASE = 10.0
MAX_DEATHS = 2
MAX_ATTEMPTS = 2
WORKERS = ("w1", "w2")


@dataclass
class ModelJob:
    priority: int
    state: str = jobs.QUEUED
    worker: str | None = None
    attempt: int = 0
    failures: int = 0
    deaths: int = 0
    lease_expires_at: float | None = None
    cancel_requested: bool = False
    result: dict | None = None
    completions: int = 0


@dataclass
class ModelQueue:
    jobs: dict[int, ModelJob] = field(default_factory=dict)

    def current(self, claim: jobs.Claim) -> bool:
        job = self.jobs[claim.job_id]
        return (job.state == jobs.RUNNING and job.worker == claim.worker
                and job.attempt == claim.attempt)

    def claim(self, worker: str, now: float) -> int | None:
        while True:
            runnable = [
                (job.priority, job_id) for job_id, job in self.jobs.items()
                if job.state == jobs.QUEUED
                or (job.state == jobs.RUNNING and job.lease_expires_at < now)
            ]
            if not runnable:
                return None
            job_id = min(runnable)[1]
            job = self.jobs[job_id]
            if job.state == jobs.RUNNING:
                job.deaths += 1
                if job.cancel_requested or job.deaths >= MAX_DEATHS:
                    job.state = jobs.CANCELLED if job.cancel_requested else jobs.FAILED
                    job.lease_expires_at = None
                    continue
            job.state, job.worker, job.attempt = jobs.RUNNING, worker, job.attempt + 1
            job.lease_expires_at = now + LEASE
            return job_id


class QueueMachine(RuleBasedStateMachine):
    claims = Bundle("claims")

    def __init__(self) -> None:
        super().__init__()
        self.db = Database("sqlite://")  # one private in-memory database per run
        Base.metadata.create_all(self.db.engine)
        self.model = ModelQueue()
        self.clock = 1000.0

    def teardown(self) -> None:
        self.db.dispose()

    @rule(priority=st.sampled_from([jobs.PRIORITY_INTERACTIVE, jobs.PRIORITY_STUDY]))
    def enqueue(self, priority: int) -> None:
        with self.db.write_session() as session:
            job = jobs.enqueue(session, "noop", priority=priority, max_attempts=MAX_ATTEMPTS,
                               timeout=60.0, now=self.clock)
            session.flush()
            job_id = job.id
        self.model.jobs[job_id] = ModelJob(priority=priority)

    @rule(target=claims, worker=st.sampled_from(WORKERS))
    def claim(self, worker: str):
        expected = self.model.claim(worker, self.clock)
        got = jobs.claim(self.db, worker, lease_seconds=LEASE, max_deaths=MAX_DEATHS,
                         now=self.clock)
        assert (got.job_id if got else None) == expected
        if got is not None:
            assert got.attempt == self.model.jobs[got.job_id].attempt
        return got

    @rule(seconds=st.sampled_from([1.0, 5.0, LEASE + 1.0]))
    def advance_time(self, seconds: float) -> None:
        """Time passes; a worker that does not heartbeat for LEASE seconds has crashed."""
        self.clock += seconds

    @rule(claim=claims)
    def heartbeat(self, claim: jobs.Claim | None) -> None:
        if claim is None:
            return
        current = self.model.current(claim)
        lease = jobs.heartbeat(self.db, claim, lease_seconds=LEASE, now=self.clock)
        assert lease.held == current
        if current:
            job = self.model.jobs[claim.job_id]
            job.lease_expires_at = self.clock + LEASE
            assert lease.cancel_requested == job.cancel_requested

    @rule(claim=claims)
    def complete(self, claim: jobs.Claim | None) -> None:
        if claim is None:
            return
        current = self.model.current(claim)
        result = {"by": claim.worker, "attempt": claim.attempt}
        assert jobs.complete(self.db, claim, result, now=self.clock) == current
        if current:
            job = self.model.jobs[claim.job_id]
            job.state, job.result, job.lease_expires_at = jobs.SUCCEEDED, result, None
            job.completions += 1

    @rule(claim=claims, retry=st.booleans())
    def fail(self, claim: jobs.Claim | None, retry: bool) -> None:
        if claim is None:
            return
        current = self.model.current(claim)
        assert jobs.fail(self.db, claim, {"type": "t", "message": "m"}, retry=retry,
                         now=self.clock) == current
        if current:
            job = self.model.jobs[claim.job_id]
            job.failures += 1
            job.lease_expires_at = None
            if retry and job.failures < MAX_ATTEMPTS:
                job.state, job.worker = jobs.QUEUED, None
            else:
                job.state = jobs.FAILED

    @precondition(lambda self: self.model.jobs)
    @rule(data=st.data())
    def cancel(self, data: st.DataObject) -> None:
        job_id = data.draw(st.sampled_from(sorted(self.model.jobs)))
        with self.db.write_session() as session:
            jobs.request_cancel(session, [session.get(Job, job_id)], now=self.clock)
        job = self.model.jobs[job_id]
        if job.state == jobs.QUEUED:
            job.state = jobs.CANCELLED
        elif job.state == jobs.RUNNING:
            job.cancel_requested = True

    @rule(claim=claims)
    def honour_cancel(self, claim: jobs.Claim | None) -> None:
        if claim is None:
            return
        current = self.model.current(claim)
        assert jobs.cancelled(self.db, claim, now=self.clock) == current
        if current:
            job = self.model.jobs[claim.job_id]
            job.state, job.lease_expires_at = jobs.CANCELLED, None

    @invariant()
    def database_matches_model(self) -> None:
        with self.db.read_session() as session:
            rows = {j.id: j for j in session.scalars(select(Job))}
        assert set(rows) == set(self.model.jobs), "a job was lost or invented"
        for job_id, expected in self.model.jobs.items():
            row = rows[job_id]
            assert (row.state, row.attempt, row.deaths, row.failures) == (
                expected.state, expected.attempt, expected.deaths, expected.failures
            ), f"job {job_id}"
            if expected.state == jobs.SUCCEEDED:
                assert row.result == expected.result
            assert expected.completions <= 1, f"job {job_id} completed twice"
        counts = [sum(r.state == s for r in rows.values()) for s in jobs.STATES]
        assert sum(counts) == len(self.model.jobs)


QueueMachine.TestCase.settings = settings(max_examples=100, stateful_step_count=50,
                                          deadline=None)
test_queue_state_machine = QueueMachine.TestCase
