"""RFC 9457 problem details: one handler for every error the API answers with."""

from __future__ import annotations

import json
import logging
import re
import secrets
from http import HTTPStatus
from typing import Any

from fastapi import FastAPI, Request
from fastapi.exceptions import RequestValidationError
from fastapi.responses import JSONResponse
from pydantic import BaseModel, Field
from starlette.exceptions import HTTPException
from starlette.types import ASGIApp, Message, Receive, Scope, Send

from app.db.engine import UNAVAILABLE
from app.errors import InvalidInput, ServiceError
from app.settings import BODY_GRACE_SECONDS
from app.vehicles import FAMILY_TAGS

MEDIA_TYPE = "application/problem+json"
RETRY_AFTER_SECONDS = 5
"""Retry-After of a 503 while the database is unreachable, s."""

log = logging.getLogger("raildyn.api")


class FieldProblem(BaseModel):
    """One invalid field."""

    field: str = Field(description=(
        "Where the problem is: the dotted path of the field from the root of the JSON body "
        "(spec.primary.lateral_stiffness, options.model, amplitude.0; list items by index, "
        "an override by its own dotted path: overrides.primary.mass), a query or path "
        "parameter by its name (limit, cursor), or (root) for a rule across fields or a "
        "body that is not JSON"))
    message: str = Field(description="The rule the value breaks and how to fix it")


class Problem(BaseModel):
    """RFC 9457 problem details."""

    type: str = Field(description="URI naming the problem type")
    title: str = Field(description="Short summary of the problem type")
    status: int = Field(description="HTTP status code")
    detail: str = Field(description="What went wrong in this request")
    errors: list[FieldProblem] | None = Field(
        default=None, exclude_if=lambda errors: errors is None,
        description="Invalid fields (400 and 422 only; absent otherwise)")


def problem_response(status: int, detail: str, *, title: str | None = None,
                     errors: list[tuple[str, str]] | None = None,
                     headers: dict[str, str] | None = None) -> JSONResponse:
    title = title or HTTPStatus(status).phrase
    body = Problem(
        type=f"urn:raildyn:problem:{title.lower().replace(' ', '-')}", title=title,
        status=status, detail=detail,
        errors=None if errors is None else [FieldProblem(field=f, message=m) for f, m in errors],
    )
    return JSONResponse(body.model_dump(), status_code=status,
                        media_type=MEDIA_TYPE, headers=headers)


UNION_TAGS = {"spec": FAMILY_TAGS, "geometry": frozenset({"profiles", "table"})}
"""Field -> the tags of its discriminated union, which pydantic puts in the location after
the field (``spec.locomotive.primary``) and the field path leaves out."""


def _field_path(loc: tuple[Any, ...]) -> str:
    """``("body", "spec", "locomotive", "primary", "mass")`` -> ``spec.primary.mass``: union
    branch tags such as ``function-before[...]``, the vehicle family's tag after ``spec``
    and the geometry source after ``geometry`` are dropped; the body as a whole is
    ``(root)``."""
    parts = [str(p) for p in loc[1:] if not (isinstance(p, str) and "[" in p)]
    kept = [p for i, p in enumerate(parts)
            if not (i > 0 and p in UNION_TAGS.get(parts[i - 1], ()))]
    return ".".join(kept) or "(root)"


def validation_errors(exc: RequestValidationError) -> list[tuple[str, str]]:
    errors = []
    for err in exc.errors():
        loc = tuple(err.get("loc", ("body",)))
        message = err.get("msg", "invalid").removeprefix("Value error, ")
        if err.get("type") == "missing":
            message = "field required"
        errors.append((_field_path(loc), message))
    return errors


def _json_error(exc: RequestValidationError) -> str | None:
    """``the body is not JSON: Expecting ',' delimiter at line 3, column 7`` when FastAPI
    could not decode the body (it reports the character offset as the location)."""
    for err in exc.errors():
        if err.get("type") == "json_invalid":
            position = err["loc"][-1] if isinstance(err["loc"][-1], int) else 0
            document = exc.body if isinstance(exc.body, str) else ""
            decoded = json.JSONDecodeError(err.get("ctx", {}).get("error", "invalid JSON"),
                                           document, position)
            return (f"the body is not JSON: {decoded.msg} at line {decoded.lineno}, "
                    f"column {decoded.colno}")
    return None


