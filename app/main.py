"""The FastAPI application: routers, problem+json errors, body size and rate limits, bearer
token."""

from __future__ import annotations

from fastapi import Depends, FastAPI

from app import ui
from app.analyses.endpoints import router as analyses_router
from app.api import document, health, metrics, problems
from app.api.access_log import AccessLog
from app.api.compute import ComputePool
from app.api.deps import reject_unknown_query, require_token
from app.api.limits import BodyLimit
from app.api.server_files import RefuseServerFiles
from app.api.slow_body import SlowBodyTimeout
from app.contact.endpoints import router as contact_router
from app.db.engine import Database
from app.presets.endpoints import router as presets_router
from app.settings import Settings
from app.studies.endpoints import router as studies_router

DESCRIPTION = """\
Hunting stability (linear models of the MIT report and Garg & Dukkipati ch. 7, the freight
wagon's nonlinear critical speed), steady-state curving (MIT report Ch. 4, App. F-H) and
wheel/rail contact (equivalent conicity EN 15302) of rail vehicles as a service. Submit an
analysis or a parameter study, get 202 and a Location, poll it; presets name the report's
vehicles. Numbers are SI; request fields also accept strings with units ("1.35e5 lbf/ft",
"120 mph", a cant deficiency "3 in").
Errors are RFC 9457 problem+json. When the server sets RAILDYN_API_TOKEN every endpoint except
/health needs `Authorization: Bearer <token>`.
"""


def create_app(settings: Settings | None = None) -> FastAPI:
    settings = settings or Settings()
    app = FastAPI(title="raildyn", version="0.1.0", description=DESCRIPTION,
                  generate_unique_id_function=lambda route: route.name,
                  docs_url=None, redoc_url=None)  # served offline by app.ui
    app.state.settings = settings
    app.state.db = Database(settings.database_url)
    app.state.compute = ComputePool(settings.compute_threads, settings.compute_queue)
    strict = Depends(reject_unknown_query)
    guarded = [Depends(require_token), strict]
    app.include_router(health.router, dependencies=[strict])
    app.state.metrics = metrics.Metrics(app.state.db, settings)
    for router in (health.ready_router, metrics.router, analyses_router, studies_router,
                   presets_router, contact_router):
        app.include_router(router, dependencies=guarded)
    ui.install(app)
    problems.install(app)
    app.add_middleware(RefuseServerFiles)
    app.add_middleware(BodyLimit, max_bytes=settings.max_body_bytes)
    app.add_middleware(SlowBodyTimeout, min_rate=settings.min_body_rate)
    app.add_middleware(AccessLog, metrics=app.state.metrics)
    # FastAPI's documented way to customise the schema is to replace the method on the
    # instance; mypy rejects assigning to a method, and there is no typed hook for it
    app.openapi = lambda: document.openapi(app)  # type: ignore[method-assign]  # FastAPI's documented way to replace the OpenAPI builder
    return app
