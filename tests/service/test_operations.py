"""Standard operations (issue 14, hole 9): the alembic CLI, raildyn db, migrations in the
wheel, the container's CPU quota, the Dockerfile and the compose layout."""

from __future__ import annotations

import os
import shutil
import subprocess
import sys
import sysconfig
from pathlib import Path

import pytest
import yaml
from sqlalchemy import inspect

from app.cpus import available_cpus, cgroup_cpu_quota
from app.db.engine import make_engine
from app.db.migrations import SCRIPTS

pytestmark = pytest.mark.timeout(300)

ROOT = Path(__file__).resolve().parents[2]
ALEMBIC = [sys.executable, "-m", "alembic"]


def _run(args: list[str], *, cwd: Path = ROOT, env: dict[str, str] | None = None
         ) -> subprocess.CompletedProcess:
    done = subprocess.run(args, cwd=cwd, capture_output=True, text=True, timeout=240,
                          env={**os.environ, **(env or {})})
    assert done.returncode == 0, f"{args}:\n{done.stdout}\n{done.stderr}"
    return done


def _tables(url: str) -> set[str]:
    engine = make_engine(url)
    try:
        with engine.connect() as connection:
            return set(inspect(connection).get_table_names())
    finally:
        engine.dispose()


def test_plain_alembic_cli_uses_raildyn_database_url(tmp_path):
    """``alembic upgrade head`` / ``current`` / ``downgrade`` failed with KeyError 'connection'."""
    env = {"RAILDYN_DATABASE_URL": f"sqlite:///{tmp_path / 'cli.db'}"}
    _run([*ALEMBIC, "upgrade", "head"], env=env)
    assert "jobs" in _tables(env["RAILDYN_DATABASE_URL"])
    assert "(head)" in _run([*ALEMBIC, "current"], env=env).stdout
    _run([*ALEMBIC, "downgrade", "base"], env=env)
    assert _tables(env["RAILDYN_DATABASE_URL"]) <= {"alembic_version"}


def test_alembic_autogenerate_finds_no_difference_on_a_migrated_database(tmp_path):
    """``alembic revision --autogenerate`` runs (on a copy of the scripts: the tree stays
    clean) and, the migrations matching the ORM, writes an empty revision."""
    scripts = tmp_path / "scripts"
    shutil.copytree(SCRIPTS, scripts, ignore=shutil.ignore_patterns("__pycache__"))
    ini = tmp_path / "alembic.ini"
    ini.write_text(f"[alembic]\nscript_location = {scripts}\n")
    env = {"RAILDYN_DATABASE_URL": f"sqlite:///{tmp_path / 'auto.db'}"}
    _run([*ALEMBIC, "-c", str(ini), "upgrade", "head"], env=env)
    _run([*ALEMBIC, "-c", str(ini), "revision", "--autogenerate", "-m", "probe"], env=env)
    (generated,) = (scripts / "versions").glob("*probe.py")
    upgrade_body = generated.read_text().split("def upgrade()")[1].split("def downgrade()")[0]
    assert "op." not in upgrade_body, upgrade_body


def test_raildyn_db_downgrade_and_current(tmp_path):
    url = f"sqlite:///{tmp_path / 'db.db'}"
    cli = [sys.executable, "-m", "app.cli", "db"]
    assert "base (no tables)" in _run([*cli, "current", "--database-url", url]).stdout
    _run([*cli, "upgrade", "--database-url", url])
    assert "jobs" in _tables(url)
    head = _run([*cli, "current", "--database-url", url]).stdout
    one_back = _run([*cli, "downgrade", "-1", "--database-url", url]).stdout  # relative
    assert "is at revision" in one_back and one_back != head
    out = _run([*cli, "downgrade", "base", "--database-url", url]).stdout  # alembic's form
    assert "base (no tables)" in out and "jobs" not in _tables(url)
    refused = subprocess.run([*cli, "upgrade", "base", "--database-url", url],
                             cwd=ROOT, capture_output=True, text=True)
    assert refused.returncode == 2 and "downgrade" in refused.stderr
    for command in ("upgrade", "downgrade"):
        unknown = subprocess.run([*cli, command, "nonsense", "--database-url", url],
                                 cwd=ROOT, capture_output=True, text=True)
        assert unknown.returncode == 2 and unknown.stderr.strip().splitlines() == [
            f"raildyn db {command}: Can't locate revision identified by 'nonsense'"]


