"""The float twin: the exact core's algorithm in float64, written the way a careful user would.

Same grasp types and kinds, same capturing intervals (paper IV-B), same output shape, same
user indices; but every decision is the sign of a float64 expression, vectorised with
numpy over all candidates of one vertex or edge. The only tolerance is the explicit
``eps`` (default 0): a strict test ``x > 0`` becomes ``x > eps``, ``x < 0`` becomes
``x < -eps``, and "edges are parallel" is ``|cross| <= eps``. Nothing else hides an error.

Each candidate's decisions are built by one function per candidate kind
(:func:`vertex_vertex_decisions`, :func:`vertex_edge_decisions`,
:func:`edge_edge_decisions`, :func:`turn_decisions`) as :mod:`exactcap.float_kernel` forms of
the coordinates they are given. The twin calls them with float64 arrays; the checker
(:mod:`exactcap.checker`) calls the *same* functions with exact rationals and with the
twin's doubles to certify or refute every decision. Requirements (which signs make a
grasp) are data next to them.

Complexity: O(n) numpy operations of length O(n) per pair kind, so O(n**2) work in
vectorised float arithmetic, plus O(1) scalar float work per grasp found.
"""

from __future__ import annotations

import math
from collections.abc import Sequence
from dataclasses import dataclass
from typing import Any

import numpy as np

from exactcap.equilibrium import GraspKind
from exactcap.float_kernel import (
    Decision,
    Form,
    FormDifference,
    cross_form,
    difference,
    dot_form,
    edge_direction,
    inward_normal,
    reversed_normal,
    value,
    value_of,
)
from exactcap.grasps import EdgeFeature, Feature, GraspType, StretchingChoice, VertexFeature
from exactcap.intervals import DStarWitness
from exactcap.ranking import grasp_key

__all__ = [
    "EDGE_EDGE_REQUIREMENTS",
    "VERTEX_EDGE_REQUIREMENTS",
    "VERTEX_VERTEX_REQUIREMENTS",
    "FloatAnalysis",
    "FloatGrasp",
    "FloatInterval",
    "FloatRing",
    "edge_edge_decisions",
    "float_analyse",
    "line_candidate_forms",
    "orientation_terms",
    "ray_candidate_forms",
    "satisfied",
    "turn_decisions",
    "vertex_edge_decisions",
    "vertex_vertex_decisions",
]

FloatPoint = tuple[float, float]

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
class FloatRing:
    """The polygon as the twin sees it: float64, counter-clockwise by its own decision.

    ``cone_first[k]``/``cone_second[k]`` are the edges whose inward normals bound vertex
    ``k``'s cone counter-clockwise (swapped at vertices the twin decided are concave).
    """

    xs: np.ndarray
    ys: np.ndarray
    user_vertex: np.ndarray
    counterclockwise_input: bool
    reflex: np.ndarray
    cone_first: np.ndarray
    cone_second: np.ndarray
    eps: float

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


def float_ring(vertices: Sequence[Sequence[float]], eps: float = 0.0) -> FloatRing:
    """The twin's ring of a float vertex list (user order, either orientation)."""
    xs = np.array([float(v[0]) for v in vertices], dtype=np.float64)
    ys = np.array([float(v[1]) for v in vertices], dtype=np.float64)
    size = len(xs)
    with np.errstate(all="ignore"):
        area2 = float(np.sum(orientation_terms(xs, ys)))
    counterclockwise = area2 > 0
    order = np.arange(size) if counterclockwise else np.arange(size)[::-1].copy()
    xs, ys = xs[order], ys[order]
    with np.errstate(all="ignore"):
        turns = value(turn_decisions(xs, ys, size))
    reflex = turns < -eps
    k = np.arange(size)
    previous = (k - 1) % size
    return FloatRing(
        xs,
        ys,
        order,
        counterclockwise,
        reflex,
        np.where(reflex, k, previous),
        np.where(reflex, previous, k),
        eps,
    )


def _normal(xs: Any, ys: Any, edge: Any, size: int) -> Any:
    return inward_normal(xs, ys, edge, (edge + 1) % size)


