"""A numerical escape search for two disc fingers, independent of exactcap's disc code.

The disc centres live on the points of a square grid (spacing ``h``) at distance more than
``r`` from the polygon; one move takes one centre to a neighbouring grid point while the
other stays, allowed when the whole unit segment keeps more than ``r`` from every edge (exact
segment-segment distances in Fractions) and the centres' distance after the move is at most
``opening``. As for point fingers (``tests/escape_grid.py``, whose breadth-first search this
reuses), every escape found is a real motion of the centres to one point with the opening
never exceeded, so it proves ``d+ <= opening``; none found below a claimed lower bound is
evidence, not proof.

Cost: O(N n) exact segment distances for N grid points and n edges, then the search.
"""

from __future__ import annotations

import math
from fractions import Fraction
from typing import Any

import numpy as np

from tests.escape_grid import EscapeGrid, _orient
from tests.helpers import Point


def _point_segment_d2(p: Point, a: Point, b: Point) -> Fraction:
    dx, dy = b[0] - a[0], b[1] - a[1]
    px, py = p[0] - a[0], p[1] - a[1]
    t = px * dx + py * dy
    length2 = dx * dx + dy * dy
    if t <= 0:
        return px * px + py * py
    if t >= length2:
        return (p[0] - b[0]) ** 2 + (p[1] - b[1]) ** 2
    return (dx * py - dy * px) ** 2 / length2


def _segment_d2(a: Point, b: Point, c: Point, d: Point) -> Fraction:
    if _orient(a, b, c) * _orient(a, b, d) < 0 and _orient(c, d, a) * _orient(c, d, b) < 0:
        return Fraction(0)
    return min(
        _point_segment_d2(a, c, d),
        _point_segment_d2(b, c, d),
        _point_segment_d2(c, a, b),
        _point_segment_d2(d, a, b),
    )


class DiscEscapeGrid(EscapeGrid):
    """The grid of disc-centre positions more than ``radius`` from the polygon."""

    def __init__(
        self, vertices: list[Point], radius: Fraction, spacing: Fraction, margin: int = 2
    ) -> None:
        self.vertices = vertices
        self.spacing = spacing
        n = len(vertices)
        edges = [(vertices[k], vertices[(k + 1) % n]) for k in range(n)]
        r2 = radius * radius
        xs = [v[0] for v in vertices]
        ys = [v[1] for v in vertices]
        pad = math.ceil(radius / spacing) + margin
        x0, x1 = math.floor(min(xs) / spacing) - pad, math.ceil(max(xs) / spacing) + pad
        y0, y1 = math.floor(min(ys) / spacing) - pad, math.ceil(max(ys) / spacing) + pad
        self.index: dict[tuple[int, int], int] = {}
        self.points: list[Point] = []
        for i in range(x0, x1 + 1):
            for j in range(y0, y1 + 1):
                p = (i * spacing, j * spacing)
                if all(_point_segment_d2(p, a, b) > r2 for a, b in edges):
                    self.index[(i, j)] = len(self.points)
                    self.points.append(p)
        self.outer = np.array([], dtype=np.int64)
        self.moves: list[tuple[np.ndarray[Any, Any], np.ndarray[Any, Any]]] = []
        for di, dj in ((1, 0), (-1, 0), (0, 1), (0, -1)):
            sources, targets = [], []
            for (i, j), a in self.index.items():
                b = self.index.get((i + di, j + dj))
                if b is None:
                    continue
                p, q = self.points[a], self.points[b]
                if all(_segment_d2(p, q, u, w) > r2 for u, w in edges):
                    sources.append(a)
                    targets.append(b)
            self.moves.append(
                (np.array(sources, dtype=np.int64), np.array(targets, dtype=np.int64))
            )
        self.distance2 = self._distance_table()

    def nearest_free(self, point: tuple[float, float]) -> Point:
        """The free grid point nearest to ``point`` (a start for the search)."""
        best = min(
            range(len(self.points)),
            key=lambda k: (
                (float(self.points[k][0]) - point[0]) ** 2
                + (float(self.points[k][1]) - point[1]) ** 2
            ),
        )
        return self.points[best]
