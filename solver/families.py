"""The vehicle families: the one declaration of what each spec ``kind`` is and can do.

A family is one ``kind`` of vehicle in one or more configurations (the three-piece freight
family: rigid truck frames, or side frames that warp); each configuration is a spec class,
its named linear models (one the default), its nonlinear hunting backend and the analyses it
supports, and a spec field (the family's ``discriminator``) names it. Everything else that
needs to know reads it from here: ``solver.spec.spec_class``, ``stability.analyze`` and
``critical_speeds`` (through ``solver.stability.families``), ``solver.nonlinear.simulate``,
``critical_speed`` and ``bifurcation_diagram`` (through :func:`nonlinear_backend`), the HTTP
vehicle union and its checks (``app/vehicles.py``), the command line's checks and the
capability table of docs/api.md (:func:`capability_table`). Adding a family is one
:class:`Family` entry below; a kind that was merged into a family stays readable for one
release through the family's ``former_kinds`` (:func:`current_form`).

The linear-model builders and the nonlinear backends import their model modules when
called, so looking a family up imports no model and nothing registers itself as a side
effect of an import.
"""

from __future__ import annotations

import warnings
from collections.abc import Callable, Mapping
from dataclasses import dataclass, field
from datetime import date
from typing import TYPE_CHECKING, Any, Literal

from solver.spec.base import SpecError, SpecModel
from solver.spec.freight import FreightWagonSpec
from solver.spec.locomotive import LocomotiveSpec
from solver.spec.three_piece import ThreePieceFreightCarSpec
from solver.spec.vehicle import VehicleSpec

if TYPE_CHECKING:
    from solver.assembly.model import VehicleModel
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
Assembly = Callable[[Any, "Assumptions"], "VehicleModel"]
"""(spec, assumptions) -> the family's assembled ``VehicleModel`` (``solver.assembly``)."""
Strategy = Literal["continuation", "ramp"]
"""A way to the nonlinear critical speed: continuation of the periodic orbits (shooting,
the bifurcation diagram) or the speed ramp-down of simulations."""
STRATEGIES: dict[Strategy, str] = {
    "continuation": "continuation of the periodic hunting orbits by shooting (bifurcation "
                    "diagram, folds, Floquet stability)",
    "ramp": "speed ramp-down of time simulations (the stable branch only)",
}


@dataclass(frozen=True)
class NonlinearBackend:
    """How a family runs nonlinear hunting: its time simulation, nonlinear critical speed
    and (where it has the continuation strategy) bifurcation diagram, with the keyword
    arguments of ``solver.nonlinear``'s entry points of the same names."""

    name: str
    """e.g. 'wagon' (Kanoje's 42-state model) or 'assembled' (``solver.assembly``)."""
    description: str
    strategies: frozenset[Strategy]
    simulate: Callable[..., Any]
    critical_speed: Callable[..., Any]
    """(spec, options, method) -> ``NonlinearCriticalSpeed``; ``method`` replaces
    ``options.nonlinear_method`` when not None."""
    bifurcation_diagram: Callable[..., Any] | None
    """(spec, speed_range, **options) -> ``BifurcationDiagram``; None without continuation."""
    flange_events: bool
    """Whether its runs record flange onsets (a flange-contact patch with events) rather
    than a flange spring."""


class UnsupportedStrategy(SpecError):
    """``strategy`` (e.g. continuation) is not available for the nonlinear model of
    ``spec``'s family and configuration (a :class:`SpecError` on ``kind``); the message
    says what it has instead."""

    def __init__(self, spec: Any, strategy: Strategy, wanted: str):
        self.family, self.configuration = family_of(spec), configuration_of(spec)
        self.strategy = strategy
        backend = self.configuration.nonlinear
        has = (", ".join(STRATEGIES[s] for s in STRATEGIES if s in backend.strategies)
               if backend else "none")
        model = f"nonlinear model: {backend.description if backend else 'none'}"
        self.message = (
            f"{wanted} needs {STRATEGIES[strategy]}, which "
            f"{described(self.family, self.configuration, model)} does not have yet; it "
            f"has: {has}")
        super().__init__([("kind", self.message)])

CurvingBackend = Callable[[Any, Any, Any], Any]
"""(spec, ``CurveCondition``, ``solver.curving.analysis.Sweep``) -> ``CurvingResult``: how a
family's curving runs (``solver.curving.analyze`` dispatches on it)."""


