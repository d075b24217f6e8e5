"""Deterministic order of grasps: by capturing-interval width, decided exactly.

The squeezing grasps that have a capturing interval (types 1 and 2) come first, widest
interval first, the width ``D* - |mn| = sqrt(hi2) - sqrt(lo2)`` compared exactly
(:func:`exactcap.arithmetic.radicals.compare_sqrt_differences`). Equal widths are ordered by
type, then by the features' user indices. All other grasps follow, by kind (squeezing
first), type and features.

Comparing square-root differences exactly costs a few rational multiplications, so the
sort first brackets every width in a certified float enclosure, orders by it, and compares
exactly only inside clusters of overlapping enclosures: elements of different clusters are
ordered by disjoint enclosures, which is a proof. Two forms of the same order live here:
:func:`order_table` ranks the rows of a :class:`~exactcap.grasps.table.GraspTable` (what
:func:`exactcap.grasps.analysis.analyse` uses, vectorised), and :func:`sort_grasps` ranks
exact :class:`~exactcap.grasps.model.Grasp` objects (the reference path's order; the tests
check the two agree). O(g log g) for g grasps, plus exact comparisons within clusters.
"""

from __future__ import annotations

from collections.abc import Iterable
from fractions import Fraction
from functools import cmp_to_key

import numpy as np

from exactcap.arithmetic.radicals import (
    compare_sqrt_differences,
    nearest_float,
    sqrt_difference_enclosure,
)
from exactcap.geometry.polygon import Ring
from exactcap.grasps.intervals import CapturingInterval, squared_ends
from exactcap.grasps.model import EdgeFeature, Feature, Grasp, GraspKind
from exactcap.grasps.table import SHAPES, GraspTable

__all__ = ["feature_key", "grasp_key", "order_table", "rank_by_width", "sort_grasps"]


# -- rows of a grasp table (the analysis) ---------------------------------------------------
def _feature_keys(ring: Ring, table: GraspTable) -> np.ndarray:
    """One int64 sort key per row: ``(kind, type, f1 is an edge, f1 index, f2 is an edge,
    f2 index)`` in user indices, packed so that integer order is their lexicographic
    order (sorting one column instead of six). Two edges are keyed in index order."""
    user = np.asarray(ring.user_vertex, dtype=np.int64)
    edge_user = np.asarray([chain[0] for chain in ring.user_chain], dtype=np.int64)
    shape, first, second = table.shape, table.first, table.second
    first_edge, second_edge = shape == 2, shape >= 1
    first_index = np.where(first_edge, edge_user[first], user[first])
    second_index = np.where(second_edge, edge_user[second], user[second])
    if not all(len(chain) == 1 for chain in ring.user_chain):
        # Merged chains: the user edge holding the finger needs the exact point.
        for row in np.flatnonzero(second_edge):
            features = table.grasp(ring, int(row)).features
            if first_edge[row]:
                first_index[row] = features[0].index
            second_index[row] = features[1].index
    low = np.where(first_edge, np.minimum(first_index, second_index), first_index)
    high = np.where(first_edge, np.maximum(first_index, second_index), second_index)
    span = int(max(int(user.max(initial=0)), int(edge_user.max(initial=0)))) + 1
    # kind < 2, type < 8, flags < 2, indices < span: the packed key stays below 64 span^2,
    # inside int64 for any polygon the limits admit (span <= 10^7).
    key = table.kind.astype(np.int64) * 8 + table.type
    key = (key * 2 + first_edge) * span + low
    packed: np.ndarray = (key * 2 + second_edge) * span + high
    return packed


def order_table(ring: Ring, table: GraspTable) -> tuple[GraspTable, int]:
    """The table in output order, and how many rows are ranked (they come first).

    Ranked rows (those with an interval) by exact width, widest first, ties by the feature
    key; then the rest by key. O(g log g) for g rows, plus exact work inside clusters of
    overlapping enclosures.
    """
    keys = _feature_keys(ring, table)
    ranked = np.flatnonzero(table.witness >= 0)
    rest = np.flatnonzero(table.witness < 0)
    rest = rest[np.argsort(keys[rest], kind="stable")]
    ranked = _rank(ring, table, keys, ranked)
    return table.take(np.concatenate([ranked, rest]).astype(np.int64)), len(ranked)


