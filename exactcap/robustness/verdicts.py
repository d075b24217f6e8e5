"""The verdict on every grasp either side found: certified, fragile or wrong.

Grasps of the exact analysis and of the twin are matched by kind and features; each
match, or grasp found by one side only, is judged on the decisions that make its features
a grasp of its kind on the twin's ring (the candidate's own, the orientation, the turns
at its vertices): ``wrong`` if the types differ or a decision flipped, ``fragile`` if one
is within its bound, else ``certified``. Grasps found by both also get the errors of the
twin's interval ends against the exact ``sqrt(lo^2)`` and ``sqrt(hi^2)``.
:class:`GraspChecks` does this for all grasps a column at a time (O(g log g) vectorised,
exact work only for decisions within their bounds); :func:`deciding_records` for one
grasp, O(1) (the fuzzer's judge, and the reference the tests hold the columns to).
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass
from typing import Literal, overload

import numpy as np

from exactcap.grasps.analysis import Analysis
from exactcap.grasps.decisions import (
    EDGE_EDGE_REQUIREMENTS,
    VERTEX_EDGE_REQUIREMENTS,
    VERTEX_VERTEX_REQUIREMENTS,
    edge_edge_decisions,
    vertex_edge_decisions,
    vertex_vertex_decisions,
)
from exactcap.grasps.equilibrium import GraspKind
from exactcap.grasps.model import EdgeFeature, Feature, GraspType, VertexFeature
from exactcap.robustness.check_pairs import BOTH, EXACT_ONLY, FLOAT_ONLY, match_pairs
from exactcap.robustness.decision_records import DecisionRecord
from exactcap.robustness.float_twin import FloatAnalysis
from exactcap.robustness.interval_errors import interval_errors
from exactcap.robustness.twin_ring import TwinRing
from exactcap.robustness.verdict_table import FLIPPED, FRAGILE, VerdictTable

__all__ = [
    "VERDICTS",
    "GraspCheck",
    "GraspChecks",
    "IntervalError",
    "Verdict",
    "deciding_records",
    "grasp_checks",
]

Verdict = Literal["certified", "fragile", "wrong"]
#: Verdicts by code, best first.
VERDICTS: tuple[Verdict, Verdict, Verdict] = ("certified", "fragile", "wrong")
_KINDS = (GraspKind.SQUEEZING, GraspKind.STRETCHING)


@dataclass(frozen=True, slots=True)
class IntervalError:
    """The twin's capturing interval against the exact one."""

    lo_absolute: float
    lo_relative: float
    hi_absolute: float
    hi_relative: float
    same_witness: bool


@dataclass(frozen=True, slots=True)
class GraspCheck:
    """The verdict on one grasp found by either side (features in the user's indices)."""

    kind: GraspKind
    features: tuple[Feature, Feature]
    exact_type: GraspType | None
    float_type: GraspType | None
    verdict: Verdict
    decisions: tuple[DecisionRecord, ...]
    interval: IntervalError | None

    @property
    def found_by(self) -> str:
        if self.exact_type is not None and self.float_type is not None:
            return "both"
        return "exact only" if self.exact_type is not None else "float only"

    @property
    def flipped(self) -> tuple[DecisionRecord, ...]:
        return tuple(d for d in self.decisions if d.status == "flipped")


