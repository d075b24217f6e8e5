"""Enumeration of every strict two-finger equilibrium grasp of a polygon (point fingers).

Types follow the paper (Section II) with convex vertices in the role of its circular arcs,
plus the (convex, convex) type the paper's list omits (``GEOMETRY.md``):

=====  ==============================  ===========================================
type   features                        immobilizing
=====  ==============================  ===========================================
1      concave vertex, concave vertex  yes (squeezing and stretching)
2      concave vertex, edge            yes when squeezing
3      edge, edge (antiparallel)       no: the object slides along the edges
4      convex vertex, edge             no: see below
5      convex vertex, concave vertex   no
6      convex vertex, convex vertex    no
=====  ==============================  ===========================================

A finger at a convex vertex can always move on the circle about the other finger without
entering the object, because the tangent of that circle points strictly out of the
vertex's interior wedge (``proofs/convex_escape.py``); so types 4 to 6 never immobilize, and
type 3 escapes by sliding. Stretching type 2 escapes by rotation about the concave vertex
(paper, Fig. 3).

The search tests every vertex pair, every vertex against every non-incident edge, and
every pair of antiparallel edges (found by hashing directions): O(n**2) predicate calls,
each O(1) integer operations, plus O(1) exact constructions per grasp found. This is the
unfiltered reference path; :func:`exactcap.analysis.analyse` reaches the same grasps
through the vectorised, filtered engine (:mod:`exactcap.engine`), and the tests compare
the two.
"""

from __future__ import annotations

import math
from collections import defaultdict
from collections.abc import Iterable, Iterator
from dataclasses import dataclass
from enum import IntEnum
from fractions import Fraction
from typing import Literal

from exactcap.constructions import foot_on_line, squared_distance_to_line
from exactcap.equilibrium import (
    GraspKind,
    edge_edge_equilibrium,
    vertex_edge_equilibrium,
    vertex_vertex_equilibrium,
)
from exactcap.intervals import CapturingInterval, type1_interval, type2_interval
from exactcap.polygon import Point, Polygon, Ring

__all__ = [
    "EdgeFeature",
    "Feature",
    "Grasp",
    "GraspKind",
    "GraspType",
    "StretchingChoice",
    "VertexFeature",
    "features_label",
    "find_grasps",
    "parallel_family",
    "vertex_edge_grasp",
    "vertex_pair_order",
    "vertex_vertex_grasp",
]


class GraspType(IntEnum):
    """The six types of equilibrium grasp by the features the fingers touch."""

    CONCAVE_CONCAVE = 1
    CONCAVE_EDGE = 2
    PARALLEL_EDGES = 3
    CONVEX_EDGE = 4
    CONVEX_CONCAVE = 5
    CONVEX_CONVEX = 6


@dataclass(frozen=True, slots=True)
class VertexFeature:
    """A finger at user vertex ``index``."""

    index: int


@dataclass(frozen=True, slots=True)
class EdgeFeature:
    """A finger on user edge ``index``.

    ``chain`` lists the user edges that form the same straight edge when collinear vertices
    were merged (just ``(index,)`` otherwise); ``index`` is the one holding the finger.
    """

    index: int
    chain: tuple[int, ...]


Feature = VertexFeature | EdgeFeature


def features_label(features: Iterable[Feature]) -> str:
    """Short text for features, as every report writes them: ``"v2, e7"``."""
    return ", ".join(f"{'e' if isinstance(f, EdgeFeature) else 'v'}{f.index}" for f in features)


@dataclass(frozen=True, slots=True)
class Grasp:
    """One strict equilibrium grasp, in the user's indices and coordinates, exactly.

    ``fingers`` are the two finger points (``None`` for type 3, whose equilibria form a
    family: ``family`` then holds, for each edge, the closed segment swept by its finger,
    the two segments' first points facing each other). ``distance_squared`` is the squared
    distance between the fingers (for type 3, between the two edges' lines). ``interval``
    is the paper's capturing interval, present for squeezing grasps of types 1 and 2.
    Features, fingers and family segments come in the same order: the concave vertex first
    for type 2, the convex vertex first for types 4 and 5, ascending indices otherwise.
    """

    type: GraspType
    kind: GraspKind
    features: tuple[Feature, Feature]
    fingers: tuple[Point, Point] | None
    family: tuple[tuple[Point, Point], tuple[Point, Point]] | None
    distance_squared: Fraction
    interval: CapturingInterval | None

    @property
    def immobilizing(self) -> bool:
        """Whether the grasp immobilizes the object (paper Section III)."""
        if self.kind is GraspKind.SQUEEZING:
            return self.type in (GraspType.CONCAVE_CONCAVE, GraspType.CONCAVE_EDGE)
        return self.type is GraspType.CONCAVE_CONCAVE


