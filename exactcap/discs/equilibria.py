"""Squeezing equilibria of disc fingers that do not immobilize: types 3 to 6.

On the grown boundary (:mod:`exactcap.discs.grown`): offset edges facing each other (type
3, a family), an arc and an offset edge (4), an arc and a reflex corner (5), two arcs (6).
An arc's finger sits on the line through its centre, the polygon's convex vertex, which is
the contact; the fingers' distance is the centres' plus ``r`` per arc. Enumerated in
boundary order, each candidate pair's exact tests in its own decision scope; with a
boundary built for speed (``prefilter``) only the pairs that
:mod:`exactcap.discs.candidates` cannot rule out are tested.

Complexity: O(p^2 + c p) exact tests for ``p`` pieces and ``c`` reflex corners, or
proportional to the pairs kept.
"""

from __future__ import annotations

import functools
from collections.abc import Callable, Iterator
from dataclasses import dataclass, field
from fractions import Fraction
from typing import Literal, NamedTuple

from exactcap.arithmetic.surds import SqrtTower, Surd, SurdPoint
from exactcap.discs.candidates import FeatureFloats, Kept, arc_corner_pairs, piece_pairs
from exactcap.discs.grown import GrownBoundary, GrownCorner
from exactcap.discs.predicates import (
    Coordinate,
    Direction,
    cone,
    cross,
    dot,
    sign,
    strictly_inside,
    strictly_within_arc,
)
from exactcap.progress import task

__all__ = [
    "Construction",
    "DiscEquilibrium",
    "Feature",
    "Segment",
    "distance2",
    "other_equilibria",
    "stepping",
]


Feature = tuple[Literal["corner", "piece"], int]
Segment = tuple[SurdPoint, SurdPoint]


class Construction(NamedTuple):
    """An equilibrium's exact values: the fingers (or, type 3, the family) and ``|mn|^2``."""

    fingers: tuple[SurdPoint, SurdPoint] | None
    family: tuple[Segment, Segment] | None
    distance2: Surd


@dataclass(frozen=True)
class DiscEquilibrium:
    """A squeezing equilibrium of disc fingers that does not immobilize (types 3-6).

    ``features`` name grown-boundary corners or pieces: type 3 two offset edges (``family``
    holds the overlapping parts the fingers can slide along, ``fingers`` is None), type 4
    an arc and an offset edge, type 5 an arc and a corner, type 6 two arcs (the convex
    vertices of the arcs are the contacts; the finger centres sit on the line through them).

    The exact values are built by ``build`` on first access and kept: the equilibrium is
    decided without them, and a type-5 finger costs a nested square root, so an analysis
    builds only what its reader looks at. Equal when type and features are (they determine
    the values). The checker's runs, which record every sign in order, build at once.
    """

    type: int
    features: tuple[Feature, Feature]
    build: Callable[[], Construction] = field(compare=False, repr=False)

    @functools.cached_property
    def construction(self) -> Construction:
        """The exact values, built on first access and kept."""
        return self.build()

    @property
    def fingers(self) -> tuple[SurdPoint, SurdPoint] | None:
        """The finger centres (None for type 3)."""
        return self.construction.fingers

    @property
    def family(self) -> tuple[Segment, Segment] | None:
        """Type 3: the overlapping parts of the two offset edges (else None)."""
        return self.construction.family

    @property
    def distance2(self) -> Surd:
        """The squared distance of the finger centres."""
        return self.construction.distance2


