"""Command-line inputs shared by the analysis commands: spec sources and ``--set`` overrides."""

from __future__ import annotations

import json
import warnings
from pathlib import Path
from typing import TYPE_CHECKING, Any, cast

import typer

from solver import presets
from solver.families import DeprecatedKindWarning
from solver.spec import SpecError, SpecModel, spec_class

if TYPE_CHECKING:  # app.vehicles is the service's; the command line needs only the type
    from app.vehicles import Vehicle


def parse_assignments(assignments: list[str]) -> dict[str, Any]:
    """``["a.b=1 lbf/ft", ...]`` -> ``{"a.b": "1 lbf/ft"}``; a bare number becomes a float,
    a JSON object (``wheel_rail.geometry={"source": "profiles", ...}``) or ``null`` its
    value."""
    overrides: dict[str, Any] = {}
    for item in assignments:
        field, sep, value = item.partition("=")
        if not sep or not field.strip():
            raise typer.BadParameter(f"{item!r} is not FIELD=VALUE", param_hint="--set")
        overrides[field.strip()] = _number_or_text(value.strip())
    return overrides


def _number_or_text(value: str) -> Any:
    if value == "null" or value.startswith("{"):
        try:
            return json.loads(value)
        except json.JSONDecodeError as exc:
            raise typer.BadParameter(f"{value!r} is not JSON: {exc.msg}",
                                     param_hint="--set") from None
    try:
        return float(value)
    except ValueError:
        return value


def _parse_file(path: Path, data: dict[str, Any]) -> SpecModel:
    """The spec of a JSON file; a former kind (``solver.families.current_form``) is read
    in the new form with one line on stderr saying so."""
    with warnings.catch_warnings(record=True) as caught:
        warnings.simplefilter("always", DeprecatedKindWarning)
        spec = spec_class(data).parse(data)
    for warning in caught:
        if issubclass(warning.category, DeprecatedKindWarning):
            typer.echo(f"{path}: {warning.message}", err=True)
        else:
            warnings.warn_explicit(warning.message, warning.category, warning.filename,
                                   warning.lineno)
    return spec


def load_spec(source: str, assignments: list[str]) -> Vehicle:
    """A preset name or a JSON spec file, with ``--set`` overrides applied and validated."""
    try:
        path = Path(source)
        if path.suffix == ".json" or path.is_file():
            data = json.loads(path.read_text())
            spec: SpecModel = _parse_file(path, data)
        else:
            spec = presets.load(source)
        spec = spec.with_overrides(parse_assignments(assignments))
    except (SpecError, presets.UnknownPresetError) as exc:
        raise typer.BadParameter(str(exc), param_hint="PRESET_OR_SPEC_FILE / --set") from None
    except (OSError, json.JSONDecodeError) as exc:
        raise typer.BadParameter(f"cannot read {source}: {exc}") from None
    # a preset or a spec_class family: always a whole vehicle, not a sub-model
    return cast("Vehicle", spec)
