"""The polygon model: a validated simple polygon, and the ring exactcap computes on.

:class:`Polygon` keeps the user's vertex list exactly as given (either orientation, the
user's indices) and validates it exactly. Its :attr:`Polygon.ring` is the same boundary as
exactcap's algorithms see it: counter-clockwise, integer coordinates over the common
denominator (:class:`exactcap.arithmetic.frame.IntegerFrame`), with the map back to the
user's indices.

User indexing (``GEOMETRY.md``): vertex ``i`` is the i-th pair given; edge ``j`` runs from
vertex ``j`` to vertex ``j + 1 mod n``. Every index in every message and output is the
user's.

Validation, each failure a one-line :class:`PolygonError`: fewer than three vertices, a
repeated vertex, zero area (all vertices on one line), a straight vertex (on the segment
between its neighbours; merged instead with ``merge_collinear=True``), a spike (two
consecutive edges overlap), and non-adjacent edges that cross, touch or overlap. O(n log n).
"""

from __future__ import annotations

from collections.abc import Iterable, Sequence
from dataclasses import dataclass
from enum import Enum
from fractions import Fraction
from typing import Literal

from exactcap.arithmetic.frame import IntegerFrame
from exactcap.arithmetic.rationals import format_point, from_float, to_rational
from exactcap.errors import NumberError, PolygonError
from exactcap.geometry.validation import (
    Corner,
    Intersection,
    IntersectionKind,
    all_collinear,
    degenerate_corners,
    find_intersection,
    repeated_vertex,
)

__all__ = ["Orientation", "Point", "Polygon", "Ring"]

Point = tuple[Fraction, Fraction]


class Orientation(Enum):
    """The orientation of the user's vertex list."""

    COUNTERCLOCKWISE = "counterclockwise"
    CLOCKWISE = "clockwise"


@dataclass(frozen=True, slots=True)
class Ring:
    """The boundary in exactcap's working form: counter-clockwise, integer coordinates.

    Ring vertex ``k`` is user vertex ``user_vertex[k]``; ring edge ``k`` (from ring vertex
    ``k`` to ``k + 1``) is the chain of user edges ``user_chain[k]`` (one edge unless
    collinear vertices were merged). ``reflex[k]`` marks concave vertices. The cone of ring
    vertex ``k`` is the open cone of its edges' inward normals, from ``cone_a[k]`` to
    ``cone_b[k]`` counter-clockwise (:mod:`exactcap.geometry.predicates`). ``user_xs``/``user_ys``
    hold every user vertex in frame units, merged ones included, and ``points`` the ring's
    vertices in the user's units.
    """

    frame: IntegerFrame
    xs: tuple[int, ...]
    ys: tuple[int, ...]
    user_vertex: tuple[int, ...]
    user_chain: tuple[tuple[int, ...], ...]
    reflex: tuple[bool, ...]
    cone_a: tuple[tuple[int, int], ...]
    cone_b: tuple[tuple[int, int], ...]
    user_xs: tuple[int, ...]
    user_ys: tuple[int, ...]
    points: tuple[Point, ...]

    @classmethod
    def counterclockwise(
        cls,
        frame: IntegerFrame,
        xs: Sequence[int],
        ys: Sequence[int],
        user_vertex: Sequence[int],
        user_chain: Sequence[tuple[int, ...]],
        user_xs: Sequence[int],
        user_ys: Sequence[int],
    ) -> Ring:
        """Build a ring from a counter-clockwise vertex list with no degenerate corner. O(n)."""
        n = len(xs)
        reflex: list[bool] = []
        cone_a: list[tuple[int, int]] = []
        cone_b: list[tuple[int, int]] = []
        for k in range(n):
            # Inward normal of an edge along d is (-d.y, d.x) for a counter-clockwise ring.
            in_x, in_y = xs[k] - xs[k - 1], ys[k] - ys[k - 1]
            out_x, out_y = xs[(k + 1) % n] - xs[k], ys[(k + 1) % n] - ys[k]
            normal_in = (-in_y, in_x)
            normal_out = (-out_y, out_x)
            concave = in_x * out_y - in_y * out_x < 0
            reflex.append(concave)
            # The normals' cross product has the sign of the turn, so a concave vertex
            # lists its normals clockwise: swap them to give the cone counter-clockwise.
            cone_a.append(normal_out if concave else normal_in)
            cone_b.append(normal_in if concave else normal_out)
        return cls(
            frame,
            tuple(xs),
            tuple(ys),
            tuple(user_vertex),
            tuple(user_chain),
            tuple(reflex),
            tuple(cone_a),
            tuple(cone_b),
            tuple(user_xs),
            tuple(user_ys),
            tuple((frame.coordinate(x), frame.coordinate(y)) for x, y in zip(xs, ys, strict=True)),
        )

    def __len__(self) -> int:
        return len(self.xs)

    def point(self, k: int) -> Point:
        """The user's coordinates of ring vertex ``k``."""
        return self.points[k]

    def user_point(self, x: Fraction, y: Fraction) -> Point:
        """The user's coordinates of a point given in frame units."""
        return (self.frame.coordinate(x), self.frame.coordinate(y))

    def user_edge_at(self, k: int, x: Fraction, y: Fraction) -> int:
        """The user edge of ring edge ``k``'s chain that holds the frame point ``(x, y)``.

        At the junction of two merged user edges, the one entering it in the user's order is
        returned. O(length of the chain).
        """
        return _edge_of_chain_holding(self.user_chain[k], self.user_xs, self.user_ys, x, y)


