# raildyn developer commands. `make serve` and `make test` are the README's two commands.
VENV   ?= .venv
PYTHON ?= python3
PY     := $(VENV)/bin/python
PORT   ?= 8000
PIPLOG := $(VENV)/pip.log

.PHONY: setup warmup serve lint test test-fast bench clean typescript

setup: $(VENV)/.installed

# The installer's output goes to $(PIPLOG) (its tail is shown if it fails), so that serve's URL
# line is not buried under it. The dependencies are installed by uv (pip-installed into the venv
# first: it resolves and downloads in parallel, ≈ 12 s from a cold cache against pip's ≈ 66 s,
# docs/benchmarks.md); where uv cannot be installed, pip does the same install. `make serve`
# installs the runtime dependencies only; the test tools (pytest, playwright, ruff, mypy, ...)
# come with the first lint, test or test-fast. The numba kernels compile later: in the
# background under `make serve`, beside ruff and mypy under `make test`, or by `make warmup`.
INSTALL = { $(VENV)/bin/uv pip install --python $(PY) -q $(1) || $(PY) -m pip install -q $(1); }
$(VENV)/.installed: pyproject.toml
	@echo "setup: installing raildyn and its dependencies into $(VENV) (log: $(PIPLOG))"
	@$(PYTHON) -m venv $(VENV)
	@{ $(PY) -m pip install -q uv || true; } > $(PIPLOG) 2>&1
	@$(call INSTALL,-e .) >> $(PIPLOG) 2>&1 || { tail -n 30 $(PIPLOG); exit 1; }
	@touch $@
	@echo "setup: done"

$(VENV)/.test-installed: $(VENV)/.installed
	@echo "setup: installing the test tools (log: $(PIPLOG))"
	@$(call INSTALL,-e '.[test]') >> $(PIPLOG) 2>&1 || { tail -n 30 $(PIPLOG); exit 1; }
	@touch $@

# Compile every numba kernel into its disk cache (__pycache__ beside the sources).
warmup: setup
	$(PY) -m solver.warmup

# The API answers at once; the kernels compile in a background process (one line per family).
serve: setup
	@$(VENV)/bin/raildyn serve --port $(PORT)

# Lint and type policy (pyproject.toml: [tool.ruff], [tool.mypy]); part of `make test`.
lint: $(VENV)/.test-installed
	$(VENV)/bin/ruff check .
	$(VENV)/bin/mypy solver app

# The warm-up compiles the kernels once, one process per kernel family (solver/warmup.py's
# FAMILIES: curving and the wagon share no kernel), beside ruff and mypy: the three share the
# two cores, where the families one after the other on one core (≈ 103 s on the idle CI
# machine, lint ≈ 40 s) left the other core idle after lint (else both pytest workers compile
# the same kernels at once). pytest-xdist on every core;
# --dist loadfile keeps a test file on one worker, so the module-scoped live servers start
# once per file; --no-loadscope-reorder hands the files out in collection order, which
# tests/conftest.py starts with the longest (xdist's default, most tests first, started the
# ~390-s one-test file last).
# One pytest worker per core (PYTEST_WORKERS=N to try others). About a third of the suite's
# worker time waits on live servers, worker processes and CLI subprocesses, but two workers
# per core were slower on the idle 2-core machine (pytest 1434 s against 1131 s): the
# 190-s-CPU body-hunting file, started first, then shared its core and took 662 s of wall
# (docs/benchmarks.md, "Test suite budget").
PYTEST_WORKERS ?= auto
test: $(VENV)/.test-installed typescript
	@families=$$($(PY) -c 'from solver.warmup import FAMILIES; print(*FAMILIES)') || exit 1; \
	pids=; for family in $$families; do \
	  $(PY) -m solver.warmup $$family > $(VENV)/warmup-$$family.log 2>&1 & pids="$$pids $$!"; \
	done; \
	$(MAKE) --no-print-directory lint; lint=$$?; \
	for pid in $$pids; do wait $$pid || { cat $(VENV)/warmup-*.log; exit 1; }; done; \
	for family in $$families; do grep -h "kernels ready" $(VENV)/warmup-$$family.log; done; \
	test $$lint -eq 0
	$(PY) -m pytest -q -n $(PYTEST_WORKERS) --dist loadfile --no-loadscope-reorder --durations=15

# The TypeScript contract check's tools (tests/service/test_typescript.py), pinned by
# tests/typescript/package-lock.json; without npm the check skips (it fails under CI=true).
TS_TOOLS := tests/typescript/node_modules/.package-lock.json
typescript:
	@if command -v npm >/dev/null; then $(MAKE) --no-print-directory $(TS_TOOLS); fi

$(TS_TOOLS): tests/typescript/package-lock.json
	cd tests/typescript && npm ci --no-audit --no-fund

# The unmarked tests only (no slow, no postgres): the quick loop while editing.
test-fast: $(VENV)/.test-installed
	$(PY) -m pytest -q -n $(PYTEST_WORKERS) --dist loadfile --no-loadscope-reorder -m "not slow and not postgres"

# Every benchmark module in turn; a failing module is reported and the
# others still run (exit status 1 at the end if any failed).
bench: setup
	$(PY) -m benchmarks

# Build outputs and test/benchmark leftovers. numba's caches (__pycache__/*.nbi, *.nbc) are
# removed too: the next run compiles the kernels again (`make warmup`). The venv stays.
clean:
	rm -rf build/ dist/ *.egg-info .pytest_cache .hypothesis .benchmarks
	find . -path ./$(VENV) -prune -o -name __pycache__ -type d -prune -exec rm -rf {} +
