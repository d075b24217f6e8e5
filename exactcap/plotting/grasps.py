"""Pictures of grasps (matplotlib): the polygon, the fingers and the capturing interval.

Drawn as in the paper's Fig. 8: the fingers of the immobilizing configuration are circles
(markers: exactcap's fingers are points, the paper's discs reduced to their centres), and
the capturing interval's largest opening ``D*`` is a solid segment on the grasp axis,
centred on the fingers' midpoint and ``D*`` long: the fingers may be placed anywhere up to
that far apart and closing still brings the object to this grasp. The dotted segment joins
the two fingers. Type-3 grasps (a family) are drawn as the two segments the fingers
sweep.

Colours tell grasp types apart (:data:`TYPE_COLOURS`) or, in :func:`plot_check`, the
checker's verdicts (:data:`VERDICT_COLOURS`). Floats appear only here, for drawing: every
coordinate drawn is the correctly rounded double of an exact result, and ``D*`` is the
correctly rounded square root of the exact ``D*^2``. Needs matplotlib
(``pip install '.[plot]'``). Figures written to a file are bare matplotlib
``Figure`` objects, so no display and no pyplot state is involved; without a path the figure
is a pyplot one, for notebooks and interactive use.

Cost: O(n + k) drawing calls for ``k`` grasps, after the analysis.
"""

from __future__ import annotations

import math
from collections.abc import Mapping, Sequence
from dataclasses import dataclass
from pathlib import Path
from typing import TYPE_CHECKING, Any, Literal

from exactcap.arithmetic.radicals import nearest_float, nearest_float_sqrt
from exactcap.geometry.polygon import Polygon
from exactcap.grasps.analysis import Analysis
from exactcap.grasps.equilibrium import GraspKind
from exactcap.grasps.model import Feature, Grasp, GraspType, features_label

if TYPE_CHECKING:
    from exactcap.robustness.checker import CheckReport
    from exactcap.robustness.decision_records import DecisionRecord
    from exactcap.robustness.float_twin import FloatGrasp

__all__ = [
    "TYPE_COLOURS",
    "VERDICT_COLOURS",
    "GraspDrawing",
    "draw_cone",
    "draw_decisions",
    "draw_grasp",
    "draw_polygon",
    "gallery",
    "plot_analysis",
    "plot_check",
]

FloatPoint = tuple[float, float]
GraspChoice = Literal["ranked", "all"]

#: One colour per grasp type (types 1 and 2, the immobilizing ones, are red and blue).
TYPE_COLOURS: Mapping[GraspType, str] = {
    GraspType.CONCAVE_CONCAVE: "#d62728",
    GraspType.CONCAVE_EDGE: "#1f77b4",
    GraspType.PARALLEL_EDGES: "#7f7f7f",
    GraspType.CONVEX_EDGE: "#9467bd",
    GraspType.CONVEX_CONCAVE: "#8c564b",
    GraspType.CONVEX_CONVEX: "#bcbd22",
}
#: One colour per checker verdict (:mod:`exactcap.robustness.checker`).
VERDICT_COLOURS: Mapping[str, str] = {
    "certified": "#2ca02c",
    "fragile": "#ff7f0e",
    "wrong": "#d62728",
}


@dataclass(frozen=True, slots=True)
class GraspDrawing:
    """What is drawn for one grasp, in doubles: fingers, or a family's two segments, and ``D*``."""

    fingers: tuple[FloatPoint, FloatPoint] | None
    family: tuple[tuple[FloatPoint, FloatPoint], tuple[FloatPoint, FloatPoint]] | None
    largest_opening: float | None

    @classmethod
    def of_grasp(cls, grasp: Grasp) -> GraspDrawing:
        """The drawing of an exact grasp (every number correctly rounded)."""

        def point(p: tuple[Any, Any]) -> FloatPoint:
            return (nearest_float(p[0]), nearest_float(p[1]))

        fingers = (
            None if grasp.fingers is None else (point(grasp.fingers[0]), point(grasp.fingers[1]))
        )
        family = None
        if grasp.family is not None:
            (a0, a1), (b0, b1) = grasp.family
            family = ((point(a0), point(a1)), (point(b0), point(b1)))
        opening = None if grasp.interval is None else nearest_float_sqrt(grasp.interval.hi_squared)
        return cls(fingers, family, opening)

    def opening_segment(self) -> tuple[FloatPoint, FloatPoint] | None:
        """The segment of length ``D*`` on the finger axis, centred on the fingers' midpoint."""
        if self.fingers is None or self.largest_opening is None:
            return None
        (ax, ay), (bx, by) = self.fingers
        length = math.hypot(bx - ax, by - ay)
        if length == 0:
            return None
        half = self.largest_opening / 2
        ux, uy = (bx - ax) / length, (by - ay) / length
        mx, my = (ax + bx) / 2, (ay + by) / 2
        return ((mx - ux * half, my - uy * half), (mx + ux * half, my + uy * half))

    @classmethod
    def of_float_grasp(cls, grasp: FloatGrasp) -> GraspDrawing:
        """The drawing of a grasp found by the float twin (its own doubles)."""
        opening = None if grasp.interval is None else grasp.interval.hi
        return cls(grasp.fingers, grasp.family, opening)


