"""The deprecated request forms and the headers they are answered with: ``Deprecation``
(RFC 9745, a Structured Field Date ``@<unix seconds>``) and ``Sunset`` (RFC 8594, an
HTTP-date), the dates docs/api.md states. The forms: the flat one (issue 13: options beside
the vehicle, ``curve_radius``, ``solve_for`` beside a study's options) and a vehicle spec of
a former kind (issue 25: ``three-piece-freight-car``, now the side-frame configuration of
``three-piece-freight``; ``solver.families.current_form``)."""

from __future__ import annotations

from datetime import UTC, datetime
from email.utils import format_datetime
from typing import Any

from fastapi import Response
from pydantic import BaseModel, ModelWrapValidatorHandler, PrivateAttr, model_validator

DEPRECATED_SINCE = datetime(2026, 12, 16, tzinfo=UTC)
"""When the nested form replaced the flat one (issue 13)."""
SUNSET = datetime(2027, 3, 31, 23, 59, 59, tzinfo=UTC)
"""After this the flat form and the former kinds are refused (docs/api.md; the date of
``solver.families.FORMER_KINDS_SUNSET``)."""
FORMER_KIND_SINCE = datetime(2026, 12, 24, tzinfo=UTC)
"""When the two three-piece kinds became one family (issue 25)."""


class FlatFormRequest(BaseModel):
    """A request body that also accepts the deprecated flat form: :meth:`nested` turns it
    into the nested one, and :attr:`flat_form` says whether it had to."""

    _flat_form: bool = PrivateAttr(default=False)

    @classmethod
    def nested(cls, body: Any) -> Any:
        """The body in the nested form (unchanged when it is in it already)."""
        return body

    @model_validator(mode="wrap")
    @classmethod
    def _nest_flat_form(cls, body: Any, handler: ModelWrapValidatorHandler[Any]) -> Any:
        nested = cls.nested(body)
        model = handler(nested)
        if isinstance(model, FlatFormRequest):
            model._flat_form = nested != body
        return model

    @property
    def flat_form(self) -> bool:
        """Whether the body came in the deprecated flat form."""
        return self._flat_form

    @property
    def former_kind(self) -> bool:
        """Whether the body's vehicle spec named a former kind (``VehicleInput``)."""
        return False


def mark_deprecated(response: Response, request: FlatFormRequest) -> None:
    """The ``Deprecation`` and ``Sunset`` headers on the answer to a request in a deprecated
    form (the earliest date of the forms it used)."""
    since = [date for date, used in ((DEPRECATED_SINCE, request.flat_form),
                                     (FORMER_KIND_SINCE, request.former_kind)) if used]
    if since:
        response.headers.update(deprecation_headers(min(since)))


def deprecation_headers(since: datetime) -> dict[str, str]:
    """The two headers (RFC 9745, RFC 8594) of a form deprecated ``since``."""
    return {"Deprecation": f"@{int(since.timestamp())}",
            "Sunset": format_datetime(SUNSET, usegmt=True)}
