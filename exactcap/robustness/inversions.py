"""The twin's ranking against the exact one: inversions and unproven comparisons.

Grasps both sides ranked are taken in the twin's order; each adjacent pair is compared by
the exact widths (:func:`exactcap.arithmetic.radicals.compare_sqrt_differences`): an
exact order against the twin's is an *inversion*. Independently, each adjacent comparison
the twin made is *certified* when the float widths are separated by more than their error
bounds, or tie with both intervals computed without rounding (checked by error-free
transformations, as a float program could check itself). O(g) vectorised comparisons for
g ranked grasps; exact work only for pairs whose width enclosures overlap.
"""

from __future__ import annotations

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
from exactcap.robustness.twin_ring import TwinRing
from exactcap.robustness.verdicts import GraspChecks

__all__ = ["RankingInversion", "interval_exact", "ranking_inversions"]


@dataclass(frozen=True, slots=True)
class RankingInversion:
    """Two ranked grasps the twin orders against the exact widths."""

    wider: tuple[Feature, Feature]
    narrower: tuple[Feature, Feature]
    exact_widths: tuple[float, float]
    float_widths: tuple[float, float]


def ranking_inversions(
    ring: TwinRing, exact: Analysis, twin: FloatAnalysis, checks: GraspChecks, max_listed: int
) -> tuple[tuple[RankingInversion, ...], int]:
    """Adjacent pairs of the twin's ranking: inversions and uncertified comparisons.

    The grasps both sides ranked are those with an interval on both sides
    (``checks.errors``), taken in the twin's order. The exact order of each adjacent pair
    is read from the exact table's enclosures of the squared ends where the widths they
    enclose are apart, and decided exactly otherwise.
    """
    positions = checks.errors.positions
    twin_rows = checks.pairs.twin_row[positions]
    order = np.argsort(twin_rows, kind="stable")
    twin_rows, exact_rows = twin_rows[order], checks.pairs.exact_row[positions][order]
    rows = twin.rows
    with np.errstate(all="ignore"):
        lo, hi = np.sqrt(rows.lo2[twin_rows]), np.sqrt(rows.hi2[twin_rows])
        widths = hi - lo
        # A generous bound on the twin's width error: relative 64u on each end plus input
        # error. The ends are a minimum of a few squared distances, each a form (relative
        # error below 6u of its magnitude sum) or a quotient of forms; roots add u.
        bounds = np.where(
            np.isfinite(lo) & np.isfinite(hi),
            64 * UNIT_ROUNDOFF * (np.abs(lo) + np.abs(hi)) * 4 + 2.0**-1000,
            np.inf,
        )
        separated = widths[:-1] - widths[1:] > bounds[:-1] + bounds[1:]
    same_ends = (rows.lo2[twin_rows[:-1]] == rows.lo2[twin_rows[1:]]) & (
        rows.hi2[twin_rows[:-1]] == rows.hi2[twin_rows[1:]]
    )
    uncertified = 0
    for k in np.flatnonzero(~separated):
        tie = bool(same_ends[k]) and all(
            interval_exact(ring, twin.grasp(int(twin_rows[j]))) for j in (k, k + 1)
        )
        uncertified += not tie
    exact_order = _exact_order(exact, exact_rows)
    inversions = [
        _inversion(exact, twin, int(exact_rows[k]), int(exact_rows[k + 1]), widths, k)
        for k in np.flatnonzero(exact_order < 0)[:max_listed]
    ]
    return tuple(inversions), uncertified


def _exact_order(exact: Analysis, rows: np.ndarray) -> np.ndarray:
    """Sign of ``width(rows[k]) - width(rows[k + 1])`` for each adjacent pair, exactly.

    Width enclosures from the table's squared-end enclosures (square roots and the
    difference widened by an ulp each way) decide the pairs they separate;
    :func:`~exactcap.arithmetic.radicals.compare_sqrt_differences` decides the rest.
    """
    table, ring = exact.table, exact.polygon.ring
    lo2, hi2 = table.lo2[rows], table.hi2[rows]
    with np.errstate(all="ignore"):
        low = np.nextafter(
            np.nextafter(np.sqrt(hi2[:, 0]), -np.inf) - np.nextafter(np.sqrt(lo2[:, 1]), np.inf),
            -np.inf,
        )
        high = np.nextafter(
            np.nextafter(np.sqrt(hi2[:, 1]), np.inf) - np.nextafter(np.sqrt(lo2[:, 0]), -np.inf),
            np.inf,
        )
    valid = np.isfinite(low) & np.isfinite(high) & (lo2[:, 0] >= 0)
    signs = np.zeros(max(len(rows) - 1, 0), dtype=np.int8)
    both = valid[:-1] & valid[1:]
    signs[both & (low[:-1] > high[1:])] = 1
    signs[both & (high[:-1] < low[1:])] = -1
    for k in np.flatnonzero(signs == 0):
        first = table.interval(ring, int(rows[k]))
        second = table.interval(ring, int(rows[k + 1]))
        assert first is not None and second is not None
        signs[k] = compare_sqrt_differences(
            first.hi_squared, first.lo_squared, second.hi_squared, second.lo_squared
        )
    return signs


def _inversion(
    exact: Analysis, twin: FloatAnalysis, above: int, below: int, widths: np.ndarray, k: int
) -> RankingInversion:
    """The twin ranks exact row ``above`` over ``below``, which is wider."""
    narrower, wider = exact.grasps[above], exact.grasps[below]
    assert narrower.interval is not None and wider.interval is not None
    return RankingInversion(
        wider.features,
        narrower.features,
        (wider.interval.width, narrower.interval.width),
        (float(widths[k + 1]), float(widths[k])),
    )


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
