"""The fingers' free space, bounded by a box and cut into triangles, exactly.

The free space of one point finger is the closed complement ``F`` of the polygon's
interior. For the global capture sweep (:mod:`exactcap.cages.capture`) it is enough to keep the
part inside a box ``B`` that strictly contains the polygon: the nearest-point projection
onto ``B`` maps ``F`` into ``F ∩ B``, moves no point of ``B``, and never increases the
distance between two fingers, so a motion of the fingers with openings at most ``c`` maps to
one inside the box (the argument is spelled out in :mod:`exactcap.cages.capture`).

``B`` minus the polygon's interior is a polygon with one hole. Two cuts, from the leftmost
vertex to the box's left side and from the rightmost vertex to its right side, split it into
two simple polygons, and each is triangulated by ear clipping with exact integer
orientation tests. No vertex is added except the box's corners and the cuts' two ends, all
integers, so the triangles meet edge to edge and every triangle is convex: the pieces
Pipattanasomporn and Sudsang's caging search is built on, with ``n + 6`` triangles for an
``n``-gon.

Cost: O(n^2) orientation tests (each ear test scans the remaining vertices; after a cut
only the two neighbours are tested again).
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass

from exactcap.errors import InvariantError
from exactcap.geometry.polygon import Ring

__all__ = ["Triangulation", "triangulate_free_space"]

# Cut directions (a, b): left cuts run along (-a, b), right cuts along (a, b); b < a keeps
# each cut's end strictly between the box's corners. Three directions, so one of them is
# parallel to neither edge at the cut's vertex (a cut must not make a straight corner).
_CUT_DIRECTIONS = ((2, 1), (3, 1), (3, 2))
_MARGIN_UNIT = 6  # every cut end is an integer point when the margin is a multiple of 6


@dataclass(frozen=True, slots=True)
class Triangulation:
    """The bounded free space ``B`` minus the polygon's interior, as triangles.

    Vertices ``0 .. n-1`` are the ring's vertices (frame units); the others are the box's
    corners and the two cut ends. ``triangles`` list vertex indices counter-clockwise;
    ``edges`` are vertex pairs ``(u, v)`` with ``u < v``; ``triangle_edges[t]`` names the
    three edges of triangle ``t``; ``edge_triangles[e]`` the one or two triangles having
    edge ``e`` (one for the polygon's edges and the box's sides).
    """

    xs: tuple[int, ...]
    ys: tuple[int, ...]
    triangles: tuple[tuple[int, int, int], ...]
    edges: tuple[tuple[int, int], ...]
    triangle_edges: tuple[tuple[int, int, int], ...]
    edge_triangles: tuple[tuple[int, ...], ...]
    polygon_vertex_count: int

    @classmethod
    def from_triangles(
        cls,
        xs: Sequence[int],
        ys: Sequence[int],
        triangles: Sequence[tuple[int, int, int]],
        polygon_vertex_count: int,
    ) -> Triangulation:
        """Edges and adjacency for counter-clockwise triangles meeting edge to edge. O(m)."""
        edge_ids: dict[tuple[int, int], int] = {}
        edge_triangles: list[list[int]] = []
        triangle_edges: list[tuple[int, int, int]] = []
        for t, (a, b, c) in enumerate(triangles):
            ids = []
            for u, v in ((a, b), (b, c), (c, a)):
                key = (min(u, v), max(u, v))
                if key not in edge_ids:
                    edge_ids[key] = len(edge_triangles)
                    edge_triangles.append([])
                edge_triangles[edge_ids[key]].append(t)
                ids.append(edge_ids[key])
            triangle_edges.append((ids[0], ids[1], ids[2]))
        if any(len(ts) > 2 for ts in edge_triangles):
            raise InvariantError("a free-space edge belongs to more than two triangles")
        return cls(
            tuple(xs),
            tuple(ys),
            tuple(triangles),
            tuple(edge_ids),
            tuple(triangle_edges),
            tuple(tuple(ts) for ts in edge_triangles),
            polygon_vertex_count,
        )

    def on_box(self, vertex: int) -> bool:
        """Whether ``vertex`` lies on the box's boundary (the extreme coordinates)."""
        return self.xs[vertex] in (min(self.xs), max(self.xs)) or self.ys[vertex] in (
            min(self.ys),
            max(self.ys),
        )


def _orient(xs: Sequence[int], ys: Sequence[int], a: int, b: int, c: int) -> int:
    value = (xs[b] - xs[a]) * (ys[c] - ys[a]) - (ys[b] - ys[a]) * (xs[c] - xs[a])
    return (value > 0) - (value < 0)


