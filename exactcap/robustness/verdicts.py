"""The verdict on every grasp either side found: certified, fragile or wrong.

Grasps of the exact analysis and of the twin are matched by kind and features
(:func:`~exactcap.robustness.twin_ring.feature_identity`); each match, or grasp found by one
side only, is judged on the decisions that make its features a grasp of its kind on the
twin's ring (the candidate's own, the orientation, the turns at its vertices): ``wrong`` if
the types differ or a decision flipped, ``fragile`` if one is within its bound, else
``certified``. Grasps found by both also get the errors of the twin's interval ends against
the exact ``sqrt(lo^2)`` and ``sqrt(hi^2)``. O(1) per grasp.
"""

from __future__ import annotations

import math
from collections.abc import Iterable
from dataclasses import dataclass
from fractions import Fraction
from typing import Any, Literal

from exactcap.arithmetic.radicals import nearest_float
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
from exactcap.grasps.model import EdgeFeature, Feature, Grasp, GraspType, VertexFeature
from exactcap.robustness.decision_records import DecisionRecord
from exactcap.robustness.float_twin import FloatAnalysis, FloatGrasp
from exactcap.robustness.twin_ring import FeatureIdentity, TwinRing, feature_identity

__all__ = ["GraspCheck", "IntervalError", "Verdict", "deciding_records", "grasp_checks"]

Verdict = Literal["certified", "fragile", "wrong"]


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


def grasp_checks(ring: TwinRing, exact: Analysis, twin: FloatAnalysis) -> tuple[GraspCheck, ...]:
    """Every grasp of either side with its verdict: found by both first, then by one side."""
    pairs: dict[tuple[GraspKind, FeatureIdentity], list[Any]] = {}
    for grasp in exact.grasps:
        pairs.setdefault((grasp.kind, feature_identity(grasp.features)), [None, None])[0] = grasp
    for float_grasp in twin.grasps:
        key = (float_grasp.kind, feature_identity(ring.float_features(float_grasp)))
        pairs.setdefault(key, [None, None])[1] = float_grasp
    checks = [_grasp_check(ring, kind, e, f) for (kind, _), (e, f) in pairs.items()]
    order = {"both": 0, "exact only": 1, "float only": 2}
    checks.sort(key=lambda c: (order[c.found_by], _feature_sort_key(c.features)))
    return tuple(checks)


def _grasp_check(
    ring: TwinRing, kind: GraspKind, exact_grasp: Grasp | None, float_grasp: FloatGrasp | None
) -> GraspCheck:
    if exact_grasp is not None:
        features = exact_grasp.features
    else:
        assert float_grasp is not None
        features = ring.float_features(float_grasp)
    decisions = deciding_records(ring, features, kind)
    exact_type = exact_grasp.type if exact_grasp is not None else None
    float_type = float_grasp.type if float_grasp is not None else None
    interval = None
    if exact_grasp is not None and float_grasp is not None:
        interval = _interval_error(exact_grasp, float_grasp, ring.kept)
    if exact_type != float_type or any(d.status == "flipped" for d in decisions):
        verdict: Verdict = "wrong"
    elif any(d.status == "fragile" for d in decisions):
        verdict = "fragile"
    else:
        verdict = "certified"
    return GraspCheck(kind, features, exact_type, float_type, verdict, tuple(decisions), interval)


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


def _sqrt_error(approximation: float, square: Fraction) -> tuple[float, float]:
    """Absolute and relative error of a float against ``sqrt(square)`` (as floats)."""
    if not math.isfinite(approximation):
        return math.inf, math.inf
    if square == 0:
        return abs(approximation), (math.inf if approximation else 0.0)
    # Enough fractional bits for the root to carry about 120 significant bits.
    magnitude = square.numerator.bit_length() - square.denominator.bit_length()
    bits = max(0, 120 - magnitude // 2)
    scaled = (square.numerator << (2 * bits)) // square.denominator
    root = Fraction(math.isqrt(scaled), 1 << bits)
    absolute = abs(Fraction(approximation) - root)
    return nearest_float(absolute), nearest_float(absolute / root)


def _interval_error(exact: Grasp, twin: FloatGrasp, kept: list[int]) -> IntervalError | None:
    if exact.interval is None or twin.interval is None:
        return None
    lo_abs, lo_rel = _sqrt_error(twin.interval.lo, exact.interval.lo_squared)
    hi_abs, hi_rel = _sqrt_error(twin.interval.hi, exact.interval.hi_squared)
    exact_witness = exact.interval.witness
    float_witness = twin.interval.witness
    mapped_endpoint = kept[float_witness.endpoint]
    same = (
        mapped_endpoint == exact_witness.endpoint and float_witness.nearest == exact_witness.nearest
    )
    return IntervalError(lo_abs, lo_rel, hi_abs, hi_rel, same)


def _feature_sort_key(features: Iterable[Feature]) -> tuple[tuple[int, int], ...]:
    return tuple((1 if isinstance(f, EdgeFeature) else 0, f.index) for f in features)