def _new_figure(
    figsize: tuple[float, float], dpi: int, to_file: bool, **grid: Any
) -> tuple[Any, Any]:
    """A figure and its axes: a bare ``Figure`` for files (no pyplot state, no backend
    switch), a pyplot figure for display (notebooks show it with ``plt.show()``)."""
    if to_file:
        from matplotlib.figure import Figure

        figure = Figure(figsize=figsize, dpi=dpi)
        return figure, figure.subplots(**grid)
    import matplotlib.pyplot as plt

    return plt.subplots(figsize=figsize, dpi=dpi, **grid)


def _extent(polygon: Polygon) -> float:
    xs = [nearest_float(x) for x, _ in polygon.vertices]
    ys = [nearest_float(y) for _, y in polygon.vertices]
    return max(max(xs) - min(xs), max(ys) - min(ys)) or 1.0


def draw_polygon(ax: Any, polygon: Polygon, *, label_vertices: bool = False) -> None:
    """The polygon filled light grey, its concave vertices dotted, optionally numbered."""
    points = [(nearest_float(x), nearest_float(y)) for x, y in polygon.vertices]
    xs = [p[0] for p in points] + [points[0][0]]
    ys = [p[1] for p in points] + [points[0][1]]
    ax.fill(xs, ys, facecolor="#eeeeee", edgecolor="#333333", linewidth=1.0, zorder=1)
    reflex = sorted(polygon.reflex_vertices)
    ax.scatter(
        [points[i][0] for i in reflex],
        [points[i][1] for i in reflex],
        s=6,
        color="#333333",
        zorder=2,
    )
    if label_vertices:
        for index, (x, y) in enumerate(points):
            ax.annotate(
                str(index),
                (x, y),
                fontsize=6,
                color="#555555",
                xytext=(2, 2),
                textcoords="offset points",
            )
    ax.set_aspect("equal")
    ax.axis("off")


def draw_cone(ax: Any, polygon: Polygon, vertex: int, *, length: float | None = None) -> None:
    """The cone of a vertex's lines of force (paper Fig. 2): its edges' inward normals.

    Drawn as two rays from the vertex along the normals, ``length`` long (default 40% of
    the polygon's extent), with the open cone between them shaded. ``vertex`` is a user
    index of a vertex that was not merged away.
    """
    ring = polygon.ring
    if vertex not in ring.user_vertex:
        raise ValueError(f"vertex {vertex} is not a vertex of the polygon's ring (merged?)")
    k = ring.user_vertex.index(vertex)
    x, y = (nearest_float(c) for c in ring.points[k])
    reach = length if length is not None else 0.4 * _extent(polygon)
    ends = []
    for dx, dy in (ring.cone_a[k], ring.cone_b[k]):
        norm = math.hypot(dx, dy)
        ends.append((x + reach * dx / norm, y + reach * dy / norm))
    for ex, ey in ends:
        ax.plot([x, ex], [y, ey], color="#555555", linewidth=0.8, linestyle="--", zorder=2)
    ax.fill(
        [x, ends[0][0], ends[1][0]],
        [y, ends[0][1], ends[1][1]],
        color="#999999",
        alpha=0.15,
        zorder=2,
    )


def draw_grasp(
    ax: Any,
    polygon: Polygon,
    grasp: Grasp | GraspDrawing,
    *,
    colour: str | None = None,
    label: str | None = None,
    linestyle: str = "-",
) -> None:
    """One grasp as in the paper's Fig. 8: finger circles and the ``D*`` segment.

    ``grasp`` is an exact :class:`~exactcap.grasps.model.Grasp` (coloured by its type unless
    ``colour`` is given) or a prepared :class:`GraspDrawing`. The circles' radius is 2% of
    the polygon's extent, a marker size rather than a finger radius.
    """
    from matplotlib.patches import Circle

    if isinstance(grasp, Grasp):
        colour = colour or TYPE_COLOURS[grasp.type]
        drawing = GraspDrawing.of_grasp(grasp)
    else:
        colour = colour or "#333333"
        drawing = grasp
    if drawing.family is not None:
        for (x0, y0), (x1, y1) in drawing.family:
            ax.plot([x0, x1], [y0, y1], color=colour, linewidth=3, alpha=0.6, zorder=3, label=label)
            label = None
        return
    if drawing.fingers is None:
        return
    (ax_, ay), (bx, by) = drawing.fingers
    radius = 0.02 * _extent(polygon)
    for x, y in drawing.fingers:
        ax.add_patch(
            Circle(
                (x, y),
                radius,
                facecolor="none",
                edgecolor=colour,
                linewidth=1.5,
                linestyle=linestyle,
                zorder=4,
            )
        )
    ax.plot([ax_, bx], [ay, by], color=colour, linewidth=0.8, linestyle=":", zorder=3)
    opening = drawing.opening_segment()
    if opening is not None:
        (x0, y0), (x1, y1) = opening
        ax.plot(
            [x0, x1],
            [y0, y1],
            color=colour,
            linewidth=2.0,
            linestyle=linestyle,
            zorder=5,
            solid_capstyle="butt",
            label=label,
        )
    elif label is not None:  # no interval: let the finger axis carry the legend entry
        ax.plot([], [], color=colour, linewidth=2.0, linestyle=linestyle, label=label)


