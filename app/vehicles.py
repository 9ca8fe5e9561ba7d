"""How a request names its vehicle: a full spec, or a preset with dotted-path overrides."""

from __future__ import annotations

from functools import lru_cache
from typing import Annotated, Any, TypeVar, cast

from pydantic import BaseModel, ConfigDict, Discriminator, Field, Tag, model_validator

from app.errors import InvalidInput
from solver import presets, stability
from solver.spec import SpecError, SpecModel, VehicleSpec
from solver.spec.freight import FreightWagonSpec
from solver.spec.locomotive import LocomotiveSpec
from solver.spec.three_piece import ThreePieceFreightCarSpec
from solver.stability.options import LinearOptions

Override = float | str
OptionsT = TypeVar("OptionsT")
Vehicle = VehicleSpec | FreightWagonSpec | ThreePieceFreightCarSpec | LocomotiveSpec
"""A whole-vehicle spec: one of the families ``solver.spec.spec_class`` dispatches to (the
solver types them as their common base ``SpecModel``, which also covers sub-models)."""


def _family(value: Any) -> str:
    """The ``kind`` of a spec (a dict on input, a model on output); generic-truck if unset."""
    kind = value.get("kind") if isinstance(value, dict) else getattr(value, "kind", None)
    return str(kind) if kind is not None else "generic-truck"


FAMILY_TAGS = frozenset({"generic-truck", "three-piece-freight", "three-piece-freight-car",
                         "locomotive"})
"""The ``kind`` values that tag the members of ``VehicleFamily`` (validation errors carry
the tag after ``spec`` in their location)."""

VehicleFamily = Annotated[
    Annotated[VehicleSpec, Tag("generic-truck")]
    | Annotated[FreightWagonSpec, Tag("three-piece-freight")]
    | Annotated[ThreePieceFreightCarSpec, Tag("three-piece-freight-car")]
    | Annotated[LocomotiveSpec, Tag("locomotive")],
    Discriminator(_family),
]
"""A whole-vehicle spec chosen by its ``kind``, so that a bad spec's errors are those of its
own family only (tried in turn, every other family's errors followed the real one)."""


def as_vehicle(spec: SpecModel) -> Vehicle:
    """``spec`` typed as the whole-vehicle family it is. A no-op at run time: presets and
    ``spec_class`` only ever build one of these four families."""
    return cast(Vehicle, spec)


@lru_cache(maxsize=64)
def preset_spec(name: str) -> Vehicle:
    """The validated spec of a preset, built once per process (specs are frozen; building
    one converts every unit string with pint, which costs milliseconds)."""
    return as_vehicle(presets.load(name))


class VehicleInput(BaseModel):
    """Either ``spec`` (a full vehicle) or ``preset`` (+ ``overrides``), not both."""

    model_config = ConfigDict(extra="forbid")

    preset: str | None = Field(
        default=None, description="Name of a built-in preset (GET /presets), e.g. mit-ssr-new"
    )
    overrides: dict[str, Override] = Field(
        default_factory=dict,
        description="Dotted spec field -> value (SI number or string with units), applied "
                    "to the preset or spec, e.g. {\"primary.longitudinal_stiffness\": "
                    "\"1.08e5 lbf/ft\"}",
    )
    spec: VehicleFamily | None = Field(
        default=None, description="A full vehicle spec (SI numbers or strings with units), by "
                                  "`kind`: a generic-truck vehicle (generic-truck, default), the "
                                  "three-piece freight wagon (three-piece-freight), a freight "
                                  "car on three-piece trucks (three-piece-freight-car) or a "
                                  "locomotive (locomotive)"
    )

    @model_validator(mode="after")
    def _one_source(self) -> VehicleInput:
        if (self.preset is None) == (self.spec is None):
            raise ValueError("give exactly one of 'preset' and 'spec'")
        return self

    def resolve(self, prefix: str = "") -> Vehicle:
        """The validated spec; raises :class:`InvalidInput` naming the offending field."""
        base: Vehicle
        if self.spec is not None:
            base = self.spec
        else:
            assert self.preset is not None  # _one_source: exactly one of preset and spec
            try:
                base = preset_spec(self.preset)
            except presets.UnknownPresetError as exc:
                raise InvalidInput([(f"{prefix}preset", str(exc))]) from None
        try:
            return base.with_overrides(self.overrides) if self.overrides else base
        except SpecError as exc:
            raise InvalidInput(
                [(f"{prefix}overrides.{path}", message) for path, message in exc.errors]
            ) from None


def check_spec_family(kind: str, method: str, spec: Vehicle, model: str | None = None,
                      where: str = "options.") -> None:
    """Curving needs a generic-truck vehicle (its App. H model has no side frames or truck
    roll); the nonlinear method needs the freight wagon; a named linear model must belong to
    the spec's family. 422 naming the rule (and the option field under ``where``) otherwise."""
    freight = isinstance(spec, FreightWagonSpec)
    if method == "nonlinear" and not freight:
        raise InvalidInput([(f"{where}method", "the nonlinear method runs the three-piece "
                                               "freight wagon (e.g. preset "
                                               "indian-freight-empty); a "
                                               f"{spec.kind!r} spec has only a linear model")])
    if kind == "curving" and not isinstance(spec, VehicleSpec):
        raise InvalidInput([("preset", "curving runs the generic-truck vehicles (MIT App. H); "
                                       f"there is no curving model of a {spec.kind!r} spec")])
    if kind == "stability" and method == "linear":
        try:
            stability.resolve_model(spec, model)
        except ValueError as exc:
            raise InvalidInput([(f"{where}model", str(exc))]) from None


def with_resolved_model(options: OptionsT, spec: SpecModel) -> OptionsT:
    """Linear stability options with ``model`` null replaced by the spec family's default,
    so that the stored options name the model that runs; other options unchanged."""
    if isinstance(options, LinearOptions):
        # mypy narrows OptionsT to OptionsT & LinearOptions; model_copy returns that type
        return options.model_copy(
            update={"model": stability.resolve_model(spec, options.model)})
    return options