def _width_enclosures(
    ring: Ring, table: GraspTable, rows: np.ndarray
) -> tuple[np.ndarray, np.ndarray]:
    """Float enclosures of ``sqrt(hi2) - sqrt(lo2)`` (frame units) for the given rows."""
    lo2 = table.lo2[rows]  # fancy indexing copies: the table is not written to
    hi2 = table.hi2[rows]
    scale2 = ring.frame.scale**2
    if table.exact:
        position_of = np.full(len(table), -1, dtype=np.int64)
        position_of[rows] = np.arange(len(rows))
        for row, exact in table.exact.items():
            position = position_of[row]
            if position < 0:
                continue
            for target, value in ((lo2, exact.lo_squared), (hi2, exact.hi_squared)):
                nearest = nearest_float(value * scale2)
                target[position] = (np.nextafter(nearest, -np.inf), np.nextafter(nearest, np.inf))
    with np.errstate(all="ignore"):
        low = np.nextafter(np.sqrt(np.maximum(hi2[:, 0], 0)), -np.inf) - np.nextafter(
            np.sqrt(np.maximum(lo2[:, 1], 0)), np.inf
        )
        high = np.nextafter(np.sqrt(hi2[:, 1]), np.inf) - np.nextafter(
            np.sqrt(np.maximum(lo2[:, 0], 0)), -np.inf
        )
        low = np.nextafter(low, -np.inf)
        high = np.nextafter(high, np.inf)
    bad = ~(np.isfinite(low) & np.isfinite(high))
    low[bad], high[bad] = -np.inf, np.inf
    return low, high


def _rank(ring: Ring, table: GraspTable, keys: np.ndarray, rows: np.ndarray) -> np.ndarray:
    """Rows with intervals, widest first; exact comparisons inside overlapping clusters."""
    if len(rows) == 0:
        return rows
    low, high = _width_enclosures(ring, table, rows)
    order = np.lexsort((keys[rows], -high))  # highest upper bound first
    rows, low, high = rows[order], low[order], high[order]
    running_low = np.minimum.accumulate(low)
    starts = np.flatnonzero(np.concatenate([[True], high[1:] < running_low[:-1]]))
    ends = np.concatenate([starts[1:], [len(rows)]])
    # Singleton clusters are already in their place, and so are clusters of rows with one
    # and the same exact (lo^2, hi^2) (congruent features, as in combs): they tie, and the
    # lexsort put them in key order. Only the others need exact work.
    uniform = _uniform_clusters(table, rows, starts, ends)
    multiple = (ends - starts > 1) & ~uniform
    for start, end in zip(starts[multiple], ends[multiple], strict=True):
        rows[start:end] = _exactly_sorted_rows(ring, table, keys, rows[start:end])
    return rows


def _uniform_clusters(
    table: GraspTable, rows: np.ndarray, starts: np.ndarray, ends: np.ndarray
) -> np.ndarray:
    """For each cluster, whether all its rows have the same proven-exact ``(lo^2, hi^2)``
    (looked at only for clusters of more than one row; singletons need no exact work)."""
    uniform = np.ones(len(starts), dtype=bool)
    several = np.flatnonzero(ends - starts > 1)
    if not len(several):
        return uniform
    sizes = ends[several] - starts[several]
    # The positions of the rows of those clusters, cluster after cluster.
    offsets = np.repeat(starts[several] - np.cumsum(sizes) + sizes, sizes)
    positions = offsets + np.arange(int(sizes.sum()))
    members = rows[positions]
    lo2, hi2 = table.lo2[members], table.hi2[members]
    exact_point = (lo2[:, 0] == lo2[:, 1]) & (hi2[:, 0] == hi2[:, 1])
    if table.exact:  # rows the fallback computed carry no proven float values
        exact_point &= ~np.isin(members, np.fromiter(table.exact, dtype=np.int64))
    local_starts = np.cumsum(sizes) - sizes
    first = np.repeat(local_starts, sizes)
    same = exact_point & (lo2[:, 0] == lo2[first, 0]) & (hi2[:, 0] == hi2[first, 0])
    uniform[several] = np.logical_and.reduceat(same, local_starts)
    return uniform


def _exact_pairs(
    ring: Ring, table: GraspTable, rows: np.ndarray
) -> list[tuple[Fraction, Fraction]]:
    """Exact ``(lo^2, hi^2)`` of rows, in frame units.

    Rows the exact fallback computed come from ``table.exact``; the others are computed
    from their witnesses in integers.
    """
    scale2 = ring.frame.scale**2
    pairs: list[tuple[Fraction, Fraction]] = []
    for row in (int(r) for r in rows):
        known = table.exact.get(row)
        if known is not None:
            pairs.append((known.lo_squared * scale2, known.hi_squared * scale2))
        else:
            pairs.append(
                squared_ends(
                    ring,
                    SHAPES[int(table.shape[row])],
                    int(table.first[row]),
                    int(table.second[row]),
                    int(table.witness[row]),
                )
            )
    return pairs


