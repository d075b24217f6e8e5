"""A census of every candidate pair: is the twin's accept/reject outcome proven right?

The grasps the twin found are judged in :mod:`exactcap.robustness.verdicts`; this module
covers all the others too, so that a correct rejection that was luck shows up. Row by row,
vectorised: a candidate is certified when, for both kinds, the twin's outcome is implied by
decisions whose signs are proven (an accepted one by every requirement proven met, a
rejected one by some requirement proven failed). The first ``max_listed`` that are not get
their uncertain decisions listed. O(n**2) vectorised float work, O(1) exact work per
listed candidate.
"""

from __future__ import annotations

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
from exactcap.grasps.equilibrium import GraspKind
from exactcap.grasps.policies import UNCERTIFIED, flags_exact
from exactcap.robustness.decision_records import DecisionRecord, certified_signs
from exactcap.robustness.twin_ring import TwinRing

__all__ = ["CandidateCensus", "census"]


@dataclass(frozen=True)
class CandidateCensus:
    """How the twin's accept/reject decision stands for every candidate pair."""

    total: int
    certified: int
    fragile: list[tuple[str, tuple[DecisionRecord, ...]]] = field(default_factory=list)


def census(ring: TwinRing, max_listed: int) -> CandidateCensus:
    """Certify the twin's accept/reject outcome of every candidate pair, vectorised."""
    total = certified = 0
    fragile: list[tuple[str, tuple[DecisionRecord, ...]]] = []
    plans = (
        (vertex_vertex_decisions, VERTEX_VERTEX_REQUIREMENTS, "vertex-vertex"),
        (vertex_edge_decisions, VERTEX_EDGE_REQUIREMENTS, "vertex-edge"),
        (edge_edge_decisions, EDGE_EDGE_REQUIREMENTS, "edge-edge"),
    )
    for build, requirements, shape in plans:
        for row in range(ring.ring.size):
            columns = _columns(ring, shape, row)
            if len(columns) == 0:
                continue
            ok = _row_certified(ring, build, requirements, row, columns)
            total += len(columns)
            certified += int(np.count_nonzero(ok))
            for column in columns[~ok][: max(0, max_listed - len(fragile))]:
                subject = _subject(ring, shape, row, int(column))
                records = [
                    record
                    for kind in GraspKind
                    for record in ring.records(build, row, int(column), requirements, kind, subject)
                ]
                # Both kinds test the same expressions: list each once (squeezing first).
                uncertain: dict[str, DecisionRecord] = {}
                for record in records:
                    if record.status != "certified":
                        uncertain.setdefault(record.name, record)
                fragile.append((subject, tuple(uncertain.values())))
    return CandidateCensus(total, certified, fragile)


def _columns(ring: TwinRing, shape: str, row: int) -> Any:
    size = ring.ring.size
    if shape == "vertex-edge":
        return np.array([j for j in range(size) if j != row and (j + 1) % size != row], dtype=int)
    return np.arange(row + 1, size)


def _subject(ring: TwinRing, shape: str, row: int, column: int) -> str:
    if shape == "vertex-vertex":
        return f"vertices {ring.user_vertices[row]} and {ring.user_vertices[column]}"
    if shape == "vertex-edge":
        return f"vertex {ring.user_vertices[row]} and edge {ring.chains[column][0]}"
    return f"edges {ring.chains[row][0]} and {ring.chains[column][0]}"


def _row_certified(
    ring: TwinRing,
    build: Any,
    requirements: dict[str, dict[GraspKind, int]],
    row: int,
    columns: Any,
) -> Any:
    """Where the twin's accept/reject outcome, for both kinds, is provably the exact one."""
    view, eps = ring.ring, ring.eps
    floats = build(view.xs, view.ys, view, row, columns)
    flags = build(ring.flag_x, ring.flag_y, view, row, columns)
    values: dict[str, Any] = {}
    signs: dict[str, Any] = {}
    with np.errstate(all="ignore"):
        for name, decision in floats.items():
            values[name] = value_of(decision)
            signs[name] = certified_signs(
                values[name],
                bound_of(decision),
                exactly_evaluated_of(decision),
                flags_exact(flags[name], decision),
            )
    ok: Any = np.ones(len(columns), dtype=bool)
    for kind in GraspKind:
        accepted: Any = np.ones(len(columns), dtype=bool)
        proven_accept: Any = np.ones(len(columns), dtype=bool)
        proven_reject: Any = np.zeros(len(columns), dtype=bool)
        for name, needs in requirements.items():
            required = needs[kind]
            accepted &= satisfied(values[name], required, eps)
            proven_accept &= signs[name] == required
            proven_reject |= (signs[name] != UNCERTIFIED) & (signs[name] != required)
        ok &= np.where(accepted, proven_accept, proven_reject)
    return ok
