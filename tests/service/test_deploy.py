"""deploy/: the Slurm array script and the Kubernetes manifests, their commands run here.

No Slurm or Kubernetes runs on the development machine, so the tests run what the files
would run: the sbatch script itself (``raildyn`` on the PATH is this checkout's CLI) against a
real queue, and the manifests' container commands with the environment they declare."""

from __future__ import annotations

import os
import re
import signal
import subprocess
import sys
from pathlib import Path

import pytest
import yaml
from sqlalchemy import select

from app.db.engine import Database
from app.db.migrations import current
from app.db.tables import Job
from app.queue import jobs
from tests.service.harness import FAST_QUEUE_ENV, wait_until

pytestmark = [pytest.mark.slow, pytest.mark.timeout(240)]

ROOT = Path(__file__).resolve().parents[2]
SBATCH = ROOT / "deploy" / "slurm" / "raildyn-workers.sbatch"
MANIFESTS = ROOT / "deploy" / "kubernetes" / "raildyn.yaml"


@pytest.fixture
def path_with_raildyn(tmp_path: Path) -> str:
    """A PATH whose ``raildyn`` is this checkout's CLI (as the installed console script)."""
    bin_dir = tmp_path / "bin"
    bin_dir.mkdir()
    shim = bin_dir / "raildyn"
    shim.write_text(f'#!/bin/sh\ncd "{ROOT}" && exec "{sys.executable}" -m app.cli "$@"\n')
    shim.chmod(0o755)
    return f"{bin_dir}{os.pathsep}{os.environ['PATH']}"


def _noops(db: Database, count: int) -> list[int]:
    with db.write_session() as session:
        queued = [jobs.enqueue(session, "noop", max_attempts=3, timeout=60.0)
                  for _ in range(count)]
        session.flush()
        return [job.id for job in queued]


def _states(db: Database) -> list[tuple[str, int]]:
    with db.read_session() as session:
        return [(j.state, j.attempt) for j in session.scalars(select(Job).order_by(Job.id))]


def test_the_sbatch_script_drains_the_queue_and_exits_0(database_url, path_with_raildyn):
    script = SBATCH.read_text()
    walltime = re.search(r"^#SBATCH --time=(\d+):(\d\d):(\d\d)$", script, re.M)
    assert walltime is not None
    hours, minutes, seconds = map(int, walltime.groups())
    assert f"WALLTIME_SECONDS:-{hours * 3600 + minutes * 60 + seconds}}}" in script
    db = Database(database_url)
    _noops(db, 6)
    env = {**os.environ, **FAST_QUEUE_ENV, "PATH": path_with_raildyn,
           "RAILDYN_DATABASE_URL": database_url, "SLURM_CPUS_PER_TASK": "2",
           "SLURM_ARRAY_TASK_ID": "0", "RAILDYN_EXIT_WHEN_IDLE": "2"}
    run = subprocess.run(["bash", str(SBATCH)], env=env, capture_output=True, text=True,
                         timeout=180)
    states = _states(db)
    db.dispose()
    assert run.returncode == 0, run.stderr[-3000:]
    assert states == [(jobs.SUCCEEDED, 1)] * 6
    assert "--stop-claiming-after" in script and "claiming time is over" not in run.stderr


def _containers() -> dict[str, dict]:
    documents = list(yaml.safe_load_all(MANIFESTS.read_text()))
    kinds = {(d["kind"], d["metadata"]["name"]) for d in documents}
    assert {("Job", "raildyn-migrate"), ("Deployment", "raildyn-api"),
            ("Service", "raildyn-api"), ("Deployment", "raildyn-worker")} <= kinds
    return {d["metadata"]["name"]: d["spec"]["template"]["spec"]["containers"][0]
            for d in documents if d["kind"] in ("Job", "Deployment")}


def _env(container: dict, database_url: str) -> dict[str, str]:
    """The container's environment with its secrets filled in for this test."""
    secrets = {"database-url": database_url, "api-token": "a-test-token-of-32-characters-xx"}
    declared = {e["name"]: secrets[e["valueFrom"]["secretKeyRef"]["key"]]
                for e in container["env"]}
    assert declared["RAILDYN_DATABASE_URL"] == database_url
    return declared


def test_the_kubernetes_commands_migrate_serve_and_work(tmp_path, path_with_raildyn):
    containers = _containers()
    url = f"sqlite:///{tmp_path / 'raildyn.db'}"
    base = {**os.environ, **FAST_QUEUE_ENV, "PATH": path_with_raildyn}

    migrate = containers["raildyn-migrate"]
    subprocess.run(migrate["command"], env={**base, **_env(migrate, url)}, check=True,
                   timeout=120)
    assert current(url) is not None

    api = containers["raildyn-api"]
    assert api["ports"][0]["containerPort"] == int(
        api["command"][api["command"].index("--port") + 1])
    help_run = subprocess.run([*api["command"], "--help"], env={**base, **_env(api, url)},
                              capture_output=True, text=True, timeout=120)
    assert help_run.returncode == 0, help_run.stderr  # every option of the command exists

    worker = containers["raildyn-worker"]
    db = Database(url)
    _noops(db, 3)
    process = subprocess.Popen(worker["command"], env={**base, **_env(worker, url)},
                               stderr=subprocess.PIPE, text=True)
    try:
        wait_until(lambda: _states(db) == [(jobs.SUCCEEDED, 1)] * 3, 120, "the worker pod")
    finally:
        process.send_signal(signal.SIGTERM)  # what Kubernetes sends on scale-down
        status = process.wait(timeout=30)
        db.dispose()
    assert status == 0, process.stderr.read() if process.stderr else ""
