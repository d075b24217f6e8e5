"""The arithmetic context: rational coordinates as integers over one common denominator.

Why integers: every decision exactcap makes is the sign of a polynomial that is homogeneous
in the coordinates (cross products, dot products, differences of squared distances), so
multiplying all coordinates by a positive common denominator ``scale`` changes no answer.
After that, every operation is on Python ``int``s, which CPython computes without
allocation for small values. Measured on this project's machine (``benchmarks/
bench_number_types.py``), one orientation test costs about 1.5x a float one with ``int``,
about 7x with gmpy2 ``mpq`` and about 60x with ``fractions.Fraction``.

Lengths in the frame are ``scale`` times the user's, squared lengths ``scale**2`` times.
The frame is an object kept apart from the numbers it describes, as sympy's ``Domain``s are:
a value without its frame means nothing.
"""

from __future__ import annotations

import math
from collections.abc import Iterable
from dataclasses import dataclass
from fractions import Fraction

__all__ = ["IntegerFrame"]


@dataclass(frozen=True, slots=True)
class IntegerFrame:
    """Integer coordinates ``X = x * scale`` for rationals ``x`` whose denominators divide scale."""

    scale: int

    @classmethod
    def for_values(cls, values: Iterable[Fraction]) -> IntegerFrame:
        """The frame whose scale is the least common multiple of the values' denominators."""
        return cls(math.lcm(1, *(value.denominator for value in values)))

    def to_int(self, value: Fraction) -> int:
        """The integer representing ``value`` (its denominator must divide the scale)."""
        quotient, remainder = divmod(self.scale, value.denominator)
        if remainder:
            raise ValueError(f"{value} is not representable with scale {self.scale}")
        return value.numerator * quotient

    def coordinate(self, value: Fraction | int) -> Fraction:
        """The user's rational for a frame coordinate (a length, or a frame-unit rational)."""
        if isinstance(value, int):
            return Fraction(value, self.scale)
        return Fraction(value.numerator, value.denominator * self.scale)

    def squared_length(self, value: Fraction | int) -> Fraction:
        """The user's rational for a squared length measured in the frame."""
        if isinstance(value, int):
            return Fraction(value, self.scale * self.scale)
        return Fraction(value.numerator, value.denominator * self.scale * self.scale)