@pytest.mark.slow
def test_the_built_wheel_migrates_a_fresh_database(tmp_path):
    """A non-editable install carries its migrations (they used to live outside the package).
    The wheel goes into a fresh venv with --no-deps; the dependencies come from this
    interpreter's site-packages (a .pth line), so nothing is downloaded but the build backend."""
    source = tmp_path / "source"
    source.mkdir()
    for name in ("pyproject.toml", "README.md", "alembic.ini"):
        shutil.copy(ROOT / name, source / name)
    for package in ("app", "solver"):
        shutil.copytree(ROOT / package, source / package,
                        ignore=shutil.ignore_patterns("__pycache__"))
    wheels = tmp_path / "wheels"
    _run([sys.executable, "-m", "pip", "wheel", "--no-deps", "-q", "-w", str(wheels), "."],
         cwd=source)
    (wheel,) = wheels.glob("raildyn-*.whl")
    venv = tmp_path / "venv"
    _run([sys.executable, "-m", "venv", "--without-pip", str(venv)])
    python = venv / "bin" / "python"
    site = Path(_run([str(python), "-c", "import sysconfig; print(sysconfig.get_paths()"
                                         "['purelib'])"]).stdout.strip())
    (site / "zz_dependencies.pth").write_text(sysconfig.get_paths()["purelib"] + "\n")
    _run([sys.executable, "-m", "pip", "--python", str(python), "install", "--no-deps", "-q",
          str(wheel)])
    elsewhere = tmp_path / "elsewhere"  # not the repository: nothing of it on sys.path
    elsewhere.mkdir()
    location = _run([str(python), "-c", "import app; print(app.__file__)"], cwd=elsewhere)
    assert location.stdout.startswith(str(site)), location.stdout
    url = f"sqlite:///{tmp_path / 'fresh.db'}"
    _run([str(venv / "bin" / "raildyn"), "db", "upgrade", "--database-url", url], cwd=elsewhere)
    assert {"analyses", "studies", "jobs", "workers"} <= _tables(url)


@pytest.mark.parametrize(("files", "quota", "cpus"), [
    ({"cpu.max": "200000 100000\n"}, 2.0, 2),
    ({"cpu.max": "150000 100000\n"}, 1.5, 2),
    ({"cpu.max": "50000 100000\n"}, 0.5, 1),
    ({"cpu.max": "max 100000\n"}, None, None),
    ({"cpu/cpu.cfs_quota_us": "100000\n", "cpu/cpu.cfs_period_us": "100000\n"}, 1.0, 1),
    ({"cpu/cpu.cfs_quota_us": "-1\n", "cpu/cpu.cfs_period_us": "100000\n"}, None, None),
    ({}, None, None),
])
def test_worker_count_follows_the_cgroup_cpu_quota(tmp_path, files, quota, cpus):
    for name, text in files.items():
        (tmp_path / name).parent.mkdir(parents=True, exist_ok=True)
        (tmp_path / name).write_text(text)
    cores = len(os.sched_getaffinity(0))
    assert cgroup_cpu_quota(tmp_path) == quota
    assert available_cpus(tmp_path) == (min(cpus, cores) if cpus else cores)


def _dockerfile() -> list[str]:
    return [line.strip() for line in (ROOT / "Dockerfile").read_text().splitlines()
            if line.strip() and not line.startswith("#")]


def test_dockerfile_layers_user_healthcheck_and_no_test_extras():
    lines = _dockerfile()
    copies = [i for i, line in enumerate(lines) if line.startswith("COPY")]
    dependencies = next(i for i, line in enumerate(lines) if "pip install -r" in line)
    assert lines[copies[0]] == "COPY pyproject.toml ./" and copies[0] < dependencies
    assert all(i > dependencies for i in copies[1:]), "source is copied after dependencies"
    user = next(line for line in lines if line.startswith("USER"))
    assert user.split()[1] not in ("root", "0")
    healthcheck = " ".join(lines[i] + lines[i + 1] for i, line in enumerate(lines)
                           if line.startswith("HEALTHCHECK"))
    assert "/ready" in healthcheck
    assert "[test]" not in (ROOT / "Dockerfile").read_text()
    ignored = (ROOT / ".dockerignore").read_text().split()
    assert {".venv", ".git", "tests"} <= set(ignored)


def test_compose_file_runs_postgres_an_api_and_two_workers_with_real_commands():
    compose = yaml.safe_load((ROOT / "docker-compose.yml").read_text())
    services = compose["services"]
    assert services["postgres"]["image"].startswith("postgres")
    commands = {name: s["command"] for name, s in services.items() if "command" in s}
    workers = [name for name, command in commands.items() if command[1] == "worker"]
    assert len(workers) == 2 and commands["api"][1] == "serve"
    for name, command in commands.items():
        assert command[0] == "raildyn"
        options = [arg for arg in command if arg.startswith("--")]
        help_text = _run([sys.executable, "-m", "app.cli", *command[1:2 if command[1] != "db"
                                                                   else 3], "--help"]).stdout
        assert all(option in help_text for option in options), (name, options)
        url = services[name]["environment"]["RAILDYN_DATABASE_URL"]
        assert url.startswith("postgresql+psycopg://") and "@postgres:" in url
