"""The float twin: the exact core's algorithm in float64, written the way a careful user would.

Same grasp types and kinds, same capturing intervals (paper IV-B), same output shape, same
user indices; but every decision is the sign of a float64 expression, and the polygon's
orientation and concavity are decided in floats too. It runs on the vectorised engine
(:mod:`exactcap.grasps.enumeration`) with the :class:`~exactcap.grasps.policies.FloatPolicy`:
the same row loops and the same :mod:`exactcap.grasps.decisions` forms as the exact
analysis, only without certification. The only tolerance is the explicit ``eps`` (default
0): a strict test ``x > 0`` becomes ``x > eps``, ``x < 0`` becomes ``x < -eps``, and "edges
are parallel" is ``|cross| <= eps``; a negative ``eps`` makes the tests inclusive. Nothing
else hides an error.

Complexity: O(n**2) vectorised float work plus O(1) per grasp found.
"""

from __future__ import annotations

import math
from collections.abc import Iterable, Iterator, Sequence
from dataclasses import dataclass

import numpy as np

from exactcap.geometry.float_kernel import cross_form, difference, dot_form, edge_direction, value
from exactcap.grasps.certified_intervals import interval_block, rows_with_interval
from exactcap.grasps.decisions import RingView, orientation_terms, turn_decisions
from exactcap.grasps.enumeration import (
    PairBlock,
    enumerate_pairs,
    grasp_types,
    plan_for_types,
    rows_to_visit,
)
from exactcap.grasps.equilibrium import GraspKind
from exactcap.grasps.intervals import DStarWitness, candidate_plan
from exactcap.grasps.model import EdgeFeature, Feature, GraspType, StretchingChoice, VertexFeature
from exactcap.grasps.policies import FloatPolicy
from exactcap.progress import task

__all__ = [
    "FloatAnalysis",
    "FloatGrasp",
    "FloatInterval",
    "FloatRows",
    "float_analyse",
    "float_ring",
    "iter_float_rows",
]

FloatPoint = tuple[float, float]
_KINDS = (GraspKind.SQUEEZING, GraspKind.STRETCHING)


def float_ring(vertices: Sequence[Sequence[float]], eps: float = 0.0) -> RingView:
    """The twin's ring of a float vertex list (user order, either orientation).

    Orientation: the sign of the float shoelace sum; concavity: float turns below ``-eps``.
    """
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
    return RingView.with_cones(xs, ys, order, counterclockwise, turns < -eps, eps)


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
    """One grasp found by the twin, shaped like :class:`exactcap.grasps.model.Grasp` with floats."""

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


@dataclass
class FloatRows:
    """The twin's accepted pairs as columns: ``shape`` names, twin-ring indices ``first``
    and ``second`` (as :class:`~exactcap.grasps.table.GraspTable` has them), ``kind`` and
    ``type`` codes, the witness index and the squared ends (NaN without an interval)."""

    shape: list[str]
    first: np.ndarray
    second: np.ndarray
    kind: np.ndarray
    type: np.ndarray
    witness: np.ndarray
    lo2: np.ndarray
    hi2: np.ndarray


class FloatAnalysis:
    """The twin's result: its ring (with its decisions) and its grasps in output order.

    The grasps are kept as columns and become :class:`FloatGrasp` objects on first access.
    """

    def __init__(
        self, ring: RingView, rows: FloatRows, include_stretching: StretchingChoice
    ) -> None:
        self.ring, self._rows, self.include_stretching = ring, rows, include_stretching
        self._grasps: tuple[FloatGrasp, ...] | None = None

    def __len__(self) -> int:
        return len(self._rows.shape)

    @property
    def rows(self) -> FloatRows:
        """The grasps as columns, in output order (no objects built)."""
        return self._rows

    def grasp(self, index: int) -> FloatGrasp:
        """Grasp ``index`` of the output order, built on its own."""
        if self._grasps is not None:
            return self._grasps[index]
        with np.errstate(all="ignore"):
            return _materialise(self.ring, self._rows, index)

    @property
    def grasps(self) -> tuple[FloatGrasp, ...]:
        if self._grasps is None:
            with np.errstate(all="ignore"):  # overflowing doubles are the twin's to show
                self._grasps = tuple(
                    _materialise(self.ring, self._rows, i) for i in range(len(self))
                )
        return self._grasps

    @property
    def ranked(self) -> tuple[FloatGrasp, ...]:
        return tuple(g for g in self.grasps if g.interval is not None)


def iter_float_rows(
    vertices: Sequence[Sequence[float]],
    *,
    eps: float = 0.0,
    include_stretching: StretchingChoice = "immobilizing",
    types: Iterable[int] | None = None,
    chunk_rows: int = 64,
) -> Iterator[FloatRows]:
    """Stream the twin's accepted pairs in blocks of ``chunk_rows`` ring rows (unordered).

    ``types`` restricts the search as in :func:`exactcap.grasps.analysis.iter_tables`.
    """
    yield from _rows_of(float_ring(vertices, eps), include_stretching, types, chunk_rows)


