"""The table writer gives the document writer's bytes: JSON and text, on every example and
on random polygons of every kind of coordinate (integers small and huge, decimals,
fractions, merged collinear vertices), every stretching choice and type filter."""

from __future__ import annotations

import io
from fractions import Fraction

import pytest
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

from exactcap import Polygon, analyse
from exactcap.inputs.polygon_files import load_polygon
from exactcap.reports.formatting import dumps
from exactcap.reports.grasps import analysis_document, write_analysis_json
from exactcap.strategies import (
    collinear_decimal_polygons,
    notched_rectangles,
    scaled_polygons,
    simple_polygons,
    star_polygons,
)
from tests.helpers import ROOT

EXAMPLES = sorted(
    p for p in (ROOT / "examples").rglob("*.json") if not p.name.endswith(".grasps.json")
)


def both(polygon: Polygon, stretching: str = "all", types: object = None) -> tuple[str, str]:
    analysis = analyse(polygon, include_stretching=stretching, types=types)  # type: ignore[arg-type]
    stream = io.StringIO()
    write_analysis_json(analysis, stream.write)
    return stream.getvalue(), dumps(analysis_document(analysis))


@pytest.mark.parametrize("path", EXAMPLES, ids=lambda p: p.name)
@pytest.mark.parametrize("stretching", ["immobilizing", "all", "none"])
def test_examples(path: object, stretching: str) -> None:
    try:
        polygon = load_polygon(path)  # type: ignore[arg-type]
    except Exception:
        polygon = load_polygon(path, merge_collinear=True)  # type: ignore[arg-type]
    fast, reference = both(polygon, stretching)
    assert fast == reference


def test_merged_chains_and_families_go_through_the_fallback() -> None:
    """Edges of merged chains and type-3 families are written by the document writer."""
    vertices = [(0, 0), (3, 0), (6, 0), (6, 4), (4, 4), (3, 2), (2, 4), (0, 4)]
    polygon = Polygon(vertices, merge_collinear=True)
    fast, reference = both(polygon)
    assert fast == reference and '"merged_edges"' in fast and '"family"' in fast


def test_an_empty_analysis() -> None:
    fast, reference = both(Polygon([(0, 0), (4, 0), (0, 3)]), "none", {1, 2})
    assert fast == reference and '"grasps": []' in fast


polygons = st.one_of(
    star_polygons(max_vertices=16),
    simple_polygons(),
    notched_rectangles(),
    collinear_decimal_polygons(),
    scaled_polygons(),
    star_polygons(max_vertices=10).map(
        lambda vs: [(x * 2**40 + 1, y * 2**40) for x, y in vs]  # beyond the int64 fast path
    ),
    star_polygons(max_vertices=10).map(lambda vs: [(x / 7, y / 3) for x, y in vs]),
)


@settings(max_examples=150, deadline=None, suppress_health_check=list(HealthCheck))
@given(polygons, st.sampled_from(["immobilizing", "all", "none"]))
def test_random_polygons(vertices: list[tuple[Fraction, Fraction]], stretching: str) -> None:
    fast, reference = both(Polygon(vertices), stretching)
    assert fast == reference


def reference_report_rows(polygon: Polygon, stretching: str) -> tuple[list[list[str]], ...]:
    """The text tables' cells built from exact grasp objects (the writer before the table
    writer), as an independent path."""
    from exactcap.arithmetic.radicals import nearest_float_sqrt
    from exactcap.arithmetic.rationals import format_point, format_rational
    from exactcap.grasps.model import features_label
    from exactcap.reports.formatting import short_float

    analysis = analyse(polygon, include_stretching=stretching)  # type: ignore[arg-type]

    def where(grasp: object) -> str:
        fingers, family = grasp.fingers, grasp.family  # type: ignore[attr-defined]
        if fingers is not None:
            return ", ".join(format_point(*finger) for finger in fingers)
        return " | ".join(
            f"{format_point(*segment[0])}-{format_point(*segment[1])}" for segment in family
        )

    ranked = [
        [str(rank), str(int(g.type)), features_label(g.features), where(g),
         short_float(g.interval.lo), short_float(g.interval.hi), short_float(g.interval.width),
         format_rational(g.interval.lo_squared), format_rational(g.interval.hi_squared)]
        for rank, g in enumerate(analysis.ranked, start=1)
    ]  # fmt: skip
    others = [
        [str(int(g.type)), g.kind.value, "yes" if g.immobilizing else "no",
         features_label(g.features), where(g), short_float(nearest_float_sqrt(g.distance_squared)),
         format_rational(g.distance_squared)]
        for g in analysis.grasps if g.interval is None
    ]  # fmt: skip
    return ranked, others