def other_equilibria(
    boundary: GrownBoundary, floats: FeatureFloats | None
) -> list[DiscEquilibrium]:
    """Squeezing types 3-6, in boundary order. O(p^2 + c p) exact tests, or only those of the
    pairs ``floats`` cannot rule out (none for the pairs it proves: their tests pass).

    Without ``floats`` (the checker's runs) every value is built at once, in its scope."""
    pieces = boundary.pieces
    count = len(pieces)
    corners = [c for c in boundary.corners if c.reflex]
    found: list[DiscEquilibrium] = []
    tower = boundary.tower
    if floats is not None:
        pairs = piece_pairs(floats)
    else:
        every = [(i, j) for i in range(count) for j in range(i + 1, count)]
        pairs = Kept(every, [False] * len(every))
    for (i, j), certain in zip(stepping("disc equilibria: piece pairs", pairs.pairs),
                               pairs.certain, strict=True):  # fmt: skip
        kinds = (pieces[i].kind, pieces[j].kind)
        with tower.scope("pieces", boundary.piece_key(i), boundary.piece_key(j)):
            if kinds == ("edge", "edge"):
                pair = _parallel_edges(boundary, i, j)
            elif kinds == ("arc", "arc"):
                pair = _arc_arc(boundary, i, j, certain)
            else:
                arc, edge = (i, j) if kinds[0] == "arc" else (j, i)
                pair = _arc_edge(boundary, arc, edge, certain)
            if pair is not None and floats is None:
                _ = pair.construction  # built now, in its scope
        if pair is not None:
            found.append(pair)
    if floats is not None:
        arc_corners = arc_corner_pairs(floats)
    else:
        every = [(a, k) for a in range(count) for k in range(len(corners))]
        arc_corners = Kept(every, [False] * len(every))
    for (arc, k), certain in zip(stepping("disc equilibria: arc-corner pairs", arc_corners.pairs),
                                 arc_corners.certain, strict=True):  # fmt: skip
        corner = corners[k]
        if pieces[arc].kind != "arc" or corner.index in (arc, (arc + 1) % count):
            continue
        with tower.scope("type 5", boundary.piece_key(arc), boundary.corner_key(corner)):
            pair = _arc_corner(boundary, arc, corner, certain)
            if pair is not None and floats is None:
                _ = pair.construction  # built now, in its scope
        if pair is not None:
            found.append(pair)
    return found


def stepping(label: str, pairs: list[tuple[int, int]]) -> Iterator[tuple[int, int]]:
    """``pairs``, one progress step each (:mod:`exactcap.progress`)."""
    with task(label, len(pairs)) as advance:
        for pair in pairs:
            yield pair
            advance(1)


def _unit_step(tower: SqrtTower, w: Direction, r: Fraction) -> SurdPoint:
    """``r * w / |w|``, exactly."""
    scale: Surd = tower(r) / tower.sqrt(w[0] * w[0] + w[1] * w[1])
    return (scale * w[0], scale * w[1])


def _parallel_edges(boundary: GrownBoundary, i: int, j: int) -> DiscEquilibrium | None:
    p, q = boundary.pieces[i], boundary.pieces[j]
    assert p.direction is not None and q.direction is not None
    d = p.direction
    if sign(cross(d, q.direction)) != 0 or sign(dot(d, q.direction)) >= 0:
        return None
    gap = (q.start[0] - p.start[0], q.start[1] - p.start[1])
    if sign(cross(d, gap)) <= 0:  # q must lie on p's inner side, facing it
        return None
    p0, p1 = dot(p.start, d), dot(p.end, d)
    q0, q1 = dot(q.end, d), dot(q.start, d)
    low = p0 if p0 >= q0 else q0
    high = p1 if p1 <= q1 else q1
    if sign(high - low) <= 0:
        return None
    length2 = d[0] * d[0] + d[1] * d[1]

    def at(piece_start: SurdPoint, origin: Coordinate, value: Coordinate) -> SurdPoint:
        t = (value - origin) / length2
        return (piece_start[0] + t * d[0], piece_start[1] + t * d[1])

    family = (
        (at(p.start, p0, low), at(p.start, p0, high)),
        (at(q.end, q0, high), at(q.end, q0, low)),
    )
    across = cross(d, gap)
    build = functools.partial(Construction, None, family, across * across / length2)  # type: ignore[arg-type]
    return DiscEquilibrium(3, (("piece", i), ("piece", j)), build)


def _arc_edge(
    boundary: GrownBoundary, arc: int, edge: int, certain: bool
) -> DiscEquilibrium | None:
    a, e = boundary.pieces[arc], boundary.pieces[edge]
    assert a.centre is not None and e.direction is not None
    n = len(boundary.polygon.ring)
    if e.source in (a.source, (a.source - 1) % n):
        return None  # the vertex's own edges: their normals bound the arc, never inside it
    if not certain:
        d = e.direction
        offset = (a.centre[0] - e.start[0], a.centre[1] - e.start[1])
        if sign(cross(d, offset)) <= 0:  # the centre must be on the edge's inner side
            return None
        t = dot(offset, d)
        if sign(t) <= 0 or sign(t - dot((e.end[0] - e.start[0], e.end[1] - e.start[1]), d)) >= 0:
            return None
        if not strictly_within_arc(boundary, arc, (-d[1], d[0])):
            return None
    build = functools.partial(_arc_edge_values, boundary, arc, edge)
    return DiscEquilibrium(4, (("piece", arc), ("piece", edge)), build)


