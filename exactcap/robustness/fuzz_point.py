"""The exact side of a fuzzing comparison for point fingers, and the judge of its disagreements.

:class:`PointOracle` holds one exact polygon and the doubles the function received. Its
grasps are the exact analysis (every type and kind). A disagreement is judged on the
decisions of :mod:`exactcap.grasps.decisions` as the float twin computes them on those
doubles (:class:`~exactcap.robustness.twin_ring.TwinRing`, the checker's machinery), each
with its static error bound and its exact value:

- the ring first: when the polygon's orientation or a turn at one of the grasp's vertices
  is within its bound, the disagreement is *within rounding* (the float ring itself may
  differ from the exact one);
- ``missing``: *within rounding* when a decision the grasp rests on is within its bound,
  else *decisive* (every decision holds, provably, in float64 too);
- ``extra``: the grasp fails exactly at some decisions (or at the concavity its type
  needs); *within rounding* when every failing decision is within its bound (rounding
  could make each hold), else *decisive*, naming a provably failing one;
- ``type``: both see the grasp, so the concavity of a vertex differs; with a certified ring
  that is *decisive*.

The ring view is built once per polygon, on the first disagreement: O(n); each judgement
is O(1).
"""

from __future__ import annotations

from fractions import Fraction

from exactcap.arithmetic.radicals import nearest_float
from exactcap.arithmetic.rationals import format_rational
from exactcap.geometry.polygon import Polygon
from exactcap.grasps.analysis import analyse
from exactcap.grasps.model import EdgeFeature, Feature, VertexFeature
from exactcap.robustness.decision_records import DecisionRecord
from exactcap.robustness.float_twin import float_ring
from exactcap.robustness.fuzz_evidence import Evidence, Judgement, tightest
from exactcap.robustness.fuzz_format import FeatureName, Key, features_of
from exactcap.robustness.twin_ring import TwinRing
from exactcap.robustness.verdicts import deciding_records

__all__ = ["PointOracle"]

_TESTS = {1: "> 0", -1: "< 0", 0: "= 0"}
#: The concavity each vertex-vertex or vertex-edge type needs, per vertex: -1 concave,
#: +1 convex; type 5 needs one of each (either order).
_TURNS = {1: (-1, -1), 5: (-1, 1), 6: (1, 1), 2: (-1,), 4: (1,)}


class PointOracle:
    """The exact grasps of one polygon and the judge of disagreements with them."""

    disc = False

    def __init__(self, polygon: Polygon, doubles: list[tuple[float, float]]) -> None:
        self.polygon, self.doubles = polygon, doubles
        self._ring: TwinRing | None = None

    def grasps(self) -> dict[Key, int]:
        """Every exact equilibrium grasp (all types, both kinds) with its type."""
        found: dict[Key, int] = {}
        for grasp in analyse(self.polygon, include_stretching="all").grasps:
            names = frozenset(_name(f) for f in grasp.features)
            found[(grasp.kind, names)] = int(grasp.type)
        return found

    @property
    def ring(self) -> TwinRing:
        if self._ring is None:
            n = len(self.polygon.vertices)
            self._ring = TwinRing(
                self.polygon, float_ring(self.doubles), list(self.polygon.vertices),
                list(range(n)), 0.0,
            )  # fmt: skip
        return self._ring

    def judge(self, key: Key, exact_type: int | None, claimed_type: int | None) -> Judgement:
        """Decisive or within rounding, with the decision that says so (module docstring)."""
        kind = key[0]
        first, second = (_feature(f) for f in features_of(key))
        n = len(self.polygon.vertices)
        incident = (
            isinstance(first, VertexFeature)
            and isinstance(second, EdgeFeature)
            and first.index in (second.index, (second.index + 1) % n)
        )
        if incident:
            return Judgement(
                "decisive",
                None,
                f"edge {second.index} is incident to vertex {first.index}: no grasp joins them",
            )
        records = deciding_records(self.ring, (first, second), kind)
        turns = [r for r in records if r.name.startswith("turn")]
        orientation = [r for r in records if r.name.startswith("orientation")]
        candidate = [r for r in records if r not in turns and r not in orientation]
        shaky = [r for r in orientation + turns if r.status != "certified"]
        if shaky:
            evidence = tightest([_evidence(r) for r in shaky])
            return Judgement(
                "within rounding", evidence, f"the float ring is uncertain: {evidence}"
            )
        if claimed_type is None:  # missing: every decision holds exactly
            unproven = [_evidence(r) for r in candidate if r.status != "certified"]
            if unproven:
                evidence = tightest(unproven)
                return Judgement("within rounding", evidence, f"{evidence}, within its bound")
            evidence = tightest([_evidence(r) for r in candidate])
            return Judgement(
                "decisive",
                evidence,
                f"every decision holds beyond its float error bound; the tightest is {evidence}",
            )
        failing = _turn_conflicts(turns, claimed_type) + [r for r in candidate if not _holds(r)]
        if exact_type is not None and not failing:  # pragma: no cover - types follow turns
            return Judgement("decisive", None, "the exact types differ")
        if not failing:  # pragma: no cover - an exact grasp would have been found
            return Judgement("decisive", None, "exact: not a grasp")
        proven = [_evidence(r) for r in failing if r.status == "certified"]
        if proven:
            return Judgement(
                "decisive", proven[0], f"{proven[0]}: it fails, and the float sign is proven"
            )
        evidence = tightest([_evidence(r) for r in failing])
        return Judgement("within rounding", evidence, f"{evidence}, within its bound")


def _name(feature: Feature) -> FeatureName:
    return (
        ("edge", feature.index) if isinstance(feature, EdgeFeature) else ("vertex", feature.index)
    )


def _feature(name: FeatureName) -> Feature:
    kind, index = name
    return EdgeFeature(index, (index,)) if kind == "edge" else VertexFeature(index)


def _holds(record: DecisionRecord) -> bool:
    value, required = record.exact_value, record.required
    return value > 0 if required > 0 else value < 0 if required < 0 else value == 0


def _turn_conflicts(turns: list[DecisionRecord], claimed_type: int) -> list[DecisionRecord]:
    """The turns whose exact sign contradicts the concavity the claimed type needs."""
    needs = _TURNS.get(claimed_type)
    if needs is None:
        return []
    signs = [1 if r.exact_value > 0 else -1 for r in turns]
    if claimed_type == 5:
        if sorted(signs) == [-1, 1]:
            return []
        return [_as_needing(turns[0], -signs[0])]
    return [
        _as_needing(r, need) for r, need, s in zip(turns, needs, signs, strict=True) if s != need
    ]


def _as_needing(turn: DecisionRecord, need: int) -> DecisionRecord:
    name = "turn (concave when negative)" if need < 0 else "turn (convex when positive)"
    return DecisionRecord(
        name, turn.subject, need, turn.float_value, turn.bound, turn.exact_value, turn.status
    )


def _evidence(record: DecisionRecord) -> Evidence:
    exact = Fraction(record.exact_value)
    return Evidence(
        record.subject,
        record.name,
        _TESTS[record.required],
        record.float_value,
        record.bound,
        format_rational(exact),
        nearest_float(exact),
        record.status == "certified",
    )
