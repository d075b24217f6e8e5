"""Rigorous float64 boxes that let the grown-boundary construction skip exact work.

:func:`exactcap.discs.grown.grow` tests pairs of raw pieces for intersections, sub-pieces
against every polygon edge for distance, and piece ends against each other for the walk of
the outer loop, all exactly. Most of those tests are far from close, so here each exact
number enters as the interval ``[down(x), up(x)]`` around its correctly rounded double (the
doubles on either side of it, which enclose ``x``), and

- two pieces whose boxes are disjoint cannot meet (:func:`meeting_pairs`);
- an edge whose box is farther than ``r`` from a point's box cannot be closer than ``r`` to
  the point (:class:`EdgeBoxes`);
- two equal exact numbers have the same correctly rounded double, so a piece can start only
  where its rounded start equals the rounded end of the piece before (:func:`rounded_point`).

Each only *skips*: a pair, edge or point it keeps goes through the exact test unchanged, and
anything it cannot rule out (overflow, NaN) is kept. Float differences and squares are
rounded towards the kept side by a relative ``2**-50``, far above the rounding error.

Complexity: O(1) float operations per box; :func:`meeting_pairs` O(q^2) in numpy for ``q``
raw pieces; :meth:`EdgeBoxes.near` O(n) in numpy per point.
"""

from __future__ import annotations

import math
from collections.abc import Sequence
from typing import Any

import numpy as np
from numpy.typing import NDArray

from exactcap.arithmetic.float_filter import nearest_double

__all__ = ["EdgeBoxes", "box_arrays", "down_up", "meeting_pairs", "rounded_point"]

Floats = NDArray[np.float64]
_SHRINK = 1.0 - 2.0**-50
_GROW = 1.0 + 2.0**-50


def down_up(value: Any) -> tuple[float, float]:
    """Doubles ``lo <= value <= hi``: the neighbours of the correctly rounded double."""
    nearest = nearest_double(value)
    return math.nextafter(nearest, -math.inf), math.nextafter(nearest, math.inf)


def rounded_point(point: tuple[Any, Any]) -> tuple[float, float]:
    """The correctly rounded doubles of a point: equal points give equal keys."""
    return nearest_double(point[0]), nearest_double(point[1])


def box_arrays(boxes: Sequence[tuple[float, float, float, float]]) -> Floats:
    """Boxes ``(x_lo, y_lo, x_hi, y_hi)`` as a ``(k, 4)`` array."""
    return np.array(boxes, dtype=np.float64).reshape(len(boxes), 4)


def meeting_pairs(boxes: Floats) -> NDArray[np.bool_]:
    """``mask[i, j]``: the boxes ``i`` and ``j`` may meet (not provably disjoint). O(q^2)."""
    x_lo, y_lo, x_hi, y_hi = (boxes[:, k] for k in range(4))
    with np.errstate(invalid="ignore"):
        apart = (
            (x_hi[:, None] < x_lo[None, :])
            | (x_hi[None, :] < x_lo[:, None])
            | (y_hi[:, None] < y_lo[None, :])
            | (y_hi[None, :] < y_lo[:, None])
        )
    return ~apart


class EdgeBoxes:
    """The boxes of a ring's edges (edge ``k`` from vertex ``k`` to ``k + 1``), for distance
    skips. O(n) to build."""

    def __init__(self, points: Sequence[tuple[Any, Any]], radius: Any) -> None:
        xs = [down_up(p[0]) for p in points]
        ys = [down_up(p[1]) for p in points]
        x_lo = np.array([x[0] for x in xs])
        x_hi = np.array([x[1] for x in xs])
        y_lo = np.array([y[0] for y in ys])
        y_hi = np.array([y[1] for y in ys])
        self._x_lo = np.minimum(x_lo, np.roll(x_lo, -1))
        self._x_hi = np.maximum(x_hi, np.roll(x_hi, -1))
        self._y_lo = np.minimum(y_lo, np.roll(y_lo, -1))
        self._y_hi = np.maximum(y_hi, np.roll(y_hi, -1))
        radius_high = down_up(radius)[1]
        self._radius2 = radius_high * radius_high * _GROW

    def near(self, point: tuple[Any, Any]) -> list[int]:
        """Edges (ascending) whose box may be within the radius of ``point``; the rest are
        certainly farther than the radius from it."""
        px_lo, px_hi = down_up(point[0])
        py_lo, py_hi = down_up(point[1])
        with np.errstate(all="ignore"):
            gap_x = np.maximum(self._x_lo - px_hi, px_lo - self._x_hi) * _SHRINK
            gap_y = np.maximum(self._y_lo - py_hi, py_lo - self._y_hi) * _SHRINK
            gap_x = np.where(gap_x > 0, gap_x, 0.0)
            gap_y = np.where(gap_y > 0, gap_y, 0.0)
            far = (gap_x * gap_x + gap_y * gap_y) * _SHRINK > self._radius2
        return np.nonzero(~far)[0].tolist()
