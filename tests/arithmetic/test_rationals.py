"""The number policy: exact parsing, explicit float conversion, refusals with reasons."""

from __future__ import annotations

import decimal
from fractions import Fraction

import gmpy2
import numpy as np
import pytest
from hypothesis import given
from hypothesis import strategies as st

from exactcap import NumberError, from_float, to_rational
from exactcap.arithmetic.rationals import (
    MAX_DIGITS,
    MAX_EXPONENT,
    format_rational,
    parse_rational_text,
)


@pytest.mark.parametrize(
    ("text", "value"),
    [
        ("0", Fraction(0)),
        ("-0", Fraction(0)),
        ("12", Fraction(12)),
        ("+3", Fraction(3)),
        ("0.1", Fraction(1, 10)),
        ("-2.5e-3", Fraction(-1, 400)),
        ("1E3", Fraction(1000)),
        ("1.25e+2", Fraction(125)),
        (".5", Fraction(1, 2)),
        ("5.", Fraction(5)),
        ("7/3", Fraction(7, 3)),
        ("-14/6", Fraction(-7, 3)),
        ("0/5", Fraction(0)),
        ("0.7", Fraction(7, 10)),
    ],
)
def test_parses_exactly(text: str, value: Fraction) -> None:
    assert parse_rational_text(text) == value
    assert to_rational(text) == value


@pytest.mark.parametrize(
    ("text", "reason"),
    [
        ("", "not an exact number"),
        ("-", "not an exact number"),
        (".", "not an exact number"),
        ("e5", "not an exact number"),
        ("1 ", "not an exact number"),
        (" 1", "not an exact number"),
        ("1_000", "not an exact number"),
        ("0x10", "not an exact number"),
        ("nan", "not an exact number"),
        ("inf", "not an exact number"),
        ("1/-3", "not an exact number"),
        ("1.5/2", "not an exact number"),
        ("1/0", "zero denominator"),
        ("1e999999", "exponent outside"),
        ("1e-10001", "exponent outside"),
        ("9" * (MAX_DIGITS + 1), "digits"),
    ],
)
def test_refuses_text(text: str, reason: str) -> None:
    with pytest.raises(NumberError, match=reason) as caught:
        to_rational(text)
    assert "\n" not in str(caught.value)


def test_exponent_limit_is_inclusive() -> None:
    assert to_rational(f"1e{MAX_EXPONENT}") == 10**MAX_EXPONENT


@pytest.mark.parametrize(
    "value", [True, False, None, 0.5, float("nan"), float("inf"), 1j, np.float64(0.5), [1]]
)
def test_refuses_non_exact_values(value: object) -> None:
    with pytest.raises(NumberError):
        to_rational(value)


def test_float_message_points_to_the_explicit_conversion() -> None:
    with pytest.raises(NumberError, match="from_float"):
        to_rational(0.1)


def test_accepts_exact_number_types() -> None:
    assert to_rational(gmpy2.mpq(1, 3)) == Fraction(1, 3)
    assert to_rational(gmpy2.mpz(7)) == 7
    assert to_rational(np.int64(-4)) == -4
    assert to_rational(decimal.Decimal("0.1")) == Fraction(1, 10)
    assert type(to_rational(gmpy2.mpq(1, 3))) is Fraction
    with pytest.raises(NumberError):
        to_rational(decimal.Decimal("NaN"))


def test_from_float_is_explicit_and_exact() -> None:
    assert from_float(0.1) == Fraction(3602879701896397, 36028797018963968)
    assert from_float(0.1, "shortest") == Fraction(1, 10)
    assert from_float(-2.5e-3, "shortest") == Fraction(-1, 400)
    with pytest.raises(NumberError):
        from_float(float("nan"))
    with pytest.raises(ValueError, match="mode"):
        from_float(1.0, "nearest")  # type: ignore[arg-type]


@given(st.fractions())
def test_format_round_trips(value: Fraction) -> None:
    assert parse_rational_text(format_rational(value)) == value


@given(st.integers(-(10**30), 10**30), st.integers(-40, 40))
def test_scientific_literals(mantissa: int, exponent: int) -> None:
    assert (
        parse_rational_text(f"{mantissa}e{exponent}")
        == Fraction(mantissa) * Fraction(10) ** exponent
    )


@given(st.floats(allow_nan=False, allow_infinity=False))
def test_shortest_mode_rounds_back(value: float) -> None:
    assert float(from_float(value, "shortest")) == value
    assert from_float(value) == Fraction(value)
