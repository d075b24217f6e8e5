"""The text of a surd: its terms written out, and a cheap lower bound on that text's length.

A surd's terms are written smallest monomial first, ``4 + sqrt(2)/5``, each coefficient in
lowest terms and of any size (:func:`exactcap.arithmetic.rationals.integer_text`), each
symbol by its tower's name. Reports that show an exact value only when it is short ask
:func:`text_length_at_least` first, so that a long value is never written out just to be
measured.

Complexity: linear in the terms and the digits written; the bound is O(terms).
"""

from __future__ import annotations

from collections.abc import Callable
from fractions import Fraction
from typing import Any, Protocol

from exactcap.arithmetic.rationals import format_rational, integer_text

__all__ = ["format_terms", "text_length_at_least"]

Terms = dict[tuple[int, ...], Any]


class _Named(Protocol):
    def name(self, symbol: int) -> str: ...


def _digits_at_least(value: int) -> int:
    """A lower bound on the decimal digits of ``value > 0``: ``value >= 2**(b - 1)`` and
    ``0.30102 < log10(2)``."""
    return (value.bit_length() - 1) * 30102 // 100000 + 1


def text_length_at_least(terms: Terms, name_length: Callable[[int], int] | None = None) -> int:
    """A lower bound on ``len(format_terms(tower, terms))`` (see there): every term's
    coefficient digits, each symbol's name (at least ``name_length(symbol)`` characters,
    else one) and the separators between."""
    if not terms:
        return 1
    total = 3 * (len(terms) - 1)  # " + " or " - " between terms
    for monomial, coefficient in terms.items():
        numerator, denominator = abs(int(coefficient.numerator)), int(coefficient.denominator)
        names = len(monomial) - 1 if monomial else 0  # the "*" of "a*b*c"
        names += sum(map(name_length, monomial)) if name_length else len(monomial)
        if not monomial:
            total += _digits_at_least(numerator)
            total += 1 + _digits_at_least(denominator) if denominator != 1 else 0
            continue
        total += names
        total += 1 + _digits_at_least(numerator) if numerator != 1 else 0
        total += 1 + _digits_at_least(denominator) if denominator != 1 else 0
    return total


def format_terms(tower: _Named, terms: Terms) -> str:
    """The terms written out, smallest monomial first (``4 + sqrt(2)/5``)."""
    if not terms:
        return "0"
    parts: list[str] = []
    for monomial, coefficient in sorted(terms.items(), key=lambda item: (len(item[0]), item[0])):
        names = "*".join(tower.name(s) for s in monomial)
        magnitude = Fraction(int(abs(coefficient).numerator), int(abs(coefficient).denominator))
        if not monomial:
            text = format_rational(magnitude)
        elif magnitude.denominator == 1:
            text = names if magnitude == 1 else f"{integer_text(magnitude.numerator)}*{names}"
        elif magnitude.numerator == 1:
            text = f"{names}/{integer_text(magnitude.denominator)}"
        else:
            numerator, denominator = (integer_text(part) for part in magnitude.as_integer_ratio())
            text = f"{numerator}*{names}/{denominator}"
        negative = coefficient < 0
        if not parts:
            parts.append(f"-{text}" if negative else text)
        else:
            parts.append(f"- {text}" if negative else f"+ {text}")
    return " ".join(parts)
