"""``raildyn study FILE [--out DIR]``: run a study locally, without a server.

FILE holds the body of ``POST /studies`` (JSON), resolved by ``app.studies.service.resolve``
as the endpoint resolves it. The points are evaluated by the same ``solver.studies.evaluate``
the workers run, in chunks (memory of the batched search), with a progress bar that moves
with every finished point and shows points/s and the time left; the results are written as
results.json (SI), results.csv (headers ``field [unit]`` in the chosen units) and the
study's plots, into ``--out`` or else a new temporary directory (named in the last line,
never the working directory); the table is printed in the chosen units too.
"""

from __future__ import annotations

import json
import tempfile
from pathlib import Path
from typing import TYPE_CHECKING, Annotated, Any

import typer

from app.cli.choices import Units

if TYPE_CHECKING:
    from rich.progress import Progress, Task

    from app.studies.service import ResolvedStudy

CHUNK = 500
"""Points per batched solver call (as a worker's chunk)."""
PRINTED_ROWS = 40
"""Rows of the results table printed (all of them are in results.csv)."""


def study(
    file: Annotated[Path, typer.Argument(help="Study file: the JSON body of POST /studies")],
    out: Annotated[Path | None, typer.Option(
        help="Directory for results and plots (default: a new temporary directory)")] = None,
    units: Annotated[Units, typer.Option(help="Units of the CSV table and plots")] = Units.si,
) -> None:
    """Run a parameter study locally and write its table and plots."""
    from app.plots.render import render
    from app.plots.study import Field, study_plots
    from app.studies.service import csv_table, table_kind
    from solver.studies import CURVE_FIELDS, TARGET_FIELD, evaluate

    resolved = _load(file)
    kind, axes, total, options = resolved.kind, resolved.axes, resolved.total, resolved.options
    rows: list[dict[str, Any]] = []
    with _progress() as progress:
        task = progress.add_task(f"{kind} study", total=total)
        for start in range(0, total, CHUNK):
            points = resolved.points(start, min(start + CHUNK, total))
            tick = lambda done: progress.update(task, advance=done)  # noqa: E731
            for k, row in enumerate(evaluate(kind, resolved.base, points, options, tick)):
                rows.append({"index": start + k, **row})
    out = Path(tempfile.mkdtemp(prefix="raildyn-study-")) if out is None else out
    out.mkdir(parents=True, exist_ok=True)
    (out / "results.json").write_text(json.dumps(
        {"kind": kind, "axes": [a.model_dump() for a in axes], "results": rows}, indent=1))
    solved = None if options.solve_for is None else (options.solve_for.field,
                                                     options.solve_for.unit or "1")
    table = csv_table(table_kind(kind, options), axes, rows, units.value, solved)
    (out / "results.csv").write_text(table)
    _print_rows(table)
    fields = [Field(a.field, a.unit) for a in axes]
    plots = study_plots(kind, fields, rows, units.value, frozenset(CURVE_FIELDS), TARGET_FIELD)
    for name, plot in plots.items():
        (out / f"{name}.png").write_bytes(render(plot.draw(), "png"))
    failed = sum(r["error"] is not None for r in rows)
    typer.echo(f"{total} points, {failed} failed; results in {out}")


def _print_rows(table: str) -> None:
    """The first :data:`PRINTED_ROWS` rows of the results CSV as a table (its headers carry
    the units)."""
    import csv
    import io

    from rich.console import Console
    from rich.markup import escape
    from rich.table import Table

    header, *rows = list(csv.reader(io.StringIO(table)))
    shown = Table(*(escape(h) for h in header))
    for row in rows[:PRINTED_ROWS]:
        shown.add_row(*(escape(_short(cell)) for cell in row))
    Console().print(shown)
    if len(rows) > PRINTED_ROWS:
        typer.echo(f"... {len(rows) - PRINTED_ROWS} more rows in results.csv")


def _short(cell: str) -> str:
    """A CSV number with 4 significant digits (text unchanged)."""
    try:
        return format(float(cell), ".4g")
    except ValueError:
        return cell


def _progress() -> Progress:
    """A rich progress bar: bar, done/total points, points/s, elapsed and time left."""
    from rich.progress import (
        BarColumn,
        MofNCompleteColumn,
        Progress,
        ProgressColumn,
        TextColumn,
        TimeElapsedColumn,
        TimeRemainingColumn,
    )
    from rich.text import Text

    class Rate(ProgressColumn):
        """Points finished per second of wall time since the start."""

        def render(self, task: Task) -> Text:
            elapsed = task.finished_time if task.finished else task.elapsed
            if not elapsed or not task.completed:
                return Text("- points/s")
            return Text(f"{task.completed / elapsed:.3g} points/s")

    return Progress(TextColumn("{task.description}"), BarColumn(), MofNCompleteColumn(),
                    Rate(), TimeElapsedColumn(), TextColumn("left"), TimeRemainingColumn())


def _load(file: Path) -> ResolvedStudy:
    """The study file resolved by the service function behind POST /studies."""
    from pydantic import ValidationError

    from app.errors import InvalidInput
    from app.studies.schemas import StudyRequest
    from app.studies.service import resolve
    from solver.spec import SpecError

    try:
        return resolve(StudyRequest.model_validate(json.loads(file.read_text())))
    except (OSError, json.JSONDecodeError) as exc:
        raise typer.BadParameter(f"cannot read {file}: {exc}") from None
    except ValidationError as exc:
        raise typer.BadParameter(str(exc), param_hint="FILE") from None
    except (InvalidInput, SpecError) as exc:
        raise typer.BadParameter(str(exc), param_hint="FILE") from None
