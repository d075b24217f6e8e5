"""Immobilizing grasps of disc fingers of radius r > 0 and their capturing intervals, exactly.

A disc finger of radius ``r`` touching the polygon is a point finger (its centre) touching
the grown boundary (:mod:`exactcap.discs.grown`). The grown boundary's reflex corners play the
part of the concave vertices of the point-finger case, whatever their origin (an offset
vertex, an arc meeting an offset edge, two arcs meeting), and its offset edges the part of
the edges. So, on the grown boundary, exactly as in :mod:`exactcap.grasps.equilibrium`:

- type 1, corners m and n: ``n - m`` strictly inside cone(m) and ``m - n`` strictly inside
  cone(n), where a corner's cone is spanned by the inward normals of its two pieces there
  (an arc's inward normal points to its centre). Squeezing; the mirror conditions give the
  stretching type 1. Immobilizing: first-order, the normals alone decide.
- type 2, corner m and offset edge e (not incident to m): the foot of the perpendicular from
  m strictly inside e, m on e's inner side, and the foot direction strictly inside cone(m).
  Immobilizing: m is held by its corner; along the straight piece the distance to m has a
  strict minimum at the foot.

Capturing interval (paper IV-B) when both pieces at each corner finger are straight: the
same ``D*`` formula with the grown pieces' far ends as ``m1, m2, n1, n2`` (and the offset
edge's line for type 2). When a piece at a corner finger is an arc the paper's argument does
not apply as written, and the grasp is reported with ``interval = None`` (not covered):
exactcap never reports an interval it has not proven safe. Types 3-6 (not immobilizing) are
enumerated too (squeezing only),
as :class:`DiscEquilibrium`: offset edges facing each other (3), an arc and an offset edge
(4), an arc and a corner (5), two arcs (6); an arc's finger sits on the line through its
centre, the polygon's convex vertex, which is the contact.

Complexity: O(c^2 + c p) candidate pairs for c reflex corners and p pieces, each a constant
number of exact surd signs (mostly decided by the interval filter).
"""

from __future__ import annotations

import dataclasses
import functools
from collections.abc import Iterator
from dataclasses import dataclass
from fractions import Fraction
from typing import Literal

from exactcap.arithmetic.surds import SqrtTower, Surd, SurdPoint
from exactcap.discs.candidates import (
    FeatureFloats,
    arc_corner_pairs,
    piece_pairs,
    type1_pairs,
    type2_pairs,
)
from exactcap.discs.dstar_filter import Candidate, PointDoubles, possibly_least_each
from exactcap.discs.grown import GrownBoundary, GrownCorner, grow
from exactcap.errors import InvariantError
from exactcap.geometry.polygon import Polygon
from exactcap.progress import task

__all__ = [
    "DiscAnalysis",
    "DiscEquilibrium",
    "DiscGrasp",
    "DiscInterval",
    "analyse_disc",
    "analyse_grown",
    "select_grasps",
]

Coordinate = Surd | Fraction
Direction = tuple[Coordinate, Coordinate]


@dataclass(frozen=True)
class DiscInterval:
    """``[lo, hi] = [sqrt(lo2), sqrt(hi2)]``, proven by IV-B; ``attained_by`` names the D* end."""

    lo2: Surd
    hi2: Surd
    lo: Surd
    hi: Surd
    attained_by: str

    @property
    def width(self) -> Surd:
        """``hi - lo``, exactly."""
        return self.hi - self.lo


@dataclass(frozen=True)
class DiscGrasp:
    """A type-1 (corner, corner) or type-2 (corner, offset edge) grasp of two disc fingers.

    ``first`` is a corner index of the grown boundary; ``second`` a corner index (type 1)
    or a piece index (type 2). ``fingers`` are the finger centres. ``interval`` is None for
    stretching grasps and when an arc meets a corner finger (IV-B does not cover it).
    ``interval_failure`` says why a covered grasp has none: only a float run's rounding.
    """

    type: int
    kind: Literal["squeezing", "stretching"]
    first: int
    second: int
    fingers: tuple[SurdPoint, SurdPoint]
    distance2: Surd
    interval: DiscInterval | None
    covered: bool
    interval_failure: str | None = None


Feature = tuple[Literal["corner", "piece"], int]
Segment = tuple[SurdPoint, SurdPoint]


