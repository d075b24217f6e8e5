"""The checker's verdicts, interval errors and ranking one grasp at a time: the reference.

This is the checker as it was before it worked a column at a time: grasps matched by
building every exact and float grasp object, each grasp's decisions built on one-element
arrays by :func:`~exactcap.robustness.verdicts.deciding_records` (Fractions for the exact
values), interval errors from the exact :class:`~exactcap.grasps.intervals.CapturingInterval`
in ``Fraction`` arithmetic, and every adjacent ranking pair compared exactly. The tests
hold the columnar checker to it.
"""

from __future__ import annotations

import itertools
import math
from fractions import Fraction
from typing import Any

from exactcap.arithmetic.radicals import compare_sqrt_differences, nearest_float
from exactcap.geometry.float_kernel import UNIT_ROUNDOFF
from exactcap.grasps.analysis import Analysis
from exactcap.grasps.model import EdgeFeature, Grasp
from exactcap.robustness.float_twin import FloatAnalysis, FloatGrasp, FloatInterval
from exactcap.robustness.inversions import interval_exact
from exactcap.robustness.twin_ring import TwinRing, feature_identity
from exactcap.robustness.verdicts import GraspCheck, IntervalError, deciding_records


def reference_grasp_checks(
    ring: TwinRing, exact: Analysis, twin: FloatAnalysis
) -> list[GraspCheck]:
    """Every grasp of either side with its verdict, one at a time."""
    pairs: dict[Any, list[Any]] = {}
    for grasp in exact.grasps:
        pairs.setdefault((grasp.kind, feature_identity(grasp.features)), [None, None])[0] = grasp
    for float_grasp in twin.grasps:
        key = (float_grasp.kind, feature_identity(ring.float_features(float_grasp)))
        pairs.setdefault(key, [None, None])[1] = float_grasp
    checks = [_check(ring, kind, e, f) for (kind, _), (e, f) in pairs.items()]
    order = {"both": 0, "exact only": 1, "float only": 2}
    checks.sort(
        key=lambda c: (
            order[c.found_by],
            tuple((isinstance(f, EdgeFeature), f.index) for f in c.features),
        )
    )
    return checks


def _check(
    ring: TwinRing, kind: Any, exact_grasp: Grasp | None, float_grasp: FloatGrasp | None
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
        verdict = "wrong"
    elif any(d.status == "fragile" for d in decisions):
        verdict = "fragile"
    else:
        verdict = "certified"
    return GraspCheck(kind, features, exact_type, float_type, verdict, tuple(decisions), interval)  # type: ignore[arg-type]


def _sqrt_error(approximation: float, square: Fraction) -> tuple[float, float]:
    if not math.isfinite(approximation):
        return math.inf, math.inf
    if square == 0:
        return abs(approximation), (math.inf if approximation else 0.0)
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
    exact_witness, float_witness = exact.interval.witness, twin.interval.witness
    same = (
        kept[float_witness.endpoint] == exact_witness.endpoint
        and float_witness.nearest == exact_witness.nearest
    )
    return IntervalError(lo_abs, lo_rel, hi_abs, hi_rel, same)


def reference_inversions(
    ring: TwinRing, exact: Analysis, twin: FloatAnalysis
) -> tuple[list[tuple[Any, Any]], int]:
    """The twin's ranking pairs the exact widths order the other way (as ``(upper, lower)``
    features of the twin's order) and the number of adjacent comparisons not certified."""
    exact_ranked = {feature_identity(g.features): g for g in exact.ranked}
    common = [
        (exact_ranked[key], g)
        for g in twin.ranked
        if (key := feature_identity(ring.float_features(g))) in exact_ranked
    ]
    inverted, uncertified = [], 0
    for (exact_a, float_a), (exact_b, float_b) in itertools.pairwise(common):
        ia, ib, fa, fb = exact_a.interval, exact_b.interval, float_a.interval, float_b.interval
        assert ia is not None and ib is not None and fa is not None and fb is not None
        separated = fa.width - fb.width > _width_bound(fa) + _width_bound(fb)
        tie = (fa.lo_squared, fa.hi_squared) == (fb.lo_squared, fb.hi_squared) and (
            interval_exact(ring, float_a) and interval_exact(ring, float_b)
        )
        uncertified += not (separated or tie)
        if compare_sqrt_differences(ia.hi_squared, ia.lo_squared, ib.hi_squared, ib.lo_squared) < 0:
            inverted.append((exact_a.features, exact_b.features))
    return inverted, uncertified


def _width_bound(interval: FloatInterval) -> float:
    lo, hi = interval.lo, interval.hi
    if not (math.isfinite(lo) and math.isfinite(hi)):
        return math.inf
    return 64 * UNIT_ROUNDOFF * (abs(lo) + abs(hi)) * 4 + 2.0**-1000