def _cut_direction(
    xs: Sequence[int], ys: Sequence[int], vertex: int, n: int, sx: int
) -> tuple[int, int]:
    """A cut direction ``(sx * a, b)`` not parallel to either edge at ``vertex``."""
    for a, b in _CUT_DIRECTIONS:
        dx, dy = sx * a, b
        if all(
            dx * (ys[w] - ys[vertex]) - dy * (xs[w] - xs[vertex]) != 0
            for w in ((vertex - 1) % n, (vertex + 1) % n)
        ):
            return dx, dy
    raise InvariantError("no cut direction avoids both edges at an extreme vertex")


def _ear_clip(xs: Sequence[int], ys: Sequence[int], cycle: list[int]) -> list[tuple[int, int, int]]:
    """Triangles of the simple counter-clockwise polygon ``cycle`` (vertex indices).

    A strictly convex corner is an ear when no other vertex lies in its closed triangle
    (Meisters' two-ears theorem guarantees one while more than three corners are left).
    O(k^2) orientation tests for k corners.
    """
    k = len(cycle)
    prev = {v: cycle[i - 1] for i, v in enumerate(cycle)}
    succ = {v: cycle[(i + 1) % k] for i, v in enumerate(cycle)}
    alive = set(cycle)

    def is_ear(v: int) -> bool:
        a, c = prev[v], succ[v]
        if _orient(xs, ys, a, v, c) <= 0:
            return False
        for w in alive:
            if w in (a, v, c):
                continue
            if (
                _orient(xs, ys, a, v, w) >= 0
                and _orient(xs, ys, v, c, w) >= 0
                and _orient(xs, ys, c, a, w) >= 0
            ):
                return False
        return True

    ears = {v for v in cycle if is_ear(v)}
    triangles: list[tuple[int, int, int]] = []
    while len(alive) > 3:
        if not ears:
            raise InvariantError("ear clipping found no ear: the cut polygon is not simple")
        v = min(ears)  # deterministic output
        a, c = prev[v], succ[v]
        triangles.append((a, v, c))
        alive.discard(v)
        ears.discard(v)
        succ[a], prev[c] = c, a
        for w in (a, c):
            if is_ear(w):
                ears.add(w)
            else:
                ears.discard(w)
    a = next(iter(alive))
    b = succ[a]
    c = succ[b]
    if _orient(xs, ys, a, b, c) <= 0:
        raise InvariantError("ear clipping left a degenerate last triangle")
    triangles.append((a, b, c))
    return triangles


def triangulate_free_space(ring: Ring) -> Triangulation:
    """Triangulate the box around ``ring`` minus the polygon's interior. O(n^2).

    The box has the polygon's bounding box plus a margin of at least its larger side on
    every side. The result is checked: the triangles' areas add up exactly to the box's
    area minus the polygon's (an :class:`~exactcap.errors.InvariantError` otherwise).
    """
    n = len(ring)
    xs, ys = list(ring.xs), list(ring.ys)
    x_lo, x_hi, y_lo, y_hi = min(xs), max(xs), min(ys), max(ys)
    span = max(x_hi - x_lo, y_hi - y_lo, 1)
    margin = _MARGIN_UNIT * (span // _MARGIN_UNIT + 1)
    left = min(range(n), key=lambda k: (xs[k], ys[k]))
    right = max(range(n), key=lambda k: (xs[k], ys[k]))
    bx0, bx1, by0, by1 = x_lo - margin, x_hi + margin, y_lo - margin, y_hi + margin
    ldx, ldy = _cut_direction(xs, ys, left, n, -1)
    rdx, rdy = _cut_direction(xs, ys, right, n, 1)
    corners = [(bx0, by0), (bx1, by0), (bx1, by1), (bx0, by1)]
    cut_left = (bx0, ys[left] + margin * ldy // -ldx)  # exact: margin is a multiple of 6
    cut_right = (bx1, ys[right] + margin * rdy // rdx)
    for x, y in [*corners, cut_left, cut_right]:
        xs.append(x)
        ys.append(y)
    bl, br, tr, tl, sl, sr = range(n, n + 6)

    def chain(start: int, stop: int) -> list[int]:
        """Ring vertices from ``start`` down to ``stop`` (clockwise), both included."""
        out = [start]
        while out[-1] != stop:
            out.append((out[-1] - 1) % n)
        return out

    upper = [sr, tr, tl, sl, *chain(left, right)]
    lower = [sl, bl, br, sr, *chain(right, left)]
    triangles = _ear_clip(xs, ys, upper) + _ear_clip(xs, ys, lower)

    twice_area = sum(
        (xs[b] - xs[a]) * (ys[c] - ys[a]) - (ys[b] - ys[a]) * (xs[c] - xs[a])
        for a, b, c in triangles
    )
    twice_polygon = sum(
        ring.xs[k] * ring.ys[(k + 1) % n] - ring.xs[(k + 1) % n] * ring.ys[k] for k in range(n)
    )
    if twice_area != 2 * (bx1 - bx0) * (by1 - by0) - twice_polygon:
        raise InvariantError("the free-space triangles do not cover the box minus the polygon")

    return Triangulation.from_triangles(xs, ys, triangles, n)
