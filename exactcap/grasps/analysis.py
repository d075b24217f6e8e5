"""The main job: every equilibrium grasp of a polygon, classified, with capturing intervals.

:func:`analyse` runs the paper's algorithm (Section V) on the vectorised, filtered engine
(:mod:`exactcap.grasps.enumeration`, with the exact policy of :mod:`exactcap.grasps.policies`):
every candidate pair is decided exactly (float filters with certified bounds, exact integers
where they cannot decide), capturing intervals (paper IV-B) are certified through their
witnesses (:mod:`exactcap.grasps.certified_intervals`), and grasps are ordered by interval
width, compared exactly wherever the certified float enclosures overlap
(:mod:`exactcap.grasps.ranking`). The result holds the grasps as a compact
:class:`~exactcap.grasps.table.GraspTable`; ``analysis.grasps`` builds the exact
:class:`~exactcap.grasps.model.Grasp` objects on demand. :func:`iter_tables` streams
the same rows, unordered, in bounded memory for very large polygons.

Cost: O(n**2) vectorised candidate tests, O(g log g) to order g grasps, exact work only for
undecided candidates and overlapping enclosures.
"""

from __future__ import annotations

from collections.abc import Iterable, Iterator
from dataclasses import dataclass, field

import numpy as np

from exactcap.geometry.polygon import Polygon
from exactcap.grasps.certified_intervals import interval_block, rows_with_interval
from exactcap.grasps.enumeration import (
    EdgeDirections,
    PairBlock,
    antiparallel_classes,
    enumerate_pairs,
    grasp_types,
    plan_for_types,
    rows_to_visit,
)
from exactcap.grasps.equilibrium import GraspKind
from exactcap.grasps.model import GraspType, StretchingChoice
from exactcap.grasps.policies import ExactPolicy, FilterStats
from exactcap.grasps.ranking import order_table
from exactcap.grasps.table import SHAPES, GraspList, GraspTable
from exactcap.progress import task

__all__ = ["Analysis", "analyse", "count_grasps", "iter_tables"]

_ALL_TYPES = frozenset(int(t) for t in GraspType)
#: Ring rows per block: bounds the engine's temporaries (intervals of one block at a time).
_CHUNK_ROWS = 64


@dataclass(frozen=True)
class Analysis:
    """The grasps of one polygon in output order: ranked squeezing types 1 and 2 first.

    ``grasps`` and ``ranked`` are sequences of exact grasps built on demand from
    ``table``; ``stats`` tells how the filtered engine decided.
    """

    polygon: Polygon
    table: GraspTable
    ranked_count: int
    include_stretching: StretchingChoice = "immobilizing"
    types: frozenset[int] = _ALL_TYPES
    stats: FilterStats = field(default_factory=FilterStats)

    @property
    def grasps(self) -> GraspList:
        """Every grasp found, in output order."""
        return GraspList(self.polygon.ring, self.table)

    @property
    def ranked(self) -> GraspList:
        """The grasps with a capturing interval (squeezing, types 1 and 2), widest first."""
        return self.grasps[: self.ranked_count]

    def counts(self) -> dict[GraspKind, dict[GraspType, int]]:
        """How many grasps of each kind and type were found, for every type searched.

        Types that were not searched (stretching types left out by ``include_stretching``,
        types left out by ``types``) are not listed rather than counted as zero.
        """
        return count_grasps([self.table], self.include_stretching, self.types)


def count_grasps(
    tables: Iterable[GraspTable], include_stretching: StretchingChoice, types: frozenset[int]
) -> dict[GraspKind, dict[GraspType, int]]:
    """The grasps of ``tables`` (one analysis, maybe streamed) by kind and type, for every
    type the search covered (see :meth:`Analysis.counts`). O(rows)."""
    searched: dict[GraspKind, tuple[GraspType, ...]] = {
        GraspKind.SQUEEZING: tuple(t for t in GraspType if int(t) in types)
    }
    if include_stretching == "all":
        searched[GraspKind.STRETCHING] = searched[GraspKind.SQUEEZING]
    elif include_stretching == "immobilizing" and 1 in types:
        searched[GraspKind.STRETCHING] = (GraspType.CONCAVE_CONCAVE,)
    result: dict[GraspKind, dict[GraspType, int]] = {
        kind: dict.fromkeys(searched[kind], 0)
        for kind in (GraspKind.SQUEEZING, GraspKind.STRETCHING)
        if kind in searched
    }
    for table in tables:
        for kind_index, kind in enumerate((GraspKind.SQUEEZING, GraspKind.STRETCHING)):
            if kind in searched:
                in_kind = table.kind == kind_index
                for t in searched[kind]:
                    result[kind][t] += int(np.count_nonzero(in_kind & (table.type == int(t))))
    return result


