"""Why the disc-finger release bracket is one (``exactcap.cages.disc_release``).

Setting as in :mod:`proofs.disc_bracket`: ``F_G`` the closed free space of a disc centre,
``F_O subset F_G subset F_I`` for the certified outer and inner rational polygons (B, C
there). ``d-_X(g)``, the release opening of a configuration ``g`` in ``F_X x F_X``: the
largest ``c`` such that a path from ``g`` to infinity keeps ``d = |x_1 - x_2| >= c``.

A. *Monotone in the free space.* If ``F_1 subset F_2`` and ``g`` is in ``F_1 x F_1`` then
   ``d-_1(g) <= d-_2(g)``: every path in the smaller space is one in the bigger.
D. *Release level of a point.* In the vertex-pair cover of ``F_X``
   (:mod:`exactcap.cages.release`: pieces ``Q = T_i x T_j``, every component of
   ``{d >= c} cap Q`` holds a vertex pair, the components of ``{d >= c}`` are the classes of
   the vertex-pair graph's links ``>= c``) let ``Q`` hold ``g = (a, b)``, ``delta = a - b != 0``
   and ``v* = (u*, w*)``: ``u*`` a vertex of ``T_i`` with the largest ``delta . u``, ``w*`` one
   of ``T_j`` with the least ``delta . w``. The half-space ``H = {x : delta . (x_1 - x_2) >=
   |delta|^2}`` holds ``g`` (equality) and ``v*`` (``a`` is a convex combination of ``T_i``'s
   vertices, so ``delta . u* >= delta . a``; likewise ``delta . w* <= delta . b``), and on ``H``
   ``|x_1 - x_2| >= |delta|`` (Lagrange's identity, checked below, and ``|delta|^2 > 0``). So
   the convex set ``H cap Q`` joins ``g`` to ``v*`` inside ``{d >= |g|}``: at every level
   ``c <= |g|`` they are in one component, hence ``d-_X(g) = min(|g|, R_X(v*))`` with
   ``R_X(v*)`` the level at which ``v*``'s class joins the root's (the box, from which
   infinity is reached with ``d`` never decreasing: :mod:`exactcap.cages.release`, 1).
E. *Straight moves.* Moving both centres straight from ``g`` to ``g' = (a', b')``, the
   difference ``a - b + t ((a' - b') - (a - b))`` moves affinely, so the least opening along
   the move is the distance from the origin to the segment ``[a - b, a' - b']``: at an end,
   or at the foot ``t*``, where its square is ``cross(delta_0, e)^2 / |e|^2`` (checked
   below; ``exactcap.cages.disc_capture.d2_to_segment`` computes it). With both segments in
   ``F_G`` the centres reach ``g'`` keeping ``d >= s``, and ``d-_G(g) >= min(s, d-_O(g'))``.

So ``lower = min(s, R_O(v*(g'))) = min(s, d-_O(g')) <= d-_G(g)`` (D on ``O`` with ``s <=
|g'|``, E, and A with C: a path in ``F_O`` is one in ``F_G``), and ``d-_G(g) <= d-_I(g) =
min(|g|, R_I(v*(g))) = upper`` (A with B, D on ``I``).
"""

from __future__ import annotations

from collections.abc import Callable

import sympy

from proofs.support import ProofFailure, cross, dot, require_identity, sub, vector

Plane = tuple[sympy.Expr, sympy.Expr]
#: The claimed Lagrange identity's right-hand side; tests alter it to see the proof fail.
Lagrange = Callable[[Plane, Plane], sympy.Expr]


def _lagrange(delta: Plane, y: Plane) -> sympy.Expr:
    return cross(delta, y) ** 2


def verify(lagrange: Lagrange = _lagrange) -> list[str]:
    """Check the algebraic steps of D and E; A and the sweep's part of D are argued in the
    docstring (and in :mod:`exactcap.cages.release`)."""
    steps = []
    delta, y = vector("delta"), vector("y")  # y = x_1 - x_2
    require_identity(
        dot(y, y) * dot(delta, delta) - dot(delta, y) ** 2,
        lagrange(delta, y),
        "D. Lagrange's identity |y|^2 |delta|^2 - (delta . y)^2 = cross(delta, y)^2",
    )
    # on H: delta . y >= |delta|^2 > 0, so |y|^2 |delta|^2 >= (delta . y)^2 >= |delta|^4
    excess = sympy.Symbol("excess", nonnegative=True)  # delta . y - |delta|^2
    length2 = sympy.Symbol("length2", positive=True)  # |delta|^2
    bound = (length2 + excess) ** 2 - length2**2
    if not sympy.expand(bound).is_nonnegative:
        raise ProofFailure("D. (delta . y)^2 >= |delta|^4 on H")
    steps.append("D. the half-space H through g lies in {d >= |g|} and holds v*")

    t = sympy.Symbol("t", real=True)
    d0, d1 = vector("d0"), vector("d1")
    e = sub(d1, d0)
    moving = (d0[0] + t * e[0], d0[1] + t * e[1])
    foot = sympy.solve(sympy.diff(dot(moving, moving), t), t)
    if len(foot) != 1:
        raise ProofFailure("E. the squared opening along a move has one critical point")
    at_foot = dot(moving, moving).subs(t, foot[0])
    require_identity(
        at_foot, cross(d0, e) ** 2 / dot(e, e), "E. the least squared opening at the foot"
    )
    steps.append("E. the least opening along a straight move: an end or the foot's distance")
    steps.append("A and the release sweep's classes: argued in the module docstring")
    return steps
