"""Text and JSON output of a disc-finger analysis: exact expressions next to floats.

Exact values are printed as expressions in square roots (``4 + sqrt(2)/5``), floats
correctly rounded from them to 10 significant digits in text and in full in JSON. The order
is the analysis order, so the output is deterministic.
"""

from __future__ import annotations

from collections.abc import Callable
from typing import Any

from exactcap._version import __version__
from exactcap.arithmetic.rationals import format_rational
from exactcap.arithmetic.surds import Surd, SurdPoint
from exactcap.discs.grasps import DiscAnalysis, DiscGrasp
from exactcap.progress import task
from exactcap.reports.formatting import polygon_summary, printable

__all__ = ["disc_document", "render_disc_report"]

NOT_COVERED = (
    "not covered: an arc of the grown boundary meets a finger's corner (IV-B needs straight pieces)"
)


#: Exact expressions longer than this are shown in text as their rounded float, ``~x``.
SHORT_EXACT = 60


def _short(value: Surd, full: bool) -> str | None:
    """The exact expression, if it is short (or ``full``), else None."""
    if full:
        return str(value)
    return None if value.text_longer_than(SHORT_EXACT) else str(value)


def _number(value: Surd, full: bool) -> str:
    """The exact expression where short, else ``~`` and the correctly rounded float."""
    exact = _short(value, full)
    return exact if exact is not None else f"~{_approx(value)}"


def _point(point: SurdPoint, full: bool = True) -> str:
    return f"({_number(point[0], full)}, {_number(point[1], full)})"


def _equals(name: str, value: Surd, full: bool) -> str:
    """``name = exact ~ float``, or ``name ~ float`` when the exact form is long."""
    exact = _short(value, full)
    if exact is None:
        return f"{name} ~ {_approx(value)}"
    return f"{name} = {exact} ~ {_approx(value)}"


def _approx(value: Surd) -> str:
    return f"{float(value):.10g}"


def _feature(analysis: DiscAnalysis, feature: tuple[str, int]) -> str:
    boundary = analysis.boundary
    kind, index = feature
    if kind == "corner":
        return boundary.describe_corner(boundary.corners[index])
    return boundary.describe_piece(index)


def _features(analysis: DiscAnalysis, grasp: DiscGrasp) -> list[str]:
    boundary = analysis.boundary
    first = boundary.describe_corner(boundary.corners[grasp.first])
    if grasp.type == 1:
        return [first, boundary.describe_corner(boundary.corners[grasp.second])]
    return [first, boundary.describe_piece(grasp.second)]


def render_disc_report(analysis: DiscAnalysis, *, full_exact: bool = False) -> str:
    """The human-readable report of :func:`exactcap.discs.grasps.analyse_disc`.

    Exact values longer than :data:`SHORT_EXACT` characters are shown as their correctly
    rounded float (``~x``) unless ``full_exact``; the JSON document always has them whole."""
    boundary = analysis.boundary
    polygon = boundary.polygon
    reflex = [c for c in boundary.corners if c.reflex]
    name = printable(polygon.name or "polygon")
    lines = [
        f"{name}: {len(polygon)} vertices, "
        f"disc fingers of radius {format_rational(analysis.radius)}",
        f"grown boundary: {len(boundary.pieces)} pieces, {len(reflex)} reflex corners",
    ]
    for corner in reflex:
        lines.append(
            f"  corner {corner.index}: {boundary.describe_corner(corner)} "
            f"at {_point(corner.point, full_exact)}"
        )
    lines.append("")
    if not analysis.grasps:
        lines.append("No type-1 or type-2 grasp.")
    total = len(analysis.grasps) + len(analysis.others)
    with task("laying out the report (disc grasps)", total) as advance:
        _grasp_lines(analysis, lines, advance, full_exact)
    squeezing = [g for g in analysis.grasps if g.kind == "squeezing"]
    lines.append("")
    lines.append(
        f"squeezing: type 1: {sum(g.type == 1 for g in squeezing)}, "
        f"type 2: {sum(g.type == 2 for g in squeezing)} "
        f"({sum(g.covered for g in squeezing)} with a proven interval); "
        f"stretching type 1: {len(analysis.grasps) - len(squeezing)}; "
        + ", ".join(f"type {t}: {sum(o.type == t for o in analysis.others)}" for t in (3, 4, 5, 6))
    )
    return "\n".join(lines) + "\n"