def _wanted(
    block: PairBlock, types: np.ndarray, include_stretching: str, allowed: frozenset[int]
) -> np.ndarray:
    keep = np.isin(types, sorted(allowed))
    stretching = block.kinds == 1
    if include_stretching == "none":
        keep &= ~stretching
    elif include_stretching == "immobilizing":
        keep &= ~stretching | (types == int(GraspType.CONCAVE_CONCAVE))
    return keep


def _block_table(
    policy: ExactPolicy, block: PairBlock, include_stretching: str, allowed: frozenset[int]
) -> GraspTable:
    """Certified rows of one block of accepted pairs, intervals included."""
    ring = policy.exact_ring
    view = policy.ring
    types = grasp_types(view, block)
    keep = _wanted(block, types, include_stretching, allowed)
    rows, columns, kinds, types = (
        block.rows[keep],
        block.columns[keep],
        block.kinds[keep],
        types[keep],
    )
    count = len(rows)
    first, second = rows, columns
    if block.shape == "vertex-vertex":
        reflex = view.reflex
        user = np.asarray(ring.user_vertex)
        convex_first = np.where(reflex[rows], columns, rows)
        concave_second = np.where(reflex[rows], rows, columns)
        by_user = user[rows] < user[columns]
        mixed = types == int(GraspType.CONVEX_CONCAVE)
        first = np.where(mixed, convex_first, np.where(by_user, rows, columns))
        second = np.where(mixed, concave_second, np.where(by_user, columns, rows))
    witness = np.full(count, -1, dtype=np.int8)
    lo2 = np.full((count, 2), np.nan)
    hi2 = np.full((count, 2), np.nan)
    exact = {}
    with_interval = rows_with_interval(kinds, types)
    if len(with_interval):
        intervals = interval_block(policy, block.shape, first[with_interval], second[with_interval])
        witness[with_interval] = intervals.witness
        lo2[with_interval] = intervals.lo2
        hi2[with_interval] = intervals.hi2
        exact = {int(with_interval[p]): value.interval for p, value in intervals.exact.items()}
    shape = np.full(count, SHAPES.index(block.shape), dtype=np.int8)
    return GraspTable(shape, first, second, kinds, types, witness, lo2, hi2, exact)


def iter_tables(
    polygon: Polygon,
    *,
    include_stretching: StretchingChoice = "immobilizing",
    types: Iterable[int] | None = None,
    chunk_rows: int = 256,
    max_rows: int = 1 << 17,
    stats: FilterStats | None = None,
) -> Iterator[GraspTable]:
    """Stream the analysis as tables of certified rows, in enumeration order (not ranked).

    Each table holds the grasps of at most ``chunk_rows`` ring rows and is cut early once
    it reaches ``max_rows`` candidate grasps, so memory stays bounded by one table however
    large the polygon; use this for polygons whose grasps do not fit in memory at once.
    ``types`` restricts the search (for example ``{1, 2}``: only concave vertices are
    visited). ``stats``, if given, collects the filter's counters.
    """
    allowed = _ALL_TYPES if types is None else frozenset(int(t) for t in types)
    if not allowed <= _ALL_TYPES:
        raise ValueError(f"types must be among 1..6, got {sorted(allowed)}")
    ring = polygon.ring
    policy = ExactPolicy(ring)
    shapes, concave_only = plan_for_types(allowed)
    classes = antiparallel_classes(ring) if "edge-edge" in shapes else None
    directions = EdgeDirections(ring) if "vertex-edge" in shapes else None
    with task("exact search (rows)", rows_to_visit(ring.reflex, shapes, concave_only)) as advance:
        for block in enumerate_pairs(
            policy,
            shapes=shapes,
            concave_only=concave_only,
            parallel_classes=classes,
            edge_directions=directions,
            chunk_rows=chunk_rows,
            max_pairs=max_rows,
            progress=advance,
        ):
            table = _block_table(policy, block, include_stretching, allowed)
            if len(table):
                yield table
    if stats is not None:
        stats.add(policy.stats)


def analyse(
    polygon: Polygon,
    *,
    include_stretching: StretchingChoice = "immobilizing",
    types: Iterable[int] | None = None,
) -> Analysis:
    """Find, classify and rank every strict equilibrium grasp of ``polygon`` (point fingers).

    ``include_stretching``: ``"immobilizing"`` (stretching type 1 only, the default),
    ``"all"`` or ``"none"``. ``types`` restricts the search to some types (default all).
    """
    stats = FilterStats()
    allowed = _ALL_TYPES if types is None else frozenset(int(t) for t in types)
    tables = list(
        iter_tables(
            polygon,
            include_stretching=include_stretching,
            types=allowed,
            chunk_rows=_CHUNK_ROWS,
            stats=stats,
        )
    )
    table = GraspTable.concatenate(tables)
    ordered, ranked_count = order_table(polygon.ring, table)
    return Analysis(polygon, ordered, ranked_count, include_stretching, allowed, stats)