@dataclass(frozen=True)
class DiscEquilibrium:
    """A squeezing equilibrium of disc fingers that does not immobilize (types 3-6).

    ``features`` name grown-boundary corners or pieces: type 3 two offset edges (``family``
    holds the overlapping parts the fingers can slide along, ``fingers`` is None), type 4
    an arc and an offset edge, type 5 an arc and a corner, type 6 two arcs (the convex
    vertices of the arcs are the contacts; the finger centres sit on the line through them).
    """

    type: int
    features: tuple[Feature, Feature]
    fingers: tuple[SurdPoint, SurdPoint] | None
    family: tuple[Segment, Segment] | None
    distance2: Surd


@dataclass(frozen=True)
class DiscAnalysis:
    """Disc-finger grasps: immobilizing ones (widest covered interval first), then the rest."""

    boundary: GrownBoundary
    grasps: tuple[DiscGrasp, ...]
    others: tuple[DiscEquilibrium, ...] = ()

    @property
    def radius(self) -> Fraction:
        """The finger radius."""
        return self.boundary.radius


def select_grasps(
    analysis: DiscAnalysis,
    types: frozenset[int] | None = None,
    immobilizing: bool = False,
    top: int | None = None,
) -> DiscAnalysis:
    """The grasps to list: of the given types, only the immobilizing ones, the first
    ``top`` (immobilizing ones first, as the analysis orders them). O(g)."""
    grasps = [g for g in analysis.grasps if types is None or g.type in types]
    others = (
        [] if immobilizing else [g for g in analysis.others if types is None or g.type in types]
    )
    if top is not None:
        others = others[: max(0, top - len(grasps))]
        grasps = grasps[:top]
    return dataclasses.replace(analysis, grasps=tuple(grasps), others=tuple(others))


def analyse_disc(
    polygon: Polygon,
    radius: object,
    *,
    include_stretching: bool = True,
    tower: SqrtTower | None = None,
) -> DiscAnalysis:
    """Grasps of two disc fingers of radius ``radius > 0`` (an exact rational) on ``polygon``.

    Squeezing grasps of types 1 and 2, then (if ``include_stretching``) stretching type 1.
    Covered squeezing grasps come first, by decreasing exact width ``hi - lo``; the rest
    follow in boundary order. ``tower`` as in :func:`exactcap.discs.grown.grow`.
    """
    return analyse_grown(grow(polygon, radius, tower), include_stretching=include_stretching)


def analyse_grown(boundary: GrownBoundary, *, include_stretching: bool = True) -> DiscAnalysis:
    """The grasps of :func:`analyse_disc` on a grown boundary built in any arithmetic context.

    Each candidate's signs are taken inside ``boundary.tower.scope(...)`` named by the
    candidate's features, so the checker can attribute float decisions to grasps.
    """
    tower = boundary.tower
    corners = [c for c in boundary.corners if c.reflex]
    floats = FeatureFloats.of(boundary) if boundary.prefilter else None
    doubles = PointDoubles() if boundary.prefilter else None
    count = len(boundary.pieces)
    found: list[_Found] = []
    if floats is not None:
        corner_pairs = type1_pairs(floats, include_stretching)
    else:
        corner_pairs = [(i, j) for i in range(len(corners)) for j in range(i + 1, len(corners))]
    for i, j in _stepping("disc grasps: corner pairs", corner_pairs):
        m, n = corners[i], corners[j]
        scope = ("type 1", boundary.corner_key(m), boundary.corner_key(n))
        with tower.scope(*scope):
            kind = _type1_kind(boundary, m, n)
            if kind == "squeezing" or (kind == "stretching" and include_stretching):
                found.append(_type1(boundary, m, n, kind, scope))
    if floats is not None:
        edge_pairs = type2_pairs(floats)
    else:
        edge_pairs = [(i, k) for i in range(len(corners)) for k in range(count)]
    for i, index in _stepping("disc grasps: corner-edge pairs", edge_pairs):
        m = corners[i]
        if boundary.pieces[index].kind != "edge" or index in (m.index, (m.index - 1) % count):
            continue
        scope = ("type 2", boundary.corner_key(m), boundary.piece_key(index))
        with tower.scope(*scope):
            foot = _type2_foot(boundary, m, index)
            if foot is not None:
                found.append(_type2(boundary, m, index, foot, scope))
    grasps = _grasps(found, tower, doubles)
    covered = [g for g in grasps if g.interval is not None]
    with tower.scope("ranking"):
        covered = _widest_first(covered, boundary.prefilter)
    rest = [g for g in grasps if g.interval is None]
    return DiscAnalysis(boundary, tuple(covered + rest), tuple(_other_equilibria(boundary, floats)))


