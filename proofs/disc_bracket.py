"""Why the disc-finger capture bracket is one (``exactcap.cages.disc_capture``, ``disc_chains``).

Setting: polygon ``P``, radius ``r``, grown polygon ``G = P + disc(r)``, closed free space of a
disc centre ``F_G = {x : dist(x, P) >= r}`` (its outer component; the filled polygons below
keep only that one). ``d+_X(g)`` is the least opening at which configuration ``g`` reaches
the diagonal in ``F_X x F_X``.

A. *Monotone in the free space.* If ``F_1 subset F_2`` and ``g`` is in ``F_1 x F_1`` then
   ``d+_2(g) <= d+_1(g)``: every path in the smaller space is one in the bigger.
B. *Inner certificate.* If every edge of a polygon ``I`` has both ends within ``r`` of one
   feature (vertex or edge) of ``P``, the whole edge is: the distance to a convex set is a
   convex function (checked below as the identity behind it). So ``boundary(I) subset G``,
   the unbounded component of the complement of ``G`` misses ``boundary(I)`` and lies
   outside ``I``: ``fill(I) subset fill(G)``, hence ``F_G subset F_I``.
C. *Outer certificate.* If every edge of ``O`` is at distance ``>= r`` from every edge of
   ``P`` and a vertex of ``P`` is inside ``O``, then the interior of ``G`` (connected, as ``P``
   is) misses ``boundary(O)`` and meets the inside of ``O``, so lies inside; ``G`` is its
   closure, and ``G``'s holes are enclosed by ``G``: ``fill(G) subset fill(O)``, hence
   ``F_O subset F_G``.
D. *Escape level of a point.* In the exact sweep's cover of ``F_I`` (convex pieces
   ``T_i x T_j``, :mod:`proofs.capture_pieces`), for any piece ``Q`` holding ``g``:
   ``d+_I(g) = max(|g|, E(Q))`` with ``E(Q)`` the level at which ``Q``'s class first holds
   the diagonal's piece. At a level ``c >= |g|``, ``Q``'s sublevel set is convex and holds
   ``g``, so ``g``'s component is the union of the sublevel sets of ``Q``'s class.
E. *Straight moves.* Moving both fingers straight from ``g = (a, b)`` to ``g' = (a', b')``
   keeps the opening at most ``max(|g|, |g'|)``: the difference moves affinely, and its
   squared length is a convex quadratic (checked below). With both segments in ``F_G``
   (``exactcap.cages.disc_capture.segment_clear``: a segment shorter than ``r`` whose ends
   are ``>= r`` from an edge cannot cross it, so its distance to the edge is attained at an
   end of one of them, checked exactly), ``d+_G(g) <= max(|g|, |g'|, d+_O(g'))``.
F. *Rational points.* ``((1 - t^2)/(1 + t^2), 2t/(1 + t^2))`` is on the unit circle, and the
   lines ``u . X = rho_u`` and ``v . X = rho_v`` meet at
   ``X = ((rho_u v_y - rho_v u_y), (u_x rho_v - v_x rho_u)) / cross(u, v)`` (the outer chain).

So ``lower = max(|g|, E_I) <= d+_G(g) <= max(|g|, |g'|, E_O) = upper`` (A with B and D; A with C,
D and E). No basin of the approximations has to correspond to the grasp's.
"""

from __future__ import annotations

from collections.abc import Callable

import sympy

from proofs.support import ProofFailure, cross, dot, require_identity, sub, vector

Plane = tuple[sympy.Expr, sympy.Expr]
#: The claimed meeting point of two lines; tests alter it to see the proof fail.
Meet = Callable[[Plane, sympy.Expr, Plane, sympy.Expr], Plane]


def _meet(u: Plane, rho_u: sympy.Expr, v: Plane, rho_v: sympy.Expr) -> Plane:
    det = cross(u, v)
    return ((rho_u * v[1] - rho_v * u[1]) / det, (u[0] * rho_v - v[0] * rho_u) / det)


def _unit(t: sympy.Expr) -> Plane:
    return ((1 - t**2) / (1 + t**2), 2 * t / (1 + t**2))


def verify(meet: Meet = _meet, unit: Callable[[sympy.Expr], Plane] = _unit) -> list[str]:
    """Check the algebraic steps (B, E, F); A, C, D are argued in the docstring."""
    steps = []
    t = sympy.Symbol("t", real=True)
    point = unit(t)
    require_identity(sympy.simplify(dot(point, point)), 1, "F. rational points of the circle")
    u, v = vector("u"), vector("v")
    rho_u, rho_v = sympy.symbols("rho_u rho_v", real=True)
    x = meet(u, rho_u, v, rho_v)
    require_identity(sympy.simplify(dot(u, x)), rho_u, "F. the meeting point is on line u")
    require_identity(sympy.simplify(dot(v, x)), rho_v, "F. the meeting point is on line v")
    steps.append("F. rational unit vectors; where two tangent lines meet")

    s = sympy.Symbol("s", real=True)
    p, q = vector("p"), vector("q")  # offsets from each end's nearest point of the feature
    mixed = ((1 - s) * p[0] + s * q[0], (1 - s) * p[1] + s * q[1])
    gap = sub(p, q)
    require_identity(
        dot(mixed, mixed),
        (1 - s) * dot(p, p) + s * dot(q, q) - s * (1 - s) * dot(gap, gap),
        "B. squared length of a convex combination",
    )
    steps.append(
        "B. between two points within r of a convex feature, every point is: the combination "
        "of their nearest points is in the feature, and |(1-s)p + s q|^2 <= max(|p|^2, |q|^2)"
    )

    w0, w1 = vector("w0"), vector("w1")
    moving = (w0[0] + s * (w1[0] - w0[0]), w0[1] + s * (w1[1] - w0[1]))
    second = sympy.diff(dot(moving, moving), s, 2)
    step = sub(w1, w0)
    require_identity(second, 2 * dot(step, step), "E. the opening's square is convex along a move")
    if second.subs({w0[0]: 0, w0[1]: 0, w1[0]: 1, w1[1]: 0}) <= 0:
        raise ProofFailure("E. the second derivative is not positive for a real move")
    steps.append("E. along straight moves of both fingers the opening peaks at an end")
    steps.append("A, C, D: argued in the module docstring (monotonicity, topology, the sweep)")
    return steps
