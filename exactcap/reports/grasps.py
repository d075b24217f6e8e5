"""Reports of a point-finger analysis: the text tables and the JSON document.

Exact values are printed exactly; floats (correctly rounded from them) to 10 significant
digits in text and in full in JSON. The order is the analysis order, so the output is
deterministic. With the whole-polygon openings (``--global``) the tables and documents of
:mod:`exactcap.reports.cages` join in.
"""

from __future__ import annotations

import bisect
import io
from collections.abc import Callable, Iterable, Iterator
from typing import TYPE_CHECKING, Any

from exactcap._version import __version__
from exactcap.arithmetic.radicals import nearest_float_sqrt
from exactcap.arithmetic.rationals import format_point, format_rational
from exactcap.errors import InvariantError
from exactcap.geometry.polygon import Point, Polygon
from exactcap.grasps.analysis import Analysis, count_grasps
from exactcap.grasps.equilibrium import GraspKind
from exactcap.grasps.intervals import CapturingInterval
from exactcap.grasps.model import Grasp, GraspType, StretchingChoice, features_label
from exactcap.grasps.table import GraspTable
from exactcap.progress import task
from exactcap.reports.formatting import (
    TextTable,
    compact_dumps,
    dumps,
    exact,
    feature_document,
    point_document,
    polygon_summary,
    printable,
    short_float,
)
from exactcap.reports.table_rows import RingTexts, TableRows
from exactcap.reports.table_writer import (
    COMPACT,
    INDENTED,
    JsonPieces,
    TextPieces,
    json_texts,
    text_blocks,
)

if TYPE_CHECKING:
    from exactcap.cages.analysis import GlobalResults

__all__ = [
    "analysis_document",
    "compact_analysis",
    "grasp_document",
    "render_report",
    "write_analysis_json",
    "write_analysis_jsonl",
    "write_report",
]


def _segment(segment: tuple[Point, Point]) -> str:
    return f"{format_point(*segment[0])}-{format_point(*segment[1])}"


def _where(grasp: Grasp) -> str:
    if grasp.fingers is not None:
        return ", ".join(format_point(*finger) for finger in grasp.fingers)
    assert grasp.family is not None
    return " | ".join(_segment(segment) for segment in grasp.family)


def _text_cells(analysis: Analysis, limit: int | None = None) -> Iterator[tuple[bool, list[str]]]:
    """``(ranked, cells)`` for every row in order (:func:`~exactcap.reports.table_writer.
    text_blocks`); rows the table's values do not cover go through their exact grasp."""
    table, ring = analysis.table, analysis.polygon.ring
    texts = RingTexts(ring)

    def fallback(row: int) -> tuple[bool, list[str]]:
        return _grasp_cells(table.grasp(ring, row), row + 1)

    yield from text_blocks(TableRows(texts, table), TextPieces(texts), fallback, limit)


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
    limit: int | None = None,
) -> None:
    """:func:`render_report` in pieces: each table's rows are kept one string each
    (:class:`~exactcap.reports.formatting.TextTable`) until its widths are known. With
    ``limit``, only the first ``limit`` grasps of the output order are listed (a line
    says how many more were found); the counts are of every grasp found."""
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
    total = len(analysis.table) if limit is None else min(limit, len(analysis.table))
    with task("laying out the report (grasps)", total) as advance:
        rows: tuple[list[list[str]], list[list[str]]] = ([], [])
        for is_ranked, cells in _text_cells(analysis, limit):
            rows[is_ranked].append(cells)
            if len(rows[is_ranked]) == 4096:
                (ranked if is_ranked else others).extend(rows[is_ranked])
                advance(4096)
                rows[is_ranked].clear()
        for is_ranked in (False, True):
            (ranked if is_ranked else others).extend(rows[is_ranked])
            advance(len(rows[is_ranked]))
    if len(ranked):
        lines.append("Immobilizing squeezing grasps, widest capturing interval first:")
        write("\n".join(lines) + "\n")
        _write_lines(ranked, write)
        lines = []
    else:
        lines.append("No immobilizing squeezing grasp (type 1 or 2).")
    if global_results is not None:
        from exactcap.reports.cages import global_table

        lines += global_table(analysis, global_results)
    if len(others):
        lines += ["", "Other equilibrium grasps:"]
        write("\n".join(lines) + "\n")
        _write_lines(others, write)
        lines = []
    unlisted = len(analysis.table) - len(ranked) - len(others)
    if unlisted:
        lines += ["", f"... and {unlisted} more grasps (--top {limit})"]
    lines.append("")
    for kind, by_type in analysis.counts().items():
        counts = ", ".join(f"type {int(t)}: {count}" for t, count in by_type.items())
        lines.append(f"{kind.value}: {counts}")
    write("\n".join(lines) + "\n")


