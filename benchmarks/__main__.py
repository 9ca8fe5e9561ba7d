"""Run every benchmark module (or those named on the command line) and print the figures.

``python -m benchmarks [stability contact ...]``; each row has the case, the median time,
the target and the machine/date it was measured on. A module that raises is reported (its
traceback on stderr, an ``error`` row on stdout) and the next one runs; the exit status is
1 if any module failed. Each module's wall time is its last row (``module_s``).
"""

from __future__ import annotations

import importlib
import json
import pkgutil
import sys
import time
import traceback

import benchmarks
from benchmarks.timing import machine

NOT_MODULES = ("timing",)
"""Helpers of the benchmarks, not benchmarks."""


def run_module(name: str) -> bool:
    """Print the rows of ``benchmarks.<name>`` and its wall time; False if it raised."""
    start = time.perf_counter()
    try:
        for row in importlib.import_module(f"benchmarks.{name}").run():
            print(json.dumps({"module": name, **row}), flush=True)
    except Exception as exc:  # reported and counted: the other modules still run
        traceback.print_exc()
        print(json.dumps({"module": name, "error": f"{type(exc).__name__}: {exc}",
                          "module_s": time.perf_counter() - start}), flush=True)
        return False
    print(json.dumps({"module": name, "module_s": time.perf_counter() - start}), flush=True)
    return True


def main(names: list[str]) -> int:
    modules = names or sorted(m.name for m in pkgutil.iter_modules(benchmarks.__path__)
                              if m.name not in NOT_MODULES and not m.name.startswith("_"))
    print(json.dumps(machine()), flush=True)
    start = time.perf_counter()
    failed = [name for name in modules if not run_module(name)]
    print(json.dumps({"modules": len(modules), "failed": failed,
                      "total_s": time.perf_counter() - start}), flush=True)
    return 1 if failed else 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
