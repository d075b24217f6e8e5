"""A block's values computed by columns equal the one-row integer path, row for row, and
the columns cover nearly every row they are meant for (else the writer would silently
fall back to the slow path)."""

from __future__ import annotations

from fractions import Fraction

import numpy as np
from hypothesis import HealthCheck, given, settings

from benchmarks.polygons import random_star_polygon
from exactcap import Polygon, analyse
from exactcap.arithmetic.rounded_roots import EXTENDED
from exactcap.reports.table_columns import computed_rows
from exactcap.reports.table_rows import BLOCK_ROWS, RingTexts, TableRows
from exactcap.strategies import notched_rectangles, star_polygons


def compare(polygon: Polygon) -> tuple[int, int]:
    """Assert both paths agree; return (rows computed by columns, rows meant for them)."""
    polygon = polygon if isinstance(polygon, Polygon) else Polygon(polygon)
    table = analyse(polygon).table
    rows = TableRows(RingTexts(polygon.ring), table)
    computed = 0
    for block in range(0, len(table), BLOCK_ROWS):
        end = min(len(table), block + BLOCK_ROWS)
        positions, values = computed_rows(rows, block, end)
        assert len(set(positions)) == len(positions) == len(values)
        pairs = sorted(zip(positions, values, strict=True))
        ascending = [position for position, _ in pairs]
        assert [value for _, value in pairs] == list(rows.rows_at(block, ascending))
        computed += len(positions)
    meant = int(np.count_nonzero((table.witness >= 0) | (table.shape == 1)))
    return computed, meant


def test_a_random_star_is_computed_by_columns() -> None:
    """Every row meant for the columns stays there: the floats the rounding test leaves
    undecided (about 1 in 100, a few percent of the rows) are rounded exactly in place."""
    computed, meant = compare(Polygon(random_star_polygon(300, seed=5)))
    assert meant > 5000
    assert computed == meant if EXTENDED else computed == 0


@settings(max_examples=40, deadline=None, suppress_health_check=[HealthCheck.too_slow])
@given(star_polygons(max_vertices=30))
def test_random_stars(polygon: Polygon) -> None:
    compare(polygon)


@settings(max_examples=20, deadline=None)
@given(notched_rectangles())
def test_notched_rectangles(polygon: Polygon) -> None:
    compare(polygon)


def test_large_or_fractional_frames_take_the_row_path() -> None:
    """Coordinates past 2**25 or a frame scale other than 1 are not computed by columns."""
    big = Polygon([(x * 2**26, y * 2**26) for x, y in random_star_polygon(12, seed=2)])
    scaled = Polygon([(Fraction(x, 3), y) for x, y in random_star_polygon(12, seed=2)])
    for polygon in (big, scaled):
        table = analyse(polygon).table
        rows = TableRows(RingTexts(polygon.ring), table)
        assert computed_rows(rows, 0, len(table)) == ([], [])


def test_exact_grasps_built_on_demand_leave_the_rows_to_the_columns() -> None:
    """Building grasps (``--global`` reads the ranked ones, a fallback builds its row)
    caches their intervals apart from the engine's exact rows, so the columns still
    compute those rows: before, 12,969 rows of a 600-vertex star fell back after one
    ``--global --json``."""
    polygon = Polygon(random_star_polygon(120, seed=8))
    analysis = analyse(polygon)
    table = analysis.table
    before = compare(polygon)
    ranked = list(analysis.ranked)  # builds every ranked grasp and its interval
    assert len(ranked) > 50 and all(grasp.interval is not None for grasp in ranked)
    assert table.exact == {} and len(table.built) == len(ranked)
    rows = TableRows(RingTexts(polygon.ring), table)
    computed = sum(
        len(computed_rows(rows, block, min(len(table), block + BLOCK_ROWS))[0])
        for block in range(0, len(table), BLOCK_ROWS)
    )
    assert computed == before[0] == before[1]
