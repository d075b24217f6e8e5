"""Enumeration of every strict two-finger equilibrium grasp of a polygon (point fingers).

The search tests every vertex pair, every vertex against every non-incident edge, and
every pair of antiparallel edges (found by hashing directions): O(n**2) predicate calls,
each O(1) integer operations, plus O(1) exact constructions per grasp found. This is the
unfiltered reference path; :func:`exactcap.grasps.analysis.analyse` reaches the same grasps
through the vectorised, filtered engine (:mod:`exactcap.grasps.enumeration`), and the
tests compare the two. The grasp types are those of :mod:`exactcap.grasps.model`.
"""

from __future__ import annotations

import math
from collections import defaultdict
from collections.abc import Iterator

from exactcap.geometry.polygon import Polygon, Ring
from exactcap.grasps.construction import (
    parallel_family,
    vertex_edge_grasp,
    vertex_pair_order,
    vertex_vertex_grasp,
)
from exactcap.grasps.equilibrium import (
    GraspKind,
    edge_edge_equilibrium,
    vertex_edge_equilibrium,
    vertex_vertex_equilibrium,
)
from exactcap.grasps.intervals import type1_interval, type2_interval
from exactcap.grasps.model import Grasp, GraspType, StretchingChoice

__all__ = ["find_grasps"]


def find_grasps(
    polygon: Polygon, *, include_stretching: StretchingChoice = "immobilizing"
) -> list[Grasp]:
    """Every strict equilibrium grasp of ``polygon``, in no particular order.

    All squeezing grasps of types 1 to 6 are returned. ``include_stretching`` selects the
    stretching ones: ``"immobilizing"`` (type 1 only, the default), ``"all"`` or ``"none"``.
    O(n**2) time; see the module docstring.
    """
    if include_stretching not in ("immobilizing", "all", "none"):
        raise ValueError(
            "include_stretching must be 'immobilizing', 'all' or 'none', "
            f"not {include_stretching!r}"
        )
    ring = polygon.ring
    found = list(_vertex_vertex_grasps(ring))
    found += _vertex_edge_grasps(ring)
    found += _edge_edge_grasps(ring)

    def wanted(grasp: Grasp) -> bool:
        if grasp.kind is GraspKind.SQUEEZING or include_stretching == "all":
            return True
        return include_stretching == "immobilizing" and grasp.immobilizing

    return [grasp for grasp in found if wanted(grasp)]


def _vertex_vertex_grasps(ring: Ring) -> Iterator[Grasp]:
    size = len(ring.xs)
    for m in range(size):
        for n in range(m + 1, size):
            kind = vertex_vertex_equilibrium(ring, m, n)
            if kind is None:
                continue
            grasp_type, first, second = vertex_pair_order(ring, m, n)
            interval = None
            if grasp_type is GraspType.CONCAVE_CONCAVE and kind is GraspKind.SQUEEZING:
                interval = type1_interval(ring, first, second)
            yield vertex_vertex_grasp(ring, first, second, grasp_type, kind, interval)


def _vertex_edge_grasps(ring: Ring) -> Iterator[Grasp]:
    size = len(ring.xs)
    for m in range(size):
        for j in range(size):
            kind = vertex_edge_equilibrium(ring, m, j)
            if kind is None:
                continue
            interval = None
            if ring.reflex[m] and kind is GraspKind.SQUEEZING:
                interval = type2_interval(ring, m, j)
            yield vertex_edge_grasp(ring, m, j, kind, interval)


def _primitive_direction(dx: int, dy: int) -> tuple[int, int]:
    divisor = math.gcd(dx, dy)
    return dx // divisor, dy // divisor


def _edge_edge_grasps(ring: Ring) -> Iterator[Grasp]:
    size = len(ring.xs)
    xs, ys = ring.xs, ring.ys
    by_direction: defaultdict[tuple[int, int], list[int]] = defaultdict(list)
    for edge in range(size):
        direction = _primitive_direction(
            xs[(edge + 1) % size] - xs[edge], ys[(edge + 1) % size] - ys[edge]
        )
        by_direction[direction].append(edge)
    for (dx, dy), edges in sorted(by_direction.items()):
        for other in by_direction.get((-dx, -dy), []):
            for edge in edges:
                if edge < other:
                    kind = edge_edge_equilibrium(ring, edge, other)
                    if kind is not None:
                        yield parallel_family(ring, edge, other, kind)
