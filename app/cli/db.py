"""``raildyn db upgrade [REVISION]``, ``raildyn db downgrade REVISION``, ``raildyn db current``:
the Alembic migrations of the service database, with the revision given positionally as
alembic takes it (``head``, an id, ``base``, ``-1``)."""

from __future__ import annotations

from collections.abc import Callable

import typer

from app.cli.worker import settings_for

cli = typer.Typer(help="Service database.", no_args_is_help=True)

DATABASE_URL = typer.Option(None, "--database-url",
                            help="Database (default: RAILDYN_DATABASE_URL or "
                                 "sqlite:///./raildyn.db).")
RELATIVE = {"ignore_unknown_options": True}
"""Let a relative revision such as ``-1`` through as the argument (alembic's form)."""


def _report(database_url: str) -> None:
    from app.db import migrations
    from app.db.engine import shown_url

    revision = migrations.current(database_url) or "base (no tables)"
    typer.echo(f"database at {shown_url(database_url)} is at revision {revision}")


def _migrate(command: str, step: Callable[[str, str], None], database_url: str | None,
             revision: str) -> None:
    """Run ``step(url, revision)``; a refused or unknown revision is one line on stderr and
    exit status 2."""
    from alembic.util import CommandError

    settings = settings_for(database_url)
    try:
        step(settings.database_url, revision)
    except (ValueError, CommandError) as exc:
        typer.echo(f"raildyn db {command}: {exc}", err=True)
        raise typer.Exit(2) from None
    _report(settings.database_url)


@cli.command("upgrade", context_settings=RELATIVE)
def upgrade(revision: str = typer.Argument("head", help="Target revision: head, an id or +1."),
            database_url: str | None = DATABASE_URL) -> None:
    """Migrate the database to the newest schema (creates it on first use)."""
    from app.db import migrations

    _migrate("upgrade", migrations.upgrade, database_url, revision)


@cli.command("downgrade", context_settings=RELATIVE)
def downgrade(revision: str = typer.Argument(..., help="Target revision: an id, -1 (one step) "
                                                       "or base (drop every table)."),
              database_url: str | None = DATABASE_URL) -> None:
    """Take the database back to an older schema (data in dropped tables is lost)."""
    from app.db import migrations

    _migrate("downgrade", migrations.downgrade, database_url, revision)


@cli.command("current")
def current(database_url: str | None = DATABASE_URL) -> None:
    """Print the database's schema revision."""
    _report(settings_for(database_url).database_url)
