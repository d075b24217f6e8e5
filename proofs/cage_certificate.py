"""Why a cage certificate's checks prove ``d+`` (``exactcap/certificates/verify.py``).

Setting (:mod:`exactcap.cages.capture`): point fingers at ``(x, y)`` in ``G = (F ∩ B)^2``,
``F`` the closed outside of the polygon, ``B`` a box strictly around it;
``f(x, y) = |x - y|^2``; ``S_c = {f <= c^2}``. The part is *caged at c* when the component of
``S_c`` holding the grasp ``g`` misses the diagonal ``{x = y}``; ``d+`` is the least ``c`` at
which it does not. Step 1 of the capture module (the box loses nothing) is proved in
:mod:`proofs.capture_pieces`; what follows is what the verifier re-checks on top.

A. *The triangles tile F ∩ B.* The verifier checks: distinct vertices, the polygon's among
   them, the box's four corners; every triangle strictly counter-clockwise; every directed
   edge in at most one triangle; the directed edges whose reverse is absent are exactly the
   box's boundary cycle (counter-clockwise, through every vertex on it) and the polygon's
   edges run against its interior. As 1-chains the triangles' boundaries then add up to
   ``∂B - ∂P`` (paired edges cancel, step 3 below checks the algebra of that cancellation),
   so for almost every point the number of triangles holding it is the winding number of
   ``∂B - ∂P`` there: 1 on ``B`` minus the polygon, 0 elsewhere. Interiors are disjoint and
   cover ``F ∩ B``; with distinct vertices no vertex lies inside another triangle or inside
   an edge (the triangles on both sides of that edge would overlap the ones at the vertex),
   so two triangles meet in nothing, one vertex or one edge, and share no vertex exactly
   when they are disjoint. The exact area sum (box minus polygon) is checked as well.
B. *Pieces.* ``T_i x T_j`` is convex and ``f`` convex (:mod:`proofs.capture_pieces`, step 1),
   so ``S_c ∩ (T_i x T_j)`` is convex, hence connected; swapping the fingers is the same
   grasp, so pieces are unordered pairs.
C. *Link levels.* The level of a link across edge ``e`` with fixed factor ``T`` is
   ``min |x - y|^2`` over ``x in e``, ``y in T``: zero when they share a vertex (A), else,
   the two being disjoint convex polygons, the least distance between a vertex of one and
   a side of the other. For two disjoint segments the least distance is at an endpoint of
   one of them: an interior critical point of ``|a + s u - c - t v|^2`` has its gap ``w``
   orthogonal to ``u`` and ``v`` (steps 1-2 below), so ``w = 0`` when ``u, v`` are not
   parallel (they would meet), and for parallel ones the distance is constant along the
   common direction, reaching an end.
D. *Caged below d+.* Let ``K`` be the recorded component: pieces of disjoint triangles
   (so ``K`` misses the diagonal), holding ``g``'s piece, with every link leaving ``K`` at a
   level ``>= d+^2``. Take ``c < d+``, ``U`` the union of ``S_c ∩ P`` over ``P`` in ``K`` and
   ``V`` the union over the other pieces: both closed, together ``S_c``. If a point
   ``(x, y)`` were in ``P ∩ Q ∩ S_c`` (``P = T_a x T_b`` in ``K``, ``Q = T_p x T_q`` not), walk
   the first factor from ``T_a`` to ``T_p`` through the triangles around ``x`` (by A the
   triangles holding a point are chained through edges holding it: a fan round a vertex,
   the two sides of an edge), then the second from ``T_b`` to ``T_q`` round ``y``; every link
   on the way has a level ``<= f(x, y) <= c^2`` (its edge holds ``x``, resp. ``y``, and its
   fixed triangle the other point), and one of them leaves ``K``: a contradiction. So ``U``
   and ``V`` are disjoint closed sets, ``U`` is a union of components of ``S_c``, and ``g``'s
   component stays in ``U``, away from the diagonal.
E. *Escapes at d+.* The recorded chain starts at ``g``'s piece (``f(g) <= d+^2``), each link
   moves one factor across an edge with level ``<= d+^2`` (so consecutive pieces'
   ``S_{d+}``-parts meet) and the last piece has touching triangles (a point ``(z, z)`` with
   ``f = 0``). A chain of connected sets, each meeting the next, is connected: ``g`` and the
   diagonal are in one component of ``S_{d+}``.

F. *Convergence.* The sweep's convergence opening is the least ``c`` at which the grasp's
   class meets a class whose minimum is below ``c`` (:mod:`exactcap.cages.merge_tree`). With
   the recorded component ``K`` at ``c`` (leaving links ``>= c^2``), D's argument shows every
   class that joins the grasp's below ``c`` lies in ``K``; the verifier's own Kruskal sweep over
   the links inside ``K``, level by level (links of one level together), finds none whose
   minimum (the least distance of its pieces' two triangles, C) is below the joining level;
   and a chain of links ``<= c^2`` from the grasp's piece to a piece outside ``K`` (so, by D,
   in another class below ``c``) whose minimum is below ``c^2`` shows the meeting at ``c``.

D for every ``c < d+`` and E at ``d+`` pin ``d+`` exactly; a ``caged`` question ``c`` holds
iff ``c^2 < d+^2``, a ``capture`` question ``d`` iff ``d^2 = d+^2``. This is the sweep's own
completeness argument (step 3 of :mod:`exactcap.cages.capture`) read the other way: there,
edge links are enough to join what meets; here, edge links are enough to separate.
"""