def _exactly_sorted_rows(
    ring: Ring, table: GraspTable, keys: np.ndarray, rows: np.ndarray
) -> list[int]:
    """A cluster of overlapping enclosures, ordered exactly: widest first, ties by key.

    Rows with the same exact ``(lo^2, hi^2)`` have the same width without any comparison
    (symmetric shapes produce many), so only distinct pairs are compared with square
    roots; rows within a pair are ordered by key. Rows whose enclosures are points (values
    the engine proved exact) are grouped in one numpy pass.
    """
    lo2, hi2 = table.lo2[rows], table.hi2[rows]
    points = (lo2[:, 0] == lo2[:, 1]) & (hi2[:, 0] == hi2[:, 1])
    for row in table.exact:
        points &= rows != row
    groups: dict[tuple[Fraction, Fraction], list[int]] = {}
    point_rows = rows[points]
    if len(point_rows):
        values = np.stack([lo2[points, 0], hi2[points, 0]], axis=1)
        distinct, inverse = np.unique(values, axis=0, return_inverse=True)
        order = np.argsort(inverse, kind="stable")
        bounds = np.searchsorted(inverse[order], np.arange(len(distinct) + 1))
        for index, (low, high) in enumerate(distinct.tolist()):
            members = point_rows[order[bounds[index] : bounds[index + 1]]].tolist()
            groups.setdefault((Fraction(low), Fraction(high)), []).extend(members)
    for row, pair in zip(
        rows[~points].tolist(), _exact_pairs(ring, table, rows[~points]), strict=True
    ):
        groups.setdefault(pair, []).append(row)

    def wider_first(a: tuple[Fraction, Fraction], b: tuple[Fraction, Fraction]) -> int:
        (lo_a, hi_a), (lo_b, hi_b) = a, b
        return compare_sqrt_differences(hi_b, lo_b, hi_a, lo_a)

    # Distinct pairs in width order; equal widths (different pairs) merge before keying.
    pairs = sorted(groups, key=cmp_to_key(wider_first))
    ordered: list[int] = []
    start = 0
    while start < len(pairs):
        end = start + 1
        while end < len(pairs) and wider_first(pairs[start], pairs[end]) == 0:
            end += 1
        tied = np.array([row for pair in pairs[start:end] for row in groups[pair]], dtype=np.int64)
        ordered += tied[np.argsort(keys[tied], kind="stable")].tolist()
        start = end
    return ordered


# -- exact grasp objects (the reference path) ------------------------------------------------
def feature_key(feature: Feature) -> tuple[int, int]:
    """Vertices before edges, then by user index."""
    return (1 if isinstance(feature, EdgeFeature) else 0, feature.index)


def grasp_key(grasp: Grasp) -> tuple[int, int, tuple[tuple[int, int], ...]]:
    """The deterministic tie-break: kind (squeezing first), type, features."""
    kind = 0 if grasp.kind is GraspKind.SQUEEZING else 1
    return (kind, int(grasp.type), tuple(feature_key(feature) for feature in grasp.features))


def _interval(grasp: Grasp) -> CapturingInterval:
    assert grasp.interval is not None
    return grasp.interval


def _wider_first(left: Grasp, right: Grasp) -> int:
    a, b = _interval(left), _interval(right)
    by_width = compare_sqrt_differences(b.hi_squared, b.lo_squared, a.hi_squared, a.lo_squared)
    if by_width:
        return by_width
    key_left, key_right = grasp_key(left), grasp_key(right)
    return (key_left > key_right) - (key_left < key_right)


def _exactly_sorted_grasps(grasps: list[Grasp]) -> list[Grasp]:
    return sorted(grasps, key=cmp_to_key(_wider_first))


def rank_by_width(grasps: list[Grasp]) -> list[Grasp]:
    """Grasps with intervals, widest first, ties by :func:`grasp_key`; exact."""
    enclosures = []
    for grasp in grasps:
        interval = _interval(grasp)
        enclosure = sqrt_difference_enclosure(interval.hi_squared, interval.lo_squared)
        if enclosure is None:
            return _exactly_sorted_grasps(grasps)
        enclosures.append((enclosure, grasp))
    enclosures.sort(key=lambda item: -item[0][1])  # highest upper bound first
    ranked: list[Grasp] = []
    cluster: list[Grasp] = []
    cluster_low = 0.0
    for (low, high), grasp in enclosures:
        if cluster and high < cluster_low:
            ranked += _exactly_sorted_grasps(cluster) if len(cluster) > 1 else cluster
            cluster = []
        if not cluster:
            cluster_low = low
        cluster.append(grasp)
        cluster_low = min(cluster_low, low)
    ranked += _exactly_sorted_grasps(cluster) if len(cluster) > 1 else cluster
    return ranked


def sort_grasps(grasps: Iterable[Grasp]) -> list[Grasp]:
    """All grasps in exactcap's output order (see the module docstring)."""
    grasps = list(grasps)
    with_interval = [grasp for grasp in grasps if grasp.interval is not None]
    others = sorted((grasp for grasp in grasps if grasp.interval is None), key=grasp_key)
    return rank_by_width(with_interval) + others
