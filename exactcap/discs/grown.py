"""The grown boundary: where the centre of a disc finger of radius r touches the polygon.

The centres of discs of radius ``r`` that touch the polygon ``P`` without overlapping it lie
on the boundary of the dilation ``G = P + disc(r)``. Its pieces come from the *raw offset
curve*: every edge moved outwards by ``r`` (an offset segment) and, at every convex vertex,
the arc of radius ``r`` between its edges' outward normals (concave vertices never
contribute an arc: every point of such a circle outside ``P`` is strictly closer than ``r``
to one of the vertex's edges or their far ends). ``G``'s boundary is the part of the raw
curve at distance exactly ``r`` from ``P``; the finger comes from outside, so only the outer
component counts: pockets whose mouth is narrower than ``2r`` vanish with their features.

Construction (all decisions exact, in a :class:`~exactcap.arithmetic.surds.SqrtTower`):

1. raw pieces, counter-clockwise; every intersection of two non-adjacent pieces
   (segment-segment, segment-arc, arc-arc; collinear overlaps split at each other's ends);
2. each piece split at its intersection points; a sub-piece is kept iff a point strictly
   inside it is at distance ``>= r`` from every edge (the status can change only where
   another piece crosses, since the raw curve covers the whole level set ``dist = r``);
3. the outer loop is walked from the lowest point of ``G`` (below the lowest vertex), each
   kept sub-piece followed by the one that starts where it ends. A point where the grown
   boundary touches itself (a disc fitting a gap exactly) is refused with its coordinates.

Every junction of two pieces that were not already tangent neighbours on the raw curve is a
reflex corner of ``G`` (a corner of a union of two regions whose boundaries cross): an
offset vertex (edge-edge) or an arc-edge, edge-arc or arc-arc corner. These corners are the
grown boundary's "concave vertices" and take fingers with two contacts.

Complexity: O(n^2) piece pairs (rigorous bounding boxes skip most), then O(n) distance tests
per sub-piece, O(n^2) for a polygon whose raw curve crosses itself O(n) times; the walk is
O(k^2) in the number k of kept sub-pieces (exact point matching).
"""

from __future__ import annotations

import functools
import itertools
import math
from collections.abc import Iterable, Sequence
from dataclasses import dataclass
from fractions import Fraction
from typing import Any, Literal

import numpy as np

from exactcap.arithmetic.ordering import sign
from exactcap.arithmetic.rationals import format_rational
from exactcap.arithmetic.surds import SqrtTower, Surd, SurdPoint
from exactcap.discs.boxes import EdgeBoxes, box_arrays, down_up, meeting_pairs, rounded_point
from exactcap.discs.clearance import on_boundary
from exactcap.errors import InputError, InvariantError, PolygonError
from exactcap.geometry.polygon import Polygon
from exactcap.progress import task

__all__ = ["GrownBoundary", "GrownCorner", "GrownPiece", "build_grown_boundary", "grow"]

Vector = tuple[Fraction, Fraction]
PieceKind = Literal["edge", "arc"]


@dataclass(frozen=True, slots=True)
class GrownPiece:
    """One smooth piece of the grown boundary, traversed counter-clockwise.

    ``kind == "edge"``: part of the offset of ring edge ``source``, along the edge's
    direction ``direction``. ``kind == "arc"``: part of the circle of radius ``r`` about ring
    vertex ``source`` (a convex vertex) at ``centre``, counter-clockwise and under half a turn.
    """

    kind: PieceKind
    source: int
    start: SurdPoint
    end: SurdPoint
    centre: tuple[Fraction, Fraction] | None = None
    direction: Vector | None = None

    def inward_normal_at(self, point: SurdPoint) -> tuple[Surd | Fraction, Surd | Fraction]:
        """A normal pointing into ``G`` at ``point`` of this piece (not of unit length)."""
        if self.kind == "edge":
            assert self.direction is not None
            return (-self.direction[1], self.direction[0])
        assert self.centre is not None
        return (self.centre[0] - point[0], self.centre[1] - point[1])

    def tangent_at(self, point: SurdPoint) -> tuple[Surd | Fraction, Surd | Fraction]:
        """The direction of travel at ``point`` (not of unit length)."""
        normal = self.inward_normal_at(point)
        return (normal[1], -normal[0])