StretchingChoice = Literal["immobilizing", "all", "none"]


def find_grasps(
    polygon: Polygon, *, include_stretching: StretchingChoice = "immobilizing"
) -> list[Grasp]:
    """Every strict equilibrium grasp of ``polygon``, in no particular order.

    All squeezing grasps of types 1 to 6 are returned. ``include_stretching`` selects the
    stretching ones: ``"immobilizing"`` (type 1 only, the default), ``"all"`` or ``"none"``.
    O(n**2) time; see the module docstring.
    """
    if include_stretching not in ("immobilizing", "all", "none"):
        raise ValueError(
            "include_stretching must be 'immobilizing', 'all' or 'none', "
            f"not {include_stretching!r}"
        )
    ring = polygon.ring
    found = list(_vertex_vertex_grasps(ring))
    found += _vertex_edge_grasps(ring)
    found += _edge_edge_grasps(ring)

    def wanted(grasp: Grasp) -> bool:
        if grasp.kind is GraspKind.SQUEEZING or include_stretching == "all":
            return True
        return include_stretching == "immobilizing" and grasp.immobilizing

    return [grasp for grasp in found if wanted(grasp)]


def vertex_pair_order(ring: Ring, m: int, n: int) -> tuple[GraspType, int, int]:
    """The type of a vertex-vertex grasp and its two ring vertices in output order.

    The convex vertex first for type 5; otherwise the smaller user index first (this is
    also the orientation in which type-1 intervals are computed).
    """
    reflex, user = ring.reflex, ring.user_vertex
    if reflex[m] and reflex[n]:
        grasp_type = GraspType.CONCAVE_CONCAVE
    elif reflex[m] or reflex[n]:
        grasp_type = GraspType.CONVEX_CONCAVE
    else:
        grasp_type = GraspType.CONVEX_CONVEX
    if grasp_type is GraspType.CONVEX_CONCAVE:
        first, second = (n, m) if reflex[m] else (m, n)
    else:
        first, second = (m, n) if user[m] < user[n] else (n, m)
    return grasp_type, first, second


def vertex_vertex_grasp(
    ring: Ring, first: int, second: int, grasp_type: GraspType, kind: GraspKind,
    interval: CapturingInterval | None,
) -> Grasp:  # fmt: skip
    """The grasp with fingers at ring vertices ``first`` and ``second`` (output order)."""
    user = ring.user_vertex
    dx, dy = ring.xs[second] - ring.xs[first], ring.ys[second] - ring.ys[first]
    return Grasp(
        grasp_type,
        kind,
        (VertexFeature(user[first]), VertexFeature(user[second])),
        (ring.point(first), ring.point(second)),
        None,
        ring.frame.squared_length(dx * dx + dy * dy),
        interval,
    )


def vertex_edge_grasp(
    ring: Ring, m: int, j: int, kind: GraspKind, interval: CapturingInterval | None
) -> Grasp:
    """The grasp with fingers at ring vertex ``m`` and on ring edge ``j`` (at the foot)."""
    size = len(ring.xs)
    xs, ys = ring.xs, ring.ys
    ax, ay = xs[j], ys[j]
    dx, dy = xs[(j + 1) % size] - ax, ys[(j + 1) % size] - ay
    foot_x, foot_y = foot_on_line(xs[m], ys[m], ax, ay, dx, dy)
    concave = ring.reflex[m]
    return Grasp(
        GraspType.CONCAVE_EDGE if concave else GraspType.CONVEX_EDGE,
        kind,
        (
            VertexFeature(ring.user_vertex[m]),
            EdgeFeature(ring.user_edge_at(j, foot_x, foot_y), ring.user_chain[j]),
        ),
        (ring.point(m), ring.user_point(foot_x, foot_y)),
        None,
        squared_distance_to_line(xs[m], ys[m], ax, ay, dx, dy).to_fraction(ring.frame.scale**2),
        interval,
    )


