"""Liveness (/health) and readiness (/ready: database reachable, workers alive)."""

from __future__ import annotations

import time
from typing import Literal

from fastapi import APIRouter
from pydantic import BaseModel, Field
from sqlalchemy import func, select, text
from sqlalchemy.exc import SQLAlchemyError

from app.api.deps import DatabaseDep, SettingsDep
from app.api.problems import (
    DATABASE_ERRORS,
    RETRY_AFTER_SECONDS,
    SERVER_ERRORS,
    responses,
)
from app.db.engine import Database
from app.db.tables import Worker
from app.errors import Unavailable
from app.settings import Settings

router = APIRouter(tags=["health"], responses=SERVER_ERRORS)


class Health(BaseModel):
    """The API process is up."""

    status: Literal["ok"] = Field(description="Always ok when the process answers")


class Readiness(BaseModel):
    """The service can run analyses."""

    status: Literal["ready"] = Field(description="ready: database reachable and workers alive")
    workers: int = Field(description="Workers that heartbeat within the lease time (count)")


class NotReady(Unavailable):
    def __init__(self, detail: str):
        super().__init__(detail, retry_after=RETRY_AFTER_SECONDS)


@router.get("/health", responses=responses(422))
async def health() -> Health:
    """Liveness: the API process answers (no token needed). Run on the event loop, so a
    busy thread pool never delays it."""
    return Health(status="ok")


def live_workers(db: Database, settings: Settings) -> int:
    """Workers whose heartbeat is younger than the lease (the database is queried)."""
    with db.read_session() as session:
        session.execute(text("SELECT 1"))
        return session.scalar(
            select(func.count()).select_from(Worker).where(
                Worker.stopped_at.is_(None),
                Worker.heartbeat_at > time.time() - settings.lease_seconds,
            )
        ) or 0


ready_router = APIRouter(tags=["health"], responses=DATABASE_ERRORS)


@ready_router.get("/ready", responses=responses(401, 422))
def ready(db: DatabaseDep, settings: SettingsDep) -> Readiness:
    """Readiness: 200 when the database answers and at least one worker is alive, else 503."""
    try:
        workers = live_workers(db, settings)
    except SQLAlchemyError as exc:
        raise NotReady(f"database unreachable: {type(exc).__name__}") from None
    if workers == 0:
        raise NotReady("no worker is alive: start some with 'raildyn worker'")
    return Readiness(status="ready", workers=workers)