def _rows_of(
    ring: RingView,
    include_stretching: StretchingChoice,
    types: Iterable[int] | None,
    chunk_rows: int,
) -> Iterator[FloatRows]:
    allowed = frozenset(int(t) for t in GraspType) if types is None else frozenset(types)
    shapes, concave_only = plan_for_types(allowed)
    policy = FloatPolicy(ring.eps)
    policy.ring = ring
    total = rows_to_visit(ring.reflex, shapes, concave_only)
    with np.errstate(all="ignore"), task("float twin (rows)", total) as advance:
        for block in enumerate_pairs(
            policy,
            shapes=shapes,
            concave_only=concave_only,
            chunk_rows=chunk_rows,
            progress=advance,
        ):
            rows = _block_rows(policy, block, include_stretching)
            keep = np.isin(rows.type, sorted(allowed))
            yield rows if keep.all() else _take(rows, np.flatnonzero(keep))


def float_analyse(
    vertices: Sequence[Sequence[float]],
    *,
    eps: float = 0.0,
    include_stretching: StretchingChoice = "immobilizing",
    types: Iterable[int] | None = None,
) -> FloatAnalysis:
    """Run the twin on float vertices (user order). The polygon is assumed simple."""
    ring = float_ring(vertices, eps)
    parts = list(_rows_of(ring, include_stretching, types, 64))
    if not parts:
        empty = np.zeros(0, dtype=np.int64)
        parts = [FloatRows([], empty, empty, empty, empty, empty, np.zeros(0), np.zeros(0))]
    rows = FloatRows(
        [s for part in parts for s in part.shape],
        *(np.concatenate([getattr(part, name) for part in parts]) for name in _COLUMNS),
    )
    return FloatAnalysis(ring, _ordered(ring, rows), include_stretching)


def _take(rows: FloatRows, order: np.ndarray) -> FloatRows:
    return FloatRows(
        [rows.shape[i] for i in order],
        *(getattr(rows, name)[order] for name in _COLUMNS),
    )


_COLUMNS = ("first", "second", "kind", "type", "witness", "lo2", "hi2")


def _block_rows(policy: FloatPolicy, block: PairBlock, include_stretching: str) -> FloatRows:
    ring = policy.ring
    types = grasp_types(ring, block)
    keep = np.ones(len(types), dtype=bool)
    if include_stretching == "none":
        keep &= block.kinds == 0
    elif include_stretching == "immobilizing":
        keep &= (block.kinds == 0) | (types == int(GraspType.CONCAVE_CONCAVE))
    rows, columns, kinds, types = (
        block.rows[keep],
        block.columns[keep],
        block.kinds[keep],
        types[keep],
    )
    first, second = rows, columns
    if block.shape == "vertex-vertex":
        reflex, user = ring.reflex, ring.user_vertex
        mixed = types == int(GraspType.CONVEX_CONCAVE)
        by_user = user[rows] < user[columns]
        first = np.where(
            mixed, np.where(reflex[rows], columns, rows), np.where(by_user, rows, columns)
        )
        second = np.where(
            mixed, np.where(reflex[rows], rows, columns), np.where(by_user, columns, rows)
        )
    count = len(rows)
    witness = np.full(count, -1, dtype=np.int8)
    lo2 = np.full(count, np.nan)
    hi2 = np.full(count, np.nan)
    with_interval = rows_with_interval(kinds, types)
    if len(with_interval):
        intervals = interval_block(policy, block.shape, first[with_interval], second[with_interval])
        witness[with_interval] = intervals.witness
        lo2[with_interval] = intervals.lo2[:, 0]
        hi2[with_interval] = intervals.hi2[:, 0]
    return FloatRows([block.shape] * count, first, second, kinds, types, witness, lo2, hi2)


def _user_edge(ring: RingView, k: int) -> int:
    """The user's index of ring edge ``k`` (the ring may run against the user's order)."""
    size = len(ring.xs)
    start, end = int(ring.user_vertex[k]), int(ring.user_vertex[(k + 1) % size])
    return start if (start + 1) % size == end else end


