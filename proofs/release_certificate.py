"""Why a release certificate's checks prove ``d-`` (``exactcap/certificates/verify.py``).

Setting (:mod:`exactcap.cages.release`): point fingers at ``(x, y)``, unordered, ``F`` the
closed outside of the polygon, ``B`` the recorded box strictly around it, ``G = (F ∩ B)^2``,
``f(x, y) = |x - y|^2``, ``U_c = {f >= c^2}``. The fingers *let the part go at c* when the
component of ``{f >= c^2}`` in ``F^2`` holding the grasp ``g`` holds a pair with a finger
outside ``B`` (from there it goes to infinity, step F); ``d-`` is the largest such ``c``.
Everything below is symmetric in the two fingers, so it holds for unordered pairs.

A. *Tiling and product polytopes.* The triangles tile ``F ∩ B`` edge to edge (A of
   :mod:`proofs.cage_certificate`, re-checked by ``FreeSpace``). A piece ``Q = T_i x T_j`` is
   a polytope of R^4 whose vertices are the pairs ``(a, b)`` of the triangles' corners and
   whose edges are ``[a, a2] x {b}`` and ``{a} x [b, b2]`` for sides ``a a2``, ``b b2``: the
   *links*. A link lies in ``U_c`` iff its level, the least ``f`` along it (step 4 of
   :mod:`proofs.capture_pieces`, the verifier's ``segment2``), is ``>= c^2``.
B. *Supporting half-spaces* (step 2). ``f`` is quadratic with
   ``f(y) - f(x) - grad f(x).(y - x) = |(y1 - y2) - (x1 - x2)|^2 >= 0``, so for ``x`` in
   ``U_c`` (``c > 0``, hence ``grad f(x) != 0``) the closed half-space
   ``H_x = {y : grad f(x).(y - x) >= 0}`` lies in ``U_c``.
C. *Inside one polytope ``Q``.* (i) Every ``x`` in ``Q ∩ U_c`` is joined inside
   ``Q ∩ U_c`` to a vertex of ``Q``: ``H_x ∩ Q`` is convex and holds ``x`` and every vertex
   maximising ``l_x = grad f(x)`` over ``Q``. (ii) Two vertices ``v, w`` of one component of
   ``Q ∩ U_c`` are joined by links of ``Q`` in ``U_c``. Take a path ``z(t)`` between them in
   ``Q ∩ U_c`` and ``M_t`` the face of ``Q`` maximising ``l_z(t)``: its vertices are in
   ``H_z(t)`` (the maximum is ``>= l(z(t))``) and its graph is connected, with edges in
   ``H_z(t) ∩ Q``. ``l_z`` is linear in ``z``, and a vertex outside ``M_t`` falls short of
   the maximum by a margin that survives small changes of ``l``, so ``M_t'`` is a face of
   ``M_t`` for ``t'`` near ``t``; by compactness finitely many ``t`` cover ``[0, 1]``, with
   consecutive faces sharing a vertex. At the ends, from ``v`` (in ``H_v``) the simplex
   argument (a vertex not maximising a linear functional has an edge increasing it; cited,
   as in :mod:`proofs.capture_pieces`) climbs to ``M_0`` along edges whose ends, hence whole
   segments, stay in the convex ``H_v``; likewise at ``w``.
D. *Where pieces meet.* ``Q ∩ Q2 = (T_i ∩ T_k) x (T_j ∩ T_l)`` is a face of both (A), a
   polytope whose vertices are vertices of both; by C(i) on it, a point of
   ``Q ∩ Q2 ∩ U_c`` is joined inside it to a common vertex.
E. *Held above d-.* The verifier checks: ``K`` holds the grasp's node ``{a, b}`` (its fingers'
   vertices), no node of ``K`` has a vertex on ``∂B``, and every link from a node of ``K`` to
   a node outside it -- enumerated by the verifier itself, over the triangulation's edges at
   ``a`` and at ``b`` -- is recorded with its level, each ``<= d-^2``. Take ``c > d-`` (and
   ``f(g) >= c^2``, else there is nothing to hold). Each ``Q ∩ U_c`` has finitely many
   components, closed, each with a vertex (C(i)). Let ``W`` be the union of those holding a
   node of ``K`` and ``W2`` of the others: closed, covering ``G ∩ U_c``. A point of both
   would give (D) a vertex ``w`` in a component with a node ``u`` of ``K`` and in one with
   none; C(ii) joins ``u`` to ``w`` by links at levels ``>= c^2 > d-^2``, and none of those
   leaves ``K``: ``w`` is in ``K``, a contradiction. So ``W`` is a union of components of
   ``G ∩ U_c`` and holds ``g``. It holds no pair with a finger ``p`` on ``∂B``: ``p`` lies
   in a side or corner ``E`` of its triangle lying in ``∂B`` (a segment of ``B`` with a
   point of ``∂B`` inside it lies on that side of the box), C(i) on the face ``E x T_j`` joins
   the pair to a vertex ``(s, b)`` with ``s`` on ``∂B`` in the same component, and C(ii)
   puts that node in ``K``: excluded. A motion from ``g`` leaving ``B`` touches ``∂B`` first
   with both fingers in ``B`` (continuity), so inside ``G ∩ U_c``: impossible. The part is
   held at every ``c > d-``.
F. *Released at d-.* The recorded chain starts at the grasp's node; each link has level
   ``>= d-^2``, so its segment lies in ``U_d-`` and joins consecutive nodes; it ends at a
   node ``{s, b}``, ``s`` on ``∂B``, ``|s - b|^2 >= d-^2``. Then the finger at ``s`` moves
   along the ray from ``b`` through ``s``: ``|s + t (s - b) - b|^2 = (1 + t)^2 |s - b|^2``
   (step 1) never decreases, and beyond ``s`` the ray never enters ``B``'s interior (``s``
   would lie strictly between ``b`` in ``B`` and an interior point, so inside), hence misses
   the polygon, which is strictly inside ``B``. (``s = b`` only when ``d- = 0``: any motion.)

E for every ``c > d-`` and F at ``d-`` pin ``d-`` exactly: a ``held`` question ``c`` holds
iff ``c^2 > d-^2``, a ``release`` question ``d`` iff ``d^2 = d-^2``. The verifier also checks
that every node of ``K`` is above ``d-^2`` and joined to the grasp's by links above ``d-^2``
(``K`` is the class the sweep saw), which E does not need. This is the sweep's completeness
argument (step 2 of :mod:`exactcap.cages.release`) read as a separation.
"""

