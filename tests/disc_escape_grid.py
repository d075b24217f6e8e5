"""A numerical escape search for two disc fingers, independent of exactcap's disc code.

The disc centres live on the points of a square grid (spacing ``h``) at distance more than
``r`` from the polygon, in the component of the grid's outer frame. One move takes one centre
to a neighbouring grid point while the other stays, allowed when the whole unit segment keeps
more than ``r`` from every edge. A configuration's *escape level* is the least opening over
grid paths from it to the diagonal (both centres on one grid point): the distance between
the centres along a straight move of one of them is convex, so a path's largest opening is
at one of its configurations, and the level is the least over paths of the largest
configuration opening (a bottleneck, not a length).

What is exact, and why an escape found is real:

* The free points and free moves are decided exactly. Floats (numpy) only sort out the
  clear cases: a squared distance computed in doubles from coordinates at most ``M`` in size
  is within about ``64 * 2**-53 * M**2`` of the true one, far inside the margin
  ``1e-9 * (1 + M**2)``; every pair (point or move, edge) whose float distance is within
  that margin of ``r``, or whose segments cross in doubles or have an orientation within
  the margin of 0 (its sign unsure), is decided with Fractions (``_point_segment_d2``,
  ``_segment_d2``). So a free move really keeps the disc centre more than ``r`` from the
  polygon, and a free point really is one.
* Openings are integers: grid points are ``h`` times integer cells, so a squared opening is
  ``h**2`` times an integer, and the levels are computed in integers (clipped at ``cap``:
  a level equal to ``cap`` means "at least ``cap``", no escape below it).
* Every level below ``cap`` is the largest opening of an actual grid path to the diagonal
  (the sweeps only ever assign the bottleneck of a path they extend), so an escape found at
  level ``c`` is a real motion of the centres, through the free space, to one point, with
  the opening never above ``c``: it proves ``d+ <= c`` for the start configuration. At the
  sweeps' fixed point the levels are the exact grid minimum, so none below a claimed lower
  bound is evidence (a finer grid might find one), not proof.

Starts for a grasp (:meth:`DiscEscapeGrid.near_free`: free grid points near its fingers
whose straight joins to them keep ``r`` from the polygon) are chosen and joined in doubles
only: what the joins give the comparisons with a bracket is argued, and relies on, in
``tests/cages/test_disc_escape_grid.py``.

Cost: the construction is O(N n) float distances for N grid points and n edges, with the
few near-``r`` cases exact. The levels are an N x N integer array (uint16 while ``cap`` in
cells stays below 255), relaxed by Gauss-Seidel sweeps along the grid lines in the four
directions for the first centre, then a transpose for the second (the problem is symmetric
under swapping the centres), repeated until nothing changes: each round is O(N^2), and the
rounds number about the turns of the best paths, not their length.
"""

from __future__ import annotations

import math
from collections import deque
from fractions import Fraction
from typing import Any

import numpy as np

from tests.escape_grid import _orient
from tests.helpers import Point

Array = np.ndarray[Any, Any]
DIRECTIONS = ((1, 0), (-1, 0), (0, 1), (0, -1))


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


def _float_point_d2(px: Array, py: Array, ax: Array, ay: Array, bx: Array, by: Array) -> Array:
    """Squared distances (doubles) from points to segments, broadcast; clamped projection."""
    dx, dy = bx - ax, by - ay
    length2 = dx * dx + dy * dy
    t = np.clip(((px - ax) * dx + (py - ay) * dy) / np.where(length2 > 0, length2, 1), 0, 1)
    ex, ey = px - ax - t * dx, py - ay - t * dy
    return ex * ex + ey * ey


