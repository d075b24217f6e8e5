"""A numerical escape search for two point fingers, independent of exactcap's grasp code.

Both fingers live on the points of a square grid (spacing ``h``) that are not strictly
inside the polygon. One move takes one finger to a neighbouring grid point (up, down, left,
right) while the other stays, allowed when the unit segment does not enter the polygon's
interior and the fingers' distance after the move is at most ``opening`` (the distance along
a straight move is convex, so its maximum is at an end). A search from a grasp reaches the
diagonal (both fingers on one grid point, from where they leave together) iff a grid escape
exists, and every grid escape is a real escape with the fingers never more than
``opening`` apart. So: an escape found proves ``d+ <= opening``; none found says nothing
for sure (a finer grid may find one), but none found clearly above a claimed lower bound,
with one found not far above, is the validation the issue asks for.

:meth:`EscapeGrid.releases` is the mirror search for stretching grasps: fingers kept at
least ``opening`` apart, the goal a finger on the grid's outer frame (from there it leaves
straight outwards, away from the other); every release it finds is real.

Geometry is decided exactly (Fractions); the search is a breadth-first flood fill over
all pairs of grid points as numpy boolean matrices, O(N^2) memory for N grid points and
O(N^2 L) time for escape length L.
"""

from __future__ import annotations

import itertools
from fractions import Fraction
from typing import Any

import numpy as np

from tests.helpers import Point, point_location

Segment = tuple[Point, Point]


def _crosses_interior(a: Point, b: Point, vertices: list[Point]) -> bool:
    """Whether the segment ab passes through the polygon's interior (exact)."""
    if point_location(vertices, ((a[0] + b[0]) / 2, (a[1] + b[1]) / 2)) > 0:
        return True
    n = len(vertices)
    for k in range(n):
        c, d = vertices[k], vertices[(k + 1) % n]
        d1 = _orient(a, b, c)
        d2 = _orient(a, b, d)
        d3 = _orient(c, d, a)
        d4 = _orient(c, d, b)
        if d1 * d2 < 0 and d3 * d4 < 0:
            return True  # a proper crossing of an edge enters the interior
    # Touching at vertices only: the segment is inside iff some piece between its contacts
    # is; test the midpoints of the pieces cut by the polygon's vertices on the segment.
    cuts = sorted(
        {Fraction(0), Fraction(1)}
        | {_parameter(a, b, v) for v in vertices if _orient(a, b, v) == 0 and _between(a, b, v)}
    )
    for t0, t1 in itertools.pairwise(cuts):
        t = (t0 + t1) / 2
        if point_location(vertices, (a[0] + t * (b[0] - a[0]), a[1] + t * (b[1] - a[1]))) > 0:
            return True
    return False


def _orient(a: Point, b: Point, c: Point) -> int:
    value = (b[0] - a[0]) * (c[1] - a[1]) - (b[1] - a[1]) * (c[0] - a[0])
    return (value > 0) - (value < 0)


def _between(a: Point, b: Point, v: Point) -> bool:
    return min(a[0], b[0]) <= v[0] <= max(a[0], b[0]) and min(a[1], b[1]) <= v[1] <= max(a[1], b[1])


def _parameter(a: Point, b: Point, v: Point) -> Fraction:
    if a[0] != b[0]:
        return (v[0] - a[0]) / (b[0] - a[0])
    return (v[1] - a[1]) / (b[1] - a[1])