class UnsupportedAnalysis(SpecError):
    """``analysis`` is not available for ``spec``'s family, or for its configuration (a
    :class:`SpecError` on ``kind``, so a ``ValueError`` too); the message names the family,
    the configuration, the analysis and who can run it."""

    def __init__(self, spec: Any, analysis: Analysis):
        self.family, self.configuration = family_of(spec), configuration_of(spec)
        self.analysis = analysis
        able = [described(f, c, f"e.g. preset {c.example_preset}")
                for f, c in supporting_configurations(analysis)]
        self.message = (
            f"{ANALYSES[analysis]} is not available for "
            f"{described(self.family, self.configuration)}; it supports "
            f"{self.configuration.supports_text()}"
            + (f"; {analysis} runs {', '.join(able)}" if able else ""))
        super().__init__([("kind", self.message)])


def described(found: Family, configuration: Configuration, *more: str) -> str:
    """'the <family> family (kind '<kind>'; <discriminator> '<name>': <title>; <more>)'."""
    parts = [f"kind {found.kind!r}", *(
        [f"{found.discriminator} {configuration.name!r}: {configuration.title}"]
        if found.discriminator else []), *more]
    return f"the {found.title} family ({'; '.join(parts)})"


@dataclass(frozen=True)
class Configuration:
    """One configuration of a family: the spec class that describes it, its linear
    models and the analyses it supports. A family of one configuration has ``name`` None."""

    name: str | None
    """The value of the family's discriminator field that selects it (None: the only one)."""
    title: str
    """The configuration in words, e.g. 'rigid truck frames, Kanoje wagon'."""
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
    nonlinear: NonlinearBackend | None = None
    """Its nonlinear hunting model (with nonlinear-hunting only)."""
    assemblies: Mapping[str, Assembly] = field(default_factory=dict)
    """Its assembled models by name ("vehicle" the whole vehicle; the generic truck also
    "truck6", the front truck): what the assembled nonlinear backend runs."""
    curving: CurvingBackend | None = None
    """Its curving solver (needed when it supports "curving")."""
    curving_fields: frozenset[str] | None = None
    """The ``CurveCondition`` fields its curving solver takes (None: every one); any other
    field away from its default is refused (``solver.curving.check_condition``)."""

    def __post_init__(self) -> None:
        which = self.spec_class.__name__
        if "curving" in self.analyses and self.curving is None:
            raise ValueError(f"{which}: curving needs a curving backend")
        if ("linear-stability" in self.analyses) != bool(self.linear_models):
            raise ValueError(f"{which}: linear-stability needs linear models and only it")
        if ("nonlinear-hunting" in self.analyses) != (self.nonlinear is not None):
            raise ValueError(f"{which}: nonlinear-hunting needs a nonlinear backend "
                             "and only it")
        if self.nonlinear is ASSEMBLED_HUNTING and "vehicle" not in self.assemblies:
            raise ValueError(f"{which}: the assembled nonlinear backend needs its "
                             "'vehicle' assembly")
        if (isinstance(self.default_linear_model, str)
                and self.default_linear_model not in self.linear_models):
            raise ValueError(f"{which}: default model {self.default_linear_model!r} is "
                             "not among its linear models")

    def default_model_for(self, spec: Any) -> str:
        """The linear model used for ``spec`` when none is named."""
        if callable(self.default_linear_model):
            return self.default_linear_model(spec)
        return self.default_linear_model

    def supports_text(self) -> str:
        """The analyses it supports, in the words of :data:`ANALYSES`' keys."""
        return ", ".join(a for a in ANALYSES if a in self.analyses) or "no analysis"


class DeprecatedKindWarning(FutureWarning):
    """A spec names a kind that has been merged into a family (:func:`current_form`); a
    ``FutureWarning``, so that a command-line user sees it too."""