def _float_crosses(p: Array, q: Array, a: Array, b: Array, tol: float) -> tuple[Array, Array]:
    """Whether segments pq and ab (pairs of (x, y) double arrays) cross properly, in doubles,
    and whether any of the four orientations is within ``tol`` of 0 (its sign unsure)."""

    def orient(u: Array, v: Array, w: Array) -> Array:
        return (v[0] - u[0]) * (w[1] - u[1]) - (v[1] - u[1]) * (w[0] - u[0])

    values = [orient(p, q, a), orient(p, q, b), orient(a, b, p), orient(a, b, q)]
    s = [np.sign(v) for v in values]
    crossing = (s[0] * s[1] < 0) & (s[2] * s[3] < 0)
    return crossing, np.logical_or.reduce([np.abs(v) <= tol for v in values])


class DiscEscapeGrid:
    """The grid of disc-centre positions more than ``radius`` from the polygon, its free
    moves and (on demand) every configuration's escape level. See the module docstring."""

    def __init__(
        self,
        vertices: list[Point],
        radius: Fraction,
        spacing: Fraction,
        margin: int = 2,
        cap: Fraction | None = None,
    ) -> None:
        self.vertices = [(Fraction(x), Fraction(y)) for x, y in vertices]
        self.radius = Fraction(radius)
        self.spacing = Fraction(spacing)
        n = len(self.vertices)
        self.edges = [(self.vertices[k], self.vertices[(k + 1) % n]) for k in range(n)]
        xs = [v[0] for v in self.vertices]
        ys = [v[1] for v in self.vertices]
        pad = math.ceil(self.radius / self.spacing) + margin
        x0, x1 = math.floor(min(xs) / spacing) - pad, math.ceil(max(xs) / spacing) + pad
        y0, y1 = math.floor(min(ys) / spacing) - pad, math.ceil(max(ys) / spacing) + pad
        size = float(max(map(abs, [*xs, *ys]))) + float(pad * spacing)
        self._tolerance = 1e-9 * (1 + size * size)
        ii, jj = np.meshgrid(np.arange(x0, x1 + 1), np.arange(y0, y1 + 1), indexing="ij")
        ci, cj = ii.ravel(), jj.ravel()
        free, d2 = self._free_points(ci, cj)
        frame = (ci == x0) | (ci == x1) | (cj == y0) | (cj == y1)
        if not free[frame].all():
            raise ValueError("the grid's frame is not free: a larger margin is needed")
        cells = {
            (int(i), int(j)): k for k, (i, j) in enumerate(zip(ci, cj, strict=True)) if free[k]
        }
        neighbours = self._free_moves(cells, ci, cj, d2)
        keep = self._component(neighbours, np.flatnonzero(frame & free))
        self.ci, self.cj = ci[keep], cj[keep]
        renumber = {int(k): m for m, k in enumerate(keep)}
        self.index = {
            (int(i), int(j)): m for m, (i, j) in enumerate(zip(self.ci, self.cj, strict=True))
        }
        self.points: list[Point] = [
            (int(i) * self.spacing, int(j) * self.spacing)
            for i, j in zip(self.ci, self.cj, strict=True)
        ]
        self.moves: list[list[tuple[int, int]]] = [[] for _ in DIRECTIONS]
        for k in keep:
            for direction, m in neighbours[int(k)]:
                self.moves[direction].append((renumber[int(k)], renumber[m]))
        span = max(x1 - x0, y1 - y0) * math.sqrt(2)
        cells_cap = span if cap is None else float(cap / self.spacing)
        self.cap = min(math.ceil(cells_cap) ** 2 + 1, math.ceil(span) ** 2 + 1)
        self._levels: Array | None = None
        self._release: Array | None = None

    # -- construction ------------------------------------------------------------------------
    def _free_points(self, ci: Array, cj: Array) -> tuple[Array, Array]:
        """Which grid points are more than ``r`` from every edge (exact), and the doubles of
        their squared distances to each edge (N x n)."""
        h = float(self.spacing)
        ax, ay, bx, by = (
            np.array([float(e[k][c]) for e in self.edges]) for k in (0, 1) for c in (0, 1)
        )
        px, py = (ci * h)[:, None], (cj * h)[:, None]
        d2 = _float_point_d2(px, py, ax[None, :], ay[None, :], bx[None, :], by[None, :])
        r2 = self.radius * self.radius
        r2f, tol = float(r2), self._tolerance
        free = ~(d2 < r2f - tol).any(axis=1)
        for k, e in zip(*np.nonzero((np.abs(d2 - r2f) <= tol) & free[:, None]), strict=True):
            if free[k]:
                p = (int(ci[k]) * self.spacing, int(cj[k]) * self.spacing)
                free[k] = _point_segment_d2(p, *self.edges[int(e)]) > r2
        return free, d2

    def _free_moves(
        self, cells: dict[tuple[int, int], int], ci: Array, cj: Array, d2: Array
    ) -> dict[int, list[tuple[int, int]]]:
        """For each free point, its free moves as (direction index, neighbour) pairs."""
        h = float(self.spacing)
        pairs = [
            (a, b, direction)
            for (i, j), a in cells.items()
            for direction, (di, dj) in enumerate(DIRECTIONS[::2])
            if (b := cells.get((i + di, j + dj))) is not None
        ]
        neighbours: dict[int, list[tuple[int, int]]] = {k: [] for k in cells.values()}
        if not pairs:
            return neighbours
        a_idx = np.array([p[0] for p in pairs])
        b_idx = np.array([p[1] for p in pairs])
        r, tol = float(self.radius), self._tolerance
        # every point of a move is within h/2 of an end: ends farther than r + h/2 clear it
        reach = (r + h / 2) ** 2 + tol
        near = (d2[a_idx] <= reach) | (d2[b_idx] <= reach)  # (moves x edges)
        rows, cols = np.nonzero(near)
        blocked = np.zeros(len(pairs), dtype=bool)
        if len(rows):
            p = (ci[a_idx[rows]] * h, cj[a_idx[rows]] * h)
            q = (ci[b_idx[rows]] * h, cj[b_idx[rows]] * h)
            ends = [
                np.array([float(e[k][c]) for e in self.edges])[cols] for k in (0, 1) for c in (0, 1)
            ]
            a, b = (ends[0], ends[1]), (ends[2], ends[3])
            seg = np.minimum.reduce(
                [
                    _float_point_d2(*p, *a, *b),
                    _float_point_d2(*q, *a, *b),
                    _float_point_d2(*a, *p, *q),
                    _float_point_d2(*b, *p, *q),
                ]
            )
            # a segment distance is at most each end's distance, and is the least of them
            # unless the segments cross: decided in doubles when every orientation's sign is
            # sure and every distance is clear of r**2 by the margin, else exactly
            crossing, degenerate = _float_crosses(p, q, a, b, tol)
            r2f = r * r
            sure = seg < r2f - tol
            blocked[rows[sure]] = True
            unsure = ~sure & ((seg <= r2f + tol) | crossing | degenerate)
            r2 = self.radius * self.radius
            for move, edge in zip(rows[unsure], cols[unsure], strict=True):
                if blocked[move]:
                    continue
                u = (int(ci[a_idx[move]]) * self.spacing, int(cj[a_idx[move]]) * self.spacing)
                w = (int(ci[b_idx[move]]) * self.spacing, int(cj[b_idx[move]]) * self.spacing)
                if _segment_d2(u, w, *self.edges[int(edge)]) <= r2:
                    blocked[move] = True
        for (a_k, b_k, direction), stop in zip(pairs, blocked, strict=True):
            if not stop:  # the forward direction (0 or 2) and its reverse (1 or 3)
                neighbours[a_k].append((2 * direction, b_k))
                neighbours[b_k].append((2 * direction + 1, a_k))
        return neighbours

    @staticmethod
    def _component(neighbours: dict[int, list[tuple[int, int]]], seeds: Array) -> Array:
        """The free points reachable from ``seeds`` by free moves, sorted."""
        seen = {int(k) for k in seeds}
        queue = deque(seen)
        while queue:
            k = queue.popleft()
            for _, m in neighbours[k]:
                if m not in seen:
                    seen.add(m)
                    queue.append(m)
        return np.array(sorted(seen), dtype=np.int64)

    # -- escape levels -----------------------------------------------------------------------
    def levels(self) -> Array:
        """Every configuration's escape level in squared cells (``cap`` for none below it)."""
        if self._levels is None:
            weight = self._weights()
            level = np.full_like(weight, self.cap)
            np.fill_diagonal(level, 0)
            self._levels = self._relax(level, weight, escape=True)
        return self._levels

    def release_levels(self) -> Array:
        """Every configuration's *release level* in squared cells: the largest, over grid
        paths from it to a configuration with a centre on the grid's outer frame, of the
        least opening along the path (from the frame the centres reach infinity with the
        opening never decreasing: move that centre along the ray from the other through it,
        which leaves the grid's rectangle, and with it the polygon, behind). The mirror of
        :meth:`levels`: the same sweeps with max and min exchanged. Openings above ``cap``
        count as ``cap``."""
        if self._release is None:
            weight = self._weights()
            ci, cj = self.ci, self.cj
            on_frame = (ci == ci.min()) | (ci == ci.max()) | (cj == cj.min()) | (cj == cj.max())
            level = np.zeros_like(weight)
            level[on_frame, :] = weight[on_frame, :]
            level[:, on_frame] = weight[:, on_frame]
            self._release = self._relax(level, weight, escape=False)
        return self._release

    def meeting_levels(self, seeds: list[tuple[tuple[Point, Point], int]]) -> Array:
        """Every configuration's *meeting level* in squared cells: the least, over grid paths
        from it to the diagonal or to a seed configuration ``s`` (two grid points, entered at
        ``enter`` squared cells or its own opening if larger), of the largest opening along
        the path, the seed's entry included. :meth:`levels` with more sinks: a level below
        ``cap`` is the bottleneck of a real grid path to the diagonal or to a seed."""
        weight = self._weights()
        level = np.full_like(weight, self.cap)
        np.fill_diagonal(level, 0)
        for start, enter in seeds:
            p, q = (self.index[self._cell(point)] for point in start)
            value = min(self.cap, max(int(weight[p, q]), enter))
            level[p, q] = level[q, p] = min(int(level[p, q]), value)
        return self._relax(level, weight, escape=True)

    def _weights(self) -> Array:
        """Squared openings of all configurations in cells, clipped at ``cap``."""
        dtype = np.uint16 if self.cap < 2**16 else np.uint32
        size = len(self.points)
        weight = np.empty((size, size), dtype=dtype)
        ci, cj = self.ci.astype(np.int32), self.cj.astype(np.int32)
        for row in range(0, size, 512):  # in blocks: no N x N temporaries wider than dtype
            di = ci[row : row + 512, None] - ci[None, :]
            dj = cj[row : row + 512, None] - cj[None, :]
            weight[row : row + 512] = np.minimum(di * di + dj * dj, self.cap)
        return weight

    def _relax(self, level: Array, weight: Array, escape: bool) -> Array:
        """Gauss-Seidel sweeps to the fixed point: a configuration's level is improved by a
        free move's neighbour, the bottleneck of the path through it (``escape``: the least
        of the largest openings; else the largest of the least). In place; returned."""
        better, worse = (np.minimum, np.maximum) if escape else (np.maximum, np.minimum)
        sweeps = self._sweeps()
        # dirty[d, p]: row p (the first centre at p) changed since it last fed direction d
        dirty = np.ones((len(sweeps), len(self.points)), dtype=bool)
        changed = True
        while changed:
            changed = False
            for direction, sweep in enumerate(sweeps):
                for sources, targets in sweep:
                    pick = dirty[direction, sources]
                    if not pick.any():
                        continue
                    fed, fedto = sources[pick], targets[pick]
                    dirty[direction, fed] = False
                    old = level[fedto]
                    new = better(old, worse(level[fed], weight[fedto]))
                    rows = (new != old).any(axis=1)
                    if rows.any():
                        level[fedto[rows]] = new[rows]
                        dirty[:, fedto[rows]] = True
                        changed = True
            swapped = level.T.copy()  # the second centre's moves are the first's, swapped
            rows = (better(swapped, level) != level).any(axis=1)
            if rows.any():
                better(level, swapped, out=level)
                dirty[:, rows] = True
                changed = True
        return level

    def _sweeps(self) -> list[list[tuple[Array, Array]]]:
        """Per direction, the free moves grouped by grid line, in sweep order."""
        sweeps = []
        for direction, (di_, dj_) in enumerate(DIRECTIONS):
            coordinate = self.ci if di_ else self.cj
            step = di_ or dj_
            lines: dict[int, list[tuple[int, int]]] = {}
            for a, b in self.moves[direction]:
                lines.setdefault(int(coordinate[a]), []).append((a, b))
            sweeps.append(
                [
                    (np.array([a for a, _ in lines[c]]), np.array([b for _, b in lines[c]]))
                    for c in sorted(lines, reverse=step < 0)
                ]
            )
        return sweeps

    def release_level2(self, start: tuple[Point, Point]) -> Fraction:
        """The squared release level of ``start`` (two grid points), exactly."""
        p, q = (self.index[self._cell(point)] for point in start)
        return int(self.release_levels()[p, q]) * self.spacing**2

    def escape_level2(self, start: tuple[Point, Point]) -> Fraction | None:
        """The squared escape level of ``start`` (two grid points), exactly; None when no
        escape exists below the cap."""
        p, q = (self.index[self._cell(point)] for point in start)
        value = int(self.levels()[p, q])
        return None if value >= self.cap else value * self.spacing**2

    def escapes(self, start: tuple[Point, Point], opening: float) -> bool:
        """Whether the centres can go from ``start`` to the diagonal within ``opening``."""
        level2 = self.escape_level2(start)
        return level2 is not None and level2 <= Fraction(opening) ** 2

    def nearest_free(self, point: tuple[float, float]) -> Point:
        """The first of :meth:`near_free`, else the nearest free grid point to ``point``."""
        joined = self.near_free(point, 1)
        if joined:
            return joined[0]
        h = float(self.spacing)
        return self.points[
            int(np.argmin((self.ci * h - point[0]) ** 2 + (self.cj * h - point[1]) ** 2))
        ]

    def near_free(self, point: tuple[float, float], count: int) -> list[Point]:
        """Up to ``count`` free grid points within ``2 h`` of the nearest one to ``point``,
        nearest first, whose straight joins to ``point`` keep ``r`` from every edge in
        doubles (to a relative ``1e-9``: ``point`` may touch the polygon's grown boundary).
        Floats choose starts for the search; they decide nothing about its levels."""
        h = float(self.spacing)
        xs, ys = self.ci * h, self.cj * h
        d2 = (xs - point[0]) ** 2 + (ys - point[1]) ** 2
        order = np.argsort(d2)
        r2 = float(self.radius) ** 2 * (1 - 1e-9)
        reach = (math.sqrt(d2[order[0]]) + 2 * h) ** 2
        a = (
            np.array([float(e[0][0]) for e in self.edges]),
            np.array([float(e[0][1]) for e in self.edges]),
        )
        b = (
            np.array([float(e[1][0]) for e in self.edges]),
            np.array([float(e[1][1]) for e in self.edges]),
        )
        p = (np.full_like(a[0], point[0]), np.full_like(a[0], point[1]))
        out: list[Point] = []
        for k in order[: 16 * count]:
            if d2[k] > reach or len(out) == count:
                break
            q = (np.full_like(a[0], xs[k]), np.full_like(a[0], ys[k]))
            join = np.minimum.reduce(
                [
                    _float_point_d2(*p, *a, *b),
                    _float_point_d2(*q, *a, *b),
                    _float_point_d2(*a, *p, *q),
                    _float_point_d2(*b, *p, *q),
                ]
            )
            if (join >= r2).all() and not _float_crosses(p, q, a, b, 0.0)[0].any():
                out.append(self.points[int(k)])
        return out

    def _cell(self, point: Point) -> tuple[int, int]:
        i, j = point[0] / self.spacing, point[1] / self.spacing
        if i.denominator != 1 or j.denominator != 1:
            raise ValueError(f"{point} is not a grid point")
        return (int(i), int(j))
