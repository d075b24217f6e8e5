"""An analysis written straight from its grasp table: JSON, JSON Lines and text rows.

:func:`exactcap.reports.grasps.analysis_document` builds an exact
:class:`~exactcap.grasps.model.Grasp` per row, a dict per grasp, and lets ``json.dumps``
(whose ``indent`` turns off CPython's C encoder) walk them: about 70 us a grasp. Here each
row's values are computed from the table's columns in integers (the frame's coordinates,
reduced by one ``gcd`` each; vertex pairs of a small-integer frame a block at a time in
numpy, where a double holds every square exactly and IEEE's correctly rounded square root
is the correctly rounded distance), every other float is rounded from its exact value by
integer square roots (:func:`~exactcap.arithmetic.radicals.nearest_float_sqrt_ratio`), and
the text is laid out by fixed templates from per-vertex pieces prepared once: the same bytes
as the document writer, a microsecond or a few a grasp, in memory bounded by one block.
Rows the templates do not cover (type-3 families, edges of merged chains, intervals the
engine computed exactly) are yielded by number, for the document writer; the tests compare
both writers byte for byte.

Complexity: O(1) integer work per row, O(n) to prepare the vertices' pieces.
"""

from __future__ import annotations

import json
import math
from collections.abc import Callable, Iterator, Sequence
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
from exactcap.reports.formatting import dumps

__all__ = [
    "JsonPieces",
    "Row",
    "TableRows",
    "TextPieces",
    "json_fallback",
    "json_grasp",
    "json_lines_grasp",
    "json_texts",
    "text_blocks",
]

_KIND_NAMES = ("squeezing", "stretching")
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


class TableRows:
    """The rows of one analysis, computed for output a block at a time (see the module).

    :meth:`rows` yields, per table row in order, its :data:`Row` or, for rows the
    templates do not cover, the row number. ``user`` and ``user_edge`` map ring vertices
    and ring edges to the user's indices (-1: a merged chain, which the fallback writes).
    """

    def __init__(self, ring: Ring, table: GraspTable) -> None:
        self.ring, self.table = ring, table
        scale = ring.frame.scale
        self.scale, self.scale2 = scale, scale * scale
        self.vertex_texts = [(format_rational(x), format_rational(y)) for x, y in ring.points]
        self.user = ring.user_vertex
        self.user_edge = [chain[0] if len(chain) == 1 else -1 for chain in ring.user_chain]
        largest = max(max(map(abs, ring.xs)), max(map(abs, ring.ys)))  # noqa: PLW3301
        #: whether vertex-pair squares are exact in int64 and in doubles (numpy may do them)
        self.vectorised = scale == 1 and largest < _SMALL
        self.xs = np.array(ring.xs if self.vectorised else [0], dtype=np.int64)
        self.ys = np.array(ring.ys if self.vectorised else [0], dtype=np.int64)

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


# -- JSON (the layout of ``json.dumps(document, indent=2)`` for grasps in the list) --------
def _float_text(value: float) -> str:
    """A float as ``json.dumps`` writes it; ``null`` where exactcap's JSON has no float."""
    return repr(value) if math.isfinite(value) else "null"


_VERTEX = '        {\n          "vertex": %d\n        }'
_EDGE = '        {\n          "edge": %d\n        }'
_POINT = '        [\n          "%s",\n          "%s"\n        ]'
_GRASP = (
    '    {\n      "type": %d,\n      "kind": "%s",\n      "immobilizing": %s,\n'
    '      "features": [\n%s,\n%s\n      ],\n      "fingers": [\n%s,\n%s\n      ],\n'
    '      "distance_squared": "%s",\n      "distance": %s'
)
_INTERVAL = (
    ',\n      "interval": {\n        "lo_squared": "%s",\n        "hi_squared": "%s",\n'
    '        "lo": %s,\n        "hi": %s,\n        "width": %s,\n        "attained": {\n'
    '          "endpoint": {\n            "vertex": %d\n          },\n%s'
    '          "nearest": "%s"\n        }\n      }\n    }'
)
_RAY = (
    '          "ray": {\n            "from": {\n              "vertex": %d\n            },\n'
    '            "through": {\n              "vertex": %d\n            }\n          },\n'
)
_LINE = '          "line": {\n            "edge": %d\n          },\n'