class Polygon:
    """A simple polygon with exact rational vertices, validated on construction.

    ``Polygon(vertices)`` takes pairs of exact numbers: ``int``, ``str`` (``"0.1"``,
    ``"1/3"``), ``Fraction``, gmpy2 ``mpq`` (see :mod:`exactcap.arithmetic.rationals`). Floats are
    refused; :meth:`from_floats` converts them explicitly. Raises :class:`PolygonError` (or
    :class:`NumberError` for a bad coordinate) with a one-line message naming the place.

    With ``merge_collinear=True`` straight vertices are removed instead of refused: the
    edges through them become one edge of the ring, and results name the user edge that
    holds each finger.
    """

    __slots__ = ("_merged", "_name", "_orientation", "_ring", "_vertices")

    def __init__(
        self,
        vertices: Iterable[Sequence[object]],
        *,
        name: str | None = None,
        merge_collinear: bool = False,
    ) -> None:
        points = [_vertex_pair(index, vertex) for index, vertex in enumerate(vertices)]
        self._vertices: tuple[Point, ...] = tuple(points)
        self._name = name
        self._ring, self._orientation, self._merged = _validated_ring(points, merge_collinear)

    @classmethod
    def from_floats(
        cls,
        vertices: Iterable[Sequence[float]],
        *,
        mode: Literal["binary", "shortest"] = "binary",
        name: str | None = None,
        merge_collinear: bool = False,
    ) -> Polygon:
        """Build a polygon from float pairs, converted explicitly by :func:`from_float`.

        ``mode="binary"`` takes each double's exact value; ``mode="shortest"`` the shortest
        decimal that rounds to it (what was typed, for data that went through text).
        """
        converted = []
        for index, vertex in enumerate(vertices):
            pair = tuple(vertex)
            if len(pair) != 2:
                raise PolygonError(f"vertex {index} must be a pair [x, y], got {len(pair)} values")
            try:
                converted.append((from_float(pair[0], mode), from_float(pair[1], mode)))
            except NumberError as error:
                raise NumberError(f"vertex {index}: {error}") from None
        return cls(converted, name=name, merge_collinear=merge_collinear)

    @property
    def vertices(self) -> tuple[Point, ...]:
        """The user's vertices, exactly, in the user's order (merged ones included)."""
        return self._vertices

    @property
    def name(self) -> str | None:
        """The polygon's name, if one was given."""
        return self._name

    @property
    def orientation(self) -> Orientation:
        """The orientation of the user's vertex list."""
        return self._orientation

    @property
    def merged_vertices(self) -> tuple[int, ...]:
        """User indices of straight vertices removed by ``merge_collinear=True``."""
        return self._merged

    @property
    def ring(self) -> Ring:
        """The counter-clockwise integer ring that exactcap's algorithms work on."""
        return self._ring

    @property
    def reflex_vertices(self) -> tuple[int, ...]:
        """User indices of the concave (reflex) vertices, ascending."""
        ring = self._ring
        return tuple(sorted(ring.user_vertex[k] for k in range(len(ring)) if ring.reflex[k]))

    def __len__(self) -> int:
        return len(self._vertices)

    def __repr__(self) -> str:
        label = f" {self._name!r}" if self._name else ""
        return f"<Polygon{label} with {len(self._vertices)} vertices, {self._orientation.value}>"


def _vertex_pair(index: int, vertex: object) -> Point:
    if isinstance(vertex, str | bytes) or not isinstance(vertex, Sequence):
        raise PolygonError(f"vertex {index} must be a pair [x, y], got {vertex!r}")
    if len(vertex) != 2:
        raise PolygonError(f"vertex {index} must be a pair [x, y], got {len(vertex)} values")
    coordinates = []
    for axis, value in zip("xy", vertex, strict=True):
        try:
            coordinates.append(to_rational(value))
        except NumberError as error:
            raise NumberError(f"vertex {index}: {axis}: {error}") from None
    return coordinates[0], coordinates[1]


def _chain_edges(n: int, start: int, stop: int) -> tuple[int, ...]:
    """User edges from user vertex ``start`` forward to user vertex ``stop``."""
    count = (stop - start) % n or n
    return tuple((start + step) % n for step in range(count))


