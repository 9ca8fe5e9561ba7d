"""Worker tasks of single analyses: load the stored spec and options, call the solver,
return its result (JSON, SI).

The solver and the vehicle specs are not imported with this module: every ``raildyn worker``
command builds the task registry, but only the processes that run the tasks import them
(``Task.imports``, before their first claim), so the supervisor does not pay ≈ 4 s of CPU for
them."""

from __future__ import annotations

import json
from functools import cache
from typing import TYPE_CHECKING, Any

from app.db.engine import Database
from app.db.tables import Analysis
from app.queue.jobs import Claim
from app.queue.worker import PermanentJobError, Task

if TYPE_CHECKING:
    from pydantic import BaseModel, TypeAdapter

    from app.vehicles import Vehicle
    from solver.options import StabilityOptions


def _load(claim: Claim, db: Database) -> tuple[Vehicle, dict[str, Any]]:
    from app.vehicles import as_vehicle
    from solver.spec import SpecError, spec_class

    with db.read_session() as session:
        analysis = session.get(Analysis, claim.analysis_id)
        if analysis is None:
            raise PermanentJobError("missing", f"analysis {claim.analysis_id} was deleted")
        spec_data, options = analysis.spec, dict(analysis.options)
    try:
        return as_vehicle(spec_class(spec_data).parse(spec_data)), options
    except SpecError as exc:
        raise PermanentJobError("invalid_spec", str(exc), exc.errors) from None


@cache
def _stability_options() -> TypeAdapter[StabilityOptions]:
    """The stored options' parser (linear or nonlinear), built once per process."""
    from pydantic import TypeAdapter

    from solver.options import StabilityOptions

    return TypeAdapter(StabilityOptions)


def run_stability(claim: Claim, db: Database) -> dict[str, Any]:
    """``solver.stability.analyze`` (or, for nonlinear options, ``solver.nonlinear.
    critical_speed``, which runs the family's nonlinear backend) with the stored options;
    the result as JSON (SI)."""
    from solver import nonlinear, stability
    from solver.nonlinear.options import NonlinearOptions
    from solver.spec import SpecError

    spec, stored = _load(claim, db)
    options = _stability_options().validate_python(stored)
    try:
        # submission (check_spec_family) only queues families that run the analysis
        result: BaseModel = (nonlinear.critical_speed(spec, options)
                             if isinstance(options, NonlinearOptions)
                             else stability.analyze(spec, options))
    except SpecError as exc:  # a cross-field rule only the model checks (both methods)
        raise PermanentJobError("invalid_spec", str(exc), exc.errors) from None
    data: dict[str, Any] = json.loads(result.model_dump_json())  # NaN and inf become null
    return data


def run_curving(claim: Claim, db: Database) -> dict[str, Any]:
    """``solver.curving.analyze`` on the stored curve and running condition (JSON, SI)."""
    from solver import curving

    spec, stored = _load(claim, db)
    condition = curving.CurveCondition.model_validate(stored)
    try:
        # submission (check_spec_family, check_curve_condition) only queues curving the
        # spec's family runs, with the condition fields it takes
        result = curving.analyze(spec, condition)
    except curving.CurvingConvergenceError as exc:
        raise PermanentJobError("no_equilibrium", f"no curving equilibrium: {exc}") from None
    except ValueError as exc:
        raise PermanentJobError("invalid_options", str(exc)) from None
    curve: dict[str, Any] = json.loads(result.model_dump_json())
    return curve


IMPORTS = ("app.vehicles", "solver.curving", "solver.nonlinear", "solver.options",
           "solver.stability", "solver.spec")
"""What the two tasks import when first run."""

TASKS = {"stability": Task(run_stability, imports=IMPORTS),
         "curving": Task(run_curving, imports=IMPORTS)}
