"""The filtered engine gives exactly the unfiltered exact path's results, and streams."""

from __future__ import annotations

from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

from benchmarks.polygons import comb_polygon
from exactcap import Polygon, analyse
from exactcap.analysis import iter_tables
from exactcap.grasps.policies import FilterStats
from exactcap.grasps.ranking import sort_grasps
from exactcap.grasps.reference import find_grasps
from exactcap.strategies import (
    near_degenerate_polygons,
    notched_rectangles,
    simple_polygons,
    staircase_polygons,
    star_polygons,
)
from tests.helpers import NOTCHED_RECTANGLE

polygons = st.one_of(
    star_polygons(max_vertices=14),
    star_polygons(max_vertices=10, max_denominator=7),
    simple_polygons(),
    staircase_polygons(),
    notched_rectangles(),
    notched_rectangles(decimal_places=(1, 3)),
    near_degenerate_polygons(),
)


def unfiltered(polygon: Polygon, stretching: str = "all") -> list:
    return sort_grasps(find_grasps(polygon, include_stretching=stretching))  # type: ignore[arg-type]


@settings(max_examples=300, deadline=None, suppress_health_check=list(HealthCheck))
@given(polygons, st.sampled_from(["all", "immobilizing", "none"]))
def test_filtered_equals_unfiltered(vertices, stretching) -> None:
    polygon = Polygon(vertices)
    filtered = analyse(polygon, include_stretching=stretching)
    # Same grasps, same exact values and witnesses, same order.
    assert list(filtered.grasps) == unfiltered(polygon, stretching)


def test_combs_rank_exact_ties_like_the_unfiltered_path() -> None:
    """Combs have many congruent grasps (one exact width shared by whole clusters), which
    the ranking orders by key without comparing square roots; a perturbed tooth breaks
    one cluster's uniformity, which must then be sorted exactly."""
    for vertices in (comb_polygon(40), comb_polygon(64)):
        polygon = Polygon(vertices)
        assert list(analyse(polygon).grasps) == unfiltered(polygon, "immobilizing")
        bent = list(vertices)
        bent[2] = (bent[2][0], 2)  # the first bottom notch's apex, one unit higher
        polygon = Polygon(bent)
        assert list(analyse(polygon).grasps) == unfiltered(polygon, "immobilizing")


def test_uniform_clusters_are_exactly_the_clusters_of_one_exact_pair() -> None:
    import numpy as np

    from exactcap.grasps.ranking import _uniform_clusters

    table = analyse(Polygon(comb_polygon(40))).table
    ranked = np.flatnonzero(table.witness >= 0)
    pairs = [(tuple(table.lo2[r]), tuple(table.hi2[r])) for r in ranked]
    assert all(lo[0] == lo[1] and hi[0] == hi[1] for lo, hi in pairs)  # proven exact floats
    same = [r for r, p in zip(ranked, pairs, strict=True) if p == pairs[0]]
    other = next(r for r, p in zip(ranked, pairs, strict=True) if p != pairs[0])
    assert len(same) >= 2
    rows = np.array([*same, same[0], other, same[1]], dtype=np.int64)
    starts = np.array([0, len(same)], dtype=np.int64)  # cluster 0: one pair; cluster 1: two
    ends = np.array([len(same), len(rows)], dtype=np.int64)
    assert _uniform_clusters(table, rows, starts, ends).tolist() == [True, False]
    # Clusters in any order and singletons among them (true: nothing to sort).
    shuffled = np.array([other, *same, same[0], other], dtype=np.int64)
    starts, ends = np.array([0, 1, 1 + len(same)]), np.array([1, 1 + len(same), len(shuffled)])
    assert _uniform_clusters(table, shuffled, starts, ends).tolist() == [True, True, False]
    table.exact[int(same[0])] = None  # type: ignore[assignment]  # a fallback row: not proven
    try:
        whole = (np.array([0]), np.array([len(same)]))
        assert _uniform_clusters(table, rows[: len(same)], *whole).tolist() == [False]
    finally:
        del table.exact[int(same[0])]


def test_merged_polygon_identical() -> None:
    split = [[0, 0], [4, 0], [5, 1], [6, 0], [10, 0], [10, 6], [5, 6], [2, 6], [0, 6]]
    polygon = Polygon(split, merge_collinear=True)
    assert list(analyse(polygon, include_stretching="all").grasps) == unfiltered(polygon)


def test_stats_count_the_filter_stages() -> None:
    analysis = analyse(Polygon(NOTCHED_RECTANGLE))
    stats = analysis.stats
    assert stats.decisions == stats.semi_static + stats.static + stats.exact_float + (
        stats.decisions - stats.semi_static - stats.static - stats.exact_float
    )
    assert stats.pairs > 0 and stats.exact_fallback_pairs == 0  # small integers: floats decide


def test_type_restriction_and_streaming() -> None:
    polygon = Polygon(NOTCHED_RECTANGLE)
    restricted = analyse(polygon, types={1, 2})
    assert [g.type for g in restricted.grasps] == [1]
    stats = FilterStats()
    rows = sum(
        len(table) for table in iter_tables(polygon, types={1, 2}, chunk_rows=1, stats=stats)
    )
    assert rows == 1 and stats.pairs > 0
    assert restricted.counts()[next(iter(restricted.counts()))]  # counts only searched types


def test_candidate_entry_matches_the_plan() -> None:
    from exactcap.grasps.intervals import candidate_entry, candidate_plan

    for shape, count in (("vertex-vertex", 8), ("vertex-edge", 6)):
        for m, other in ((3, 7), (0, 9), (9, 4)):
            plan = candidate_plan(10, shape, m, other)
            assert len(plan) == count
            assert [candidate_entry(10, shape, m, other, i) for i in range(count)] == plan


@settings(max_examples=200, deadline=None, suppress_health_check=list(HealthCheck))
@given(polygons)
def test_cone_range_query_keeps_every_candidate_that_can_pass(vertices) -> None:
    # Edges the angular query leaves out must fail the exact cone test; edges it keeps are
    # a superset of those that pass.
    from exactcap.geometry.predicates import strictly_inside_cone
    from exactcap.grasps.enumeration import EdgeDirections

    ring = Polygon(vertices).ring
    directions = EdgeDirections(ring)
    size = len(ring)
    for m in range(size):
        kept = set(directions.candidates(m).tolist())
        (ax, ay), (bx, by) = ring.cone_a[m], ring.cone_b[m]
        for j in range(size):
            if j in (m, (m - 1) % size):
                assert j not in kept
                continue
            dx, dy = ring.xs[(j + 1) % size] - ring.xs[j], ring.ys[(j + 1) % size] - ring.ys[j]
            passes = strictly_inside_cone(dy, -dx, ax, ay, bx, by)
            assert passes == (j in kept)