@dataclass(frozen=True)
class Family:
    """One vehicle family: its ``kind`` and its configurations (the first the default)."""

    kind: str
    title: str
    """The family in words, e.g. 'MIT generic truck'."""
    configurations: tuple[Configuration, ...]
    discriminator: str | None = None
    """The spec field whose value names the configuration (None: a single configuration);
    a spec without it is the first configuration."""
    former_kinds: Mapping[str, str] = field(default_factory=dict)
    """A deprecated kind -> the configuration it is read as (:func:`current_form`)."""

    def __post_init__(self) -> None:
        names = [c.name for c in self.configurations]
        if not names or len(set(names)) != len(names):
            raise ValueError(f"{self.kind}: configurations must be named uniquely")
        if (self.discriminator is None) != (names == [None]):
            raise ValueError(f"{self.kind}: a family of several configurations names them "
                             "by a discriminator field, a single one has neither")
        if not set(self.former_kinds.values()) <= set(names):
            raise ValueError(f"{self.kind}: a former kind must name one of its configurations")
        for c in self.configurations:
            fields = c.spec_class.model_fields
            if fields["kind"].default != self.kind or (
                    self.discriminator and fields[self.discriminator].default != c.name):
                raise ValueError(f"{self.kind}: {c.spec_class.__name__} must default to "
                                 f"its family's kind and its configuration's name")

    @property
    def analyses(self) -> frozenset[Analysis]:
        """What at least one of its configurations supports."""
        return frozenset().union(*(c.analyses for c in self.configurations))

    def configuration(self, name: str | None) -> Configuration:
        """The configuration called ``name`` (None: the first); SpecError on the
        discriminator field otherwise."""
        if name is None:
            return self.configurations[0]
        for found in self.configurations:
            if found.name == name:
                return found
        raise SpecError([(self.discriminator or "kind",
                          f"the {self.title} family (kind {self.kind!r}) has no configuration "
                          f"{name!r}; use one of "
                          + ", ".join(repr(c.name) for c in self.configurations))])

    def tag(self, configuration: Configuration) -> str:
        """The tag of ``configuration`` in the HTTP union: the kind, and the configuration's
        name after a colon when the family has several."""
        return self.kind if configuration.name is None else f"{self.kind}:{configuration.name}"


def _truck6(spec: Any, truck: Any, assumptions: Assumptions) -> LinearModel:
    from solver.assembly import mit

    return mit.truck6(spec, truck, assumptions).linear_system()


def _vehicle15(spec: Any, _truck: Any, assumptions: Assumptions) -> LinearModel:
    from solver.assembly import mit

    return mit.vehicle15(spec, assumptions).linear_system()


def _vehicle15_assembly(spec: Any, assumptions: Assumptions) -> VehicleModel:
    from solver.assembly import mit

    return mit.vehicle15(spec, assumptions)


def _truck6_assembly(spec: Any, assumptions: Assumptions) -> VehicleModel:
    from solver.assembly import mit

    return mit.truck6(spec, "front", assumptions)


def _freight25_assembly(spec: Any, assumptions: Assumptions) -> VehicleModel:
    from solver.assembly import three_piece

    return three_piece.freight_car(spec, assumptions)


def _locomotive_assembly(spec: Any, assumptions: Assumptions) -> VehicleModel:
    from solver.assembly import locomotive

    return locomotive.locomotive(spec, assumptions)


def _wagon42(spec: Any, _truck: Any, _assumptions: Assumptions) -> LinearModel:
    from solver.assembly import wagon

    return wagon.wagon(spec).linear_model()


def _freight25(spec: Any, _truck: Any, assumptions: Assumptions) -> LinearModel:
    from solver.assembly import three_piece

    return three_piece.freight_car(spec, assumptions).linear_system()


def _locomotive(spec: Any, _truck: Any, assumptions: Assumptions) -> LinearModel:
    from solver.assembly import locomotive

    return locomotive.locomotive(spec, assumptions).linear_system()


def _no_friction_velocity(friction_velocity: float | None) -> None:
    """The wagon's 42-state model has its own friction wedges (Kanoje et al. 2017), so
    ``NonlinearOptions.friction_velocity`` (the assembled families' friction elements) is a
    ValueError rather than silently ignored."""
    if friction_velocity is not None:
        raise ValueError("friction_velocity applies to the assembled families' friction "
                         "elements; the Kanoje wagon's 42-state model (three-piece-freight, "
                         "truck_frame rigid) has its own friction wedges")


def _wagon_simulate(spec: Any, speed: float, duration: float,
                    friction_velocity: float | None = None, **options: Any) -> Any:
    from solver.nonlinear.simulation import simulate

    _no_friction_velocity(friction_velocity)
    return simulate(spec, speed, duration, **options)


def _wagon_critical_speed(spec: Any, options: Any, method: Strategy | None) -> Any:
    from solver.nonlinear.critical_speed import critical_speed

    _no_friction_velocity(options.friction_velocity)
    return critical_speed(spec, options, method=method)