def _grasp_lines(
    analysis: DiscAnalysis, lines: list[str], advance: Callable[[int], None], full: bool
) -> None:
    """The report's lines for each grasp and each other equilibrium, appended to ``lines``."""
    boundary = analysis.boundary
    for number, grasp in enumerate(analysis.grasps, start=1):
        advance(1)
        first, second = _features(analysis, grasp)
        lines.append(f"#{number} type {grasp.type} {grasp.kind}, immobilizing: {first}; {second}")
        lines.append(
            f"   fingers {_point(grasp.fingers[0], full)} and {_point(grasp.fingers[1], full)}"
        )
        distance = boundary.tower.sqrt(grasp.distance2)
        if grasp.interval is not None:
            interval = grasp.interval
            lines.append(f"   {_equals('lo', interval.lo, full)}")
            lines.append(
                f"   {_equals('hi', interval.hi, full)} (D* at the {interval.attained_by})"
            )
            lines.append(f"   width ~ {_approx(interval.width)}")
        elif grasp.kind == "squeezing":
            lines.append(f"   {_equals('lo', distance, full)}")
            lines.append(f"   hi: {NOT_COVERED}")
        else:
            lines.append(f"   {_equals('d', distance, full)}")
    if analysis.others:
        lines.append("")
        lines.append("Other squeezing equilibria (not immobilizing):")
    for other in analysis.others:
        advance(1)
        first, second = (_feature(analysis, f) for f in other.features)
        distance = boundary.tower.sqrt(other.distance2)
        if other.family is not None:
            where = " | ".join(f"{_point(a, full)}-{_point(b, full)}" for a, b in other.family)
        else:
            assert other.fingers is not None
            where = f"{_point(other.fingers[0], full)}, {_point(other.fingers[1], full)}"
        lines.append(f"  type {other.type}: {first}; {second}: {where}; d ~ {_approx(distance)}")


def _exact(value: Surd) -> dict[str, Any]:
    return {"exact": str(value), "float": float(value)}


def disc_document(analysis: DiscAnalysis) -> dict[str, Any]:
    """The JSON document of a disc-finger analysis (``exactcap analyse --radius R --json``)."""
    boundary = analysis.boundary
    polygon = boundary.polygon
    corners = []
    for corner in boundary.corners:
        if not corner.reflex:
            continue
        corners.append(
            {
                "corner": corner.index,
                "origin": corner.origin,
                "vertex": boundary.corner_vertex(corner),
                "between": [
                    boundary.describe_piece(corner.index - 1),
                    boundary.describe_piece(corner.index),
                ],
                "point": [_exact(corner.point[0]), _exact(corner.point[1])],
            }
        )
    grasps = []
    for grasp in analysis.grasps:
        first, second = _features(analysis, grasp)
        entry: dict[str, Any] = {
            "type": grasp.type,
            "kind": grasp.kind,
            "immobilizing": True,
            "features": [
                {"corner": grasp.first, "description": first},
                {"corner": grasp.second, "description": second}
                if grasp.type == 1
                else {"piece": grasp.second, "description": second},
            ],
            "fingers": [[_exact(f[0]), _exact(f[1])] for f in grasp.fingers],
            "distance_squared": _exact(grasp.distance2),
            "distance": _exact(boundary.tower.sqrt(grasp.distance2)),
        }
        if grasp.interval is not None:
            interval = grasp.interval
            entry["interval"] = {
                "status": "proven (paper IV-B on the grown boundary)",
                "lo": _exact(interval.lo),
                "hi": _exact(interval.hi),
                "lo_squared": _exact(interval.lo2),
                "hi_squared": _exact(interval.hi2),
                "width": float(interval.width),
                "attained_by": interval.attained_by,
            }
        elif grasp.kind == "squeezing":
            entry["interval"] = {
                "status": NOT_COVERED,
                "lo": _exact(boundary.tower.sqrt(grasp.distance2)),
                "hi": None,
                "lo_squared": _exact(grasp.distance2),
                "hi_squared": None,
            }
        else:
            entry["interval"] = None
        grasps.append(entry)
    others = []
    for other in analysis.others:
        others.append(
            {
                "type": other.type,
                "kind": "squeezing",
                "immobilizing": False,
                "features": [
                    {kind: index, "description": _feature(analysis, (kind, index))}
                    for kind, index in other.features
                ],
                "fingers": None
                if other.fingers is None
                else [[_exact(f[0]), _exact(f[1])] for f in other.fingers],
                "family": None
                if other.family is None
                else [[[_exact(p[0]), _exact(p[1])] for p in seg] for seg in other.family],
                "distance_squared": _exact(other.distance2),
                "distance": _exact(boundary.tower.sqrt(other.distance2)),
            }
        )
    return {
        "exactcap": __version__,
        "polygon": polygon_summary(polygon),
        "radius": format_rational(analysis.radius),
        "grown_boundary": {"pieces": len(boundary.pieces), "reflex_corners": corners},
        "grasps": grasps,
        "others": others,
    }
