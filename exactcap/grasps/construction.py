"""Exact grasp objects from ring indices: the fingers, features and distance of a grasp.

The engines find grasps as pairs of ring indices (:mod:`exactcap.grasps.table`,
:mod:`exactcap.grasps.reference`); these functions turn one such pair into the
:class:`~exactcap.grasps.model.Grasp` a user sees, in the user's indices and coordinates:
the foot of the perpendicular for a vertex-edge grasp, the overlap of a type-3 family.
Each is O(1) exact operations on the ring's integers.
"""

from __future__ import annotations

from fractions import Fraction

from exactcap.geometry.constructions import foot_on_line, squared_distance_to_line
from exactcap.geometry.polygon import Ring
from exactcap.grasps.equilibrium import GraspKind
from exactcap.grasps.intervals import CapturingInterval
from exactcap.grasps.model import EdgeFeature, Grasp, GraspType, VertexFeature

__all__ = ["parallel_family", "vertex_edge_grasp", "vertex_pair_order", "vertex_vertex_grasp"]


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
