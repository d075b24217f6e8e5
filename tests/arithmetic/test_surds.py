"""Exact arithmetic in square-root towers (exactcap.arithmetic.surds), checked against sympy."""

from __future__ import annotations

import math
from fractions import Fraction

import pytest
import sympy
from hypothesis import given, settings
from hypothesis import strategies as st

from exactcap.arithmetic.surd_text import text_length_at_least
from exactcap.arithmetic.surds import SqrtTower, Surd

N = 10**12


def test_nearly_equal_sums_of_square_roots_are_ordered_exactly() -> None:
    # sqrt(N+1) + sqrt(N-1) = 2 sqrt(N) (1 - 1/(8N^2) - ...): below 2 sqrt(N) by about
    # 1/(4 N^1.5) = 2.5e-19, and above sqrt(N+2) + sqrt(N-2) by about 7.5e-19.
    tower = SqrtTower()
    first = tower.sqrt(N + 1) + tower.sqrt(N - 1)
    second = tower.sqrt(N + 2) + tower.sqrt(N - 2)
    middle = tower.sqrt(4 * N)
    assert 0 < float(middle - first) < 1e-15
    assert 0 < float(first - second) < 1e-15
    assert second < first < middle
    assert first != second
    # Floats cannot tell them apart; sympy agrees with the exact order.
    assert math.sqrt(N + 1) + math.sqrt(N - 1) == math.sqrt(N + 2) + math.sqrt(N - 2)
    difference = sympy.sqrt(N + 1) + sympy.sqrt(N - 1) - sympy.sqrt(N + 2) - sympy.sqrt(N - 2)
    assert difference.evalf(60) > 0


def test_nested_and_denested_roots() -> None:
    tower = SqrtTower()
    assert str(tower.sqrt(48 + 24 * tower.sqrt(3))) == "6 + 2*sqrt(3)"
    assert str(tower.sqrt(Fraction(8, 9))) == "2*sqrt(2)/3"
    assert tower.sqrt(Fraction(9, 4)) == Fraction(3, 2)
    assert tower.sqrt(2) * tower.sqrt(8) == 4
    nested = tower.sqrt(1 + tower.sqrt(2))
    assert str(nested) == "sqrt(1 + sqrt(2))"
    assert (nested * nested - 1) ** 2 == 2
    # sqrt(5 + 2 sqrt(6)) = sqrt(2) + sqrt(3): the difference is exactly zero.
    assert (tower.sqrt(2) + tower.sqrt(3) - tower.sqrt(5 + 2 * tower.sqrt(6))).sign() == 0


def test_inverse_and_division() -> None:
    tower = SqrtTower()
    x = 1 + tower.sqrt(2) + tower.sqrt(1 + tower.sqrt(3))
    assert x * x.inverse() == 1
    assert (3 / x) * x == 3
    # Dependent symbols: sqrt(2) - sqrt(8)/2 is zero, so this is just sqrt(3).
    y = tower.sqrt(2) - tower.sqrt(8) / 2 + tower.sqrt(3)
    assert y * (1 / y) == 1
    with pytest.raises(ZeroDivisionError):
        (tower.sqrt(2) - tower.sqrt(2)).inverse()


def test_number_policy() -> None:
    tower = SqrtTower()
    with pytest.raises(TypeError):
        tower(0.5)  # type: ignore[arg-type]
    with pytest.raises(TypeError):
        tower.sqrt(2) + 0.5  # type: ignore[operator]
    with pytest.raises(ValueError):
        tower.sqrt(-1)
    with pytest.raises(ValueError):
        SqrtTower().sqrt(2) + tower.sqrt(2)


