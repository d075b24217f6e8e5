"""Two facts the grown boundary relies on (``exactcap.discs.grown``).

Claim 1 (concave vertices contribute no arc). Let ``v`` be a concave vertex, its edges
leaving along unit vectors ``e1`` and ``e2`` (lengths ``L1, L2 > 0``), so the outside of the
polygon near ``v`` is the wedge spanned by ``e1, e2``, of angle below pi (``c = e1 . e2 > -1``).
Every point ``q = v + r u`` (``|u| = 1``, ``u = alpha e1 + beta e2``, ``alpha, beta >= 0`` not
both 0) of the circle about ``v`` outside the polygon is strictly closer than ``r`` to one of
the two edges:

1. ``u . e1 + u . e2 = (alpha + beta)(1 + c) > 0``, so some ``t = u . e_k > 0``;
2. if ``L_k >= r t`` the foot of ``q`` on edge k lies on it and
   ``r^2 - dist^2 = r^2 t^2 > 0``;
3. otherwise ``L_k = r t s`` with ``0 < s < 1``: the far end ``v + L_k e_k`` has
   ``r^2 - |q - v - L_k e_k|^2 = r^2 t^2 s (2 - s) > 0``.

Claim 2 (an arc is at distance exactly r from its vertex's own edges). At a convex vertex
``v`` (edges along ``d_in`` then ``d_out``, ``cross(d_in, d_out) > 0``) with outward normals
``n_in, n_out`` (``n(d) = (d_y, -d_x)``), a point ``q = v + r u`` of the arc has
``u = alpha n_in + beta n_out`` with ``alpha, beta >= 0``. Then
``u . d_out = -alpha cross(d_in, d_out) <= 0`` and ``u . d_in = beta cross(d_in, d_out) >= 0``:
on both edges the nearest point to ``q`` is ``v`` itself, at distance ``r``. So
``grown._own_edges`` may skip them: testing them could only find equality.
"""

from __future__ import annotations

from collections.abc import Callable

import sympy

from proofs.support import Vec, cross, dot, require_identity, require_sign

#: The claimed closed form of r^2 - |q - far end|^2, given (r, t, s).
FarEnd = Callable[[sympy.Expr, sympy.Expr, sympy.Expr], sympy.Expr]


def verify(far_end: FarEnd = lambda r, t, s: r**2 * t**2 * s * (2 - s)) -> list[str]:
    """Check both claims; returns the steps checked."""
    alpha, beta, r, t, s = sympy.symbols("alpha beta r t s", positive=True)
    c = sympy.Symbol("c", real=True)
    one_plus_c = sympy.Symbol("one_plus_c", positive=True)  # c > -1
    # Claim 1, step 1, with |e1| = |e2| = 1 and e1 . e2 = c.
    u_e1 = alpha + beta * c
    u_e2 = alpha * c + beta
    require_identity(u_e1 + u_e2, (alpha + beta) * (1 + c), "u.e1 + u.e2 = (alpha+beta)(1+c)")
    require_sign((alpha + beta) * one_plus_c, True, "some u.e_k is positive")
    # Step 2: the foot at distance r t along the edge, |q - v| = r.
    require_identity(r**2 - (r**2 - (r * t) ** 2), r**2 * t**2, "foot on the edge")
    require_sign(r**2 * t**2, True, "the foot is closer than r")
    # Step 3: |q - v - L e|^2 = r^2 + L^2 - 2 r L t with L = r t s.
    length = r * t * s
    require_identity(r**2 - (r**2 + length**2 - 2 * r * length * t), far_end(r, t, s), "far end")
    # 0 < s < 1 as s = 1 / (1 + w) with w > 0.
    w = sympy.Symbol("w", positive=True)
    below_one = sympy.factor(sympy.together(far_end(r, t, 1 / (1 + w))))
    require_sign(below_one, True, "the far end is closer than r when 0 < s < 1")
    # Claim 2.
    d_in: Vec = sympy.symbols("din_x din_y", real=True)
    d_out: Vec = sympy.symbols("dout_x dout_y", real=True)
    n_in: Vec = (d_in[1], -d_in[0])
    n_out: Vec = (d_out[1], -d_out[0])
    u: Vec = (alpha * n_in[0] + beta * n_out[0], alpha * n_in[1] + beta * n_out[1])
    turn = cross(d_in, d_out)
    require_identity(dot(u, d_out), -alpha * turn, "u.d_out = -alpha cross(d_in, d_out)")
    require_identity(dot(u, d_in), beta * turn, "u.d_in = beta cross(d_in, d_out)")
    return [
        "a concave vertex's circle is covered by its edges",
        "an arc's nearest points on its vertex's edges are the vertex",
    ]
