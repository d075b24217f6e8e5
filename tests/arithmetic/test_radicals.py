"""Exact signs of square-root expressions and correctly rounded floats, against mpmath."""

from __future__ import annotations

import math
from fractions import Fraction

import mpmath
import pytest
from hypothesis import assume, given
from hypothesis import strategies as st

from exactcap.arithmetic.radicals import (
    compare_sqrt_differences,
    is_rational_square,
    nearest_float_sqrt,
    nearest_float_sqrt_difference,
    nearest_float_sqrt_difference_ratio,
    nearest_float_sqrt_ratio,
    sign_a_plus_b_sqrt_c,
    sqrt_difference_enclosure,
)

mpmath.mp.dps = 400
small = st.fractions(min_value=-50, max_value=50, max_denominator=50)
nonnegative = st.fractions(min_value=0, max_value=10**6, max_denominator=10**4)


def mp(value: Fraction) -> mpmath.mpf:
    return mpmath.mpf(value.numerator) / value.denominator


def oracle_sign(value: mpmath.mpf) -> int:
    # At 400 digits, any nonzero value of these small expressions is far above the noise.
    if abs(value) < mpmath.mpf(10) ** -300:
        return 0
    return 1 if value > 0 else -1


@given(small, small, st.fractions(min_value=0, max_value=50, max_denominator=50))
def test_sign_a_plus_b_sqrt_c(a: Fraction, b: Fraction, c: Fraction) -> None:
    assert sign_a_plus_b_sqrt_c(a, b, c) == oracle_sign(mp(a) + mp(b) * mpmath.sqrt(mp(c)))


@given(st.fractions(min_value=1, max_value=50, max_denominator=20), small)
def test_sign_exact_zero(root: Fraction, b: Fraction) -> None:
    # a + b sqrt(root^2) = 0 exactly when a = -b * root
    assert sign_a_plus_b_sqrt_c(-b * root, b, root * root) == 0


@given(nonnegative, nonnegative, nonnegative, nonnegative)
def test_compare_sqrt_differences(h1: Fraction, l1: Fraction, h2: Fraction, l2: Fraction) -> None:
    expected = oracle_sign(
        (mpmath.sqrt(mp(h1)) - mpmath.sqrt(mp(l1))) - (mpmath.sqrt(mp(h2)) - mpmath.sqrt(mp(l2)))
    )
    assert compare_sqrt_differences(h1, l1, h2, l2) == expected
    assert compare_sqrt_differences(h2, l2, h1, l1) == -expected


def test_compare_exact_ties() -> None:
    # sqrt(8) - sqrt(2) = sqrt(2) - sqrt(0): a tie no float can certify
    assert compare_sqrt_differences(8, 2, 2, 0) == 0
    assert compare_sqrt_differences(18, 8, 2, 0) == 0  # 3 sqrt2 - 2 sqrt2 = sqrt2
    assert compare_sqrt_differences(Fraction(169, 4), 16, Fraction(25, 4), 0) == 0  # 13/2 - 4 = 5/2


def test_compare_differences_closer_than_float_resolution() -> None:
    # w(k) = sqrt(k^2 + 1) - k = 1 / (sqrt(k^2 + 1) + k) decreases in k; at k = 10^8 the
    # widths differ by about 5e-17, below the resolution of doubles near 5e-9.
    k = 10**8
    assert compare_sqrt_differences(k * k + 1, k * k, (k + 1) ** 2 + 1, (k + 1) ** 2) == 1
    first = sqrt_difference_enclosure(Fraction(k * k + 1), Fraction(k * k))
    second = sqrt_difference_enclosure(Fraction((k + 1) ** 2 + 1), Fraction((k + 1) ** 2))
    assert first is not None and second is not None
    assert first[0] <= second[1] and second[0] <= first[1]  # the float filter cannot decide
    naive = (math.sqrt(k * k + 1) - k, math.sqrt((k + 1) ** 2 + 1) - (k + 1))
    assert naive[0] == naive[1] == 0.0  # and plain floats say both widths are zero


@given(st.floats(min_value=0, allow_infinity=False, allow_nan=False))
def test_sqrt_matches_ieee_on_float_inputs(value: float) -> None:
    # IEEE 754 square root is correctly rounded, so it is an oracle on float-exact inputs.
    assert nearest_float_sqrt(Fraction(value)) == math.sqrt(value)


