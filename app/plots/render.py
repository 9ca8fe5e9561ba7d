"""Figure to bytes: PNG or SVG, with the non-interactive Agg backend.

matplotlib is imported by the first figure drawn (:func:`new_figure`), not with the plot
modules: the API, the workers and the CLI import these for their plot names and units, and
most processes never draw (≈ 0.8 s of CPU saved per ``raildyn serve``)."""

from __future__ import annotations

import io
from collections.abc import Callable
from typing import TYPE_CHECKING, Literal, NamedTuple

if TYPE_CHECKING:
    from matplotlib.axes import Axes
    from matplotlib.figure import Figure

ImageFormat = Literal["png", "svg"]
MEDIA_TYPES = {"png": "image/png", "svg": "image/svg+xml"}
IMAGE_RESPONSE = {
    "description": "The plot (bytes: PNG or SVG, by the extension)",
    "content": {media: {"schema": {"type": "string", "format": "binary"}}
                for media in MEDIA_TYPES.values()},
}
"""OpenAPI 200 response of a plot route: binary images only, so clients download bytes."""


class Plot(NamedTuple):
    """A plot that can be drawn: its title (what ``.../plots`` lists) and the function that
    draws it, called only when the plot is asked for."""

    title: str
    draw: Callable[[], Figure]


def new_figure(width: float = 7.0, height: float = 4.5) -> Figure:
    """A figure not attached to any GUI (safe in worker processes and threads)."""
    import matplotlib

    matplotlib.use("Agg")
    from matplotlib.figure import Figure

    return Figure(figsize=(width, height), layout="constrained")


def unique_legend(axis: Axes) -> None:
    """The axis's legend with each label once (a diagram's branches repeat theirs)."""
    handles, labels = axis.get_legend_handles_labels()
    unique = dict(zip(labels, handles))
    axis.legend(unique.values(), unique.keys(), fontsize="small")


def render(figure: Figure, image_format: ImageFormat) -> bytes:
    """The figure encoded as PNG (150 dpi) or SVG."""
    if image_format not in MEDIA_TYPES:
        raise ValueError(f"unknown image format {image_format!r}; use png or svg")
    buffer = io.BytesIO()
    figure.savefig(buffer, format=image_format, dpi=150)
    return buffer.getvalue()
