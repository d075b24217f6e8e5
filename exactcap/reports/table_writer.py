"""A grasp table laid out as text: indented JSON, compact JSON and the report's cells.

The values come from :mod:`exactcap.reports.table_columns` (a block's columns at once, for
a small-integer frame) and :mod:`exactcap.reports.table_rows` (one row at a time, the rest);
here they are filled into the layouts of :mod:`exactcap.reports.json_layouts` (indented
and compact JSON) or the report's cells, from per-vertex pieces prepared once per ring.
Rows neither covers are written by ``fallback(row)`` from their exact grasp. The tests
compare every layout with the document writer byte for byte. Memory: one block of texts.
"""

from __future__ import annotations

import math
from collections.abc import Callable, Iterator

import numpy as np

from exactcap.reports.float_texts import float_reprs
from exactcap.reports.json_layouts import COMPACT, INDENTED, JsonLayout
from exactcap.reports.table_columns import ColumnGroup, computed_groups, computed_rows
from exactcap.reports.table_rows import (
    BLOCK_ROWS,
    KIND_NAMES,
    RingTexts,
    Row,
    TableRows,
    vertex_pairs,
)

__all__ = [
    "COMPACT",
    "INDENTED",
    "JsonLayout",
    "JsonPieces",
    "TextPieces",
    "json_texts",
    "text_blocks",
]


def _immobilizing(kind_type: int, kind: int) -> bool:
    return kind_type == 1 or (kind == 0 and kind_type == 2)


#: The names of the nearest point, at ``at_apex`` (False, True).
_NEAREST = np.array(["perpendicular", "apex"], dtype=object)


def _float_text(value: float) -> str:
    """A float as ``json.dumps`` writes it; ``null`` where exactcap's JSON has no float."""
    return repr(value) if math.isfinite(value) else "null"


