"""A deliberately simple, independent brute force of the paper's algorithm, in Fractions.

It shares no code with exactcap: it works on the user's vertex list in the user's own
orientation (no counter-clockwise normalisation, no integer frame), tests cone membership
by solving ``w = alpha * nu1 + beta * nu2`` with Cramer's rule (strict iff both
coefficients are positive), places the edge finger at the foot by projection, checks the
squeezing direction by the force at the edge finger, and minimises the distance to a ray
by clamping the projection parameter. The benchmark uses it as the naive Fraction
baseline.

Results are a list of plain tuples, see :func:`reference_grasps`.
"""

from __future__ import annotations

from collections.abc import Sequence
from fractions import Fraction
from typing import Any

Point = tuple[Fraction, Fraction]
#: (type, kind, features, where, squared distance, interval or None)
Record = tuple[Any, ...]


def _sub(p: Point, q: Point) -> Point:
    return (p[0] - q[0], p[1] - q[1])


def _dot(p: Point, q: Point) -> Fraction:
    return p[0] * q[0] + p[1] * q[1]


def _cross(p: Point, q: Point) -> Fraction:
    return p[0] * q[1] - p[1] * q[0]


class ReferencePolygon:
    """The user's polygon with inward normals computed in the user's orientation."""

    def __init__(self, vertices: Sequence[tuple[object, object]]) -> None:
        self.v: list[Point] = [(Fraction(str(x)), Fraction(str(y))) for x, y in vertices]
        n = self.n = len(self.v)
        area2 = sum(_cross(self.v[i], self.v[(i + 1) % n]) for i in range(n))
        self.ccw = area2 > 0
        self.d = [_sub(self.v[(j + 1) % n], self.v[j]) for j in range(n)]
        # Interior is left of each edge for ccw input, right of it for cw input.
        self.nu = [((-dy, dx) if self.ccw else (dy, -dx)) for dx, dy in self.d]
        turn = [_cross(self.d[i - 1], self.d[i]) for i in range(n)]
        self.reflex = [(t < 0) if self.ccw else (t > 0) for t in turn]

    def in_cone(self, i: int, w: Point) -> bool:
        """w = alpha nu_{i-1} + beta nu_i with alpha, beta > 0 (Cramer's rule)."""
        a, b = self.nu[i - 1], self.nu[i]
        det = _cross(a, b)
        alpha = _cross(w, b) / det
        beta = _cross(a, w) / det
        return alpha > 0 and beta > 0


def _ray_distance2(p: Point, origin: Point, through: Point) -> Fraction:
    u = _sub(through, origin)
    s = max(Fraction(0), _dot(_sub(p, origin), u) / _dot(u, u))
    closest = (origin[0] + s * u[0], origin[1] + s * u[1])
    return _dot(_sub(p, closest), _sub(p, closest))


def _line_distance2(p: Point, a: Point, b: Point) -> Fraction:
    u = _sub(b, a)
    s = _dot(_sub(p, a), u) / _dot(u, u)
    closest = (a[0] + s * u[0], a[1] + s * u[1])
    return _dot(_sub(p, closest), _sub(p, closest))


