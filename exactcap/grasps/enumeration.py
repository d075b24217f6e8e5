"""The vectorised enumeration shared by the exact analysis and the float twin.

:func:`enumerate_pairs` visits every candidate pair of a shape (vertex-vertex,
vertex-edge, edge-edge) row by row, a vertex or an edge against an array of others, and
lets a policy (:mod:`exactcap.grasps.policies`) decide each row at once. Two exact range
queries keep the rows short: :class:`EdgeDirections` leaves out the edges whose direction
cannot put ``-nu_j`` in a vertex's cone, :func:`antiparallel_classes` pairs only
antiparallel edges.

Complexity: O(n**2) candidate evaluations in vectorised float arithmetic (fewer with the
range queries), O(1) per grasp found.
"""

from __future__ import annotations

import math
from collections import defaultdict
from collections.abc import Callable, Iterator
from dataclasses import dataclass
from functools import cmp_to_key
from typing import Any

import numpy as np

from exactcap.geometry.float_kernel import Decision
from exactcap.geometry.polygon import Ring
from exactcap.grasps.decisions import (
    EDGE_EDGE_REQUIREMENTS,
    VERTEX_EDGE_REQUIREMENTS,
    VERTEX_VERTEX_REQUIREMENTS,
    RingView,
    edge_edge_decisions,
    vertex_edge_decisions,
    vertex_vertex_decisions,
)
from exactcap.grasps.model import GraspType
from exactcap.grasps.policies import KINDS, ExactPolicy, FloatPolicy

__all__ = [
    "EdgeDirections",
    "PairBlock",
    "antiparallel_classes",
    "enumerate_pairs",
    "grasp_types",
    "plan_for_types",
]


@dataclass
class PairBlock:
    """Accepted candidates of one shape: ring indices and kinds (0 squeezing, 1 stretching)."""

    shape: str
    rows: np.ndarray
    columns: np.ndarray
    kinds: np.ndarray


def _concat(parts: list[np.ndarray], dtype: Any) -> np.ndarray:
    return np.concatenate(parts).astype(dtype) if parts else np.zeros(0, dtype=dtype)


def enumerate_pairs(
    policy: FloatPolicy | ExactPolicy,
    *,
    shapes: tuple[str, ...] = ("vertex-vertex", "vertex-edge", "edge-edge"),
    concave_only: bool = False,
    parallel_classes: dict[int, np.ndarray] | None = None,
    edge_directions: EdgeDirections | None = None,
    chunk_rows: int | None = None,
    max_pairs: int | None = None,
    progress: Callable[[int], None] | None = None,
) -> Iterator[PairBlock]:
    """Visit every candidate of the given shapes, row by row, and yield the accepted ones.

    ``concave_only`` restricts vertex rows (and vertex columns) to concave vertices: the
    candidates of types 1 and 2. ``parallel_classes`` maps an edge to the edges that can be
    antiparallel to it (exact direction hashing), ``edge_directions`` prunes vertex-edge
    candidates by an exact cone range query; without them every pair is tested, as the twin
    does. Blocks are yielded every ``chunk_rows`` rows (all at once when ``None``), and
    as soon as ``max_pairs`` accepted pairs have gathered (so that a block's later interval
    work stays bounded however long the rows are). ``progress`` is called with 1 after
    each row (:func:`rows_to_visit` counts them).
    """
    ring = policy.ring
    size = ring.size
    concave = np.flatnonzero(ring.reflex) if concave_only else np.arange(size)
    everyone = np.arange(size)
    for shape in shapes:
        rows_out: list[np.ndarray] = []
        cols_out: list[np.ndarray] = []
        kinds_out: list[np.ndarray] = []
        row_indices = concave if shape != "edge-edge" else everyone
        pending = 0
        build: Callable[..., dict[str, Decision]]
        for count, raw_row in enumerate(row_indices, start=1):
            row = int(raw_row)
            if shape == "vertex-vertex":
                columns = concave[concave > row]
                build, requirements = vertex_vertex_decisions, VERTEX_VERTEX_REQUIREMENTS
            elif shape == "vertex-edge":
                if edge_directions is not None:
                    columns = edge_directions.candidates(row)
                else:
                    columns = everyone[(everyone != row) & ((everyone + 1) % size != row)]
                build, requirements = vertex_edge_decisions, VERTEX_EDGE_REQUIREMENTS
            else:
                if parallel_classes is not None:
                    columns = parallel_classes.get(row, everyone[:0])
                else:
                    columns = everyone[everyone > row]
                build, requirements = edge_edge_decisions, EDGE_EDGE_REQUIREMENTS
            if len(columns):
                masks = policy.decide(build, requirements, row, columns)
                for kind_index, kind in enumerate(KINDS):
                    accepted = columns[masks[kind]]
                    if len(accepted):
                        rows_out.append(np.full(len(accepted), row))
                        cols_out.append(accepted)
                        kinds_out.append(np.full(len(accepted), kind_index))
                        pending += len(accepted)
            if progress is not None:
                progress(1)
            full = (chunk_rows is not None and count % chunk_rows == 0) or (
                max_pairs is not None and pending >= max_pairs
            )
            if full and rows_out:
                yield PairBlock(
                    shape,
                    _concat(rows_out, np.int64),
                    _concat(cols_out, np.int64),
                    _concat(kinds_out, np.int8),
                )
                rows_out, cols_out, kinds_out = [], [], []
                pending = 0
        yield PairBlock(
            shape,
            _concat(rows_out, np.int64),
            _concat(cols_out, np.int64),
            _concat(kinds_out, np.int8),
        )


