"""The twin's ranking against the exact one: inversions and unproven comparisons.

Grasps both sides ranked are taken in the twin's order; each adjacent pair is compared by
the exact widths (:func:`exactcap.arithmetic.radicals.compare_sqrt_differences`): an
exact order against the twin's is an *inversion*. Independently, each adjacent comparison
the twin made is *certified* when the float widths are separated by more than their error
bounds, or tie with both intervals computed without rounding (checked by error-free
transformations, as a float program could check itself). O(g) comparisons for g ranked
grasps, each O(1) exact work.
"""

from __future__ import annotations

import itertools
import math
from dataclasses import dataclass
from fractions import Fraction
from typing import Any

import numpy as np

from exactcap.arithmetic.radicals import compare_sqrt_differences
from exactcap.geometry.float_kernel import (
    UNIT_ROUNDOFF,
    Form,
    difference,
    dot_form,
    evaluated_exactly,
    value,
)
from exactcap.grasps.analysis import Analysis
from exactcap.grasps.decisions import line_candidate_forms, ray_candidate_forms
from exactcap.grasps.model import Feature, VertexFeature
from exactcap.robustness.float_twin import FloatAnalysis, FloatGrasp
from exactcap.robustness.twin_ring import TwinRing, feature_identity

__all__ = ["RankingInversion", "interval_exact", "ranking_inversions"]


@dataclass(frozen=True, slots=True)
class RankingInversion:
    """Two ranked grasps the twin orders against the exact widths."""

    wider: tuple[Feature, Feature]
    narrower: tuple[Feature, Feature]
    exact_widths: tuple[float, float]
    float_widths: tuple[float, float]


def ranking_inversions(
    ring: TwinRing, exact: Analysis, twin: FloatAnalysis, max_listed: int
) -> tuple[tuple[RankingInversion, ...], int]:
    """Adjacent pairs of the twin's ranking: inversions and uncertified comparisons."""
    exact_ranked = {feature_identity(g.features): g for g in exact.ranked}
    common = [
        (exact_ranked[key], g)
        for g in twin.ranked
        if (key := feature_identity(ring.float_features(g))) in exact_ranked
    ]
    inversions: list[RankingInversion] = []
    uncertified = 0
    for (exact_a, float_a), (exact_b, float_b) in itertools.pairwise(common):
        ia, ib = exact_a.interval, exact_b.interval
        fa, fb = float_a.interval, float_b.interval
        assert ia is not None and ib is not None and fa is not None and fb is not None
        separated = fa.width - fb.width > _width_bound(float_a) + _width_bound(float_b)
        proven_tie = (fa.lo_squared, fa.hi_squared) == (fb.lo_squared, fb.hi_squared) and (
            interval_exact(ring, float_a) and interval_exact(ring, float_b)
        )
        if not (separated or proven_tie):
            uncertified += 1
        order = compare_sqrt_differences(ia.hi_squared, ia.lo_squared, ib.hi_squared, ib.lo_squared)
        if order < 0 and len(inversions) < max_listed:
            inversions.append(
                RankingInversion(
                    exact_b.features,
                    exact_a.features,
                    (ib.width, ia.width),
                    (fb.width, fa.width),
                )
            )
    return tuple(inversions), uncertified


def interval_exact(ring: TwinRing, grasp: FloatGrasp) -> bool:
    """Whether the twin computed both squared ends of this interval without rounding.

    Checked the way a float program could check itself: every form by error-free
    transformations, each square and quotient by multiplying back, on inputs that are
    exactly the user's numbers. Then equal squared ends prove equal widths.
    """
    with np.errstate(all="ignore"):
        return _interval_exact(ring, grasp)


def _interval_exact(twin: TwinRing, grasp: FloatGrasp) -> bool:
    ring, xs, ys = twin.ring, twin.ring.xs, twin.ring.ys
    size = ring.size
    first, second = grasp.features
    m = twin.ring_of_user[twin.kept[first.index]]
    forms: list[Form] = []
    quotients: list[tuple[Form, Form]] = []
    if isinstance(second, VertexFeature):
        n = twin.ring_of_user[twin.kept[second.index]]
        w = difference(xs, ys, n, m)
        forms.append(dot_form(w, w))
        rays = [(e, m) for e in ((n - 1) % size, (n + 1) % size)]
        rays += [(e, n) for e in ((m - 1) % size, (m + 1) % size)]
    else:
        j = twin.ring_edge_of_twin_edge[second.index]
        b = (j + 1) % size
        rays = [(j, m), (b, m)]
        for point in (m, (m - 1) % size, (m + 1) % size):
            quotients.append(line_candidate_forms(xs, ys, point, j, b))
    for endpoint, apex in rays:
        for through in ((apex - 1) % size, (apex + 1) % size):
            branch, apex_distance2, cross, length2 = ray_candidate_forms(
                xs, ys, endpoint, apex, through
            )
            forms.append(branch)
            if float(value(branch)) <= 0:
                forms.append(apex_distance2)
            else:
                quotients.append((cross, length2))
    for numerator, denominator in quotients:
        forms += [numerator, denominator]
        c, squared_length = float(value(numerator)), float(value(denominator))
        square = c * c
        if Fraction(square) != Fraction(c) ** 2:
            return False
        if Fraction(square / squared_length) * Fraction(squared_length) != Fraction(square):
            return False
    flags = _inputs_exact_ring(twin.flag_x, twin.flag_y)
    return all(bool(evaluated_exactly(form)) for form in forms) and flags


def _inputs_exact_ring(flag_x: Any, flag_y: Any) -> bool:
    """Whether every coordinate the twin saw is exactly the user's number."""
    return bool(np.all(flag_x) and np.all(flag_y))


def _width_bound(grasp: FloatGrasp) -> float:
    """A generous bound on the twin's width error: relative 64u on each end plus input error.

    The interval ends are a minimum of a few squared distances, each a form (relative error
    below 6u of its magnitude sum) or a quotient of forms; their square roots add u.
    """
    assert grasp.interval is not None
    lo, hi = grasp.interval.lo, grasp.interval.hi
    if not (math.isfinite(lo) and math.isfinite(hi)):
        return math.inf
    return 64 * UNIT_ROUNDOFF * (abs(lo) + abs(hi)) * 4 + 2.0**-1000
