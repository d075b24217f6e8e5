"""Why grasps of types 3 to 6 never immobilize (``exactcap.grasps.model``).

Claim (convex vertex). Let a finger sit at a convex vertex ``c`` whose edges have inward
normals ``nu1, nu2`` with ``cross(nu1, nu2) > 0``, and let the other finger, at ``q``, be in
equilibrium with it: ``f = q - c`` (or ``c - q`` when stretching) is strictly inside the cone,
``f = alpha nu1 + beta nu2`` with ``alpha, beta > 0``. Keep ``q`` fixed and move the first
finger on the circle about ``q`` through ``c``: the finger distance is unchanged. The circle's
tangent at ``c`` is ``t = perp(f)``. Near ``c`` the object is the wedge
``{x : (x - c) . nu1 >= 0 and (x - c) . nu2 >= 0}`` (convex vertex). Checked below:

1. ``alpha (t . nu1) + beta (t . nu2) = t . f = 0`` (identities), so ``t . nu1`` and
   ``t . nu2`` are both zero or of strictly opposite signs;
2. ``(t . nu1) cross(t, nu2) - (t . nu2) cross(t, nu1) = |t|^2 cross(nu1, nu2)`` (identity),
   so they cannot both be zero (``t != 0``, ``cross(nu1, nu2) > 0``).

Hence both ``t`` and ``-t`` have a strictly negative product with one of the normals: both
directions along the circle leave the closed wedge at first order, so the finger at ``c``
moves into free space while the distance stays fixed, and the object is not immobilized.
This covers types 4 (convex vertex and edge), 5 and 6. Type 3 escapes by translating
both fingers along the two antiparallel edges, which keeps both on the boundary.
``tests/grasps/test_escape.py`` carries out these motions exactly on random polygons.
"""

from __future__ import annotations

from collections.abc import Callable

import sympy

from proofs.support import Vec, cross, dot, require_identity, vector

#: The claimed right-hand side of identity 2, given (t, nu1, nu2).
Binet = Callable[[Vec, Vec, Vec], sympy.Expr]


def verify(binet: Binet = lambda t, nu1, nu2: dot(t, t) * cross(nu1, nu2)) -> list[str]:
    """Check both identities; returns the steps checked."""
    nu1, nu2 = vector("nu1"), vector("nu2")
    alpha, beta = sympy.symbols("alpha beta", positive=True)
    f: Vec = (alpha * nu1[0] + beta * nu2[0], alpha * nu1[1] + beta * nu2[1])
    t: Vec = (-f[1], f[0])
    require_identity(
        alpha * dot(t, nu1) + beta * dot(t, nu2), dot(t, f), "alpha t.nu1 + beta t.nu2 = t.f"
    )
    require_identity(dot(t, f), sympy.Integer(0), "t is perpendicular to f")
    require_identity(
        dot(t, nu1) * cross(t, nu2) - dot(t, nu2) * cross(t, nu1),
        binet(t, nu1, nu2),
        "Binet-Cauchy",
    )
    return ["t.nu1 and t.nu2 have opposite signs", "they are not both zero"]