class EdgeDirections:
    """Ring edges sorted by exact direction angle, for cone range queries.

    A finger at vertex ``m`` and one on edge ``j`` need ``-nu_j`` strictly inside
    ``cone(m)``; ``-nu_j`` is ``d_j`` turned by -90 degrees, so ``d_j`` must lie strictly inside
    ``cone(m)`` turned by +90 degrees: an open angular interval narrower than a half-turn.
    Edges outside it provably fail the cone test, so :meth:`candidates` can leave them out
    without changing any result. Sorting is O(n log n) exact integer comparisons; each
    query O(log n) comparisons plus the size of its answer.
    """

    def __init__(self, ring: Ring) -> None:
        size = len(ring)
        self.ring = ring
        self.dx = [ring.xs[(k + 1) % size] - ring.xs[k] for k in range(size)]
        self.dy = [ring.ys[(k + 1) % size] - ring.ys[k] for k in range(size)]
        directions = [(self.dx[k], self.dy[k]) for k in range(size)]

        def by_angle(a: int, b: int) -> int:
            return _angular_compare(directions[a], directions[b])

        self.order: list[int] = sorted(range(size), key=cmp_to_key(by_angle))
        self.sorted_dirs = [self._dir(k) for k in self.order]
        self.order_array = np.array(self.order, dtype=np.int64)

    def _dir(self, k: int) -> tuple[int, int]:
        return (self.dx[k], self.dy[k])

    def _first_after(self, direction: tuple[int, int]) -> int:
        """Index of the first sorted direction strictly after ``direction`` in angle."""
        lo, hi = 0, len(self.sorted_dirs)
        while lo < hi:
            mid = (lo + hi) // 2
            if _angular_compare(self.sorted_dirs[mid], direction) <= 0:
                lo = mid + 1
            else:
                hi = mid
        return lo

    def _first_not_before(self, direction: tuple[int, int]) -> int:
        """Index of the first sorted direction not before ``direction`` in angle."""
        lo, hi = 0, len(self.sorted_dirs)
        while lo < hi:
            mid = (lo + hi) // 2
            if _angular_compare(self.sorted_dirs[mid], direction) < 0:
                lo = mid + 1
            else:
                hi = mid
        return lo

    def candidates(self, m: int) -> np.ndarray:
        """Edges (ring indices, ascending) whose direction may put ``-nu_j`` in ``cone(m)``,
        without the two edges at ``m``."""
        (ax, ay), (bx, by) = self.ring.cone_a[m], self.ring.cone_b[m]
        start_dir, stop_dir = (-ay, ax), (-by, bx)  # the cone turned by +90 degrees
        start = self._first_after(start_dir)
        stop = self._first_not_before(stop_dir)
        if _angular_compare(start_dir, stop_dir) < 0:
            picked = self.order_array[start:stop]
        else:  # the interval wraps past angle 0
            picked = np.concatenate([self.order_array[start:], self.order_array[:stop]])
        size = len(self.dx)
        picked = picked[(picked != m) & (picked != (m - 1) % size)]
        return np.sort(picked)


