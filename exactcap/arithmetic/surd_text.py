"""The text of a surd: its terms written out, its symbols' names, and cheap lower bounds
on those texts' lengths.

A surd's terms are written smallest monomial first, ``4 + sqrt(2)/5``, each coefficient in
lowest terms and of any size (:func:`exactcap.arithmetic.rationals.integer_text`), each
symbol by its tower's name, ``sqrt(radicand)`` (:class:`SymbolNames`, formatted on first
use). Reports that show an exact value only when it is short ask
:func:`text_length_at_least` first, so that a long value is never written out just to be
measured.

Complexity: linear in the terms and the digits written; the bounds are O(terms) (a nested
name's bound once per symbol).
"""

from __future__ import annotations

from collections.abc import Callable
from fractions import Fraction
from typing import Any, Protocol

from exactcap.arithmetic.rationals import format_rational, integer_text

__all__ = ["SymbolNames", "format_terms", "text_length_at_least"]

Terms = dict[tuple[int, ...], Any]


class _Named(Protocol):
    def name(self, symbol: int) -> str: ...


class SymbolNames:
    """The printable names of a tower's symbols, ``sqrt(radicand)``.

    A name is formatted on first use and kept (most symbols of a large analysis are never
    printed); :meth:`length_at_least` bounds a name's length without formatting it.
    ``radicands`` is the tower's own list (symbol ``k``'s radicand at ``k``), shared.
    """

    def __init__(self, radicands: list[Any]) -> None:
        self._radicands = radicands
        self._names: list[str | None] = []  # None: not formatted yet
        self._bounds: dict[int, int] = {}  # lower bounds of names not formatted yet
        self._all: tuple[str, ...] = ()

    def add(self, name: str | None) -> None:
        """The next symbol's name (None: format it from its radicand when asked)."""
        self._names.append(name)

    def all(self) -> tuple[str, ...]:
        """Every name, in order (rebuilt only after a new symbol)."""
        if len(self._all) != len(self._names):
            self._all = tuple(self.name(k) for k in range(len(self._names)))
        return self._all

    def name(self, symbol: int) -> str:
        """The name of ``symbol``, formatted now if it was not."""
        name = self._names[symbol]
        if name is None:
            name = self._names[symbol] = f"sqrt({self._radicands[symbol]})"
        return name

    def length_at_least(self, symbol: int) -> int:
        """A lower bound on ``len(self.name(symbol))`` that formats nothing new: the length
        of a formatted name, else ``sqrt(`` and ``)`` around the radicand's bound (kept)."""
        name = self._names[symbol]
        if name is not None:
            return len(name)
        bound = self._bounds.get(symbol)
        if bound is None:
            terms = self._radicands[symbol].terms
            bound = self._bounds[symbol] = 6 + text_length_at_least(terms, self.length_at_least)
        return bound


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
