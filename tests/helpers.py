"""Shared test helpers: canonical forms of results, exact point-in-polygon, transforms."""

from __future__ import annotations

from collections import Counter
from collections.abc import Callable, Sequence
from fractions import Fraction
from pathlib import Path
from typing import Any

from exactcap import Analysis, EdgeFeature, Grasp

#: The repository root (examples/, notebooks/, exactcap/ are below it).
ROOT = Path(__file__).resolve().parent.parent

Point = tuple[Fraction, Fraction]
NOTCHED_RECTANGLE = [
    [0, 0], [4, 0], [5, 1], [6, 0], [10, 0], [10, 6], [6, 6], [5, 5], [4, 6], [0, 6],
]  # fmt: skip


def feature_tuple(feature: object) -> tuple[str, int]:
    kind = "edge" if isinstance(feature, EdgeFeature) else "vertex"
    return (kind, feature.index)  # type: ignore[attr-defined]


def canonical_grasp(grasp: Grasp) -> tuple[Any, ...]:
    """The same tuple shape as :func:`tests.reference.reference_grasps` produces."""
    if grasp.family is not None:
        where: tuple[Any, ...] = tuple(frozenset(segment) for segment in grasp.family)
    else:
        assert grasp.fingers is not None
        where = grasp.fingers
    interval = None
    if grasp.interval is not None:
        interval = (grasp.interval.lo_squared, grasp.interval.hi_squared)
    return (
        int(grasp.type),
        grasp.kind.value,
        tuple(feature_tuple(f) for f in grasp.features),
        where,
        grasp.distance_squared,
        interval,
    )


def canonical(analysis: Analysis) -> Counter[tuple[Any, ...]]:
    return Counter(canonical_grasp(grasp) for grasp in analysis.grasps)


def point_location(vertices: Sequence[Point], p: Point) -> int:
    """+1 strictly inside, 0 on the boundary, -1 strictly outside (exact crossing number)."""
    n = len(vertices)
    inside = False
    px, py = p
    for i in range(n):
        (ax, ay), (bx, by) = vertices[i], vertices[(i + 1) % n]
        cross = (bx - ax) * (py - ay) - (by - ay) * (px - ax)
        if cross == 0 and min(ax, bx) <= px <= max(ax, bx) and min(ay, by) <= py <= max(ay, by):
            return 0
        if (ay > py) != (by > py):
            x_at = ax + (py - ay) * (bx - ax) / (by - ay)
            if px < x_at:
                inside = not inside
    return 1 if inside else -1


def as_fractions(vertices: Sequence[Sequence[object]]) -> list[Point]:
    return [(Fraction(str(x)), Fraction(str(y))) for x, y in vertices]


Transform = Callable[[Point], Point]
