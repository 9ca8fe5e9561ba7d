"""Routes of /studies."""

from __future__ import annotations

from typing import Annotated

from fastapi import APIRouter, Query, Response
from fastapi.responses import StreamingResponse

from app.api.deps import DatabaseDep, SettingsDep
from app.api.problems import DATABASE_ERRORS, responses
from app.deprecation import mark_deprecated
from app.errors import Conflict
from app.plots.render import IMAGE_RESPONSE, MEDIA_TYPES, ImageFormat, render
from app.plots.schemas import PlotLink
from app.plots.study import Field, StudyPlotName, study_plots
from app.plots.units import UnitSystem
from app.studies import service
from app.studies.schemas import StudyOut, StudyPage, StudyPlotList, StudyRequest
from solver.studies import CURVE_FIELDS, TARGET_FIELD

router = APIRouter(prefix="/studies", tags=["studies"], responses=DATABASE_ERRORS)
CURSOR_PATTERN = "^st_[0-9a-f]{22}$"
"""Cursors are study ids (see app.db.tables.new_id)."""


@router.post("", status_code=202, responses={
    202: {"description": "Accepted: poll the Location", "headers": {
        "Location": {"description": "Path of the new study (GET it for progress and results)",
                     "schema": {"type": "string"}}}},
    **responses(400, 401, 413, 422)})
def submit_study(body: StudyRequest, response: Response, db: DatabaseDep,
                 settings: SettingsDep) -> StudyOut:
    """Queue a parameter study: every point of the axes, in chunks run by the workers."""
    out = service.submit(db, settings, body)
    response.headers["Location"] = f"/studies/{out.id}"
    mark_deprecated(response, body)
    return out


@router.get("", responses=responses(401, 422))
def list_studies(
    db: DatabaseDep,
    limit: Annotated[int, Query(ge=1, le=200, description="Page size (count)")] = 50,
    cursor: Annotated[str | None, Query(description="next_cursor of the previous page",
                                        pattern=CURSOR_PATTERN)] = None,
) -> StudyPage:
    """Studies, newest first, with their status and progress (no results; cursor paging)."""
    return service.list_page(db, limit=limit, cursor=cursor)


@router.get("/{study_id}", responses=responses(401, 404, 422))
def get_study(study_id: str, db: DatabaseDep,
              offset: Annotated[int, Query(ge=0, description="First result row (count)")] = 0,
              limit: Annotated[int | None, Query(ge=0, le=100_000, description=(
                  "Result rows per page (count); all when absent; 0 for progress only"))]
              = None) -> StudyOut:
    """Status, progress (with an estimate of the time left) and a page of the results; only
    the page is read, so ?limit=0 polls progress at the same cost for any study size."""
    return service.get(db, study_id, offset, limit)


@router.get(
    "/{study_id}/results.csv", response_class=StreamingResponse,
    responses={200: {"content": {"text/csv": {"schema": {"type": "string"}}},
                     "description": "index, one column per axis, the headline outputs, "
                                    "error; headers 'field [unit]' in the units asked for"},
               **responses(401, 404, 422)},
)
def get_study_csv(study_id: str, db: DatabaseDep,
                  units: Annotated[UnitSystem, Query(description=(
                      "Units of the columns: si (as the JSON) or imperial (mph, lbf/ft, "
                      "ft·lbf/ft, in, deg …); each header says its unit"))] = "si"
                  ) -> StreamingResponse:
    """The results table as CSV, headers ``field [unit]``, streamed row by row from the
    database."""
    return StreamingResponse(service.csv_lines(db, study_id, units), media_type="text/csv")


@router.post("/{study_id}/cancel", status_code=202,
             responses=responses(401, 404, 422))
def cancel_study(study_id: str, db: DatabaseDep) -> StudyOut:
    """Cancel the queued chunks of a study and ask running ones to stop."""
    return service.cancel(db, study_id)


@router.post("/{study_id}/resume", status_code=202, responses=responses(401, 404, 422))
def resume_study(study_id: str, db: DatabaseDep) -> StudyOut:
    """Queue the cancelled and failed chunks of a study again (after a fix on the server, or
    an infrastructure fault); the succeeded ones keep their results."""
    return service.resume(db, study_id)


@router.get("/{study_id}/plots", responses=responses(401, 404, 422))
def list_study_plots(study_id: str, db: DatabaseDep) -> StudyPlotList:
    """The plots this study has (by its kind and axes), with what each shows."""
    out = service.get(db, study_id, 0, 0)
    plots = study_plots(out.kind, [Field(a.field, a.unit) for a in out.axes], [],
                        curve_fields=frozenset(CURVE_FIELDS), target_field=TARGET_FIELD)
    return StudyPlotList(kind=out.kind, plots=[
        PlotLink(name=name, title=plot.title, url=f"/studies/{out.id}/plots/{name}.png")
        for name, plot in plots.items()])


@router.get(
    "/{study_id}/plots/{name}.{image_format}", response_class=Response,
    responses={200: IMAGE_RESPONSE, **responses(401, 404, 409, 422)},
)
def get_study_plot(study_id: str, name: StudyPlotName, image_format: ImageFormat,
                   db: DatabaseDep,
                   units: Annotated[UnitSystem, Query(description="si or imperial")] = "si"
                   ) -> Response:
    """A plot of the finished points: critical-speed, work, tradeoff or heat-map."""
    out = service.get(db, study_id)
    fields = [Field(a.field, a.unit) for a in out.axes]
    rows = [r.model_dump() for r in out.results]
    plots = study_plots(out.kind, fields, rows, units, frozenset(CURVE_FIELDS), TARGET_FIELD)
    if name not in plots:
        raise Conflict(f"a {out.kind} study over these axes has no {name!r} plot; it has: "
                       f"{', '.join(plots) or 'none'}")
    return Response(render(plots[name].draw(), image_format),
                    media_type=MEDIA_TYPES[image_format])
