"""The type-2 reduction (GEOMETRY.md): the edge finger sits at the perpendicular foot.

Setting. Concave vertex ``m`` with inward normals ``nu1, nu2``; three contacts: two at
``m``, one at ``p = a + s d`` on edge ``j`` from ``a`` along ``d``, inward normal
``nu_j = perp(d)``. Frictionless forces ``lambda1 nu1`` and ``lambda2 nu2`` act at ``m`` and
``lambda3 nu_j`` at ``p``, all ``lambda > 0``.

Claims, checked below:

1. Moment balance about ``m`` (the forces at ``m`` have no moment about it) is
   ``lambda3 * (p - m) . d = 0``: the identity ``cross(p - m, nu_j) = (p - m) . d``.
2. So, as ``lambda3 != 0``, ``s`` has the unique solution ``s = (m - a) . d / |d|^2``: the
   foot of the perpendicular from ``m``. The foot is strictly inside the edge iff
   ``0 < (m - a) . d < |d|^2``.
3. At the foot, ``m - p = (cross(d, m - a) / |d|^2) nu_j`` (identity), so
   ``|mp|^2 = cross(d, m - a)^2 / |d|^2``, and the force at ``p`` points from ``p`` towards
   ``m`` (squeezing) iff ``(m - p) . nu_j = cross(d, m - a) > 0`` (identity): ``m`` strictly
   on the inner side of edge ``j``.
4. Force balance ``lambda1 nu1 + lambda2 nu2 = -lambda3 nu_j`` with positive ``lambda``s is
   exactly ``-nu_j`` strictly inside cone(m) (``proofs/cone.py``), for squeezing and for
   stretching alike (only the side of claim 3 differs).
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
    require_unique_solution,
    sub,
    vector,
)

#: The claimed foot parameter, given (m, a, d).
Foot = Callable[[Vec, Vec, Vec], sympy.Expr]


def verify(foot: Foot = lambda m, a, d: dot(sub(m, a), d) / dot(d, d)) -> list[str]:
    """Check the reduction's steps; returns the steps checked."""
    m, a, d = vector("m"), vector("a"), vector("d")
    s = sympy.Symbol("s", real=True)
    lambda3 = sympy.Symbol("lambda3", positive=True)
    p: Vec = (a[0] + s * d[0], a[1] + s * d[1])
    nu_j = inward_normal(d)
    moment = cross(sub(p, m), (lambda3 * nu_j[0], lambda3 * nu_j[1]))
    require_identity(cross(sub(p, m), nu_j), dot(sub(p, m), d), "cross(p - m, nu_j) = (p - m).d")
    claimed = foot(m, a, d)
    require_unique_solution(moment, s, claimed, "moment balance fixes the foot")
    at_foot: Vec = (a[0] + claimed * d[0], a[1] + claimed * d[1])
    side = cross(d, sub(m, a))
    length2 = dot(d, d)
    for axis in (0, 1):
        require_identity(
            sub(m, at_foot)[axis], side / length2 * nu_j[axis], "m - p = cross(d, m - a)/|d|^2 nu_j"
        )
    require_identity(dot(sub(m, at_foot), sub(m, at_foot)), side**2 / length2, "|mp|^2")
    require_identity(dot(sub(m, at_foot), nu_j), side, "(m - p).nu_j = cross(d, m - a)")
    return [
        "moment about m is lambda3 (p - m).d",
        "unique foot parameter",
        "m - p parallel to nu_j, |mp|^2, squeezing side",
    ]