def _other_equilibria(
    boundary: GrownBoundary, floats: FeatureFloats | None
) -> list[DiscEquilibrium]:
    """Squeezing types 3-6, in boundary order. O(p^2 + c p) exact tests, or only those of the
    pairs ``floats`` cannot rule out."""
    pieces = boundary.pieces
    count = len(pieces)
    corners = [c for c in boundary.corners if c.reflex]
    found: list[DiscEquilibrium] = []
    tower = boundary.tower
    if floats is not None:
        pairs = piece_pairs(floats)
    else:
        pairs = [(i, j) for i in range(count) for j in range(i + 1, count)]
    for i, j in _stepping("disc equilibria: piece pairs", pairs):
        kinds = (pieces[i].kind, pieces[j].kind)
        with tower.scope("pieces", boundary.piece_key(i), boundary.piece_key(j)):
            if kinds == ("edge", "edge"):
                pair = _parallel_edges(boundary, i, j)
            elif kinds == ("arc", "arc"):
                pair = _arc_arc(boundary, i, j)
            else:
                arc, edge = (i, j) if kinds[0] == "arc" else (j, i)
                pair = _arc_edge(boundary, arc, edge)
        if pair is not None:
            found.append(pair)
    if floats is not None:
        arc_corners = arc_corner_pairs(floats)
    else:
        arc_corners = [(a, k) for a in range(count) for k in range(len(corners))]
    for arc, k in _stepping("disc equilibria: arc-corner pairs", arc_corners):
        corner = corners[k]
        if pieces[arc].kind != "arc" or corner.index in (arc, (arc + 1) % count):
            continue
        with tower.scope("type 5", boundary.piece_key(arc), boundary.corner_key(corner)):
            pair = _arc_corner(boundary, arc, corner)
        if pair is not None:
            found.append(pair)
    return found


def _stepping(label: str, pairs: list[tuple[int, int]]) -> Iterator[tuple[int, int]]:
    """``pairs``, one progress step each (:mod:`exactcap.progress`)."""
    with task(label, len(pairs)) as advance:
        for pair in pairs:
            yield pair
            advance(1)


# -- predicates -------------------------------------------------------------------------------
def _sign(value: Coordinate | int) -> int:
    if isinstance(value, (int, Fraction)):
        return (value > 0) - (value < 0)
    return value.sign()


def _cross(u: Direction, v: Direction) -> Coordinate:
    return u[0] * v[1] - u[1] * v[0]


def _dot(u: Direction, v: Direction) -> Coordinate:
    return u[0] * v[0] + u[1] * v[1]


def _cone(boundary: GrownBoundary, corner: GrownCorner) -> tuple[Direction, Direction]:
    """The cone at a reflex corner, counter-clockwise from its first to its second normal."""
    pieces = boundary.pieces
    incoming, outgoing = pieces[corner.index - 1], pieces[corner.index]
    # A reflex corner turns clockwise, so the outgoing normal comes first counter-clockwise.
    return outgoing.inward_normal_at(corner.point), incoming.inward_normal_at(corner.point)


def _strictly_inside(cone: tuple[Direction, Direction], w: Direction) -> bool:
    a, b = cone
    return _sign(_cross(a, w)) > 0 and _sign(_cross(w, b)) > 0


def _type1_kind(boundary: GrownBoundary, m: GrownCorner, n: GrownCorner) -> str | None:
    mn = (n.point[0] - m.point[0], n.point[1] - m.point[1])
    nm = (-mn[0], -mn[1])
    cone_m, cone_n = _cone(boundary, m), _cone(boundary, n)
    if _strictly_inside(cone_m, mn) and _strictly_inside(cone_n, nm):
        return "squeezing"
    if _strictly_inside(cone_m, nm) and _strictly_inside(cone_n, mn):
        return "stretching"
    return None


def _type2_foot(boundary: GrownBoundary, m: GrownCorner, index: int) -> SurdPoint | None:
    piece = boundary.pieces[index]
    assert piece.direction is not None
    d = piece.direction
    a = piece.start
    am = (m.point[0] - a[0], m.point[1] - a[1])
    if _sign(_cross(d, am)) <= 0:  # m must be on the inner side
        return None
    t = _dot(am, d)
    extent = _dot((piece.end[0] - a[0], piece.end[1] - a[1]), d)
    if _sign(t) <= 0 or _sign(t - extent) >= 0:
        return None
    outward = (d[1], -d[0])  # from m towards the foot
    if not _strictly_inside(_cone(boundary, m), outward):
        return None
    length2 = d[0] * d[0] + d[1] * d[1]
    return (a[0] + t * d[0] / length2, a[1] + t * d[1] / length2)