@dataclass(frozen=True, slots=True)
class GrownCorner:
    """The junction at the start of piece ``index`` (between pieces ``index - 1`` and ``index``).

    ``origin`` is ``"smooth"`` where an offset edge runs tangentially into its vertex's arc,
    else the kinds of the incoming and outgoing pieces: ``"edge-edge"`` (an offset vertex at a
    concave vertex or where distant edges' offsets cross), ``"arc-edge"``, ``"edge-arc"`` or
    ``"arc-arc"`` (a disc wedged between two convex corners).
    """

    index: int
    point: SurdPoint
    origin: str

    @property
    def reflex(self) -> bool:
        """Whether a finger can sit here with two contacts (every non-smooth junction)."""
        return self.origin != "smooth"


@dataclass(frozen=True)
class GrownBoundary:
    """The outer boundary of ``polygon`` dilated by ``radius``: pieces and corners, in order."""

    polygon: Polygon
    radius: Fraction
    tower: SqrtTower
    pieces: tuple[GrownPiece, ...]
    corners: tuple[GrownCorner, ...]
    radius_value: Any = None  # the radius in the tower's arithmetic (the twin's float)
    #: Whether consumers may skip work by rigorous float filters (off for the checker, whose
    #: exact and float runs must take the same signs in the same order).
    prefilter: bool = False

    def corner_key(self, corner: GrownCorner) -> tuple[object, ...]:
        """A name for a corner that does not depend on piece numbering: origin and sources."""
        return (corner.origin, self.piece_key(corner.index - 1), self.piece_key(corner.index))

    def piece_key(self, index: int) -> tuple[str, int]:
        """``("edge", user edge)`` or ``("arc", user vertex)``: where a piece comes from."""
        piece = self.pieces[index % len(self.pieces)]
        ring = self.polygon.ring
        if piece.kind == "edge":
            return ("edge", ring.user_chain[piece.source][0])
        return ("arc", ring.user_vertex[piece.source])

    def describe_piece(self, index: int) -> str:
        """``"offset of edge 3"`` or ``"arc of vertex 4"`` in the user's indices."""
        piece = self.pieces[index]
        ring = self.polygon.ring
        if piece.kind == "edge":
            chain = ring.user_chain[piece.source]
            edges = ", ".join(str(e) for e in chain)
            return f"offset of edge{'s' if len(chain) > 1 else ''} {edges}"
        return f"arc of vertex {ring.user_vertex[piece.source]}"

    def corner_vertex(self, corner: GrownCorner) -> int | None:
        """The user's concave vertex whose offset vertex ``corner`` is, if it is one."""
        if corner.origin != "edge-edge":
            return None
        ring = self.polygon.ring
        incoming, outgoing = self.pieces[corner.index - 1], self.pieces[corner.index]
        if (incoming.source + 1) % len(ring) != outgoing.source:
            return None
        return ring.user_vertex[outgoing.source]

    def describe_corner(self, corner: GrownCorner) -> str:
        """``"offset vertex of vertex 2"`` or ``"arc-arc corner of arc of vertex 1 and ..."``."""
        vertex = self.corner_vertex(corner)
        if vertex is not None:
            return f"offset vertex of vertex {vertex}"
        before = self.describe_piece(corner.index - 1)
        after = self.describe_piece(corner.index)
        return f"{corner.origin} corner of {before} and {after}"

    def user_source(self, index: int) -> tuple[str, tuple[int, ...]]:
        """``("edge", user edges)`` or ``("vertex", (user vertex,))`` behind piece ``index``."""
        piece = self.pieces[index]
        ring = self.polygon.ring
        if piece.kind == "edge":
            return "edge", ring.user_chain[piece.source]
        return "vertex", (ring.user_vertex[piece.source],)


@dataclass(slots=True)
class _Raw:
    piece: GrownPiece
    splits: list[SurdPoint]