#: Rows joined into one write: some 10-60 kB of text, under glibc's 128 KiB threshold for
#: mapping memory, so each joined string (and its encoding) reuses heap memory. Whole
#: blocks of 4096 rows (2.4 MB) were mapped and faulted in afresh every time: the writer
#: took 12,700 page faults at n = 600 (``analyse --json``), 2,200 in pieces.
WRITE_ROWS = 96


def write_joined(write: Callable[[str], Any], texts: list[str], separator: str) -> None:
    """``write(separator.join(texts))`` in pieces of :data:`WRITE_ROWS` texts. O(len)."""
    for start in range(0, len(texts), WRITE_ROWS):
        if start:
            write(separator)
        write(separator.join(texts[start : start + WRITE_ROWS]))


def _write_lines(table: TextTable, write: Callable[[str], Any]) -> None:
    block: list[str] = []
    for line in table.lines():
        block.append(line)
        if len(block) == WRITE_ROWS:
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


def json_fallback(document: dict[str, Any]) -> str:
    """A grasp document the table's values do not cover, laid out as in the list."""
    return "    " + dumps(document).rstrip("\n").replace("\n", "\n    ")


def write_analysis_json(
    analysis: Analysis,
    write: Callable[[str], Any],
    limit: int | None = None,
    global_results: GlobalResults | None = None,
) -> None:
    """``analyse --json`` in pieces: exactly the text of ``dumps(analysis_document(a,
    global_results))``, written from the grasp table (:mod:`exactcap.reports.table_writer`)
    a block of rows at a time, so memory holds one block. O(1) integer work a row; ``--global``
    openings are added to a row's text from their own document. With ``limit``, the list
    holds the first ``limit`` grasps of the output order (the counts are of all)."""
    table, ring = analysis.table, analysis.polygon.ring
    document = analysis_document_header(analysis)
    text = dumps({**document, "grasps": []})
    if not len(table) or limit == 0:
        write(text)
        return
    cut = text.rindex("[]")
    write(text[:cut] + "[\n")
    texts = RingTexts(ring)

    def fallback(row: int) -> str:
        return json_fallback(grasp_document(table.grasp(ring, row)))

    rows, pieces = TableRows(texts, table), JsonPieces(texts, INDENTED)
    total = len(table) if limit is None else min(limit, len(table))
    insert_openings = _with_openings(analysis, global_results)
    with task("writing JSON (grasps)", total) as advance:
        first = 0
        for number, block in enumerate(json_texts(rows, pieces, fallback, limit)):
            insert_openings(first, block)
            if number:
                write(",\n")
            write_joined(write, block, ",\n")
            advance(len(block))
            first += len(block)
    write("\n  ]" + text[cut + 2 :])


#: How a grasp's text ends in the indented list (its closing brace).
_GRASP_END = "\n    }"


