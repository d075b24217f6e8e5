"""Float64 numbers that carry a rigorous forward error bound: the disc-finger float twin.

A :class:`BoundedFloat` is the double ``value`` that plain float64 code computes, together
with ``bound``, a proven upper bound on ``|value - x|`` where ``x`` is the exact real number
the same formula gives on the exact input. Each operation rounds to nearest exactly as
float code does, so ``value`` is bit for bit what a float implementation computes; the bound
follows the standard model ``fl(a op b) = (a op b)(1 + d), |d| <= u = 2**-53`` (Higham,
*Accuracy and Stability of Numerical Algorithms*, ch. 2), propagated through ``+ - * /`` and
``sqrt``, and inflated by ``(1 + 8u)`` plus the smallest subnormal to cover the rounding of
the bound's own computation. Sums and products use the exact rounding error (TwoSum,
Dekker's TwoProduct) instead of ``u |result|``, so exact operations on exact inputs keep a
zero bound and an exactly zero result is then certified. Overflow makes the bound infinite.

A :class:`FloatContext` plays the part of :class:`exactcap.arithmetic.surds.SqrtTower`, so the exact
grown-boundary and grasp code runs unchanged in float64 (the twin *is* the same algorithm).
Every sign it takes is a decision: the context records it with its value and bound, and the
decision is *certified* when ``|value| > bound``: then its sign is provably the exact one.

Complexity: each operation is a constant number of float operations.
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from fractions import Fraction

from exactcap.arithmetic.ordering import Scoped, SignOrdered, decision_site

__all__ = ["BoundedFloat", "Decision", "FloatContext"]

_U = 2.0**-53
_GROW = 1.0 + 8 * _U
_TINY = 5e-324


@dataclass(frozen=True, slots=True)
class Decision:
    """One sign taken by float code: where (scope and predicate), the value and its bound."""

    scope: tuple[object, ...]
    predicate: str
    sign: int
    value: float
    bound: float

    @property
    def certified(self) -> bool:
        """Whether the float sign is provably the sign of the exact value.

        Either the value is farther from zero than its bound, or the bound is zero (the float
        value is the exact value, zero included).
        """
        return abs(self.value) > self.bound or self.bound == 0


class FloatContext(Scoped):
    """The arithmetic context of the float twin: makes bounded floats, records decisions."""

    def __init__(self) -> None:
        self.decisions: list[Decision] = []

    def __call__(self, value: object) -> BoundedFloat:
        """``value`` rounded to the nearest double, with its rounding error as the bound."""
        if isinstance(value, BoundedFloat):
            return value
        if isinstance(value, bool) or not isinstance(value, (int, Fraction)):
            raise TypeError(f"bounded floats start from exact ints or Fractions, not {value!r}")
        exact = Fraction(value)
        try:
            nearest = exact.numerator / exact.denominator
        except OverflowError:
            return BoundedFloat(self, math.inf if exact > 0 else -math.inf, math.inf)
        error = abs(Fraction(nearest) - exact)
        bound = 0.0 if error == 0 else math.nextafter(float(error), math.inf)
        return BoundedFloat(self, nearest, bound)

    def zero(self) -> BoundedFloat:
        return BoundedFloat(self, 0.0, 0.0)

    def sqrt(self, value: object) -> BoundedFloat:
        """``math.sqrt`` with its bound (the caller has checked the sign, as float code does)."""
        x = self(value) if not isinstance(value, BoundedFloat) else value
        if x.sign() < 0:
            raise ValueError("square root of a negative float")
        if x.value <= 0:
            return BoundedFloat(self, 0.0, _grow(math.sqrt(x.bound)))
        root = math.sqrt(x.value)
        propagated = min(x.bound / root, math.sqrt(x.bound))
        return BoundedFloat(self, root, _grow(propagated + _U * root))

    def record(self, value: float, bound: float) -> int:
        sign = (value > 0) - (value < 0)
        self.decisions.append(Decision(self._scope, decision_site(), sign, value, bound))
        return sign


def _grow(bound: float) -> float:
    """``bound`` pushed up past the rounding of its own computation (0 stays 0)."""
    if not bound:
        return 0.0
    return bound * _GROW + _TINY if math.isfinite(bound) else math.inf


def _two_sum(a: float, b: float) -> tuple[float, float]:
    """``s = fl(a + b)`` and the exact error ``a + b - s`` (Knuth's TwoSum)."""
    s = a + b
    virtual = s - a
    return s, (a - (s - virtual)) + (b - virtual)


_SPLITTER = 134217729.0  # 2**27 + 1


def _two_product(a: float, b: float) -> tuple[float, float]:
    """``p = fl(a * b)`` and the exact error ``a * b - p`` (Dekker's TwoProduct).

    Exact unless the product underflows or the operands exceed about 2**996; those cases
    get a conservative error instead.
    """
    p = a * b
    if not math.isfinite(p) or abs(a) > 2.0**995 or abs(b) > 2.0**995:
        return p, math.inf
    if (p != 0 and abs(p) < 2.0**-960) or (p == 0 and a != 0 and b != 0):
        return p, _U * abs(p) + _TINY
    a_high = _SPLITTER * a
    a_high = a_high - (a_high - a)
    b_high = _SPLITTER * b
    b_high = b_high - (b_high - b)
    a_low, b_low = a - a_high, b - b_high
    return p, ((a_high * b_high - p) + a_high * b_low + a_low * b_high) + a_low * b_low


class BoundedFloat(SignOrdered):
    """A double with a proven bound on its distance to the exact value (see the module)."""

    __slots__ = ("bound", "tower", "value")

    def __init__(self, tower: FloatContext, value: float, bound: float) -> None:
        self.tower = tower
        self.value = value
        self.bound = bound if math.isfinite(value) else math.inf

    def _coerce(self, other: object) -> BoundedFloat | None:
        if isinstance(other, BoundedFloat):
            return other
        if isinstance(other, bool) or not isinstance(other, (int, Fraction)):
            return None
        return self.tower(other)

    def __add__(self, other: object) -> BoundedFloat:
        b = self._coerce(other)
        if b is None:
            return NotImplemented
        total, error = _two_sum(self.value, b.value)
        return BoundedFloat(self.tower, total, _grow(self.bound + b.bound + abs(error)))

    __radd__ = __add__

    def __neg__(self) -> BoundedFloat:
        return BoundedFloat(self.tower, -self.value, self.bound)

    def __sub__(self, other: object) -> BoundedFloat:
        b = self._coerce(other)
        if b is None:
            return NotImplemented
        if b is self:
            return BoundedFloat(self.tower, 0.0, 0.0)  # x - x = 0 exactly, whatever x is
        return self + (-b)

    def __rsub__(self, other: object) -> BoundedFloat:
        b = self._coerce(other)
        if b is None:
            return NotImplemented
        return b + (-self)

    def __mul__(self, other: object) -> BoundedFloat:
        b = self._coerce(other)
        if b is None:
            return NotImplemented
        product, error = _two_product(self.value, b.value)
        propagated = abs(self.value) * b.bound + abs(b.value) * self.bound + self.bound * b.bound
        return BoundedFloat(self.tower, product, _grow(propagated + abs(error)))

    __rmul__ = __mul__

    def __truediv__(self, other: object) -> BoundedFloat:
        b = self._coerce(other)
        if b is None:
            return NotImplemented
        if b.value == 0:
            raise ZeroDivisionError("float division by zero")
        quotient = self.value / b.value
        margin = abs(b.value) - b.bound
        if margin <= 0:
            return BoundedFloat(self.tower, quotient, math.inf)
        propagated = (abs(self.value) * b.bound + abs(b.value) * self.bound) / (
            abs(b.value) * margin
        )
        return BoundedFloat(self.tower, quotient, _grow(propagated + _U * abs(quotient)))

    def __rtruediv__(self, other: object) -> BoundedFloat:
        a = self._coerce(other)
        if a is None:
            return NotImplemented
        return a / self

    def __pow__(self, exponent: int) -> BoundedFloat:
        result = self.tower(1)
        for _ in range(exponent):
            result = result * self
        return result

    def sign(self) -> int:
        """The float sign, recorded as a decision with its bound."""
        return self.tower.record(self.value, self.bound)

    def rational_value(self) -> None:
        """Never known exactly (the interface of :class:`exactcap.arithmetic.surds.Surd`)."""
        return None

    def _compare(self, other: object) -> int | None:
        b = self._coerce(other)
        if b is None:
            return None
        difference = self - b
        return self.tower.record(difference.value, difference.bound)

    def minimum(self, other: BoundedFloat) -> tuple[BoundedFloat, bool]:
        """The smaller of two values without deciding which: ``(min, self was taken)``.

        ``|min(x, y) - min(x~, y~)| <= max(bound_x, bound_y)``, so the minimum is as good as
        its worse operand however a tie within the bounds is broken; no decision is recorded.
        """
        taken = self.value <= other.value
        value = self.value if taken else other.value
        return BoundedFloat(self.tower, value, max(self.bound, other.bound)), taken

    def enclosure(self, bits: int = 64) -> tuple[Fraction, Fraction]:
        """Rationals certainly enclosing the exact value (``bits`` is ignored)."""
        if not math.isfinite(self.value) or not math.isfinite(self.bound):
            raise OverflowError("no finite enclosure")
        centre, radius = Fraction(self.value), Fraction(self.bound)
        return centre - radius, centre + radius

    def __float__(self) -> float:
        return self.value

    def __str__(self) -> str:
        return repr(self.value)

    def __repr__(self) -> str:
        return f"BoundedFloat({self.value!r} +- {self.bound!r})"