def grow(polygon: Polygon, radius: object, tower: SqrtTower | None = None) -> GrownBoundary:
    """The grown boundary of ``polygon`` for fingers of radius ``radius > 0`` (exact rational).

    ``tower`` is the arithmetic context for the coordinates (a new one by default; pass one to
    compare the results of several polygons exactly). Raises :class:`PolygonError` when the
    grown boundary touches itself. See the module docstring for the method and complexity.
    """
    r = _radius(radius)
    tower = tower if tower is not None else SqrtTower()
    return build_grown_boundary(polygon, r, tower, polygon.ring.points, r, prefilter=True)


def build_grown_boundary(
    polygon: Polygon,
    radius: Fraction,
    tower: Any,
    points: Sequence[tuple[Any, Any]],
    r: Any,
    *,
    prefilter: bool,
) -> GrownBoundary:
    """The construction of :func:`grow` over any arithmetic context.

    ``points`` (the ring's vertices, counter-clockwise) and ``r`` are Fractions or elements
    of ``tower``: a :class:`SqrtTower` (exact) or a
    :class:`~exactcap.arithmetic.bounded_floats.FloatContext` (the float twin).
    ``prefilter`` enables the rigorous bounding-box skips; the checker turns it off so that
    the exact and the float run take the same signs in the same order.
    """
    n = len(points)
    reflex = []
    for k in range(n):
        before, here, after = points[k - 1], points[k], points[(k + 1) % n]
        turn = _cross(
            here[0] - before[0], here[1] - before[1], after[0] - here[0], after[1] - here[1]
        )
        reflex.append(sign(turn) < 0)
    directions, starts, ends = [], [], []
    for k in range(n):
        a, b = points[k], points[(k + 1) % n]
        dx, dy = b[0] - a[0], b[1] - a[1]
        scale = r * tower.sqrt(dx * dx + dy * dy) / (dx * dx + dy * dy)
        ox, oy = dy * scale, -dx * scale  # outward unit normal times r
        directions.append((dx, dy))
        starts.append((ox + a[0], oy + a[1]))
        ends.append((ox + b[0], oy + b[1]))
    # Junctions are shared objects, so a float run compares them by identity, exactly.
    raw: list[_Raw] = []
    for k in range(n):
        raw.append(_Raw(GrownPiece("edge", k, starts[k], ends[k], direction=directions[k]), []))
        following = (k + 1) % n
        if not reflex[following]:
            arc = GrownPiece("arc", following, ends[k], starts[following], centre=points[following])
            raw.append(_Raw(arc, []))
    _split_at_intersections(raw, r, prefilter)
    boxes = EdgeBoxes(points, r) if prefilter else None
    kept = []
    with task("grown boundary: pieces kept", len(raw)) as advance:
        for index, item in enumerate(raw):
            advance(1)
            for sub in _sub_pieces(item):
                inside = _interior_point(sub, r)
                edges = boxes.near(inside) if boxes is not None else range(n)
                if on_boundary(inside, points, r, edges, _own_edges(sub, n)):
                    kept.append((index, sub))
    loop = _outer_loop(kept, raw, points, r, prefilter)
    pieces, corners = _corners(loop, raw)
    return GrownBoundary(polygon, radius, tower, tuple(pieces), tuple(corners), r, prefilter)


def _radius(value: object) -> Fraction:
    from exactcap.arithmetic.rationals import to_rational

    r = to_rational(value)
    if r <= 0:
        raise InputError(f"the finger radius must be positive, not {format_rational(r)}")
    return r


# -- intersections ---------------------------------------------------------------------------
def _cross(ax: object, ay: object, bx: object, by: object) -> Surd:
    return ax * by - ay * bx  # type: ignore[operator, no-any-return]


def _box(piece: GrownPiece, r: Any) -> tuple[float, float, float, float]:
    """Doubles ``(x_lo, y_lo, x_hi, y_hi)`` certainly enclosing the piece (to skip work)."""
    if piece.kind == "arc":
        assert piece.centre is not None
        (x_lo, x_hi), (y_lo, y_hi) = down_up(piece.centre[0]), down_up(piece.centre[1])
        radius = down_up(r)[1]
        below, above = -math.inf, math.inf
        return (
            math.nextafter(x_lo - radius, below),
            math.nextafter(y_lo - radius, below),
            math.nextafter(x_hi + radius, above),
            math.nextafter(y_hi + radius, above),
        )
    xs = [b for p in (piece.start, piece.end) for b in down_up(p[0])]
    ys = [b for p in (piece.start, piece.end) for b in down_up(p[1])]
    return min(xs), min(ys), max(xs), max(ys)


