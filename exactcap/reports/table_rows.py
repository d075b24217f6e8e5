"""The output values of a grasp table's rows, computed from its columns in integers.

:func:`exactcap.reports.grasps.analysis_document` builds an exact
:class:`~exactcap.grasps.model.Grasp` per row, then a dict: about 70 us a grasp. Here each
row's values are computed straight from the table's columns and the ring's frame integers:
exact texts reduced by one ``gcd`` each, every float rounded from its exact value by integer
square roots (:func:`~exactcap.arithmetic.radicals.nearest_float_sqrt_ratio`), or, for
vertex pairs of a small-integer frame, by IEEE's correctly rounded square root of an exact
double. Rows these do not cover (type-3 families, edges of merged chains, intervals the
engine computed exactly) are given by number, for the exact grasp objects to write;
:mod:`exactcap.reports.table_writer` lays the values out, and the tests compare the result
with the document writer byte for byte.

Complexity: O(1) integer work per row; O(n) once per ring (:class:`RingTexts`).
"""

from __future__ import annotations

import math
from collections.abc import Iterator, Sequence
from typing import Any

import numpy as np

from exactcap.arithmetic.radicals import (
    nearest_float_sqrt_difference_ratio,
    nearest_float_sqrt_ratio,
)
from exactcap.arithmetic.rationals import format_rational, integer_text
from exactcap.errors import InvariantError
from exactcap.geometry.polygon import Ring
from exactcap.grasps.intervals import candidate_entry
from exactcap.grasps.table import SHAPES, GraspTable

__all__ = ["BLOCK_ROWS", "KIND_NAMES", "RingTexts", "Row", "TableRows", "vertex_pairs"]

KIND_NAMES = ("squeezing", "stretching")
#: Rows per block: bounds the texts held at once.
BLOCK_ROWS = 4096
#: Frame coordinates below this magnitude make every vertex-pair square exact in a double.
_SMALL = 2**25

#: A row for output: ``(shape, type, kind, first, second, foot, distance_squared, distance,
#: interval)``; ``shape`` 0 (two ring vertices) or 1 (vertex ``first``, edge ``second``,
#: ``foot`` its exact texts), ``interval`` ``(hi2, hi, width, endpoint, attained, nearest)``
#: with ``attained`` ``(from, through)`` of a ray or ``(edge,)`` of a line (user indices).
Row = tuple[Any, ...]


def _ratio_text(numerator: int, denominator: int) -> str:
    """The exact text of ``numerator / denominator`` (``denominator > 0``), lowest terms."""
    divisor = math.gcd(numerator, denominator)
    if divisor != 1:
        numerator //= divisor
        denominator //= divisor
    if denominator == 1:
        return integer_text(numerator)
    return f"{integer_text(numerator)}/{integer_text(denominator)}"


class RingTexts:
    """What every row of one ring's tables shares, prepared once (O(n)).

    ``vertex_texts`` are the ring vertices' exact coordinates as texts; ``user`` and
    ``user_edge`` map ring vertices and ring edges to the user's indices (-1: a merged
    chain, which the exact grasps write); ``vectorised`` says whether vertex-pair squares
    are exact in int64 and in doubles, so that numpy may compute them a block at a time.
    """

    def __init__(self, ring: Ring) -> None:
        self.ring = ring
        scale = ring.frame.scale
        self.scale, self.scale2 = scale, scale * scale
        self.vertex_texts = [(format_rational(x), format_rational(y)) for x, y in ring.points]
        self.user = ring.user_vertex
        self.user_edge = [chain[0] if len(chain) == 1 else -1 for chain in ring.user_chain]
        self.user_array = np.array(self.user, dtype=np.int64)
        self.user_edge_array = np.array(self.user_edge, dtype=np.int64)
        largest = max(max(map(abs, ring.xs)), max(map(abs, ring.ys)))  # noqa: PLW3301
        self.vectorised = scale == 1 and largest < _SMALL
        self.xs = np.array(ring.xs if self.vectorised else [0], dtype=np.int64)
        self.ys = np.array(ring.ys if self.vectorised else [0], dtype=np.int64)


