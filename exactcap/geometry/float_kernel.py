"""The float twin's predicates, written once for every arithmetic, with certified error bounds.

Every decision of the float twin is the sign of a *difference-product form*

    E = (a1 - a2) * (b1 - b2)  +/-  (c1 - c2) * (d1 - d2)

of input coordinates (orientation and turn tests, cone membership, the foot's position on
an edge, squared distances), or a comparison of two such forms. A :class:`Form` holds the
eight gathered inputs and the sign; :func:`value` evaluates it in whatever arithmetic the
inputs carry: Python floats (the checker replaying the twin), numpy float64 arrays (the
twin, vectorised), ``int``/``Fraction`` (the exact value). The same code path therefore
produces the float decision and its exact counterpart, and the checker certifies exactly
the expression the twin computed.

Error bound (Shewchuk-style static filter), with unit roundoff ``u = 2**-53``. Let each input
``x~`` be the double nearest an exact ``x`` (``|x~ - x| <= u |x|``; zero when representable).
Each difference then satisfies ``|fl(x~1 - x~2) - (x1 - x2)| <= (2u + u^2)(|x1| + |x2|)``, each
product ``<= (5u + O(u^2)) s_a s_b`` with ``s = |x1| + |x2|``, and the final sum
``<= (6u + O(u^2)) (s_a s_b + s_c s_d)``. Computing ``S = s_a s_b + s_c s_d`` from the doubles
in floating point loses at most a factor ``1 + 8u``. The bound returned,

    6u (1 + 2**-40) S + 2**-1072 (s_a + s_b + s_c + s_d) + 2**-1069,

covers all second-order terms and, through the absolute terms, gradual underflow (an
input rounded into the subnormal range is off by up to ``2**-1075`` absolutely, not
relatively). So ``|fl(E(x~)) - E(x)| <= bound`` whenever no intermediate overflows (an
infinite or NaN value has an infinite bound). ``tests/geometry/test_float_kernel.py`` checks this
against exact arithmetic on adversarial inputs.

The static bound cannot certify a zero. :func:`evaluated_exactly` can: it uses error-free
transformations (Knuth's TwoSum, Dekker's TwoProduct) to detect that every operation of the
form was exact in floating point; with exactly representable inputs the float value is then
the exact value, zero included. Both tests are cheap, vectorise, and are what a float
implementation could run itself; neither uses exact arithmetic.
"""

from __future__ import annotations

from typing import Any, NamedTuple

import numpy as np

__all__ = [
    "ABSOLUTE_SLACK",
    "THETA",
    "UNIT_ROUNDOFF",
    "Decision",
    "Diff",
    "DiffVec",
    "Form",
    "FormDifference",
    "bound_of",
    "cross_form",
    "difference",
    "dot_form",
    "edge_direction",
    "evaluated_exactly",
    "exactly_evaluated_of",
    "inward_normal",
    "product_tail",
    "reversed_normal",
    "static_bound",
    "value",
    "value_of",
]

UNIT_ROUNDOFF = 2.0**-53
#: Relative factor of the static bound (see the module docstring).
THETA = 6.0 * UNIT_ROUNDOFF * (1.0 + 2.0**-40)
#: Absolute term of the static bound: covers the rounding of results in the subnormal range.
ABSOLUTE_SLACK = 2.0**-1069
_SUBNORMAL_INPUT = 2.0**-1072

Number = Any  # float, numpy array, int or Fraction: whatever the gathered inputs are


class Diff(NamedTuple):
    """The difference ``plus - minus`` of two inputs, kept unevaluated."""

    plus: Number
    minus: Number


class DiffVec(NamedTuple):
    """A plane vector whose components are :class:`Diff`s of inputs."""

    x: Diff
    y: Diff


class Form(NamedTuple):
    """``(a1 - a2)(b1 - b2) + sign * (c1 - c2)(d1 - d2)`` with ``sign`` +1 or -1."""

    a1: Number
    a2: Number
    b1: Number
    b2: Number
    c1: Number
    c2: Number
    d1: Number
    d2: Number
    sign: int


def difference(xs: Any, ys: Any, p: Any, q: Any) -> DiffVec:
    """``v[p] - v[q]`` (``p``, ``q`` indices or index arrays into ``xs``, ``ys``)."""
    return DiffVec(Diff(xs[p], xs[q]), Diff(ys[p], ys[q]))


def edge_direction(xs: Any, ys: Any, a: Any, b: Any) -> DiffVec:
    """The direction ``v[b] - v[a]`` of the edge from ``a`` to ``b``."""
    return difference(xs, ys, b, a)


def inward_normal(xs: Any, ys: Any, a: Any, b: Any) -> DiffVec:
    """``(-(y_b - y_a), x_b - x_a)``: the inward normal of edge ``a -> b`` (counter-clockwise)."""
    return DiffVec(Diff(ys[a], ys[b]), Diff(xs[b], xs[a]))


def reversed_normal(xs: Any, ys: Any, a: Any, b: Any) -> DiffVec:
    """``(y_b - y_a, x_a - x_b)``: minus the inward normal of edge ``a -> b``."""
    return DiffVec(Diff(ys[b], ys[a]), Diff(xs[a], xs[b]))


def cross_form(u: DiffVec, v: DiffVec) -> Form:
    """``cross(u, v) = u.x v.y - u.y v.x``."""
    return Form(
        u.x.plus, u.x.minus, v.y.plus, v.y.minus, u.y.plus, u.y.minus, v.x.plus, v.x.minus, -1
    )