def _wagon_bifurcation(spec: Any, speed_range: tuple[float, float] | None,
                       friction_velocity: float | None = None, **options: Any) -> Any:
    from solver.nonlinear.continuation import bifurcation_diagram

    _no_friction_velocity(friction_velocity)
    return bifurcation_diagram(spec, speed_range, **options)


WAGON_HUNTING = NonlinearBackend(
    "wagon", "the 42-state wagon of Kanoje et al. (2017) with tread and flange contact "
             "patches, rails and friction wedges (solver.nonlinear)",
    frozenset({"continuation", "ramp"}), _wagon_simulate, _wagon_critical_speed,
    _wagon_bifurcation, flange_events=True)


def _assembled_simulate(spec: Any, speed: float, duration: float,
                        friction_velocity: float | None = None, **options: Any) -> Any:
    """``friction_velocity``: ``NonlinearOptions.friction_velocity`` (the friction surfaces
    and limited springs as such, ``solver.assembly.nonlinear.NonlinearContact``)."""
    from solver.assembly import nonlinear

    return nonlinear.simulate(nonlinear.spec_vehicle(spec, friction_velocity), speed,
                              duration, **options)


def _assembled_critical_speed(spec: Any, options: Any, method: Strategy | None) -> Any:
    from solver.assembly.nonlinear_critical_speed import critical_speed

    return critical_speed(spec, options, method)


def _assembled_bifurcation(spec: Any, speed_range: tuple[float, float] | None,
                           friction_velocity: float | None = None, **options: Any) -> Any:
    """``friction_velocity`` as for ``_assembled_simulate``; a vehicle whose limited springs
    then have sliders is refused (``NonlinearVehicle.require_orbit_states``)."""
    from solver.assembly import nonlinear, orbits

    vehicle = nonlinear.spec_vehicle(spec, friction_velocity)
    vehicle.require_orbit_states("the bifurcation diagram")
    return orbits.bifurcation_diagram(vehicle, speed_range, **options)


ASSEMBLED_HUNTING = NonlinearBackend(
    "assembled", "the assembled linear model with nonlinear wheel/rail forces per wheelset "
                 "and a flange spring (solver.assembly.nonlinear), on the spec's own "
                 "wheel/rail geometry",
    frozenset({"continuation", "ramp"}), _assembled_simulate, _assembled_critical_speed,
    _assembled_bifurcation, flange_events=False)
ASSEMBLED_CURVING_FIELDS = frozenset({
    "degree_of_curve", "radius", "superelevation", "speed", "cant_deficiency",
    "carbody_lateral_force", "misalignment", "buff_force", "coupler_distance", "direction"})
"""What the whole assembled vehicle's curving equilibrium takes (``solver.curving.assembled``;
not App. H's front/rear ``coupled`` option: the whole carbody is one body there)."""
LOCOMOTIVE_CURVING_FIELDS = ASSEMBLED_CURVING_FIELDS | {"drive_torque"}
"""The locomotives' curving also takes App. H's drive torque on every wheelset (traction or
braking; the freight cars have no driven axles)."""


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


def _wagon_curving(spec: Any, condition: Any, sweep: Any) -> Any:
    """The assembled Kanoje wagon as one equilibrium, its centre plates at their
    stick/slip state."""
    from solver.assembly import wagon
    from solver.curving import assembled

    model, breakaways = wagon.curving_model(spec)
    return assembled.analyze(spec, model, condition, truck_frame="truck", sweep=sweep,
                             breakaways=breakaways)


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
"""The static type of a whole-vehicle spec: the spec classes of the configurations of
:data:`FAMILIES` (mypy needs them spelled out; a test checks that they are exactly
those)."""

DEFAULT_KIND = "generic-truck"
"""The family of a spec without ``kind``."""

