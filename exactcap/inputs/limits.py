"""Limits on untrusted input: what exactcap refuses before it spends time or memory on it.

Every loader checks these (:func:`exactcap.inputs.polygon_files.load_polygon`,
:mod:`exactcap.batch`), each failure a one-line :class:`~exactcap.errors.InputError`. The
defaults admit every polygon the analysis can handle in reasonable time and memory on one
machine, and nothing that could exhaust it:

* file size (64 MiB), checked before reading;
* JSON nesting depth (32; a polygon file needs 3), checked by a linear scan that stops at
  the first bracket too deep, before the JSON parser recurses;
* number literals: digits and decimal exponent (:data:`exactcap.arithmetic.rationals.MAX_DIGITS`,
  :data:`exactcap.arithmetic.rationals.MAX_EXPONENT`), checked while parsing;
* vertex count (100 000);
* bits of each coordinate's numerator and denominator (4096), and of the common
  denominator of all coordinates (16384), which bounds every integer the exact
  predicates multiply;
* every other number a user gives (a radius, a tolerance, an opening in a grasp list) has
  the same bound as a coordinate (:meth:`Limits.check_number`).
"""

from __future__ import annotations

import re
from dataclasses import dataclass
from fractions import Fraction

from exactcap.errors import InputError

__all__ = ["DEFAULT_LIMITS", "Limits"]

_TOKEN = re.compile(r'"(?:[^"\\]|\\.)*"|[\[\]{}]', re.DOTALL)


@dataclass(frozen=True, slots=True)
class Limits:
    """Input limits (see the module docstring for their meaning and defaults)."""

    max_file_bytes: int = 64 * 1024 * 1024
    max_nesting: int = 32
    max_vertices: int = 100_000
    max_coordinate_bits: int = 4096
    max_denominator_bits: int = 16384

    def check_size(self, size: int) -> None:
        if size > self.max_file_bytes:
            raise InputError(
                f"input of {size} bytes exceeds the limit of {self.max_file_bytes} bytes"
            )

    def check_nesting(self, text: str) -> None:
        """Refuse JSON nested deeper than the limit (strings are skipped). O(len(text))."""
        depth = 0
        for match in _TOKEN.finditer(text):
            token = match.group()
            if token in "[{":
                depth += 1
                if depth > self.max_nesting:
                    raise InputError(
                        f"JSON nested deeper than {self.max_nesting} levels "
                        f"(at character {match.start()})"
                    )
            elif token in "]}":
                depth -= 1

    def check_vertices(self, count: int) -> None:
        if count > self.max_vertices:
            raise InputError(f"{count} vertices exceed the limit of {self.max_vertices}")

    def check_coordinate(self, value: Fraction, where: str) -> None:
        self.check_number(value, where, "a coordinate")

    def check_number(self, value: Fraction, where: str, what: str = "a number") -> None:
        """Refuse a rational whose numerator or denominator has more bits than a coordinate
        may (``where`` names it in the message, ``what`` says what it is)."""
        bits = max(value.numerator.bit_length(), value.denominator.bit_length())
        if bits > self.max_coordinate_bits:
            raise InputError(
                f"{where}: {what} of {bits} bits exceeds the limit of "
                f"{self.max_coordinate_bits} bits"
            )

    def check_denominator(self, scale: int) -> None:
        bits = scale.bit_length()
        if bits > self.max_denominator_bits:
            raise InputError(
                f"the coordinates' common denominator has {bits} bits, over the limit of "
                f"{self.max_denominator_bits}"
            )


DEFAULT_LIMITS = Limits()
