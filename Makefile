# raildyn developer commands. `make serve` and `make test` are the README's two commands.
VENV   ?= .venv
PYTHON ?= python3
PY     := $(VENV)/bin/python

.PHONY: setup serve lint test test-fast bench typescript

setup: $(VENV)/.installed

$(VENV)/.installed: pyproject.toml
	$(PYTHON) -m venv $(VENV)
	$(PY) -m pip install -q --upgrade pip
	$(PY) -m pip install -q -e '.[test]'
	$(PY) -m solver.warmup
	touch $@

serve: setup
	$(VENV)/bin/raildyn serve

# Lint and type policy (pyproject.toml: [tool.ruff], [tool.mypy]); part of `make test`.
lint: setup
	$(VENV)/bin/ruff check .
	$(VENV)/bin/mypy solver app

# Both use every core (pytest-xdist); --dist loadfile keeps a test file on one worker, so the
# module-scoped live servers start once per file.
test: setup lint typescript
	$(PY) -m pytest -q -n auto --dist loadfile --durations=15

# The TypeScript contract check's tools (tests/service/test_typescript.py), pinned by
# tests/typescript/package-lock.json; without npm the check skips (it fails under CI=true).
TS_TOOLS := tests/typescript/node_modules/.package-lock.json
typescript:
	@if command -v npm >/dev/null; then $(MAKE) --no-print-directory $(TS_TOOLS); fi

$(TS_TOOLS): tests/typescript/package-lock.json
	cd tests/typescript && npm ci --no-audit --no-fund

# The unmarked tests only (no slow, no postgres): the quick loop while editing.
test-fast: setup
	$(PY) -m pytest -q -n auto --dist loadfile -m "not slow and not postgres"

bench: setup
	$(PY) -m benchmarks
