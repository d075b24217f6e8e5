"""Numbers whose signs are decisions: comparisons from one sign, and where each was taken.

Two number types decide the disc-finger algorithm: the exact :class:`~exactcap.arithmetic.
surds.Surd` and the float twin's :class:`~exactcap.arithmetic.bounded_floats.BoundedFloat`.
Both derive every comparison from one three-way sign (:class:`SignOrdered`), and both
contexts label the signs they take with a scope (:class:`Scoped`: the grown boundary, one
grasp candidate, the ranking) and with the predicate that took it (:func:`decision_site`),
so the disc checker can line the two runs' decisions up one by one.
"""

from __future__ import annotations

import sys
from collections.abc import Iterator
from contextlib import contextmanager
from fractions import Fraction
from typing import Any

__all__ = ["Scoped", "SignOrdered", "decision_site", "sign"]


class Scoped:
    """A context that labels the signs it takes with the current scope (see ``scope``)."""

    _scope: tuple[object, ...] = ("grown boundary",)

    @contextmanager
    def scope(self, *label: object) -> Iterator[None]:
        """Attribute the signs taken inside to ``label`` (a grasp candidate, say)."""
        previous = self._scope
        self._scope = label
        try:
            yield
        finally:
            self._scope = previous


class SignOrdered:
    """Comparisons and truth from one three-way ``_compare`` and ``sign``, for number types.

    ``_compare(other)`` returns the sign of ``self - other`` (None for foreign types), so
    every comparison is one sign: exact for :class:`Surd`, a recorded decision for the float
    twin's numbers. Such numbers are not hashable (equal values may be written differently).
    """

    __slots__ = ()

    def _compare(self, other: object) -> int | None:
        raise NotImplementedError

    def sign(self) -> int:
        raise NotImplementedError

    def __eq__(self, other: object) -> bool:
        compared = self._compare(other)
        return NotImplemented if compared is None else compared == 0

    def __lt__(self, other: object) -> bool:
        compared = self._compare(other)
        return NotImplemented if compared is None else compared < 0

    def __le__(self, other: object) -> bool:
        compared = self._compare(other)
        return NotImplemented if compared is None else compared <= 0

    def __gt__(self, other: object) -> bool:
        compared = self._compare(other)
        return NotImplemented if compared is None else compared > 0

    def __ge__(self, other: object) -> bool:
        compared = self._compare(other)
        return NotImplemented if compared is None else compared >= 0

    __hash__ = None  # type: ignore[assignment]

    def __bool__(self) -> bool:
        return self.sign() != 0


_ARITHMETIC = frozenset(
    {"sign", "_sign", "_compare", "record", "_log", "__eq__", "__ne__", "__lt__", "__le__",
     "__gt__", "__ge__", "__bool__", "sqrt", "decision_site", "<lambda>", "<genexpr>"}
)  # fmt: skip


def sign(value: Any) -> int:
    """-1, 0 or 1: of an int or Fraction by comparison, of any other number (a surd, the float
    twin's bounded float) by its own ``sign()``, one decision. O(1) for rationals."""
    if isinstance(value, (int, Fraction)):
        return (value > 0) - (value < 0)
    return int(value.sign())


def decision_site() -> str:
    """The name of the innermost function outside the arithmetic that is taking a sign."""
    frame = sys._getframe(1)
    while frame is not None and frame.f_code.co_name in _ARITHMETIC:
        frame = frame.f_back  # type: ignore[assignment]
    return frame.f_code.co_name.lstrip("_") if frame is not None else "?"
