"""The predicates of the algorithm as difference-product forms, shared by every engine.

Each function here builds, for a candidate pair (a ring vertex or edge against an array of
others), the named :mod:`exactcap.geometry.float_kernel` forms whose signs decide it, with the sign
each must have (the ``*_REQUIREMENTS`` tables). The forms are built on whatever the
coordinate arrays hold: the float twin's doubles (:mod:`exactcap.robustness.float_twin`), the exact
filter's doubles of frame integers (:mod:`exactcap.grasps.policies`), exact rationals for
explanations (:mod:`exactcap.grasps.explain`), or per-coordinate exactness flags (the checker).
So every engine decides exactly the same expressions, and the checker certifies the very
expression the twin computed. Building is O(1) numpy operations per row.

The conditions are those of :mod:`exactcap.grasps.equilibrium` (paper Section II, ``GEOMETRY.md``),
written as sign tests of forms; the interval candidates those of :mod:`exactcap.grasps.intervals`
(paper IV-B).
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Any

import numpy as np

from exactcap.geometry.float_kernel import (
    Decision,
    Form,
    FormDifference,
    cross_form,
    difference,
    dot_form,
    edge_direction,
    inward_normal,
    reversed_normal,
)
from exactcap.grasps.equilibrium import GraspKind

__all__ = [
    "EDGE_EDGE_REQUIREMENTS",
    "VERTEX_EDGE_REQUIREMENTS",
    "VERTEX_VERTEX_REQUIREMENTS",
    "RingView",
    "edge_edge_decisions",
    "line_candidate_forms",
    "orientation_terms",
    "ray_candidate_forms",
    "satisfied",
    "turn_decisions",
    "vertex_edge_decisions",
    "vertex_vertex_decisions",
]

#: For each decision, the sign it must have for a squeezing and for a stretching grasp
#: (0: must be zero, i.e. ``|value| <= eps``).
VERTEX_VERTEX_REQUIREMENTS: dict[str, dict[GraspKind, int]] = {
    "cone at the first vertex, first ray": {GraspKind.SQUEEZING: 1, GraspKind.STRETCHING: -1},
    "cone at the first vertex, second ray": {GraspKind.SQUEEZING: 1, GraspKind.STRETCHING: -1},
    "cone at the second vertex, first ray": {GraspKind.SQUEEZING: -1, GraspKind.STRETCHING: 1},
    "cone at the second vertex, second ray": {GraspKind.SQUEEZING: -1, GraspKind.STRETCHING: 1},
}
VERTEX_EDGE_REQUIREMENTS: dict[str, dict[GraspKind, int]] = {
    "foot after the edge's start": {GraspKind.SQUEEZING: 1, GraspKind.STRETCHING: 1},
    "foot before the edge's end": {GraspKind.SQUEEZING: 1, GraspKind.STRETCHING: 1},
    "edge normal in the vertex's cone, first ray": {
        GraspKind.SQUEEZING: 1,
        GraspKind.STRETCHING: 1,
    },
    "edge normal in the vertex's cone, second ray": {
        GraspKind.SQUEEZING: 1,
        GraspKind.STRETCHING: 1,
    },
    "vertex on the edge's inner side": {GraspKind.SQUEEZING: 1, GraspKind.STRETCHING: -1},
}
EDGE_EDGE_REQUIREMENTS: dict[str, dict[GraspKind, int]] = {
    "edges parallel": {GraspKind.SQUEEZING: 0, GraspKind.STRETCHING: 0},
    "edges opposite": {GraspKind.SQUEEZING: -1, GraspKind.STRETCHING: -1},
    "second edge's start past the first's start": {
        GraspKind.SQUEEZING: 1,
        GraspKind.STRETCHING: 1,
    },
    "second edge's end before the first's end": {
        GraspKind.SQUEEZING: 1,
        GraspKind.STRETCHING: 1,
    },
    "overlap of positive length": {GraspKind.SQUEEZING: 1, GraspKind.STRETCHING: 1},
    "first edge of positive length": {GraspKind.SQUEEZING: 1, GraspKind.STRETCHING: 1},
    "second edge on the first's inner side": {
        GraspKind.SQUEEZING: 1,
        GraspKind.STRETCHING: -1,
    },
}


def satisfied(values: Any, required: int, eps: float) -> Any:
    """Whether float values meet a required sign under tolerance ``eps`` (elementwise)."""
    if required > 0:
        return values > eps
    if required < 0:
        return values < -eps
    return abs(values) <= eps


@dataclass(frozen=True)
class RingView:
    """A counter-clockwise ring's coordinates in some arithmetic, with its concavity.

    ``xs``/``ys`` are arrays of the twin's doubles, of the exact ring's frame integers as
    doubles (the exact filter), or of exact rationals (explanations). ``user_vertex[k]``
    is the index, in the list the ring was built from, of ring vertex ``k``.
    ``cone_first[k]``/``cone_second[k]`` are the edges whose inward normals bound vertex
    ``k``'s cone counter-clockwise (swapped at concave vertices). ``eps`` is the twin's
    tolerance (0 elsewhere).
    """

    xs: np.ndarray
    ys: np.ndarray
    user_vertex: np.ndarray
    counterclockwise_input: bool
    reflex: np.ndarray
    cone_first: np.ndarray
    cone_second: np.ndarray
    eps: float

    @classmethod
    def with_cones(
        cls,
        xs: np.ndarray,
        ys: np.ndarray,
        user_vertex: np.ndarray,
        counterclockwise_input: bool,
        reflex: np.ndarray,
        eps: float = 0.0,
    ) -> RingView:
        """The view with each vertex's cone edges derived from its concavity: edges
        ``k - 1`` then ``k`` counter-clockwise at a convex vertex, swapped at a concave one."""
        k = np.arange(len(xs))
        previous = (k - 1) % len(xs)
        return cls(
            xs,
            ys,
            user_vertex,
            counterclockwise_input,
            reflex,
            np.where(reflex, k, previous),
            np.where(reflex, previous, k),
            eps,
        )

    @property
    def size(self) -> int:
        return len(self.xs)

    def user_edge(self, k: int) -> int:
        """The user's index of ring edge ``k``."""
        start, end = int(self.user_vertex[k]), int(self.user_vertex[(k + 1) % self.size])
        return start if (start + 1) % self.size == end else end


