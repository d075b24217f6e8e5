"""Exact signs and correctly rounded values of expressions in square roots of rationals.

The ends of a capturing interval are ``|mn| = sqrt(lo2)`` and ``D* = sqrt(hi2)`` with
rational ``lo2`` and ``hi2``; its width is ``sqrt(hi2) - sqrt(lo2)``. Ranking grasps by width
compares such differences. Nothing here approximates a square root to decide anything:
signs come from repeated squaring with sign bookkeeping, which is exact over the rationals.

Floats appear only as *outputs* (:func:`nearest_float_sqrt_difference`, correctly rounded)
and as a certified filter (:func:`sqrt_difference_enclosure`), whose enclosures are proven
to contain the exact value and are only used to skip exact work when they are disjoint.

Complexity: every sign function does a constant number of rational multiplications, so it
costs O(M(b)) for b-bit inputs. The rounding function doubles its working precision until
the rounding is decided; an irrational value is decided after O(log(1/gap)) rounds, where
gap is its distance to the nearest rounding boundary.
"""

from __future__ import annotations

import math
from fractions import Fraction

__all__ = [
    "compare_sqrt_differences",
    "is_rational_square",
    "nearest_float",
    "nearest_float_sqrt",
    "nearest_float_sqrt_difference",
    "nearest_float_sqrt_difference_ratio",
    "nearest_float_sqrt_ratio",
    "sign",
    "sign_a_plus_b_sqrt_c",
    "sqrt_difference_enclosure",
]

_UNIT_ROUNDOFF = 2.0**-53


def sign(value: Fraction | int) -> int:
    """-1, 0 or 1 as ``value`` is negative, zero or positive."""
    return (value > 0) - (value < 0)


def sign_a_plus_b_sqrt_c(a: Fraction | int, b: Fraction | int, c: Fraction | int) -> int:
    """Exact sign of ``a + b*sqrt(c)`` for rationals ``a, b`` and ``c >= 0``.

    When ``a`` and ``b*sqrt(c)`` have opposite signs, the larger magnitude wins, and it is
    found by comparing squares: ``sign(a**2 - b**2 * c)``.
    """
    if c < 0:
        raise ValueError("sign_a_plus_b_sqrt_c needs c >= 0")
    if b == 0 or c == 0:
        return sign(a)
    sign_b = sign(b)
    if a == 0:
        return sign_b
    sign_a = sign(a)
    if sign_a == sign_b:
        return sign_a
    return sign_a * sign(a * a - b * b * c)


def _sign_e_plus_2sqrt_p_minus_2sqrt_q(
    e: Fraction | int, p: Fraction | int, q: Fraction | int
) -> int:
    """Exact sign of ``e + 2*sqrt(p) - 2*sqrt(q)`` for rational ``e`` and ``p, q >= 0``."""
    sign_x = sign_a_plus_b_sqrt_c(e, 2, p)  # X = e + 2 sqrt(p), compared with Y = 2 sqrt(q)
    if sign_x <= 0:
        return -1 if (sign_x < 0 or q > 0) else 0
    # Both X and Y are non-negative: sign(X - Y) = sign(X^2 - Y^2).
    return sign_a_plus_b_sqrt_c(e * e + 4 * p - 4 * q, 4 * e, p)


def compare_sqrt_differences(
    h1: Fraction | int, l1: Fraction | int, h2: Fraction | int, l2: Fraction | int
) -> int:
    """Exact sign of ``(sqrt(h1) - sqrt(l1)) - (sqrt(h2) - sqrt(l2))``, all arguments >= 0.

    Rewritten as ``A - B`` with ``A = sqrt(h1) + sqrt(l2)`` and ``B = sqrt(l1) + sqrt(h2)``,
    both non-negative, so ``sign(A - B) = sign(A**2 - B**2)``, and
    ``A**2 - B**2 = e + 2 sqrt(h1 l2) - 2 sqrt(l1 h2)`` with ``e = h1 + l2 - l1 - h2``.
    """
    if min(h1, l1, h2, l2) < 0:
        raise ValueError("compare_sqrt_differences needs non-negative arguments")
    return _sign_e_plus_2sqrt_p_minus_2sqrt_q(h1 + l2 - l1 - h2, h1 * l2, l1 * h2)


def is_rational_square(value: Fraction) -> bool:
    """Whether ``value >= 0`` is the square of a rational (numerator and denominator squares)."""
    if value < 0:
        return False
    num, den = value.numerator, value.denominator
    return math.isqrt(num) ** 2 == num and math.isqrt(den) ** 2 == den


def _rational_sqrt(value: Fraction) -> Fraction:
    """The rational square root of a rational square (see :func:`is_rational_square`)."""
    return Fraction(math.isqrt(value.numerator), math.isqrt(value.denominator))


def nearest_float(value: Fraction) -> float:
    """``value`` correctly rounded to the nearest double (ties to even); +-inf on overflow."""
    try:
        return value.numerator / value.denominator  # CPython's int true division rounds correctly
    except OverflowError:
        return math.inf if value > 0 else -math.inf


def _scaled_sqrt_bounds(value: Fraction, bits: int) -> tuple[int, int]:
    """Integers ``lo <= sqrt(value) * 2**bits <= hi`` with ``hi - lo <= 1``."""
    scaled_num = value.numerator << (2 * bits)
    floor_of_scaled = scaled_num // value.denominator
    root = math.isqrt(floor_of_scaled)
    exact = root * root * value.denominator == scaled_num
    return root, root if exact else root + 1


