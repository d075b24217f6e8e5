"""The float kernel's static bound holds against exact arithmetic on adversarial inputs."""

from __future__ import annotations

import math
from fractions import Fraction

import numpy as np
from hypothesis import given, settings
from hypothesis import strategies as st

from exactcap.arithmetic.radicals import nearest_float
from exactcap.geometry.float_kernel import Form, evaluated_exactly, static_bound, value


def exact_inputs() -> st.SearchStrategy[Fraction]:
    """Rationals of every scale, decimals, and values that cancel against each other."""
    decimal = st.builds(
        lambda m, e: Fraction(m) * Fraction(10) ** e,
        st.integers(-(10**6), 10**6),
        st.integers(-8, 3),
    )
    scaled = st.builds(
        lambda m, e: Fraction(m) * Fraction(2) ** e,
        st.integers(-(2**60), 2**60),
        st.integers(-1100, 900),
    )
    return st.one_of(decimal, scaled, st.fractions(max_denominator=10**6), st.just(Fraction(0)))


@st.composite
def forms(draw) -> tuple[list[Fraction], int]:
    values = draw(st.lists(exact_inputs(), min_size=8, max_size=8))
    # Make some differences nearly cancel: a2 = a1 + a tiny rational.
    for i in draw(st.sets(st.sampled_from([0, 2, 4, 6]))):
        values[i + 1] = values[i] + draw(st.fractions(min_value=-1, max_value=1)) * Fraction(
            2
        ) ** -draw(st.integers(0, 120))
    return values, draw(st.sampled_from([-1, 1]))


@settings(max_examples=2000, deadline=None)
@given(forms())
def test_static_bound_covers_input_rounding_and_arithmetic(
    case: tuple[list[Fraction], int],
) -> None:
    exact, sign = case
    doubles = [nearest_float(x) for x in exact]
    if not all(math.isfinite(d) for d in doubles):
        return
    float_form = Form(*doubles, sign)
    with np.errstate(all="ignore"):
        computed = value(float_form)
        bound = static_bound(float_form)
    if not (math.isfinite(computed) and math.isfinite(bound)):
        return  # overflow: the bound makes no claim there
    true = value(Form(*exact, sign))
    assert abs(Fraction(computed) - true) <= Fraction(bound)


@settings(max_examples=2000, deadline=None)
@given(forms())
def test_exact_evaluation_is_detected_soundly(case: tuple[list[Fraction], int]) -> None:
    exact, sign = case
    doubles = [nearest_float(x) for x in exact]
    if not all(math.isfinite(d) for d in doubles):
        return
    float_form = Form(*doubles, sign)
    if bool(evaluated_exactly(float_form)):
        computed = value(float_form)
        assert Fraction(computed) == value(Form(*[Fraction(d) for d in doubles], sign))


def test_small_integers_evaluate_exactly_even_at_zero() -> None:
    form = Form(4.0, 1.0, 6.0, 0.0, 2.0, 1.0, 18.0, 0.0, -1)  # 3*6 - 1*18 = 0
    assert value(form) == 0.0 and bool(evaluated_exactly(form))
    assert static_bound(form) > 0  # the static filter alone cannot certify a zero


def test_vectorised_evaluation_matches_scalar() -> None:
    rng = np.random.default_rng(7)
    columns = [rng.normal(size=50) * 10.0 ** rng.integers(-5, 5, size=50) for _ in range(8)]
    vector = Form(*columns, -1)
    values, bounds, exact = value(vector), static_bound(vector), evaluated_exactly(vector)
    for k in range(50):
        scalar = Form(*(float(c[k]) for c in columns), -1)
        assert values[k] == value(scalar)
        assert bounds[k] == static_bound(scalar)
        assert bool(exact[k]) == bool(evaluated_exactly(scalar))
