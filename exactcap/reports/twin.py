"""Reports of the float twin's analysis (``analyse --engine float``): text and JSON.

In the layout of :mod:`exactcap.reports.grasps`, with the twin's floats where the exact
report has exact strings, and a line or key saying which side produced it.
"""

from __future__ import annotations

from typing import Any

from exactcap._version import __version__
from exactcap.geometry.polygon import Polygon
from exactcap.grasps.model import features_label
from exactcap.reports.formatting import feature_document, printable, short_float, text_table

__all__ = ["float_analysis_document", "render_float_report"]


def render_float_report(analysis: Any, polygon: Any) -> str:
    """The float twin's result as text, in the layout of :func:`render_report`.

    ``analysis`` is a :class:`exactcap.robustness.float_twin.FloatAnalysis` of ``polygon``'s
    doubles.
    """

    def point(p: tuple[float, float]) -> str:
        return f"({p[0]!r}, {p[1]!r})"

    lines = [
        f"{printable(polygon.name or 'polygon')}: {len(polygon)} vertices "
        "(float64 twin on the nearest doubles; not exact)",
        "",
    ]
    rows = []
    for rank, grasp in enumerate(analysis.ranked, start=1):
        interval = grasp.interval
        rows.append(
            [
                str(rank),
                str(int(grasp.type)),
                features_label(grasp.features),
                ", ".join(point(p) for p in grasp.fingers),
                short_float(interval.lo),
                short_float(interval.hi),
                short_float(interval.width),
            ]
        )
    if rows:
        lines.append("Immobilizing squeezing grasps, widest capturing interval first:")
        lines += text_table(["#", "type", "features", "fingers", "lo", "hi", "width"], rows)
    else:
        lines.append("No immobilizing squeezing grasp (type 1 or 2).")
    others = [
        [str(int(g.type)), g.kind.value, features_label(g.features)]
        for g in analysis.grasps
        if g.interval is None
    ]
    if others:
        lines += [
            "",
            "Other equilibrium grasps:",
            *text_table(["type", "kind", "features"], others),
        ]
    return "\n".join(lines) + "\n"


def float_analysis_document(analysis: Any, polygon: Polygon) -> dict[str, Any]:
    """The float twin's result in the shape of :func:`analysis_document`.

    Exact strings become the twin's floats (``lo_squared`` is a number here); the
    ``"engine"`` key says which side produced it. ``analysis`` is a
    :class:`exactcap.robustness.float_twin.FloatAnalysis` of ``polygon``'s nearest doubles.
    """
    grasps = []
    for grasp in analysis.grasps:
        document: dict[str, Any] = {
            "type": int(grasp.type),
            "kind": grasp.kind.value,
            "immobilizing": grasp.immobilizing,
            "features": [feature_document(feature) for feature in grasp.features],
            "fingers": None if grasp.fingers is None else [list(p) for p in grasp.fingers],
        }
        if grasp.family is not None:
            document["family"] = [[list(p) for p in segment] for segment in grasp.family]
        document["distance_squared"] = grasp.distance_squared
        if grasp.interval is not None:
            interval = grasp.interval
            document["interval"] = {
                "lo_squared": interval.lo_squared,
                "hi_squared": interval.hi_squared,
                "lo": interval.lo,
                "hi": interval.hi,
                "width": interval.width,
            }
        grasps.append(document)
    return {
        "exactcap": __version__,
        "engine": "float64 twin on the nearest doubles of the input",
        "polygon": {
            "name": polygon.name,
            "vertices": len(polygon),
            "orientation": "counterclockwise"
            if analysis.ring.counterclockwise_input
            else "clockwise",
        },
        "grasps": grasps,
    }
