"""The cone test of GEOMETRY.md is exactly "positive combination of the two normals".

Claim. For vectors ``a, b`` with ``c = cross(a, b) != 0`` and any ``w``, the unique
coefficients with ``w = alpha a + beta b`` are ``alpha = cross(w, b) / c`` and
``beta = cross(a, w) / c`` (Cramer's rule). Hence ``w`` is strictly inside the open cone
spanned by ``a`` and ``b`` (``alpha > 0`` and ``beta > 0``) iff ``cross(w, b) c > 0`` and
``cross(a, w) c > 0``: the test GEOMETRY.md states and ``exactcap.geometry.predicates`` implements
(there with the cone given counter-clockwise, so ``c > 0``).
"""

from __future__ import annotations

from collections.abc import Callable

import sympy

from proofs.support import Vec, cross, require_identity, vector

Coefficient = Callable[[Vec, Vec, Vec], sympy.Expr]


def _alpha(a: Vec, b: Vec, w: Vec) -> sympy.Expr:
    return cross(w, b) / cross(a, b)


def _beta(a: Vec, b: Vec, w: Vec) -> sympy.Expr:
    return cross(a, w) / cross(a, b)


def verify(alpha: Coefficient = _alpha, beta: Coefficient = _beta) -> list[str]:
    """Check the Cramer coefficients; returns the steps checked."""
    a, b, w = vector("a"), vector("b"), vector("w")
    al, be = alpha(a, b, w), beta(a, b, w)
    for axis in (0, 1):
        require_identity(
            al * a[axis] + be * b[axis], w[axis], f"w = alpha a + beta b, {'xy'[axis]}"
        )
    return ["Cramer coefficients of w in the basis (a, b)"]
