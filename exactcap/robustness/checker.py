"""The robustness checker: the float twin next to the exact core, every decision accounted for.

:func:`check` runs the exact analysis of a polygon and the float twin on the nearest doubles
of its coordinates (what a float user's program sees), then, for every decision the twin
made, decides whether it is *certified*: provably the same as the exact decision, either
because the float value is beyond its static error bound (:func:`exactcap.geometry.float_kernel.
static_bound`), or because error-free transformations show the float evaluation was exact
on exactly representable inputs. A decision that is not certified is *fragile* when it
happens to agree with the exact one and *flipped* when it does not; the exact value of the
same expression on the exact input says which.

Reported: grasps found by both, only by the exact core, only by the twin; type mismatches;
per grasp a verdict (``certified``, ``fragile`` or ``wrong``) with its deciding predicates;
capturing-interval errors of the twin against the exact ends; inversions of the ranking by
width; and a census of all candidate decisions (so that a correct rejection that was luck
is visible too). The exit status of ``exactcap check`` is 0 only when every decision is
certified and nothing disagrees.

The pieces, one job each: :mod:`~exactcap.robustness.twin_ring` (the twin's ring in three
arithmetics), :mod:`~exactcap.robustness.decision_records` (one decision judged),
:mod:`~exactcap.robustness.verdicts` (grasps), :mod:`~exactcap.robustness.census` (every
candidate) and :mod:`~exactcap.robustness.inversions` (the ranking).

Cost: the twin plus vectorised passes over all O(n**2) candidates (the census) and over
the grasps found (verdicts, interval errors, ranking), with exact arithmetic only for the
decisions within their bounds, the interval errors (O(1) integer work a grasp) and the
records listed. At n = 600 (a random star, 78,000 grasps) about 5x the exact analysis.
"""

from __future__ import annotations

from collections.abc import Iterable
from dataclasses import dataclass
from fractions import Fraction

from exactcap.arithmetic.radicals import nearest_float
from exactcap.geometry.polygon import Polygon
from exactcap.grasps.analysis import Analysis, analyse
from exactcap.grasps.model import StretchingChoice
from exactcap.robustness.census import CandidateCensus, census
from exactcap.robustness.decision_records import DecisionRecord, is_exactly
from exactcap.robustness.float_twin import FloatAnalysis, float_analyse
from exactcap.robustness.inversions import RankingInversion, ranking_inversions
from exactcap.robustness.twin_ring import TwinRing
from exactcap.robustness.verdicts import GraspCheck, GraspChecks, IntervalError, grasp_checks

__all__ = [
    "CandidateCensus",
    "CheckReport",
    "DecisionRecord",
    "GraspCheck",
    "GraspChecks",
    "IntervalError",
    "RankingInversion",
    "check",
]


@dataclass(frozen=True)
class CheckReport:
    """Everything :func:`check` found; :attr:`exit_code` is the command's exit status."""

    polygon: Polygon
    eps: float
    inexact_coordinates: tuple[tuple[int, str, Fraction, float], ...]
    grasps: GraspChecks
    census: CandidateCensus
    ring_decisions: tuple[DecisionRecord, ...]
    inversions: tuple[RankingInversion, ...]
    uncertified_comparisons: int
    exact: Analysis
    twin: FloatAnalysis
    types: frozenset[int] | None = None
    top: int = 0

    @property
    def ok(self) -> bool:
        """True when every float decision is certified and nothing disagrees."""
        return (
            not len(self.grasps.not_certified())
            and not self.census.fragile
            and self.census.certified == self.census.total
            and all(d.status == "certified" for d in self.ring_decisions)
            and not self.inversions
            and self.uncertified_comparisons == 0
        )

    @property
    def exit_code(self) -> int:
        return 0 if self.ok else 1


def check(
    polygon: Polygon,
    *,
    eps: float = 0.0,
    include_stretching: StretchingChoice = "immobilizing",
    max_listed: int = 20,
    types: Iterable[int] | None = None,
    top: int = 0,
) -> CheckReport:
    """Compare the float twin with the exact core on ``polygon`` (see the module docstring).

    ``types`` restricts both searches, and the census, to some grasp types (default all);
    ``top > 0`` judges only the grasps among the first ``top`` of either side's output
    order (the census still covers every candidate). ``max_listed`` bounds the
    uncertified candidates and the ranking inversions listed.
    """
    chosen = None if types is None else frozenset(int(t) for t in types)
    exact = analyse(polygon, include_stretching=include_stretching, types=chosen)
    kept = sorted(polygon.ring.user_vertex)
    exact_points = [polygon.vertices[i] for i in kept]
    doubles = [(nearest_float(x), nearest_float(y)) for x, y in exact_points]
    inexact = tuple(
        (kept[i], axis, exact_value, double)
        for i, (point, pair) in enumerate(zip(exact_points, doubles, strict=True))
        for axis, exact_value, double in zip("xy", point, pair, strict=True)
        if not is_exactly(double, exact_value)
    )
    twin = float_analyse(doubles, eps=eps, include_stretching=include_stretching, types=chosen)
    ring = TwinRing(polygon, twin.ring, exact_points, kept, eps)
    grasps = grasp_checks(ring, exact, twin, top)
    candidates = census(ring, max_listed, chosen)
    inversions, uncertified = ranking_inversions(ring, exact, twin, grasps, max_listed)
    return CheckReport(
        polygon,
        eps,
        inexact,
        grasps,
        candidates,
        ring.ring_records,
        inversions,
        uncertified,
        exact,
        twin,
        chosen,
        top,
    )