def _validated_ring(
    points: list[Point], merge_collinear: bool
) -> tuple[Ring, Orientation, tuple[int, ...]]:
    n = len(points)
    if n < 3:
        raise PolygonError(f"a polygon needs at least 3 vertices, got {n}")
    repeated = repeated_vertex(points)
    if repeated is not None:
        first, second = repeated
        raise PolygonError(
            f"vertices {first} and {second} are the same point {format_point(*points[first])}"
        )
    frame = IntegerFrame.for_values(value for point in points for value in point)
    xs = [frame.to_int(x) for x, _ in points]
    ys = [frame.to_int(y) for _, y in points]
    if all_collinear(xs, ys):
        raise PolygonError(f"the polygon has zero area: all {n} vertices lie on one line")
    merged: list[int] = []
    for vertex, corner in degenerate_corners(xs, ys):
        before, after = (vertex - 1) % n, (vertex + 1) % n
        where = format_point(*points[vertex])
        if corner is Corner.SPIKE:
            raise PolygonError(
                f"edges {before} and {vertex} overlap: the boundary doubles back at "
                f"vertex {vertex} {where}"
            )
        if not merge_collinear:
            raise PolygonError(
                f"vertex {vertex} {where} is straight: it lies on the segment between "
                f"vertices {before} and {after} (merge it with --merge-collinear)"
            )
        merged.append(vertex)
    removed = set(merged)
    kept = [i for i in range(n) if i not in removed]
    kept_xs = [xs[i] for i in kept]
    kept_ys = [ys[i] for i in kept]
    chains = [_chain_edges(n, kept[i], kept[(i + 1) % len(kept)]) for i in range(len(kept))]
    meeting = find_intersection(kept_xs, kept_ys)
    if meeting is not None:
        raise PolygonError(_intersection_message(meeting, kept, chains, xs, ys, frame))
    twice_area = sum(
        kept_xs[i - 1] * kept_ys[i] - kept_xs[i] * kept_ys[i - 1] for i in range(len(kept))
    )
    orientation = Orientation.COUNTERCLOCKWISE if twice_area > 0 else Orientation.CLOCKWISE
    if orientation is Orientation.COUNTERCLOCKWISE:
        order = list(range(len(kept)))
        ring_chains = chains
    else:
        order = list(reversed(range(len(kept))))
        # Ring edge k joins ring vertices k and k+1, i.e. kept[order[k]] and the kept vertex
        # before it in the user's order: that is user chain order[k] - 1.
        ring_chains = [chains[(order[k] - 1) % len(kept)] for k in range(len(kept))]
    ring = Ring.counterclockwise(
        frame,
        [kept_xs[i] for i in order],
        [kept_ys[i] for i in order],
        [kept[i] for i in order],
        ring_chains,
        xs,
        ys,
    )
    return ring, orientation, tuple(merged)


def _edge_of_chain_holding(
    chain: tuple[int, ...], xs: Sequence[int], ys: Sequence[int], x: Fraction, y: Fraction
) -> int:
    """The first user edge of a straight chain (in the user's order) that holds point (x, y)."""
    n = len(xs)
    for edge in chain:
        a, b = edge, (edge + 1) % n
        # The chain is straight and the point on it: the edge holds it if its box does.
        if min(xs[a], xs[b]) <= x <= max(xs[a], xs[b]) and min(ys[a], ys[b]) <= y <= max(
            ys[a], ys[b]
        ):
            return edge
    return chain[0]


def _intersection_message(
    meeting: Intersection,
    kept: list[int],
    chains: list[tuple[int, ...]],
    xs: list[int],
    ys: list[int],
    frame: IntegerFrame,
) -> str:
    """Word a meeting of kept-ring edges in the user's indices and coordinates."""

    def user_point(point: tuple[Fraction, Fraction]) -> str:
        return format_point(frame.coordinate(point[0]), frame.coordinate(point[1]))

    def user_edge(chain_index: int, point: tuple[Fraction, Fraction]) -> int:
        return _edge_of_chain_holding(chains[chain_index], xs, ys, point[0], point[1])

    first, second = meeting.first, meeting.second
    if meeting.kind is IntersectionKind.CROSSING:
        point = meeting.points[0]
        edges = sorted((user_edge(first, point), user_edge(second, point)))
        return f"edges {edges[0]} and {edges[1]} cross at {user_point(point)}"
    if meeting.kind is IntersectionKind.TOUCHING:
        assert meeting.vertex is not None
        point = meeting.points[0]
        return (
            f"vertex {kept[meeting.vertex]} at {user_point(point)} touches edge "
            f"{user_edge(second, point)}"
        )
    start, stop = meeting.points
    middle = ((start[0] + stop[0]) / 2, (start[1] + stop[1]) / 2)
    edges = sorted((user_edge(first, middle), user_edge(second, middle)))
    return f"edges {edges[0]} and {edges[1]} overlap from {user_point(start)} to {user_point(stop)}"