def test_float_is_correctly_rounded() -> None:
    tower = SqrtTower()
    for value, expression in [
        (1 - tower.sqrt(2) / 10, 1 - sympy.sqrt(2) / 10),
        (tower.sqrt(1 + tower.sqrt(2)), sympy.sqrt(1 + sympy.sqrt(2))),
        (tower.sqrt(N + 1) - tower.sqrt(N), sympy.sqrt(N + 1) - sympy.sqrt(N)),
    ]:
        exact = sympy.Rational(Fraction(float(value)))
        ulp = sympy.Rational(Fraction(math.ulp(float(value))))
        assert abs(expression - exact).evalf(80) <= (ulp / 2).evalf(80)


terms = st.lists(st.tuples(st.integers(-20, 20), st.integers(1, 60)), min_size=1, max_size=4)


@settings(max_examples=150, deadline=None)
@given(terms, terms)
def test_sign_of_sums_of_square_roots_matches_sympy(left: list, right: list) -> None:
    tower = SqrtTower()
    value = tower(0)
    expression = sympy.Integer(0)
    for coefficient, radicand in left:
        value = value + coefficient * tower.sqrt(radicand)
        expression += coefficient * sympy.sqrt(radicand)
    for coefficient, radicand in right:
        value = value - coefficient * tower.sqrt(radicand)
        expression -= coefficient * sympy.sqrt(radicand)
    # Square-free radicals are linearly independent, so sympy's normal form is 0 iff zero.
    expected = 0 if expression == 0 else (1 if expression.evalf(60) > 0 else -1)
    assert value.sign() == expected


@settings(max_examples=100, deadline=None)
@given(
    st.integers(-30, 30), st.integers(-30, 30), st.integers(2, 30), st.integers(-9, 9),
    st.integers(-9, 9),
)  # fmt: skip
def test_sign_with_nested_roots_matches_sympy(a: int, b: int, c: int, p: int, q: int) -> None:
    # x = p * sqrt(|a + b sqrt(c)|) + q * sqrt(c) + a: a nested symbol over sqrt(c).
    tower = SqrtTower()
    inner = a + b * tower.sqrt(c)
    inner_sympy = a + b * sympy.sqrt(c)
    if inner.sign() < 0:
        inner, inner_sympy = -inner, -inner_sympy
    value = p * tower.sqrt(inner) + q * tower.sqrt(c) + a
    expression = p * sympy.sqrt(inner_sympy) + q * sympy.sqrt(c) + a
    numeric = expression.evalf(80)
    if abs(numeric) < sympy.Float(10) ** -60:
        # With these small integers only an exact zero comes this close.
        assert value.sign() == 0
        return
    assert value.sign() == (1 if numeric > 0 else -1)
    assert isinstance(value, Surd)


@settings(max_examples=300, deadline=None)
@given(
    st.lists(
        st.tuples(
            st.fractions(max_denominator=10**30).filter(lambda f: abs(f) < 10**40),
            st.integers(2, 10**6),
        ),
        min_size=0,
        max_size=5,
    ),
    st.fractions(max_denominator=10**9),
    st.integers(0, 80),
    st.booleans(),
)
def test_the_text_length_bound_never_exceeds_the_text(
    terms: list[tuple[Fraction, int]], constant: Fraction, limit: int, nested: bool
) -> None:
    """``text_longer_than`` (cheap bound first, then the text) agrees with ``len(str())``."""
    tower = SqrtTower()
    value = tower(constant)
    for coefficient, radicand in terms:
        value = value + tower.sqrt(radicand) * coefficient
    if nested and terms:
        value = value + tower.sqrt(value * value + 1) * terms[0][0]
    # the bounds first, while nested names are not formatted yet (str formats and keeps them)
    bound = text_length_at_least(value.terms, tower.name_length_at_least)
    plain_bound = text_length_at_least(value.terms)
    longer = value.text_longer_than(limit)
    text = str(value)
    assert plain_bound <= bound <= len(text)
    assert longer == (len(text) > limit)
    for symbol in range(len(tower.symbols)):
        assert tower.name_length_at_least(symbol) == len(tower.name(symbol))  # formatted now
