"""Base class of every spec model: strict fields and dotted-path overrides."""

from __future__ import annotations

from typing import Any, ClassVar, Self

from pydantic import BaseModel, ConfigDict, ValidationError


class SpecError(ValueError):
    """A spec (or an override of it) is invalid; ``errors`` lists ``(field_path, message)``."""

    def __init__(self, errors: list[tuple[str, str]]):
        self.errors = errors
        super().__init__("; ".join(f"{path}: {message}" for path, message in errors))

    @classmethod
    def from_validation_error(cls, exc: ValidationError, prefix: str = "") -> SpecError:
        errors = []
        for err in exc.errors():
            path = ".".join(str(part) for part in (prefix, *err["loc"]) if part != "")
            errors.append((path or "(root)", err["msg"]))
        return cls(errors)


class SpecModel(BaseModel):
    """Frozen pydantic model that rejects unknown fields."""

    model_config = ConfigDict(extra="forbid", frozen=True, validate_default=True)

    @classmethod
    def parse(cls, data: dict[str, Any]) -> Self:
        """Validate ``data``; raise :class:`SpecError` naming each bad field."""
        try:
            return cls.model_validate(data)
        except ValidationError as exc:
            raise SpecError.from_validation_error(exc) from None

    damping_pairs: ClassVar[dict[str, str]] = {}
    """Stiffness field path -> the damping field in parallel with it (for ratio holding)."""

    def with_overrides(
        self, overrides: dict[str, Any], hold_damping_ratio: bool = False
    ) -> Self:
        """Return a new validated spec with dotted-path fields replaced.

        ``spec.with_overrides({"primary.longitudinal_stiffness": "1.08e5 lbf/ft"})``.
        With ``hold_damping_ratio`` a stiffness listed in ``damping_pairs`` carries its
        parallel damper along at a constant damping/stiffness ratio (Section 3.1 of the
        MIT report). A group of fields is replaced whole by an object (``{"wheel_rail.
        geometry": {"source": "profiles", ...}}``). Unknown paths and invalid values raise
        :class:`SpecError`.
        """
        data = self.model_dump()
        for path, value in overrides.items():
            _set_path(data, path, value)
        updated = type(self).parse(data)
        if not hold_damping_ratio:
            return updated
        scaled = {
            damper: self.get_path(damper) * updated.get_path(path) / self.get_path(path)
            for path, damper in self.damping_pairs.items()
            if path in overrides and damper not in overrides and self.get_path(path) > 0
        }
        return updated.with_overrides(scaled) if scaled else updated

    def get_path(self, path: str) -> Any:
        """Value of a dotted-path field, e.g. ``spec.get_path("wheel_rail.conicity")``."""
        node: Any = self
        for part in path.split("."):
            if not isinstance(node, BaseModel) or part not in type(node).model_fields:
                raise SpecError([(path, "no such field")])
            node = getattr(node, part)
        return node


def _set_path(data: dict[str, Any], path: str, value: Any) -> None:
    parts = path.split(".")
    node = data
    for depth, part in enumerate(parts):
        if not isinstance(node, dict) or part not in node:
            known = ", ".join(sorted(node)) if isinstance(node, dict) else "none"
            where = ".".join(parts[:depth]) or "the spec"
            raise SpecError([(path, f"no such field; fields of {where}: {known}")])
        if depth == len(parts) - 1:
            if isinstance(node[part], dict) and not isinstance(value, dict):
                raise SpecError([(path, "is a group of fields; set one of its fields or "
                                        "give the whole group as an object")])
            node[part] = value
        else:
            node = node[part]


def check_trucks_fit(half_wheelbase: float, truck_center_half_distance: float) -> None:
    """``ValueError`` unless each truck's wheelbase lies inside the truck-centre spacing
    (b < L), the geometric condition every two-truck family shares."""
    if half_wheelbase >= truck_center_half_distance:
        raise ValueError(
            "truck.half_wheelbase must be smaller than carbody.truck_center_half_distance")
