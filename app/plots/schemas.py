"""The listing of plots that ``GET /analyses/{id}/plots`` and ``GET /studies/{id}/plots``
return."""

from __future__ import annotations

from pydantic import BaseModel, Field


class PlotLink(BaseModel):
    """One plot of an analysis's result or of a study."""

    name: str = Field(description="Plot name, e.g. damping")
    title: str = Field(description="What the plot shows")
    url: str = Field(description="Path of the PNG (.svg for SVG; ?units=imperial for US units)")
