"""A census of every candidate pair: is the twin's accept/reject outcome proven right?

The grasps the twin found are judged in :mod:`exactcap.robustness.verdicts`; this module
covers all the others too, so that a correct rejection that was luck shows up. A candidate
is certified when, for both kinds, the twin's outcome is implied by decisions whose signs
are proven (an accepted one by every requirement proven met, a rejected one by some
requirement proven failed). The first ``max_listed`` that are not get their uncertain
decisions listed. Pairs are evaluated in blocks of many rows. O(n**2) vectorised float work,
O(1) exact work per listed candidate.
"""

from __future__ import annotations

from collections.abc import Iterator
from dataclasses import dataclass, field
from typing import Any

import numpy as np

from exactcap.geometry.float_kernel import bound_of, exactly_evaluated_of, value_of
from exactcap.grasps.decisions import (
    EDGE_EDGE_REQUIREMENTS,
    VERTEX_EDGE_REQUIREMENTS,
    VERTEX_VERTEX_REQUIREMENTS,
    edge_edge_decisions,
    satisfied,
    vertex_edge_decisions,
    vertex_vertex_decisions,
)
from exactcap.grasps.enumeration import plan_for_types, rows_to_visit
from exactcap.grasps.equilibrium import GraspKind
from exactcap.grasps.policies import UNCERTIFIED, flags_exact
from exactcap.progress import task
from exactcap.robustness.decision_records import DecisionRecord, certified_signs
from exactcap.robustness.twin_ring import TwinRing

__all__ = ["CandidateCensus", "census"]

#: Candidate pairs evaluated at once.
_BLOCK_PAIRS = 1 << 15


@dataclass(frozen=True)
class CandidateCensus:
    """How the twin's accept/reject decision stands for every candidate pair."""

    total: int
    certified: int
    fragile: list[tuple[str, tuple[DecisionRecord, ...]]] = field(default_factory=list)


def census(ring: TwinRing, max_listed: int, types: frozenset[int] | None = None) -> CandidateCensus:
    """Certify the twin's accept/reject outcome of every candidate pair, vectorised.

    ``types`` (default all) limits the candidates to those the search for these types
    examines (:func:`~exactcap.grasps.enumeration.plan_for_types`: the shapes they need,
    and only the twin's concave vertices for types 1 and 2).
    """
    total = certified = 0
    fragile: list[tuple[str, tuple[DecisionRecord, ...]]] = []
    shapes, concave_only = plan_for_types(frozenset(range(1, 7)) if types is None else types)
    vertices = np.flatnonzero(ring.ring.reflex) if concave_only else None
    plans = (
        (vertex_vertex_decisions, VERTEX_VERTEX_REQUIREMENTS, "vertex-vertex"),
        (vertex_edge_decisions, VERTEX_EDGE_REQUIREMENTS, "vertex-edge"),
        (edge_edge_decisions, EDGE_EDGE_REQUIREMENTS, "edge-edge"),
    )
    rows_total = rows_to_visit(ring.ring.reflex, shapes, concave_only)
    with task("census (rows)", rows_total) as advance:
        for build, requirements, shape in plans:
            if shape not in shapes:
                continue
            for rows, columns, rows_done in _blocks(ring.ring.size, shape, vertices):
                ok = _certified(ring, build, requirements, rows, columns)
                total += len(columns)
                certified += int(np.count_nonzero(ok))
                for index in np.flatnonzero(~ok)[: max(0, max_listed - len(fragile))]:
                    row, column = int(rows[index]), int(columns[index])
                    fragile.append(_uncertain(ring, build, requirements, shape, row, column))
                advance(rows_done)
    return CandidateCensus(total, certified, fragile)


def _uncertain(
    ring: TwinRing,
    build: Any,
    requirements: dict[str, dict[GraspKind, int]],
    shape: str,
    row: int,
    column: int,
) -> tuple[str, tuple[DecisionRecord, ...]]:
    """A candidate's subject and its decisions that are not certified, each listed once."""
    subject = _subject(ring, shape, row, column)
    records = [
        record
        for kind in GraspKind
        for record in ring.records(build, row, column, requirements, kind, subject)
    ]
    # Both kinds test the same expressions: list each once (squeezing first).
    uncertain: dict[str, DecisionRecord] = {}
    for record in records:
        if record.status != "certified":
            uncertain.setdefault(record.name, record)
    return subject, tuple(uncertain.values())