def _split_at_intersections(raw: list[_Raw], r: Any, prefilter: bool) -> None:
    count = len(raw)
    meets = meeting_pairs(box_arrays([_box(item.piece, r) for item in raw])) if prefilter else None
    with task("grown boundary: crossings", count) as advance:
        for i in range(count):
            advance(1)
            _split_one(raw, i, r, meets)


def _split_one(raw: list[_Raw], i: int, r: Any, meets: Any) -> None:
    """Record the crossings of raw piece ``i`` with the later ones (those ``meets`` keeps)."""
    count = len(raw)
    if meets is None:
        later: Iterable[int] = range(i + 1, count)
    else:
        later = (np.nonzero(meets[i, i + 1 :])[0] + (i + 1)).tolist()
    for j in later:
        if _tangent_neighbours(i, j, count, raw):
            continue
        on_i, on_j = _intersections(raw[i].piece, raw[j].piece, r)
        raw[i].splits.extend(on_i)
        raw[j].splits.extend(on_j)


def _tangent_neighbours(i: int, j: int, count: int, raw: list[_Raw]) -> bool:
    """An offset edge and its own vertex's arc meet tangentially at a shared end, only there."""
    if (j - i) % count not in (1, count - 1):
        return False
    return "arc" in (raw[i].piece.kind, raw[j].piece.kind)


def _intersections(p: GrownPiece, q: GrownPiece, r: Any) -> tuple[list[SurdPoint], list[SurdPoint]]:
    if p.kind == "edge" and q.kind == "edge":
        return _segment_segment(p, q)
    if p.kind == "edge":
        found = _segment_arc(p, q, r)
        return found, found
    if q.kind == "edge":
        found = _segment_arc(q, p, r)
        return found, found
    found = _arc_arc(p, q, r)
    return found, found


def _segment_segment(p: GrownPiece, q: GrownPiece) -> tuple[list[SurdPoint], list[SurdPoint]]:
    assert p.direction is not None and q.direction is not None
    (px, py), (qx, qy) = p.direction, q.direction
    gap = (q.start[0] - p.start[0], q.start[1] - p.start[1])
    denominator = px * qy - py * qx
    if denominator != 0:
        t = _cross(gap[0], gap[1], qx, qy) / denominator
        u = _cross(gap[0], gap[1], px, py) / denominator
        if 0 <= t <= 1 and 0 <= u <= 1:
            point = (p.start[0] + t * px, p.start[1] + t * py)
            return [point], [point]
        return [], []
    if sign(_cross(gap[0], gap[1], px, py)) != 0:
        return [], []  # parallel lines
    # Collinear: each piece is split where the other one's ends fall inside it.
    return _ends_within(q, p), _ends_within(p, q)


def _ends_within(source: GrownPiece, target: GrownPiece) -> list[SurdPoint]:
    assert target.direction is not None
    dx, dy = target.direction
    length2 = dx * dx + dy * dy
    found = []
    for point in (source.start, source.end):
        t = (point[0] - target.start[0]) * dx + (point[1] - target.start[1]) * dy
        if 0 < t < length2:
            found.append(point)
    return found


def _on_arc(arc: GrownPiece, point: SurdPoint) -> bool:
    assert arc.centre is not None
    cx, cy = arc.centre
    u = (point[0] - cx, point[1] - cy)
    s = (arc.start[0] - cx, arc.start[1] - cy)
    e = (arc.end[0] - cx, arc.end[1] - cy)
    return sign(_cross(s[0], s[1], u[0], u[1])) >= 0 and sign(_cross(u[0], u[1], e[0], e[1])) >= 0


