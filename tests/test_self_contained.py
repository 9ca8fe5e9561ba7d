"""The repository cites only itself (issue 30): no tracked file refers to the project's
working notes outside it (the product brief, the style notes, a shared folder, the machine's
work tree); its own reference for conventions is docs/conventions.md."""

from __future__ import annotations

import re
import subprocess
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[1]
OUTSIDE = re.compile("|".join(re.escape(word) for word in (
    "shared" + "/", "BRIEF" + ".md", "STYLE" + ".md", "/work" + "/")))
"""Spelled in pieces so that this file does not match itself."""


def tracked_files() -> list[Path]:
    listing = subprocess.run(["git", "ls-files", "-z"], cwd=ROOT, capture_output=True)
    if listing.returncode != 0:
        pytest.skip("not a git checkout (the tracked files are unknown)")
    return [ROOT / name for name in listing.stdout.decode().split("\0") if name]


def test_no_tracked_file_refers_outside_the_repository():
    hits = []
    for path in tracked_files():
        try:
            text = path.read_text(encoding="utf-8")
        except (UnicodeDecodeError, FileNotFoundError, IsADirectoryError):
            continue  # binary data, or deleted in the work tree
        hits += [f"{path.relative_to(ROOT)}:{n}: {line.strip()[:80]}"
                 for n, line in enumerate(text.splitlines(), start=1) if OUTSIDE.search(line)]
    assert hits == []


def test_the_conventions_are_documented_in_the_repository():
    text = (ROOT / "docs" / "conventions.md").read_text()
    for rule in ("D = 2·asin(50 ft / R)", "positive towards the left (outer) rail",
                 "counter-clockwise seen from above", "half of Kalker", "per element",
                 "sin φ = h / 2b0"):
        assert rule in text, rule


def test_every_type_ignore_names_its_code_and_its_reason():
    """``# type: ignore[code]  # why`` (pyproject's numba override covers the pure kernel
    modules, so their untyped kernels need none)."""
    pragma = re.compile(r"type: " + r"ignore")
    reasoned = re.compile(r"type: " + r"ignore\[[a-z-]+(, ?[a-z-]+)*\]  # \S")
    bare = [f"{path.relative_to(ROOT)}:{n}" for path in tracked_files() if path.suffix == ".py"
            for n, line in enumerate(path.read_text(encoding="utf-8").splitlines(), start=1)
            if pragma.search(line) and not reasoned.search(line)]
    assert bare == []
