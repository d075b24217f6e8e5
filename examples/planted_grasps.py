"""Float implementations of the paper's type-1 and type-2 search, as a user would write them.

Shipped for trying the fuzzer (``exactcap fuzz examples.planted_grasps:inclusive_cones``,
from the repository's folder) and used by its tests.

:func:`paper_grasps` follows Section II of the paper (GEOMETRY.md's conventions) in plain
float64: orientation from the shoelace sum, concavity from the turn, the open cone at a
concave vertex spanned by the inward normals of its edges, and for type 2 the foot of the
perpendicular strictly inside the edge, the vertex on the edge's inner side, and the
direction towards the edge strictly inside the vertex's cone. It returns squeezing grasps
of types 1 and 2 in the harness's format, with the user's indices.

:class:`Bugs` plants one mistake at a time: a tolerance (``eps``), inclusive cone tests
(``>=``), no orientation handling (counter-clockwise input assumed), no foot-in-edge test,
or the naive constructions (the foot as a point found by division, and the direction from
the vertex to that point, instead of sign tests of the inputs). :func:`exact_grasps` is
the same search in ``Fraction`` arithmetic on the doubles' exact values: exact on its
inputs. Nothing here comes from exactcap.
"""

from __future__ import annotations

from dataclasses import dataclass
from fractions import Fraction
from typing import Any

Vertices = list[tuple[float, float]]


@dataclass(frozen=True)
class Bugs:
    eps: float = 0.0
    inclusive_cones: bool = False
    counterclockwise_only: bool = False
    no_foot_test: bool = False
    naive: bool = False
    stretching_unswapped: bool = False  # stretching type 1 with the squeezing directions


def _cross(ux: Any, uy: Any, vx: Any, vy: Any) -> Any:
    return ux * vy - uy * vx


def paper_grasps(
    vertices: Vertices, bugs: Bugs = Bugs(), exact: bool = False, stretching: bool = False
) -> list[dict]:
    """Squeezing grasps of types 1 and 2 (see the module docstring), and with
    ``stretching`` the stretching type-1 grasps (``m - n`` inside cone(m), ``n - m``
    inside cone(n))."""
    n = len(vertices)
    points = [(Fraction(x), Fraction(y)) if exact else (x, y) for x, y in vertices]
    area = sum(
        points[i][0] * points[(i + 1) % n][1] - points[(i + 1) % n][0] * points[i][1]
        for i in range(n)
    )
    order = list(range(n))
    if not bugs.counterclockwise_only and area < 0:
        order.reverse()
    clockwise = order[0] != 0
    v = [points[i] for i in order]
    d = [(v[(k + 1) % n][0] - v[k][0], v[(k + 1) % n][1] - v[k][1]) for k in range(n)]
    nu = [(-dy, dx) for dx, dy in d]  # inward normals of a counter-clockwise ring
    eps = bugs.eps

    def positive(value: Any) -> bool:
        return value > eps

    def in_cone(k: int, wx: Any, wy: Any) -> bool:
        """w strictly inside the cone at concave vertex k, spanned by nu[k-1] and nu[k]."""
        first = _cross(nu[k][0], nu[k][1], wx, wy)
        second = _cross(wx, wy, nu[k - 1][0], nu[k - 1][1])
        if bugs.inclusive_cones:
            return first >= -eps and second >= -eps
        return positive(first) and positive(second)

    reflex = [_cross(*d[k - 1], *d[k]) < -eps for k in range(n)]
    found = []
    for m in range(n):
        if not reflex[m]:
            continue
        for k in range(m + 1, n):
            w = (v[k][0] - v[m][0], v[k][1] - v[m][1])
            pair = [{"vertex": order[m]}, {"vertex": order[k]}]
            if reflex[k] and in_cone(m, *w) and in_cone(k, -w[0], -w[1]):
                found.append({"type": 1, "features": pair})
            outward = (w[0], w[1]) if bugs.stretching_unswapped else (-w[0], -w[1])
            back = (-outward[0], -outward[1])
            if stretching and reflex[k] and in_cone(m, *outward) and in_cone(k, *back):
                found.append({"type": 1, "kind": "stretching", "features": pair})
        for j in range(n):
            if j in (m, (m - 1) % n) or not _type2(v, d, nu, m, j, bugs, positive, in_cone):
                continue
            edge = order[(j + 1) % n] if clockwise else j  # the user's index of ring edge j
            found.append({"type": 2, "features": [{"vertex": order[m]}, {"edge": edge}]})
    return found


def _type2(v, d, nu, m, j, bugs, positive, in_cone) -> bool:  # type: ignore[no-untyped-def]
    (ax, ay), (dx, dy) = v[j], d[j]
    mx, my = v[m][0] - ax, v[m][1] - ay
    if not positive(_cross(dx, dy, mx, my)):  # m on the inner side of edge j
        return False
    along, length2 = mx * dx + my * dy, dx * dx + dy * dy
    if bugs.naive:
        t = along / length2
        if not bugs.no_foot_test and not (0 < t < 1):
            return False
        foot = (ax + t * dx, ay + t * dy)
        return in_cone(m, foot[0] - v[m][0], foot[1] - v[m][1])
    if not bugs.no_foot_test and not (positive(along) and positive(length2 - along)):
        return False
    return in_cone(m, -nu[j][0], -nu[j][1])


def careful(vertices: Vertices) -> list[dict]:
    return paper_grasps(vertices)


def inclusive_cones(vertices: Vertices) -> list[dict]:
    """``>=`` where the paper's cones are open: a boundary direction counts as inside."""
    return paper_grasps(vertices, Bugs(inclusive_cones=True))


def ignores_the_radius(vertices: Vertices, radius: float) -> list[dict]:
    """Disc fingers taken for points: the point grasps, named as grown-boundary features."""
    return paper_grasps(vertices)


def exact_grasps(vertices: Vertices) -> list[dict]:
    return paper_grasps(vertices, exact=True)