def orientation_terms(xs: Any, ys: Any) -> Any:
    """The shoelace terms ``x_k y_{k+1} - x_{k+1} y_k`` (their sum is twice the signed area)."""
    return xs * np.roll(ys, -1) - np.roll(xs, -1) * ys


def turn_decisions(xs: Any, ys: Any, size: int) -> Form:
    """``cross(d_{k-1}, d_k)`` at every vertex ``k`` of a ring (negative: concave)."""
    k = np.arange(size)
    return cross_form(
        edge_direction(xs, ys, (k - 1) % size, k), edge_direction(xs, ys, k, (k + 1) % size)
    )


def _normal(xs: Any, ys: Any, edge: Any, size: int) -> Any:
    return inward_normal(xs, ys, edge, (edge + 1) % size)


def vertex_vertex_decisions(
    xs: Any, ys: Any, ring: RingView, m: int, others: Any
) -> dict[str, Decision]:
    """The four cone tests of fingers at ring vertices ``m`` and ``others`` (an index array)."""
    size = ring.size
    w = difference(xs, ys, others, m)
    first_m = _normal(xs, ys, ring.cone_first[m], size)
    second_m = _normal(xs, ys, ring.cone_second[m], size)
    first_n = _normal(xs, ys, ring.cone_first[others], size)
    second_n = _normal(xs, ys, ring.cone_second[others], size)
    names = list(VERTEX_VERTEX_REQUIREMENTS)
    return {
        names[0]: cross_form(first_m, w),
        names[1]: cross_form(w, second_m),
        names[2]: cross_form(first_n, w),
        names[3]: cross_form(w, second_n),
    }


def vertex_edge_decisions(
    xs: Any, ys: Any, ring: RingView, m: int, edges: Any
) -> dict[str, Decision]:
    """Foot, cone and side tests of a finger at ring vertex ``m`` and one on ``edges``."""
    size = ring.size
    ends = (edges + 1) % size
    d = edge_direction(xs, ys, edges, ends)
    from_start = difference(xs, ys, m, edges)
    along = dot_form(from_start, d)
    towards_edge = reversed_normal(xs, ys, edges, ends)
    names = list(VERTEX_EDGE_REQUIREMENTS)
    return {
        names[0]: along,
        names[1]: FormDifference(dot_form(d, d), along),
        names[2]: cross_form(_normal(xs, ys, ring.cone_first[m], size), towards_edge),
        names[3]: cross_form(towards_edge, _normal(xs, ys, ring.cone_second[m], size)),
        names[4]: cross_form(d, from_start),
    }


def edge_edge_decisions(
    xs: Any, ys: Any, ring: RingView, a: int, others: Any
) -> dict[str, Decision]:
    """Parallelism, overlap and side tests of fingers on ring edges ``a`` and ``others``."""
    size = ring.size
    da = edge_direction(xs, ys, a, (a + 1) % size)
    db = edge_direction(xs, ys, others, (others + 1) % size)
    start = dot_form(difference(xs, ys, others, a), da)
    stop = dot_form(difference(xs, ys, (others + 1) % size, a), da)
    length2 = dot_form(da, da)
    names = list(EDGE_EDGE_REQUIREMENTS)
    return {
        names[0]: cross_form(da, db),
        names[1]: dot_form(da, db),
        names[2]: start,
        names[3]: FormDifference(length2, stop),
        names[4]: FormDifference(start, stop),
        names[5]: length2,
        names[6]: cross_form(da, difference(xs, ys, others, a)),
    }


def ray_candidate_forms(
    xs: Any, ys: Any, endpoint: Any, apex: Any, through: Any
) -> tuple[Form, Form, Form, Form]:
    """The forms of the squared distance from ``endpoint`` to the ray ``apex -> through``.

    ``(branch, apex_distance2, cross, length2)``: the distance is ``apex_distance2`` when
    ``branch <= 0``, else ``cross**2 / length2`` (``GEOMETRY.md``).
    """
    w = difference(xs, ys, endpoint, apex)
    u = difference(xs, ys, through, apex)
    return dot_form(w, u), dot_form(w, w), cross_form(u, w), dot_form(u, u)


def line_candidate_forms(xs: Any, ys: Any, point: Any, a: Any, b: Any) -> tuple[Form, Form]:
    """``(cross, length2)``: ``point``'s squared distance to line ``ab`` is cross**2 / length2."""
    d = edge_direction(xs, ys, a, b)
    return cross_form(d, difference(xs, ys, point, a)), dot_form(d, d)