from __future__ import annotations

from collections.abc import Callable

import sympy

from proofs.support import cross, dot, require_identity, sub, vector

Plane = tuple[sympy.Expr, sympy.Expr]
#: The claimed right-hand side of step 1; the tests alter it to see the proof fail.
Gram = Callable[[Plane, Plane], sympy.Expr]


def _gram(u: Plane, v: Plane) -> sympy.Expr:
    return cross(u, v) ** 2


def verify(gram: Gram = _gram) -> list[str]:
    """Check the algebraic steps of C and A; returns the steps checked."""
    steps = []
    u, v, w = vector("u"), vector("v"), vector("w")
    require_identity(dot(u, u) * dot(v, v) - dot(u, v) ** 2, gram(u, v), "1. Lagrange identity")
    steps.append("1. |u|^2 |v|^2 - (u.v)^2 = cross(u, v)^2: non-parallel u, v span the plane")

    # w in the basis u, v, with coefficients that vanish when w.u = w.v = 0.
    alpha = (dot(w, u) * dot(v, v) - dot(w, v) * dot(u, v)) / cross(u, v) ** 2
    beta = (dot(w, v) * dot(u, u) - dot(w, u) * dot(u, v)) / cross(u, v) ** 2
    require_identity(alpha * u[0] + beta * v[0], w[0], "2. w = alpha u + beta v (x)")
    require_identity(alpha * u[1] + beta * v[1], w[1], "2. w = alpha u + beta v (y)")
    a, c = vector("a"), vector("c")
    s, t = sympy.symbols("s t", real=True)
    gap = sub((a[0] + s * u[0], a[1] + s * u[1]), (c[0] + t * v[0], c[1] + t * v[1]))
    distance = dot(gap, gap)
    require_identity(sympy.diff(distance, s), 2 * dot(gap, u), "2. df/ds = 2 w.u")
    require_identity(sympy.diff(distance, t), -2 * dot(gap, v), "2. df/dt = -2 w.v")
    steps.append(
        "2. at an interior critical point of |a + s u - c - t v|^2 the gap is orthogonal to "
        "u and v, so it is 0 for non-parallel u, v: disjoint segments are nearest at an end"
    )

    p, q, r = vector("p"), vector("q"), vector("r")
    twice = cross(sub(q, p), sub(r, p))
    require_identity(twice, cross(p, q) + cross(q, r) + cross(r, p), "3. triangle shoelace")
    require_identity(cross(p, q) + cross(q, p), 0, "3. an edge and its reverse cancel")
    steps.append(
        "3. twice a triangle's area is the sum of cross(start, end) over its directed edges, "
        "and paired edges cancel: the triangles' areas add up over the unpaired edges"
    )
    return steps
