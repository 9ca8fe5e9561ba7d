"""Dependencies of the routes: the database, the settings, and the bearer-token check."""

from __future__ import annotations

import secrets
from typing import Annotated

from fastapi import Depends, Request
from fastapi.security import HTTPAuthorizationCredentials, HTTPBearer

from app.db.engine import Database
from app.errors import InvalidInput, Unauthorized
from app.settings import Settings

_bearer = HTTPBearer(
    auto_error=False, scheme_name="bearer",
    description="The value of RAILDYN_API_TOKEN. Needed only when the server sets that "
                "setting (every endpoint but /health, the documentation pages and "
                "/openapi.json then answer 401 without it); a server without it takes "
                "requests with or without the header")


def _database(request: Request) -> Database:
    db: Database = request.app.state.db  # set in app.main; Starlette's State is untyped
    return db


def _settings(request: Request) -> Settings:
    settings: Settings = request.app.state.settings  # set in app.main
    return settings


DatabaseDep = Annotated[Database, Depends(_database)]
SettingsDep = Annotated[Settings, Depends(_settings)]


async def require_token(
    settings: SettingsDep,
    credentials: Annotated[HTTPAuthorizationCredentials | None, Depends(_bearer)],
) -> None:
    """401 unless the request carries ``Authorization: Bearer <RAILDYN_API_TOKEN>`` (async:
    it does no I/O, so it never waits for a thread)."""
    if settings.api_token is None:
        return
    given = credentials.credentials if credentials is not None else ""
    if not secrets.compare_digest(given.encode(), settings.api_token.encode()):
        raise Unauthorized("this server needs 'Authorization: Bearer <token>' "
                           "(the value of RAILDYN_API_TOKEN)")


async def reject_unknown_query(request: Request) -> None:
    """422 for query parameters the route does not declare (a typo such as ``?stauts=``
    would otherwise be ignored silently)."""
    route = request.scope["route"]
    known = {param.alias for param in route.dependant.query_params}
    unknown = sorted(set(request.query_params) - known)
    if unknown:
        allowed = ", ".join(sorted(known)) or "none"
        raise InvalidInput([(name, f"unknown query parameter; this endpoint takes: {allowed}")
                            for name in unknown])