def _blocks(size: int, shape: str, vertices: Any) -> Iterator[tuple[Any, Any, int]]:
    """The candidate pairs of one shape, row by row, in blocks of about ``_BLOCK_PAIRS``:
    ``(rows, columns, rows in the block)``. A vertex against every edge not incident to
    it; two vertices or two edges once each (column after row). ``vertices`` (None: all)
    limits the vertex rows and columns."""
    every = np.arange(size)
    row_set = every if vertices is None or shape == "edge-edge" else vertices
    column_set = every if vertices is None or shape != "vertex-vertex" else vertices
    width = max(len(column_set), 1)
    start = 0
    while start < len(row_set):
        block = row_set[start : start + max(1, _BLOCK_PAIRS // width)]
        rows = np.repeat(block, len(column_set))
        columns = np.tile(column_set, len(block))
        if shape == "vertex-edge":
            keep = (columns != rows) & ((columns + 1) % size != rows)
        else:
            keep = columns > rows
        yield rows[keep], columns[keep], len(block)
        start += len(block)


def _subject(ring: TwinRing, shape: str, row: int, column: int) -> str:
    if shape == "vertex-vertex":
        return f"vertices {ring.user_vertices[row]} and {ring.user_vertices[column]}"
    if shape == "vertex-edge":
        return f"vertex {ring.user_vertices[row]} and edge {ring.chains[column][0]}"
    return f"edges {ring.chains[row][0]} and {ring.chains[column][0]}"


def _certified(
    ring: TwinRing,
    build: Any,
    requirements: dict[str, dict[GraspKind, int]],
    rows: Any,
    columns: Any,
) -> Any:
    """Where the twin's accept/reject outcome, for both kinds, is provably the exact one.

    A value beyond its static bound has a proven sign; only the other pairs are built
    again for the error-free check on exact inputs (the same signs, computed on fewer).
    """
    view, eps, count = ring.ring, ring.eps, len(columns)
    values: dict[str, Any] = {}
    signs: dict[str, Any] = {}
    with np.errstate(all="ignore"):
        floats = build(view.xs, view.ys, view, rows, columns)
        for name, decision in floats.items():
            values[name] = np.broadcast_to(value_of(decision), count)
            bounds = np.broadcast_to(bound_of(decision), count)
            beyond = (np.abs(values[name]) > bounds) & np.isfinite(values[name])
            signs[name] = np.where(beyond, np.sign(values[name]), UNCERTIFIED).astype(np.int8)
        open_pairs = np.flatnonzero(np.any([s == UNCERTIFIED for s in signs.values()], axis=0))
        if len(open_pairs):
            sub_rows, sub_columns = rows[open_pairs], columns[open_pairs]
            again = build(view.xs, view.ys, view, sub_rows, sub_columns)
            flags = build(ring.flag_x, ring.flag_y, view, sub_rows, sub_columns)
            for name, decision in again.items():
                signs[name][open_pairs] = certified_signs(
                    values[name][open_pairs],
                    np.broadcast_to(bound_of(decision), len(open_pairs)),
                    np.broadcast_to(exactly_evaluated_of(decision), len(open_pairs)),
                    np.broadcast_to(flags_exact(flags[name], decision), len(open_pairs)),
                )
    ok: Any = np.ones(count, dtype=bool)
    for kind in GraspKind:
        accepted: Any = np.ones(count, dtype=bool)
        proven_accept: Any = np.ones(count, dtype=bool)
        proven_reject: Any = np.zeros(count, dtype=bool)
        for name, needs in requirements.items():
            required = needs[kind]
            accepted &= satisfied(values[name], required, eps)
            proven_accept &= signs[name] == required
            proven_reject |= (signs[name] != UNCERTIFIED) & (signs[name] != required)
        ok &= np.where(accepted, proven_accept, proven_reject)
    return ok
