"""numba's on-disk cache of the solver's kernels, keyed on everything a kernel compiles in.

numba stamps a cached kernel with the hash of the one file that defines it. A kernel also
compiles in the kernels it calls and the module constants it reads (``P.CONICITY`` of
``solver.nonlinear.parameters`` becomes a literal in the machine code), which often live in
other modules: after such a module is edited, the stale machine code was loaded as if
current. Here a kernel defined under ``solver/`` is stamped with the hash of its file and of
every solver module that file imports, transitively (static ``import`` statements, read
with :mod:`ast`), so an edit anywhere in that closure recompiles it once and overwrites the
index (the cache does not grow). Kernels outside ``solver/`` keep numba's own locators.

:func:`install` puts the two locators first in numba's list; ``solver/__init__.py`` calls it
before any kernel module is imported (numba picks a kernel's locator when it is decorated).
"""

from __future__ import annotations

import ast
import hashlib
from functools import cache
from pathlib import Path
from typing import Any

from numba.core import caching

SOLVER_ROOT = Path(__file__).resolve().parent
PACKAGE = SOLVER_ROOT.name


def _module_file(module: str) -> Path | None:
    """The source file of a ``solver...`` module or package, None if it is not one."""
    parts = module.split(".")
    if parts[0] != PACKAGE:
        return None
    base = SOLVER_ROOT.joinpath(*parts[1:])
    for candidate in (base.with_suffix(".py"), base / "__init__.py"):
        if candidate.is_file():
            return candidate
    return None


def _package_of(path: Path) -> str:
    """Dotted package that ``path`` (a file under SOLVER_ROOT) belongs to."""
    relative = path.parent.relative_to(SOLVER_ROOT.parent)
    return ".".join(relative.parts)


@cache
def _imports(path: Path) -> frozenset[Path]:
    """Files of the solver modules that ``path`` imports (directly)."""
    found: set[Path | None] = set()
    for node in ast.walk(ast.parse(path.read_text(encoding="utf-8"))):
        if isinstance(node, ast.Import):
            found.update(_module_file(alias.name) for alias in node.names)
        elif isinstance(node, ast.ImportFrom):
            package = _package_of(path).split(".")
            base = ".".join(package[:len(package) - node.level + 1]) if node.level else ""
            module = ".".join(p for p in (base, node.module or "") if p)
            for alias in node.names:  # a submodule, else a name defined in the package
                found.add(_module_file(f"{module}.{alias.name}") or _module_file(module))
    return frozenset(f for f in found if f is not None)


def closure(path: Path) -> list[Path]:
    """``path`` and every solver module it imports, transitively, sorted."""
    seen: set[Path] = set()
    todo = [path.resolve()]
    while todo:
        current = todo.pop()
        if current not in seen:
            seen.add(current)
            todo.extend(_imports(current) - seen)
    return sorted(seen)


def dependency_stamp(py_file: str) -> str:
    """SHA-256 over the relative paths and contents of ``closure(py_file)``."""
    digest = hashlib.sha256()
    for path in closure(Path(py_file)):
        digest.update(str(path.relative_to(SOLVER_ROOT)).encode())
        digest.update(hashlib.sha256(path.read_bytes()).digest())
    return digest.hexdigest()


def _in_solver(py_file: str) -> bool:
    return Path(py_file).resolve().is_relative_to(SOLVER_ROOT)


class _SolverKernels:
    """Locator mixin: only kernels defined under ``solver/``, stamped with
    :func:`dependency_stamp` of their file."""

    _py_file: str

    def get_source_stamp(self) -> str:
        return dependency_stamp(self._py_file)

    @classmethod
    def from_function(cls, py_func: Any, py_file: str) -> Any:
        if not _in_solver(py_file):
            return None
        return super().from_function(py_func, py_file)  # type: ignore[misc]  # numba's cache base class is untyped to mypy


class SolverUserProvidedLocator(_SolverKernels, caching.UserProvidedCacheLocator):
    """``NUMBA_CACHE_DIR`` set: numba's own directory layout, the dependency stamp."""


class SolverInTreeLocator(_SolverKernels, caching.InTreeCacheLocator):
    """The ``__pycache__`` next to the source (numba's default), the dependency stamp."""


def install() -> None:
    """Put the solver's locators first in numba's list (once)."""
    locators = caching.CacheImpl._locator_classes
    for locator in (SolverInTreeLocator, SolverUserProvidedLocator):
        if locator not in locators:
            locators.insert(0, locator)