class GraspChecks(Sequence[GraspCheck]):
    """Every grasp of either side with its verdict, in report order: found by both first,
    then by the exact core only, then by the twin only, each by features.

    Computed a column at a time (:mod:`~exactcap.robustness.check_pairs`,
    :mod:`~exactcap.robustness.verdict_table`, :mod:`~exactcap.robustness.interval_errors`);
    a :class:`GraspCheck` is built when it is looked at. ``verdict_codes`` index
    :data:`VERDICTS`; ``found_by`` holds the :mod:`~exactcap.robustness.check_pairs` codes.
    """

    def __init__(self, ring: TwinRing, exact: Analysis, twin: FloatAnalysis, top: int = 0) -> None:
        self.pairs = pairs = match_pairs(ring, exact, twin, top)
        self.decisions = VerdictTable(ring, pairs)
        self.errors = interval_errors(
            ring, exact.table, exact.polygon.ring, twin.rows, pairs.exact_row, pairs.twin_row
        )
        self._error_index = np.full(len(pairs), -1, dtype=np.int64)
        self._error_index[self.errors.positions] = np.arange(len(self.errors))
        mismatch = pairs.exact_type != pairs.float_type
        worst = self.decisions.worst
        self.verdict_codes = np.where(
            mismatch | (worst == FLIPPED), 2, np.where(worst == FRAGILE, 1, 0)
        ).astype(np.int8)
        self.found_by = pairs.found_by
        self.mismatched = int(np.count_nonzero(mismatch & (pairs.found_by == BOTH)))

    def __len__(self) -> int:
        return len(self.pairs)

    @overload
    def __getitem__(self, index: int) -> GraspCheck: ...
    @overload
    def __getitem__(self, index: slice) -> tuple[GraspCheck, ...]: ...
    def __getitem__(self, index: int | slice) -> GraspCheck | tuple[GraspCheck, ...]:
        if isinstance(index, slice):
            return tuple(self[i] for i in range(*index.indices(len(self))))
        position = range(len(self))[index]
        return self._check(position)

    def verdict_counts(self) -> dict[Verdict, int]:
        """How many grasps have each verdict."""
        counts = np.bincount(self.verdict_codes, minlength=3)
        return {verdict: int(counts[k]) for k, verdict in enumerate(VERDICTS)}

    def found_by_counts(self) -> tuple[int, int, int]:
        """How many grasps were found by both, by the exact core only, by the twin only."""
        counts = np.bincount(self.found_by, minlength=3)
        return int(counts[BOTH]), int(counts[EXACT_ONLY]), int(counts[FLOAT_ONLY])

    def not_certified(self) -> np.ndarray:
        """Positions of the grasps whose verdict is not ``certified``, in report order."""
        return np.flatnonzero(self.verdict_codes != 0)

    def _check(self, position: int) -> GraspCheck:
        pairs = self.pairs
        features = pairs.features_at(position)
        exact_type, float_type = int(pairs.exact_type[position]), int(pairs.float_type[position])
        interval = None
        k = int(self._error_index[position])
        if k >= 0:
            errors = self.errors
            interval = IntervalError(
                float(errors.lo_absolute[k]),
                float(errors.lo_relative[k]),
                float(errors.hi_absolute[k]),
                float(errors.hi_relative[k]),
                bool(errors.same_witness[k]),
            )
        return GraspCheck(
            _KINDS[int(pairs.kind[position])],
            features,
            GraspType(exact_type) if exact_type else None,
            GraspType(float_type) if float_type else None,
            VERDICTS[int(self.verdict_codes[position])],
            tuple(self.decisions.records(position, features)),
            interval,
        )


def grasp_checks(ring: TwinRing, exact: Analysis, twin: FloatAnalysis, top: int = 0) -> GraspChecks:
    """Every grasp of either side with its verdict (see :class:`GraspChecks`); ``top > 0``
    keeps those among the first ``top`` of either side's output order."""
    return GraspChecks(ring, exact, twin, top)


def deciding_records(
    ring: TwinRing, features: tuple[Feature, Feature], kind: GraspKind
) -> list[DecisionRecord]:
    """The decisions that make these features a grasp of this kind, on the twin's ring."""
    first, second = features
    ring_decisions = [ring.ring_records[0]]
    if isinstance(first, VertexFeature) and isinstance(second, VertexFeature):
        a, b = sorted((ring.ring_of_user[first.index], ring.ring_of_user[second.index]))
        subject = f"vertices {ring.user_vertices[a]} and {ring.user_vertices[b]}"
        found = ring.records(
            vertex_vertex_decisions, a, b, VERTEX_VERTEX_REQUIREMENTS, kind, subject
        )
        ring_decisions += [ring.turn_record[a], ring.turn_record[b]]
    elif isinstance(first, VertexFeature) and isinstance(second, EdgeFeature):
        m = ring.ring_of_user[first.index]
        j = ring.ring_edge_of_chain[second.chain]
        subject = f"vertex {first.index} and edge {second.index}"
        found = ring.records(vertex_edge_decisions, m, j, VERTEX_EDGE_REQUIREMENTS, kind, subject)
        ring_decisions.append(ring.turn_record[m])
    else:
        assert isinstance(first, EdgeFeature) and isinstance(second, EdgeFeature)
        a, b = sorted((ring.ring_edge_of_chain[first.chain], ring.ring_edge_of_chain[second.chain]))
        subject = f"edges {first.index} and {second.index}"
        found = ring.records(edge_edge_decisions, a, b, EDGE_EDGE_REQUIREMENTS, kind, subject)
    return found + ring_decisions
