"""The facts the whole-polygon sweeps rely on (``exactcap.cages.capture`` and ``release``).

1. *Convex pieces.* ``f(p, q) = |p - q|^2`` on R^4 has the constant Hessian
   ``[[2I, -2I], [-2I, 2I]]`` with eigenvalues ``0, 0, 4, 4``: positive semidefinite, so
   ``f`` is convex and its sublevel sets in a convex piece ``T_i x T_j`` are convex.
2. *The box loses nothing.* For the straight homotopy from ``(p, q)`` to their projections,
   with ``u = p - q``, ``v = pi(p) - pi(q)`` and ``|v| <= |u|`` (projection onto a convex set
   is 1-Lipschitz): ``|u|^2 - |(1 - t) u + t v|^2 = t (|u|^2 - |v|^2) + t (1 - t) |u - v|^2``,
   both terms ``>= 0`` for ``0 <= t <= 1``; so the distance never rises along it.
3. *Projection onto a box is 1-Lipschitz*, coordinate by coordinate: the clamp
   ``max(x, lo)`` (and likewise ``min(x, hi)``) never moves two numbers apart. Checked in the
   three cases of where ``a >= b`` fall with respect to ``lo``.
4. *Link values.* Along an edge ``a + t d`` (``0 <= t <= 1``) the squared distance to
   ``b`` is a convex quadratic in ``t``, least at ``t* = (b - a).d / |d|^2`` clamped to
   ``[0, 1]``; at an interior ``t*`` it equals ``cross(d, b - a)^2 / |d|^2``, the formula of
   ``exactcap.geometry.constructions.squared_distance_to_segment``.

Step 4 also gives the release sweep's link values (the least distance along an edge of a
product polytope). The release sweep's other premise, that the vertices of a polytope in an
open half-space induce a connected subgraph of its graph, is the classical fact behind the
simplex method (from a vertex that does not maximise a linear functional, some edge
increases it) and is cited, not re-derived, here.
"""

from __future__ import annotations

from collections.abc import Callable

import sympy

from proofs.support import ProofFailure, cross, dot, require_identity, require_sign, sub, vector

Plane = tuple[sympy.Expr, sympy.Expr]
#: The claimed right-hand side of step 2; tests alter it to see the proof fail.
Homotopy = Callable[[Plane, Plane, sympy.Expr], sympy.Expr]


def _homotopy(u: Plane, v: Plane, t: sympy.Expr) -> sympy.Expr:
    w = sub(u, v)
    return t * (dot(u, u) - dot(v, v)) + t * (1 - t) * dot(w, w)


def _segment(a: Plane, d: Plane, b: Plane) -> sympy.Expr:
    return cross(d, sub(b, a)) ** 2 / dot(d, d)


def verify(
    eigenvalues: tuple[int, ...] = (0, 0, 4, 4),
    homotopy: Homotopy = _homotopy,
    segment: Callable[[Plane, Plane, Plane], sympy.Expr] = _segment,
) -> list[str]:
    """Check the four steps; returns the steps checked."""
    steps = []
    px, py, qx, qy = sympy.symbols("p_x p_y q_x q_y", real=True)
    f = (px - qx) ** 2 + (py - qy) ** 2
    hessian = sympy.hessian(f, (px, py, qx, qy))
    found: list[int] = []
    for value, multiplicity in hessian.eigenvals().items():
        found += [int(value)] * multiplicity
    if sorted(found) != sorted(eigenvalues):
        raise ProofFailure(f"Hessian eigenvalues: found {sorted(found)}, claimed {eigenvalues}")
    if min(eigenvalues) < 0:
        raise ProofFailure("Hessian eigenvalues: a negative eigenvalue, not convex")
    steps.append("1. |p - q|^2 is convex on R^4 (Hessian eigenvalues 0, 0, 4, 4)")

    u, v = vector("u"), vector("v")
    t = sympy.Symbol("t", real=True)
    mixed = (sympy.expand((1 - t) * u[0] + t * v[0]), sympy.expand((1 - t) * u[1] + t * v[1]))
    require_identity(dot(u, u) - dot(mixed, mixed), homotopy(u, v, t), "2. homotopy identity")
    s, gap = sympy.symbols(
        "s gap", positive=True
    )  # t (1 - t) >= 0 for t in [0, 1]: t = s/(s + gap)
    weight = s / (s + gap)
    require_sign(
        sympy.factor(weight * (1 - weight)), positive=True, step="2. t (1 - t) > 0 inside (0, 1)"
    )
    steps.append("2. the straight homotopy to the projections never increases the distance")

    lo = sympy.Symbol("lo", real=True)
    above, below, spread = sympy.symbols("above below spread", positive=True)

    def clamp_gap(
        first: sympy.Expr, second: sympy.Expr, c1: sympy.Expr, c2: sympy.Expr
    ) -> sympy.Expr:
        """(a - b) - (max(a, lo) - max(b, lo)), given the clamped values c1, c2."""
        return (first - second) - (c1 - c2)

    # a >= b >= lo: nothing moves.  a >= lo > b: b goes up to lo.  lo > a >= b: both to lo.
    high, low = lo + above + spread, lo + above
    require_identity(clamp_gap(high, low, high, low), 0, "3. clamp, a >= b >= lo")
    high, low = lo + above, lo - below
    require_sign(clamp_gap(high, low, high, lo), positive=True, step="3. clamp, a >= lo > b")
    high, low = lo - below, lo - below - spread
    require_sign(clamp_gap(high, low, lo, lo), positive=True, step="3. clamp, lo > a >= b")
    steps.append("3. the clamp to [lo, hi] is 1-Lipschitz (three cases)")

    a, d, b = vector("a"), vector("d"), vector("b")
    tt = sympy.Symbol("tt", real=True)
    point = (a[0] + tt * d[0], a[1] + tt * d[1])
    along = dot(sub(point, b), sub(point, b))
    best = dot(sub(b, a), d) / dot(d, d)
    require_identity(sympy.diff(along, tt).subs(tt, best), 0, "4. t* is the critical point")
    require_identity(along.subs(tt, best), segment(a, d, b), "4. value at t*")
    require_identity(sympy.diff(along, tt, 2), 2 * dot(d, d), "4. convex in t (|d|^2 > 0)")
    steps.append("4. the least squared distance along an edge is cross(d, b - a)^2 / |d|^2")
    return steps
