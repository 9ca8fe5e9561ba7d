"""The curving kernel's numba cache is keyed on stable values: a fresh process loads it.

Before the fix the creep law was an argument of ``_patches``; numba types a dispatcher
argument by its address, so every process missed the cache, recompiled (~5 s) and added a
cache file (issue 10, fix c).
"""

import json
import os
import subprocess
import sys
from pathlib import Path

import pytest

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


def test_a_fresh_process_loads_the_kernel_from_the_cache(tmp_path):
    first = _run(tmp_path)
    files = _cache_files(tmp_path)
    assert first["misses"] >= 4 and files
    second = _run(tmp_path)
    assert second == {"hits": 4, "misses": 0}
    assert _cache_files(tmp_path) == files