def _grasp_label(rank: int, grasp: Grasp) -> str:
    text = f"{rank}. type {int(grasp.type)}"
    if grasp.kind is GraspKind.STRETCHING:
        text += " stretching"
    text += f" {features_label(grasp.features)}"
    if grasp.interval is not None:
        text += f", D*-d {grasp.interval.width:.4g}"
    return text


def _selected(
    analysis: Analysis, grasps: GraspChoice, top: int | None, types: set[int] | None
) -> list[Grasp]:
    source = analysis.ranked if grasps == "ranked" else analysis.grasps
    chosen = [g for g in source if types is None or int(g.type) in types]
    return chosen if top is None else chosen[:top]


def figure_for(size: tuple[int, int], dpi: int, path: str | Path | None) -> tuple[Any, Any]:
    """A figure of ``size`` pixels at ``dpi`` (bare, for files, when ``path`` is given)."""
    if size[0] <= 0 or size[1] <= 0 or dpi <= 0:
        raise ValueError(f"size and dpi must be positive, got {size[0]}x{size[1]} at {dpi} dpi")
    return _new_figure((size[0] / dpi, size[1] / dpi), dpi, path is not None)


def finish_figure(figure: Any, ax: Any, path: str | Path | None, dpi: int) -> Any:
    """Legend outside the axes, margins, and the reproducible file when ``path`` is given."""
    if ax.get_legend_handles_labels()[0]:
        ax.legend(loc="upper left", fontsize=7, frameon=False, bbox_to_anchor=(1.0, 1.0))
    figure.subplots_adjust(left=0.02, right=0.70, top=0.92, bottom=0.02)
    if path is not None:
        _save(figure, path, dpi)
    return figure


def _save(figure: Any, path: str | Path, dpi: int) -> None:
    """Write the figure reproducibly: no dates, fixed SVG ids."""
    import matplotlib

    with matplotlib.rc_context({"svg.hashsalt": "exactcap"}):
        figure.savefig(str(path), dpi=dpi, metadata=_metadata(Path(path).suffix.lower()))


def _metadata(suffix: str) -> dict[str, Any] | None:
    if suffix == ".svg":
        return {"Date": None}
    if suffix == ".pdf":
        return {"CreationDate": None, "ModDate": None}
    if suffix == ".png":
        return {"Software": None}
    return None


def plot_analysis(
    analysis: Analysis,
    path: str | Path | None = None,
    *,
    grasps: GraspChoice = "ranked",
    top: int | None = 3,
    types: set[int] | None = None,
    size: tuple[int, int] = (800, 600),
    dpi: int = 100,
    title: str | None = None,
    label_vertices: bool = False,
) -> Any:
    """Draw the polygon with its first ``top`` grasps (all of them when ``top`` is None).

    ``grasps="ranked"`` takes the immobilizing squeezing grasps widest interval first (the
    paper's ranking); ``"all"`` every grasp in output order. ``types`` keeps only those
    grasp types. Written to ``path`` (PNG, SVG or PDF by its suffix) when given, exactly
    ``size`` pixels at ``dpi`` for PNG; returns the matplotlib figure.
    """
    figure, ax = figure_for(size, dpi, path)
    draw_polygon(ax, analysis.polygon, label_vertices=label_vertices)
    for rank, grasp in enumerate(_selected(analysis, grasps, top, types), start=1):
        draw_grasp(ax, analysis.polygon, grasp, label=_grasp_label(rank, grasp))
    ax.set_title(title or (analysis.polygon.name or "polygon"), fontsize=9)
    return finish_figure(figure, ax, path, dpi)


def _feature_key(features: tuple[Feature, Feature]) -> tuple[tuple[str, int], ...]:
    return tuple((type(f).__name__, f.index) for f in features)