def _strictly_within_arc(boundary: GrownBoundary, index: int, w: Direction) -> bool:
    """Whether direction ``w`` from the arc's centre points strictly inside the arc."""
    arc = boundary.pieces[index]
    assert arc.centre is not None
    cx, cy = arc.centre
    first = (arc.start[0] - cx, arc.start[1] - cy)
    last = (arc.end[0] - cx, arc.end[1] - cy)
    return _sign(_cross(first, w)) > 0 and _sign(_cross(w, last)) > 0


def _unit_step(tower: SqrtTower, w: Direction, r: Fraction) -> SurdPoint:
    """``r * w / |w|``, exactly."""
    scale: Surd = tower(r) / tower.sqrt(w[0] * w[0] + w[1] * w[1])
    return (scale * w[0], scale * w[1])


def _parallel_edges(boundary: GrownBoundary, i: int, j: int) -> DiscEquilibrium | None:
    p, q = boundary.pieces[i], boundary.pieces[j]
    assert p.direction is not None and q.direction is not None
    d = p.direction
    if _sign(_cross(d, q.direction)) != 0 or _sign(_dot(d, q.direction)) >= 0:
        return None
    gap = (q.start[0] - p.start[0], q.start[1] - p.start[1])
    if _sign(_cross(d, gap)) <= 0:  # q must lie on p's inner side, facing it
        return None
    p0, p1 = _dot(p.start, d), _dot(p.end, d)
    q0, q1 = _dot(q.end, d), _dot(q.start, d)
    low = p0 if p0 >= q0 else q0
    high = p1 if p1 <= q1 else q1
    if _sign(high - low) <= 0:
        return None
    length2 = d[0] * d[0] + d[1] * d[1]

    def at(piece_start: SurdPoint, origin: Coordinate, value: Coordinate) -> SurdPoint:
        t = (value - origin) / length2
        return (piece_start[0] + t * d[0], piece_start[1] + t * d[1])

    family = (
        (at(p.start, p0, low), at(p.start, p0, high)),
        (at(q.end, q0, high), at(q.end, q0, low)),
    )
    cross = _cross(d, gap)
    return DiscEquilibrium(3, (("piece", i), ("piece", j)), None, family, cross * cross / length2)  # type: ignore[arg-type]


def _arc_edge(boundary: GrownBoundary, arc: int, edge: int) -> DiscEquilibrium | None:
    a, e = boundary.pieces[arc], boundary.pieces[edge]
    assert a.centre is not None and e.direction is not None
    n = len(boundary.polygon.ring)
    if e.source in (a.source, (a.source - 1) % n):
        return None  # the vertex's own edges: their normals bound the arc, never inside it
    d = e.direction
    offset = (a.centre[0] - e.start[0], a.centre[1] - e.start[1])
    if _sign(_cross(d, offset)) <= 0:  # the centre must be on the edge's inner side
        return None
    t = _dot(offset, d)
    if _sign(t) <= 0 or _sign(t - _dot((e.end[0] - e.start[0], e.end[1] - e.start[1]), d)) >= 0:
        return None
    inward = (-d[1], d[0])
    if not _strictly_within_arc(boundary, arc, inward):
        return None
    length2 = d[0] * d[0] + d[1] * d[1]
    foot = (e.start[0] + t * d[0] / length2, e.start[1] + t * d[1] / length2)
    step = _unit_step(boundary.tower, inward, boundary.radius_value)
    finger = (step[0] + a.centre[0], step[1] + a.centre[1])
    return DiscEquilibrium(
        4,
        (("piece", arc), ("piece", edge)),
        (finger, foot),
        None,
        _plus_radius2(boundary, _distance2(a.centre, foot)),
    )


def _arc_corner(boundary: GrownBoundary, arc: int, corner: GrownCorner) -> DiscEquilibrium | None:
    a = boundary.pieces[arc]
    assert a.centre is not None
    w = (a.centre[0] - corner.point[0], a.centre[1] - corner.point[1])
    if not _strictly_within_arc(boundary, arc, w) or not _strictly_inside(
        _cone(boundary, corner), w
    ):
        return None
    step = _unit_step(boundary.tower, w, boundary.radius_value)
    finger = (step[0] + a.centre[0], step[1] + a.centre[1])
    return DiscEquilibrium(
        5, (("piece", arc), ("corner", corner.index)), (finger, corner.point), None,
        _plus_radius2(boundary, _distance2(a.centre, corner.point)),
    )  # fmt: skip


