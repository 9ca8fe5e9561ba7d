"""Slow request bodies are dropped (408): a client may not hold a connection open by
trickling its body (the "slowloris" attack on a body).

The body must keep up with ``min_rate`` bytes/s after a head start of
:data:`BODY_GRACE_SECONDS`: the ``n``-th byte must have arrived by
``start + BODY_GRACE_SECONDS + n / min_rate`` (``start`` = when the request's headers were
read). Each wait for the next chunk is bounded by that deadline, so a body that stalls or
lags behind the rate is answered 408 within :data:`BODY_GRACE_SECONDS` of falling behind,
and the connection is closed.
"""

from __future__ import annotations

import asyncio
import time

from starlette.types import ASGIApp, Message, Receive, Scope, Send

from app.api.problems import problem_response
from app.settings import BODY_GRACE_SECONDS


class SlowBodyTimeout:
    """ASGI middleware: wraps ``receive`` so that a body slower than ``min_rate`` bytes/s
    (after :data:`BODY_GRACE_SECONDS`) is answered 408 problem+json with
    ``Connection: close``; the app sees the client as disconnected from then on."""

    def __init__(self, app: ASGIApp, min_rate: float, grace: float = BODY_GRACE_SECONDS):
        self.app, self.min_rate, self.grace = app, min_rate, grace

    async def __call__(self, scope: Scope, receive: Receive, send: Send) -> None:
        if scope["type"] != "http":
            await self.app(scope, receive, send)
            return
        start = time.monotonic()
        received, complete, answered, started = 0, False, False, False

        async def timed_receive() -> Message:
            nonlocal received, complete, answered
            if answered:
                return {"type": "http.disconnect"}
            if complete:  # the body is in: waiting for a disconnect is not bounded
                return await receive()
            deadline = start + self.grace + received / self.min_rate
            try:
                async with asyncio.timeout(deadline - time.monotonic()):
                    message = await receive()
            except TimeoutError:
                if not started:
                    await self._refuse(scope, send, received)
                answered = True
                return {"type": "http.disconnect"}
            if message["type"] == "http.request":
                received += len(message.get("body", b""))
                complete = not message.get("more_body", False)
            return message

        async def guarded_send(message: Message) -> None:
            nonlocal started
            if answered:  # the 408 is the response; whatever the app sends after it is dropped
                return
            started = started or message["type"] == "http.response.start"
            await send(message)

        await self.app(scope, timed_receive, guarded_send)

    async def _refuse(self, scope: Scope, send: Send, received: int) -> None:
        response = problem_response(
            408, f"the request body arrived slower than {self.min_rate:g} bytes/s "
                 f"(after a {self.grace:g} s head start; {received} bytes received; setting "
                 "RAILDYN_MIN_BODY_RATE)",
            title="Request body too slow", headers={"Connection": "close"})

        async def nothing() -> Message:  # the response reads no body
            return {"type": "http.disconnect"}

        await response(scope, nothing, send)

