"""Pictures of disc-finger grasps: the grown boundary, the finger discs and ``D*``.

The polygon is drawn as in :mod:`exactcap.plotting`, the grown boundary as a thin line
(offset edges and arcs), each grasp's fingers as discs of the true radius at their centres,
and, for grasps with a proven interval, the segment of length ``D*`` on the finger axis,
as in the paper's Fig. 8. Coordinates are the correctly rounded doubles of the exact ones.
"""

from __future__ import annotations

import math
from pathlib import Path
from typing import Any

from exactcap.discs.grasps import DiscAnalysis, DiscGrasp
from exactcap.discs.grown import GrownBoundary
from exactcap.plotting.grasps import (
    TYPE_COLOURS,
    GraspDrawing,
    draw_polygon,
    figure_for,
    finish_figure,
)

__all__ = ["draw_grown_boundary", "plot_disc_analysis"]


def draw_grown_boundary(ax: Any, boundary: GrownBoundary) -> None:
    """The grown boundary: offset edges as segments, arcs as circular arcs; corners dotted."""
    from matplotlib.patches import Arc

    r = float(boundary.radius)
    for piece in boundary.pieces:
        (x0, y0), (x1, y1) = (float(c) for c in piece.start), (float(c) for c in piece.end)
        if piece.kind == "edge":
            ax.plot([x0, x1], [y0, y1], color="#777777", linewidth=0.8, zorder=2)
            continue
        assert piece.centre is not None
        cx, cy = float(piece.centre[0]), float(piece.centre[1])
        start = math.degrees(math.atan2(y0 - cy, x0 - cx))
        end = math.degrees(math.atan2(y1 - cy, x1 - cx))
        ax.add_patch(
            Arc((cx, cy), 2 * r, 2 * r, theta1=start, theta2=end, color="#777777",
                linewidth=0.8, zorder=2)
        )  # fmt: skip
    for corner in boundary.corners:
        if corner.reflex:
            ax.plot(float(corner.point[0]), float(corner.point[1]), ".", color="#555555",
                    markersize=3, zorder=3)  # fmt: skip


def _draw(ax: Any, analysis: DiscAnalysis, grasp: DiscGrasp, label: str) -> None:
    from matplotlib.patches import Circle

    colour = TYPE_COLOURS[grasp.type]  # type: ignore[index]
    fingers = tuple((float(f[0]), float(f[1])) for f in grasp.fingers)
    for x, y in fingers:
        ax.add_patch(Circle((x, y), float(analysis.radius), facecolor=colour, alpha=0.35,
                            edgecolor=colour, linewidth=1.2, zorder=4))  # fmt: skip
    (ax_, ay), (bx, by) = fingers
    ax.plot([ax_, bx], [ay, by], color=colour, linewidth=0.8, linestyle=":", zorder=3)
    hi = None if grasp.interval is None else float(grasp.interval.hi)
    opening = GraspDrawing((fingers[0], fingers[1]), None, hi).opening_segment()
    if opening is not None:
        (x0, y0), (x1, y1) = opening
        ax.plot([x0, x1], [y0, y1], color=colour, linewidth=2.0, zorder=5,
                solid_capstyle="butt", label=label)  # fmt: skip
    else:
        ax.plot([], [], color=colour, linewidth=2.0, label=label)


def plot_disc_analysis(
    analysis: DiscAnalysis,
    path: str | Path | None = None,
    *,
    top: int | None = 3,
    types: set[int] | None = None,
    size: tuple[int, int] = (800, 600),
    dpi: int = 100,
    title: str | None = None,
    label_vertices: bool = False,
) -> Any:
    """Draw the polygon, its grown boundary and the first ``top`` immobilizing disc grasps.

    Grasps come in the analysis order (widest proven interval first, then the not covered
    ones); ``types`` keeps only those types (1, 2). Written to ``path`` (PNG, SVG or PDF)
    when given, reproducibly; returns the matplotlib figure.
    """
    figure, ax = figure_for(size, dpi, path)
    boundary = analysis.boundary
    draw_polygon(ax, boundary.polygon, label_vertices=label_vertices)
    draw_grown_boundary(ax, boundary)
    chosen = [g for g in analysis.grasps if types is None or g.type in types]
    for rank, grasp in enumerate(chosen if top is None else chosen[:top], start=1):
        text = f"{rank}. type {grasp.type}"
        if grasp.kind == "stretching":
            text += " stretching"
        if grasp.interval is not None:
            text += f", D*-d {float(grasp.interval.width):.4g}"
        elif grasp.kind == "squeezing":
            text += ", interval not covered"
        _draw(ax, analysis, grasp, text)
    name = boundary.polygon.name or "polygon"
    ax.set_title(title or f"{name}, r = {boundary.radius}", fontsize=9)
    return finish_figure(figure, ax, path, dpi)
