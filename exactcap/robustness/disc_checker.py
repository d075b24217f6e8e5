"""``exactcap check --radius R``: the disc-finger float twin against the exact analysis.

The float twin is the exact algorithm itself (:mod:`exactcap.discs.grown`,
:mod:`exactcap.discs.grasps`) run in a
:class:`~exactcap.arithmetic.bounded_floats.FloatContext`: every operation is the float64
operation a float implementation performs, on the nearest doubles of the input, and carries
a proven bound on its error. The exact reference runs the same code with the same inputs
lifted into a logging :class:`~exactcap.arithmetic.surds.SqrtTower`, without the
bounding-box prefilters, so both runs take their signs in the same order: within each scope
(the grown boundary, one grasp candidate, the ranking) the first position where the signs
differ is the decision that flipped, and its exact value is known.

Verdicts, per grasp (immobilizing or not) found by either side:

- ``wrong``: found by one side only, or with a different type, kind or interval coverage;
  the flipped decision is named where one was found;
- ``fragile``: found by both, but some decision of the grown boundary or of its own candidate
  is within its error bound (so the agreement is luck, not proof);
- ``certified``: found by both, and every decision it rests on is beyond its bound.

Exit code 0 when every float decision is certified and nothing is wrong, else 1.

Complexity: that of the analysis without prefilters, O(p^2) pieces and candidates, twice.
"""

from __future__ import annotations

import math
from collections import defaultdict
from dataclasses import dataclass, field
from fractions import Fraction
from typing import Any, Literal

from exactcap.arithmetic.bounded_floats import Decision, FloatContext
from exactcap.arithmetic.rationals import to_rational
from exactcap.arithmetic.surds import ExactDecision, SqrtTower
from exactcap.discs.grasps import DiscAnalysis, DiscEquilibrium, DiscGrasp, analyse_grown
from exactcap.discs.grown import build_grown_boundary
from exactcap.errors import ExactcapError
from exactcap.geometry.polygon import Polygon

__all__ = [
    "DiscCheckReport",
    "DiscGraspCheck",
    "DiscRuns",
    "Flip",
    "check_disc",
    "run_disc_twin",
    "scope_text",
]

Verdict = Literal["certified", "fragile", "wrong"]


@dataclass(frozen=True)
class Flip:
    """A float sign that differs from the exact one, in the same place of the same code."""

    scope: str
    predicate: str
    float_value: float
    bound: float
    exact_value: str
    exact_sign: int


@dataclass(frozen=True)
class DiscGraspCheck:
    """One grasp of either side, with its verdict and errors."""

    type: int
    kind: str
    features: str
    verdict: Verdict
    in_exact: bool
    in_float: bool
    finger_error: float | None
    lo_error: tuple[float, float] | None
    hi_error: tuple[float, float] | None
    reason: str
    flip: Flip | None = None


@dataclass
class DiscCheckReport:
    """Everything ``exactcap check --radius`` reports."""

    name: str | None
    radius: Fraction
    exact_pieces: int
    float_pieces: int | None
    float_failure: str | None
    decisions: int
    uncertified: int
    boundary_flip: Flip | None
    grasps: list[DiscGraspCheck] = field(default_factory=list)
    ranking_inversions: int = 0
    undecided: list[Decision] = field(default_factory=list)

    @property
    def exit_code(self) -> int:
        """0 when every float decision is certified and nothing is wrong, else 1."""
        wrong = any(g.verdict == "wrong" for g in self.grasps)
        clean = self.uncertified == 0 and self.float_failure is None and not wrong
        return 0 if clean else 1


@dataclass(frozen=True)
class DiscRuns:
    """The exact analysis and the float twin of one polygon, with every sign each took.

    ``twin`` is None when the float twin failed (``failure`` says how). The two decision
    lists are in the order taken; within a scope they follow the same code path until the
    first sign that differs.
    """

    exact: DiscAnalysis
    twin: DiscAnalysis | None
    failure: str | None
    exact_decisions: list[ExactDecision]
    twin_decisions: list[Decision]