def _with_openings(
    analysis: Analysis, global_results: GlobalResults | None
) -> Callable[[int, list[str]], None]:
    """``insert(first, block)``: in a block of texts from row ``first`` on, adds the keys
    that ``--global`` gives a grasp (:func:`exactcap.reports.cages.opening_keys`) before
    each such grasp's closing brace. O(1) a row with openings, a bisection a block."""
    if global_results is None:
        return lambda first, block: None
    from exactcap.reports.cages import opening_keys, opening_rows

    ranked, results = analysis.ranked, global_results
    special = opening_rows(results)

    def rewrite(first: int, block: list[str]) -> None:
        start = bisect.bisect_left(special, first)
        for row in special[start : bisect.bisect_left(special, first + len(block))]:
            # the grasp's keys are the table's text up to its closing "\n    }"; the
            # openings' keys are their own document's lines, indented one level more
            text = block[row - first]
            if not text.endswith(_GRASP_END):
                raise InvariantError(f"grasp {row}'s JSON does not end with its brace")
            keys = dumps(opening_keys(results, ranked, row))[2:-3].replace("\n", "\n    ")
            block[row - first] = f"{text[: -len(_GRASP_END)]},\n    {keys}{_GRASP_END}"

    return rewrite


def analysis_document_header(analysis: Analysis) -> dict[str, Any]:
    """The document's keys before ``"grasps"``: version, polygon summary, counts."""
    return {
        "exactcap": __version__,
        "polygon": polygon_summary(analysis.polygon),
        "counts": _counts_document(analysis.counts()),
    }


def _counts_document(counts: dict[GraspKind, dict[GraspType, int]]) -> dict[str, Any]:
    return {
        kind.value: {str(int(t)): count for t, count in by_type.items()}
        for kind, by_type in counts.items()
    }


def compact_analysis(analysis: Analysis, limit: int | None = None) -> str:
    """The analysis document as one line (``separators=(",", ":")``, non-finite floats as
    ``null``): what a batch record holds as its ``"result"``, written from the grasp table
    (the same text as ``compact_dumps(analysis_document(a))``). O(1) integer work a row."""
    table, ring = analysis.table, analysis.polygon.ring
    text = compact_dumps({**analysis_document_header(analysis), "grasps": []})
    if not len(table) or limit == 0:
        return text
    texts = RingTexts(ring)

    def fallback(row: int) -> str:
        return compact_dumps(grasp_document(table.grasp(ring, row)))

    rows, pieces = TableRows(texts, table), JsonPieces(texts, COMPACT)
    blocks = [",".join(block) for block in json_texts(rows, pieces, fallback, limit)]
    return text[:-2] + ",".join(blocks) + "]}"


def write_analysis_jsonl(
    polygon: Polygon,
    tables: Iterable[GraspTable],
    write: Callable[[str], Any],
    include_stretching: StretchingChoice,
    types: frozenset[int],
) -> None:
    """``analyse --jsonl``: JSON Lines streamed from tables as the search yields them
    (:func:`exactcap.grasps.analysis.iter_tables`), in bounded memory: a first line with
    the version, the polygon and ``"ranked": false`` (grasps come in the order they are
    found), one line a grasp (the keys of ``--json``), and a last line with the counts."""
    header = {"exactcap": __version__, "polygon": polygon_summary(polygon), "ranked": False}
    write(compact_dumps(header) + "\n")
    ring = polygon.ring
    texts = RingTexts(ring)
    pieces = JsonPieces(texts, COMPACT)
    counts = count_grasps([], include_stretching, types)
    for table in tables:

        def fallback(row: int, table: GraspTable = table) -> str:
            return compact_dumps(grasp_document(table.grasp(ring, row)))

        for block in json_texts(TableRows(texts, table), pieces, fallback):
            write_joined(write, block, "\n")
            write("\n")
        for kind, by_type in count_grasps([table], include_stretching, types).items():
            for grasp_type, count in by_type.items():
                counts[kind][grasp_type] += count
    write(compact_dumps({"counts": _counts_document(counts)}) + "\n")