FAMILIES: dict[str, Family] = {f.kind: f for f in (
    Family("generic-truck", "MIT generic truck", (Configuration(
        None, "MIT generic truck", "Wormley, Hedrick, Nagurka (1984) App. C-E, H",
        VehicleSpec, "mit-conventional-new",
        frozenset({"linear-stability", "nonlinear-hunting", "curving"}),
        {"truck6": _truck6, "vehicle15": _vehicle15}, "truck6", nonlinear=ASSEMBLED_HUNTING,
        assemblies={"vehicle": _vehicle15_assembly, "truck6": _truck6_assembly},
        curving=_truck_curving),)),
    Family(
        "three-piece-freight", "three-piece freight car", (
            Configuration(
                "rigid", "rigid truck frames, Kanoje wagon",
                "Kanoje, Sharma, Harsha (2017), linearised about the centred state",
                FreightWagonSpec, "indian-freight-empty",
                frozenset({"linear-stability", "nonlinear-hunting", "curving"}),
                {"wagon42": _wagon42}, "wagon42", nonlinear=WAGON_HUNTING,
                curving=_wagon_curving, curving_fields=ASSEMBLED_CURVING_FIELDS),
            Configuration(
                "side-frames", "side frames with warp, Garg freight car",
                "Garg & Dukkipati ch. 7, 25-DOF three-piece-truck freight car",
                ThreePieceFreightCarSpec, "freight-three-piece",
                frozenset({"linear-stability", "nonlinear-hunting", "curving"}),
                {"freight25": _freight25}, "freight25", nonlinear=ASSEMBLED_HUNTING,
                assemblies={"vehicle": _freight25_assembly}, curving=_freight_car_curving,
                curving_fields=ASSEMBLED_CURVING_FIELDS)),
        discriminator="truck_frame",
        former_kinds={"three-piece-freight-car": "side-frames"}),
    Family("locomotive", "locomotive", (Configuration(
        None, "locomotive", "Garg & Dukkipati ch. 7, Tables 7.2/7.3",
        LocomotiveSpec, "locomotive-4axle",
        frozenset({"linear-stability", "nonlinear-hunting", "curving"}),
        {name: _locomotive for name in LOCOMOTIVE_MODELS},
        lambda spec: "loco17" if spec.axles_per_truck == 2 else "loco21",
        _locomotive_fits, nonlinear=ASSEMBLED_HUNTING,
        assemblies={"vehicle": _locomotive_assembly}, curving=_locomotive_curving,
        curving_fields=LOCOMOTIVE_CURVING_FIELDS),)),
)}
"""Every family by its ``kind``: the only list of what a family supports."""

FORMER_KINDS_SUNSET = date(2027, 3, 31)
"""After this day (the next release) the former kinds are no longer read (docs/api.md; the
service's ``Sunset`` header, ``app/deprecation.py``, is its last second)."""


def _former(kind: Any) -> tuple[Family, str] | None:
    """The family and configuration a deprecated ``kind`` is read as (None: not one)."""
    for found in FAMILIES.values():
        if kind in found.former_kinds:
            return found, found.former_kinds[kind]
    return None


def family(kind: str | None) -> Family:
    """The family of ``kind`` (None: the default family; a former kind: the family it was
    merged into); SpecError on ``kind`` otherwise."""
    key = DEFAULT_KIND if kind is None else kind
    if key in FAMILIES:
        return FAMILIES[key]
    former = _former(key)
    if former is not None:
        return former[0]
    raise SpecError([("kind", f"unknown vehicle kind {kind!r}; use one of "
                              + ", ".join(FAMILIES))])


def family_of(spec: Any) -> Family:
    """The family of a validated spec (by its ``kind``)."""
    return family(getattr(spec, "kind", None))


def configuration_of(spec: Any) -> Configuration:
    """The configuration of a validated spec (by its family's discriminator field)."""
    found = family_of(spec)
    return found.configuration(
        getattr(spec, found.discriminator) if found.discriminator else None)


def configuration_for(data: Any) -> tuple[Family, Configuration]:
    """The family and configuration of a spec dictionary before validation, by its
    ``kind`` (a former kind: the configuration it is read as) and the family's
    discriminator; the default family for a missing or unknown kind and the first
    configuration for a missing or unknown discriminator, whose validation then names
    the bad field."""
    kind = data.get("kind", DEFAULT_KIND) if isinstance(data, dict) else DEFAULT_KIND
    former = _former(kind)
    if former is not None:
        return former[0], former[0].configuration(former[1])
    found = FAMILIES.get(kind, FAMILIES[DEFAULT_KIND])
    name = data.get(found.discriminator) if found.discriminator else None
    chosen = next((c for c in found.configurations if c.name == name),
                  found.configurations[0])
    return found, chosen


def is_former_form(data: Any) -> bool:
    """Whether a spec dictionary names a former kind (:func:`current_form` rewrites it)."""
    return isinstance(data, dict) and _former(data.get("kind")) is not None