def plot_check(
    report: CheckReport,
    path: str | Path | None = None,
    *,
    size: tuple[int, int] = (800, 600),
    dpi: int = 100,
    title: str | None = None,
) -> Any:
    """Every grasp the checker judged, coloured by verdict (:data:`VERDICT_COLOURS`).

    Grasps the exact core found are drawn from the exact result (solid); grasps only the
    float twin found are drawn from the twin's doubles (dashed), since they do not exist.
    """
    figure, ax = figure_for(size, dpi, path)
    polygon = report.polygon
    draw_polygon(ax, polygon, label_vertices=True)
    exact = {(g.kind, _feature_key(g.features)): g for g in report.exact.grasps}
    twin = {(g.kind, _feature_key(g.features)): g for g in report.twin.grasps}
    for checked in report.grasps:
        key = (checked.kind, _feature_key(checked.features))
        label = f"{checked.verdict}: {features_label(checked.features)} ({checked.found_by})"
        colour = VERDICT_COLOURS[checked.verdict]
        if key in exact:
            draw_grasp(ax, polygon, exact[key], colour=colour, label=label)
        elif key in twin:
            drawing = GraspDrawing.of_float_grasp(twin[key])
            draw_grasp(ax, polygon, drawing, colour=colour, label=label, linestyle="--")
    ax.set_title(title or f"float twin vs exact: {polygon.name or 'polygon'}", fontsize=9)
    return finish_figure(figure, ax, path, dpi)


def draw_decisions(ax: Any, records: Sequence[DecisionRecord], *, reach: float = 3.0) -> None:
    """A picture of float decisions: each float value against its proven error bound.

    One row per record, in units of the record's own bound: the bar is ``float value +-
    bound`` (where the exact value of the evaluated expression must lie), the cross is the
    exact value on the exact input. A bar clear of zero is a certified sign; a bar across
    zero is an uncertified decision, fragile if the cross is on the float value's side (or
    on zero when zero is what was asked) and flipped if not. Values beyond ``reach`` bounds
    are drawn at the edge as triangles. Colours: certified green, fragile orange, flipped red.
    """
    colours = {"certified": "#2ca02c", "fragile": "#ff7f0e", "flipped": "#d62728"}

    def scaled(value: float, bound: float) -> float:
        if bound == 0:  # evaluated exactly: any nonzero value is beyond every reach
            return 0.0 if value == 0 else math.copysign(math.inf, value)
        return value / bound

    for row, record in enumerate(records):
        colour = colours[record.status]
        centre = scaled(record.float_value, record.bound)
        exact = scaled(nearest_float(record.exact_value), record.bound)
        if abs(centre) > reach:
            ax.plot(math.copysign(reach, centre), row, ">" if centre > 0 else "<", color=colour)
        else:
            ax.errorbar(
                centre, row, xerr=1.0 if record.bound else 0.0, fmt="o", color=colour, capsize=3
            )
        if abs(exact) <= reach:
            ax.plot(exact, row, "x", color="#000000", markersize=7)
    ax.axvline(0.0, color="#333333", linewidth=0.8)
    ax.set_xlim(-reach * 1.05, reach * 1.05)
    ax.set_ylim(-0.5, len(records) - 0.5)
    ax.set_yticks(range(len(records)))
    ax.set_yticklabels([f"{r.subject}: {r.name}" for r in records], fontsize=6)
    ax.set_xlabel("value / error bound (o float +- bound, x exact)", fontsize=8)


def gallery(
    analyses: Sequence[Analysis],
    path: str | Path | None = None,
    *,
    columns: int = 4,
    top: int = 1,
    size_per_panel: tuple[int, int] = (300, 300),
    dpi: int = 100,
) -> Any:
    """A grid of polygons, each with its ``top`` widest-interval grasps and its counts."""
    if columns <= 0:
        raise ValueError(f"columns must be positive, got {columns}")
    rows = max(1, math.ceil(len(analyses) / columns))
    figsize = (columns * size_per_panel[0] / dpi, rows * size_per_panel[1] / dpi)
    figure, axes = _new_figure(
        figsize, dpi, path is not None, nrows=rows, ncols=columns, squeeze=False
    )
    for index, ax in enumerate(axes.flat):
        if index >= len(analyses):
            ax.axis("off")
            continue
        analysis = analyses[index]
        draw_polygon(ax, analysis.polygon)
        for grasp in list(analysis.ranked)[:top]:
            draw_grasp(ax, analysis.polygon, grasp)
        squeezing = analysis.counts()[GraspKind.SQUEEZING]
        ones = squeezing.get(GraspType.CONCAVE_CONCAVE, 0)
        twos = squeezing.get(GraspType.CONCAVE_EDGE, 0)
        ax.set_title(f"{analysis.polygon.name or index}: {ones} type-1, {twos} type-2", fontsize=7)
    figure.tight_layout()
    if path is not None:
        _save(figure, path, dpi)
    return figure
