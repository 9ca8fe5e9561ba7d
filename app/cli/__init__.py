"""The ``raildyn`` command line (typer). Each command group lives in its own module."""

from __future__ import annotations

import typer

from app.cli import cluster, contact, curving, db, hunting, presets, serve, stability, study, worker

cli = typer.Typer(help="raildyn: rail-vehicle hunting stability and curving.", no_args_is_help=True)
cli.add_typer(presets.cli, name="presets")
cli.command("stability")(stability.stability)
cli.command("curving")(curving.curving_command)
cli.command("contact")(contact.contact)
cli.command("conicity")(contact.conicity)
cli.command("hunting")(hunting.hunting)
cli.command("study")(study.study)
cli.add_typer(db.cli, name="db")
cli.command("serve")(serve.serve)
cli.command("worker")(worker.worker)
cli.add_typer(cluster.cli, name="cluster")


def main() -> None:
    """Console-script entry point."""
    cli()
