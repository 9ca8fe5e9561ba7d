"""Expensive deterministic solver results computed once per test session, on disk, shared by
the pytest-xdist workers (the ``solver_results`` fixture of tests/conftest.py).

A nonlinear critical speed of the wagon costs tens to hundreds of CPU seconds; tests in
several files (one xdist worker each under ``--dist loadfile``) assert on the same result.
``SessionCache(directory)(function, *args, **kwargs)`` returns ``function(*args,
**kwargs)``, computed by the first process that asks for it and unpickled by the others.

The key is the function's module and name, its arguments (a pydantic model such as a spec by
its JSON, a number, string, bool or None by its ``repr``; any other type is refused, so that
no argument is keyed by a lossy text) and ``solver.compiled_cache.dependency_stamp`` of the
function's source file (that file and every solver module it imports, transitively; the
file's own hash for a function outside ``solver/``): an edit of the solver computes the
result anew, as it recompiles the numba kernels. The cache
lives in the session's temporary directory, so every ``pytest`` run starts empty.

A process computing a result holds an exclusive ``fcntl.flock`` on the key's lock file; a
second process asking for it waits for that result instead of computing it again. The
result is written to a temporary file and renamed, so a reader never sees half of it.
"""

from __future__ import annotations

import fcntl
import hashlib
import inspect
import os
import pickle
from collections.abc import Callable
from pathlib import Path
from typing import Any, TypeVar

from pydantic import BaseModel

from solver.compiled_cache import SOLVER_ROOT, dependency_stamp

T = TypeVar("T")
_PLAIN = (str, int, float, bool, type(None))


def _token(value: object) -> str:
    """The text an argument is keyed by."""
    if isinstance(value, BaseModel):
        return f"{type(value).__qualname__}:{value.model_dump_json()}"
    if isinstance(value, _PLAIN):
        return repr(value)
    raise TypeError(f"cannot key a cached solver result on a {type(value).__name__}")


def _source_stamp(function: Callable[..., Any]) -> str:
    """``dependency_stamp`` of a solver function's file; a file's own hash elsewhere."""
    path = Path(inspect.getfile(function)).resolve()
    if path.is_relative_to(SOLVER_ROOT):
        return dependency_stamp(str(path))
    return hashlib.sha256(path.read_bytes()).hexdigest()


def cache_key(function: Callable[..., Any], *args: object, **kwargs: object) -> str:
    """SHA-256 of the function, its arguments and the solver sources it depends on."""
    parts = [f"{function.__module__}.{function.__qualname__}",
             _source_stamp(function),
             *(_token(a) for a in args),
             *(f"{name}={_token(kwargs[name])}" for name in sorted(kwargs))]
    return hashlib.sha256("\n".join(parts).encode()).hexdigest()


class SessionCache:
    """Results of deterministic solver calls, pickled under ``directory`` (created)."""

    def __init__(self, directory: Path):
        self.directory = directory
        directory.mkdir(parents=True, exist_ok=True)

    def __call__(self, function: Callable[..., T], *args: object, **kwargs: object) -> T:
        key = cache_key(function, *args, **kwargs)
        result_file = self.directory / f"{key}.pickle"
        with open(self.directory / f"{key}.lock", "w") as lock:
            fcntl.flock(lock, fcntl.LOCK_EX)  # released when the file closes
            if result_file.exists():
                with open(result_file, "rb") as stored:
                    result: T = pickle.load(stored)
                return result
            result = function(*args, **kwargs)
            partial = result_file.with_suffix(f".{os.getpid()}.tmp")
            with open(partial, "wb") as out:
                pickle.dump(result, out)
            partial.replace(result_file)
            return result
