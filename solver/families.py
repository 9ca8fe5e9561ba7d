"""The vehicle families: the one declaration of what each spec ``kind`` is and can do.

A family is a spec class, its named linear models (one the default) and the analyses it
supports. Everything else that needs to know reads it from here: ``solver.spec.spec_class``,
``stability.analyze`` and ``critical_speeds`` (through ``solver.stability.families``), the
HTTP vehicle union and its checks (``app/vehicles.py``), the command line's checks and the
capability table of docs/api.md (:func:`capability_table`). Adding a family is one
:class:`Family` entry below.

The linear-model builders import their model module when called, so looking a family up
imports no model and nothing registers itself as a side effect of an import.
"""

from __future__ import annotations

from collections.abc import Callable, Mapping
from dataclasses import dataclass
from typing import TYPE_CHECKING, Any, Literal

from solver.spec.base import SpecError, SpecModel
from solver.spec.freight import FreightWagonSpec
from solver.spec.locomotive import LocomotiveSpec
from solver.spec.three_piece import ThreePieceFreightCarSpec
from solver.spec.vehicle import VehicleSpec

if TYPE_CHECKING:
    from solver.mechanics.system import LinearModel
    from solver.stability.wheelrail import Assumptions

Analysis = Literal["linear-stability", "nonlinear-hunting", "curving"]
ANALYSES: dict[Analysis, str] = {
    "linear-stability": "linear stability (eigenvalues vs speed, linear critical speed)",
    "nonlinear-hunting": "nonlinear hunting (time simulation, nonlinear critical speed, "
                         "bifurcation diagram)",
    "curving": "steady-state curving",
}
"""Every analysis a family may support, with the words an error message uses for it."""

Builder = Callable[[Any, Any, "Assumptions"], "LinearModel"]
"""(spec, truck, assumptions) -> the linear model; ``truck`` matters to truck6 only."""

CurvingBackend = Callable[[Any, Any, Any], Any]
"""(spec, ``CurveCondition``, ``solver.curving.analysis.Sweep``) -> ``CurvingResult``: how a
family's curving runs (``solver.curving.analyze`` dispatches on it)."""


class UnsupportedAnalysis(SpecError):
    """``analysis`` is not available for ``family`` (a :class:`SpecError` on ``kind``, so a
    ``ValueError`` too); the message names the family, the analysis and who can run it."""

    def __init__(self, family: Family, analysis: Analysis):
        self.family = family
        self.analysis = analysis
        able = [f"the {f.title} (kind {f.kind!r}, e.g. preset {f.example_preset})"
                for f in supporting(analysis)]
        self.message = (
            f"{ANALYSES[analysis]} is not available for the {family.title} family "
            f"(kind {family.kind!r}); it supports {family.supports_text()}"
            + (f"; {analysis} runs {', '.join(able)}" if able else ""))
        super().__init__([("kind", self.message)])


@dataclass(frozen=True)
class Family:
    """One vehicle family: its ``kind``, spec class, linear models and analyses."""

    kind: str
    title: str
    """The family in words, e.g. 'MIT generic truck'."""
    source: str
    """Where its models come from (seed section or paper)."""
    spec_class: type[SpecModel]
    example_preset: str
    analyses: frozenset[Analysis]
    linear_models: Mapping[str, Builder]
    default_linear_model: str | Callable[[Any], str]
    """A model name, or a function of the spec that names it (e.g. by axle count)."""
    fits: Callable[[Any, str], str | None] = lambda _spec, _model: None
    """Why linear model ``model`` cannot analyse ``spec`` (None when it can)."""
    curving: CurvingBackend | None = None
    """Its curving solver (needed when it supports "curving")."""
    curving_fields: frozenset[str] | None = None
    """The ``CurveCondition`` fields its curving solver takes (None: every one); any other
    field away from its default is refused (``solver.curving.check_condition``)."""

    def __post_init__(self) -> None:
        if "curving" in self.analyses and self.curving is None:
            raise ValueError(f"{self.kind}: curving needs a curving backend")
        if ("linear-stability" in self.analyses) != bool(self.linear_models):
            raise ValueError(f"{self.kind}: linear-stability needs linear models and only it")
        if (isinstance(self.default_linear_model, str)
                and self.default_linear_model not in self.linear_models):
            raise ValueError(f"{self.kind}: default model {self.default_linear_model!r} is "
                             "not among its linear models")

    def default_model_for(self, spec: Any) -> str:
        """The linear model used for ``spec`` when none is named."""
        if callable(self.default_linear_model):
            return self.default_linear_model(spec)
        return self.default_linear_model

    def supports_text(self) -> str:
        """The analyses it supports, in the words of :data:`ANALYSES`' keys."""
        return ", ".join(a for a in ANALYSES if a in self.analyses) or "no analysis"


def _truck6(spec: Any, truck: Any, assumptions: Assumptions) -> LinearModel:
    from solver.assembly import mit

    return mit.truck6(spec, truck, assumptions).linear_system()


def _vehicle15(spec: Any, _truck: Any, assumptions: Assumptions) -> LinearModel:
    from solver.assembly import mit

    return mit.vehicle15(spec, assumptions).linear_system()


def _wagon42(spec: Any, _truck: Any, _assumptions: Assumptions) -> LinearModel:
    from solver.nonlinear.linear_model import freight_wagon_model

    return freight_wagon_model(spec)


def _freight25(spec: Any, _truck: Any, assumptions: Assumptions) -> LinearModel:
    from solver.assembly import three_piece

    return three_piece.freight_car(spec, assumptions).linear_system()


def _locomotive(spec: Any, _truck: Any, assumptions: Assumptions) -> LinearModel:
    from solver.assembly import locomotive

    return locomotive.locomotive(spec, assumptions).linear_system()


