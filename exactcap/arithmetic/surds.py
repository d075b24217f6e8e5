"""Exact real numbers in towers of square roots: the arithmetic of disc fingers.

Growing a polygon by a disc of radius ``r`` moves each edge by ``r`` along its unit normal,
``nu / |nu|``, and ``|nu|`` is a square root. Corners of the grown boundary where two arcs
or an arc and an offset edge meet need square roots of numbers that already contain square
roots. So the numbers of issue 4 live in a *tower* ``Q(s_0, s_1, ...)`` where each symbol
``s_k`` is the positive square root of a radicand in ``Q(s_0, ..., s_{k-1})``.

Following sympy's polys ``Domain``s, the arithmetic context is an object kept apart from its
elements: a :class:`SqrtTower` owns the symbols; a :class:`Surd` is a sparse polynomial in
them (every exponent 0 or 1) with gmpy2 ``mpq`` coefficients (the disc analysis runs
about 2x faster than with ``Fraction``, measured by ``benchmarks.bench_discs``), bound to
its tower. Elements of
different towers never mix.

Number policy (as in :mod:`exactcap.arithmetic.rationals`): ``int``, ``Fraction`` and
``mpq`` mix freely with surds; floats are refused. Division by a surd multiplies by its
inverse (conjugates).

Signs are exact. ``x = A + B*s_k`` with ``s_k`` the highest symbol in ``x``: if ``A`` and
``B`` have the same sign (or one is zero) that is the sign of ``x`` (``s_k > 0``); otherwise
``sign(x) = sign(A) * sign(A**2 - B**2 * radicand(s_k))``, and both pieces live lower in the
tower. This needs no independence of the symbols (``sqrt(2)`` and ``sqrt(8)`` may both
appear and still give right answers). In front of it sits a certified interval filter: each
symbol has an enclosure in fixed point (``isqrt`` of its radicand's enclosure, rounded
outwards), and a sign is exact the moment the element's enclosure excludes zero.

Complexity: with ``k`` symbols in an element and ``t`` terms, the filter costs O(t k) integer
multiplications at 64 bits (doubling to 256 if needed); the exact fallback makes at most
three recursive calls per level, O(3^k) calls, each squaring polynomials of up to ``2^k``
terms. Grasp computations use at most four or five symbols per number, and the filter
decides every sign that is not exactly zero or extremely close to it.
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from fractions import Fraction
from typing import Any

from gmpy2 import mpq

from exactcap.arithmetic.ordering import Scoped, SignOrdered, decision_site
from exactcap.arithmetic.radicals import nearest_float
from exactcap.arithmetic.rationals import integer_text
from exactcap.arithmetic.surd_text import SymbolNames, format_terms, text_length_at_least

__all__ = [
    "ExactDecision",
    "Rational",
    "SqrtTower",
    "Surd",
    "SurdPoint",
]

Rational = int | Fraction
Monomial = tuple[int, ...]  # sorted, distinct symbol indices
Coefficient = Any  # gmpy2.mpq
Terms = dict[Monomial, Coefficient]
_ONE = mpq(1)
_ZERO = mpq(0)
_RATIONALS = (int, Fraction, type(_ONE))

_FILTER_BITS = (64, 256)
_PRODUCT_CACHE_SIZE = 1 << 18
_SMALL_PRIMES = tuple(p for p in range(2, 200) if all(p % q for q in range(2, math.isqrt(p) + 1)))


class SqrtTower(Scoped):
    """An arithmetic context: a growing list of positive square roots (the symbols).

    Symbol ``k`` is ``sqrt(radicand_k)`` with ``radicand_k > 0`` an element using only symbols
    below ``k``. Symbols are shared: asking twice for the square root of the same rational
    (up to square factors) or of the same surd returns the same symbol.
    """

    def __init__(self) -> None:
        self._radicands: list[Surd] = []
        self._names = SymbolNames(self._radicands)
        self._keys: dict[object, int] = {}
        self._enclosures: dict[tuple[int, int], tuple[int, int]] = {}
        self._products: dict[
            tuple[Monomial, Monomial], tuple[tuple[Monomial, Coefficient], ...]
        ] = {}
        self.decisions: list[ExactDecision] | None = None
        #: Signs decided by the interval filter, and by the exact method behind it.
        self.filtered = 0
        self.exact_fallbacks = 0

    # -- decision log (for the checker) ---------------------------------------------------------
    def record_decisions(self) -> None:
        """Log every sign taken from now on, as :class:`ExactDecision`s in ``decisions``."""
        self.decisions = []

    def _log(self, sign: int, value: Surd) -> None:
        if self.decisions is not None:
            self.decisions.append(ExactDecision(self._scope, decision_site(), sign, value))

    # -- elements -------------------------------------------------------------------------
    def __call__(self, value: Rational | Surd) -> Surd:
        """``value`` as an element of this tower (ints and Fractions; floats are refused)."""
        if isinstance(value, Surd):
            if value.tower is not self:
                raise ValueError("a surd of another tower")
            return value
        return Surd(self, _rational_terms(_as_fraction(value)))

    def zero(self) -> Surd:
        """The element 0."""
        return Surd(self, {})

    def sqrt(self, value: Rational | Surd) -> Surd:
        """The exact non-negative square root of ``value >= 0`` (ValueError if negative).

        Rationals are reduced (``sqrt(8/9) = 2*sqrt(2)/3``, squares give rationals);
        ``a + b*sqrt(c)`` is denested when ``a**2 - b**2*c`` is a rational square
        (``sqrt(48 + 24*sqrt(3)) = 6 + 2*sqrt(3)``); anything else becomes a new symbol.
        """
        element = self(value)
        sign = element.sign()
        if sign < 0:
            raise ValueError(f"square root of a negative number {element}")
        if sign == 0:
            return self.zero()
        rational = element.rational_value()
        if rational is not None:
            return self._sqrt_rational(rational)
        denested = self._denest(element)
        if denested is not None:
            return denested
        key = ("surd", tuple(sorted(element.terms.items())))
        index = self._keys.get(key)
        if index is None:
            index = self._new_symbol(key, element, None)
        return Surd(self, {(index,): _ONE})

    def _sqrt_rational(self, value: Fraction) -> Surd:
        # sqrt(p/q) = sqrt(p*q)/q; pull square factors out of p*q.
        product = value.numerator * value.denominator
        outside, inside = _split_square(product)
        coefficient = mpq(outside, value.denominator)
        if inside == 1:
            return self(coefficient)
        key = ("int", inside)
        index = self._keys.get(key)
        if index is None:
            index = self._new_symbol(key, self(inside), f"sqrt({integer_text(inside)})")
        return Surd(self, {(index,): coefficient})

    def _denest(self, element: Surd) -> Surd | None:
        # element = a + b*s with s = sqrt(c), c rational: sqrt(element) = sqrt(x) + sqrt(y)
        # with x + y = a, 2 sqrt(x y) = b s, i.e. x, y = (a +- sqrt(a^2 - b^2 c)) / 2.
        symbols = {s for monomial in element.terms for s in monomial}
        if len(symbols) != 1 or any(len(m) > 1 for m in element.terms):
            return None
        (symbol,) = symbols
        c = self._radicands[symbol].rational_value()
        if c is None:
            return None
        a = _fraction(element.terms.get((), _ZERO))
        b = _fraction(element.terms[(symbol,)])
        discriminant = a * a - b * b * c
        if discriminant < 0:
            return None
        root = _rational_sqrt(discriminant)
        if root is None:
            return None
        x, y = (a + root) / 2, (a - root) / 2
        if x < 0 or y < 0:
            return None
        first, second = self._sqrt_rational(x), self._sqrt_rational(y)
        return first + second if b > 0 else first - second

    def _new_symbol(self, key: object, radicand: Surd, name: str | None) -> int:
        index = len(self._radicands)
        self._radicands.append(radicand)
        self._names.add(name)
        self._keys[key] = index
        return index

    @property
    def symbols(self) -> tuple[str, ...]:
        """Printable names of the symbols, in order (:class:`SymbolNames`)."""
        return self._names.all()

    def name(self, symbol: int) -> str:
        """The printable name of ``symbol``, ``sqrt(radicand)``, formatted on first use."""
        return self._names.name(symbol)

    def name_length_at_least(self, symbol: int) -> int:
        """A lower bound on ``len(self.name(symbol))`` that formats nothing new."""
        return self._names.length_at_least(symbol)

    def radicand(self, symbol: int) -> Surd:
        """The radicand of symbol ``symbol``."""
        return self._radicands[symbol]

    # -- enclosures -------------------------------------------------------------------------
    def _symbol_enclosure(self, symbol: int, bits: int) -> tuple[int, int]:
        """Integers ``lo <= s * 2**bits <= hi`` for symbol ``s``, cached."""
        key = (symbol, bits)
        cached = self._enclosures.get(key)
        if cached is not None:
            return cached
        low, high = self._radicands[symbol].scaled_enclosure(bits)
        low = max(low, 0)
        root_low = math.isqrt(low << bits)
        scaled_high = high << bits
        root_high = math.isqrt(scaled_high)
        if root_high * root_high < scaled_high:
            root_high += 1
        enclosure = (root_low, root_high)
        self._enclosures[key] = enclosure
        return enclosure


class Surd(SignOrdered):
    """An exact real number in a :class:`SqrtTower`; immutable.

    ``terms`` maps monomials (sorted tuples of symbol indices) to nonzero Fractions.
    Comparisons and ``bool`` are exact (:meth:`sign`); surds are not hashable, since equal
    numbers may be written differently when symbols depend on each other.
    """

    __slots__ = ("terms", "tower")

    tower: SqrtTower
    terms: Terms

    def __init__(self, tower: SqrtTower, terms: Terms) -> None:
        self.tower = tower
        self.terms = terms

    # -- arithmetic -----------------------------------------------------------------------
    def _coerce(self, other: object) -> Surd | None:
        if isinstance(other, Surd):
            if other.tower is not self.tower:
                raise ValueError("surds of different towers do not mix")
            return other
        if isinstance(other, bool) or not isinstance(other, _RATIONALS):
            return None
        return Surd(self.tower, _rational_terms(other))

    def __add__(self, other: object) -> Surd:
        right = self._coerce(other)
        if right is None:
            return NotImplemented
        return Surd(self.tower, _sum(self.terms, right.terms, 1))

    __radd__ = __add__

    def __neg__(self) -> Surd:
        return Surd(self.tower, {m: -c for m, c in self.terms.items()})

    def __sub__(self, other: object) -> Surd:
        right = self._coerce(other)
        if right is None:
            return NotImplemented
        return Surd(self.tower, _sum(self.terms, right.terms, -1))

    def __rsub__(self, other: object) -> Surd:
        left = self._coerce(other)
        if left is None:
            return NotImplemented
        return left - self

    def __mul__(self, other: object) -> Surd:
        right = self._coerce(other)
        if right is None:
            return NotImplemented
        left = self
        if len(left.terms) == 1 and () in left.terms:
            left, right = right, left  # a rational factor: scale the other's coefficients
        if len(right.terms) == 1 and () in right.terms:
            factor = right.terms[()]
            return Surd(self.tower, {m: c * factor for m, c in left.terms.items()})
        return Surd(self.tower, _product(self.tower, left.terms, right.terms))

    __rmul__ = __mul__

    def __pow__(self, exponent: int) -> Surd:
        if not isinstance(exponent, int) or exponent < 0:
            return NotImplemented
        result = self.tower(1)
        for _ in range(exponent):
            result = result * self
        return result

    def __truediv__(self, other: object) -> Surd:
        right = self._coerce(other)
        if right is None:
            return NotImplemented
        rational = right.rational_value()
        if rational is not None:
            if rational == 0:
                raise ZeroDivisionError("surd division by zero")
            divisor = mpq(rational.numerator, rational.denominator)
            return Surd(self.tower, {m: c / divisor for m, c in self.terms.items()})
        return self * right.inverse()

    def __rtruediv__(self, other: object) -> Surd:
        left = self._coerce(other)
        if left is None:
            return NotImplemented
        return left * self.inverse()

    def inverse(self) -> Surd:
        """``1 / self``, exactly: multiply by the conjugate in the top symbol and recurse.

        ``1/(A + B s) = (A - B s) / (A**2 - B**2 s**2)``; when the norm vanishes
        (``A = B s``, possible when symbols depend on each other) ``self = 2 B s`` and
        ``1/self = s / (2 B radicand(s))``. O(3^k) products for ``k`` symbols.
        """
        return _inverse(self)

    # -- exact comparisons ------------------------------------------------------------------
    def sign(self) -> int:
        """-1, 0 or 1, exactly (see the module docstring)."""
        sign = _sign(self.tower, self.terms)
        self.tower._log(sign, self)
        return sign

    def minimum(self, other: Surd) -> tuple[Surd, bool]:
        """``(min(self, other), self was taken)``, exactly (not logged as a decision)."""
        taken = _sign(self.tower, (self - other).terms) <= 0
        return (self if taken else other), taken

    def rational_value(self) -> Fraction | None:
        """The value as a Fraction if no symbol appears, else None."""
        if not self.terms:
            return Fraction(0)
        if len(self.terms) == 1 and () in self.terms:
            return _fraction(self.terms[()])
        return None

    def _compare(self, other: object) -> int | None:
        right = self._coerce(other)
        if right is None:
            return None
        return (self - right).sign()

    # -- approximations and output ------------------------------------------------------------
    def scaled_enclosure(self, bits: int) -> tuple[int, int]:
        """Integers ``lo <= self * 2**bits <= hi``, rounded outwards (certified)."""
        return _scaled_enclosure(self.tower, self.terms, bits)

    def enclosure(self, bits: int = 64) -> tuple[Fraction, Fraction]:
        """Rationals ``lo <= self <= hi`` with ``hi - lo`` about ``2**-bits`` per term."""
        low, high = self.scaled_enclosure(bits)
        return Fraction(int(low), 1 << bits), Fraction(int(high), 1 << bits)

    def __float__(self) -> float:
        """The nearest double (ties to even), verified exactly against the rounding bounds."""
        return _nearest_double(self)

    def __str__(self) -> str:
        return format_terms(self.tower, self.terms)

    def text_longer_than(self, limit: int) -> bool:
        """Whether ``len(str(self)) > limit``, without formatting when a cheap lower bound
        on the length (digits from bit lengths, symbol names bounded the same way) decides."""
        bound = text_length_at_least(self.terms, self.tower.name_length_at_least)
        return bound > limit or len(str(self)) > limit

    def __repr__(self) -> str:
        return f"Surd({self})"


SurdPoint = tuple[Surd, Surd]


@dataclass(frozen=True, slots=True)
class ExactDecision:
    """One exact sign taken while logging: scope, the predicate taking it, sign and value."""

    scope: tuple[object, ...]
    predicate: str
    sign: int
    value: Surd


# -- helpers ---------------------------------------------------------------------------------
def _inverse(value: Surd) -> Surd:
    """``1 / value`` (see :meth:`Surd.inverse`)."""
    rational = value.rational_value()
    if rational is not None:
        if rational == 0:
            raise ZeroDivisionError("surd division by zero")
        return value.tower(1 / rational)
    top = max(s for monomial in value.terms for s in monomial)
    a, b = _split_top(value.tower, value.terms, top)
    symbol = Surd(value.tower, {(top,): _ONE})
    radicand = value.tower.radicand(top)
    norm = a * a - b * b * radicand
    if _sign(value.tower, norm.terms) != 0:
        return (a - b * symbol) * norm.inverse()
    return symbol * (2 * b * radicand).inverse()


def _nearest_double(value: Surd) -> float:
    """The nearest double of ``value`` (see :meth:`Surd.__float__`)."""
    rational = value.rational_value()
    if rational is not None:
        return nearest_float(rational)
    bits = 80
    while True:
        low, high = value.enclosure(bits)
        first, last = nearest_float(low), nearest_float(high)
        if first == last:
            return first
        if bits > 4096:  # a hidden rational: decide the rounding exactly
            return _exact_rounding(value, first)
        bits *= 2


def _as_fraction(value: object) -> Fraction:
    if isinstance(value, bool) or not isinstance(value, _RATIONALS):
        raise TypeError(f"surds take ints and Fractions only, not {type(value).__name__}")
    return Fraction(int(value.numerator), int(value.denominator))


def _fraction(value: Coefficient) -> Fraction:
    return Fraction(int(value.numerator), int(value.denominator))


def _rational_terms(value: int | Fraction) -> Terms:
    return {(): mpq(value.numerator, value.denominator)} if value else {}


def _sum(left: Terms, right: Terms, sign: int) -> Terms:
    """``left + sign * right`` (``sign`` is 1 or -1)."""
    terms = dict(left)
    for monomial, coefficient in right.items():
        _accumulate(terms, monomial, coefficient if sign > 0 else -coefficient)
    return terms


def _product(tower: SqrtTower, left: Terms, right: Terms) -> Terms:
    """``left * right``, term by term, with reduced monomial products."""
    terms: Terms = {}
    for m1, c1 in left.items():
        for m2, c2 in right.items():
            scale = c1 * c2
            for monomial, coefficient in _monomial_product(tower, m1, m2):
                _accumulate(terms, monomial, scale if coefficient == 1 else coefficient * scale)
    return terms


def _accumulate(terms: Terms, monomial: Monomial, coefficient: Coefficient) -> None:
    total = terms.get(monomial, _ZERO) + coefficient
    if total:
        terms[monomial] = total
    else:
        terms.pop(monomial, None)


def _split_square(value: int) -> tuple[int, int]:
    """``value = outside**2 * inside`` with small square factors moved outside."""
    root = math.isqrt(value)
    if root * root == value:
        return root, 1
    outside, inside = 1, value
    for prime in _SMALL_PRIMES:
        square = prime * prime
        if square > inside:
            break
        while inside % square == 0:
            inside //= square
            outside *= prime
    root = math.isqrt(inside)
    if root * root == inside:
        return outside * root, 1
    return outside, inside


def _rational_sqrt(value: Fraction) -> Fraction | None:
    num, den = value.numerator, value.denominator
    root_num, root_den = math.isqrt(num), math.isqrt(den)
    if root_num * root_num == num and root_den * root_den == den:
        return Fraction(root_num, root_den)
    return None


def _monomial_product(
    tower: SqrtTower, m1: Monomial, m2: Monomial
) -> tuple[tuple[Monomial, Coefficient], ...]:
    """The product of two monomials as terms, reduced: ``s*s`` becomes ``radicand(s)``;
    cached in the tower."""
    key = (m1, m2)
    product = tower._products.get(key)
    if product is None:
        if len(tower._products) >= _PRODUCT_CACHE_SIZE:
            tower._products.clear()  # bounded memory; the cache only saves time
        product = tower._products[key] = tuple(_reduced_product(tower, m1, m2).items())
    return product


def _reduced_product(tower: SqrtTower, m1: Monomial, m2: Monomial) -> Terms:
    common = set(m1) & set(m2)
    rest = tuple(sorted(set(m1) ^ set(m2)))
    if not common:
        return {rest: _ONE}
    product = Surd(tower, {rest: _ONE})
    for symbol in common:
        product = product * tower.radicand(symbol)
    return product.terms


def _scaled_enclosure(tower: SqrtTower, terms: Terms, bits: int) -> tuple[int, int]:
    low_total = high_total = 0
    for monomial, coefficient in terms.items():
        low = high = 1 << bits
        for symbol in monomial:
            symbol_low, symbol_high = tower._symbol_enclosure(symbol, bits)
            low = (low * symbol_low) >> bits
            high = -((-high * symbol_high) >> bits)
        num, den = coefficient.numerator, coefficient.denominator
        if num > 0:
            low_total += (num * low) // den
            high_total += -((-num * high) // den)
        else:
            low_total += (num * high) // den
            high_total += -((-num * low) // den)
    return low_total, high_total


def _sign(tower: SqrtTower, terms: Terms) -> int:
    if not terms:
        return 0
    if len(terms) == 1:
        # A single monomial: its symbols are positive, so the coefficient decides.
        (coefficient,) = terms.values()
        return 1 if coefficient > 0 else -1
    for bits in _FILTER_BITS:
        low, high = _scaled_enclosure(tower, terms, bits)
        if low > 0:
            tower.filtered += 1
            return 1
        if high < 0:
            tower.filtered += 1
            return -1
    tower.exact_fallbacks += 1
    top = max(s for monomial in terms for s in monomial)
    a, b = _split_top(tower, terms, top)
    sign_a, sign_b = _sign(tower, a.terms), _sign(tower, b.terms)
    if sign_b == 0:
        return sign_a
    if sign_a in (0, sign_b):
        return sign_b
    return sign_a * _sign(tower, (a * a - b * b * tower.radicand(top)).terms)


def _split_top(tower: SqrtTower, terms: Terms, top: int) -> tuple[Surd, Surd]:
    """``(A, B)`` with ``terms = A + B * s_top`` and neither using ``s_top``."""
    without: Terms = {}
    with_top: Terms = {}
    for monomial, coefficient in terms.items():
        if monomial and monomial[-1] == top:
            with_top[monomial[:-1]] = coefficient
        else:
            without[monomial] = coefficient
    return Surd(tower, without), Surd(tower, with_top)


def _exact_rounding(value: Surd, candidate: float) -> float:
    # Step to the double whose rounding interval holds the value, comparing exactly.
    current = candidate
    for _ in range(4):
        below = Fraction(math.nextafter(current, -math.inf))
        above = Fraction(math.nextafter(current, math.inf))
        here = Fraction(current)
        if value < (below + here) / 2:
            current = math.nextafter(current, -math.inf)
        elif value > (here + above) / 2:
            current = math.nextafter(current, math.inf)
        else:
            return current
    return current
