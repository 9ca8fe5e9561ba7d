"""Databases for the service tests: a SQLite file, and a fresh schema on the real PostgreSQL.

PostgreSQL tests skip with the reason when 127.0.0.1:5432 is unreachable, unless
RAILDYN_REQUIRE_POSTGRES=1 (set by .ci/run), which turns the skip into a failure.
"""

from __future__ import annotations

import os
import uuid
from collections.abc import Iterator
from pathlib import Path

import psycopg
import pytest

from app.db.migrations import upgrade

POSTGRES_HOST, POSTGRES_PORT, POSTGRES_DB = "127.0.0.1", 5432, "test"
POSTGRES_USERS = ("postgres", "root")


def _postgres_user() -> tuple[str | None, str]:
    reasons = []
    for user in POSTGRES_USERS:
        try:
            with psycopg.connect(host=POSTGRES_HOST, port=POSTGRES_PORT, dbname=POSTGRES_DB,
                                 user=user, connect_timeout=3):
                return user, ""
        except psycopg.Error as exc:
            reasons.append(f"{user}: {str(exc).strip()}")
    return None, "; ".join(reasons)


@pytest.fixture(scope="session")
def postgres_user() -> str:
    user, reason = _postgres_user()
    if user is None:
        message = f"no PostgreSQL at {POSTGRES_HOST}:{POSTGRES_PORT}/{POSTGRES_DB} ({reason})"
        if os.environ.get("RAILDYN_REQUIRE_POSTGRES") == "1":
            pytest.fail(message + " but RAILDYN_REQUIRE_POSTGRES=1")
        pytest.skip(message)
    return user


def postgres_schema_url(user: str, migrate: bool = True) -> Iterator[str]:
    """A migrated (or, with ``migrate=False``, empty) database URL whose search_path is a new
    schema, dropped afterwards."""
    schema = f"raildyn_test_{uuid.uuid4().hex[:10]}"
    dsn = dict(host=POSTGRES_HOST, port=POSTGRES_PORT, dbname=POSTGRES_DB, user=user)
    with psycopg.connect(**dsn, autocommit=True) as conn:
        conn.execute(f'CREATE SCHEMA "{schema}"')
    url = (f"postgresql+psycopg://{user}@{POSTGRES_HOST}:{POSTGRES_PORT}/{POSTGRES_DB}"
           f"?options=-csearch_path%3D{schema}")
    try:
        if migrate:
            upgrade(url)
        yield url
    finally:
        with psycopg.connect(**dsn, autocommit=True) as conn:
            conn.execute(f'DROP SCHEMA "{schema}" CASCADE')


@pytest.fixture(params=["sqlite", pytest.param("postgres", marks=pytest.mark.postgres)])
def database_url(request: pytest.FixtureRequest, tmp_path: Path) -> Iterator[str]:
    """A freshly migrated database of each kind."""
    if request.param == "sqlite":
        url = f"sqlite:///{tmp_path / 'raildyn.db'}"
        upgrade(url)
        yield url
    else:
        yield from postgres_schema_url(request.getfixturevalue("postgres_user"))


@pytest.fixture(params=["sqlite", pytest.param("postgres", marks=pytest.mark.postgres)])
def empty_database_url(request: pytest.FixtureRequest, tmp_path: Path) -> Iterator[str]:
    """An empty database of each kind, for migration tests that start from old revisions."""
    if request.param == "sqlite":
        yield f"sqlite:///{tmp_path / 'raildyn.db'}"
    else:
        yield from postgres_schema_url(request.getfixturevalue("postgres_user"), migrate=False)


@pytest.fixture(scope="module")
def live_server(tmp_path_factory):
    """``raildyn serve`` with one worker on a fresh SQLite file, shared by a test module."""
    from tests.service.harness import Server, wait_until

    directory = tmp_path_factory.mktemp("live")
    server = Server(f"sqlite:///{directory / 'raildyn.db'}", directory / "serve.log", workers=1,
                    env={"RAILDYN_MAX_STUDY_POINTS": "400", "RAILDYN_STUDY_CHUNK_POINTS": "50"})
    try:
        wait_until(lambda: server.client.get("/ready").status_code == 200, 60, "a worker")
        yield server
    finally:
        server.stop()
