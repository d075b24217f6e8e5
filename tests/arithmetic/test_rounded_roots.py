"""Whole-array correctly rounded roots (extended precision with a proved rounding test)
against the one-value integer path, which is checked against mpmath in test_radicals."""

from __future__ import annotations

import platform

import numpy as np
import pytest
from hypothesis import given
from hypothesis import strategies as st

from exactcap.arithmetic import rounded_roots
from exactcap.arithmetic.radicals import (
    nearest_float_sqrt_difference_ratio,
    nearest_float_sqrt_ratio,
)
from exactcap.arithmetic.rounded_roots import (
    EXTENDED,
    quotient_roots,
    refined_differences,
    rounded,
    rounded_differences,
)

pytestmark = pytest.mark.skipif(not EXTENDED, reason="longdouble has no 64-bit significand")

BELOW_2_53 = st.integers(1, 2**53 - 1)


def ints(values: list[int]) -> np.ndarray:
    return np.array(values, dtype=np.int64)


def exact_roots(cs: list[int], ls: list[int]) -> list[float]:
    return [nearest_float_sqrt_ratio(c * c, L) for c, L in zip(cs, ls, strict=True)]


@given(st.lists(st.tuples(st.integers(0, 2**63 - 1), st.integers(1, 2**63 - 1)), min_size=1))
def test_decided_roots_are_the_correctly_rounded_ones(pairs: list[tuple[int, int]]) -> None:
    cs, ls = [c for c, _ in pairs], [L for _, L in pairs]
    doubles, decided = rounded(ints(cs), ints(ls))
    rows = zip(doubles.tolist(), decided.tolist(), exact_roots(cs, ls), strict=True)
    for value, sure, exact in rows:
        assert not sure or value == exact


def test_nearly_every_random_root_is_decided() -> None:
    """The test leaves a value undecided only within 8e of a midpoint: about 2 in 1000."""
    generator = np.random.default_rng(7)
    cs = generator.integers(1, 2**53, size=20000)
    ls = generator.integers(1, 2**53, size=20000)
    doubles, decided = rounded(cs, ls)
    assert decided.mean() > 0.98
    picked = np.flatnonzero(decided)[:2000].tolist()
    exact = exact_roots(cs[picked].tolist(), ls[picked].tolist())
    assert doubles[picked].tolist() == exact


def test_exact_midpoints_are_never_decided_and_exact_doubles_are() -> None:
    """``c / sqrt(4)`` for odd ``c`` in ``[2**53, 2**54)`` is a half-integer in
    ``[2**52, 2**53)``, where doubles are the integers: exactly a midpoint (a tie that only
    the exact path may break). ``(k s) / sqrt(s**2)`` is exactly ``k``."""
    odd = [2**53 + 1, 2**53 + 12345, 2**54 - 1]
    _, decided = rounded(ints(odd), ints([4] * 3))
    assert not decided.any()
    ks, s = [3, 2**40 + 1, 123456789], 1000003
    doubles, decided = rounded(ints([k * s for k in ks]), ints([s * s] * 3))
    assert decided.all() and doubles.tolist() == [float(k) for k in ks]


@given(st.lists(st.tuples(BELOW_2_53, BELOW_2_53, BELOW_2_53, BELOW_2_53), min_size=1))
def test_decided_differences_are_the_correctly_rounded_ones(
    rows: list[tuple[int, int, int, int]],
) -> None:
    hc, hl, lc, ll = (ints([row[k] for row in rows]) for k in range(4))
    high, low = quotient_roots(hc, hl), quotient_roots(lc, ll)
    for values, sure in (
        rounded_differences(high, low),
        refined_differences(hc, hl, lc, ll, high, low),
    ):
        for k in np.flatnonzero(sure).tolist():
            row = rows[k]
            exact = nearest_float_sqrt_difference_ratio(row[0] ** 2, row[1], row[2] ** 2, row[3])
            assert values[k] == exact


def test_close_roots_need_and_get_the_refined_difference() -> None:
    """Roots 1e-10 apart relatively cancel ~33 bits: the plain difference cannot decide,
    the difference of squares does, and both agree with the integer path."""
    generator = np.random.default_rng(3)
    ll = generator.integers(2**40, 2**50, size=3000)
    lc = generator.integers(2**40, 2**50, size=3000)
    hc, hl = lc + generator.integers(1, 2**10, size=3000), ll  # v_h / v_l = 1 + O(2**-30)
    high, low = quotient_roots(hc, hl), quotient_roots(lc, ll)
    _, plain = rounded_differences(high, low)
    values, refined = refined_differences(hc, hl, lc, ll, high, low)
    assert plain.mean() < 0.2 and refined.mean() > 0.95
    for k in np.flatnonzero(refined)[:500].tolist():
        exact = nearest_float_sqrt_difference_ratio(
            int(hc[k]) ** 2, int(hl[k]), int(lc[k]) ** 2, int(ll[k])
        )
        assert values[k] == exact


def test_zero_and_non_finite_values_stay_undecided() -> None:
    _, decided = rounded(ints([0, 5]), ints([7, 0]))
    assert not decided.any()
    high = quotient_roots(ints([10]), ints([3]))
    _, same = refined_differences(ints([10]), ints([3]), ints([10]), ints([3]), high, high)
    assert not same.any()


def test_without_extended_precision_nothing_is_decided(monkeypatch: pytest.MonkeyPatch) -> None:
    monkeypatch.setattr(rounded_roots, "EXTENDED", False)
    _, decided = rounded(ints([3, 4]), ints([2, 1]))
    assert not decided.any()


@pytest.mark.skipif(platform.machine() not in ("x86_64", "AMD64"), reason="x87 platforms only")
def test_x86_64_arithmetic_passes_the_extended_precision_probe() -> None:
    """On x86-64 numpy's longdouble is the x87 80-bit format: the probe must find it (else
    the columnar writer would silently take the slow path everywhere)."""
    assert rounded_roots._extended_arithmetic()