def _ordered(ring: RingView, rows: FloatRows) -> FloatRows:
    """Ranked rows by float width (widest first), then the rest; ties by features."""
    size = len(ring.xs)
    user = np.asarray(ring.user_vertex)
    edge_user = np.array([_user_edge(ring, k) for k in range(size)], dtype=np.int64)
    shape = np.array(rows.shape)
    count = len(shape)
    keys = np.zeros((count, 6), dtype=np.int64)
    keys[:, 0], keys[:, 1] = rows.kind, rows.type
    vv, ve, ee = shape == "vertex-vertex", shape == "vertex-edge", shape == "edge-edge"
    keys[vv, 3], keys[vv, 5] = user[rows.first[vv]], user[rows.second[vv]]
    keys[ve, 3], keys[ve, 4], keys[ve, 5] = user[rows.first[ve]], 1, edge_user[rows.second[ve]]
    a, b = edge_user[rows.first[ee]], edge_user[rows.second[ee]]
    keys[ee, 2], keys[ee, 4] = 1, 1
    keys[ee, 3], keys[ee, 5] = np.minimum(a, b), np.maximum(a, b)
    with np.errstate(all="ignore"):
        width = np.sqrt(rows.hi2) - np.sqrt(rows.lo2)
    width = np.where(np.isnan(width), -np.inf, width)
    ranked = np.flatnonzero(rows.witness >= 0)
    rest = np.flatnonzero(rows.witness < 0)
    ranked = ranked[np.lexsort((*keys[ranked].T[::-1], -width[ranked]))]
    rest = rest[np.lexsort(keys[rest].T[::-1])]
    order = np.concatenate([ranked, rest]).astype(np.int64)
    return FloatRows(
        [rows.shape[i] for i in order],
        *(
            getattr(rows, name)[order]
            for name in ("first", "second", "kind", "type", "witness", "lo2", "hi2")
        ),
    )


def _point(ring: RingView, k: int) -> FloatPoint:
    return (float(ring.xs[k]), float(ring.ys[k]))


def _materialise(ring: RingView, rows: FloatRows, i: int) -> FloatGrasp:
    shape = rows.shape[i]
    first, second = int(rows.first[i]), int(rows.second[i])
    kind = _KINDS[int(rows.kind[i])]
    grasp_type = GraspType(int(rows.type[i]))
    interval = None
    if rows.witness[i] >= 0:
        interval = FloatInterval(
            float(rows.lo2[i]),
            float(rows.hi2[i]),
            _witness(ring, shape, first, second, int(rows.witness[i])),
        )
    xs, ys, user = ring.xs, ring.ys, ring.user_vertex
    if shape == "vertex-vertex":
        w = difference(xs, ys, second, first)
        return FloatGrasp(
            grasp_type,
            kind,
            (VertexFeature(int(user[first])), VertexFeature(int(user[second]))),
            (_point(ring, first), _point(ring, second)),
            None,
            float(value(dot_form(w, w))),
            interval,
        )
    if shape == "vertex-edge":
        return _vertex_edge(ring, first, second, kind, grasp_type, interval)
    return _parallel_family(ring, first, second, kind)


def _witness(ring: RingView, shape: str, m: int, other: int, index: int) -> DStarWitness:
    endpoint, apex, through, line = candidate_plan(len(ring.xs), shape, m, other)[index]
    user = ring.user_vertex
    if apex >= 0:
        # The twin's branch at the witness: apex when the projection is not positive.
        w = difference(ring.xs, ring.ys, endpoint, apex)
        u = difference(ring.xs, ring.ys, through, apex)
        at_apex = float(value(dot_form(w, u))) <= 0
        return DStarWitness(
            int(user[endpoint]),
            (int(user[apex]), int(user[through])),
            None,
            "apex" if at_apex else "perpendicular",
        )
    return DStarWitness(int(user[endpoint]), None, _user_edge(ring, line), "perpendicular")


def _vertex_edge(
    ring: RingView,
    m: int,
    j: int,
    kind: GraspKind,
    grasp_type: GraspType,
    interval: FloatInterval | None,
) -> FloatGrasp:
    size, xs, ys = len(ring.xs), ring.xs, ring.ys
    b = (j + 1) % size
    d = edge_direction(xs, ys, j, b)
    along = float(value(dot_form(difference(xs, ys, m, j), d)))
    length2 = float(value(dot_form(d, d)))
    t = along / length2
    foot = (float(xs[j] + t * (xs[b] - xs[j])), float(ys[j] + t * (ys[b] - ys[j])))
    side = float(value(cross_form(d, difference(xs, ys, m, j))))
    user_edge = _user_edge(ring, j)
    return FloatGrasp(
        grasp_type,
        kind,
        (VertexFeature(int(ring.user_vertex[m])), EdgeFeature(user_edge, (user_edge,))),
        (_point(ring, m), foot),
        None,
        side * side / length2,
        interval,
    )


def _parallel_family(ring: RingView, a: int, b: int, kind: GraspKind) -> FloatGrasp:
    size, xs, ys = len(ring.xs), ring.xs, ring.ys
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
        EdgeFeature(_user_edge(ring, a), (_user_edge(ring, a),)),
        EdgeFeature(_user_edge(ring, b), (_user_edge(ring, b),)),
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