_HEAD = (
    '    {\n      "type": %d,\n      "kind": "%s",\n      "immobilizing": %s,\n'
    '      "features": [\n'
)
_PLAIN_PAIR = (
    '%s%s,\n%s\n      ],\n      "fingers": [\n%s,\n%s\n      ],\n'
    '      "distance_squared": "%s",\n      "distance": %s\n    }'
)


class JsonPieces:
    """Per-vertex and per-edge JSON texts of one ring, prepared once (O(n))."""

    def __init__(self, rows: TableRows) -> None:
        self.vertex = [_VERTEX % user for user in rows.user]
        self.edge = [_EDGE % edge for edge in rows.user_edge]
        self.point = [_POINT % texts for texts in rows.vertex_texts]
        self.vertex_array = np.array(self.vertex, dtype=object)
        self.point_array = np.array(self.point, dtype=object)
        self.head = {
            (kind_type, kind): _HEAD
            % (
                kind_type,
                _KIND_NAMES[kind],
                "true" if kind_type == 1 or (kind == 0 and kind_type == 2) else "false",
            )
            for kind_type in range(1, 7)
            for kind in (0, 1)
        }


def json_texts(
    rows: TableRows, pieces: JsonPieces, fallback: Callable[[int], str]
) -> Iterator[list[str]]:
    """The grasps' JSON texts a block at a time, in row order. Plain vertex pairs (no
    interval) of a small-integer frame are laid out for the whole block at once; other
    rows through :func:`json_grasp`; rows the templates do not cover by ``fallback(row)``."""
    table = rows.table
    for block in range(0, len(table), BLOCK_ROWS):
        end = min(len(table), block + BLOCK_ROWS)
        texts: list[str | None] = [None] * (end - block)
        if rows.vectorised:
            shapes, witness = table.shape[block:end], table.witness[block:end]
            plain = np.flatnonzero((shapes == 0) & (witness < 0))
            if len(plain):
                firsts = table.first[block:end][plain]
                seconds = table.second[block:end][plain]
                dx = rows.xs[seconds] - rows.xs[firsts]
                dy = rows.ys[seconds] - rows.ys[firsts]
                squares = dx * dx + dy * dy  # < 2**53: exact in int64 and in a double
                distances = np.sqrt(squares.astype(np.float64))  # IEEE: correctly rounded
                heads = [
                    pieces.head[key]
                    for key in zip(
                        table.type[block:end][plain].tolist(),
                        table.kind[block:end][plain].tolist(),
                        strict=True,
                    )
                ]
                laid_out = [
                    _PLAIN_PAIR % values
                    for values in zip(
                        heads,
                        pieces.vertex_array[firsts].tolist(),
                        pieces.vertex_array[seconds].tolist(),
                        pieces.point_array[firsts].tolist(),
                        pieces.point_array[seconds].tolist(),
                        map(str, squares.tolist()),
                        map(repr, distances.tolist()),
                        strict=True,
                    )
                ]
                for position, text in zip(plain.tolist(), laid_out, strict=True):
                    texts[position] = text
        missing = [position for position, text in enumerate(texts) if text is None]
        for position, row in zip(missing, rows.rows_at(block, missing), strict=True):
            texts[position] = fallback(row) if isinstance(row, int) else json_grasp(row, pieces)
        yield texts  # type: ignore[misc]


