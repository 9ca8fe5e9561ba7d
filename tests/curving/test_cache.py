"""The curving kernel's numba cache is keyed on stable values: a fresh process loads it.

Before the fix the creep law was an argument of ``_patches``; numba types a dispatcher
argument by its address, so every process missed the cache, recompiled (~5 s) and added a
cache file (issue 10, fix c).
"""

import json
import os
import shutil
import subprocess
import sys
from pathlib import Path

import pytest
from numba.core import caching

pytestmark = pytest.mark.slow

PROBE = """
import json
from solver import curving, presets
from solver.curving.contact import _patches
from solver.curving.truck_kernel import newton, truck_residual
from solver.curving.wheelset import _outputs
curving.analyze(presets.load("mit-conventional-new"), degree_of_curve=5)
# the kernels curving calls from Python (_jacobian is compiled into newton)
kernels = (_patches, _outputs, newton, truck_residual)
print(json.dumps({"hits": sum(sum(k.stats.cache_hits.values()) for k in kernels),
                  "misses": sum(sum(k.stats.cache_misses.values()) for k in kernels)}))
"""


def _run(cache_dir: Path) -> dict:
    env = {**os.environ, "NUMBA_CACHE_DIR": str(cache_dir), "PYTHONPATH": os.getcwd()}
    out = subprocess.run([sys.executable, "-c", PROBE], env=env, capture_output=True,
                         text=True, check=True, timeout=300)
    return json.loads(out.stdout.strip().splitlines()[-1])


def _cache_files(cache_dir: Path) -> set[str]:
    return {p.name for p in cache_dir.rglob("*") if p.is_file()}


SOLVER = Path(__file__).resolve().parents[2] / "solver"


def _seed_from_the_tree(cache_dir: Path) -> None:
    """Copy the in-tree numba cache of solver/ (``__pycache__`` beside the sources, written
    by other processes: ``make test``'s warm-up, earlier runs) into ``cache_dir`` in the
    layout of ``NUMBA_CACHE_DIR`` (numba's ``<dir>_<sha1 of its path>`` per source dir)."""
    for cached in SOLVER.rglob("__pycache__/*.nb[ci]"):
        sources = cached.parent.parent / "any.py"
        target = cache_dir / caching._CacheLocator.get_suitable_cache_subpath(str(sources))
        target.mkdir(parents=True, exist_ok=True)
        shutil.copy2(cached, target / cached.name)


def test_a_fresh_process_loads_the_kernel_from_the_cache(tmp_path):
    """A process loads the four kernels from a cache that other processes wrote: the tree's,
    copied into an empty cache directory; what it lacks (a checkout without the warm-up)
    the first probe compiles, ~40 s. The second probe must hit all four (with the creep law
    an argument of ``_patches`` every process missed) and write nothing."""
    _seed_from_the_tree(tmp_path)
    first = _run(tmp_path)
    files = _cache_files(tmp_path)
    assert first["hits"] + first["misses"] >= 4 and files
    second = _run(tmp_path)
    assert second == {"hits": 4, "misses": 0}
    assert _cache_files(tmp_path) == files


EDITED_CALLEE_PROBE = """
import json
from solver import presets
from solver.nonlinear import parameters as P
from solver.nonlinear.contact import wheelset_contact
p = P.pack(presets.load("indian-freight-empty"), 40.0)
wheelset_contact(0.001, 0.0, 0.0, 0.0, 0.0, 0.0, 0, 0, p)
stats = wheelset_contact.stats
print(json.dumps({"hits": sum(stats.cache_hits.values()),
                  "misses": sum(stats.cache_misses.values())}))
"""


def _run_copy(root: Path) -> dict:
    """The probe against the copy of the package in ``root`` (its own in-tree cache)."""
    env = {k: v for k, v in os.environ.items() if k not in ("NUMBA_CACHE_DIR", "PYTHONPATH")}
    out = subprocess.run([sys.executable, "-c", EDITED_CALLEE_PROBE], cwd=root, env=env,
                         capture_output=True, text=True, check=True, timeout=300)
    return json.loads(out.stdout.strip().splitlines()[-1])


def test_an_edit_of_a_module_the_kernel_compiles_in_recompiles_it(tmp_path):
    """``wheelset_contact`` (solver/nonlinear/contact.py) compiles in the creep law of
    solver/creep/heuristic.py. numba stamps a cache with the defining file only, so an edit
    of the creep law left the stale machine code in use; the solver's locator stamps it with
    every solver module it imports (solver.compiled_cache). The copy keeps the tree's
    ``__pycache__``, so the first probe loads the kernel the tree compiled (or compiles it,
    if the tree lacks it); only the edit needs a compilation."""
    shutil.copytree(SOLVER, tmp_path / "solver")
    _run_copy(tmp_path)
    assert _run_copy(tmp_path) == {"hits": 1, "misses": 0}
    index_files = sorted(tmp_path.rglob("contact.wheelset_contact-*.nbi"))
    callee = tmp_path / "solver" / "creep" / "heuristic.py"
    callee.write_text(callee.read_text() + "\n# an edit\n")
    assert _run_copy(tmp_path) == {"hits": 0, "misses": 1}
    assert sorted(tmp_path.rglob("contact.wheelset_contact-*.nbi")) == index_files
    assert _run_copy(tmp_path) == {"hits": 1, "misses": 0}


def test_the_stamp_covers_the_modules_a_kernel_imports_and_no_others():
    from solver import compiled_cache

    root = compiled_cache.SOLVER_ROOT
    names = {str(p.relative_to(root)) for p in compiled_cache.closure(
        root / "curving" / "wheelset.py")}
    assert {"curving/wheelset.py", "curving/tangents.py", "creep/heuristic.py"} <= names
    assert "spec/freight.py" not in names and "nonlinear/model.py" not in names
