"""Errors of the twin's capturing intervals against the exact ones, for every grasp at once.

For each grasp both sides found with an interval (paper IV-B), the twin's ends
``sqrt(lo2)`` and ``sqrt(hi2)`` (IEEE square roots of its squared ends) are compared with
the exact ``|mn|`` and ``D*``: absolute and relative error, and whether both sides name the
same witness of ``D*`` (the endpoint, and apex or perpendicular foot). The exact squared
ends come from the exact table's witness in the ring's integer frame; each error is
``|a - sqrt(s)|`` with ``sqrt(s)`` taken to about 120 significant bits by an integer
square root, rounded once to a double (Python's int division rounds correctly).

Complexity: O(1) integer work per grasp.
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from fractions import Fraction

import numpy as np

from exactcap.geometry.polygon import Ring
from exactcap.grasps.intervals import candidate_entry
from exactcap.grasps.table import SHAPES, GraspTable
from exactcap.robustness.float_twin import FloatRows
from exactcap.robustness.twin_ring import TwinRing

__all__ = ["IntervalErrors", "interval_errors", "sqrt_error"]

#: Significant bits of the integer square root the errors are measured against.
_ROOT_BITS = 120


@dataclass(frozen=True)
class IntervalErrors:
    """Per grasp (positions of the report order with both intervals): the errors."""

    positions: np.ndarray
    lo_absolute: np.ndarray
    lo_relative: np.ndarray
    hi_absolute: np.ndarray
    hi_relative: np.ndarray
    same_witness: np.ndarray

    def __len__(self) -> int:
        return len(self.positions)


def sqrt_error(approximation: float, numerator: int, denominator: int) -> tuple[float, float]:
    """Absolute and relative error of a double against ``sqrt(numerator / denominator)``.

    ``denominator > 0``, ``numerator >= 0``. Infinite errors for an infinite or NaN
    approximation; the relative error of a zero root is infinite unless the double is 0.
    """
    if not math.isfinite(approximation):
        return math.inf, math.inf
    if numerator == 0:
        return abs(approximation), (math.inf if approximation else 0.0)
    divisor = math.gcd(numerator, denominator)
    numerator //= divisor
    denominator //= divisor
    magnitude = numerator.bit_length() - denominator.bit_length()
    bits = max(0, _ROOT_BITS - magnitude // 2)
    root = math.isqrt((numerator << (2 * bits)) // denominator)  # sqrt * 2**bits, floored
    top, bottom = approximation.as_integer_ratio()
    difference = abs((top << bits) - root * bottom)  # |a - root / 2**bits| * bottom * 2**bits
    return _ratio(difference, bottom << bits), _ratio(difference, bottom * root)


def _ratio(numerator: int, denominator: int) -> float:
    try:
        return numerator / denominator
    except OverflowError:
        return math.inf


def interval_errors(
    ring: TwinRing,
    table: GraspTable,
    exact_ring: Ring,
    twin: FloatRows,
    exact_rows: np.ndarray,
    twin_rows: np.ndarray,
) -> IntervalErrors:
    """The errors of every grasp with an interval on both sides (rows of each side)."""
    both = np.flatnonzero(
        _has_interval(table.witness, exact_rows) & _has_interval(twin.witness, twin_rows)
    )
    count = len(both)
    errors = np.zeros((4, count))
    same = np.zeros(count, dtype=bool)
    with np.errstate(all="ignore"):
        twin_lo = np.sqrt(twin.lo2[twin_rows[both]]).tolist()
        twin_hi = np.sqrt(twin.hi2[twin_rows[both]]).tolist()
    scale2 = exact_ring.frame.scale**2
    twin_branch = _TwinWitness(ring, twin)
    for k, (exact_row, twin_row) in enumerate(
        zip(exact_rows[both].tolist(), twin_rows[both].tolist(), strict=True)
    ):
        lo_num, lo_den, hi_num, hi_den, *witness = _exact_ends(exact_ring, table, exact_row)
        errors[0, k], errors[1, k] = sqrt_error(twin_lo[k], lo_num, lo_den * scale2)
        errors[2, k], errors[3, k] = sqrt_error(twin_hi[k], hi_num, hi_den * scale2)
        same[k] = twin_branch.witness(twin_row) == tuple(witness)
    return IntervalErrors(both, errors[0], errors[1], errors[2], errors[3], same)


def _has_interval(witness: np.ndarray, rows: np.ndarray) -> np.ndarray:
    """Where ``rows`` name a row (not -1) that has an interval."""
    found = rows >= 0
    result = np.zeros(len(rows), dtype=bool)
    result[found] = witness[rows[found]] >= 0
    return result


def _exact_ends(ring: Ring, table: GraspTable, row: int) -> tuple[int, int, int, int, int, bool]:
    """``(|mn|^2, D*^2)`` as frame ratios, the witness's user endpoint and apex flag."""
    cached = table.exact.get(row)
    if cached is not None:
        lo, hi = Fraction(cached.lo_squared), Fraction(cached.hi_squared)
        scale2 = ring.frame.scale**2
        return (
            lo.numerator * scale2,
            lo.denominator,
            hi.numerator * scale2,
            hi.denominator,
            cached.witness.endpoint,
            cached.witness.nearest == "apex",
        )
    xs, ys, size = ring.xs, ring.ys, len(ring.xs)
    shape = int(table.shape[row])
    m, other = int(table.first[row]), int(table.second[row])
    if shape == 0:
        dx, dy = xs[other] - xs[m], ys[other] - ys[m]
        lo_num, lo_den = dx * dx + dy * dy, 1
    else:
        lo_num, lo_den = _line_distance(xs, ys, m, other, size)
    endpoint, apex, through, line = candidate_entry(
        size, SHAPES[shape], m, other, int(table.witness[row])
    )
    at_apex = False
    if apex >= 0:
        wx, wy = xs[endpoint] - xs[apex], ys[endpoint] - ys[apex]
        ux, uy = xs[through] - xs[apex], ys[through] - ys[apex]
        at_apex = wx * ux + wy * uy <= 0
        if at_apex:
            hi_num, hi_den = wx * wx + wy * wy, 1
        else:
            cross = ux * wy - uy * wx
            hi_num, hi_den = cross * cross, ux * ux + uy * uy
    else:
        hi_num, hi_den = _line_distance(xs, ys, endpoint, line, size)
    return lo_num, lo_den, hi_num, hi_den, ring.user_vertex[endpoint], at_apex


