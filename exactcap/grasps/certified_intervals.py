"""Capturing intervals of a block of grasps, certified in floats (paper IV-B).

The eight (type 1) or six (type 2) candidate squared distances of
:func:`exactcap.grasps.intervals.interval_candidates` are computed as float enclosures for
a whole block of accepted pairs at once; the first least one is certified when its
enclosure is separated from the others', and computed in exact integers otherwise. The
engine records the *witness* (which candidate attains ``D*``); exact values are
materialised from the witness on demand (:mod:`exactcap.grasps.table`), as a lazy exact
kernel does.

Complexity: O(1) vectorised float work per grasp, exact work only where enclosures tie.
"""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import Any

import numpy as np

from exactcap.geometry.float_kernel import (
    UNIT_ROUNDOFF,
    Form,
    bound_of,
    difference,
    dot_form,
    evaluated_exactly,
    product_tail,
    value,
)
from exactcap.grasps.decisions import line_candidate_forms, ray_candidate_forms
from exactcap.grasps.intervals import candidate_plan, interval_candidates
from exactcap.grasps.model import GraspType
from exactcap.grasps.policies import UNCERTIFIED, ExactPolicy, FloatPolicy, flags_exact

__all__ = ["IntervalBlock", "interval_block", "rows_with_interval"]


@dataclass
class IntervalBlock:
    """Capturing intervals of accepted pairs: the witness and enclosures of both squares.

    ``witness`` indexes the candidate list of :func:`exactcap.grasps.intervals.interval_candidates`
    (first least candidate). ``lo2``/``hi2`` are ``[low, high]`` float enclosures of
    ``|mn|^2`` and ``D*^2`` in the policy's units (frame units for the exact policy); the
    twin's are points. ``exact`` lists, by position, intervals the exact fallback computed.
    """

    witness: np.ndarray
    lo2: np.ndarray
    hi2: np.ndarray
    exact: dict[int, Any] = field(default_factory=dict)


def _enclosure_of_quotient(
    numerator: np.ndarray,
    numerator_bound: np.ndarray,
    denominator: np.ndarray,
    denominator_bound: np.ndarray,
) -> tuple[np.ndarray, np.ndarray]:
    """Float enclosure of ``c**2 / L`` from ``c`` and ``L`` known to within their bounds."""
    with np.errstate(all="ignore"):
        small = np.maximum(np.abs(numerator) - numerator_bound, 0.0)
        large = np.abs(numerator) + numerator_bound
        low = small * small / (denominator + denominator_bound)
        high_denominator = denominator - denominator_bound
        high = np.where(high_denominator > 0, large * large / high_denominator, np.inf)
        return low * (1 - 8 * UNIT_ROUNDOFF), high * (1 + 8 * UNIT_ROUNDOFF)


def rows_with_interval(kinds: np.ndarray, types: np.ndarray) -> np.ndarray:
    """Positions of the squeezing (kind 0) type-1 and type-2 grasps: those IV-B measures."""
    type12 = (types == int(GraspType.CONCAVE_CONCAVE)) | (types == int(GraspType.CONCAVE_EDGE))
    return np.flatnonzero((kinds == 0) & type12)


def interval_block(
    policy: FloatPolicy | ExactPolicy, shape: str, m: np.ndarray, other: np.ndarray
) -> IntervalBlock:
    """Intervals of squeezing grasps of type 1 (``shape='vertex-vertex'``) or type 2.

    For the twin: float values, the first least candidate as witness. For the exact policy:
    certified enclosures and witnesses. Enclosures come from the static bounds; where they
    leave the first least candidate undecided (ties), a second pass shrinks exactly
    evaluated candidates to points; only what is still undecided is computed in integers.
    """
    count = len(m)
    if isinstance(policy, FloatPolicy):
        lows, _, _ = _candidate_enclosures(policy, shape, m, other, exact_points=False)
        witness = np.argmin(lows, axis=0)
        hi2 = lows[witness, np.arange(count)]
        lo2 = _lo_squared(policy, shape, m, other)
        return IntervalBlock(witness.astype(np.int8), lo2, np.vstack([hi2, hi2]).T)
    lows, highs, same = _candidate_enclosures(policy, shape, m, other, exact_points=False)
    witness, separated = _first_least(lows, highs, same)
    lo2 = _lo_squared(policy, shape, m, other)
    undecided = np.flatnonzero(~separated | ~np.isfinite(lo2).all(axis=1))
    if len(undecided):
        sub_lows, sub_highs, sub_same = _candidate_enclosures(
            policy, shape, m[undecided], other[undecided], exact_points=True
        )
        sub_witness, sub_separated = _first_least(sub_lows, sub_highs, sub_same)
        lows[:, undecided], highs[:, undecided] = sub_lows, sub_highs
        witness[undecided] = sub_witness
        separated[undecided] = sub_separated
    hi2 = np.vstack([lows[witness, np.arange(count)], highs[witness, np.arange(count)]]).T
    policy.stats.interval_grasps += count
    exact: dict[int, Any] = {}
    for position in np.flatnonzero(~separated | ~np.isfinite(lo2).all(axis=1)):
        interval = interval_candidates(
            policy.exact_ring, shape, int(m[position]), int(other[position])
        )
        witness[position] = interval.witness_index
        exact[int(position)] = interval
        policy.stats.interval_fallbacks += 1
    return IntervalBlock(witness.astype(np.int8), lo2, hi2, exact)


