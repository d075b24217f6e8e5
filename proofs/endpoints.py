"""The nearest point of an extended boundary ray to the other finger's wedge is its endpoint.

Why the IV-B formula needs only the four endpoints. The extended part ``N_x`` of the
boundary ``N`` beyond its endpoint ``n1`` is the ray ``x(t) = n1 + t u``, ``t >= 0``, with
``u = n1 - n``. The critical opening for ``N_x`` is its least distance to the other
finger's extended boundary ``M'``, that is (for points outside it) to the wedge ``W_m``
that ``M'`` bounds. Claim: ``t = 0`` attains that least distance, so ``d_s(n1, M')`` is it.

Coordinates (distances are invariant under rigid motions): ``m = 0``, ``w = n - m = (0, h)``
with ``h = |mn| > 0``. By Lemma 1, ``M'`` lies strictly below ``K_m`` (the x-axis) except at
``m``: each ray of ``M'`` is ``r(s) = s (p, -q)`` with ``q > 0``; and ``n1`` lies strictly
beyond ``K_n``: ``n1 = (a, h + b)`` with ``b > 0``, so ``u = (a, b)``. The points of ``N_x`` are
above the x-axis, outside ``W_m``, so their distance to ``W_m`` is their distance to ``M'``.

``g(t) = dist(x(t), W_m)`` is convex (distance to a convex set along a line), so it is
least at ``t = 0`` if ``g'(0) >= 0``, that is if ``u . (n1 - y*) >= 0`` for ``y*`` the point
of ``W_m`` nearest ``n1`` (on one of the rays, parameter ``s* = max(0, s0)`` with
``s0 = (a p - q (h + b)) / (p^2 + q^2)``). Checked below, in both cases:

1. ``s* = 0`` (the apex): ``u . n1 = a^2 + b (h + b) > 0``.
2. ``s* = s0 > 0``: then ``a p > q (h + b) > 0``, and the identity
   ``a (a - s0 p) = (a^2 q^2 + a p q (h + b)) / (p^2 + q^2)`` makes the first term
   positive, the second ``b (h + b + s0 q)`` is positive too.
"""

from __future__ import annotations

from collections.abc import Callable

import sympy

from proofs.support import require_identity, require_sign

#: The claimed closed form of a (a - s0 p); tests alter it to see the proof fail.
Closed = Callable[[sympy.Expr, sympy.Expr, sympy.Expr, sympy.Expr, sympy.Expr], sympy.Expr]


def _closed(
    a: sympy.Expr, p: sympy.Expr, q: sympy.Expr, h: sympy.Expr, b: sympy.Expr
) -> sympy.Expr:
    return (a**2 * q**2 + a * p * q * (h + b)) / (p**2 + q**2)


def verify(closed: Closed = _closed) -> list[str]:
    """Check both cases; returns the steps checked."""
    a, p = sympy.symbols("a p", real=True)
    q, h, b = sympy.symbols("q h b", positive=True)
    n1 = (a, h + b)
    u = (a, b)
    # Case 1: the nearest point is the apex m = 0.
    require_sign(u[0] * n1[0] + u[1] * n1[1], positive=True, step="apex case: u . n1 > 0")
    # Case 2: s0 > 0.
    s0 = (a * p - q * (h + b)) / (p**2 + q**2)
    y = (s0 * p, -s0 * q)
    derivative = u[0] * (n1[0] - y[0]) + u[1] * (n1[1] - y[1])
    first = a * (a - s0 * p)
    second = b * (h + b + s0 * q)
    require_identity(derivative, first + second, "u . (n1 - y*) splits in two terms")
    require_identity(first, closed(a, p, q, h, b), "closed form of the first term")
    # With a p > 0 (it exceeds q (h + b) > 0) the closed form is positive; s0 > 0 makes the
    # second term positive. Stated with positive symbols for a p and s0:
    ap, s = sympy.symbols("ap s", positive=True)
    require_sign(
        (a**2 * q**2 + ap * q * (h + b)) / (p**2 + q**2), positive=True, step="first term > 0"
    )
    require_sign(b * (h + b + s * q), positive=True, step="second term > 0")
    return ["apex case", "foot case: both terms of the derivative are positive"]
