"""Deterministic order of grasps: by capturing-interval width, decided exactly.

The squeezing grasps that have a capturing interval (types 1 and 2) come first, widest
interval first, the width ``D* - |mn| = sqrt(hi2) - sqrt(lo2)`` compared exactly
(:func:`exactcap.radicals.compare_sqrt_differences`). Equal widths are ordered by type, then
by the features' user indices. All other grasps follow, by kind (squeezing first), type and
features.

Comparing square-root differences exactly costs a few rational multiplications, so the
sort first brackets every width in a certified float enclosure
(:func:`exactcap.radicals.sqrt_difference_enclosure`), orders by it, and compares exactly
only inside clusters of overlapping enclosures: elements of different clusters are ordered
by disjoint enclosures, which is a proof. O(g log g) for g grasps, plus exact comparisons
within clusters.
"""

from __future__ import annotations

from collections.abc import Iterable
from functools import cmp_to_key

from exactcap.grasps import EdgeFeature, Feature, Grasp, GraspKind
from exactcap.intervals import CapturingInterval
from exactcap.radicals import compare_sqrt_differences, sqrt_difference_enclosure

__all__ = ["feature_key", "grasp_key", "rank_by_width", "sort_grasps"]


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


def _exactly_sorted(grasps: list[Grasp]) -> list[Grasp]:
    return sorted(grasps, key=cmp_to_key(_wider_first))


def rank_by_width(grasps: list[Grasp]) -> list[Grasp]:
    """Grasps with intervals, widest first, ties by :func:`grasp_key`; exact."""
    enclosures = []
    for grasp in grasps:
        interval = _interval(grasp)
        enclosure = sqrt_difference_enclosure(interval.hi_squared, interval.lo_squared)
        if enclosure is None:
            return _exactly_sorted(grasps)
        enclosures.append((enclosure, grasp))
    enclosures.sort(key=lambda item: -item[0][1])  # highest upper bound first
    ranked: list[Grasp] = []
    cluster: list[Grasp] = []
    cluster_low = 0.0
    for (low, high), grasp in enclosures:
        if cluster and high < cluster_low:
            ranked += _exactly_sorted(cluster) if len(cluster) > 1 else cluster
            cluster = []
        if not cluster:
            cluster_low = low
        cluster.append(grasp)
        cluster_low = min(cluster_low, low)
    ranked += _exactly_sorted(cluster) if len(cluster) > 1 else cluster
    return ranked


def sort_grasps(grasps: Iterable[Grasp]) -> list[Grasp]:
    """All grasps in exactcap's output order (see the module docstring)."""
    grasps = list(grasps)
    with_interval = [grasp for grasp in grasps if grasp.interval is not None]
    others = sorted((grasp for grasp in grasps if grasp.interval is None), key=grasp_key)
    return rank_by_width(with_interval) + others
