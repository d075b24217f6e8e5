"""How exactcap writes what it found: exact numbers, points, features, tables, JSON.

The building blocks every report shares (:mod:`exactcap.reports`): exact values as strings
(``"26"``, ``"169/4"``), floats correctly rounded from them, features as ``{"vertex": i}``
or ``{"edge": j}``, the polygon summary that opens every JSON document, aligned plain-text
tables, and :func:`dumps`, the one deterministic JSON writer (two-space indent, insertion
key order, non-finite floats as ``null``).
"""

from __future__ import annotations

import json
import math
from collections.abc import Iterator, Sequence
from fractions import Fraction
from typing import Any

from exactcap.arithmetic.rationals import format_rational
from exactcap.geometry.polygon import Point, Polygon
from exactcap.grasps.model import EdgeFeature, Feature

__all__ = [
    "TextTable",
    "dumps",
    "exact",
    "feature_document",
    "point_document",
    "polygon_summary",
    "printable",
    "short_float",
    "text_table",
]


def printable(text: str) -> str:
    """User text (a polygon's name, a claim's id, a file name) made safe for a terminal.

    Control characters (C0, DEL, C1: escape sequences, a newline, a NUL) and the Unicode
    bidirectional overrides are written as ``\\xNN``/``\\uNNNN`` escapes, so a report
    line stays one line and nothing a file holds can drive the terminal. O(len(text)).
    """
    if text.isprintable():
        return text
    return "".join(_escaped(ch) for ch in text)


def _escaped(ch: str) -> str:
    code = ord(ch)
    if ch.isprintable():
        return ch
    return f"\\x{code:02x}" if code < 0x100 else f"\\u{code:04x}"


def short_float(value: float) -> str:
    """A float as text reports print it: 10 significant digits."""
    return f"{value:.10g}"


class TextTable:
    """An aligned plain-text table built a row at a time: each row is kept as one string
    (its cells joined by a unit separator), so memory is a string a row, and the column
    widths grow as rows come. :meth:`lines` lays it out, indented by two spaces."""

    _SEPARATOR = "\x1f"

    def __init__(self, header: Sequence[str]) -> None:
        self.widths = [len(cell) for cell in header]
        self.rows = [self._SEPARATOR.join(header)]

    def add(self, cells: Sequence[str]) -> None:
        widths = self.widths
        for index, cell in enumerate(cells):
            widths[index] = max(widths[index], len(cell))
        self.rows.append(self._SEPARATOR.join(cells))

    def extend(self, rows: Sequence[Sequence[str]]) -> None:
        """:meth:`add` of many rows, a column at a time. O(cells)."""
        if not rows:
            return
        widths = self.widths
        for index, column in enumerate(zip(*rows, strict=True)):
            widths[index] = max(widths[index], max(map(len, column)))  # noqa: PLW3301
        self.rows += map(self._SEPARATOR.join, rows)

    def __len__(self) -> int:
        """The number of rows, the header not counted."""
        return len(self.rows) - 1

    def lines(self) -> Iterator[str]:
        """Each row, its cells left-aligned in their columns, trailing spaces removed."""
        template = "  " + "  ".join(f"{{:<{width}}}" for width in self.widths)
        separator = self._SEPARATOR
        for row in self.rows:
            yield template.format(*row.split(separator)).rstrip()


def text_table(header: Sequence[str], rows: Sequence[Sequence[str]]) -> list[str]:
    """Lines of an aligned plain-text table, indented by two spaces."""
    table = TextTable(header)
    for row in rows:
        table.add(row)
    return list(table.lines())


def exact(value: Fraction) -> str:
    """An exact rational as JSON writes it: ``"26"``, ``"169/4"``."""
    return format_rational(value)


def point_document(point: Point) -> list[str]:
    """An exact point as a pair of exact strings."""
    return [exact(point[0]), exact(point[1])]


def feature_document(feature: Feature) -> dict[str, Any]:
    """``{"vertex": i}`` or ``{"edge": j}`` (with ``merged_edges`` for a merged chain)."""
    if isinstance(feature, EdgeFeature):
        document: dict[str, Any] = {"edge": feature.index}
        if len(feature.chain) > 1:
            document["merged_edges"] = list(feature.chain)
        return document
    return {"vertex": feature.index}


def polygon_summary(polygon: Polygon) -> dict[str, Any]:
    """The polygon part of every JSON document: name, size, orientation, special vertices."""
    return {
        "name": polygon.name,
        "vertices": len(polygon),
        "orientation": polygon.orientation.value,
        "reflex_vertices": list(polygon.reflex_vertices),
        "merged_vertices": list(polygon.merged_vertices),
    }


def _json_safe(document: Any) -> Any:
    """Replace non-finite floats by null, recursively: JSON has no infinities, and a value
    too large for a double (say ``sqrt`` of a 700-digit square) has no float to show."""
    if isinstance(document, float):
        return document if math.isfinite(document) else None
    if isinstance(document, dict):
        return {key: _json_safe(value) for key, value in document.items()}
    if isinstance(document, list):
        return [_json_safe(value) for value in document]
    return document


def compact_dumps(document: Any) -> str:
    """Deterministic one-line JSON (no spaces, insertion key order, non-finite floats as
    ``null``), as a line of JSON Lines holds it."""
    return json.dumps(
        _json_safe(document), separators=(",", ":"), ensure_ascii=False, allow_nan=False
    )


def dumps(document: Any) -> str:
    """Deterministic JSON text (two-space indent, insertion key order, trailing newline)."""
    return json.dumps(_json_safe(document), indent=2, ensure_ascii=False, allow_nan=False) + "\n"
