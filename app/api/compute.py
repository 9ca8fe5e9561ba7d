"""The bounded pool that runs the API's synchronous computations (``/contact``).

A contact report computes for 0.2-1.5 s with the GIL mostly held. Run on Starlette's shared
thread pool (40 threads), forty concurrent reports starve every other request, ``/health``
included, and hold forty tables in memory at once. Here they run on ``threads`` threads of
their own, at most ``queue`` more wait, and any request beyond that is answered at once with
503 and ``Retry-After`` (settings ``RAILDYN_COMPUTE_THREADS``, ``RAILDYN_COMPUTE_QUEUE``).
"""

from __future__ import annotations

import asyncio
import contextvars
import functools
from collections.abc import Callable
from concurrent.futures import ThreadPoolExecutor
from typing import ParamSpec, TypeVar

from fastapi import Request

from app.errors import Unavailable

P = ParamSpec("P")
T = TypeVar("T")
RETRY_AFTER_SECONDS = 1
"""Retry-After of a 503 from a full pool, s (a report takes well under a second)."""


class ComputePool:
    """At most ``threads`` computations at once and ``queue`` waiting; admission is counted
    on the event loop's thread, so no lock is needed."""

    def __init__(self, threads: int, queue: int):
        self.capacity = threads + queue
        self.admitted = 0
        self._executor = ThreadPoolExecutor(max_workers=threads,
                                            thread_name_prefix="raildyn-compute")

    async def run(self, function: Callable[P, T], *args: P.args, **kwargs: P.kwargs) -> T:
        """``function(*args, **kwargs)`` on the pool, in the caller's context (so the
        request's refusal of server files holds there too); 503 when the pool is full."""
        if self.admitted >= self.capacity:
            raise Unavailable(f"the server is computing {self.capacity} requests of this kind "
                              "already; retry after the Retry-After interval",
                              retry_after=RETRY_AFTER_SECONDS)
        self.admitted += 1
        context = contextvars.copy_context()
        call = functools.partial(context.run, function, *args, **kwargs)
        try:
            return await asyncio.get_running_loop().run_in_executor(self._executor, call)
        finally:
            self.admitted -= 1


def compute_pool(request: Request) -> ComputePool:
    pool: ComputePool = request.app.state.compute  # set in app.main; Starlette's State is untyped
    return pool