ASSEMBLED_CURVING_FIELDS = frozenset({
    "degree_of_curve", "radius", "superelevation", "speed", "cant_deficiency",
    "carbody_lateral_force"})
"""What the whole assembled vehicle's curving equilibrium takes (no drive torque, coupler
force, misalignment or front/rear coupling option yet: ``solver.curving.assembled``)."""


def _truck_curving(spec: Any, condition: Any, sweep: Any) -> Any:
    """App. H's front and rear truck under half carbodies."""
    from solver.curving.analysis import truck_curving

    return truck_curving(spec, condition, sweep)


def _freight_car_curving(spec: Any, condition: Any, sweep: Any) -> Any:
    """The assembled freight25 car as one equilibrium; its trucks are the bolsters."""
    from solver.assembly import three_piece
    from solver.curving import assembled

    return assembled.analyze(spec, three_piece.freight_car(spec), condition,
                             truck_frame="bolster", sweep=sweep)


def _locomotive_curving(spec: Any, condition: Any, sweep: Any) -> Any:
    """The assembled loco17/loco21 as one equilibrium."""
    from solver.assembly import locomotive
    from solver.curving import assembled

    return assembled.analyze(spec, locomotive.locomotive(spec), condition,
                             truck_frame="truck", sweep=sweep)


LOCOMOTIVE_MODELS = {"loco17": 2, "loco21": 3}
"""Locomotive model name -> axles per truck it represents."""


def _locomotive_fits(spec: Any, name: str) -> str | None:
    axles = LOCOMOTIVE_MODELS[name]
    if axles == spec.axles_per_truck:
        return None
    return f"model {name!r} has {axles}-axle trucks; the spec has axles_per_truck " \
           f"{spec.axles_per_truck}"


Vehicle = VehicleSpec | FreightWagonSpec | ThreePieceFreightCarSpec | LocomotiveSpec
"""The static type of a whole-vehicle spec: the spec classes of :data:`FAMILIES` (mypy
needs them spelled out; a test checks that they are exactly those of ``FAMILIES``)."""

DEFAULT_KIND = "generic-truck"
"""The family of a spec without ``kind``."""

FAMILIES: dict[str, Family] = {f.kind: f for f in (
    Family(
        "generic-truck", "MIT generic truck", "Wormley, Hedrick, Nagurka (1984) App. C-E, H",
        VehicleSpec, "mit-conventional-new",
        frozenset({"linear-stability", "curving"}),
        {"truck6": _truck6, "vehicle15": _vehicle15}, "truck6", curving=_truck_curving),
    Family(
        "three-piece-freight", "Kanoje freight wagon",
        "Kanoje, Sharma, Harsha (2017), linearised about the centred state",
        FreightWagonSpec, "indian-freight-empty",
        frozenset({"linear-stability", "nonlinear-hunting"}),
        {"wagon42": _wagon42}, "wagon42"),
    Family(
        "three-piece-freight-car", "Garg freight car",
        "Garg & Dukkipati ch. 7, 25-DOF three-piece-truck freight car",
        ThreePieceFreightCarSpec, "freight-three-piece",
        frozenset({"linear-stability", "curving"}),
        {"freight25": _freight25}, "freight25", curving=_freight_car_curving,
        curving_fields=ASSEMBLED_CURVING_FIELDS),
    Family(
        "locomotive", "locomotive", "Garg & Dukkipati ch. 7, Tables 7.2/7.3",
        LocomotiveSpec, "locomotive-4axle",
        frozenset({"linear-stability", "curving"}),
        {name: _locomotive for name in LOCOMOTIVE_MODELS},
        lambda spec: "loco17" if spec.axles_per_truck == 2 else "loco21",
        _locomotive_fits, curving=_locomotive_curving,
        curving_fields=ASSEMBLED_CURVING_FIELDS),
)}
"""Every family by its ``kind``: the only list of what a family supports."""


def family(kind: str | None) -> Family:
    """The family of ``kind`` (None: the default family); SpecError on ``kind`` otherwise."""
    try:
        return FAMILIES[DEFAULT_KIND if kind is None else kind]
    except KeyError:
        raise SpecError([("kind", f"unknown vehicle kind {kind!r}; use one of "
                                  + ", ".join(FAMILIES))]) from None


def family_of(spec: Any) -> Family:
    """The family of a validated spec (by its ``kind``)."""
    return family(getattr(spec, "kind", None))


def require(spec: Any, analysis: Analysis) -> Family:
    """The family of ``spec``; :class:`UnsupportedAnalysis` if it cannot run ``analysis``."""
    found = spec if isinstance(spec, Family) else family_of(spec)
    if analysis not in found.analyses:
        raise UnsupportedAnalysis(found, analysis)
    return found


def supporting(analysis: Analysis) -> list[Family]:
    """The families that run ``analysis``."""
    return [f for f in FAMILIES.values() if analysis in f.analyses]


def linear_model_names() -> list[str]:
    """Every linear model of every family."""
    return [name for f in FAMILIES.values() for name in f.linear_models]


def capability_table() -> str:
    """The Markdown table of families × analyses (docs/api.md carries it verbatim)."""
    head = ["family (`kind`)", "example preset", "linear models (default first)",
            *ANALYSES]
    rows = []
    for f in FAMILIES.values():
        models = list(f.linear_models)
        if isinstance(f.default_linear_model, str):
            models.sort(key=lambda name: name != f.default_linear_model)
        rows.append([f"{f.title} (`{f.kind}`)", f"`{f.example_preset}`",
                     ", ".join(models) or "-",
                     *("yes" if a in f.analyses else "no" for a in ANALYSES)])
    lines = [head, ["---"] * len(head), *rows]
    return "\n".join("| " + " | ".join(line) + " |" for line in lines) + "\n"
