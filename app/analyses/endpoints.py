"""Routes of /analyses: parse, call the service, return."""

from __future__ import annotations

from typing import Annotated

from fastapi import APIRouter, Path, Query, Response

from app.analyses import service
from app.analyses.schemas import (
    AnalysisKind,
    AnalysisOut,
    AnalysisPage,
    AnalysisPlotName,
    CurvingRequest,
    PlotList,
    StabilityRequest,
    Status,
)
from app.api.deps import DatabaseDep, SettingsDep
from app.api.problems import DATABASE_ERRORS, responses
from app.deprecation import FlatFormRequest, mark_deprecated
from app.errors import Conflict, NotFound
from app.plots.analysis import analysis_plots
from app.plots.render import IMAGE_RESPONSE, MEDIA_TYPES, ImageFormat, render
from app.plots.schemas import PlotLink
from app.plots.units import UnitSystem

router = APIRouter(prefix="/analyses", tags=["analyses"], responses=DATABASE_ERRORS)
SUBMIT = {202: {"description": "Accepted: poll the Location", "headers": {
    "Location": {"description": "Path of the new analysis (GET it for status and result)",
                 "schema": {"type": "string"}}}}, **responses(400, 401, 413, 422)}
CURSOR_PATTERN = "^an_[0-9a-f]{22}$"
"""Cursors are analysis ids (see app.db.tables.new_id)."""


def _accepted(response: Response, body: FlatFormRequest, out: AnalysisOut) -> AnalysisOut:
    response.headers["Location"] = f"/analyses/{out.id}"
    mark_deprecated(response, body)
    return out


@router.post("/stability", status_code=202, responses=SUBMIT)
def submit_stability(body: StabilityRequest, response: Response, db: DatabaseDep,
                     settings: SettingsDep) -> AnalysisOut:
    """Queue a hunting-stability analysis (linear, or the freight wagon's nonlinear critical
    speed); poll the Location for the result."""
    return _accepted(response, body, service.submit(db, settings, body))


@router.post("/curving", status_code=202, responses=SUBMIT)
def submit_curving(body: CurvingRequest, response: Response, db: DatabaseDep,
                   settings: SettingsDep) -> AnalysisOut:
    """Queue a steady-state curving analysis; poll the Location for the result."""
    return _accepted(response, body, service.submit(db, settings, body))


@router.get("", responses=responses(401, 422))
def list_analyses(
    db: DatabaseDep,
    status: Annotated[Status | None, Query(description="Only analyses in this state")] = None,
    kind: Annotated[AnalysisKind | None, Query(
        description="Only this kind: stability or curving")] = None,
    limit: Annotated[int, Query(ge=1, le=200, description="Page size (count)")] = 50,
    cursor: Annotated[str | None, Query(description="next_cursor of the previous page",
                                        pattern=CURSOR_PATTERN)] = None,
) -> AnalysisPage:
    """Analyses, newest first, with cursor pagination."""
    return service.list_page(db, status=status, kind=kind, limit=limit, cursor=cursor)


@router.get("/{analysis_id}", responses=responses(401, 404, 422))
def get_analysis(analysis_id: str, db: DatabaseDep) -> AnalysisOut:
    """Status, timings and the result or error of one analysis."""
    return service.get(db, analysis_id)


@router.post("/{analysis_id}/cancel", status_code=202,
             responses=responses(401, 404, 422))
def cancel_analysis(analysis_id: str, db: DatabaseDep) -> AnalysisOut:
    """Cancel a queued analysis now, or ask its worker to stop a running one."""
    return service.cancel(db, analysis_id)


def _plot_links(out: AnalysisOut) -> PlotList:
    if out.result is None:
        return PlotList(result_type=None, plots=[])
    return PlotList(result_type=out.result.type, plots=[
        PlotLink(name=name, title=plot.title, url=f"/analyses/{out.id}/plots/{name}.png")
        for name, plot in analysis_plots(out.result).items()])


@router.get("/{analysis_id}/plots", responses=responses(401, 404, 422))
def list_analysis_plots(analysis_id: str, db: DatabaseDep) -> PlotList:
    """The plots that exist for this analysis's result type (empty until it succeeds)."""
    return _plot_links(service.get(db, analysis_id))


@router.get(
    "/{analysis_id}/plots/{name}.{image_format}", response_class=Response,
    responses={200: IMAGE_RESPONSE, **responses(401, 404, 409, 422)},
)
def get_analysis_plot(
    analysis_id: str,
    name: Annotated[AnalysisPlotName, Path(
        description="A name listed by GET /analyses/{id}/plots (each result type has its "
                    "own: LinearPlotName, NonlinearPlotName, CurvingPlotName)")],
    image_format: ImageFormat, db: DatabaseDep,
    units: Annotated[UnitSystem, Query(description="si or imperial")] = "si",
) -> Response:
    """One plot of the result: the names depend on the result type (see .../plots)."""
    out = service.get(db, analysis_id)
    if out.result is None:
        raise Conflict(f"analysis {analysis_id} has no result (status {out.status})")
    plots = analysis_plots(out.result, units)
    if name not in plots:
        raise NotFound("plot", name, detail=f"a {out.result.type} result has no {name!r} "
                                            f"plot; it has: {', '.join(plots)}")
    return Response(render(plots[name].draw(), image_format),
                    media_type=MEDIA_TYPES[image_format])
