"""Correctly rounded doubles of square-root quotients and their differences, by whole arrays.

For exact integers ``c >= 0`` and ``L > 0`` (int64 arrays, below ``2**63``) the value
``v = c / sqrt(L)`` (that is ``sqrt(c**2 / L)``; ``sqrt(M)`` is ``M / sqrt(M)``) is
approximated in IEEE extended precision (numpy's ``longdouble`` where it has a 64-bit
significand, as on x86-64 Linux), and its nearest double is *proved* or left undecided by
Ziv's rounding test; undecided entries go to the caller's exact path
(:func:`exactcap.arithmetic.radicals.nearest_float_sqrt_ratio`), so the result is the same
double, always.

Error bound, with ``e = 2**-64`` the unit roundoff of a 64-bit significand and
``fl(a op b) = (a op b)(1 + d), |d| <= e`` for ``+ - * /`` and ``sqrt`` (IEEE's correctly
rounded operations; the int64 inputs convert exactly):

* ``y = fl(c / fl(sqrt(L)))`` has ``y / v = (1 + d2) / (1 + d1)``, so ``|y - v| <= 3e v``
  ``<= 4e y``;
* ``w = fl(y_h - y_l)`` has ``|w - (v_h - v_l)| <= e |y_h - y_l| + 4e (y_h + y_l)``
  ``<= 5e S``, ``S = y_h + y_l``.

The test: ``f``, the double nearest to the approximation ``y``, is the double nearest to
``v`` if ``v`` lies strictly between the midpoints ``m- = (f^- + f) / 2`` and
``m+ = (f + f^+) / 2`` (``f^-``, ``f^+`` the neighbouring doubles; both midpoints are exact
in 64 bits). With the margin ``E = 8e S`` (``S = y`` for one root), the rounded comparisons
``fl(y - E) > m-`` and ``fl(y + E) < m+`` prove it: ``fl(y - E) <= (y - E) + e |y - E|``
gives ``v >= y - 5e S > m- + e S (8 - 8e - 1 - 8e - 5) > m-``, and the same above. A value
within ``E`` of a midpoint (about 2 in 1000), or not finite, stays undecided. The bounds
are checked, corner by corner of their rounding errors, in ``proofs/rounding_test.py``.

Where ``longdouble`` has fewer than 64 significant bits, or its arithmetic is found at
import not to carry them (:func:`_extended_arithmetic`), nothing is decided: every entry
takes the exact path. Complexity: a constant number of numpy operations per array.
"""

from __future__ import annotations

import math

import numpy as np
from numpy.typing import NDArray

__all__ = [
    "EXTENDED",
    "nearest_doubles",
    "quotient_roots",
    "refined_differences",
    "rounded",
    "rounded_differences",
]


def _extended_arithmetic() -> bool:
    """Whether ``longdouble`` arithmetic really carries a 64-bit significand: ``finfo`` says
    what the type is meant to be, and an emulator (valgrind, for one) may compute x87
    operations in doubles; so addition, division and ``sqrt`` are probed at import."""
    if np.finfo(np.longdouble).nmant < 63:
        return False
    one, two = np.longdouble(1), np.longdouble(2)
    step = one + two**-31  # its square 1 + 2**-30 + 2**-62 needs 63 fraction bits
    third, root = one / 3, np.sqrt(two)
    return bool(
        (one + two**-63) - one == two**-63
        and (step * step - one) - two**-30 == two**-62
        and third != np.longdouble(1 / 3)  # the double nearest 1/3 is 2**-54/3 away
        and abs(third * 3 - one) <= two**-63
        and root != np.longdouble(math.sqrt(2))
        and abs(root * root - two) <= two**-61
    )


#: Whether numpy's ``longdouble`` has the 64-bit significand the bounds above assume.
EXTENDED = _extended_arithmetic()

_E = np.longdouble(2.0) ** -64 if EXTENDED else np.longdouble(0)
_MARGIN = 8 * _E

Extended = NDArray[np.longdouble]
Ints = NDArray[np.int64]


def quotient_roots(numerators: Ints, squares: Ints) -> Extended:
    """``fl(c / fl(sqrt(L)))`` per entry, within ``4e`` of ``c / sqrt(L)`` relatively
    (``c >= 0``, ``L > 0``, both below ``2**63``; see the module)."""
    with np.errstate(all="ignore"):
        return numerators.astype(np.longdouble) / np.sqrt(squares.astype(np.longdouble))


