"""The number policy: what exactcap accepts as an exact rational, and how it prints one.

exactcap decides everything with exact rationals. This module is the single gate through
which numbers enter, in the spirit of CPython's ``fractions.py``:

* ``int`` (not ``bool``) and any :class:`numbers.Rational` (``Fraction``, gmpy2 ``mpq`` and
  ``mpz``, numpy integers) are taken as they are.
* ``str`` in one of two strict forms: a decimal ``[+-]digits[.digits][e[+-]digits]``
  (``"0.1"``, ``"-2.5e-3"``, ``".5"``) read as the exact decimal it spells, or a fraction
  ``[+-]p/q`` with ``q > 0``. No whitespace, no ``nan``/``inf``, no underscores.
* :class:`decimal.Decimal` when finite (it is an exact decimal).
* ``float`` is refused: a float is exact only as the binary number it stores, which is
  rarely what was meant by ``0.1``. :func:`from_float` converts one explicitly, either to its
  exact binary value or to the shortest decimal that round-trips.

JSON numbers are handed to :func:`to_rational` as their literal text, so ``0.1`` in a JSON
file means exactly 1/10 (see :mod:`exactcap.inputs.exact_json`).

Exact values are returned as :class:`fractions.Fraction`: the standard library's rational,
which every caller can use. The hot paths of exactcap do not compute with it; they work on
integers over a common denominator (:mod:`exactcap.arithmetic.frame`).
"""

from __future__ import annotations

import decimal
import math
import numbers
import re
from fractions import Fraction
from typing import Literal

from exactcap.errors import NumberError

__all__ = [
    "MAX_DIGITS",
    "MAX_EXPONENT",
    "format_point",
    "format_rational",
    "from_float",
    "integer_text",
    "parse_rational_text",
    "to_rational",
]

#: Largest decimal exponent accepted in a decimal literal (``1e999999`` is refused): beyond
#: it the exact value is an integer of tens of thousands of digits, which is never a
#: coordinate anybody meant.
MAX_EXPONENT = 10_000

#: Longest run of digits accepted in one literal (below CPython's own 4300-digit limit on
#: ``int(str)``, so that a long literal gets this clear error rather than CPython's).
MAX_DIGITS = 4_000

_DECIMAL = re.compile(
    r"(?P<sign>[-+]?)(?P<int>[0-9]*)(?:\.(?P<frac>[0-9]*))?(?:[eE](?P<exp>[-+]?[0-9]+))?",
)
_FRACTION = re.compile(r"(?P<sign>[-+]?)(?P<num>[0-9]+)/(?P<den>[0-9]+)")


def _show(text: str) -> str:
    """Quote ``text`` for a message, shortened so that a message stays one readable line."""
    return repr(text if len(text) <= 40 else text[:37] + "...")


def parse_rational_text(text: str) -> Fraction:
    """Read the exact rational spelled by ``text`` (a decimal or ``p/q`` literal).

    Raises :class:`NumberError` with a one-line reason for anything else. Cost is linear in
    the length of ``text`` plus the cost of building the integer ``10**exponent``.
    """
    if len(text) > MAX_DIGITS + 16:
        raise NumberError(f"number {_show(text)} is too long ({len(text)} characters)")
    match = _FRACTION.fullmatch(text)
    if match is not None:
        num_text, den_text = match["num"], match["den"]
        if len(num_text) > MAX_DIGITS or len(den_text) > MAX_DIGITS:
            raise NumberError(f"number {_show(text)} has more than {MAX_DIGITS} digits")
        den = int(den_text)
        if den == 0:
            raise NumberError(f"number {_show(text)} has a zero denominator")
        num = int(num_text)
        return Fraction(-num if match["sign"] == "-" else num, den)
    match = _DECIMAL.fullmatch(text)
    if match is None or not (match["int"] or match["frac"]):
        raise NumberError(
            f"{_show(text)} is not an exact number (expected an integer, a decimal such as "
            "'0.1' or '-2.5e-3', or a fraction such as '1/3')"
        )
    int_digits, frac_digits = match["int"], match["frac"] or ""
    if len(int_digits) + len(frac_digits) > MAX_DIGITS:
        raise NumberError(f"number {_show(text)} has more than {MAX_DIGITS} digits")
    exponent = int(match["exp"]) if match["exp"] else 0
    exponent -= len(frac_digits)
    if abs(exponent) > MAX_EXPONENT:
        raise NumberError(
            f"number {_show(text)} has a decimal exponent outside the supported range "
            f"-{MAX_EXPONENT}..{MAX_EXPONENT}"
        )
    mantissa = int(int_digits + frac_digits)
    if match["sign"] == "-":
        mantissa = -mantissa
    if exponent >= 0:
        return Fraction(mantissa * 10**exponent)
    return Fraction(mantissa, 10**-exponent)