def _first_least(
    lows: np.ndarray, highs: np.ndarray, same: np.ndarray | None = None
) -> tuple[np.ndarray, np.ndarray]:
    """The candidate certified to be the first least, and where that is certified.

    Certified when every earlier candidate is strictly larger and every later one is not
    smaller, judged by the enclosures. ``same`` (candidates x grasps) gives identity keys:
    candidates with equal non-negative keys are the same expression on the same inputs
    (one endpoint's distance to one apex), hence exactly equal, whatever their enclosures.
    """
    count = lows.shape[1]
    columns = np.arange(count)
    with np.errstate(invalid="ignore"):
        witness = np.argmin(highs, axis=0)
        best_high = highs[witness, columns]
        order = np.arange(len(lows))[:, None]
        earlier = order < witness[None, :]
        later = order > witness[None, :]
        not_smaller = lows >= best_high
        if same is not None:
            key = same[witness, columns]
            not_smaller |= (same == key[None, :]) & (key[None, :] >= 0)
        separated = np.all(
            np.where(earlier, lows > best_high, True) & np.where(later, not_smaller, True),
            axis=0,
        )
    return witness, separated & np.isfinite(best_high)


def _point_if_exact(
    policy: ExactPolicy, forms: tuple[Form, ...], flag_forms: tuple[Form, ...]
) -> np.ndarray:
    """Where every form was evaluated exactly on exact inputs (elementwise)."""
    exact: Any = True
    for form, flags in zip(forms, flag_forms, strict=True):
        exact = exact & evaluated_exactly(form) & flags_exact(flags, form)
    return np.asarray(exact, dtype=bool)


def _quotient_exact(c: np.ndarray, length: np.ndarray) -> np.ndarray:
    """Where ``c*c`` and ``c*c/length`` were computed without rounding (by multiplying back).

    TwoProduct gives the exact product as ``p + t``: ``c*c`` is exact when its tail is 0,
    and the quotient ``q`` is exact when ``q * length`` is exactly ``c*c`` again.
    """
    with np.errstate(all="ignore"):
        square, square_tail = product_tail(c, c)
        quotient = square / length
        back, back_tail = product_tail(quotient, length)
        exact = (square_tail == 0) & (back == square) & (back_tail == 0)
    return np.asarray(exact & np.isfinite(quotient) & (np.abs(square) < 2.0**996))


