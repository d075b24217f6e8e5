"""Lemma 1 (paper, Appendix): the edges at a grasped concave vertex stay out of K.

Setting. ``m`` is a concave vertex of a counter-clockwise polygon, with incoming edge
direction ``d_in`` (from ``m1`` to ``m``) and outgoing ``d_out`` (from ``m`` to ``m2``), so
``kappa = cross(d_in, d_out) < 0``. The cone at ``m`` is spanned by the inward normals
``nu_in = perp(d_in)`` and ``nu_out = perp(d_out)``, ``perp(x, y) = (-y, x)``. Let ``w = n - m``
be strictly inside it: ``w = alpha nu_in + beta nu_out`` with ``alpha, beta > 0``
(``proofs/cone.py``). ``K`` is the slab ``0 <= (x - m) . w <= |w|^2`` between the lines
``K_m`` and ``K_n`` perpendicular to ``mn``.

Claims, checked below:

1. ``(m1 - m) . w = beta * kappa`` and ``(m2 - m) . w = alpha * kappa`` (identities);
2. both are negative (``alpha, beta > 0``, ``kappa < 0``).

So every point ``m + t (m_i - m)``, ``0 < t <= 1``, of the two edges other than ``m`` has
``(x - m) . w = t (m_i - m) . w < 0``: it lies strictly behind ``K_m``, outside ``K``. The same
argument at ``n`` (``m - n`` inside cone(n)) puts ``N1, N2`` strictly beyond ``K_n``. That is
Lemma 1. It uses only that ``m`` is concave and ``w`` strictly inside its cone, so it also holds
at the concave vertex of a type-2 grasp, with ``w = p - m``.
"""

from __future__ import annotations

from collections.abc import Callable

import sympy

from proofs.support import (
    Vec,
    cross,
    dot,
    inward_normal,
    require_identity,
    require_sign,
    sub,
    vector,
)

#: A claimed factor: given (alpha, beta), the coefficient multiplying the turn kappa.
Factor = Callable[[sympy.Expr, sympy.Expr], sympy.Expr]


def verify(
    m1_factor: Factor = lambda alpha, beta: beta,
    m2_factor: Factor = lambda alpha, beta: alpha,
) -> list[str]:
    """Check Lemma 1's steps; returns the steps checked."""
    m = vector("m")
    d_in, d_out = vector("din"), vector("dout")
    alpha, beta = sympy.symbols("alpha beta", positive=True)
    kappa = sympy.Symbol("kappa", negative=True)
    m1: Vec = sub(m, d_in)
    m2: Vec = (m[0] + d_out[0], m[1] + d_out[1])
    nu_in, nu_out = inward_normal(d_in), inward_normal(d_out)
    w: Vec = (alpha * nu_in[0] + beta * nu_out[0], alpha * nu_in[1] + beta * nu_out[1])
    turn = cross(d_in, d_out)
    f1, f2 = m1_factor(alpha, beta), m2_factor(alpha, beta)
    require_identity(dot(sub(m1, m), w), f1 * turn, "(m1 - m).w = beta cross(d_in, d_out)")
    require_identity(dot(sub(m2, m), w), f2 * turn, "(m2 - m).w = alpha cross(d_in, d_out)")
    require_sign(f1 * kappa, positive=False, step="(m1 - m).w < 0 at a concave vertex")
    require_sign(f2 * kappa, positive=False, step="(m2 - m).w < 0 at a concave vertex")
    return [
        "edges at m: (m_i - m).w = coefficient * turn",
        "coefficient > 0 and turn < 0 give (m_i - m).w < 0",
    ]