from __future__ import annotations

from collections.abc import Callable

import sympy

from proofs.support import dot, require_identity, require_sign, sub, vector

Plane = tuple[sympy.Expr, sympy.Expr]
#: The claimed factor of step 1 and remainder of step 2; the tests alter them.
Factor = Callable[[sympy.Expr], sympy.Expr]
Remainder = Callable[[Plane, Plane, Plane, Plane], sympy.Expr]


def _factor(t: sympy.Expr) -> sympy.Expr:
    return (1 + t) ** 2


def _remainder(x1: Plane, x2: Plane, y1: Plane, y2: Plane) -> sympy.Expr:
    gap = sub(sub(y1, y2), sub(x1, x2))
    return dot(gap, gap)


def verify(factor: Factor = _factor, remainder: Remainder = _remainder) -> list[str]:
    """Check the algebraic steps of F and B; returns the steps checked."""
    steps = []
    s, b = vector("s"), vector("b")
    t = sympy.Symbol("t", nonnegative=True)
    moved = (s[0] + t * (s[0] - b[0]), s[1] + t * (s[1] - b[1]))
    gap, start = sub(moved, b), sub(s, b)
    require_identity(dot(gap, gap), factor(t) * dot(start, start), "1. the ray's distance")
    require_sign(sympy.diff(factor(t), t), True, "1. the factor grows with t")
    steps.append(
        "1. |s + t (s - b) - b|^2 = (1 + t)^2 |s - b|^2, growing in t >= 0: the finger on the "
        "box leaves along the ray from the other finger without the distance falling"
    )

    x1, x2, y1, y2 = vector("x1"), vector("x2"), vector("y1"), vector("y2")

    def f(p: Plane, q: Plane) -> sympy.Expr:
        return dot(sub(p, q), sub(p, q))

    coordinates = [*x1, *x2]
    gradient = [sympy.diff(f(x1, x2), c) for c in coordinates]
    step = [y1[0] - x1[0], y1[1] - x1[1], y2[0] - x2[0], y2[1] - x2[1]]
    linear = sum((g * d for g, d in zip(gradient, step, strict=True)), sympy.Integer(0))
    require_identity(f(y1, y2) - f(x1, x2) - linear, remainder(x1, x2, y1, y2), "2. remainder")
    steps.append(
        "2. f(y) - f(x) - grad f(x).(y - x) = |(y1 - y2) - (x1 - x2)|^2 >= 0: the half-space "
        "where grad f(x).(y - x) >= 0 lies in {f >= f(x)}"
    )
    return steps
