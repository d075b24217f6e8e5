"""``float_reprs`` spells every double as ``repr`` does: random bit patterns of every
exponent, the ends of orjson's range, halfway ties, square roots like the table's, and
arrays of any float (hypothesis)."""

from __future__ import annotations

import math
import struct

import numpy as np
import pytest
from hypothesis import given
from hypothesis import strategies as st
from hypothesis.extra.numpy import arrays

from exactcap.reports import float_texts
from exactcap.reports.float_texts import POSITIONAL, float_reprs


def reprs(values: np.ndarray) -> list[str]:
    return [repr(value) for value in values.tolist()]


def test_random_bit_patterns_of_every_exponent() -> None:
    """Uniform mantissas with binary exponents from 2**-20 to 2**60: both ends of
    ``POSITIONAL`` and well past them, so both spellings are exercised."""
    rng = np.random.default_rng(17)
    count = 200_000
    mantissas = rng.integers(0, 2**52, count, dtype=np.uint64)
    exponents = rng.integers(1023 - 20, 1023 + 60, count, dtype=np.uint64)
    signs = rng.integers(0, 2, count, dtype=np.uint64) << np.uint64(63)
    values = (signs | (exponents << np.uint64(52)) | mantissas).view(np.float64)
    low, high = POSITIONAL
    inside = np.count_nonzero((np.abs(values) >= low) & (np.abs(values) < high))
    assert 0.5 * count < inside < 0.95 * count  # both spellings are exercised
    assert float_reprs(values) == reprs(values)


def test_the_ends_of_the_range_and_special_values() -> None:
    edges = []
    for edge in POSITIONAL:
        below = edge
        for _ in range(3):
            below = math.nextafter(below, 0.0)
        value = below
        for _ in range(7):
            edges += [value, -value]
            value = math.nextafter(value, math.inf)
    specials = [0.0, -0.0, math.inf, -math.inf, math.nan, 5e-324, 2.2250738585072014e-308]
    specials += [1.7976931348623157e308, 1e-5, 9.999999999999999e-05, 1.5e-07, 123.0, 1e15]
    values = np.array(edges + specials)
    assert float_reprs(values) == reprs(values)
    assert float_reprs(np.array([1e-5, 1e16, 0.0001, 1e15])) == [
        "1e-05",
        "1e+16",
        "0.0001",
        "1000000000000000.0",
    ]


def test_halfway_ties_go_to_even() -> None:
    """In ``[2**46, 2**47)`` a double is a multiple of ``2**-6``; an odd multiple of
    ``1/8`` there has 18 significant digits ending in 5, and both of its 17-digit
    neighbours (0.005 away) read back as it (half an ulp is 0.0078), while no 16-digit
    decimal does (0.025 away at least): the shortest digits are a halfway tie, which
    ``repr`` breaks to even (``.125 -> .12``, ``.375 -> .38``)."""
    assert repr(101065508335255.125) == "101065508335255.12"
    assert float_reprs(np.array([101065508335255.125, -101065508335255.375])) == [
        "101065508335255.12",
        "-101065508335255.38",
    ]
    rng = np.random.default_rng(3)
    eighths = 2 * rng.integers(8 * 10**14 // 2, 2**50 // 2, 50_000) + 1  # odd numerators
    values = eighths.astype(np.float64) / 8
    assert np.all(values * 8 == eighths)  # exact
    assert float_reprs(values) == reprs(values)


def test_square_roots_and_quotients_like_the_table() -> None:
    """Distances ``sqrt(L)``, ``c / sqrt(L)`` and differences of such, as the writer spells
    them, mostly 16-17 significant digits."""
    rng = np.random.default_rng(5)
    squares = rng.integers(1, 2**53, 100_000)
    roots = np.sqrt(squares.astype(np.float64))
    quotients = rng.integers(1, 2**40, 100_000) / roots
    values = np.concatenate([roots, quotients, roots - quotients])
    assert float_reprs(values) == reprs(values)


def test_any_layout_of_the_input() -> None:
    """Strided views, other float widths and empty columns give the doubles' texts."""
    values = np.linspace(0.1, 3e6, 101)
    assert float_reprs(values[::3]) == reprs(values[::3])
    single = values.astype(np.float32)
    assert float_reprs(single) == reprs(single.astype(np.float64))
    assert float_reprs(np.array([], dtype=np.float64)) == []


@given(arrays(np.float64, st.integers(0, 40), elements=st.floats(width=64)))
def test_every_double_as_repr(values: np.ndarray) -> None:
    assert float_reprs(values) == reprs(values)


@given(st.integers(0, 2**64 - 1))
def test_every_bit_pattern_as_repr(bits: int) -> None:
    (value,) = struct.unpack("<d", bits.to_bytes(8, "little"))
    assert float_reprs(np.array([value])) == [repr(value)]


def test_the_installed_orjson_agrees_and_a_disagreeing_one_is_not_used(
    monkeypatch: pytest.MonkeyPatch,
) -> None:
    assert float_texts.ORJSON_AGREES  # else every column would take the slow path
    monkeypatch.setattr(float_texts, "ORJSON_AGREES", False)
    monkeypatch.setattr(float_texts, "_orjson_texts", lambda column: ["wrong"] * len(column))
    values = np.array([0.1, 629737.2776467977, 1e-05])
    assert float_reprs(values) == ["0.1", "629737.2776467977", "1e-05"]
