"""Reports of a point-finger analysis: the text tables and the JSON document.

Exact values are printed exactly; floats (correctly rounded from them) to 10 significant
digits in text and in full in JSON. The order is the analysis order, so the output is
deterministic. With the whole-polygon openings (``--global``) the tables and documents of
:mod:`exactcap.reports.cages` join in.
"""

from __future__ import annotations

import io
from collections.abc import Callable, Iterator
from typing import TYPE_CHECKING, Any

from exactcap._version import __version__
from exactcap.arithmetic.radicals import nearest_float_sqrt
from exactcap.arithmetic.rationals import format_point, format_rational
from exactcap.geometry.polygon import Point
from exactcap.grasps.analysis import Analysis
from exactcap.grasps.intervals import CapturingInterval
from exactcap.grasps.model import Grasp, features_label
from exactcap.reports.formatting import (
    TextTable,
    dumps,
    exact,
    feature_document,
    point_document,
    polygon_summary,
    printable,
    short_float,
)
from exactcap.reports.table_writer import (
    JsonPieces,
    TableRows,
    TextPieces,
    json_fallback,
    json_texts,
    text_blocks,
)

if TYPE_CHECKING:
    from exactcap.cages.analysis import GlobalResults

__all__ = [
    "analysis_document",
    "grasp_document",
    "render_report",
    "write_analysis_json",
    "write_report",
]


def _segment(segment: tuple[Point, Point]) -> str:
    return f"{format_point(*segment[0])}-{format_point(*segment[1])}"


def _where(grasp: Grasp) -> str:
    if grasp.fingers is not None:
        return ", ".join(format_point(*finger) for finger in grasp.fingers)
    assert grasp.family is not None
    return " | ".join(_segment(segment) for segment in grasp.family)


def _text_cells(analysis: Analysis) -> Iterator[tuple[bool, list[str]]]:
    """``(ranked, cells)`` for every row in order: the ranked table's cells or the other
    grasps' table's, from the table's columns
    (:class:`~exactcap.reports.table_writer.TableRows`; plain vertex pairs of a
    small-integer frame a block at a time); rows the templates do not cover go through
    their exact grasp."""
    table, ring = analysis.table, analysis.polygon.ring
    rows = TableRows(ring, table)
    label = [f"v{user}" for user in rows.user]
    edge_label = [f"e{edge}" for edge in rows.user_edge]
    point = [f"({x}, {y})" for x, y in rows.vertex_texts]
    pieces = TextPieces(rows)
    for block, plain in text_blocks(rows, pieces):
        missing = [position for position, cells in enumerate(plain) if cells is None]
        computed = dict(zip(missing, rows.rows_at(block, missing), strict=True))
        for position, cells in enumerate(plain):
            if cells is not None:
                yield False, cells
                continue
            row = computed[position]
            if isinstance(row, int):
                yield _grasp_cells(table.grasp(ring, row), row + 1)
                continue
            shape, kind_type, kind, first, second, foot, distance_squared, distance, interval = row
            if shape == 0:
                features = f"{label[first]}, {label[second]}"
                where = f"{point[first]}, {point[second]}"
            else:
                features = f"{label[first]}, {edge_label[second]}"
                where = f"{point[first]}, ({foot[0]}, {foot[1]})"
            if interval is not None:
                hi2, hi, width = interval[:3]
                yield True, [
                    str(block + position + 1), str(kind_type), features, where,
                    short_float(distance), short_float(hi), short_float(width),
                    distance_squared, hi2,
                ]  # fmt: skip
            else:
                immobilizing = kind_type == 1 or (kind == 0 and kind_type == 2)
                yield False, [
                    str(kind_type), ("squeezing", "stretching")[kind],
                    "yes" if immobilizing else "no", features, where, short_float(distance),
                    distance_squared,
                ]  # fmt: skip


def _grasp_cells(grasp: Grasp, rank: int) -> tuple[bool, list[str]]:
    """The cells of a row from its exact grasp (the rows the templates do not cover)."""
    interval = grasp.interval
    if interval is not None:
        return True, [
            str(rank), str(int(grasp.type)), features_label(grasp.features), _where(grasp),
            short_float(interval.lo), short_float(interval.hi), short_float(interval.width),
            format_rational(interval.lo_squared), format_rational(interval.hi_squared),
        ]  # fmt: skip
    return False, [
        str(int(grasp.type)), grasp.kind.value, "yes" if grasp.immobilizing else "no",
        features_label(grasp.features), _where(grasp),
        short_float(nearest_float_sqrt(grasp.distance_squared)),
        format_rational(grasp.distance_squared),
    ]  # fmt: skip


def _text_rows(analysis: Analysis) -> tuple[list[list[str]], list[list[str]]]:
    """The cells of the ranked table and of the other grasps' table, in order."""
    ranked: list[list[str]] = []
    others: list[list[str]] = []
    for is_ranked, cells in _text_cells(analysis):
        (ranked if is_ranked else others).append(cells)
    return ranked, others


def render_report(analysis: Analysis, global_results: GlobalResults | None = None) -> str:
    """The text report: a header line, the ranked table, the other grasps, the counts.

    With ``global_results`` a table of whole-polygon openings follows the ranked one.
    """
    text = io.StringIO()
    write_report(analysis, text.write, global_results)
    return text.getvalue()


