"""How many points a study chunk holds: a target wall time over the measured cost of a point.

A chunk is the unit of retry: a worker killed mid-chunk loses the chunk's work so far, and a
chunk that kills ``max_deaths`` workers fails. Sizing chunks by time (``study_chunk_seconds``,
default 10 s) rather than by a fixed point count keeps both bounded for every analysis kind:
a kill wastes at most about one target of work, and the death limit counts deaths per target
of point-time (about ten seconds of work each) whether a point costs a millisecond (a batched
linear stability point) or ten seconds (a nonlinear critical speed).

The cost of a point is measured: every chunk job carries its cost key (the study's table
kind and stability model) in its payload, and the cost of a key is the wall time per point
of its most recent succeeded chunks (claim to completion, so the queue's own overhead is
included). A key never run on this database starts from :data:`DEFAULT_SECONDS_PER_POINT`,
figures measured in docs/benchmarks.md.
"""

from __future__ import annotations

from sqlalchemy import Integer, func, select
from sqlalchemy.orm import Session

from app.db.tables import Job
from app.queue import jobs

CHUNK_KIND = "study_chunk"
RECENT_CHUNKS = 20
"""Succeeded chunks of a cost key whose mean cost per point sizes the next study's chunks."""

DEFAULT_SECONDS_PER_POINT = {
    "stability": 1.0e-3,
    "curving": 20e-3,
    "tradeoff": 0.2,
    "target": 61e-3,
    "stability.nonlinear": 9.2,
}
"""Wall time of one point, s, before any chunk of the kind has run here (docs/benchmarks.md:
"Studies through the service (issue 5)": a 100 × 100 6-DOF grid in 5.2 s and 20 target points
in 0.61 s and 80 tradeoff points in 7.9 s on 2 workers; "Curving: Newton with the contact
block's Jacobian (issue 10)": 80 curving points of one truck in 1.6 s; "Nonlinear critical
speed by continuation (issue 16)": ``critical_speed`` of the freight wagon 9.2 s, run C)."""


def cost_key(table_kind: str, model: str | None) -> str:
    """The key costs are measured under: the study's table kind and its stability model
    (a 6-DOF and a 25-DOF linear point differ twentyfold)."""
    return table_kind if model is None else f"{table_kind}:{model}"


def measured_seconds_per_point(session: Session, key: str) -> float | None:
    """Mean wall time per point of the last :data:`RECENT_CHUNKS` succeeded chunks of
    ``key`` (None if there are none)."""
    points = (Job.payload["stop"].as_integer() - Job.payload["start"].as_integer())
    recent = (
        select((Job.finished_at - Job.started_at).label("seconds"), points.label("points"))
        .where(Job.kind == CHUNK_KIND, Job.state == jobs.SUCCEEDED,
               Job.payload["cost_key"].as_string() == key)
        .order_by(Job.finished_at.desc()).limit(RECENT_CHUNKS).subquery()
    )
    seconds, count = session.execute(
        select(func.sum(recent.c.seconds), func.sum(recent.c.points, type_=Integer))).one()
    if not count or seconds is None:
        return None
    return float(seconds) / int(count)


def seconds_per_point(session: Session, key: str) -> float:
    """Measured cost of a point of ``key``, else the default of its table kind."""
    measured = measured_seconds_per_point(session, key)
    if measured is not None and measured > 0:
        return measured
    return DEFAULT_SECONDS_PER_POINT[key.split(":")[0]]


def chunk_points(seconds_per_point: float, target_seconds: float, max_points: int) -> int:
    """Points per chunk: ``target_seconds / seconds_per_point`` rounded, between 1 and
    ``max_points``."""
    return max(1, min(max_points, round(target_seconds / seconds_per_point)))