def nearest_float_sqrt_difference(high: Fraction | int, low: Fraction | int) -> float:
    """``sqrt(high) - sqrt(low)`` correctly rounded to the nearest double (ties to even).

    If both arguments are rational squares the value is rational and is rounded directly.
    Otherwise the value is irrational (a difference of square roots is rational only when
    both are), so it is never a rounding boundary: integer square roots at doubling
    precision enclose it until both ends of the enclosure round to the same double.
    """
    high, low = Fraction(high), Fraction(low)
    if high < 0 or low < 0:
        raise ValueError("nearest_float_sqrt_difference needs non-negative arguments")
    if high == low:
        return 0.0
    if is_rational_square(high) and is_rational_square(low):
        return nearest_float(_rational_sqrt(high) - _rational_sqrt(low))
    bits = 64
    while True:
        high_lo, high_hi = _scaled_sqrt_bounds(high, bits)
        low_lo, low_hi = _scaled_sqrt_bounds(low, bits)
        scale = 1 << bits
        first = nearest_float(Fraction(high_lo - low_hi, scale))
        last = nearest_float(Fraction(high_hi - low_lo, scale))
        if first == last:
            return first
        bits *= 2


def nearest_float_sqrt(value: Fraction | int) -> float:
    """``sqrt(value)`` correctly rounded to the nearest double, for rational ``value >= 0``."""
    return nearest_float_sqrt_difference(value, 0)


def _sqrt_enclosure(p: int, q: int, bits: int) -> tuple[int, bool]:
    """``(r, exact)``: ``r <= sqrt(p/q) * 2**bits <= r + 1``, and whether ``r`` is it."""
    shifted = p << (2 * bits)
    root = math.isqrt(shifted // q)
    return root, root * root * q == shifted


def _precision(p: int, q: int) -> int:
    """Fraction bits that give ``sqrt(p/q) * 2**bits`` at least 66 significant bits."""
    return max(0, 68 - (p.bit_length() - q.bit_length()) // 2)


def nearest_float_sqrt_ratio(p: int, q: int) -> float:
    """``sqrt(p/q)`` correctly rounded, for ints ``p >= 0`` and ``q > 0`` (not reduced).

    The same result as :func:`nearest_float_sqrt` of ``Fraction(p, q)`` without building
    one: an integer square root with 66 or more significant bits encloses the root in
    ``[r, r + 1] * 2**-bits``; both ends rounding to one double decide it (else more bits:
    an irrational root is never a rounding boundary, a rational one is found exact).
    About a microsecond for numbers of a few hundred bits.
    """
    if p == 0:
        return 0.0
    bits = _precision(p, q)
    while True:
        root, exact = _sqrt_enclosure(p, q, bits)
        try:
            first = root / (1 << bits)  # CPython's int true division rounds correctly
            if exact:
                return first
            last = (root + 1) / (1 << bits)
        except OverflowError:
            return math.inf
        if first == last:
            return first
        if is_rational_square(Fraction(p, q)):
            return nearest_float(_rational_sqrt(Fraction(p, q)))
        bits *= 2


def nearest_float_sqrt_difference_ratio(ph: int, qh: int, pl: int, ql: int) -> float:
    """``sqrt(ph/qh) - sqrt(pl/ql)`` correctly rounded (ints, ``q > 0``), as
    :func:`nearest_float_sqrt_difference` gives it, without building Fractions (unless the
    first enclosure does not decide: then a rational difference is rounded directly)."""
    if ph * ql == pl * qh:
        return 0.0
    bits = max(_precision(ph, qh), _precision(pl, ql) if pl else 0)
    while True:
        high_lo, high_exact = _sqrt_enclosure(ph, qh, bits)
        low_lo, low_exact = _sqrt_enclosure(pl, ql, bits)
        high_hi = high_lo + (not high_exact)
        low_hi = low_lo + (not low_exact)
        try:
            first = (high_lo - low_hi) / (1 << bits)
            last = (high_hi - low_lo) / (1 << bits)
        except OverflowError:
            return math.inf if ph * ql > pl * qh else -math.inf
        if first == last:
            return first
        high, low = Fraction(ph, qh), Fraction(pl, ql)
        if is_rational_square(high) and is_rational_square(low):
            return nearest_float(_rational_sqrt(high) - _rational_sqrt(low))
        bits *= 2


def sqrt_difference_enclosure(high: Fraction, low: Fraction) -> tuple[float, float] | None:
    """Floats ``a <= sqrt(high) - sqrt(low) <= b``, or ``None`` outside the safe float range.

    A cheap filter for exact comparisons: with ``u = 2**-53``, ``fl(high)`` has relative
    error at most ``u``, its rounded square root at most ``u/2 + u + u**2/2 < 2u``, and the
    rounded difference adds ``u |s_h - s_l|``; the returned half-width ``4.5 u (s_h + s_l)``
    (pushed outwards by one ulp) covers all of it. ``None`` when ``high`` or ``low`` is
    nonzero and its numerator and denominator differ by more than 990 bits (outside about
    ``[2**-991, 2**991]``), where floats could overflow or lose relative precision.
    """
    for value in (high, low):
        # Safe when 2**-990 < value < 2**990, judged from bit lengths (no Fraction compare).
        if value and abs(value.numerator.bit_length() - value.denominator.bit_length()) > 990:
            return None
    root_high = math.sqrt(high.numerator / high.denominator)
    root_low = math.sqrt(low.numerator / low.denominator)
    middle = root_high - root_low
    half_width = 4.5 * _UNIT_ROUNDOFF * (root_high + root_low) + 5e-324
    return (
        math.nextafter(middle - half_width, -math.inf),
        math.nextafter(middle + half_width, math.inf),
    )