def dot_form(u: DiffVec, v: DiffVec) -> Form:
    """``dot(u, v) = u.x v.x + u.y v.y``."""
    return Form(
        u.x.plus, u.x.minus, v.x.plus, v.x.minus, u.y.plus, u.y.minus, v.y.plus, v.y.minus, 1
    )


def value(form: Form) -> Number:
    """Evaluate the form in the inputs' own arithmetic, in a fixed order of operations."""
    left = (form.a1 - form.a2) * (form.b1 - form.b2)
    right = (form.c1 - form.c2) * (form.d1 - form.d2)
    return left - right if form.sign < 0 else left + right


def static_bound(form: Form) -> Number:
    """A bound on ``|fl(E(x~)) - E(x)|`` from the doubles alone (module docstring).

    Works elementwise on numpy arrays. Infinite (or NaN) where the doubles overflow.
    """
    s_a = abs(form.a1) + abs(form.a2)
    s_b = abs(form.b1) + abs(form.b2)
    s_c = abs(form.c1) + abs(form.c2)
    s_d = abs(form.d1) + abs(form.d2)
    return (
        THETA * (s_a * s_b + s_c * s_d)
        + _SUBNORMAL_INPUT * (s_a + s_b + s_c + s_d)
        + ABSOLUTE_SLACK
    )


_SPLITTER = 134217729.0  # 2**27 + 1, Dekker's splitting constant for doubles


def _sum_tail(a: Any, b: Any) -> tuple[Any, Any]:
    """Knuth's TwoSum: ``s = fl(a + b)`` and the exact rounding error ``a + b - s``."""
    s = a + b
    bb = s - a
    return s, (a - (s - bb)) + (b - bb)


def _split(a: Any) -> tuple[Any, Any]:
    c = _SPLITTER * a
    high = c - (c - a)
    return high, a - high


def product_tail(a: Any, b: Any) -> tuple[Any, Any]:
    """Dekker's TwoProduct: ``p = fl(a b)`` and the exact error ``a b - p`` (no overflow)."""
    p = a * b
    a_high, a_low = _split(a)
    b_high, b_low = _split(b)
    return p, ((a_high * b_high - p) + a_high * b_low + a_low * b_high) + a_low * b_low


def evaluated_exactly(form: Form) -> Number:
    """Whether every operation of :func:`value` on these doubles was exact (boolean, elementwise).

    If so, and the inputs are the exact input values, the float value is the exact value.
    A product with an exactly zero factor counts as exact whatever the other factor's
    rounding. Uses error-free transformations; any overflow or NaN makes the answer False,
    and so does a product below ``2**-960`` (TwoProduct's error term could underflow
    there) unless one of its factors is zero.
    """
    with np.errstate(all="ignore"):
        d1, t1 = _sum_tail(form.a1, -form.a2)
        d2, t2 = _sum_tail(form.b1, -form.b2)
        d3, t3 = _sum_tail(form.c1, -form.c2)
        d4, t4 = _sum_tail(form.d1, -form.d2)
        left, t5 = product_tail(d1, d2)
        right, t6 = product_tail(d3, d4)
        total, t7 = _sum_tail(left, right if form.sign > 0 else -right)
        # A product is exact when both differences are, or when one difference is exactly
        # zero (then the other's rounding does not matter), and the product itself is.
        left_exact = _product_exact(t1, t2, d1, d2, t5)
        right_exact = _product_exact(t3, t4, d3, d4, t6)
        representable = _representable_product(left, d1, d2) & _representable_product(right, d3, d4)
        return left_exact & right_exact & (t7 == 0) & np.isfinite(total) & representable


def _product_exact(tail1: Any, tail2: Any, first: Any, second: Any, tail: Any) -> Any:
    zero_first = (first == 0) & (tail1 == 0)
    zero_second = (second == 0) & (tail2 == 0)
    both = (tail1 == 0) & (tail2 == 0)
    return (both | zero_first | zero_second) & (tail == 0)


def _representable_product(product: Any, first: Any, second: Any) -> Any:
    """Where TwoProduct's tail is trustworthy: no overflow, no underflow (or a zero factor)."""
    magnitude = abs(product)
    in_range = (magnitude < 2.0**996) & (magnitude >= 2.0**-960)
    return in_range | ((first == 0) | (second == 0))


class FormDifference(NamedTuple):
    """The difference ``first - second`` of two forms, rounded once more in floating point.

    Used for the comparisons ``t < |d|^2`` and the like: the twin computes both forms and
    subtracts; for ``eps = 0`` the sign of that subtraction is exact in IEEE arithmetic.
    """

    first: Form
    second: Form


#: A decision quantity: its sign is what the twin decides.
Decision = Form | FormDifference


def value_of(decision: Decision) -> Number:
    """The decision's value in the inputs' arithmetic."""
    if isinstance(decision, FormDifference):
        return value(decision.first) - value(decision.second)
    return value(decision)


def bound_of(decision: Decision) -> Number:
    """A bound on ``|fl(value) - exact value|`` from the doubles (see :func:`static_bound`)."""
    if isinstance(decision, FormDifference):
        first, second = value(decision.first), value(decision.second)
        total = static_bound(decision.first) + static_bound(decision.second)
        return (total + UNIT_ROUNDOFF * abs(first - second)) * (1.0 + 2.0**-40)
    return static_bound(decision)


def exactly_evaluated_of(decision: Decision) -> Number:
    """Whether every floating-point operation of the decision was exact (elementwise)."""
    if isinstance(decision, FormDifference):
        with np.errstate(all="ignore"):
            _, tail = _sum_tail(value(decision.first), -value(decision.second))
        return evaluated_exactly(decision.first) & evaluated_exactly(decision.second) & (tail == 0)
    return evaluated_exactly(decision)