def to_rational(value: object) -> Fraction:
    """Convert ``value`` to an exact :class:`Fraction` under the policy of this module.

    Accepts ``int``, :class:`numbers.Rational` (``Fraction``, gmpy2 ``mpq``/``mpz``, numpy
    integers), finite :class:`decimal.Decimal` and strings in the forms described in the
    module docstring. Refuses ``bool``, ``float`` (use :func:`from_float`), non-finite and
    non-numeric values with :class:`NumberError`.
    """
    if isinstance(value, bool):
        raise NumberError(f"{value!r} is a boolean, not a number")
    if isinstance(value, int):
        return Fraction(value)
    if isinstance(value, Fraction):
        return value
    if isinstance(value, str):
        return parse_rational_text(value)
    if isinstance(value, numbers.Rational):
        return Fraction(int(value.numerator), int(value.denominator))
    if isinstance(value, decimal.Decimal):
        if not value.is_finite():
            raise NumberError(f"{value!r} is not a finite number")
        return Fraction(value)
    if isinstance(value, float | numbers.Real):
        raise NumberError(
            f"{value!r} is a float, which is not exact; give the number as a string such as "
            "'0.1', or convert explicitly with exactcap.from_float()"
        )
    raise NumberError(f"{value!r} (a {type(value).__name__}) is not a number")


def from_float(value: float, mode: Literal["binary", "shortest"] = "binary") -> Fraction:
    """Convert a float to an exact rational, explicitly.

    ``mode="binary"`` (the default) returns the exact value the double stores
    (``from_float(0.1) == Fraction(3602879701896397, 36028797018963968)``);
    ``mode="shortest"`` returns the shortest decimal that rounds back to the same double
    (``from_float(0.1, "shortest") == Fraction(1, 10)``), which is what a person who typed
    ``0.1`` usually meant. NaN and infinities raise :class:`NumberError`.
    """
    if isinstance(value, bool) or not isinstance(value, float | int):
        raise NumberError(f"from_float() needs a float, not {type(value).__name__}")
    if not math.isfinite(value):
        raise NumberError(f"{value!r} is not a finite number")
    if mode == "binary":
        return Fraction(value)
    if mode == "shortest":
        return parse_rational_text(repr(float(value)))
    raise ValueError(f"mode must be 'binary' or 'shortest', not {mode!r}")


#: Integers below this many bits are converted by ``str``: under CPython's 4300-digit limit.
_STR_BITS = 13_000


def integer_text(value: int) -> str:
    """The decimal digits of an int of any size.

    CPython's ``str`` refuses integers above 4300 digits (a guard against its quadratic
    conversion); exact results of inputs within :mod:`exactcap.inputs.limits` can be longer
    (products of 16384-bit frame integers), so longer ones go through gmpy2, whose
    conversion is subquadratic and unlimited.
    """
    if value.bit_length() < _STR_BITS:
        return str(value)
    import gmpy2

    return str(gmpy2.mpz(value).digits(10))


def format_rational(value: Fraction | int) -> str:
    """The exact text of a rational: ``"26"``, ``"-7"``, ``"169/4"`` (lowest terms), of any
    size (:func:`integer_text`)."""
    value = Fraction(value)
    if value.denominator == 1:
        return integer_text(value.numerator)
    return f"{integer_text(value.numerator)}/{integer_text(value.denominator)}"


def format_point(x: Fraction, y: Fraction) -> str:
    """``(x, y)`` with exact coordinates, as used in messages: ``(2, 5/3)``."""
    return f"({format_rational(x)}, {format_rational(y)})"
