"""``/metrics`` in the Prometheus text format (prometheus-client).

Queue figures are read from the database at scrape time, so every API process of a cluster
reports the same queue (the database is the one shared state): jobs by state, durations of
succeeded attempts, failed attempts and worker deaths, live workers. HTTP request counts and
durations are this process's own (one series per API process).
"""

from __future__ import annotations

from collections.abc import Iterator, Sequence
from typing import Any

from fastapi import APIRouter, Request, Response
from prometheus_client import (
    CONTENT_TYPE_LATEST,
    CollectorRegistry,
    Counter,
    Histogram,
    generate_latest,
)
from prometheus_client.core import (
    CounterMetricFamily,
    GaugeMetricFamily,
    HistogramMetricFamily,
    Metric,
)
from prometheus_client.registry import Collector
from sqlalchemy import Row, Select, case, func, select

from app.api.health import live_workers
from app.api.problems import DATABASE_ERRORS, responses
from app.db.engine import Database
from app.db.tables import Job
from app.queue import jobs
from app.settings import Settings

JOB_DURATION_BUCKETS = (0.1, 0.5, 1.0, 5.0, 10.0, 30.0, 60.0, 300.0, 600.0)
"""Upper bounds of the job-duration histogram, s (a study chunk or a nonlinear run is long)."""
REQUEST_DURATION_BUCKETS = (0.005, 0.01, 0.025, 0.05, 0.1, 0.25, 0.5, 1.0, 2.5, 5.0)
"""Upper bounds of the HTTP request-duration histogram, s."""


class QueueCollector(Collector):
    """Queue metrics computed from the ``jobs`` and ``workers`` tables on each scrape."""

    def __init__(self, db: Database, settings: Settings):
        self.db, self.settings = db, settings

    def collect(self) -> Iterator[Metric]:
        with self.db.read_session() as session:
            by_state = dict(session.execute(
                select(Job.state, func.count()).group_by(Job.state)).all())
            durations = session.execute(_duration_query()).all()
            failures = session.execute(
                select(Job.kind, func.coalesce(func.sum(Job.failures), 0),
                       func.coalesce(func.sum(Job.deaths), 0)).group_by(Job.kind)).all()
        workers = live_workers(self.db, self.settings)
        depth = GaugeMetricFamily("raildyn_jobs", "Jobs by state (queue depth: queued)",
                                  labels=["state"])
        for state in jobs.STATES:
            depth.add_metric([state], by_state.get(state, 0))
        yield depth
        yield _duration_histogram(durations)
        failed = CounterMetricFamily("raildyn_job_failures",
                                     "Failed job attempts (errors raised by runners)",
                                     labels=["kind"])
        deaths = CounterMetricFamily("raildyn_job_worker_deaths",
                                     "Job attempts whose worker died (lease expired)",
                                     labels=["kind"])
        for kind, failure_count, death_count in failures:
            failed.add_metric([kind], failure_count)
            deaths.add_metric([kind], death_count)
        yield failed
        yield deaths
        yield GaugeMetricFamily("raildyn_workers", "Workers that heartbeat within the lease",
                                value=workers)


def _duration_query() -> Select[*tuple[Any, ...]]:
    """Per kind: count and sum of succeeded attempts' durations, and a count per bucket."""
    duration = Job.finished_at - Job.started_at
    buckets = [func.sum(case((duration <= bound, 1), else_=0)) for bound in JOB_DURATION_BUCKETS]
    return (select(Job.kind, func.count(), func.sum(duration), *buckets)
            .where(Job.state == jobs.SUCCEEDED, Job.started_at.is_not(None))
            .group_by(Job.kind))


def _duration_histogram(rows: Sequence[Row[*tuple[Any, ...]]]
                        ) -> HistogramMetricFamily:
    histogram = HistogramMetricFamily("raildyn_job_duration_seconds",
                                      "Wall time of succeeded job attempts, s", labels=["kind"])
    for kind, count, total, *in_bucket in rows:
        bounds = [(f"{b:g}", int(n or 0))
                  for b, n in zip(JOB_DURATION_BUCKETS, in_bucket, strict=True)]
        histogram.add_metric([kind], [*bounds, ("+Inf", int(count))], sum_value=float(total or 0))
    return histogram


class Metrics:
    """One app's metrics registry: the queue collector and this process's HTTP series."""

    def __init__(self, db: Database, settings: Settings):
        self.registry = CollectorRegistry()
        self.registry.register(QueueCollector(db, settings))
        self.requests = Counter("raildyn_http_requests", "HTTP requests answered",
                                ["method", "status"], registry=self.registry)
        self.request_seconds = Histogram("raildyn_http_request_duration_seconds",
                                         "HTTP request duration, s", ["method"],
                                         buckets=REQUEST_DURATION_BUCKETS,
                                         registry=self.registry)

    def observe(self, method: str, status: int, seconds: float) -> None:
        self.requests.labels(method, str(status)).inc()
        self.request_seconds.labels(method).observe(seconds)


router = APIRouter(tags=["health"], responses=DATABASE_ERRORS)


@router.get("/metrics", response_class=Response, responses={
    200: {"content": {"text/plain": {"schema": {"type": "string"}}},
          "description": "Prometheus text exposition format"},
    **responses(401, 422)})
def metrics(request: Request) -> Response:
    """Prometheus metrics: queue depth by state, job durations, failures, workers, HTTP."""
    body = generate_latest(request.app.state.metrics.registry)
    return Response(body, media_type=CONTENT_TYPE_LATEST)