def _nearest(value: Extended, scale: Extended) -> tuple[NDArray[np.float64], NDArray[np.bool_]]:
    """The double nearest to the approximation ``value`` and whether it is proved nearest to
    the exact number it approximates, within ``5e * scale`` of it (see the module)."""
    with np.errstate(all="ignore"):
        doubles = value.astype(np.float64)
        below = np.nextafter(doubles, -np.inf).astype(np.longdouble)
        above = np.nextafter(doubles, np.inf).astype(np.longdouble)
        middle = doubles.astype(np.longdouble)
        low, high = (below + middle) / 2, (middle + above) / 2
        margin = _MARGIN * scale
        decided = (value - margin > low) & (value + margin < high)
        decided &= np.isfinite(doubles) & np.isfinite(margin) & (margin > 0)
    if not EXTENDED:
        decided[:] = False
    return doubles, decided


def rounded(numerators: Ints, squares: Ints) -> tuple[NDArray[np.float64], NDArray[np.bool_]]:
    """``(f, decided)``: ``f`` the double nearest to ``c / sqrt(L)`` where ``decided``;
    elsewhere the exact path must decide. O(1) numpy operations."""
    return nearest_doubles(quotient_roots(numerators, squares))


def nearest_doubles(roots: Extended) -> tuple[NDArray[np.float64], NDArray[np.bool_]]:
    """:func:`rounded` from roots already approximated by :func:`quotient_roots`."""
    return _nearest(roots, roots)


def rounded_differences(
    high: Extended, low: Extended
) -> tuple[NDArray[np.float64], NDArray[np.bool_]]:
    """``(f, decided)``: ``f`` the double nearest to ``v_h - v_l`` where ``decided``, for
    approximations ``high``, ``low`` from :func:`quotient_roots`. O(1) numpy operations.

    Close roots cancel: the bound ``5e (y_h + y_l)`` can pass half a unit of the difference.
    :func:`refined_differences` decides those."""
    with np.errstate(all="ignore"):
        difference = high - low
        total = high + low
    return _nearest(difference, total)


def refined_differences(
    high_c: Ints, high_l: Ints, low_c: Ints, low_l: Ints, high: Extended, low: Extended
) -> tuple[NDArray[np.float64], NDArray[np.bool_]]:
    """``(f, decided)`` for ``v_h - v_l`` (``v = c / sqrt(L)``, approximated by ``high``,
    ``low`` from :func:`quotient_roots`) without cancellation: as
    ``N / (L_h L_l) / (v_h + v_l)`` with the exact integer ``N = c_h^2 L_l - c_l^2 L_h``.

    ``N`` is formed in Python integers (object arrays) and truncated to its top 63 bits
    (relative error below ``2**-62 = 4e``); the product ``L_h L_l``, the two quotients and
    the sum ``y_h + y_l`` (within ``3e`` of ``v_h + v_l``) add ``1e, 1e, 4e, 1e``: the result
    ``w`` is within ``12e |w|`` of the difference (first order; the second is far below
    ``e``), inside the test's ``5e * 3 |w|``. O(1) numpy operations, each on Python ints
    for ``N``."""
    with np.errstate(all="ignore"):
        hc, hl = high_c.astype(object), high_l.astype(object)
        lc, ll = low_c.astype(object), low_l.astype(object)
        numerator = hc * hc * ll - lc * lc * hl
        negative = np.asarray(numerator < 0, dtype=bool)
        magnitude = np.abs(numerator)
        bits = _BIT_LENGTH(magnitude).astype(np.int64) if len(magnitude) else np.zeros(0, int)
        shift = np.maximum(bits - 63, 0)
        top = (magnitude >> shift.astype(object)).astype(np.int64)
        approximate = np.ldexp(top.astype(np.longdouble), shift.astype(np.int32))
        approximate = np.where(negative, -approximate, approximate)
        denominator = high_l.astype(np.longdouble) * low_l.astype(np.longdouble)
        difference = approximate / denominator / (high + low)
    return _nearest(difference, 3 * np.abs(difference))


_BIT_LENGTH = np.frompyfunc(int.bit_length, 1, 1)