def _line_distance(
    xs: tuple[int, ...], ys: tuple[int, ...], point: int, edge: int, size: int
) -> tuple[int, int]:
    """Squared distance from a ring vertex to the line of a ring edge, as a frame ratio."""
    ax, ay = xs[edge], ys[edge]
    dx, dy = xs[(edge + 1) % size] - ax, ys[(edge + 1) % size] - ay
    cross = dx * (ys[point] - ay) - dy * (xs[point] - ax)
    return cross * cross, dx * dx + dy * dy


class _TwinWitness:
    """The twin's witness of ``D*`` as the user's endpoint and its own apex decision."""

    def __init__(self, ring: TwinRing, rows: FloatRows) -> None:
        self.ring, self.rows = ring, rows
        self.xs, self.ys = ring.ring.xs.tolist(), ring.ring.ys.tolist()

    def witness(self, row: int) -> tuple[int, bool]:
        rows, size = self.rows, self.ring.ring.size
        endpoint, apex, through, _ = candidate_entry(
            size, rows.shape[row], int(rows.first[row]), int(rows.second[row]),
            int(rows.witness[row]),
        )  # fmt: skip
        at_apex = False
        if apex >= 0:  # as the twin decides it: in doubles, in its order of operations
            xs, ys = self.xs, self.ys
            wx, wy = xs[endpoint] - xs[apex], ys[endpoint] - ys[apex]
            ux, uy = xs[through] - xs[apex], ys[through] - ys[apex]
            at_apex = wx * ux + wy * uy <= 0
        return self.ring.user_vertices[endpoint], at_apex