def current_form(data: Any) -> Any:
    """A spec dictionary with a former kind rewritten as its family's kind and
    configuration (a :class:`DeprecatedKindWarning`); anything else unchanged. The spec
    classes of configurations with former kinds call it before validation, so that
    stored specs, files and requests of the former kind still load."""
    if not is_former_form(data):
        return data
    old = data["kind"]
    former = _former(old)
    assert former is not None  # is_former_form
    found, name = former
    warnings.warn(
        f"vehicle kind {old!r} is deprecated and read as kind {found.kind!r} with "
        f"{found.discriminator} {name!r}; it is no longer accepted after "
        f"{FORMER_KINDS_SUNSET.isoformat()}", DeprecatedKindWarning, stacklevel=2)
    return {**data, "kind": found.kind, **({found.discriminator: name}
                                           if found.discriminator else {})}


def require(spec: Any, analysis: Analysis) -> Configuration:
    """The configuration of ``spec``; :class:`UnsupportedAnalysis` if it cannot run
    ``analysis``."""
    found = configuration_of(spec)
    if analysis not in found.analyses:
        raise UnsupportedAnalysis(spec, analysis)
    return found


def nonlinear_backend(spec: Any) -> NonlinearBackend:
    """The nonlinear hunting backend of ``spec``'s configuration; :class:`UnsupportedAnalysis`
    if it has none."""
    backend = require(spec, "nonlinear-hunting").nonlinear
    assert backend is not None  # Configuration.__post_init__: nonlinear-hunting has one
    return backend


def assembly(spec: Any, name: str = "vehicle") -> Assembly:
    """The assembled model called ``name`` of ``spec``'s configuration; ValueError naming
    the family, the configuration and the assemblies it has (none: no assembled model)."""
    found = configuration_of(spec)
    try:
        return found.assemblies[name]
    except KeyError:
        raise ValueError(
            f"no assembled {name!r} model for {described(family_of(spec), found)}; it has: "
            f"{', '.join(found.assemblies) or 'none'}") from None


def require_backend(spec: Any, name: str) -> NonlinearBackend:
    """:func:`nonlinear_backend`, which must be the one called ``name`` (a model module's
    own entry refusing another configuration's spec): ``UnsupportedAnalysis``, or a
    :class:`SpecError` on ``kind`` that names the dispatching entry point."""
    backend = nonlinear_backend(spec)
    if backend.name != name:
        which = described(family_of(spec), configuration_of(spec))
        raise SpecError([("kind", f"this is the {name} nonlinear model; {which} runs on "
                                  f"the {backend.name} one: call solver.nonlinear.simulate, "
                                  "critical_speed or bifurcation_diagram, which choose it")])
    return backend


def supporting_configurations(analysis: Analysis) -> list[tuple[Family, Configuration]]:
    """Every (family, configuration) that runs ``analysis``."""
    return [(f, c) for f in FAMILIES.values() for c in f.configurations
            if analysis in c.analyses]


def supporting(analysis: Analysis) -> list[Family]:
    """The families of which a configuration runs ``analysis``."""
    return [f for f in FAMILIES.values() if analysis in f.analyses]


def linear_model_names() -> list[str]:
    """Every linear model of every configuration of every family."""
    return [name for f in FAMILIES.values() for c in f.configurations
            for name in c.linear_models]


def _capability_cell(c: Configuration, analysis: Analysis) -> str:
    """yes/no; for nonlinear hunting the backend and its strategies."""
    if analysis not in c.analyses:
        return "no"
    if analysis == "nonlinear-hunting" and c.nonlinear is not None:
        strategies = ", ".join(s for s in STRATEGIES if s in c.nonlinear.strategies)
        return f"yes ({c.nonlinear.name}: {strategies})"
    return "yes"


def capability_table() -> str:
    """The Markdown table of families (one row per configuration) × analyses (docs/api.md
    carries it verbatim)."""
    head = ["family (`kind`)", "configuration", "example preset",
            "linear models (default first)", *ANALYSES]
    rows = []
    for f in FAMILIES.values():
        for c in f.configurations:
            models = list(c.linear_models)
            if isinstance(c.default_linear_model, str):
                models.sort(key=lambda name: name != c.default_linear_model)
            rows.append([f"{f.title} (`{f.kind}`)",
                         f"{c.title} (`{f.discriminator}: {c.name}`)" if c.name else "-",
                         f"`{c.example_preset}`", ", ".join(models) or "-",
                         *(_capability_cell(c, a) for a in ANALYSES)])
    lines = [head, ["---"] * len(head), *rows]
    return "\n".join("| " + " | ".join(line) + " |" for line in lines) + "\n"