def run_disc_twin(polygon: Polygon, radius: object, *, include_stretching: bool = True) -> DiscRuns:
    """The exact analysis (logging its signs) and the float twin on the nearest doubles.

    Both run without the bounding-box prefilters, so they take their signs in the same
    order. Cost: two analyses of the grown boundary without prefilters.
    """
    r = to_rational(radius)
    tower = SqrtTower()
    tower.record_decisions()
    exact_points = [(tower(x), tower(y)) for x, y in polygon.ring.points]
    exact_boundary = build_grown_boundary(
        polygon, r, tower, exact_points, tower(r), prefilter=False
    )
    exact = analyse_grown(exact_boundary, include_stretching=include_stretching)
    context = FloatContext()
    float_points = [(context(x), context(y)) for x, y in polygon.ring.points]
    twin: DiscAnalysis | None = None
    failure = None
    try:
        twin_boundary = build_grown_boundary(
            polygon, r, context, float_points, context(r), prefilter=False
        )
        twin = analyse_grown(twin_boundary, include_stretching=include_stretching)
    except (ExactcapError, ZeroDivisionError, ValueError, OverflowError) as error:
        failure = f"the float twin failed: {error}"
    assert tower.decisions is not None
    return DiscRuns(exact, twin, failure, tower.decisions, context.decisions)


def check_disc(
    polygon: Polygon, radius: object, *, include_stretching: bool = True
) -> DiscCheckReport:
    """Run the exact analysis and the float twin with discs of radius ``radius``; compare."""
    r = to_rational(radius)
    runs = run_disc_twin(polygon, r, include_stretching=include_stretching)
    exact, twin, failure = runs.exact, runs.twin, runs.failure
    exact_boundary = exact.boundary
    flips = _flips(runs.exact_decisions, runs.twin_decisions)
    uncertified_scopes = {d.scope for d in runs.twin_decisions if not d.certified}
    report = DiscCheckReport(
        polygon.name,
        r,
        len(exact_boundary.pieces),
        None if twin is None else len(twin.boundary.pieces),
        failure,
        len(runs.twin_decisions),
        sum(not d.certified for d in runs.twin_decisions),
        flips.get(("grown boundary",)),
    )
    exact_items = _items(exact)
    twin_items = _items(twin) if twin is not None else {}
    shaky_boundary = ("grown boundary",) in uncertified_scopes
    for key in sorted(set(exact_items) | set(twin_items), key=_sort_key):
        report.grasps.append(
            _judge(key, exact_items.get(key), twin_items.get(key), exact, twin, flips,
                   uncertified_scopes, shaky_boundary, failure)
        )  # fmt: skip
    if twin is not None:
        report.ranking_inversions = _inversions(exact, twin)
    report.undecided = [d for d in runs.twin_decisions if not d.certified]
    return report


# -- matching --------------------------------------------------------------------------------
Item = tuple[DiscGrasp | DiscEquilibrium, tuple[object, ...]]


def _items(analysis: DiscAnalysis) -> dict[tuple[object, ...], Item]:
    boundary = analysis.boundary
    found: dict[tuple[object, ...], Item] = {}
    for grasp in analysis.grasps:
        m = boundary.corner_key(boundary.corners[grasp.first])
        if grasp.type == 1:
            n = boundary.corner_key(boundary.corners[grasp.second])
            key: tuple[object, ...] = (1, grasp.kind, frozenset((m, n)))
            scope: tuple[object, ...] = ("type 1", m, n)
        else:
            piece = boundary.piece_key(grasp.second)
            key, scope = (2, grasp.kind, m, piece), ("type 2", m, piece)
        found[key] = (grasp, scope)
    for other in analysis.others:
        features = tuple(
            boundary.corner_key(boundary.corners[i]) if kind == "corner" else boundary.piece_key(i)
            for kind, i in other.features
        )
        if other.type == 5:
            scope = ("type 5", *features)
        else:  # the search names a piece pair in boundary order (an arc may follow its edge)
            ordered = sorted(i for _, i in other.features)
            scope = ("pieces", *(boundary.piece_key(i) for i in ordered))
        found[(other.type, "squeezing", frozenset(features))] = (other, scope)
    return found


def _sort_key(key: tuple[object, ...]) -> str:
    """A deterministic order of item keys: a ``frozenset``'s repr follows the hash seed, so
    its members are written sorted instead."""
    return repr(
        tuple(sorted(map(repr, part)) if isinstance(part, frozenset) else part for part in key)
    )


def _flips(exact: list[ExactDecision], twin: list[Decision]) -> dict[tuple[object, ...], Flip]:
    by_scope_exact: dict[tuple[object, ...], list[ExactDecision]] = defaultdict(list)
    by_scope_twin: dict[tuple[object, ...], list[Decision]] = defaultdict(list)
    for e in exact:
        by_scope_exact[e.scope].append(e)
    for t in twin:
        by_scope_twin[t.scope].append(t)
    flips = {}
    for scope, twins in by_scope_twin.items():
        for e, t in zip(by_scope_exact.get(scope, []), twins, strict=False):
            if e.predicate != t.predicate:
                break  # the paths diverged earlier, in another scope
            if e.sign != t.sign:
                flips[scope] = Flip(
                    scope_text(scope), t.predicate, t.value, t.bound, str(e.value), e.sign
                )
                break
    return flips


