"""Why the disc-finger convergence bracket is one (``exactcap.cages.disc_convergence``).

Setting as in :mod:`proofs.disc_bracket`: ``F_G`` the closed free space of a disc centre,
``F_O subset F_G subset F_I``; ``d(p, q) = |p - q|`` on ``F_X x F_X``; ``conn_X(x, y)`` the
least, over paths from ``x`` to ``y`` in ``F_X x F_X``, of the largest ``d`` along the path;
``conv(g)`` the least ``c`` at which ``g``'s component of ``{d <= c}`` meets a component
that existed below ``c``.

A. *The minimum over minima.* ``conv_G(g) = min_m conn_G(g, m)`` over the local minima ``m``
   of ``d`` other than ``g`` (the diagonal, ``d = 0``, among them): every component of a
   sublevel set (in the box of :mod:`exactcap.cages.capture`, step 1, compact) holds a
   minimum of ``d`` on it, a local minimum; a strict local minimum ``m != g`` is never
   reached from ``g`` at its own level (near ``m`` only ``m`` has ``d <= |m|``), so at
   ``c = conn_G(g, m)`` the component of ``m`` existed below ``c``; and conversely at
   ``conv(g)`` the other component holds such a minimum. For a connected set ``M`` of
   minima at one opening (a type-3 family) and ``x``, ``y`` in ``M``, ``conn(x, y) <= |M|
   <= conn(g, x)``, so ``conn(g, x) = conn(g, y)``: one member stands for ``M``.
B. *No minimum on an arc.* A centre ``p`` on an arc of centre ``v`` (a polygon vertex) with
   the other centre ``q`` on the inward normal: ``q = v - s e`` for the unit ``e = (p -
   v) / r``. As ``q`` is in ``F_G``, ``|q - v| = |s| >= r``; and ``q`` on the inward side
   means ``s > -r``, so ``s >= r > 0``. Along the arc ``p(theta) = v + r (cos theta, sin
   theta)`` (``e = (1, 0)``), ``|p - q|^2 = s^2 + 2 s r cos theta + r^2``, whose derivative
   vanishes at 0 and whose second derivative there is ``-2 s r < 0``: ``d`` falls on both
   sides, so ``(p, q)`` is no local minimum. This covers a centre where an arc meets an
   offset edge tangentially (it may move onto the arc).
C. *Straight pieces.* On an offset edge through ``p`` with unit direction ``u`` and ``q - p
   = D nu`` (``nu`` the normal), ``|p + t u - q|^2 = D^2 + t^2``: a strict minimum at the
   foot, and where ``q - p`` is not normal the distance falls one way along the edge. So a
   centre in an edge's interior needs the other at its foot (type 2), and one at a corner
   needs the other in the corner's closed cone (first-order: every feasible direction ``w``
   at the corner has ``w . (q - p) <= 0``). A foot direction on a cone's edge is the normal
   of a piece at the corner: an arc's (B) or an offset edge's, then parallel to the foot's
   edge, facing it, a type-3 family member; a foot at an edge's end is a corner pair.
D. *Straight moves.* Moving both centres straight, ``p - q`` moves affinely, and ``|(1 - t)
   a + t b|^2`` is convex in ``t`` (second derivative ``|a - b|^2 >= 0``), so it stays within
   the larger end's value: the moves onto the outer polygon's marks cost ``max(|g|, |g'|)``.
E. *The bracket.* ``lower = min_m conn_I(g, m)`` over a superset of the minima of A-C: a
   path in ``F_G`` is one in ``F_I`` (``conn_I <= conn_G``), and a minimum over more
   candidates is smaller. ``conn_I(g, m) = max(|g|, |m|, L)`` for the pieces' joining level
   ``L`` (the convex-piece argument of :mod:`exactcap.cages.capture`, step 2). ``upper =
   min_m max(|g|, |g'|, |m|, |m'|, L')`` over strict minima ``m`` (immobilizing grasps) and
   the diagonal, with ``L'`` joining ``g'`` and ``m'`` in ``F_O subset F_G``, bounds
   ``conn_G(g, m)`` by D, hence ``conv_G(g)`` by A.
"""

from __future__ import annotations

from collections.abc import Callable

import sympy

from proofs.support import ProofFailure, dot, require_identity, require_sign, vector

#: The claimed squared distance along an arc as a function of ``(s, r, theta)``; tests
#: alter it to see the proof fail.
ArcDistance = Callable[[sympy.Expr, sympy.Expr, sympy.Expr], sympy.Expr]


def _arc_distance(s: sympy.Expr, r: sympy.Expr, theta: sympy.Expr) -> sympy.Expr:
    return s**2 + 2 * s * r * sympy.cos(theta) + r**2


def verify(arc_distance: ArcDistance = _arc_distance) -> list[str]:
    """Check the algebraic steps of B, C and D; A and E are argued in the docstring."""
    steps = []
    s, r = sympy.symbols("s r", positive=True)
    theta = sympy.Symbol("theta", real=True)
    # B: the centre on the arc of v = 0 at angle theta, the other at q = (-s, 0)
    p = (r * sympy.cos(theta), r * sympy.sin(theta))
    q = (-s, sympy.Integer(0))
    gap = (p[0] - q[0], p[1] - q[1])
    claimed = arc_distance(s, r, theta)
    if sympy.trigsimp(sympy.expand(dot(gap, gap) - claimed)) != 0:
        raise ProofFailure("B. |p - q|^2 along the arc: the two sides differ")
    if sympy.simplify(sympy.diff(claimed, theta).subs(theta, 0)) != 0:
        raise ProofFailure("B. the distance along the arc is critical at the normal")
    require_sign(
        sympy.simplify(sympy.diff(claimed, theta, 2).subs(theta, 0)),
        False,
        "B. the distance along the arc has a strict maximum at the normal",
    )
    # |q - v| >= r with q = v - s e and s > -r forces s >= r: were -r < s < r, then with
    # a = r - s > 0 and b = s + r > 0, s^2 - r^2 = -a b < 0, so |s| < r
    a_gap, b_gap = sympy.symbols("a b", positive=True)
    require_identity((r - a_gap) ** 2 - r**2, -a_gap * (2 * r - a_gap), "B. s^2 - r^2 = -a b")
    require_sign(-a_gap * b_gap, False, "B. the other centre is at least r beyond the arc's centre")
    steps.append("B. a centre on an arc is never at a local minimum of the distance")

    t, big_d = sympy.symbols("t D", real=True)
    u, nu = (sympy.Integer(1), sympy.Integer(0)), (sympy.Integer(0), sympy.Integer(1))
    moved = (t * u[0] - big_d * nu[0], t * u[1] - big_d * nu[1])  # p + t u - q
    require_identity(dot(moved, moved), big_d**2 + t**2, "C. |p + t u - q|^2 = D^2 + t^2")
    steps.append("C. on a straight piece only the foot of the perpendicular is a minimum")

    a, b = vector("a"), vector("b")
    along = ((1 - t) * a[0] + t * b[0], (1 - t) * a[1] + t * b[1])
    second = sympy.diff(dot(along, along), t, 2)
    require_identity(second, 2 * dot((a[0] - b[0], a[1] - b[1]), (a[0] - b[0], a[1] - b[1])),
                     "D. the squared opening along a straight move is convex")  # fmt: skip
    steps.append("D. a straight move's opening stays within its ends' larger value")
    steps.append("A and E: argued in the module docstring")
    return steps