def _segment_arc(segment: GrownPiece, arc: GrownPiece, r: Any) -> list[SurdPoint]:
    assert segment.direction is not None and arc.centre is not None
    dx, dy = segment.direction
    tower = segment.start[0].tower
    ax, ay = segment.start[0] - arc.centre[0], segment.start[1] - arc.centre[1]
    a = dx * dx + dy * dy
    b = ax * dx + ay * dy
    c = ax * ax + ay * ay - r * r
    discriminant = b * b - a * c
    if discriminant.sign() < 0:
        return []
    root = tower.sqrt(discriminant)
    found: list[SurdPoint] = []
    roots = [-b / a] if root.sign() == 0 else [(-b - root) / a, (-b + root) / a]
    for t in roots:
        if 0 <= t <= 1:
            point = (segment.start[0] + t * dx, segment.start[1] + t * dy)
            if _on_arc(arc, point):
                found.append(point)
    return found


def _arc_arc(p: GrownPiece, q: GrownPiece, r: Any) -> list[SurdPoint]:
    assert p.centre is not None and q.centre is not None
    tower = p.start[0].tower
    dx, dy = q.centre[0] - p.centre[0], q.centre[1] - p.centre[1]
    distance2 = dx * dx + dy * dy
    height2 = r * r / distance2 - Fraction(1, 4)
    if height2 < 0:
        return []
    h = tower.sqrt(height2)
    mx, my = (p.centre[0] + q.centre[0]) / 2, (p.centre[1] + q.centre[1]) / 2
    candidates = (
        [(tower(mx), tower(my))]
        if height2 == 0
        else [
            (mx - h * dy, my + h * dx),
            (mx + h * dy, my - h * dx),
        ]
    )
    return [point for point in candidates if _on_arc(p, point) and _on_arc(q, point)]


# -- splitting and classification ------------------------------------------------------------
def _order_key(piece: GrownPiece):  # type: ignore[no-untyped-def]
    if piece.kind == "edge":
        assert piece.direction is not None
        dx, dy = piece.direction

        def along(a: SurdPoint, b: SurdPoint) -> int:
            return ((a[0] - b[0]) * dx + (a[1] - b[1]) * dy).sign()

        return along
    assert piece.centre is not None
    cx, cy = piece.centre

    def around(a: SurdPoint, b: SurdPoint) -> int:
        # Sub-arcs span less than half a turn: b after a iff cross(a - c, b - c) > 0.
        return -sign(_cross(a[0] - cx, a[1] - cy, b[0] - cx, b[1] - cy))

    return around


def _sub_pieces(item: _Raw) -> list[GrownPiece]:
    piece = item.piece
    compare = _order_key(piece)
    inner = [p for p in item.splits if compare(piece.start, p) < 0 and compare(p, piece.end) < 0]
    inner.sort(key=functools.cmp_to_key(compare))
    stops = [piece.start]
    for point in inner:
        if compare(stops[-1], point) != 0:
            stops.append(point)
    stops.append(piece.end)
    return [
        GrownPiece(piece.kind, piece.source, a, b, piece.centre, piece.direction)
        for a, b in itertools.pairwise(stops)
    ]


def _interior_point(piece: GrownPiece, r: Any) -> SurdPoint:
    (ax, ay), (bx, by) = piece.start, piece.end
    if piece.kind == "edge":
        return ((ax + bx) / 2, (ay + by) / 2)
    assert piece.centre is not None
    cx, cy = piece.centre
    ux, uy = ax + bx - 2 * cx, ay + by - 2 * cy
    scale = r / ax.tower.sqrt(ux * ux + uy * uy)
    return (cx + ux * scale, cy + uy * scale)


def _own_edges(piece: GrownPiece, n: int) -> tuple[int, ...]:
    """The edges a piece's points are at distance exactly r from by construction.

    An offset edge's points are at distance r from their own edge; an arc's points from its
    vertex, which is the nearest point of both of the vertex's edges (the arc's directions lie
    in the vertex's normal cone, behind both edges). Testing them could only find equality.
    """
    if piece.kind == "edge":
        return (piece.source,)
    return ((piece.source - 1) % n, piece.source)