def _arc_corner(
    boundary: GrownBoundary, arc: int, corner: GrownCorner, certain: bool
) -> DiscEquilibrium | None:
    a = boundary.pieces[arc]
    assert a.centre is not None
    if not certain:
        w = (a.centre[0] - corner.point[0], a.centre[1] - corner.point[1])
        if not strictly_within_arc(boundary, arc, w) or not strictly_inside(
            cone(boundary, corner), w
        ):
            return None
    build = functools.partial(_arc_corner_values, boundary, arc, corner)
    return DiscEquilibrium(5, (("piece", arc), ("corner", corner.index)), build)


def _arc_arc(boundary: GrownBoundary, i: int, j: int, certain: bool) -> DiscEquilibrium | None:
    p, q = boundary.pieces[i], boundary.pieces[j]
    assert p.centre is not None and q.centre is not None
    if p.centre == q.centre:
        return None  # two pieces of one vertex's arc
    if not certain:
        w = (p.centre[0] - q.centre[0], p.centre[1] - q.centre[1])
        if not strictly_within_arc(boundary, i, w) or not strictly_within_arc(
            boundary, j, (-w[0], -w[1])
        ):
            return None
    build = functools.partial(_arc_arc_values, boundary, i, j)
    return DiscEquilibrium(6, (("piece", i), ("piece", j)), build)


# -- constructions ----------------------------------------------------------------------------
def _arc_edge_values(boundary: GrownBoundary, arc: int, edge: int) -> Construction:
    """Type 4: the arc's finger along the edge's inward normal, the foot of its centre."""
    a, e = boundary.pieces[arc], boundary.pieces[edge]
    assert a.centre is not None and e.direction is not None
    d = e.direction
    t = dot((a.centre[0] - e.start[0], a.centre[1] - e.start[1]), d)
    length2 = d[0] * d[0] + d[1] * d[1]
    foot = (e.start[0] + t * d[0] / length2, e.start[1] + t * d[1] / length2)
    step = _unit_step(boundary.tower, (-d[1], d[0]), boundary.radius_value)
    finger = (step[0] + a.centre[0], step[1] + a.centre[1])
    return Construction((finger, foot), None, _plus_radius2(boundary, distance2(a.centre, foot)))


def _arc_corner_values(boundary: GrownBoundary, arc: int, corner: GrownCorner) -> Construction:
    """Type 5: the arc's finger on the line from the corner through the arc's centre."""
    a = boundary.pieces[arc]
    assert a.centre is not None
    w = (a.centre[0] - corner.point[0], a.centre[1] - corner.point[1])
    step = _unit_step(boundary.tower, w, boundary.radius_value)
    finger = (step[0] + a.centre[0], step[1] + a.centre[1])
    return Construction(
        (finger, corner.point), None,
        _plus_radius2(boundary, distance2(a.centre, corner.point)),
    )  # fmt: skip


def _arc_arc_values(boundary: GrownBoundary, i: int, j: int) -> Construction:
    """Type 6: both fingers on the line through the two arcs' centres."""
    p, q = boundary.pieces[i], boundary.pieces[j]
    assert p.centre is not None and q.centre is not None
    w = (p.centre[0] - q.centre[0], p.centre[1] - q.centre[1])
    step = _unit_step(boundary.tower, w, boundary.radius_value)
    first = (step[0] + p.centre[0], step[1] + p.centre[1])
    second = (q.centre[0] - step[0], q.centre[1] - step[1])
    return Construction(
        (first, second), None, _plus_radius2(boundary, distance2(p.centre, q.centre), 2)
    )


def _plus_radius2(boundary: GrownBoundary, centre2: Coordinate, arcs: int = 1) -> Surd:
    """``(sqrt(centre2) + arcs * r)^2``: an arc's finger sits ``r`` beyond its centre, on
    the line of the grasp, so the fingers' distance is the centres' (or centre to the other
    finger's) plus ``r`` per arc. Cheaper than squaring the finger coordinates."""
    tower = boundary.tower
    extra = tower(boundary.radius_value) * arcs
    return (tower.sqrt(centre2) + extra) ** 2


def distance2(p: Direction, q: Direction) -> Surd:
    dx, dy = p[0] - q[0], p[1] - q[1]
    return dx * dx + dy * dy  # type: ignore[return-value]
