"""Errors a client can cause, as typed exceptions; :mod:`app.api.problems` renders them."""

from __future__ import annotations


class ServiceError(Exception):
    """Base: ``status`` is the HTTP status, ``title`` the RFC 9457 problem title."""

    status = 500
    title = "Internal error"

    def __init__(self, detail: str):
        super().__init__(detail)
        self.detail = detail

    def headers(self) -> dict[str, str] | None:
        """HTTP headers the problem response carries (none by default)."""
        return None


class NotFound(ServiceError):
    status, title = 404, "Not found"

    def __init__(self, what: str, key: str, *, detail: str | None = None):
        super().__init__(detail or f"no {what} with id {key!r}")


class InvalidInput(ServiceError):
    """422: ``errors`` lists ``(field_path, message)`` with dotted paths into the body."""

    status, title = 422, "Invalid request"

    def __init__(self, errors: list[tuple[str, str]]):
        super().__init__("; ".join(f"{path}: {message}" for path, message in errors))
        self.errors = errors


class Conflict(ServiceError):
    """409: the resource exists but is not in a state that has what was asked for."""

    status, title = 409, "Conflict"


class BodyTooLarge(ServiceError):
    status, title = 413, "Request body too large"


class Unauthorized(ServiceError):
    status, title = 401, "Unauthorized"

    def headers(self) -> dict[str, str] | None:
        return {"WWW-Authenticate": "Bearer"}


class Unavailable(ServiceError):
    """503: the server cannot take the request now; ``Retry-After`` says when to retry (s)."""

    status, title = 503, "Service unavailable"

    def __init__(self, detail: str, retry_after: int):
        super().__init__(detail)
        self.retry_after = retry_after

    def headers(self) -> dict[str, str] | None:
        return {"Retry-After": str(self.retry_after)}