class EscapeGrid:
    """The grid, its free points and free moves, for one polygon (built once, exactly)."""

    def __init__(self, vertices: list[Point], spacing: Fraction, margin: int = 2) -> None:
        self.vertices = vertices
        self.spacing = spacing
        xs = [v[0] for v in vertices]
        ys = [v[1] for v in vertices]
        x0 = (min(xs) / spacing).__floor__() - margin
        y0 = (min(ys) / spacing).__floor__() - margin
        x1 = (max(xs) / spacing).__ceil__() + margin
        y1 = (max(ys) / spacing).__ceil__() + margin
        self.index: dict[tuple[int, int], int] = {}
        self.points: list[Point] = []
        outer: list[int] = []
        for i in range(x0, x1 + 1):
            for j in range(y0, y1 + 1):
                p = (i * spacing, j * spacing)
                if point_location(vertices, p) <= 0:
                    if i in (x0, x1) or j in (y0, y1):
                        outer.append(len(self.points))
                    self.index[(i, j)] = len(self.points)
                    self.points.append(p)
        self.outer = np.array(outer, dtype=np.int64)
        self.moves: list[tuple[np.ndarray[Any, Any], np.ndarray[Any, Any]]] = []
        for di, dj in ((1, 0), (-1, 0), (0, 1), (0, -1)):
            sources, targets = [], []
            for (i, j), a in self.index.items():
                b = self.index.get((i + di, j + dj))
                if b is not None and not _crosses_interior(
                    self.points[a], self.points[b], vertices
                ):
                    sources.append(a)
                    targets.append(b)
            self.moves.append(
                (np.array(sources, dtype=np.int64), np.array(targets, dtype=np.int64))
            )
        self.distance2 = self._distance_table()

    def _distance_table(self) -> np.ndarray[Any, Any]:
        """Squared distances between every two grid points, in floats (for openings)."""
        coordinates = np.array([[float(x), float(y)] for x, y in self.points])
        difference = coordinates[:, None, :] - coordinates[None, :, :]
        return np.einsum("ijk,ijk->ij", difference, difference)

    def escapes(self, start: tuple[Point, Point], opening: float) -> bool:
        """Whether the fingers can go from ``start`` (two grid points) to the diagonal."""
        allowed = self.distance2 <= opening * opening * (1 - 1e-12)
        return self._reaches(start, allowed, np.diag(np.ones(len(self.points), dtype=bool)))

    def connects(
        self, start: tuple[Point, Point], target: tuple[Point, Point], opening: float
    ) -> bool:
        """Whether the fingers can go from ``start`` to ``target`` (either finger order)."""
        allowed = self.distance2 <= opening * opening * (1 - 1e-12)
        goal = np.zeros_like(allowed)
        p, q = (self.index[self._cell(point)] for point in target)
        goal[p, q] = goal[q, p] = True
        return self._reaches(start, allowed, goal)

    def releases(self, start: tuple[Point, Point], opening: float) -> bool:
        """Whether the fingers can go from ``start`` to infinity staying ``opening`` apart.

        A move of length ``h`` keeps every intermediate distance within ``h / 2`` of an end's,
        so configurations are allowed only at distance at least ``opening + h / 2``: every
        motion found keeps the fingers at least ``opening`` apart. The goal is a finger on
        the grid's outer frame, outside the polygon's bounding box, from where it leaves
        straight outwards, away from the other finger.
        """
        margin = float(self.spacing) / 2
        allowed = self.distance2 >= (opening + margin) ** 2 * (1 + 1e-12)
        goal = np.zeros_like(allowed)
        goal[self.outer, :] = True
        goal[:, self.outer] = True
        return self._reaches(start, allowed, goal)

    def _reaches(
        self, start: tuple[Point, Point], allowed: np.ndarray[Any, Any], goal: np.ndarray[Any, Any]
    ) -> bool:
        """Breadth-first search over allowed finger pairs from ``start`` to a goal pair."""
        p = self.index[self._cell(start[0])]
        q = self.index[self._cell(start[1])]
        if not allowed[p, q]:
            raise ValueError("the start itself is not an allowed configuration")
        reached = np.zeros_like(allowed)
        reached[p, q] = True
        frontier = reached.copy()
        while frontier.any():
            grown = np.zeros_like(allowed)
            for sources, targets in self.moves:
                grown[targets, :] |= frontier[sources, :]  # the first finger moves
                grown[:, targets] |= frontier[:, sources]  # the second finger moves
            grown &= allowed & ~reached
            if (grown & goal).any():
                return True
            reached |= grown
            frontier = grown
        return False

    def _cell(self, point: Point) -> tuple[int, int]:
        i, j = point[0] / self.spacing, point[1] / self.spacing
        if i.denominator != 1 or j.denominator != 1:
            raise ValueError(f"{point} is not a grid point")
        return (int(i), int(j))