class JsonPieces:
    """One ring's per-vertex and per-edge texts in one layout, prepared once (O(n))."""

    def __init__(self, texts: RingTexts, layout: JsonLayout) -> None:
        self.layout = layout
        self.vertex = [layout.vertex % user for user in texts.user]
        self.edge = [layout.edge % edge for edge in texts.user_edge]
        self.point = [layout.point % pair for pair in texts.vertex_texts]
        self.vertex_array = np.array(self.vertex, dtype=object)
        self.point_array = np.array(self.point, dtype=object)
        self.edge_array = np.array(self.edge, dtype=object)
        #: where ``D*`` is attained, by user vertex (rays) and user edge (lines)
        users, edges = range(max(texts.user) + 1), range(max(texts.user_edge) + 1)
        self.ray_from = np.array([layout.ray_from % user for user in users], dtype=object)
        self.ray_through = np.array([layout.ray_through % user for user in users], dtype=object)
        self.line = np.array([layout.line % edge for edge in edges] or [""], dtype=object)
        self.head = {
            (kind_type, kind): layout.head
            % (
                kind_type,
                KIND_NAMES[kind],
                "true" if _immobilizing(kind_type, kind) else "false",
            )
            for kind_type in range(1, 7)
            for kind in (0, 1)
        }
        #: ``head[t, k]`` at ``2 t + k``, for whole columns of types and kinds
        self.head_array = np.array(
            [self.head.get((code // 2, code % 2), "") for code in range(14)], dtype=object
        )


def json_texts(
    rows: TableRows, pieces: JsonPieces, fallback: Callable[[int], str], stop: int | None = None
) -> Iterator[list[str]]:
    """The grasps' JSON texts a block at a time, in row order, up to row ``stop`` (see the
    module)."""
    table, layout = rows.table, pieces.layout
    stop = len(table) if stop is None else min(stop, len(table))
    for block in range(0, stop, BLOCK_ROWS):
        end = min(stop, block + BLOCK_ROWS)
        texts = np.empty(end - block, dtype=object)
        filled = np.zeros(end - block, dtype=bool)
        pairs = vertex_pairs(rows, block, end)
        if pairs is not None:
            plain, firsts, seconds, squares, distances = pairs
            codes = 2 * table.type[block:end][plain] + table.kind[block:end][plain]
            texts[plain] = list(
                map(
                    layout.whole_pair,
                    pieces.head_array[codes].tolist(),
                    pieces.vertex_array[firsts].tolist(),
                    pieces.vertex_array[seconds].tolist(),
                    pieces.point_array[firsts].tolist(),
                    pieces.point_array[seconds].tolist(),
                    map(str, squares.tolist()),
                    float_reprs(distances),
                )
            )
            filled[plain] = True
        for group in computed_groups(rows, block, end):
            texts[group.positions] = _json_group(group, pieces)
            filled[group.positions] = True
        missing = np.flatnonzero(~filled).tolist()
        for position, row in zip(missing, rows.rows_at(block, missing), strict=True):
            texts[position] = fallback(row) if isinstance(row, int) else _json_row(row, pieces)
        yield texts.tolist()


def _json_row(row: Row, pieces: JsonPieces) -> str:
    """One grasp's JSON from its computed values."""
    layout = pieces.layout
    shape, kind_type, kind, first, second, foot, distance_squared, distance, interval = row
    if shape == 0:
        features = (pieces.vertex[first], pieces.vertex[second])
        fingers = (pieces.point[first], pieces.point[second])
    else:
        features = (pieces.vertex[first], pieces.edge[second])
        fingers = (pieces.point[first], layout.point % foot)
    distance_text = _float_text(distance)
    texts = (pieces.head[kind_type, kind], *features, *fingers, distance_squared, distance_text)
    if interval is None:
        return layout.whole_pair(*texts)
    hi2, hi, width, endpoint, attained, nearest = interval
    if len(attained) == 2:
        where = pieces.ray_from[attained[0]], pieces.ray_through[attained[1]]
    else:
        where = pieces.line[attained[0]], ""
    return layout.whole_interval(
        *texts, hi2, _float_text(hi), _float_text(width), endpoint, *where, nearest
    )


def _json_group(group: ColumnGroup, pieces: JsonPieces) -> list[str]:
    """The JSON texts of a group of computed rows (the same text as :func:`_json_row`),
    laid out a column at a time by ``map`` over the layout's functions."""
    layout = pieces.layout
    heads = pieces.head_array[2 * group.types + group.kinds].tolist()
    firsts = pieces.vertex_array[group.firsts].tolist()
    first_points = pieces.point_array[group.firsts].tolist()
    if group.feet is None:
        seconds = pieces.vertex_array[group.seconds].tolist()
        second_points = pieces.point_array[group.seconds].tolist()
    else:
        seconds = pieces.edge_array[group.seconds].tolist()
        second_points = list(map(layout.foot, *group.feet))
    lo = float_reprs(group.distances)
    columns = (heads, firsts, seconds, first_points, second_points, group.squared, lo)
    intervals = group.intervals
    if intervals is None:
        return list(map(layout.whole_pair, *columns))
    on_ray = intervals.ray_from >= 0
    where = np.where(
        on_ray,
        pieces.ray_from[np.maximum(intervals.ray_from, 0)],
        pieces.line[np.maximum(intervals.line, 0)],
    )
    where_end = np.where(on_ray, pieces.ray_through[np.maximum(intervals.ray_through, 0)], "")
    return list(
        map(
            layout.whole_interval,
            *columns,
            intervals.hi2,
            float_reprs(intervals.hi),
            float_reprs(intervals.width),
            intervals.endpoint.tolist(),
            where.tolist(),
            where_end.tolist(),
            _NEAREST[intervals.at_apex.astype(np.intp)].tolist(),
        )
    )


# -- text (the cells of the report's tables) -----------------------------------------------
class TextPieces:
    """One ring's per-vertex texts for the report's cells, prepared once (O(n))."""

    def __init__(self, texts: RingTexts) -> None:
        self.label = [f"v{user}" for user in texts.user]
        self.edge_label = [f"e{edge}" for edge in texts.user_edge]
        self.point = [f"({x}, {y})" for x, y in texts.vertex_texts]
        self.label_array = np.array(self.label, dtype=object)
        self.point_array = np.array(self.point, dtype=object)
        self.head = {
            (kind_type, kind): (
                str(kind_type),
                KIND_NAMES[kind],
                "yes" if _immobilizing(kind_type, kind) else "no",
            )
            for kind_type in range(1, 7)
            for kind in (0, 1)
        }


def text_blocks(
    rows: TableRows,
    pieces: TextPieces,
    fallback: Callable[[int], tuple[bool, list[str]]],
    stop: int | None = None,
) -> Iterator[tuple[bool, list[str]]]:
    """``(ranked, cells)`` for every row in order: the ranked table's cells (rank, type,
    features, fingers, lo, hi, width, lo^2, hi^2) or the other grasps' (type, kind,
    immobilizing, features, fingers, d, d^2); ``fallback(row)`` for the rows the values
    do not cover; up to row ``stop``."""
    table = rows.table
    stop = len(table) if stop is None else min(stop, len(table))
    for block in range(0, stop, BLOCK_ROWS):
        end = min(stop, block + BLOCK_ROWS)
        cells: list[list[str] | None] = [None] * (end - block)
        pairs = vertex_pairs(rows, block, end)
        if pairs is not None:
            plain, firsts, seconds, squares, distances = pairs
            keys = zip(
                table.type[block:end][plain].tolist(),
                table.kind[block:end][plain].tolist(),
                strict=True,
            )
            laid_out = [
                [*pieces.head[key], f"{a}, {b}", f"{p}, {q}", f"{d:.10g}", str(square)]
                for key, a, b, p, q, d, square in zip(
                    keys,
                    pieces.label_array[firsts].tolist(),
                    pieces.label_array[seconds].tolist(),
                    pieces.point_array[firsts].tolist(),
                    pieces.point_array[seconds].tolist(),
                    distances.tolist(),
                    squares.tolist(),
                    strict=True,
                )
            ]
            for position, row_cells in zip(plain.tolist(), laid_out, strict=True):
                cells[position] = row_cells
        computed: dict[int, Row | int] = dict(zip(*computed_rows(rows, block, end), strict=True))
        missing = [p for p, known in enumerate(cells) if known is None and p not in computed]
        computed.update(zip(missing, rows.rows_at(block, missing), strict=True))
        for position, known in enumerate(cells):
            if known is not None:
                yield False, known
                continue
            row = computed[position]
            number = block + position
            yield fallback(row) if isinstance(row, int) else _text_row(row, pieces, number)


def _text_row(row: Row, pieces: TextPieces, number: int) -> tuple[bool, list[str]]:
    shape, kind_type, kind, first, second, foot, distance_squared, distance, interval = row
    if shape == 0:
        features = f"{pieces.label[first]}, {pieces.label[second]}"
        where = f"{pieces.point[first]}, {pieces.point[second]}"
    else:
        features = f"{pieces.label[first]}, {pieces.edge_label[second]}"
        where = f"{pieces.point[first]}, ({foot[0]}, {foot[1]})"
    if interval is not None:
        hi2, hi, width = interval[:3]
        return True, [
            str(number + 1), str(kind_type), features, where, f"{distance:.10g}",
            f"{hi:.10g}", f"{width:.10g}", distance_squared, hi2,
        ]  # fmt: skip
    return False, [*pieces.head[kind_type, kind], features, where, f"{distance:.10g}",
                   distance_squared]  # fmt: skip