def _angular_compare(u: tuple[int, int], v: tuple[int, int]) -> int:
    """-1, 0, 1 as direction ``u`` comes before, with, after ``v`` in angle from +x, CCW."""
    half_u = 0 if (u[1] > 0 or (u[1] == 0 and u[0] > 0)) else 1
    half_v = 0 if (v[1] > 0 or (v[1] == 0 and v[0] > 0)) else 1
    if half_u != half_v:
        return -1 if half_u < half_v else 1
    cross = u[0] * v[1] - u[1] * v[0]
    return -1 if cross > 0 else (1 if cross < 0 else 0)


def rows_to_visit(reflex: Any, shapes: tuple[str, ...], concave_only: bool) -> int:
    """How many rows :func:`enumerate_pairs` visits for these shapes (``reflex``: the ring's
    concavity flags)."""
    size = len(reflex)
    vertex_rows = int(np.count_nonzero(reflex)) if concave_only else size
    return sum(size if shape == "edge-edge" else vertex_rows for shape in shapes)


def plan_for_types(types: frozenset[int]) -> tuple[tuple[str, ...], bool]:
    """Which pair shapes the given grasp types need, and whether concave vertices suffice."""
    shapes = []
    if types & {1, 5, 6}:
        shapes.append("vertex-vertex")
    if types & {2, 4}:
        shapes.append("vertex-edge")
    if 3 in types:
        shapes.append("edge-edge")
    return tuple(shapes), types <= {1, 2}


def antiparallel_classes(ring: Ring) -> dict[int, np.ndarray]:
    """For each ring edge, the later edges exactly antiparallel to it (exact hashing)."""
    size = len(ring)
    by_direction: defaultdict[tuple[int, int], list[int]] = defaultdict(list)
    for edge in range(size):
        dx = ring.xs[(edge + 1) % size] - ring.xs[edge]
        dy = ring.ys[(edge + 1) % size] - ring.ys[edge]
        divisor = math.gcd(dx, dy)
        by_direction[(dx // divisor, dy // divisor)].append(edge)
    classes: dict[int, np.ndarray] = {}
    for (dx, dy), edges in by_direction.items():
        partners = by_direction.get((-dx, -dy))
        if not partners:
            continue
        for edge in edges:
            later = np.array([p for p in partners if p > edge], dtype=np.int64)
            if len(later):
                classes[edge] = later
    return classes


def grasp_types(ring: RingView, block: PairBlock) -> np.ndarray:
    """The type of every accepted pair (by the ring's concavity)."""
    if block.shape == "edge-edge":
        return np.full(len(block.rows), int(GraspType.PARALLEL_EDGES), dtype=np.int8)
    reflex = ring.reflex
    if block.shape == "vertex-edge":
        return np.where(
            reflex[block.rows], int(GraspType.CONCAVE_EDGE), int(GraspType.CONVEX_EDGE)
        ).astype(np.int8)
    both = reflex[block.rows] & reflex[block.columns]
    either = reflex[block.rows] | reflex[block.columns]
    return np.where(
        both,
        int(GraspType.CONCAVE_CONCAVE),
        np.where(either, int(GraspType.CONVEX_CONCAVE), int(GraspType.CONVEX_CONVEX)),
    ).astype(np.int8)
