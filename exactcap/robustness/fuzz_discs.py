"""The exact side of a fuzzing comparison for disc fingers, and the judge of its disagreements.

:class:`DiscOracle` holds one exact polygon and an exact radius. Its grasps are the exact
disc analysis (:mod:`exactcap.discs.grasps`: types 1 and 2, stretching type 1, squeezing
types 3 to 6) named by grown-boundary features (:mod:`~exactcap.robustness.fuzz_format`).
A disagreement is judged on the disc float twin, the same algorithm run in bounded floats
on the same doubles (:func:`~exactcap.robustness.disc_checker.run_disc_twin`), with its
signs matched to the exact ones scope by scope:

- when the twin's grown boundary is not the exact one (or the twin failed), the
  disagreement is *within rounding*: the boundary's own decisions were misjudged;
- when a claimed corner or piece is not on the (correctly built) grown boundary, it is
  *decisive*;
- otherwise the candidate's own decisions decide: *within rounding* when one is within its
  bound, else *decisive*.

A grown boundary with tangencies (collinear edges) has decisions within their bounds even
when the twin builds it right; those count only when the twin's boundary differs. The twin
runs once per polygon, on the first disagreement (two analyses without prefilters).
"""

from __future__ import annotations

from collections import defaultdict
from fractions import Fraction
from typing import Any

from exactcap.arithmetic.bounded_floats import Decision
from exactcap.arithmetic.surds import ExactDecision
from exactcap.discs.grasps import DiscAnalysis, analyse_disc
from exactcap.discs.grown import GrownBoundary, GrownCorner
from exactcap.geometry.polygon import Polygon
from exactcap.grasps.equilibrium import GraspKind
from exactcap.robustness.disc_checker import DiscRuns, run_disc_twin
from exactcap.robustness.fuzz_evidence import Evidence, Judgement, tightest
from exactcap.robustness.fuzz_format import FeatureName, Key, feature_text, features_of

__all__ = ["DiscOracle", "disc_keys"]

Scope = tuple[object, ...]
_BOUNDARY: Scope = ("grown boundary",)


class DiscOracle:
    """The exact disc grasps of one polygon and the judge of disagreements with them.

    Raises :class:`~exactcap.errors.PolygonError` when the disc fits a gap exactly.
    """

    disc = True

    def __init__(self, polygon: Polygon, radius: Fraction) -> None:
        self.polygon, self.radius = polygon, radius
        self.analysis = analyse_disc(polygon, radius, include_stretching=True)
        self._runs: DiscRuns | None = None

    def grasps(self) -> dict[Key, int]:
        """Every exact disc equilibrium with its type."""
        return disc_keys(self.analysis)

    @property
    def runs(self) -> DiscRuns:
        if self._runs is None:
            self._runs = run_disc_twin(self.polygon, self.radius, include_stretching=True)
        return self._runs

    def judge(self, key: Key, exact_type: int | None, claimed_type: int | None) -> Judgement:
        """Decisive or within rounding, with the decision that says so (module docstring)."""
        runs = self.runs
        matched = _matched(runs.exact_decisions, runs.twin_decisions)
        boundary = runs.exact.boundary
        if runs.twin is None or _layout(runs.twin.boundary) != _layout(boundary):
            pairs = matched.get(_BOUNDARY, [])
            flipped = [
                _evidence("the grown boundary", t, e)
                for t, e in pairs
                if e is not None and e.sign != t.sign
            ]
            unproven = [_evidence("the grown boundary", t, e) for t, e in pairs if not t.certified]
            problem = runs.failure or "the float twin's grown boundary differs from the exact one"
            if flipped or unproven:
                evidence = flipped[0] if flipped else tightest(unproven)
                return Judgement("within rounding", evidence, f"{problem}: {evidence}")
            return Judgement("decisive", None, problem)
        scopes = _scopes(boundary, key)
        subject = " and ".join(feature_text(f) for f in features_of(key))
        if isinstance(scopes, str):
            return Judgement("decisive", None, scopes)
        pairs = [pair for scope in scopes for pair in matched.get(scope, [])]
        if not pairs:
            return Judgement("decisive", None, f"{subject} are not a candidate pair")
        items = [_evidence(subject, twin, exact) for twin, exact in pairs]
        unproven = [item for item in items if not item.proven]
        if unproven:
            item = tightest(unproven)
            return Judgement("within rounding", item, f"{item}, within its bound")
        if claimed_type is None:
            item = tightest(items)
            return Judgement(
                "decisive",
                item,
                f"every decision is beyond its float error bound; the tightest is {item}",
            )
        return Judgement(
            "decisive",
            items[-1],
            f"{items[-1]}: the test that rejects it, and the float sign is proven",
        )


