"""Whole-array float64 filters with rigorous error bounds, to skip exact work that must fail.

An :class:`Enclosed` array holds doubles ``value`` and bounds ``bound`` with ``|value - x| <=
bound`` for the exact real numbers ``x`` that the same formula gives on the exact inputs. It
serves one purpose: *skipping* exact tests whose outcome it proves. Mostly candidates whose
exact test is certain to fail (a cone test whose cross product is provably ``<= 0``, a box
provably farther than the radius), so that exact arithmetic runs only on the few candidates
that may pass; and, where a caller asks (:func:`certainly_positive`), tests certain to pass.
It decides nothing it cannot prove: a candidate it keeps goes through the unchanged exact
test unless every strict condition of it is proven, and it keeps every candidate it cannot
rule out (NaN, overflow and infinite bounds all keep, and are never certain).

The bounds follow the standard model ``fl(a op b) = (a op b)(1 + d), |d| <= u = 2**-53``
(Higham, *Accuracy and Stability of Numerical Algorithms*, ch. 2): for ``a + b``,
``e_a + e_b + u |fl(a + b)|``; for ``a * b``, ``|a| e_b + |b| e_a + e_a e_b + u |fl(a b)|``
(``|a|`` the double, so ``|x_a| <= |a| + e_a``), each inflated by ``(1 + 8u)`` and the
smallest subnormal, which covers the rounding of the bound's own computation and underflow.
Inputs are correctly rounded doubles of exact numbers (``u |value|`` plus the smallest
subnormal); a number too large for a double enters as infinity with an infinite bound.

``a / b`` bounds ``|x_a / x_b - q| <= (e_a + |q| e_b) / (|b| - e_b) + u |q|`` for ``|b| > e_b``
(infinite otherwise).

Complexity: a constant number of numpy operations per arithmetic operation.
"""

from __future__ import annotations

import math
from collections.abc import Iterable
from dataclasses import dataclass
from typing import Any

import numpy as np
from numpy.typing import NDArray

__all__ = [
    "Enclosed",
    "certainly_positive",
    "lower_bounds",
    "nearest_double",
    "possibly_positive",
    "possibly_zero",
    "upper_bounds",
]

_U = 2.0**-53
_GROW = 1.0 + 8 * _U
_TINY = 5e-324

Floats = NDArray[np.float64]


def nearest_double(value: Any) -> float:
    """The correctly rounded double of an exact number (``float`` rounds ints, Fractions and
    surds to nearest); infinity when it is too large for a double."""
    try:
        return float(value)
    except OverflowError:
        return math.inf if value > 0 else -math.inf


@dataclass(frozen=True, slots=True)
class Enclosed:
    """Doubles with rigorous absolute error bounds, elementwise (see the module docstring)."""

    value: Floats
    bound: Floats

    @classmethod
    def of(cls, numbers: Iterable[Any]) -> Enclosed:
        """The correctly rounded doubles of exact numbers (ints, Fractions, surds), bounded."""
        return cls.of_doubles(np.array([nearest_double(x) for x in numbers], dtype=np.float64))

    def take(self, index: Any) -> Enclosed:
        """The elements at ``index`` (numpy indexing, broadcasting as numpy does)."""
        return Enclosed(self.value[index], self.bound[index])

    def __add__(self, other: Enclosed) -> Enclosed:
        with np.errstate(all="ignore"):
            value = self.value + other.value
            return Enclosed(value, (self.bound + other.bound + _U * np.abs(value)) * _GROW + _TINY)

    def __sub__(self, other: Enclosed) -> Enclosed:
        with np.errstate(all="ignore"):
            value = self.value - other.value
            return Enclosed(value, (self.bound + other.bound + _U * np.abs(value)) * _GROW + _TINY)

    def __neg__(self) -> Enclosed:
        return Enclosed(-self.value, self.bound)

    def __mul__(self, other: Enclosed) -> Enclosed:
        with np.errstate(all="ignore"):
            value = self.value * other.value
            bound = (
                np.abs(self.value) * other.bound
                + np.abs(other.value) * self.bound
                + self.bound * other.bound
                + _U * np.abs(value)
            )
            return Enclosed(value, bound * _GROW + _TINY)

    def __truediv__(self, other: Enclosed) -> Enclosed:
        """``a / b``: ``(e_a + |q| e_b) / (|b| - e_b) + u |q|``, infinite unless ``|b| > e_b``."""
        with np.errstate(all="ignore"):
            value = self.value / other.value
            margin = np.abs(other.value) - other.bound
            bound = (self.bound + np.abs(value) * other.bound) / margin + _U * np.abs(value)
            bound = np.where(margin > 0, bound * _GROW + _TINY, math.inf)
            return Enclosed(value, bound)

    @classmethod
    def of_doubles(cls, value: Floats) -> Enclosed:
        """Doubles that are the correctly rounded values of exact numbers, bounded."""
        return cls(value, _rounding_bound(value))


def _rounding_bound(value: Floats) -> Floats:
    with np.errstate(all="ignore"):
        bound = _U * np.abs(value) + _TINY
    bound[~np.isfinite(value)] = math.inf
    return bound


def possibly_positive(x: Enclosed) -> NDArray[np.bool_]:
    """False only where the exact number is certainly ``<= 0`` (unknown keeps: True)."""
    return ~(upper_bounds(x) <= 0)


def certainly_positive(x: Enclosed) -> NDArray[np.bool_]:
    """True only where the exact number is certainly ``> 0`` (unknown: False)."""
    return lower_bounds(x) > 0


def possibly_zero(x: Enclosed) -> NDArray[np.bool_]:
    """False only where the exact number is certainly not ``0`` (unknown keeps: True)."""
    return ~((lower_bounds(x) > 0) | (upper_bounds(x) < 0))


def lower_bounds(x: Enclosed) -> Floats:
    """Doubles certainly ``<=`` the exact numbers (``-inf`` where unknown)."""
    with np.errstate(all="ignore"):
        low = x.value - x.bound
        low = low - (_U * np.abs(low)) * _GROW - _TINY
    return np.where(np.isnan(low), -math.inf, low)


def upper_bounds(x: Enclosed) -> Floats:
    """Doubles certainly ``>=`` the exact numbers (``inf`` where unknown)."""
    with np.errstate(all="ignore"):
        high = x.value + x.bound
        high = high + (_U * np.abs(high)) * _GROW + _TINY
    return np.where(np.isnan(high), math.inf, high)