def reference_grasps(
    vertices: Sequence[tuple[object, object]], stretching: bool = True
) -> list[Record]:
    """Every strict equilibrium grasp as ``(type, kind, features, where, d2, interval)``.

    ``features`` is a tuple of ``("vertex", i)`` / ``("edge", j)`` in exactcap's order (the
    concave vertex first for type 2, the convex vertex first for types 4 and 5, ascending
    otherwise); ``where`` the finger points, or for type 3 the two family segments (each a
    frozenset of its two ends); ``interval`` is ``(lo2, hi2)`` for squeezing types 1 and 2,
    else ``None``.
    """
    poly = ReferencePolygon(vertices)
    n, v, nu, reflex = poly.n, poly.v, poly.nu, poly.reflex
    found: list[Record] = []
    kinds = ["squeezing", "stretching"] if stretching else ["squeezing"]
    # vertex - vertex
    for m in range(n):
        for k in range(m + 1, n):
            w = _sub(v[k], v[m])
            minus_w = (-w[0], -w[1])
            for kind in kinds:
                at_m, at_k = (w, minus_w) if kind == "squeezing" else (minus_w, w)
                if not (poly.in_cone(m, at_m) and poly.in_cone(k, at_k)):
                    continue
                if reflex[m] and reflex[k]:
                    gtype, order = 1, (m, k)
                elif reflex[m] or reflex[k]:
                    gtype, order = 5, ((k, m) if reflex[m] else (m, k))
                else:
                    gtype, order = 6, (m, k)
                interval = None
                if gtype == 1 and kind == "squeezing":
                    interval = _type1_interval(v, n, m, k)
                found.append(
                    (
                        gtype,
                        kind,
                        tuple(("vertex", i) for i in order),
                        tuple(v[i] for i in order),
                        _dot(w, w),
                        interval,
                    )
                )
    # vertex - edge
    for m in range(n):
        for j in range(n):
            if j == m or (j + 1) % n == m:
                continue
            a, b = v[j], v[(j + 1) % n]
            u = _sub(b, a)
            s = _dot(_sub(v[m], a), u) / _dot(u, u)
            if not (0 < s < 1):
                continue
            foot = (a[0] + s * u[0], a[1] + s * u[1])
            to_foot = _sub(foot, v[m])
            if to_foot[0] == 0 and to_foot[1] == 0:
                continue
            # The edge finger pushes along nu_j: towards m when squeezing.
            push = _dot(_sub(v[m], foot), nu[j])
            if push > 0 and "squeezing" in kinds:
                kind, direction = "squeezing", to_foot
            elif push < 0 and "stretching" in kinds:
                kind, direction = "stretching", (-to_foot[0], -to_foot[1])
            else:
                continue
            if not poly.in_cone(m, direction):
                continue
            gtype = 2 if reflex[m] else 4
            interval = None
            if gtype == 2 and kind == "squeezing":
                interval = (
                    _dot(to_foot, to_foot),
                    min(
                        _ray_distance2(a, v[m], v[m - 1]),
                        _ray_distance2(a, v[m], v[(m + 1) % n]),
                        _ray_distance2(b, v[m], v[m - 1]),
                        _ray_distance2(b, v[m], v[(m + 1) % n]),
                        _line_distance2(v[m - 1], a, b),
                        _line_distance2(v[(m + 1) % n], a, b),
                    ),
                )
            found.append(
                (
                    gtype,
                    kind,
                    (("vertex", m), ("edge", j)),
                    (v[m], foot),
                    _dot(to_foot, to_foot),
                    interval,
                )
            )
    # edge - edge
    for e in range(n):
        for f in range(e + 1, n):
            de, df = poly.d[e], poly.d[f]
            if _cross(de, df) != 0 or _cross(nu[e], nu[f]) != 0 or _dot(nu[e], nu[f]) >= 0:
                continue
            a = v[e]
            length2 = _dot(de, de)
            s_start = _dot(_sub(v[f], a), de) / length2
            s_stop = _dot(_sub(v[(f + 1) % n], a), de) / length2
            lo, hi = max(Fraction(0), min(s_start, s_stop)), min(Fraction(1), max(s_start, s_stop))
            if not lo < hi:
                continue
            side = _dot(_sub(v[f], a), nu[e])
            kind = "squeezing" if side > 0 else "stretching"
            if kind not in kinds:
                continue
            ends_e = [(a[0] + s * de[0], a[1] + s * de[1]) for s in (lo, hi)]
            ends_f = []
            for p in ends_e:
                t = _dot(_sub(p, v[f]), df) / _dot(df, df)
                ends_f.append((v[f][0] + t * df[0], v[f][1] + t * df[1]))
            found.append(
                (
                    3,
                    kind,
                    (("edge", e), ("edge", f)),
                    (frozenset(ends_e), frozenset(ends_f)),
                    _line_distance2(v[f], a, v[(e + 1) % n]),
                    None,
                )
            )
    return found


def _type1_interval(v: list[Point], n: int, m: int, k: int) -> tuple[Fraction, Fraction]:
    def rays_of(apex: int) -> list[tuple[Point, Point]]:
        return [(v[apex], v[apex - 1]), (v[apex], v[(apex + 1) % n])]

    candidates = []
    for endpoint in (v[k - 1], v[(k + 1) % n]):
        candidates += [_ray_distance2(endpoint, o, t) for o, t in rays_of(m)]
    for endpoint in (v[m - 1], v[(m + 1) % n]):
        candidates += [_ray_distance2(endpoint, o, t) for o, t in rays_of(k)]
    w = _sub(v[k], v[m])
    return (_dot(w, w), min(candidates))
