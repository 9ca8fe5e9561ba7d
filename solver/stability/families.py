"""Which linear model analyses a spec: the linear view of the family registry
(:mod:`solver.families`).

``stability.analyze`` and the batched ``critical_speeds`` resolve and build the model here,
so they serve every family alike; a family without linear stability, or a model that is not
its own, is a ``ValueError`` naming both.
"""

from __future__ import annotations

from typing import Any

from solver.families import Configuration, described, family_of, require
from solver.mechanics.system import LinearModel
from solver.stability.wheelrail import Assumptions


def configuration_of(spec: Any) -> Configuration:
    """The configuration of ``spec``; :class:`solver.families.UnsupportedAnalysis` if it
    has no linear stability model."""
    return require(spec, "linear-stability")


def resolve_model(spec: Any, model: str | None) -> str:
    """``model``, or the configuration's default when None; ValueError if the
    configuration lacks it (naming the family and the configuration)."""
    found = configuration_of(spec)
    name = found.default_model_for(spec) if model is None else model
    if name not in found.linear_models:
        raise ValueError(f"model {name!r} does not analyse this spec, "
                         f"{described(family_of(spec), found)}; use "
                         + " or ".join(repr(m) for m in found.linear_models))
    reason = found.fits(spec, name)
    if reason is not None:
        raise ValueError(reason)
    return name


def build(spec: Any, model: str | None, truck: str, assumptions: Assumptions) -> LinearModel:
    """The linear model ``model`` (default: the configuration's) of ``spec``."""
    return configuration_of(spec).linear_models[resolve_model(spec, model)](
        spec, truck, assumptions)
