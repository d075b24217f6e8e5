"""A (convex, convex) equilibrium that the paper's list of five types omits.

The unit square ``(0, 0), (1, 0), (1, 1), (0, 1)`` squeezed at opposite corners ``(0, 0)`` and
``(1, 1)``: the direction ``(1, 1)`` from the first corner to the second is a positive
combination of the first corner's inward normals, and ``(-1, -1)`` of the second's, so the
two finger forces (each inside its corner's cone of normals, frictionless) balance along
one line. Both features are convex vertices (circular arcs once the fingers are discs):
the pair (arc, arc), absent from the paper's types 1 to 5, which exactcap reports as
type 6. It does not immobilize (``proofs/convex_escape.py``).

Checked below with exact rationals: the Cramer coefficients of both directions in their
cones are strictly positive, and both corners are convex.
"""

from __future__ import annotations

import sympy

from proofs.support import ProofFailure

SQUARE = [(0, 0), (1, 0), (1, 1), (0, 1)]


def _normal(a: tuple[int, int], b: tuple[int, int]) -> tuple[sympy.Rational, sympy.Rational]:
    """Inward normal of the counter-clockwise edge a -> b."""
    return (sympy.Rational(-(b[1] - a[1])), sympy.Rational(b[0] - a[0]))


def _coefficients(
    vertices: list[tuple[int, int]], i: int, direction: tuple[int, int]
) -> tuple[sympy.Rational, sympy.Rational]:
    n = len(vertices)
    first = _normal(vertices[i - 1], vertices[i])
    second = _normal(vertices[i], vertices[(i + 1) % n])
    det = first[0] * second[1] - first[1] * second[0]
    alpha = (direction[0] * second[1] - direction[1] * second[0]) / det
    beta = (first[0] * direction[1] - first[1] * direction[0]) / det
    return alpha, beta


def verify(
    corners: tuple[int, int] = (0, 2), vertices: list[tuple[int, int]] = SQUARE
) -> list[str]:
    """Check the equilibrium at ``vertices[corners[0]]`` and ``vertices[corners[1]]``."""
    i, k = corners
    w = (vertices[k][0] - vertices[i][0], vertices[k][1] - vertices[i][1])
    n = len(vertices)
    for vertex, direction in ((i, w), (k, (-w[0], -w[1]))):
        d_in = (
            vertices[vertex][0] - vertices[vertex - 1][0],
            vertices[vertex][1] - vertices[vertex - 1][1],
        )
        nxt = vertices[(vertex + 1) % n]
        d_out = (nxt[0] - vertices[vertex][0], nxt[1] - vertices[vertex][1])
        if d_in[0] * d_out[1] - d_in[1] * d_out[0] <= 0:
            raise ProofFailure(f"vertex {vertex} is not convex")
        alpha, beta = _coefficients(vertices, vertex, direction)
        if not (alpha > 0 and beta > 0):
            raise ProofFailure(
                f"direction {direction} is not strictly inside the cone at vertex {vertex} "
                f"(coefficients {alpha}, {beta})"
            )
    return [f"corners {i} and {k} of the square: both directions strictly inside, both convex"]