def scope_text(scope: tuple[object, ...]) -> str:
    return " ".join(str(part) for part in scope)


def _describe(analysis: DiscAnalysis, item: DiscGrasp | DiscEquilibrium) -> str:
    boundary = analysis.boundary
    if isinstance(item, DiscGrasp):
        first = boundary.describe_corner(boundary.corners[item.first])
        second = (
            boundary.describe_corner(boundary.corners[item.second])
            if item.type == 1
            else boundary.describe_piece(item.second)
        )
        return f"{first}; {second}"
    parts = [
        boundary.describe_corner(boundary.corners[i])
        if kind == "corner"
        else boundary.describe_piece(i)
        for kind, i in item.features
    ]
    return "; ".join(parts)


def _errors(exact_item: Any, twin_item: Any) -> tuple[float | None, Any, Any]:
    finger_error = None
    if exact_item.fingers is not None and twin_item.fingers is not None:
        finger_error = max(
            abs(float(e) - float(t))
            for ef, tf in zip(exact_item.fingers, twin_item.fingers, strict=True)
            for e, t in zip(ef, tf, strict=True)
        )
    lo_error = hi_error = None
    exact_interval = getattr(exact_item, "interval", None)
    twin_interval = getattr(twin_item, "interval", None)
    if exact_interval is not None and twin_interval is not None:
        lo_error = _error(float(exact_interval.lo), float(twin_interval.lo))
        hi_error = _error(float(exact_interval.hi), float(twin_interval.hi))
    return finger_error, lo_error, hi_error


def _error(exact: float, approximate: float) -> tuple[float, float]:
    absolute = abs(approximate - exact)
    return absolute, absolute / abs(exact) if exact else math.inf


def _judge(
    key: tuple[object, ...],
    exact_item: Item | None,
    twin_item: Item | None,
    exact: DiscAnalysis,
    twin: DiscAnalysis | None,
    flips: dict[tuple[object, ...], Flip],
    uncertified: set[tuple[object, ...]],
    shaky_boundary: bool,
    failure: str | None,
) -> DiscGraspCheck:
    type_, kind = int(key[0]), str(key[1])  # type: ignore[call-overload]
    if exact_item is None or twin_item is None:
        present = exact_item or twin_item
        assert present is not None
        where = exact if exact_item is not None else twin
        assert where is not None
        scope = present[1]
        flip = flips.get(scope) or flips.get(("grown boundary",))
        side = "exact" if exact_item is not None else "float"
        reason = failure or f"found by the {side} analysis only"
        return DiscGraspCheck(type_, kind, _describe(where, present[0]), "wrong",
                              exact_item is not None, twin_item is not None, None, None, None,
                              reason, flip)  # fmt: skip
    assert twin is not None
    exact_grasp, scope = exact_item
    twin_grasp = twin_item[0]
    finger_error, lo_error, hi_error = _errors(exact_grasp, twin_grasp)
    description = _describe(exact, exact_grasp)
    exact_covered = getattr(exact_grasp, "interval", None) is not None
    twin_covered = getattr(twin_grasp, "interval", None) is not None
    if exact_covered != twin_covered:
        aborted = getattr(twin_grasp, "interval_failure", None)
        reason = (
            f"the float twin's interval failed ({aborted})"
            if aborted
            else "the interval is proven on one side only"
        )
        return DiscGraspCheck(type_, kind, description, "wrong", True, True, finger_error,
                              None, None, reason, flips.get(scope))  # fmt: skip
    if shaky_boundary or scope in uncertified:
        place = "the grown boundary" if shaky_boundary else "its own candidate test"
        reason = f"a decision of {place} is within its bound"
        return DiscGraspCheck(type_, kind, description, "fragile", True, True, finger_error,
                              lo_error, hi_error, reason)  # fmt: skip
    return DiscGraspCheck(type_, kind, description, "certified", True, True, finger_error,
                          lo_error, hi_error, "every decision beyond its bound")  # fmt: skip


def _inversions(exact: DiscAnalysis, twin: DiscAnalysis) -> int:
    """Pairs of grasps with proven intervals that the two sides rank in opposite orders."""

    def ranked_keys(analysis: DiscAnalysis) -> list[tuple[object, ...]]:
        key_of = {id(item): key for key, (item, _) in _items(analysis).items()}
        return [key_of[id(g)] for g in analysis.grasps if g.interval is not None]

    position = {key: i for i, key in enumerate(ranked_keys(twin))}
    common = [key for key in ranked_keys(exact) if key in position]
    return sum(
        1 for i, a in enumerate(common) for b in common[i + 1 :] if position[a] > position[b]
    )
