"""Which feature pairs of a grown boundary may be grasps: certified float filters over arrays.

:mod:`exactcap.discs.grasps` tests every pair of features (corner-corner, corner-edge,
piece-piece, arc-corner) with exact square-root arithmetic. Almost all pairs fail a cone or
side test by a wide margin, so here each test is first evaluated for all pairs at once in
float64 with rigorous error bounds (:mod:`exactcap.arithmetic.float_filter`), and a pair is
dropped only when one of its strict conditions is *certainly* false. The exact test then
runs, unchanged, on the pairs kept, in the same order as the full double loop, so the result
is identical; the filter only decides what need not be computed.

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

from exactcap.arithmetic.float_filter import Enclosed, possibly_positive, possibly_zero
from exactcap.discs.grown import GrownBoundary, GrownCorner, GrownPiece
from exactcap.discs.predicates import cone

__all__ = ["FeatureFloats", "arc_corner_pairs", "piece_pairs", "type1_pairs", "type2_pairs"]

Mask = NDArray[np.bool_]
Pairs = list[tuple[int, int]]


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


def _inside(first: _Vectors, second: _Vectors, w: _Vectors) -> Mask:
    """May ``w`` be strictly inside the cone from ``first`` to ``second``?"""
    return possibly_positive(_cross(first, w)) & possibly_positive(_cross(w, second))


def _pairs(mask: Mask) -> Pairs:
    rows, columns = np.nonzero(mask)
    return list(zip(rows.tolist(), columns.tolist(), strict=True))


def type1_pairs(floats: FeatureFloats, include_stretching: bool) -> Pairs:
    """Positions ``(i, j)``, ``i < j``, in ``floats.corners`` that may form a type-1 grasp
    (squeezing, or stretching when ``include_stretching``), row by row. O(c^2)."""
    m, n = floats.point.take(_ROW), floats.point.take(_COLUMN)
    mn = n - m
    nm = -mn
    a_m, b_m = floats.cone_first.take(_ROW), floats.cone_second.take(_ROW)
    a_n, b_n = floats.cone_first.take(_COLUMN), floats.cone_second.take(_COLUMN)
    mask = _inside(a_m, b_m, mn) & _inside(a_n, b_n, nm)
    if include_stretching:
        mask |= _inside(a_m, b_m, nm) & _inside(a_n, b_n, mn)
    return _pairs(np.triu(mask, 1))


def type2_pairs(floats: FeatureFloats) -> Pairs:
    """``(corner position, piece index)`` that may form a type-2 grasp, row by row. O(c p).

    The pieces at the corner itself are left in; the caller skips them as before."""
    m = floats.point.take(_ROW)
    a, d = floats.start.take(_COLUMN), floats.direction.take(_COLUMN)
    am = m - a
    t = _dot(am, d)
    extent = _dot(floats.end.take(_COLUMN) - a, d)
    outward = -d.rotated()  # (d_y, -d_x)
    mask = (
        floats.is_edge[None, :]
        & possibly_positive(_cross(d, am))
        & possibly_positive(t)
        & possibly_positive(extent - t)
        & _inside(floats.cone_first.take(_ROW), floats.cone_second.take(_ROW), outward)
    )
    return _pairs(mask)


def _within_arcs(floats: FeatureFloats, index: Any, w: _Vectors) -> Mask:
    """May direction ``w`` from each arc's centre point strictly inside the arc?"""
    return _inside(floats.first.take(index), floats.last.take(index), w)


def piece_pairs(floats: FeatureFloats) -> Pairs:
    """Piece indices ``(i, j)``, ``i < j``, that may form a type 3, 4 or 6 equilibrium. O(p^2)."""
    arc, edge = floats.is_arc, floats.is_edge
    d_i, d_j = floats.direction.take(_ROW), floats.direction.take(_COLUMN)
    edges = (
        (edge[:, None] & edge[None, :])
        & possibly_zero(_cross(d_i, d_j))
        & possibly_positive(-_dot(d_i, d_j))
        & possibly_positive(_cross(d_i, floats.start.take(_COLUMN) - floats.start.take(_ROW)))
    )
    c_i, c_j = floats.centre.take(_ROW), floats.centre.take(_COLUMN)
    w = c_i - c_j
    arcs = (arc[:, None] & arc[None, :]) & _within_arcs(floats, _ROW, w)
    arcs &= _within_arcs(floats, _COLUMN, -w)
    # Arc i with edge j, and arc j with edge i: the same test with the roles swapped.
    arc_edge = (arc[:, None] & edge[None, :]) & _arc_edge(floats, _ROW, _COLUMN)
    edge_arc = (edge[:, None] & arc[None, :]) & _arc_edge(floats, _COLUMN, _ROW)
    return _pairs(np.triu(edges | arcs | arc_edge | edge_arc, 1))


def _arc_edge(floats: FeatureFloats, arc: Any, edge: Any) -> Mask:
    d = floats.direction.take(edge)
    start = floats.start.take(edge)
    offset = floats.centre.take(arc) - start
    t = _dot(offset, d)
    extent = _dot(floats.end.take(edge) - start, d)
    return (
        possibly_positive(_cross(d, offset))
        & possibly_positive(t)
        & possibly_positive(extent - t)
        & _within_arcs(floats, arc, d.rotated())
    )


def arc_corner_pairs(floats: FeatureFloats) -> Pairs:
    """``(arc index, corner position)`` that may form a type-5 equilibrium, row by row. O(p c)."""
    w = floats.centre.take(_ROW) - floats.point.take(_COLUMN)
    mask = (
        floats.is_arc[:, None]
        & _within_arcs(floats, _ROW, w)
        & _inside(floats.cone_first.take(_COLUMN), floats.cone_second.take(_COLUMN), w)
    )
    return _pairs(mask)