def write_report(
    analysis: Analysis,
    write: Callable[[str], Any],
    global_results: GlobalResults | None = None,
) -> None:
    """:func:`render_report` in pieces: each table's rows are kept one string each
    (:class:`~exactcap.reports.formatting.TextTable`) until its widths are known."""
    polygon = analysis.polygon
    reflex = ", ".join(str(i) for i in polygon.reflex_vertices) or "none"
    lines = [
        f"{printable(polygon.name or 'polygon')}: {len(polygon)} vertices, "
        f"{polygon.orientation.value}, "
        f"reflex vertices: {reflex}"
    ]
    if polygon.merged_vertices:
        merged = ", ".join(str(i) for i in polygon.merged_vertices)
        lines.append(f"merged straight vertices: {merged}")
    lines.append("")
    ranked = TextTable(["#", "type", "features", "fingers", "lo", "hi", "width", "lo^2", "hi^2"])
    others = TextTable(["type", "kind", "immobilizing", "features", "fingers / family", "d", "d^2"])
    for is_ranked, cells in _text_cells(analysis):
        (ranked if is_ranked else others).add(cells)
    if len(ranked):
        lines.append("Immobilizing squeezing grasps, widest capturing interval first:")
        write("\n".join(lines) + "\n")
        _write_lines(ranked, write)
        lines = []
    else:
        lines.append("No immobilizing squeezing grasp (type 1 or 2).")
    del ranked
    if global_results is not None:
        from exactcap.reports.cages import global_table

        lines += global_table(analysis, global_results)
    if len(others):
        lines += ["", "Other equilibrium grasps:"]
        write("\n".join(lines) + "\n")
        _write_lines(others, write)
        lines = []
    lines.append("")
    for kind, by_type in analysis.counts().items():
        counts = ", ".join(f"type {int(t)}: {count}" for t, count in by_type.items())
        lines.append(f"{kind.value}: {counts}")
    write("\n".join(lines) + "\n")


def _write_lines(table: TextTable, write: Callable[[str], Any]) -> None:
    block: list[str] = []
    for line in table.lines():
        block.append(line)
        if len(block) == 4096:
            write("\n".join(block) + "\n")
            block = []
    if block:
        write("\n".join(block) + "\n")


def _interval(interval: CapturingInterval) -> dict[str, Any]:
    witness = interval.witness
    attained: dict[str, Any] = {"endpoint": {"vertex": witness.endpoint}}
    if witness.ray is not None:
        attained["ray"] = {
            "from": {"vertex": witness.ray[0]},
            "through": {"vertex": witness.ray[1]},
        }
    else:
        attained["line"] = {"edge": witness.line}
    attained["nearest"] = witness.nearest
    return {
        "lo_squared": exact(interval.lo_squared),
        "hi_squared": exact(interval.hi_squared),
        "lo": interval.lo,
        "hi": interval.hi,
        "width": interval.width,
        "attained": attained,
    }


def grasp_document(grasp: Grasp) -> dict[str, Any]:
    """One grasp as a JSON-ready dict (keys in a fixed order)."""
    document: dict[str, Any] = {
        "type": int(grasp.type),
        "kind": grasp.kind.value,
        "immobilizing": grasp.immobilizing,
        "features": [feature_document(feature) for feature in grasp.features],
        "fingers": None if grasp.fingers is None else [point_document(p) for p in grasp.fingers],
    }
    if grasp.family is not None:
        document["family"] = [[point_document(p) for p in segment] for segment in grasp.family]
    document["distance_squared"] = exact(grasp.distance_squared)
    document["distance"] = nearest_float_sqrt(grasp.distance_squared)
    if grasp.interval is not None:
        document["interval"] = _interval(grasp.interval)
    return document


def analysis_document(
    analysis: Analysis, global_results: GlobalResults | None = None
) -> dict[str, Any]:
    """The whole analysis as a JSON-ready dict: polygon summary, counts, grasps in order.

    With ``global_results`` (``analyse --global``), ranked grasps also carry ``"capture"``
    and ``"convergence"``, immobilizing stretching grasps ``"release"``: each an exact
    ``"squared"`` string, its correctly rounded ``"value"`` and a ``"bottleneck"`` finger pair.
    """
    grasps = [grasp_document(grasp) for grasp in analysis.grasps]
    if global_results is not None:
        from exactcap.reports.cages import add_openings

        add_openings(grasps, global_results, analysis.ranked)
    return {**analysis_document_header(analysis), "grasps": grasps}


def write_analysis_json(analysis: Analysis, write: Callable[[str], Any]) -> None:
    """``analyse --json`` in pieces: exactly the text of ``dumps(analysis_document(a))``,
    written from the grasp table (:mod:`exactcap.reports.table_writer`) a block of rows at
    a time, so memory holds one block. O(1) integer work a row."""
    table, ring = analysis.table, analysis.polygon.ring
    document = analysis_document_header(analysis)
    text = dumps({**document, "grasps": []})
    if not len(table):
        write(text)
        return
    cut = text.rindex("[]")
    write(text[:cut] + "[\n")
    rows = TableRows(ring, table)

    def fallback(row: int) -> str:
        return json_fallback(grasp_document(table.grasp(ring, row)))

    separator = ""
    for block in json_texts(rows, JsonPieces(rows), fallback):
        write(separator + ",\n".join(block))
        separator = ",\n"
    write("\n  ]" + text[cut + 2 :])


def analysis_document_header(analysis: Analysis) -> dict[str, Any]:
    """The document's keys before ``"grasps"``: version, polygon summary, counts."""
    return {
        "exactcap": __version__,
        "polygon": polygon_summary(analysis.polygon),
        "counts": {
            kind.value: {str(int(t)): count for t, count in by_type.items()}
            for kind, by_type in analysis.counts().items()
        },
    }