def _vertex_vertex_grasps(ring: Ring) -> Iterator[Grasp]:
    size = len(ring.xs)
    for m in range(size):
        for n in range(m + 1, size):
            kind = vertex_vertex_equilibrium(ring, m, n)
            if kind is None:
                continue
            grasp_type, first, second = vertex_pair_order(ring, m, n)
            interval = None
            if grasp_type is GraspType.CONCAVE_CONCAVE and kind is GraspKind.SQUEEZING:
                interval = type1_interval(ring, first, second)
            yield vertex_vertex_grasp(ring, first, second, grasp_type, kind, interval)


def _vertex_edge_grasps(ring: Ring) -> Iterator[Grasp]:
    size = len(ring.xs)
    for m in range(size):
        for j in range(size):
            kind = vertex_edge_equilibrium(ring, m, j)
            if kind is None:
                continue
            interval = None
            if ring.reflex[m] and kind is GraspKind.SQUEEZING:
                interval = type2_interval(ring, m, j)
            yield vertex_edge_grasp(ring, m, j, kind, interval)


def _primitive_direction(dx: int, dy: int) -> tuple[int, int]:
    divisor = math.gcd(dx, dy)
    return dx // divisor, dy // divisor


def _edge_edge_grasps(ring: Ring) -> Iterator[Grasp]:
    size = len(ring.xs)
    xs, ys = ring.xs, ring.ys
    by_direction: defaultdict[tuple[int, int], list[int]] = defaultdict(list)
    for edge in range(size):
        direction = _primitive_direction(
            xs[(edge + 1) % size] - xs[edge], ys[(edge + 1) % size] - ys[edge]
        )
        by_direction[direction].append(edge)
    for (dx, dy), edges in sorted(by_direction.items()):
        for other in by_direction.get((-dx, -dy), []):
            for edge in edges:
                if edge < other:
                    kind = edge_edge_equilibrium(ring, edge, other)
                    if kind is not None:
                        yield parallel_family(ring, edge, other, kind)


def parallel_family(ring: Ring, a: int, b: int, kind: GraspKind) -> Grasp:
    """The type-3 family on antiparallel ring edges ``a`` and ``b`` (overlap known positive)."""
    size = len(ring.xs)
    xs, ys = ring.xs, ring.ys
    ax, ay = xs[a], ys[a]
    dx, dy = xs[(a + 1) % size] - ax, ys[(a + 1) % size] - ay
    length2 = dx * dx + dy * dy
    start = (xs[b] - ax) * dx + (ys[b] - ay) * dy
    stop = (xs[(b + 1) % size] - ax) * dx + (ys[(b + 1) % size] - ay) * dy
    lo, hi = max(0, stop), min(length2, start)

    def on_a(t: int) -> tuple[Fraction, Fraction]:
        return (Fraction(ax * length2 + t * dx, length2), Fraction(ay * length2 + t * dy, length2))

    def opposite(point: tuple[Fraction, Fraction]) -> tuple[Fraction, Fraction]:
        """The foot of a point of edge a on the line of edge b, exactly."""
        ex, ey = xs[(b + 1) % size] - xs[b], ys[(b + 1) % size] - ys[b]
        px, py = point
        length2_b = ex * ex + ey * ey
        t = (px - xs[b]) * ex + (py - ys[b]) * ey
        return (xs[b] + t * ex / length2_b, ys[b] + t * ey / length2_b)

    a_start, a_stop = on_a(lo), on_a(hi)
    b_start, b_stop = opposite(a_start), opposite(a_stop)
    middle_a = ((a_start[0] + a_stop[0]) / 2, (a_start[1] + a_stop[1]) / 2)
    middle_b = ((b_start[0] + b_stop[0]) / 2, (b_start[1] + b_stop[1]) / 2)
    feature_a = EdgeFeature(ring.user_edge_at(a, *middle_a), ring.user_chain[a])
    feature_b = EdgeFeature(ring.user_edge_at(b, *middle_b), ring.user_chain[b])
    segment_a = (ring.user_point(*a_start), ring.user_point(*a_stop))
    segment_b = (ring.user_point(*b_start), ring.user_point(*b_stop))
    separation = squared_distance_to_line(xs[b], ys[b], ax, ay, dx, dy)
    if feature_b.index < feature_a.index:
        feature_a, feature_b = feature_b, feature_a
        segment_a, segment_b = segment_b, segment_a
    return Grasp(
        GraspType.PARALLEL_EDGES,
        kind,
        (feature_a, feature_b),
        None,
        (segment_a, segment_b),
        separation.to_fraction(ring.frame.scale**2),
        None,
    )