def _arc_arc(boundary: GrownBoundary, i: int, j: int) -> DiscEquilibrium | None:
    p, q = boundary.pieces[i], boundary.pieces[j]
    assert p.centre is not None and q.centre is not None
    if p.centre == q.centre:
        return None  # two pieces of one vertex's arc
    w = (p.centre[0] - q.centre[0], p.centre[1] - q.centre[1])
    if not _strictly_within_arc(boundary, i, w) or not _strictly_within_arc(
        boundary, j, (-w[0], -w[1])
    ):
        return None
    step = _unit_step(boundary.tower, w, boundary.radius_value)
    first = (step[0] + p.centre[0], step[1] + p.centre[1])
    second = (q.centre[0] - step[0], q.centre[1] - step[1])
    return DiscEquilibrium(
        6,
        (("piece", i), ("piece", j)),
        (first, second),
        None,
        _plus_radius2(boundary, _distance2(p.centre, q.centre), 2),
    )


# -- constructions ----------------------------------------------------------------------------
def _plus_radius2(boundary: GrownBoundary, centre2: Coordinate, arcs: int = 1) -> Surd:
    """``(sqrt(centre2) + arcs * r)^2``: an arc's finger sits ``r`` beyond its centre, on
    the line of the grasp, so the fingers' distance is the centres' (or centre to the other
    finger's) plus ``r`` per arc. Cheaper than squaring the finger coordinates."""
    tower = boundary.tower
    extra = tower(boundary.radius_value) * arcs
    return (tower.sqrt(centre2) + extra) ** 2


def _distance2(p: Direction, q: Direction) -> Surd:
    dx, dy = p[0] - q[0], p[1] - q[1]
    return dx * dx + dy * dy  # type: ignore[return-value]


def _ray_distance2(point: SurdPoint, origin: SurdPoint, u: Direction) -> Surd:
    offset = (point[0] - origin[0], point[1] - origin[1])
    if _sign(_dot(offset, u)) <= 0:
        return offset[0] * offset[0] + offset[1] * offset[1]
    cross = _cross(u, offset)
    return cross * cross / _dot(u, u)  # type: ignore[return-value]


def _line_distance2(point: SurdPoint, origin: SurdPoint, u: Direction) -> Surd:
    cross = _cross(u, (point[0] - origin[0], point[1] - origin[1]))
    return cross * cross / _dot(u, u)  # type: ignore[return-value]


def _straight_corner(boundary: GrownBoundary, corner: GrownCorner) -> bool:
    pieces = boundary.pieces
    return pieces[corner.index - 1].kind == "edge" and pieces[corner.index].kind == "edge"


def _rays(boundary: GrownBoundary, corner: GrownCorner) -> list[tuple[str, SurdPoint, Direction]]:
    """The far ends of a straight corner's pieces and the rays from the corner through them."""
    pieces = boundary.pieces
    incoming, outgoing = pieces[corner.index - 1], pieces[corner.index]
    assert incoming.direction is not None and outgoing.direction is not None
    back = (-incoming.direction[0], -incoming.direction[1])
    return [
        (boundary.describe_piece(corner.index - 1), incoming.start, back),
        (boundary.describe_piece(corner.index), outgoing.end, outgoing.direction),
    ]


@dataclass(frozen=True)
class _Found:
    """A type-1 or type-2 grasp found, with its IV-B candidates (``covered``) not yet reduced
    to ``D*``: the candidates of all grasps are filtered together."""

    type: int
    kind: str
    first: int
    second: int
    fingers: tuple[SurdPoint, SurdPoint]
    lo2: Surd
    covered: bool
    candidates: list[tuple[Candidate, str]]
    scope: tuple[object, ...]  # the candidate's decision scope, kept for its interval's signs

    def grasp(self, tower: SqrtTower, keep: list[bool] | None) -> DiscGrasp:
        """The grasp, its interval the least of the candidates ``keep`` marks (all if None).

        In a float context, an interval whose rounding breaks ``D* > |mn|`` is left out and
        the failure recorded on the grasp; exactly, it is an :class:`InvariantError`."""
        interval, failure = None, None
        if self.covered:
            candidates = self.candidates
            if keep is not None:
                candidates = [c for c, kept in zip(candidates, keep, strict=True) if kept]
            with tower.scope(*self.scope):
                try:
                    interval = _interval(self.lo2, candidates, tower)
                except InvariantError as error:
                    if isinstance(tower, SqrtTower):
                        raise  # exactly, D* > |mn| always holds: a bug
                    failure = str(error)  # the float twin's own rounding: its finding
        return DiscGrasp(
            self.type, self.kind, self.first, self.second, self.fingers, self.lo2, interval,  # type: ignore[arg-type]
            self.covered, failure,
        )  # fmt: skip