# -- the outer loop ------------------------------------------------------------------------------
def _same_point(a: SurdPoint, b: SurdPoint) -> bool:
    """Whether two points coincide: one sign, of their squared distance. Testing x and then
    y would make two points on a vertical line an exact zero in x, which a float run cannot
    certify although the points are far apart (issue 19); the distance does not depend on
    the axes."""
    dx, dy = a[0] - b[0], a[1] - b[1]
    return sign(dx * dx + dy * dy) == 0


def _outer_loop(
    kept: list[tuple[int, GrownPiece]],
    raw: list[_Raw],
    points: Sequence[tuple[Any, Any]],
    r: Any,
    prefilter: bool,
) -> list[tuple[int, GrownPiece]]:
    """The kept sub-pieces in the order of the outer loop, from the lowest point of ``G``.

    With ``prefilter``, a piece's successor is looked for only among the pieces whose start
    rounds to the same doubles as its end (equal numbers round alike), else among all.
    """
    starts: dict[tuple[float, float], list[int]] = {}
    if prefilter:
        for position, (_, sub) in enumerate(kept):
            starts.setdefault(rounded_point(sub.start), []).append(position)
    lowest = min(range(len(points)), key=lambda k: (points[k][1], points[k][0]))
    bottom = (points[lowest][0], points[lowest][1] - r)
    start = None
    for position, (_index, sub) in enumerate(kept):
        if sub.kind == "arc" and sub.source == lowest:
            tower = sub.start[0].tower
            bottom_point = (tower(bottom[0]), tower(bottom[1]))
            if _on_arc(sub, bottom_point):
                start = position
                break
    if start is None:
        raise InvariantError("the lowest point of the grown polygon is on no kept piece")
    loop = [kept[start]]
    used = {start}
    while True:
        end = loop[-1][1].end
        near = starts.get(rounded_point(end), []) if prefilter else range(len(kept))
        following = [position for position in near if _same_point(kept[position][1].start, end)]
        if len(following) != 1:
            if not following:
                raise InvariantError("the grown boundary does not close")
            x, y = end
            raise PolygonError(
                f"the grown boundary touches itself at ({float(x):.6g}, {float(y):.6g}) "
                f"(exactly: ({x}, {y})): the finger fits a gap exactly"
            )
        (position,) = following
        if position == start:
            return loop
        if position in used:
            raise InvariantError("the grown boundary loops without closing")
        used.add(position)
        loop.append(kept[position])


def _corners(
    loop: list[tuple[int, GrownPiece]], raw: list[_Raw]
) -> tuple[list[GrownPiece], list[GrownCorner]]:
    # Merge consecutive sub-pieces of one raw piece (split where another piece only touched).
    merged: list[tuple[int, GrownPiece]] = []
    for index, sub in loop:
        if merged and merged[-1][0] == index:
            previous = merged[-1][1]
            merged[-1] = (
                index,
                GrownPiece(
                    sub.kind, sub.source, previous.start, sub.end, sub.centre, sub.direction
                ),
            )
        else:
            merged.append((index, sub))
    if len(merged) > 1 and merged[0][0] == merged[-1][0]:
        index, last = merged.pop()
        first = merged[0][1]
        merged[0] = (
            index,
            GrownPiece(
                first.kind, first.source, last.start, first.end, first.centre, first.direction
            ),
        )
    count = len(raw)
    pieces = [sub for _, sub in merged]
    corners = []
    for k, (index, piece) in enumerate(merged):
        previous_index, previous = merged[k - 1]
        neighbours = (index - previous_index) % count == 1 and "arc" in (piece.kind, previous.kind)
        if neighbours and _same_point(previous.end, raw[index].piece.start):
            origin = "smooth"
        else:
            origin = f"{previous.kind}-{piece.kind}"
            t_in, t_out = previous.tangent_at(piece.start), piece.tangent_at(piece.start)
            if sign(_cross(t_in[0], t_in[1], t_out[0], t_out[1])) >= 0:
                raise InvariantError("a junction of the grown boundary that is not a reflex corner")
        corners.append(GrownCorner(k, piece.start, origin))
    return pieces, corners
