"""How a request names its vehicle: a full spec, or a preset with dotted-path overrides."""

from __future__ import annotations

import operator
from functools import lru_cache, reduce
from typing import TYPE_CHECKING, Annotated, Any, TypeVar, cast

from pydantic import (
    BaseModel,
    ConfigDict,
    Discriminator,
    Field,
    ModelWrapValidatorHandler,
    PrivateAttr,
    Tag,
    model_validator,
)

from app.errors import InvalidInput
from solver import families, presets, stability
from solver.families import FAMILIES, Analysis
from solver.families import Vehicle as Vehicle  # re-exported: the app names it from here
from solver.spec import SpecError, SpecModel
from solver.stability.options import LinearOptions

if TYPE_CHECKING:  # the curving package loads the curving solver: imported where used
    from solver.curving.condition import CurveCondition

Override = float | str
OptionsT = TypeVar("OptionsT")


def _tag(value: Any) -> str | None:
    """The union tag of a spec (a dict on input, a model on output): its family's kind and
    configuration (``solver.families``; a former kind is read as the configuration it was
    merged into, a missing kind as the default family, a missing discriminator as the
    first configuration); None for an unknown kind or configuration, which the union
    refuses with :data:`KIND_RULE`."""
    if not isinstance(value, dict):
        return families.family_of(value).tag(families.configuration_of(value))
    found, configuration = families.configuration_for(value)
    if families.is_former_form(value):
        return found.tag(configuration)
    if value.get("kind", found.kind) != found.kind:
        return None
    if found.discriminator and value.get(found.discriminator,
                                         configuration.name) != configuration.name:
        return None
    return found.tag(configuration)


FAMILY_TAGS = frozenset(f.tag(c) for f in FAMILIES.values() for c in f.configurations)
"""The tags of the members of ``VehicleFamily``, one per configuration of each family
(validation errors carry the tag after ``spec`` in their location)."""


def _kind_words(f: families.Family) -> str:
    """'<kind> (<title>[, the default][; <discriminator> <name>, the default, or ...])'."""
    names = [f"{c.name}{', the default,' if i == 0 else ''}"
             for i, c in enumerate(f.configurations)]
    which = f"; {f.discriminator} {' or '.join(names)}" if f.discriminator else ""
    return (f"{f.kind} ({f.title}{', the default' if f.kind == families.DEFAULT_KIND else ''}"
            f"{which})")


KIND_RULE = "kind must be one of " + ", ".join(_kind_words(f) for f in FAMILIES.values())
"""The 422 message of an unknown ``kind`` or configuration."""

if TYPE_CHECKING:
    VehicleFamily = Vehicle
else:
    VehicleFamily = Annotated[
        reduce(operator.or_, (Annotated[c.spec_class, Tag(f.tag(c))]
                              for f in FAMILIES.values() for c in f.configurations)),
        Discriminator(_tag, custom_error_type="kind", custom_error_message=KIND_RULE),
    ]
"""A whole-vehicle spec chosen by its ``kind`` (and its family's configuration field), so
that a bad spec's errors are those of its own family and configuration only (tried in turn,
every other family's errors followed the real one)."""

SPEC_DESCRIPTION = "A full vehicle spec (SI numbers or strings with units), by `kind`: " + \
    "; ".join(
        f"{f.title} ({f.kind}{', default' if f.kind == families.DEFAULT_KIND else ''}"
        + (f"; by `{f.discriminator}`: "
           + ", ".join(f"{c.name} ({c.title}{', default' if i == 0 else ''})"
                       for i, c in enumerate(f.configurations)) if f.discriminator else "")
        + ")" for f in FAMILIES.values())


def as_vehicle(spec: SpecModel) -> Vehicle:
    """``spec`` typed as the whole-vehicle family it is. A no-op at run time: presets and
    ``spec_class`` only ever build one of the families."""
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
        default=None, description=SPEC_DESCRIPTION)

    _former_kind: bool = PrivateAttr(default=False)

    @model_validator(mode="wrap")
    @classmethod
    def _note_former_kind(cls, body: Any, handler: ModelWrapValidatorHandler[Any]) -> Any:
        model = handler(body)
        if isinstance(model, VehicleInput) and isinstance(body, dict):
            model._former_kind = families.is_former_form(body.get("spec"))
        return model

    @property
    def former_kind(self) -> bool:
        """Whether ``spec`` named a former kind (``solver.families.current_form`` read it
        as its configuration; the answer carries the deprecation headers)."""
        return self._former_kind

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


ANALYSIS_FIELD: dict[Analysis, str] = {"nonlinear-hunting": "method", "curving": "preset",
                                       "linear-stability": "model"}
"""The request field a refused analysis is reported on (under ``where`` for options)."""


def check_spec_family(kind: str, method: str, spec: Vehicle, model: str | None = None,
                      where: str = "options.") -> None:
    """The spec's family must support the analysis (``solver.families``: curving, linear or
    nonlinear stability) and a named linear model must be its own. 422 naming the rule (and
    the option field under ``where``) otherwise."""
    analysis: Analysis = ("curving" if kind == "curving" else
                          "nonlinear-hunting" if method == "nonlinear" else "linear-stability")
    field = ANALYSIS_FIELD[analysis]
    location = field if field == "preset" else f"{where}{field}"
    try:
        families.require(spec, analysis)
        if analysis == "linear-stability":
            stability.resolve_model(spec, model)
    except families.UnsupportedAnalysis as exc:
        raise InvalidInput([(location, exc.message)]) from None
    except ValueError as exc:
        raise InvalidInput([(location, str(exc))]) from None


def check_curve_condition(spec: Vehicle, condition: CurveCondition,
                          where: str = "options.") -> None:
    """Every field of ``condition`` must be one the spec family's curving takes
    (``solver.curving.check_condition``); 422 naming each field under ``where``."""
    from solver import curving  # the curving solver loads only when a curve is checked

    try:
        curving.check_condition(spec, condition)
    except SpecError as exc:
        raise InvalidInput([(f"{where}{path}", message) for path, message in exc.errors]
                           ) from None


def with_resolved_model(options: OptionsT, spec: SpecModel) -> OptionsT:
    """Linear stability options with ``model`` null replaced by the spec family's default,
    so that the stored options name the model that runs; other options unchanged."""
    if isinstance(options, LinearOptions):
        # mypy narrows OptionsT to OptionsT & LinearOptions; model_copy returns that type
        return options.model_copy(
            update={"model": stability.resolve_model(spec, options.model)})
    return options
