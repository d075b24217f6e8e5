"""Hypothesis strategies that generate valid simple polygons with exact coordinates.

Requires hypothesis (``pip install '.[fuzz]'`` in exactcap's folder). Every strategy yields
vertex lists (lists of ``(Fraction, Fraction)`` pairs) that :class:`exactcap.Polygon`
accepts: at least three vertices, no repeated vertex, no straight or doubling-back corner,
no self-intersection. Every strategy takes ``orientation="any"`` (half of the draws
clockwise, shrinking towards counter-clockwise), ``"counterclockwise"`` or ``"clockwise"``;
a clockwise draw is the counter-clockwise polygon listed backwards from vertex 0 (vertex
``i`` becomes ``(n - i) mod n``, edge ``j`` becomes ``(n - 1 - j) mod n``). Arguments are
validated when the strategy is built and a bad one raises
:class:`hypothesis.errors.InvalidArgument`; no strategy substitutes a fallback shape for a
draw that failed.

Families, in :mod:`~exactcap.robustness.random_polygons`: :func:`star_polygons`,
:func:`simple_polygons`, :func:`staircase_polygons`, :func:`notched_rectangles`; and the
near-degenerate ones, in :mod:`~exactcap.robustness.degenerate_polygons`:
:func:`cone_ray_polygons`, :func:`feet_at_edge_ends`, :func:`collinear_decimal_polygons`,
:func:`kettner_polygons`, :func:`scaled_polygons` and their mix
:func:`near_degenerate_polygons`. ``python -m benchmarks.bench_strategies`` measures each
(validity, collinearity, exact ties, grasps, clockwise share, draws per second).

Shrinking: each polygon is drawn from lists of small integers, which hypothesis shrinks
towards fewer vertices and coordinates nearer zero; a shrunk example keeps its family.
"""

from __future__ import annotations

try:
    import hypothesis  # noqa: F401
except ImportError as error:  # pragma: no cover - exercised only without hypothesis
    raise ImportError(
        "exactcap.strategies needs hypothesis: pip install '.[fuzz]' in exactcap's folder"
    ) from error

from exactcap.robustness.degenerate_polygons import (
    collinear_decimal_polygons,
    cone_ray_polygons,
    feet_at_edge_ends,
    kettner_polygons,
    near_degenerate_polygons,
    scaled_polygons,
)
from exactcap.robustness.random_polygons import (
    notched_rectangles,
    simple_polygons,
    staircase_polygons,
    star_polygons,
)
from exactcap.robustness.strategy_tools import ORIENTATIONS, Orientation

__all__ = [
    "ORIENTATIONS",
    "Orientation",
    "collinear_decimal_polygons",
    "cone_ray_polygons",
    "feet_at_edge_ends",
    "kettner_polygons",
    "near_degenerate_polygons",
    "notched_rectangles",
    "scaled_polygons",
    "simple_polygons",
    "staircase_polygons",
    "star_polygons",
]