def _candidate_enclosures(
    policy: FloatPolicy | ExactPolicy,
    shape: str,
    m: np.ndarray,
    other: np.ndarray,
    exact_points: bool,
) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """Lower and upper enclosures (candidates x grasps) of the IV-B candidates, and keys.

    For the twin both are the float values. With ``exact_points`` the exact policy
    replaces the enclosure of every exactly evaluated candidate by its point value. The
    keys (see :func:`_first_least`) identify apex distances: ``endpoint * size + apex``
    where the branch is certified to be the apex, else a unique negative number.
    """
    ring = policy.ring
    size = ring.size
    xs, ys = ring.xs, ring.ys
    count = len(m)
    exact_policy = isinstance(policy, ExactPolicy)
    plan = candidate_plan(size, shape, m, other)
    lows_out = np.empty((len(plan), count))
    highs_out = np.empty((len(plan), count))
    keys_out = -1 - np.arange(len(plan), dtype=np.int64)[:, None] * np.ones(count, dtype=np.int64)
    with np.errstate(all="ignore"):
        for index, (endpoint, apex, through, line) in enumerate(plan):
            if not (isinstance(apex, int) and apex == -1):
                branch, apex_distance2, cross, length2 = ray_candidate_forms(
                    xs, ys, endpoint, apex, through
                )
                branch_value = value(branch)
                c, length = value(cross), value(length2)
                apex_value = value(apex_distance2)
                if not exact_policy:
                    lows_out[index] = highs_out[index] = np.where(
                        branch_value <= 0, apex_value, c * c / length
                    )
                    continue
                assert isinstance(policy, ExactPolicy)
                flags = ray_candidate_forms(policy.flags_x, policy.flags_y, endpoint, apex, through)
                sign = policy.certified_signs(branch, flags[0], np.atleast_1d(branch_value))
                quotient = c * c / length
                if policy.small_integers:
                    # Every form is exact; only c * c / L rounds (twice).
                    a_low = a_high = apex_value
                    p_low = quotient * (1 - 3 * UNIT_ROUNDOFF)
                    p_high = quotient * (1 + 3 * UNIT_ROUNDOFF)
                    if exact_points:
                        perp_exact = _quotient_exact(c, length)
                        p_low = np.where(perp_exact, quotient, p_low)
                        p_high = np.where(perp_exact, quotient, p_high)
                else:
                    apex_bound = bound_of(apex_distance2)
                    p_low, p_high = _enclosure_of_quotient(
                        c, bound_of(cross), length, bound_of(length2)
                    )
                    a_low = (apex_value - apex_bound) * (1 - 2 * UNIT_ROUNDOFF)
                    a_high = (apex_value + apex_bound) * (1 + 2 * UNIT_ROUNDOFF)
                    if exact_points:
                        apex_exact = _point_if_exact(policy, (apex_distance2,), (flags[1],))
                        a_low = np.where(apex_exact, apex_value, a_low)
                        a_high = np.where(apex_exact, apex_value, a_high)
                        perp_exact = _point_if_exact(policy, (cross, length2), (flags[2], flags[3]))
                        perp_exact &= _quotient_exact(c, length)
                        p_low = np.where(perp_exact, quotient, p_low)
                        p_high = np.where(perp_exact, quotient, p_high)
                apex_side = sign <= 0  # certified non-positive projection: the apex
                perp_side = sign == 1
                low = np.where(
                    apex_side, a_low, np.where(perp_side, p_low, np.minimum(a_low, p_low))
                )
                high = np.where(
                    apex_side, a_high, np.where(perp_side, p_high, np.maximum(a_high, p_high))
                )
                uncertain = sign == UNCERTIFIED
                low = np.where(uncertain, np.minimum(a_low, p_low), low)
                high = np.where(uncertain, np.maximum(a_high, p_high), high)
                keys_out[index] = np.where(apex_side, endpoint * size + apex, keys_out[index])
            else:
                cross, length2 = line_candidate_forms(xs, ys, endpoint, line, (line + 1) % size)
                c, length = value(cross), value(length2)
                if not exact_policy:
                    lows_out[index] = highs_out[index] = c * c / length
                    continue
                assert isinstance(policy, ExactPolicy)
                if policy.small_integers:
                    quotient = c * c / length
                    low, high = (
                        quotient * (1 - 3 * UNIT_ROUNDOFF),
                        quotient * (1 + 3 * UNIT_ROUNDOFF),
                    )
                else:
                    low, high = _enclosure_of_quotient(
                        c, bound_of(cross), length, bound_of(length2)
                    )
                if exact_points:
                    exact_line = _quotient_exact(c, length)
                    if not policy.small_integers:
                        flags_line = line_candidate_forms(
                            policy.flags_x, policy.flags_y, endpoint, line, (line + 1) % size
                        )
                        exact_line &= _point_if_exact(policy, (cross, length2), flags_line)
                    low = np.where(exact_line, c * c / length, low)
                    high = np.where(exact_line, c * c / length, high)
            lows_out[index] = low
            highs_out[index] = high
    return lows_out, highs_out, keys_out


def _lo_squared(
    policy: FloatPolicy | ExactPolicy, shape: str, m: np.ndarray, other: np.ndarray
) -> np.ndarray:
    """Enclosures of ``|mn|^2`` (type 1) or ``|mp|^2`` (type 2), as ``[low, high]`` rows."""
    ring = policy.ring
    xs, ys = ring.xs, ring.ys
    size = ring.size
    exact_policy = isinstance(policy, ExactPolicy)
    with np.errstate(all="ignore"):
        if shape == "vertex-vertex":
            w = difference(xs, ys, other, m)
            form = dot_form(w, w)
            v = value(form)
            if not exact_policy or policy.small_integers:  # type: ignore[union-attr]
                return np.vstack([v, v]).T
            bound = bound_of(form)
            return np.vstack(
                [(v - bound) * (1 - 2 * UNIT_ROUNDOFF), (v + bound) * (1 + 2 * UNIT_ROUNDOFF)]
            ).T
        cross, length2 = line_candidate_forms(xs, ys, m, other, (other + 1) % size)
        c, length = value(cross), value(length2)
        if not exact_policy:
            v = c * c / length
            return np.vstack([v, v]).T
        if policy.small_integers:  # type: ignore[union-attr]
            v = c * c / length
            return np.vstack([v * (1 - 3 * UNIT_ROUNDOFF), v * (1 + 3 * UNIT_ROUNDOFF)]).T
        low, high = _enclosure_of_quotient(c, bound_of(cross), length, bound_of(length2))
        return np.vstack([low, high]).T