def install(app: FastAPI) -> None:
    """Register the problem+json handlers on ``app``."""

    @app.exception_handler(ServiceError)
    async def _service_error(_: Request, exc: ServiceError) -> JSONResponse:
        errors = exc.errors if isinstance(exc, InvalidInput) else None
        return problem_response(exc.status, exc.detail, title=exc.title, errors=errors,
                                headers=exc.headers())

    @app.exception_handler(RequestValidationError)
    async def _invalid(_: Request, exc: RequestValidationError) -> JSONResponse:
        unparsable = _json_error(exc)
        if unparsable is not None:
            return problem_response(400, unparsable, title="Unparsable body",
                                    errors=[("(root)", unparsable)])
        errors = validation_errors(exc)
        detail = "; ".join(f"{field}: {message}" for field, message in errors)
        return problem_response(422, detail, title="Invalid request", errors=errors)

    @app.exception_handler(HTTPException)
    async def _http(request: Request, exc: HTTPException) -> JSONResponse:
        headers = dict(exc.headers) if exc.headers else None
        allowed = _allowed_methods(request) if exc.status_code == 405 else None
        if allowed:
            headers = {**(headers or {}), "Allow": ", ".join(allowed)}
        return problem_response(exc.status_code, str(exc.detail), headers=headers)

    for database_error in UNAVAILABLE:
        app.add_exception_handler(database_error, _database_unavailable)
    app.add_middleware(CatchAll)


def _allowed_methods(request: Request) -> list[str] | None:
    """The methods of the documented resource at this path, or None when none matches.

    Starlette's 405 names only the first route that matched the path (POST of /studies,
    not its GET). The resource is the OpenAPI path template that matches with the fewest
    parameters (``/analyses/stability``, not ``/analyses/{analysis_id}``)."""
    matching = [(template.count("{"), template, operations)
                for template, operations in request.app.openapi()["paths"].items()
                if _template_regex(template).fullmatch(request.url.path)]
    if not matching:
        return None
    _, _, operations = min(matching, key=lambda item: item[:2])
    return sorted(method.upper() for method in operations)


def _template_regex(template: str) -> re.Pattern[str]:
    return re.compile(re.sub(r"\\\{[^}]*\\\}", "[^/]+", re.escape(template)))


async def _database_unavailable(request: Request, exc: Exception) -> JSONResponse:
    """503 + Retry-After: the database is away (restart, failover, network); retry later."""
    log.warning("database unavailable on %s %s: %s", request.method, request.url.path,
                type(exc).__name__)
    return problem_response(
        503, "the database is unreachable; retry after the Retry-After interval",
        title="Service unavailable", headers={"Retry-After": str(RETRY_AFTER_SECONDS)},
    )


class CatchAll:
    """ASGI middleware: any exception no handler took becomes a 500 problem+json whose
    ``detail`` carries an error id, logged with the traceback so operators can find it."""

    def __init__(self, app: ASGIApp):
        self.app = app

    async def __call__(self, scope: Scope, receive: Receive, send: Send) -> None:
        if scope["type"] != "http":
            await self.app(scope, receive, send)
            return
        started = False

        async def tracked(message: Message) -> None:
            nonlocal started
            started = started or message["type"] == "http.response.start"
            await send(message)

        try:
            await self.app(scope, receive, tracked)
        except Exception:
            if started:  # the response is under way: nothing better to send
                raise
            error_id = secrets.token_hex(8)
            log.exception("unexpected error %s on %s %s", error_id, scope["method"],
                          scope["path"])
            response = problem_response(
                500, f"an unexpected error occurred; error id {error_id} "
                     "(quote it to the operators, it is in the server log)",
                title="Internal error")
            await response(scope, receive, send)


RETRY_AFTER_HEADER = {"Retry-After": {
    "description": "Seconds to wait before retrying", "schema": {"type": "integer"}}}
DESCRIPTIONS = {
    400: "The body is not JSON (detail names the line and column)",
    401: "Missing or wrong bearer token (only when the server sets RAILDYN_API_TOKEN)",
    408: "The body arrived slower than RAILDYN_MIN_BODY_RATE bytes/s (after a "
         f"{BODY_GRACE_SECONDS:g} s head start); the connection is closed",
    413: "Body over RAILDYN_MAX_BODY_BYTES",
    422: "A field breaks a rule (errors[] names each)",
    500: "Unexpected error; detail carries an error id that is in the server log",
    503: "Unavailable for now (database unreachable, no worker, or the pool of synchronous "
         "computations full): retry after Retry-After seconds",
}


def responses(*statuses: int) -> dict[int | str, dict[str, Any]]:
    """OpenAPI ``responses`` entries for problem statuses (media type fixed in
    app.api.document); a 503 declares its Retry-After header."""
    return {status: {"model": Problem,
                     "description": DESCRIPTIONS.get(status, HTTPStatus(status).phrase),
                     **({"headers": RETRY_AFTER_HEADER} if status == 503 else {})}
            for status in statuses}


SERVER_ERRORS = responses(500)
"""What any operation may answer (declared on every router)."""
DATABASE_ERRORS = responses(500, 503)
"""What any operation that reads or writes the database may answer."""