def disc_keys(analysis: DiscAnalysis) -> dict[Key, int]:
    """The analysis' equilibria as harness keys (features named on the grown boundary)."""
    boundary = analysis.boundary
    found: dict[Key, int] = {}
    for grasp in analysis.grasps:
        first = _corner_name(boundary, boundary.corners[grasp.first])
        second = (
            _corner_name(boundary, boundary.corners[grasp.second])
            if grasp.type == 1
            else boundary.piece_key(grasp.second)
        )
        found[(GraspKind(grasp.kind), frozenset((first, second)))] = grasp.type
    for other in analysis.others:
        names = frozenset(
            _corner_name(boundary, boundary.corners[i])
            if part == "corner"
            else boundary.piece_key(i)
            for part, i in other.features
        )
        found[(GraspKind.SQUEEZING, names)] = other.type
    return found


def _corner_name(boundary: GrownBoundary, corner: GrownCorner) -> FeatureName:
    vertex = boundary.corner_vertex(corner)
    if vertex is not None:
        return ("vertex", vertex)
    return ("corner", (boundary.piece_key(corner.index - 1), boundary.piece_key(corner.index)))


def _layout(boundary: GrownBoundary) -> tuple[Any, ...]:
    """The grown boundary's combinatorics: its pieces' sources and its corners' origins."""
    return tuple((boundary.piece_key(c.index), c.origin) for c in boundary.corners)


def _corner_key(boundary: GrownBoundary, name: FeatureName) -> Scope | None:
    for corner in boundary.corners:
        if corner.reflex and _corner_name(boundary, corner) == name:
            return boundary.corner_key(corner)
    return None


def _scopes(boundary: GrownBoundary, key: Key) -> list[Scope] | str:
    """The scopes in which the analysis tests this candidate, or why there are none."""
    first, second = features_of(key)
    corners = [f for f in (first, second) if f[0] in ("vertex", "corner")]
    pieces = [f for f in (first, second) if f[0] in ("edge", "arc")]
    keys = {f: _corner_key(boundary, f) for f in corners}
    present = {boundary.piece_key(i) for i in range(len(boundary.pieces))}
    for name in corners:
        if keys[name] is None:
            return f"{feature_text(name)} is not a corner of the grown boundary"
    for name in pieces:
        if name not in present:
            return f"{feature_text(name)} is not a piece of the grown boundary"
    if len(corners) == 2:
        a, b = keys[corners[0]], keys[corners[1]]
        return [("type 1", a, b), ("type 1", b, a)]
    if len(corners) == 1 and pieces[0][0] == "edge":
        return [("type 2", keys[corners[0]], pieces[0])]
    if len(corners) == 1:
        return [("type 5", pieces[0], keys[corners[0]])]
    return [("pieces", pieces[0], pieces[1]), ("pieces", pieces[1], pieces[0])]


def _matched(
    exact: list[ExactDecision], twin: list[Decision]
) -> dict[Scope, list[tuple[Decision, ExactDecision | None]]]:
    """Each twin sign with the exact sign taken at the same place, scope by scope.

    Within a scope both follow the same code path up to the first differing sign; after a
    change of predicate the paths have diverged and the exact side is unknown (None).
    """
    by_scope: dict[Scope, list[ExactDecision]] = defaultdict(list)
    for taken in exact:
        by_scope[taken.scope].append(taken)
    position: dict[Scope, int] = defaultdict(int)
    diverged: set[Scope] = set()
    matched: dict[Scope, list[tuple[Decision, ExactDecision | None]]] = defaultdict(list)
    for decision in twin:
        scope = decision.scope
        index = position[scope]
        position[scope] += 1
        candidates = by_scope.get(scope, [])
        partner = candidates[index] if index < len(candidates) else None
        if partner is None or partner.predicate != decision.predicate or scope in diverged:
            diverged.add(scope)
            partner = None
        matched[scope].append((decision, partner))
    return matched


def _evidence(subject: str, twin: Decision, exact: ExactDecision | None) -> Evidence:
    if exact is None:
        text, nearest = "unknown (the exact run took another path)", float("nan")
    else:
        text, nearest = str(exact.value), float(exact.value)
    return Evidence(
        subject, twin.predicate, "", twin.value, twin.bound, text, nearest, twin.certified
    )