def vertex_vertex_decisions(
    xs: Any, ys: Any, ring: FloatRing, m: int, others: Any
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
    xs: Any, ys: Any, ring: FloatRing, m: int, edges: Any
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
    xs: Any, ys: Any, ring: FloatRing, a: int, others: Any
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


def accepted_kinds(
    values: dict[str, Any], requirements: dict[str, dict[GraspKind, int]], eps: float
) -> dict[GraspKind, Any]:
    """For each kind, where every decision meets its requirement (elementwise)."""
    result: dict[GraspKind, Any] = {}
    for kind in GraspKind:
        mask: Any = True
        for name, needs in requirements.items():
            mask = mask & satisfied(values[name], needs[kind], eps)
        result[kind] = mask
    return result


@dataclass(frozen=True, slots=True)
class FloatInterval:
    """The twin's capturing interval: squared ends, their roots and the width, all floats."""

    lo_squared: float
    hi_squared: float
    witness: DStarWitness

    @property
    def lo(self) -> float:
        return math.sqrt(self.lo_squared)

    @property
    def hi(self) -> float:
        return math.sqrt(self.hi_squared)

    @property
    def width(self) -> float:
        return self.hi - self.lo


@dataclass(frozen=True, slots=True)
class FloatGrasp:
    """One grasp found by the twin, shaped like :class:`exactcap.grasps.Grasp` with floats."""

    type: GraspType
    kind: GraspKind
    features: tuple[Feature, Feature]
    fingers: tuple[FloatPoint, FloatPoint] | None
    family: tuple[tuple[FloatPoint, FloatPoint], tuple[FloatPoint, FloatPoint]] | None
    distance_squared: float
    interval: FloatInterval | None

    @property
    def immobilizing(self) -> bool:
        if self.kind is GraspKind.SQUEEZING:
            return self.type in (GraspType.CONCAVE_CONCAVE, GraspType.CONCAVE_EDGE)
        return self.type is GraspType.CONCAVE_CONCAVE


@dataclass(frozen=True)
class FloatAnalysis:
    """The twin's result: its ring (with its decisions) and its grasps in output order."""

    ring: FloatRing
    grasps: tuple[FloatGrasp, ...]
    include_stretching: StretchingChoice

    @property
    def ranked(self) -> tuple[FloatGrasp, ...]:
        return tuple(g for g in self.grasps if g.interval is not None)


def float_analyse(
    vertices: Sequence[Sequence[float]],
    *,
    eps: float = 0.0,
    include_stretching: StretchingChoice = "immobilizing",
) -> FloatAnalysis:
    """Run the twin on float vertices (user order). The polygon is assumed simple."""
    ring = float_ring(vertices, eps)
    with np.errstate(all="ignore"):
        grasps = _vertex_vertex(ring) + _vertex_edge(ring) + _edge_edge(ring)

    def wanted(grasp: FloatGrasp) -> bool:
        if grasp.kind is GraspKind.SQUEEZING or include_stretching == "all":
            return True
        return include_stretching == "immobilizing" and grasp.immobilizing

    kept = [g for g in grasps if wanted(g)]
    ranked = sorted(
        (g for g in kept if g.interval is not None),
        key=lambda g: (-_width(g), grasp_key(g)),  # type: ignore[arg-type]
    )
    others = sorted((g for g in kept if g.interval is None), key=grasp_key)  # type: ignore[arg-type]
    return FloatAnalysis(ring, tuple(ranked + others), include_stretching)


def _width(grasp: FloatGrasp) -> float:
    assert grasp.interval is not None
    width = grasp.interval.width
    return -math.inf if math.isnan(width) else width  # NaN widths rank last


def _point(ring: FloatRing, k: int) -> FloatPoint:
    return (float(ring.xs[k]), float(ring.ys[k]))


def _vertex_vertex(ring: FloatRing) -> list[FloatGrasp]:
    size, xs, ys, eps = ring.size, ring.xs, ring.ys, ring.eps
    found: list[FloatGrasp] = []
    for m in range(size - 1):
        others = np.arange(m + 1, size)
        decisions = vertex_vertex_decisions(xs, ys, ring, m, others)
        values = {name: value_of(d) for name, d in decisions.items()}
        for kind, mask in accepted_kinds(values, VERTEX_VERTEX_REQUIREMENTS, eps).items():
            for n in others[mask]:
                found.append(_vertex_vertex_grasp(ring, m, int(n), kind))
    return found


def _vertex_vertex_grasp(ring: FloatRing, m: int, n: int, kind: GraspKind) -> FloatGrasp:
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
    interval = None
    if grasp_type is GraspType.CONCAVE_CONCAVE and kind is GraspKind.SQUEEZING:
        interval = _type1_interval(ring, first, second)
    w = difference(ring.xs, ring.ys, second, first)
    return FloatGrasp(
        grasp_type,
        kind,
        (VertexFeature(int(user[first])), VertexFeature(int(user[second]))),
        (_point(ring, first), _point(ring, second)),
        None,
        float(value(dot_form(w, w))),
        interval,
    )


def _vertex_edge(ring: FloatRing) -> list[FloatGrasp]:
    size, xs, ys, eps = ring.size, ring.xs, ring.ys, ring.eps
    found: list[FloatGrasp] = []
    for m in range(size):
        edges = np.array([j for j in range(size) if j != m and (j + 1) % size != m])
        if len(edges) == 0:
            continue
        decisions = vertex_edge_decisions(xs, ys, ring, m, edges)
        values = {name: value_of(d) for name, d in decisions.items()}
        for kind, mask in accepted_kinds(values, VERTEX_EDGE_REQUIREMENTS, eps).items():
            for j in edges[mask]:
                found.append(_vertex_edge_grasp(ring, m, int(j), kind))
    return found


def _vertex_edge_grasp(ring: FloatRing, m: int, j: int, kind: GraspKind) -> FloatGrasp:
    size, xs, ys = ring.size, ring.xs, ring.ys
    b = (j + 1) % size
    d = edge_direction(xs, ys, j, b)
    along = float(value(dot_form(difference(xs, ys, m, j), d)))
    length2 = float(value(dot_form(d, d)))
    t = along / length2
    foot = (float(xs[j] + t * (xs[b] - xs[j])), float(ys[j] + t * (ys[b] - ys[j])))
    side = float(value(cross_form(d, difference(xs, ys, m, j))))
    concave = bool(ring.reflex[m])
    interval = None
    if concave and kind is GraspKind.SQUEEZING:
        interval = _type2_interval(ring, m, j)
    user_edge = ring.user_edge(j)
    return FloatGrasp(
        GraspType.CONCAVE_EDGE if concave else GraspType.CONVEX_EDGE,
        kind,
        (VertexFeature(int(ring.user_vertex[m])), EdgeFeature(user_edge, (user_edge,))),
        (_point(ring, m), foot),
        None,
        side * side / length2,
        interval,
    )


def _edge_edge(ring: FloatRing) -> list[FloatGrasp]:
    size, xs, ys, eps = ring.size, ring.xs, ring.ys, ring.eps
    found: list[FloatGrasp] = []
    for a in range(size - 1):
        others = np.arange(a + 1, size)
        decisions = edge_edge_decisions(xs, ys, ring, a, others)
        values = {name: value_of(d) for name, d in decisions.items()}
        for kind, mask in accepted_kinds(values, EDGE_EDGE_REQUIREMENTS, eps).items():
            for b in others[mask]:
                found.append(_parallel_family(ring, a, int(b), kind))
    return found


def _parallel_family(ring: FloatRing, a: int, b: int, kind: GraspKind) -> FloatGrasp:
    size, xs, ys = ring.size, ring.xs, ring.ys
    da = edge_direction(xs, ys, a, (a + 1) % size)
    length2 = float(value(dot_form(da, da)))
    start = float(value(dot_form(difference(xs, ys, b, a), da)))
    stop = float(value(dot_form(difference(xs, ys, (b + 1) % size, a), da)))
    dax, day = float(xs[(a + 1) % size] - xs[a]), float(ys[(a + 1) % size] - ys[a])
    dbx, dby = float(xs[(b + 1) % size] - xs[b]), float(ys[(b + 1) % size] - ys[b])
    length2_b = dbx * dbx + dby * dby

    def on_a(t: float) -> FloatPoint:
        return (float(xs[a]) + t / length2 * dax, float(ys[a]) + t / length2 * day)

    def opposite(point: FloatPoint) -> FloatPoint:
        s = ((point[0] - xs[b]) * dbx + (point[1] - ys[b]) * dby) / length2_b
        return (float(xs[b] + s * dbx), float(ys[b] + s * dby))

    lo, hi = max(0.0, stop), min(length2, start)
    segment_a = (on_a(lo), on_a(hi))
    segment_b = (opposite(segment_a[0]), opposite(segment_a[1]))
    features: list[Feature] = [
        EdgeFeature(ring.user_edge(a), (ring.user_edge(a),)),
        EdgeFeature(ring.user_edge(b), (ring.user_edge(b),)),
    ]
    segments = [segment_a, segment_b]
    if features[1].index < features[0].index:
        features.reverse()
        segments.reverse()
    separation = float(value(cross_form(da, difference(xs, ys, b, a))))
    return FloatGrasp(
        GraspType.PARALLEL_EDGES,
        kind,
        (features[0], features[1]),
        None,
        (segments[0], segments[1]),
        separation * separation / length2,
        None,
    )


def ray_candidate_forms(
    xs: Any, ys: Any, endpoint: int, apex: int, through: int
) -> tuple[Form, Form, Form, Form]:
    """The forms of the squared distance from ``endpoint`` to the ray ``apex -> through``.

    ``(branch, apex_distance2, cross, length2)``: the distance is ``apex_distance2`` when
    ``branch <= 0``, else ``cross**2 / length2`` (``GEOMETRY.md``).
    """
    w = difference(xs, ys, endpoint, apex)
    u = difference(xs, ys, through, apex)
    return dot_form(w, u), dot_form(w, w), cross_form(u, w), dot_form(u, u)


def line_candidate_forms(xs: Any, ys: Any, point: int, a: int, b: int) -> tuple[Form, Form]:
    """``(cross, length2)``: ``point``'s squared distance to line ``ab`` is cross**2 / length2."""
    d = edge_direction(xs, ys, a, b)
    return cross_form(d, difference(xs, ys, point, a)), dot_form(d, d)


def _ray_distance2(ring: FloatRing, endpoint: int, apex: int, through: int) -> tuple[float, bool]:
    branch, apex_distance2, cross, length2 = ray_candidate_forms(
        ring.xs, ring.ys, endpoint, apex, through
    )
    if float(value(branch)) <= 0:
        return float(value(apex_distance2)), True
    c = float(value(cross))
    return c * c / float(value(length2)), False


def _interval_from(
    ring: FloatRing, lo_squared: float, candidates: list[tuple[float, int, int, int, int, bool]]
) -> FloatInterval:
    best = candidates[0]
    for candidate in candidates[1:]:
        if candidate[0] < best[0]:
            best = candidate
    squared, endpoint, apex, through, line, at_apex = best
    user = ring.user_vertex
    if apex >= 0:
        witness = DStarWitness(
            int(user[endpoint]),
            (int(user[apex]), int(user[through])),
            None,
            "apex" if at_apex else "perpendicular",
        )
    else:
        witness = DStarWitness(int(user[endpoint]), None, line, "perpendicular")
    return FloatInterval(lo_squared, squared, witness)


def _rays(
    ring: FloatRing, endpoint: int, apex: int
) -> list[tuple[float, int, int, int, int, bool]]:
    size = ring.size
    found = []
    for through in ((apex - 1) % size, (apex + 1) % size):
        squared, at_apex = _ray_distance2(ring, endpoint, apex, through)
        found.append((squared, endpoint, apex, through, -1, at_apex))
    return found


def _type1_interval(ring: FloatRing, m: int, n: int) -> FloatInterval:
    size = ring.size
    candidates = []
    for endpoint in ((n - 1) % size, (n + 1) % size):
        candidates += _rays(ring, endpoint, m)
    for endpoint in ((m - 1) % size, (m + 1) % size):
        candidates += _rays(ring, endpoint, n)
    w = difference(ring.xs, ring.ys, n, m)
    return _interval_from(ring, float(value(dot_form(w, w))), candidates)


def _type2_interval(ring: FloatRing, m: int, j: int) -> FloatInterval:
    size, xs, ys = ring.size, ring.xs, ring.ys
    b = (j + 1) % size
    candidates = _rays(ring, j, m) + _rays(ring, b, m)
    for neighbour in ((m - 1) % size, (m + 1) % size):
        cross, length2 = line_candidate_forms(xs, ys, neighbour, j, b)
        c = float(value(cross))
        candidates.append(
            (c * c / float(value(length2)), neighbour, -1, -1, ring.user_edge(j), False)
        )
    cross, length2 = line_candidate_forms(xs, ys, m, j, b)
    side = float(value(cross))
    return _interval_from(ring, side * side / float(value(length2)), candidates)
