"""The small checking vocabulary shared by the proofs: identities and signs, exactly."""

from __future__ import annotations

import sympy

#: A symbolic plane vector.
Vec = tuple[sympy.Expr, sympy.Expr]


class ProofFailure(AssertionError):  # noqa: N818 - a failed proof, not an error condition
    """A step of a machine-checked proof does not hold."""


def require_identity(lhs: sympy.Expr, rhs: sympy.Expr, step: str) -> None:
    """Check that ``lhs == rhs`` as rational functions: the numerator of their difference,
    over a common denominator, expands to zero."""
    numerator, _ = sympy.fraction(sympy.together(lhs - rhs))
    if sympy.expand(numerator) != 0:
        raise ProofFailure(f"{step}: the difference of the two sides is not identically 0")


def require_sign(expr: sympy.Expr, positive: bool, step: str) -> None:
    """Check that sympy's assumptions prove ``expr > 0`` (or ``expr < 0``)."""
    verdict = expr.is_positive if positive else expr.is_negative
    if verdict is not True:
        wanted = "positive" if positive else "negative"
        raise ProofFailure(f"{step}: cannot prove {expr} {wanted} (sympy says {verdict})")


def require_unique_solution(
    equation: sympy.Expr, unknown: sympy.Symbol, expected: sympy.Expr, step: str
) -> None:
    """Check that ``equation = 0`` has exactly one solution ``unknown = expected``."""
    solutions = sympy.solve(equation, unknown, dict=False)
    if len(solutions) != 1:
        raise ProofFailure(f"{step}: expected one solution for {unknown}, got {solutions}")
    require_identity(solutions[0], expected, step)


def vector(name: str) -> Vec:
    """A symbolic plane vector ``(name_x, name_y)``."""
    x, y = sympy.symbols(f"{name}_x {name}_y", real=True)
    return x, y


def dot(u: Vec, v: Vec) -> sympy.Expr:
    return u[0] * v[0] + u[1] * v[1]


def cross(u: Vec, v: Vec) -> sympy.Expr:
    return u[0] * v[1] - u[1] * v[0]


def sub(u: Vec, v: Vec) -> Vec:
    return (u[0] - v[0], u[1] - v[1])


def inward_normal(d: Vec) -> Vec:
    """Inward normal of an edge along ``d`` of a counter-clockwise polygon: ``(-d_y, d_x)``."""
    return (-d[1], d[0])