def oracle_round(value: mpmath.mpf) -> float:
    # 400 digits, then the exact decimal, then CPython's correctly rounded conversion.
    return float(Fraction(mpmath.nstr(value, 350, min_fixed=-(10**6), max_fixed=10**6)))


@given(nonnegative, nonnegative)
def test_difference_is_correctly_rounded(high: Fraction, low: Fraction) -> None:
    value = mpmath.sqrt(mp(high)) - mpmath.sqrt(mp(low))
    assume(high == low or abs(value) > mpmath.mpf(10) ** -250)
    assert nearest_float_sqrt_difference(high, low) == (0.0 if high == low else oracle_round(value))


def test_rounding_of_rational_squares_and_huge_values() -> None:
    assert nearest_float_sqrt(Fraction(169, 4)) == 6.5
    # sqrt(26) - 4 = 1.0990195135927848300...: subtracting the rounded sqrt(26) lands one
    # ulp below the correctly rounded width.
    assert nearest_float_sqrt_difference(26, 16) == 1.099019513592785
    assert math.sqrt(26) - 4 == 1.0990195135927845
    assert oracle_round(mpmath.sqrt(26) - 4) == 1.099019513592785
    assert nearest_float_sqrt(Fraction(10) ** 700) == math.inf
    assert nearest_float_sqrt(Fraction(10) ** 600) == 1e300
    assert nearest_float_sqrt(Fraction(1, 10**600)) == 1e-300


def test_is_rational_square() -> None:
    assert is_rational_square(Fraction(169, 4))
    assert not is_rational_square(Fraction(26))
    assert not is_rational_square(Fraction(-4))


@given(nonnegative, nonnegative)
def test_enclosure_contains_the_exact_value(high: Fraction, low: Fraction) -> None:
    enclosure = sqrt_difference_enclosure(high, low)
    assert enclosure is not None
    value = mpmath.sqrt(mp(high)) - mpmath.sqrt(mp(low))
    assert mpmath.mpf(enclosure[0]) <= value <= mpmath.mpf(enclosure[1])


def test_enclosure_declines_outside_the_safe_range() -> None:
    assert sqrt_difference_enclosure(Fraction(10) ** 400, Fraction(1)) is None
    assert sqrt_difference_enclosure(Fraction(1, 10**400), Fraction(0)) is None


def test_arguments_are_checked() -> None:
    with pytest.raises(ValueError, match="c >= 0"):
        sign_a_plus_b_sqrt_c(1, 1, -1)
    with pytest.raises(ValueError, match="non-negative"):
        compare_sqrt_differences(-1, 0, 0, 0)


ratios = st.tuples(st.integers(0, 10**40), st.integers(1, 10**40)) | st.tuples(
    st.integers(0, 2**3000), st.integers(1, 2**60)
)


@given(ratios)
def test_ratio_kernel_is_the_fraction_one(ratio: tuple[int, int]) -> None:
    """The int kernel the table writer uses gives what the Fraction path gives."""
    p, q = ratio
    assert nearest_float_sqrt_ratio(p, q) == nearest_float_sqrt(Fraction(p, q))


@given(ratios, ratios, st.integers(1, 10**6))
def test_difference_ratio_kernel_is_the_fraction_one(
    high: tuple[int, int], low: tuple[int, int], common: int
) -> None:
    (ph, qh), (pl, ql) = high, low
    exact = nearest_float_sqrt_difference(Fraction(ph, qh), Fraction(pl, ql))
    assert nearest_float_sqrt_difference_ratio(ph, qh, pl, ql) == exact
    # unreduced numerators and denominators give the same
    assert nearest_float_sqrt_difference_ratio(ph * common, qh * common, pl, ql) == exact


def test_ratio_kernels_on_rational_squares_and_ties() -> None:
    assert nearest_float_sqrt_ratio(1, 9) == 1 / 3
    assert nearest_float_sqrt_ratio(169 * 7, 4 * 7) == 6.5
    assert nearest_float_sqrt_difference_ratio(26, 1, 16, 1) == 1.099019513592785
    assert nearest_float_sqrt_difference_ratio(4, 9, 1, 9) == nearest_float_sqrt_difference(
        Fraction(4, 9), Fraction(1, 9)
    )
    assert nearest_float_sqrt_ratio(10**700, 1) == math.inf
    assert nearest_float_sqrt_ratio(1, 10**600) == 1e-300
