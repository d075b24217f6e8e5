"""Which feature pairs of a grown boundary may be grasps: certified float filters over arrays.

:mod:`exactcap.discs.grasps` tests every pair of features (corner-corner, corner-edge,
piece-piece, arc-corner) with exact square-root arithmetic. Almost all pairs fail a cone or
side test by a wide margin, so here each test is first evaluated for all pairs at once in
float64 with rigorous error bounds (:mod:`exactcap.arithmetic.float_filter`), and a pair is
dropped only when one of its strict conditions is *certainly* false. The exact test then
runs, unchanged, on the pairs kept, in the same order as the full double loop, so the result
is identical; the filter only decides what need not be computed.

The other way round, a pair whose strict conditions are all *certainly* true (every lower
bound ``> 0``) is marked ``certain``: its exact test would pass, so the caller may skip it
(:mod:`exactcap.discs.equilibria` does, and :mod:`exactcap.discs.grasps` for the type-1
kind; the type-2 test, which also finds the foot, runs exactly). Exact ties (a zero cross
product) are never certain.

The conditions mirrored (each strict, ``> 0``, so a pair is dropped when the quantity is
certainly ``<= 0``): type 1, the four cross products of the cone tests for the squeezing
and (when asked for) the stretching orientation; type 2, the inner side, the foot inside the
edge and the foot direction in the cone; type 3, parallel (dropped when the directions'
cross product is certainly nonzero), antiparallel and facing; type 4, the centre's side, its
foot inside the edge and the normal within the arc; type 5, the direction within the arc
and the cone; type 6, the centre line within both arcs.

Complexity: O(c^2 + c p + p^2) float operations for ``c`` reflex corners and ``p`` pieces,
in numpy; the exact work is then proportional to the pairs kept.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Any

import numpy as np
from numpy.typing import NDArray

from exactcap.arithmetic.float_filter import (
    Enclosed,
    certainly_positive,
    possibly_positive,
    possibly_zero,
)
from exactcap.discs.grown import GrownBoundary, GrownCorner, GrownPiece
from exactcap.discs.predicates import cone

__all__ = [
    "FeatureFloats",
    "Kept",
    "arc_corner_pairs",
    "closed_type1_pairs",
    "piece_pairs",
    "type1_pairs",
    "type2_pairs",
]

Mask = NDArray[np.bool_]
Pairs = list[tuple[int, int]]


@dataclass(frozen=True)
class Kept:
    """The pairs a filter keeps, in row order, and for each whether it certainly passes."""

    pairs: Pairs
    certain: list[bool]


@dataclass(frozen=True)
class _Test:
    """A strict condition over a grid of pairs: where it may hold, where it certainly does."""

    possible: Mask
    certain: Mask

    @classmethod
    def exactly(cls, mask: Mask) -> _Test:
        """A condition known exactly (the pieces' kinds)."""
        return cls(mask, mask)

    def __and__(self, other: _Test) -> _Test:
        return _Test(self.possible & other.possible, self.certain & other.certain)

    def __or__(self, other: _Test) -> _Test:
        """Either condition; for conditions on disjoint sets of pairs (different kinds)."""
        return _Test(self.possible | other.possible, self.certain | other.certain)

    def upper_triangle(self) -> _Test:
        return _Test(np.triu(self.possible, 1), np.triu(self.certain, 1))

    def kept(self) -> Kept:
        rows, columns = np.nonzero(self.possible)
        certain = self.certain[rows, columns]
        return Kept(list(zip(rows.tolist(), columns.tolist(), strict=True)), certain.tolist())


def _positive(x: Enclosed) -> _Test:
    return _Test(possibly_positive(x), certainly_positive(x))


def _zero(x: Enclosed) -> _Test:
    """An exact zero is never certain in floats."""
    possible = possibly_zero(x)
    return _Test(possible, np.zeros_like(possible))


@dataclass(frozen=True)
class _Vectors:
    x: Enclosed
    y: Enclosed

    def take(self, index: Any) -> _Vectors:
        return _Vectors(self.x.take(index), self.y.take(index))

    def __sub__(self, other: _Vectors) -> _Vectors:
        return _Vectors(self.x - other.x, self.y - other.y)

    def __neg__(self) -> _Vectors:
        return _Vectors(-self.x, -self.y)

    def rotated(self) -> _Vectors:
        """The vectors turned a quarter counter-clockwise, ``(-y, x)``."""
        return _Vectors(-self.y, self.x)


def _vectors(pairs: list[tuple[Any, Any]]) -> _Vectors:
    return _Vectors(Enclosed.of(p[0] for p in pairs), Enclosed.of(p[1] for p in pairs))


def _cross(u: _Vectors, v: _Vectors) -> Enclosed:
    return u.x * v.y - u.y * v.x


def _dot(u: _Vectors, v: _Vectors) -> Enclosed:
    return u.x * v.x + u.y * v.y


_ROW = (slice(None), None)  # an array as a column, broadcast against a row
_COLUMN = (None, slice(None))


@dataclass(frozen=True)
class FeatureFloats:
    """The boundary's reflex corners and pieces as bounded doubles, built once. O(c + p).

    Every vector is computed exactly and rounded once (so its bound is half an ulp).
    ``first``/``last`` (arc ends minus centre), ``centre`` and ``direction`` hold zeros for
    the pieces they do not apply to; masks by kind keep those pairs out.
    """

    corners: list[GrownCorner]
    point: _Vectors
    cone_first: _Vectors
    cone_second: _Vectors
    is_arc: Mask
    is_edge: Mask
    start: _Vectors
    end: _Vectors
    centre: _Vectors
    direction: _Vectors
    first: _Vectors
    last: _Vectors

    @classmethod
    def of(cls, boundary: GrownBoundary) -> FeatureFloats:
        """The arrays of ``boundary`` (any exact tower)."""
        pieces = boundary.pieces
        corners = [c for c in boundary.corners if c.reflex]
        cones = [cone(boundary, c) for c in corners]
        zero = (0, 0)
        centres = [p.centre if p.centre is not None else zero for p in pieces]
        return cls(
            corners,
            _vectors([c.point for c in corners]),
            _vectors([a for a, _ in cones]),
            _vectors([b for _, b in cones]),
            np.array([p.kind == "arc" for p in pieces], dtype=bool),
            np.array([p.kind == "edge" for p in pieces], dtype=bool),
            _vectors([p.start for p in pieces]),
            _vectors([p.end for p in pieces]),
            _vectors(centres),
            _vectors([p.direction if p.direction is not None else zero for p in pieces]),
            _vectors([_from_centre(p, p.start) for p in pieces]),
            _vectors([_from_centre(p, p.end) for p in pieces]),
        )


def _from_centre(piece: GrownPiece, point: tuple[Any, Any]) -> tuple[Any, Any]:
    """``point - centre`` for an arc, exactly; zeros for an offset edge."""
    if piece.centre is None:
        return (0, 0)
    return (point[0] - piece.centre[0], point[1] - piece.centre[1])


def _inside(first: _Vectors, second: _Vectors, w: _Vectors) -> _Test:
    """Is ``w`` strictly inside the cone from ``first`` to ``second``?"""
    return _positive(_cross(first, w)) & _positive(_cross(w, second))


def type1_pairs(floats: FeatureFloats, include_stretching: bool) -> tuple[Pairs, list[str | None]]:
    """Positions ``(i, j)``, ``i < j``, in ``floats.corners`` that may form a type-1 grasp
    (squeezing, or stretching when ``include_stretching``), row by row, each with the kind it
    certainly has (None when the exact test must tell). O(c^2).

    At most one kind holds: a reflex corner's cone spans under half a turn, so it cannot
    hold both ``mn`` and ``-mn`` strictly inside."""
    m, n = floats.point.take(_ROW), floats.point.take(_COLUMN)
    mn = n - m
    nm = -mn
    a_m, b_m = floats.cone_first.take(_ROW), floats.cone_second.take(_ROW)
    a_n, b_n = floats.cone_first.take(_COLUMN), floats.cone_second.take(_COLUMN)
    squeezing = (_inside(a_m, b_m, mn) & _inside(a_n, b_n, nm)).upper_triangle()
    kept = squeezing
    if include_stretching:
        stretching = (_inside(a_m, b_m, nm) & _inside(a_n, b_n, mn)).upper_triangle()
        kept = squeezing | stretching
    rows, columns = np.nonzero(kept.possible)
    sure_squeezing = squeezing.certain[rows, columns].tolist()
    sure_stretching = (
        stretching.certain[rows, columns].tolist() if include_stretching else [False] * len(rows)
    )
    kinds: list[str | None] = [
        "squeezing" if a else "stretching" if b else None
        for a, b in zip(sure_squeezing, sure_stretching, strict=True)
    ]
    return list(zip(rows.tolist(), columns.tolist(), strict=True)), kinds


def closed_type1_pairs(floats: FeatureFloats) -> Pairs:
    """Positions ``(i, j)``, ``i < j``, of corner pairs that may pass the squeezing type-1
    cone tests with *closed* cones and fail the strict ones: each of the four cross products
    possibly ``>= 0`` and one possibly 0 (a direction on a cone's edge). Row by row. O(c^2).

    The convergence bracket's candidate minima (:mod:`exactcap.cages.disc_minima`) need
    these; an exact zero is never certain, so every such pair is kept for the exact test."""
    m, n = floats.point.take(_ROW), floats.point.take(_COLUMN)
    mn = n - m
    crosses = [
        _cross(floats.cone_first.take(_ROW), mn),
        _cross(mn, floats.cone_second.take(_ROW)),
        _cross(floats.cone_first.take(_COLUMN), -mn),
        _cross(-mn, floats.cone_second.take(_COLUMN)),
    ]
    nonnegative = np.logical_and.reduce([possibly_positive(x) | possibly_zero(x) for x in crosses])
    edge = np.logical_or.reduce([possibly_zero(x) for x in crosses])
    rows, columns = np.nonzero(np.triu(nonnegative & edge, 1))
    return list(zip(rows.tolist(), columns.tolist(), strict=True))


def type2_pairs(floats: FeatureFloats) -> Pairs:
    """``(corner position, piece index)`` that may form a type-2 grasp, row by row. O(c p).

    The pieces at the corner itself are left in; the caller skips them as before."""
    m = floats.point.take(_ROW)
    a, d = floats.start.take(_COLUMN), floats.direction.take(_COLUMN)
    am = m - a
    t = _dot(am, d)
    extent = _dot(floats.end.take(_COLUMN) - a, d)
    outward = -d.rotated()  # (d_y, -d_x)
    test = (
        _Test.exactly(np.broadcast_to(floats.is_edge[None, :], t.value.shape))
        & _positive(_cross(d, am))
        & _positive(t)
        & _positive(extent - t)
        & _inside(floats.cone_first.take(_ROW), floats.cone_second.take(_ROW), outward)
    )
    return test.kept().pairs


def _within_arcs(floats: FeatureFloats, index: Any, w: _Vectors) -> _Test:
    """Does direction ``w`` from each arc's centre point strictly into the arc?"""
    return _inside(floats.first.take(index), floats.last.take(index), w)


def piece_pairs(floats: FeatureFloats) -> Kept:
    """Piece indices ``(i, j)``, ``i < j``, that may form a type 3, 4 or 6 equilibrium, and
    which certainly do (never type 3: parallel is an exact zero). O(p^2)."""
    arc, edge = floats.is_arc, floats.is_edge
    d_i, d_j = floats.direction.take(_ROW), floats.direction.take(_COLUMN)
    edges = (
        _Test.exactly(edge[:, None] & edge[None, :])
        & _zero(_cross(d_i, d_j))
        & _positive(-_dot(d_i, d_j))
        & _positive(_cross(d_i, floats.start.take(_COLUMN) - floats.start.take(_ROW)))
    )
    c_i, c_j = floats.centre.take(_ROW), floats.centre.take(_COLUMN)
    w = c_i - c_j
    arcs = _Test.exactly(arc[:, None] & arc[None, :]) & _within_arcs(floats, _ROW, w)
    arcs = arcs & _within_arcs(floats, _COLUMN, -w)
    # Arc i with edge j, and arc j with edge i: the same test with the roles swapped.
    arc_edge = _Test.exactly(arc[:, None] & edge[None, :]) & _arc_edge(floats, _ROW, _COLUMN)
    edge_arc = _Test.exactly(edge[:, None] & arc[None, :]) & _arc_edge(floats, _COLUMN, _ROW)
    return (edges | arcs | arc_edge | edge_arc).upper_triangle().kept()


def _arc_edge(floats: FeatureFloats, arc: Any, edge: Any) -> _Test:
    d = floats.direction.take(edge)
    start = floats.start.take(edge)
    offset = floats.centre.take(arc) - start
    t = _dot(offset, d)
    extent = _dot(floats.end.take(edge) - start, d)
    return (
        _positive(_cross(d, offset))
        & _positive(t)
        & _positive(extent - t)
        & _within_arcs(floats, arc, d.rotated())
    )


def arc_corner_pairs(floats: FeatureFloats) -> Kept:
    """``(arc index, corner position)`` that may form a type-5 equilibrium, row by row, and
    which certainly do. O(p c)."""
    w = floats.centre.take(_ROW) - floats.point.take(_COLUMN)
    test = (
        _Test.exactly(np.broadcast_to(floats.is_arc[:, None], w.x.value.shape))
        & _within_arcs(floats, _ROW, w)
        & _inside(floats.cone_first.take(_COLUMN), floats.cone_second.take(_COLUMN), w)
    )
    return test.kept()