def json_grasp(row: Row, pieces: JsonPieces) -> str:
    """One grasp as it stands in the ``"grasps"`` list of ``analyse --json``."""
    shape, kind_type, kind, first, second, foot, distance_squared, distance, interval = row
    if shape == 0:
        features = (pieces.vertex[first], pieces.vertex[second])
        fingers = (pieces.point[first], pieces.point[second])
    else:
        features = (pieces.vertex[first], pieces.edge[second])
        fingers = (pieces.point[first], _POINT % foot)
    immobilizing = "true" if kind_type == 1 or (kind == 0 and kind_type == 2) else "false"
    distance_text = repr(distance) if math.isfinite(distance) else "null"
    text = _GRASP % (
        kind_type, _KIND_NAMES[kind], immobilizing, *features, *fingers, distance_squared,
        distance_text,
    )  # fmt: skip
    if interval is None:
        return text + "\n    }"
    hi2, hi, width, endpoint, attained, nearest = interval
    where = _RAY % attained if len(attained) == 2 else _LINE % attained
    return text + _INTERVAL % (
        distance_squared, hi2, distance_text, _float_text(hi), _float_text(width), endpoint,
        where, nearest,
    )  # fmt: skip


def json_fallback(document: dict[str, Any]) -> str:
    """A grasp document the templates do not cover, laid out as in the list."""
    return "    " + dumps(document).rstrip("\n").replace("\n", "\n    ")


def json_lines_grasp(document: dict[str, Any]) -> str:
    """One grasp document as a line of JSON Lines."""
    return json.dumps(document, ensure_ascii=False, allow_nan=False, separators=(",", ":"))


# -- text (the cells of the report's tables) -----------------------------------------------
class TextPieces:
    """Per-vertex text of one ring for the report's cells, prepared once (O(n))."""

    def __init__(self, rows: TableRows) -> None:
        self.label = np.array([f"v{user}" for user in rows.user], dtype=object)
        self.point = np.array([f"({x}, {y})" for x, y in rows.vertex_texts], dtype=object)
        self.head = {
            (kind_type, kind): (
                str(kind_type),
                _KIND_NAMES[kind],
                "yes" if kind_type == 1 or (kind == 0 and kind_type == 2) else "no",
            )
            for kind_type in range(1, 7)
            for kind in (0, 1)
        }


def text_blocks(
    rows: TableRows, pieces: TextPieces
) -> Iterator[tuple[int, list[list[str] | None]]]:
    """``(first row, cells)`` a block at a time: the other-grasps cells of the plain vertex
    pairs of a small-integer frame, laid out for the whole block; ``None`` where the row is
    left to :meth:`TableRows.rows_at`."""
    table = rows.table
    for block in range(0, len(table), BLOCK_ROWS):
        end = min(len(table), block + BLOCK_ROWS)
        cells: list[list[str] | None] = [None] * (end - block)
        if rows.vectorised:
            shapes, witness = table.shape[block:end], table.witness[block:end]
            plain = np.flatnonzero((shapes == 0) & (witness < 0))
            if len(plain):
                firsts = table.first[block:end][plain]
                seconds = table.second[block:end][plain]
                dx = rows.xs[seconds] - rows.xs[firsts]
                dy = rows.ys[seconds] - rows.ys[firsts]
                squares = dx * dx + dy * dy  # < 2**53: exact in int64 and in a double
                distances = np.sqrt(squares.astype(np.float64))  # IEEE: correctly rounded
                keys = zip(
                    table.type[block:end][plain].tolist(),
                    table.kind[block:end][plain].tolist(),
                    strict=True,
                )
                laid_out = [
                    [*pieces.head[key], f"{a}, {b}", f"{p}, {q}", f"{d:.10g}", str(square)]
                    for key, a, b, p, q, d, square in zip(
                        keys,
                        pieces.label[firsts].tolist(),
                        pieces.label[seconds].tolist(),
                        pieces.point[firsts].tolist(),
                        pieces.point[seconds].tolist(),
                        distances.tolist(),
                        squares.tolist(),
                        strict=True,
                    )
                ]
                for position, row_cells in zip(plain.tolist(), laid_out, strict=True):
                    cells[position] = row_cells
        yield block, cells