class TableRows:
    """The rows of one table, computed for output a block at a time (see the module).

    :meth:`rows_at` yields, per row asked for, its :data:`Row` or, for rows the templates
    do not cover, the row number.
    """

    def __init__(self, texts: RingTexts, table: GraspTable) -> None:
        self.texts, self.table = texts, table
        self.ring = texts.ring
        self.scale, self.scale2 = texts.scale, texts.scale2
        self.user, self.user_edge = texts.user, texts.user_edge
        self.vectorised = texts.vectorised

    def rows(self) -> Iterator[Row | int]:
        """Each row's output values, in order."""
        for block in range(0, len(self.table), BLOCK_ROWS):
            end = min(len(self.table), block + BLOCK_ROWS)
            yield from self.rows_at(block, range(end - block))

    def rows_at(self, block: int, positions: Sequence[int]) -> Iterator[Row | int]:
        """The output values of rows ``block + p`` for ``p`` in ``positions`` (ascending)."""
        table = self.table
        exact = table.exact
        index = np.asarray(positions, dtype=np.int64) + block
        columns = zip(
            index.tolist(),
            table.shape[index].tolist(),
            table.first[index].tolist(),
            table.second[index].tolist(),
            table.kind[index].tolist(),
            table.type[index].tolist(),
            table.witness[index].tolist(),
            strict=True,
        )
        for row, shape, first, second, kind, kind_type, witness in columns:
            if shape == 2 or (exact and row in exact):
                yield row
                continue
            values = self._row(shape, first, second, kind, kind_type, witness)
            yield row if values is None else values

    def _row(
        self,
        shape: int,
        first: int,
        second: int,
        kind: int,
        kind_type: int,
        witness: int,
    ) -> Row | None:
        ring, scale2 = self.ring, self.scale2
        xs, ys, size = ring.xs, ring.ys, len(ring.xs)
        foot = None
        if shape == 0:
            dx, dy = xs[second] - xs[first], ys[second] - ys[first]
            numerator, denominator = dx * dx + dy * dy, scale2
            if self.vectorised:  # an exact double: IEEE's square root is correctly rounded
                distance_squared, distance = str(numerator), math.sqrt(numerator)
            else:
                distance_squared = _ratio_text(numerator, denominator)
                distance = nearest_float_sqrt_ratio(numerator, denominator)
        else:
            if self.user_edge[second] < 0:
                return None
            ax, ay = xs[second], ys[second]
            dx, dy = xs[(second + 1) % size] - ax, ys[(second + 1) % size] - ay
            wx, wy = xs[first] - ax, ys[first] - ay
            cross = dx * wy - dy * wx
            length2 = dx * dx + dy * dy
            numerator, denominator = cross * cross, length2 * scale2
            along = wx * dx + wy * dy
            foot_denominator = length2 * self.scale
            foot = (
                _ratio_text(ax * length2 + along * dx, foot_denominator),
                _ratio_text(ay * length2 + along * dy, foot_denominator),
            )
            distance_squared = _ratio_text(numerator, denominator)
            distance = nearest_float_sqrt_ratio(numerator, denominator)
        interval = None
        if witness >= 0:
            interval = self._interval(shape, first, second, witness, numerator, denominator)
            if interval is None:
                return None
        return (
            shape,
            kind_type,
            kind,
            first,
            second,
            foot,
            distance_squared,
            distance,
            interval,
        )

    def _interval(
        self, shape: int, m: int, other: int, witness: int, lo_num: int, lo_den: int
    ) -> tuple[Any, ...] | None:
        """``(hi2, hi, width, endpoint, attained, nearest)`` of a row from its certified
        witness (paper IV-B); ``|mn|^2 = lo_num / lo_den``."""
        ring, scale2 = self.ring, self.scale2
        xs, ys, size = ring.xs, ring.ys, len(ring.xs)
        endpoint, apex, through, line = candidate_entry(size, SHAPES[shape], m, other, witness)
        if apex >= 0:
            wx, wy = xs[endpoint] - xs[apex], ys[endpoint] - ys[apex]
            ux, uy = xs[through] - xs[apex], ys[through] - ys[apex]
            if wx * ux + wy * uy <= 0:
                numerator, denominator, nearest = wx * wx + wy * wy, scale2, "apex"
            else:
                cross = ux * wy - uy * wx
                numerator = cross * cross
                denominator = (ux * ux + uy * uy) * scale2
                nearest = "perpendicular"
            attained: tuple[int, ...] = (self.user[apex], self.user[through])
        else:
            edge = self.user_edge[line]
            if edge < 0:
                return None
            ax, ay = xs[line], ys[line]
            dx, dy = xs[(line + 1) % size] - ax, ys[(line + 1) % size] - ay
            cross = dx * (ys[endpoint] - ay) - dy * (xs[endpoint] - ax)
            numerator, denominator = cross * cross, (dx * dx + dy * dy) * scale2
            nearest = "perpendicular"
            attained = (edge,)
        if numerator * lo_den <= lo_num * denominator:
            raise InvariantError(
                f"D*^2 = {numerator}/{denominator} <= |mn|^2 = {lo_num}/{lo_den}: "
                "contradicts Lemma 1 (a bug)"
            )
        return (
            _ratio_text(numerator, denominator),
            nearest_float_sqrt_ratio(numerator, denominator),
            nearest_float_sqrt_difference_ratio(numerator, denominator, lo_num, lo_den),
            self.user[endpoint],
            attained,
            nearest,
        )


def vertex_pairs(
    rows: TableRows, block: int, end: int
) -> tuple[np.ndarray, np.ndarray, np.ndarray, np.ndarray, np.ndarray] | None:
    """The plain vertex pairs (no interval) of rows ``block..end`` of a small-integer frame:
    ``(positions, firsts, seconds, squares, distances)``, distances correctly rounded (an
    exact double's IEEE square root); ``None`` when the frame is not small or none is plain."""
    if not rows.vectorised:
        return None
    table = rows.table
    plain = np.flatnonzero((table.shape[block:end] == 0) & (table.witness[block:end] < 0))
    if not len(plain):
        return None
    firsts = table.first[block:end][plain]
    seconds = table.second[block:end][plain]
    texts = rows.texts
    dx = texts.xs[seconds] - texts.xs[firsts]
    dy = texts.ys[seconds] - texts.ys[firsts]
    squares = dx * dx + dy * dy  # < 2**53: exact in int64 and in a double
    return plain, firsts, seconds, squares, np.sqrt(squares.astype(np.float64))