def _grasps(found: list[_Found], tower: SqrtTower, doubles: PointDoubles | None) -> list[DiscGrasp]:
    """The grasps of ``found``, the IV-B candidates filtered by ``doubles`` in one pass."""
    if doubles is None:
        return [f.grasp(tower, None) for f in found]
    covered = [f for f in found if f.covered]
    keeps = iter(possibly_least_each([[c for c, _ in f.candidates] for f in covered], doubles))
    return [f.grasp(tower, next(keeps) if f.covered else None) for f in found]


def _interval(lo2: Surd, candidates: list[tuple[Candidate, str]], tower: SqrtTower) -> DiscInterval:
    """``[|mn|, D*]`` with ``D*^2`` the least candidate, attained by the first least one."""
    values = [(_candidate_distance2(c), label) for c, label in candidates]
    hi2, attained = values[0]
    for value, label in values[1:]:
        hi2, kept = hi2.minimum(value)  # ties need no decision: both give the same D*
        if not kept:
            attained = label
    if hi2 <= lo2:
        raise InvariantError("D* <= |mn| for a grasp of the grown boundary")
    return DiscInterval(lo2, hi2, tower.sqrt(lo2), tower.sqrt(hi2), attained)


def _candidate_distance2(candidate: Candidate) -> Surd:
    kind, point, origin, u = candidate
    if kind == "ray":
        return _ray_distance2(point, origin, u)
    return _line_distance2(point, origin, u)


def _type1(
    boundary: GrownBoundary, m: GrownCorner, n: GrownCorner, kind: str, scope: tuple[object, ...]
) -> _Found:
    lo2 = _distance2(m.point, n.point)
    covered = (
        kind == "squeezing" and _straight_corner(boundary, m) and _straight_corner(boundary, n)
    )
    candidates: list[tuple[Candidate, str]] = []
    if covered:
        for here, there in ((m, n), (n, m)):
            rays = _rays(boundary, there)
            for label, end, _ in _rays(boundary, here):
                for _, _, u in rays:
                    candidates.append((("ray", end, there.point, u), f"end of {label}"))
    fingers = (m.point, n.point)
    return _Found(1, kind, m.index, n.index, fingers, lo2, covered, candidates, scope)


def _type2(
    boundary: GrownBoundary, m: GrownCorner, index: int, foot: SurdPoint, scope: tuple[object, ...]
) -> _Found:
    lo2 = _distance2(m.point, foot)
    piece = boundary.pieces[index]
    assert piece.direction is not None
    covered = _straight_corner(boundary, m)
    candidates: list[tuple[Candidate, str]] = []
    if covered:
        label = boundary.describe_piece(index)
        candidates = [
            (("ray", end, m.point, u), f"end of {label}")
            for end in (piece.start, piece.end)
            for _, _, u in _rays(boundary, m)
        ]
        candidates += [
            (("line", end, piece.start, piece.direction), f"end of {own}")
            for own, end, _ in _rays(boundary, m)
        ]
    fingers = (m.point, foot)
    return _Found(2, "squeezing", m.index, index, fingers, lo2, covered, candidates, scope)


def _widest_first(covered: list[DiscGrasp], prefilter: bool) -> list[DiscGrasp]:
    """``covered`` by decreasing exact width, stably. O(g log g) comparisons.

    With ``prefilter``, two widths whose certified integer enclosures (64 bits) are apart
    are ordered by them; the rest by the exact sign of their difference, as without."""
    widths = [g.interval.width for g in covered if g.interval is not None]
    bounds = [w.scaled_enclosure(64) for w in widths] if prefilter else []

    def wider_first(i: int, j: int) -> int:
        if prefilter:
            if bounds[i][0] > bounds[j][1]:
                return -1
            if bounds[j][0] > bounds[i][1]:
                return 1
        return (widths[j] - widths[i]).sign()

    order = sorted(range(len(covered)), key=functools.cmp_to_key(wider_first))
    return [covered[k] for k in order]