@settings(max_examples=100, deadline=None, suppress_health_check=list(HealthCheck))
@given(polygons, st.sampled_from(["immobilizing", "all"]))
def test_text_cells_match_the_grasp_objects(
    vertices: list[tuple[Fraction, Fraction]], stretching: str
) -> None:
    from exactcap.reports.grasps import _text_rows

    polygon = Polygon(vertices)
    analysis = analyse(polygon, include_stretching=stretching)  # type: ignore[arg-type]
    assert _text_rows(analysis) == reference_report_rows(polygon, stretching)


def jsonl_lines(polygon: Polygon, stretching: str, types: frozenset[int]) -> list[str]:
    from exactcap.grasps.analysis import iter_tables
    from exactcap.reports.grasps import write_analysis_jsonl

    stream = io.StringIO()
    tables = iter_tables(polygon, include_stretching=stretching, types=types, chunk_rows=3)  # type: ignore[arg-type]
    write_analysis_jsonl(polygon, tables, stream.write, stretching, types)  # type: ignore[arg-type]
    return stream.getvalue().splitlines()


@settings(max_examples=80, deadline=None, suppress_health_check=list(HealthCheck))
@given(
    polygons,
    st.sampled_from(["immobilizing", "all", "none"]),
    st.sampled_from([frozenset(range(1, 7)), frozenset({1, 2}), frozenset({3, 5})]),
)
def test_json_lines_hold_the_same_grasps_and_counts(
    vertices: list[tuple[Fraction, Fraction]], stretching: str, types: frozenset[int]
) -> None:
    """Streamed in enumeration order (small chunks), the grasp lines are the documents of
    --json, one each; the header and the counts line say what --json says."""
    import json

    polygon = Polygon(vertices)
    lines = jsonl_lines(polygon, stretching, types)
    header, grasps, counts = json.loads(lines[0]), lines[1:-1], json.loads(lines[-1])
    document = json.loads(both(polygon, stretching, types)[1])
    assert header == {"exactcap": document["exactcap"], "polygon": document["polygon"],
                      "ranked": False}  # fmt: skip
    assert counts == {"counts": document["counts"]}
    expected = sorted(
        json.dumps(g, separators=(",", ":"), ensure_ascii=False) for g in document["grasps"]
    )
    assert sorted(grasps) == expected


def test_top_lists_the_first_grasps_and_counts_all() -> None:
    import json

    analysis = analyse(load_polygon(ROOT / "examples" / "flanged-bar.json"))
    full, top = io.StringIO(), io.StringIO()
    write_analysis_json(analysis, full.write)
    write_analysis_json(analysis, top.write, limit=3)
    whole, first = json.loads(full.getvalue()), json.loads(top.getvalue())
    assert first["grasps"] == whole["grasps"][:3] and first["counts"] == whole["counts"]
    none = io.StringIO()
    write_analysis_json(analysis, none.write, limit=0)
    assert json.loads(none.getvalue())["grasps"] == []


def global_both(polygon: Polygon, limit: int | None = None) -> tuple[str, str]:
    from exactcap.cages.analysis import global_results

    analysis = analyse(polygon)
    results = global_results(analysis)
    stream = io.StringIO()
    write_analysis_json(analysis, stream.write, limit, results)
    document = analysis_document(analysis, results)
    if limit is not None:
        document["grasps"] = document["grasps"][:limit]
    return stream.getvalue(), dumps(document)


@pytest.mark.parametrize("path", EXAMPLES, ids=lambda p: p.name)
def test_global_openings_on_the_examples(path: object) -> None:
    """``--global --json`` streams too: every row comes from the table, and the rows with
    openings (ranked grasps, immobilizing stretching ones) get the openings' keys from
    their own documents, before the row's closing brace."""
    try:
        polygon = load_polygon(path)  # type: ignore[arg-type]
    except Exception:
        polygon = load_polygon(path, merge_collinear=True)  # type: ignore[arg-type]
    fast, reference = global_both(polygon)
    assert fast == reference
    fast, reference = global_both(polygon, 1)
    assert fast == reference


def test_global_openings_across_blocks(monkeypatch: pytest.MonkeyPatch) -> None:
    """With blocks of 64 rows, a star's 330 ranked grasps span six blocks, and ``--top``
    cuts inside one; the dovetail's release openings are among stretching rows."""
    from benchmarks.polygons import random_star_polygon
    from exactcap.reports import table_writer

    monkeypatch.setattr(table_writer, "BLOCK_ROWS", 64)
    polygon = Polygon(random_star_polygon(90, seed=4))
    fast, reference = global_both(polygon)
    assert fast == reference and fast.count('"capture"') == 330
    for limit in (3, 64, 64 * 3 + 5):
        fast, reference = global_both(polygon, limit)
        assert fast == reference
    fast, reference = global_both(load_polygon(ROOT / "examples" / "dovetail.json"))
    assert fast == reference and '"release"' in fast
