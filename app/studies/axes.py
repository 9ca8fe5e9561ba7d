"""Study axes: values with units -> SI (the target field's unit), and the points they span."""

from __future__ import annotations

import math
from types import UnionType
from typing import Annotated, Any, Union, get_args, get_origin

import numpy as np
from pydantic import BaseModel
from pydantic.fields import FieldInfo

from app.errors import InvalidInput
from app.studies.schemas import Axis, ResolvedAxis
from solver.spec import SpecError, SpecModel, VehicleSpec
from solver.studies import CURVE_FIELDS, TARGET_FIELD, SolveFor
from solver.units import to_si

OPERATING = {*CURVE_FIELDS, TARGET_FIELD}
"""Axes that are operating conditions or targets, not spec fields."""


def axis_unit(path: str, family: type[BaseModel] = VehicleSpec) -> str:
    """SI unit of an axis: a curve condition, the target critical speed, or a spec field."""
    if path in CURVE_FIELDS:
        return CURVE_FIELDS[path]
    if path == TARGET_FIELD:
        return "m/s"
    return field_unit(path, family)


def field_unit(path: str, family: type[BaseModel] = VehicleSpec) -> str:
    """SI unit of a numeric field of the spec family (the ``x-unit`` its Quantity type
    advertises). Raises :class:`SpecError` when the path does not exist or is not numeric.
    """
    model: type[BaseModel] = family
    parts = path.split(".")
    for depth, part in enumerate(parts):
        field = model.model_fields.get(part)
        if field is None:
            known = ", ".join(model.model_fields)
            raise SpecError([(path, f"no such field; fields here: {known}")])
        annotation, metadata = _through_optional(field)
        if depth < len(parts) - 1:
            if not (isinstance(annotation, type) and issubclass(annotation, BaseModel)):
                raise SpecError([(path, f"{'.'.join(parts[:depth + 1])} has no sub-fields")])
            model = annotation
        elif annotation is not float:
            raise SpecError([(path, "is not a numeric field; a study axis must vary a number")])
        else:
            return _unit_of(metadata)
    raise SpecError([(path, "is a group of fields; vary one of its numeric fields")])


def _through_optional(field: FieldInfo) -> tuple[Any, list[Any]]:
    """Annotation and metadata of a field, through ``X | None`` (an optional group or
    number, e.g. ``secondary.snubber``, ``wheel_rail.conicity_amplitude``)."""
    annotation: Any = field.annotation
    metadata = list(field.metadata)
    if get_origin(annotation) in (Union, UnionType):
        kept = [arg for arg in get_args(annotation) if arg is not type(None)]
        if len(kept) == 1:
            annotation = kept[0]
    if get_origin(annotation) is Annotated:
        annotation, *extra = get_args(annotation)
        metadata += extra
    return annotation, metadata


def check_groups_set(path: str, base: SpecModel) -> None:
    """:class:`SpecError` naming ``path`` when an optional group on it is unset (None) in
    ``base``: its other fields have no value to keep, so one field of it cannot be varied."""
    parts = path.split(".")
    for depth in range(1, len(parts)):
        group = ".".join(parts[:depth])
        if base.get_path(group) is None:
            raise SpecError([(path, f"{group} is not set in the base vehicle (an optional "
                                    f"group); give all of {group} there to vary {path}")])


def _unit_of(metadata: list[Any]) -> str:
    for item in metadata:
        schema = getattr(item, "json_schema", None)
        if isinstance(schema, dict) and "x-unit" in schema:
            return str(schema["x-unit"])
    return "dimensionless"


def resolve(axes: list[Axis], base: SpecModel) -> list[ResolvedAxis]:
    """Convert every axis to SI values and check each value against the field's rules."""
    resolved: list[ResolvedAxis] = []
    errors: list[tuple[str, str]] = []
    for i, axis in enumerate(axes):
        try:
            unit = axis_unit(axis.field, type(base))
            if axis.field not in OPERATING:
                check_groups_set(axis.field, base)
            values = _values(axis, unit, f"axes.{i}")
        except SpecError as exc:
            errors.extend((f"axes.{i}.field" if p == axis.field else p, m) for p, m in exc.errors)
            continue
        for j, value in enumerate(values if axis.field not in OPERATING else []):
            try:
                base.with_overrides({axis.field: value})
            except SpecError as exc:
                where = f"axes.{i}.values.{j}" if axis.values is not None else f"axes.{i}"
                errors.extend((where, f"{axis.field} = {value:g} {unit}: {m}")
                              for _, m in exc.errors)
                break
        resolved.append(ResolvedAxis(field=axis.field, unit=unit, values=values))
    if errors:
        raise InvalidInput(errors)
    return resolved


def resolve_solve_for(solve_for: SolveFor, base: SpecModel) -> SolveFor:
    """The solved field's unit and its bracket in SI, checked against the field's rules."""
    try:
        unit = field_unit(solve_for.field, type(base))
        check_groups_set(solve_for.field, base)
    except SpecError as exc:
        raise InvalidInput([("options.solve_for.field", m) for _, m in exc.errors]) from None
    bracket = []
    for j, end in enumerate(solve_for.bracket):
        try:
            value = to_si(end, unit)
            base.with_overrides({solve_for.field: value})
        except (ValueError, SpecError) as exc:
            raise InvalidInput([(f"options.solve_for.bracket.{j}", str(exc))]) from None
        bracket.append(value)
    return SolveFor(field=solve_for.field, unit=unit, bracket=tuple(bracket))


def _values(axis: Axis, unit: str, where: str) -> list[float]:
    def si(value: Any, name: str) -> float:
        try:
            return to_si(value, unit)
        except ValueError as exc:
            raise SpecError([(f"{where}.{name}", str(exc))]) from None

    if axis.values is not None:
        return [si(v, f"values.{j}") for j, v in enumerate(axis.values)]
    start, stop = si(axis.start, "start"), si(axis.stop, "stop")
    assert axis.num is not None  # Axis._values_or_range: a range has start, stop and num
    values: list[float]
    if axis.spacing == "log":
        if start <= 0 or stop <= 0:
            raise SpecError([(f"{where}.start", "log spacing needs start and stop > 0")])
        values = np.geomspace(start, stop, axis.num).tolist()
    else:
        values = np.linspace(start, stop, axis.num).tolist()
    return values


def point_count(lengths: list[int], combine: str) -> int:
    """Grid: the product of the axis lengths; zip: their common length."""
    if combine == "grid":
        return math.prod(lengths)
    if len(set(lengths)) != 1:
        raise InvalidInput([("axes", f"zip needs axes of equal length; lengths are {lengths}")])
    return lengths[0]


def points(axes: list[ResolvedAxis], combine: str, start: int, stop: int) -> list[dict[str, float]]:
    """Points ``start``..``stop-1`` as {field: SI value}; grid order is row-major (last fastest)."""
    index = np.arange(start, stop)
    if combine == "grid":
        coords = np.unravel_index(index, [len(a.values) for a in axes])
    else:
        coords = tuple(index for _ in axes)
    columns = [np.asarray(a.values)[c] for a, c in zip(axes, coords)]
    return [
        {a.field: float(col[k]) for a, col in zip(axes, columns)} for k in range(len(index))
    ]
