"""Changing a family of the registry in a test (``monkeypatch.setitem(FAMILIES, kind,
changed(FAMILIES[kind], ...))``): the way the tests take an analysis or a backend away to
see how a family without it is refused."""

from __future__ import annotations

from dataclasses import replace
from typing import Any

from solver.families import Family


def changed(family: Family, name: str | None = None, **changes: Any) -> Family:
    """``family`` with its configuration ``name`` (None: the first) changed."""
    target = family.configuration(name)
    return replace(family, configurations=tuple(
        replace(c, **changes) if c is target else c for c in family.configurations))
