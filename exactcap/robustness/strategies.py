"""Hypothesis strategies that generate valid simple polygons with exact coordinates.

Requires hypothesis (``pip install '.[fuzz]'`` in exactcap's folder). Every strategy yields
vertex lists (lists of ``(Fraction, Fraction)`` pairs) that :class:`exactcap.Polygon`
accepts: at least three vertices, no repeated vertex, no straight or doubling-back corner,
no self-intersection. Arguments are validated eagerly, when the strategy is built.

Families:

* :func:`star_polygons`: integer points sorted by angle about the origin (every angular gap
  below a half-turn, so the polygon is simple and star-shaped), optionally divided by a
  common denominator. Generic positions, many concave vertices.
* :func:`notched_rectangles`: a rectangle with a Lambda-notch in its bottom edge and a
  V-notch in its top edge at random places and depths: the setting of the paper's type-1
  and type-2 grasps, with exact ties (feet at edge ends, directions on cone rays) common.
* :func:`simple_polygons`: general simple polygons (spirals, C-shapes, combs: shapes with
  stretching grasps), untangled from random points by 2-opt moves.
* :func:`staircase_polygons`: x-monotone rectilinear polygons on a small grid: many
  parallel edges (type 3), and feet exactly at edge ends.

Shrinking: each polygon is drawn from lists of small integers, which hypothesis shrinks
towards fewer vertices and coordinates nearer zero; a shrunk example keeps its family.
"""

from __future__ import annotations

import functools
import math
from collections.abc import Callable
from fractions import Fraction
from typing import Any, Literal

try:
    from hypothesis import strategies as st
except ImportError as error:  # pragma: no cover - exercised only without hypothesis
    raise ImportError(
        "exactcap.strategies needs hypothesis: pip install '.[fuzz]' in exactcap's folder"
    ) from error

__all__ = [
    "collinear_decimal_polygons",
    "cone_ray_polygons",
    "feet_at_edge_ends",
    "kettner_polygons",
    "near_degenerate_polygons",
    "notched_rectangles",
    "scaled_polygons",
    "simple_polygons",
    "staircase_polygons",
    "star_polygons",
]

Vertices = list[tuple[Fraction, Fraction]]


def _check_int(name: str, value: object, least: int) -> int:
    if isinstance(value, bool) or not isinstance(value, int):
        raise TypeError(f"{name} must be an int, not {type(value).__name__}")
    if value < least:
        raise ValueError(f"{name} must be at least {least}, got {value}")
    return value


def _half_plane(x: int, y: int) -> int:
    """0 for angles in [0, pi), 1 for [pi, 2 pi): the first key of an exact angular sort."""
    return 0 if (y > 0 or (y == 0 and x > 0)) else 1


def _angle_sorted(points: list[tuple[int, int]]) -> list[tuple[int, int]]:
    """Distinct nonzero points by angle about the origin, keeping the farthest of each ray.

    Exact: half-plane first, then the sign of the cross product within a half-plane.
    """
    best: dict[tuple[int, int], tuple[int, int]] = {}
    for x, y in points:
        if x == 0 and y == 0:
            continue
        divisor = math.gcd(x, y)
        ray = (x // divisor, y // divisor)
        kept = best.get(ray)
        if kept is None or x * x + y * y > kept[0] ** 2 + kept[1] ** 2:
            best[ray] = (x, y)

    def before(a: tuple[int, int], b: tuple[int, int]) -> int:
        halves = _half_plane(*a) - _half_plane(*b)
        if halves:
            return halves
        return -1 if a[0] * b[1] - a[1] * b[0] > 0 else 1

    return sorted(best.values(), key=functools.cmp_to_key(before))


def _without_straight_corners(points: list[tuple[int, int]]) -> list[tuple[int, int]]:
    """Drop vertices collinear with their neighbours until none is left (or < 3 remain)."""
    changed = True
    while changed and len(points) >= 3:
        changed = False
        for i in range(len(points)):
            (ax, ay), (bx, by), (cx, cy) = points[i - 1], points[i], points[(i + 1) % len(points)]
            if (bx - ax) * (cy - by) - (by - ay) * (cx - bx) == 0:
                del points[i]
                changed = True
                break
    return points


def _gaps_below_half_turn(points: list[tuple[int, int]]) -> bool:
    """Whether every consecutive pair (cyclically) turns counter-clockwise by less than pi."""
    return all(
        points[i - 1][0] * points[i][1] - points[i - 1][1] * points[i][0] > 0
        for i in range(len(points))
    )


def _scaled(points: list[tuple[int, int]], denominator: int) -> Vertices:
    return [(Fraction(x, denominator), Fraction(y, denominator)) for x, y in points]


def _distinct_grid_points(
    bound: int, min_size: int, max_size: int
) -> st.SearchStrategy[list[tuple[int, int]]]:
    """Lists of distinct integer points in ``[-bound, bound]**2`` (shrinking towards 0)."""
    coordinate = st.integers(-bound, bound)
    return st.lists(
        st.tuples(coordinate, coordinate), min_size=min_size, max_size=max_size, unique=True
    )


def star_polygons(
    *, min_vertices: int = 3, max_vertices: int = 16, bound: int = 30, max_denominator: int = 1
) -> st.SearchStrategy[Vertices]:
    """Simple star-shaped polygons with coordinates ``k / q``.

    ``|k| <= bound`` and ``1 <= q <= max_denominator``; between ``min_vertices`` and
    ``max_vertices`` points are drawn, fewer remain when some share a ray or line up.
    """
    _check_int("min_vertices", min_vertices, 3)
    _check_int("max_vertices", max_vertices, min_vertices)
    _check_int("bound", bound, 2)
    _check_int("max_denominator", max_denominator, 1)
    grid_points = _distinct_grid_points(bound, min_vertices, max_vertices)

    @st.composite
    def build(draw: Callable[[st.SearchStrategy[Any]], Any]) -> Vertices:
        raw = draw(grid_points)
        points = _without_straight_corners(_angle_sorted(raw))
        if len(points) < 3 or not _gaps_below_half_turn(points):
            # Fall back to a triangle around the origin so that the example is never lost.
            points = [(bound, 0), (-1, bound), (-1, -bound)]
        denominator = draw(st.integers(1, max_denominator))
        return _scaled(points, denominator)

    return build()


def _denominator(
    draw: Callable[[st.SearchStrategy[Any]], Any],
    max_denominator: int,
    decimal_places: tuple[int, int] | None,
) -> int:
    if decimal_places is not None:
        return int(10 ** draw(st.integers(decimal_places[0], decimal_places[1])))
    return max_denominator


def _check_places(decimal_places: tuple[int, int] | None) -> None:
    if decimal_places is None:
        return
    low, high = decimal_places
    _check_int("decimal_places[0]", low, 0)
    _check_int("decimal_places[1]", high, low)


Alignment = Literal["any", "independent", "mirrored", "cone-ray"]


def notched_rectangles(
    *,
    width: int = 10,
    height: int = 6,
    max_denominator: int = 4,
    decimal_places: tuple[int, int] | None = None,
    alignment: Alignment = "any",
) -> st.SearchStrategy[Vertices]:
    """The rectangle ``[0, width] x [0, height]`` with a Lambda-notch below and a V-notch above.

    Each notch is a triangle cut into its edge. Coordinates are multiples of
    ``1 / max_denominator``, or, with ``decimal_places=(lo, hi)``, decimals with ``lo`` to
    ``hi`` digits after the point: the family where binary floats misjudge exact ties.
    ``alignment`` places the V-notch: ``"independent"`` anywhere; ``"mirrored"`` straight
    above the Lambda-notch (vertical squeeze directions, parallel notch sides);
    ``"cone-ray"`` with its apex exactly on a bounding ray of the Lambda apex's cone (the
    boundary case of a type-1 grasp, oblique, so float arithmetic must round); ``"any"``
    draws one of these. All coordinates keep the requested number of digits. Shrinks
    towards narrow notches near the left, shallow depths and fewer digits.
    """
    _check_int("width", width, 2)
    _check_int("height", height, 2)
    _check_int("max_denominator", max_denominator, 1)
    _check_places(decimal_places)
    if alignment not in ("any", "independent", "mirrored", "cone-ray"):
        raise ValueError(f"unknown alignment {alignment!r}")

    @st.composite
    def build(draw: Callable[[st.SearchStrategy[Any]], Any]) -> Vertices:
        q = _denominator(draw, max_denominator, decimal_places)
        w, h = width * q, height * q
        x_steps = st.integers(1, w - 1)
        depth = st.integers(1, max(1, h // 2 - 1))

        def notch() -> tuple[int, int, int, int]:
            x0, x1 = sorted(draw(st.lists(x_steps, min_size=2, max_size=2, unique=True)))
            apex_x = draw(st.integers(x0 - (x1 - x0), x1 + (x1 - x0)))
            return x0, x1, apex_x, draw(depth)

        b0, b1, bax, bdepth = notch()
        mode = alignment
        if mode == "any":
            mode = draw(st.sampled_from(["independent", "mirrored", "cone-ray"]))
        top: list[tuple[Fraction, Fraction]]
        if mode == "cone-ray":
            apex = _on_cone_ray(draw, (b0, b1, bax, bdepth), w, h)
            if apex is None:
                return []  # filtered out below: this draw has no cone-ray apex
            spread = draw(st.integers(1, max(1, q // 2)))
            top = [
                (Fraction(apex[0] + spread), Fraction(h)),
                apex,
                (Fraction(apex[0] - spread), Fraction(h)),
            ]
        else:
            t0, t1, tax, tdepth = (b0, b1, bax, draw(depth)) if mode == "mirrored" else notch()
            top = [
                (Fraction(t1), Fraction(h)),
                (Fraction(tax), Fraction(h - tdepth)),
                (Fraction(t0), Fraction(h)),
            ]
        bottom = [(0, 0), (b0, 0), (bax, bdepth), (b1, 0), (w, 0), (w, h)]
        points = (
            [(Fraction(x), Fraction(y)) for x, y in bottom] + top + [(Fraction(0), Fraction(h))]
        )
        return [(x / q, y / q) for x, y in points]

    return build().filter(_valid)


def _on_cone_ray(
    draw: Callable[[st.SearchStrategy[Any]], Any],
    notch: tuple[int, int, int, int],
    w: int,
    h: int,
) -> tuple[Fraction, Fraction] | None:
    """An integer point (in grid units) ``m + k nu``: on a bounding ray of the apex's cone.

    ``nu`` is an inward normal of one of the Lambda apex's edges, reduced to its primitive
    integer direction so that small ``k`` stay inside the rectangle and on the grid.
    """
    b0, b1, apex_x, depth = notch
    left = draw(st.booleans())
    nu = (-depth, apex_x - b0) if left else (depth, b1 - apex_x)  # inward normals of m's edges
    divisor = math.gcd(*nu) or 1
    step = (nu[0] // divisor, nu[1] // divisor)
    k = draw(st.integers(1, 40))
    while k > 0:
        x, y = apex_x + k * step[0], depth + k * step[1]
        if depth < y < h - 1 and 1 < x < w - 1:
            return Fraction(x), Fraction(y)
        k -= 1
    return None  # no grid point of the ray fits below the top edge


def cone_ray_polygons(
    *, decimal_places: tuple[int, int] = (1, 3), offset: str = "either"
) -> st.SearchStrategy[Vertices]:
    """A concave vertex exactly on (or one ulp off) a bounding ray of another's cone.

    :func:`notched_rectangles` with ``alignment="cone-ray"``: the V apex ``n`` lies on a
    bounding ray of the Lambda apex ``m``'s cone, so ``n - m`` is the boundary case of a
    type-1 grasp. With ``offset="ulp"`` the V apex's x-coordinate is moved to the next
    double up or down (exactly that double), so one ulp decides the exact answer;
    ``"exact"`` keeps the tie and ``"either"`` draws. Shrinks like
    :func:`notched_rectangles`, and towards the exact tie.
    """
    _check_places(decimal_places)
    if offset not in ("exact", "ulp", "either"):
        raise ValueError(f"offset must be 'exact', 'ulp' or 'either', not {offset!r}")
    base = notched_rectangles(decimal_places=decimal_places, alignment="cone-ray")

    @st.composite
    def build(draw: Callable[[st.SearchStrategy[Any]], Any]) -> Vertices:
        vertices: Vertices = draw(base)
        mode = draw(st.sampled_from(["exact", "ulp"])) if offset == "either" else offset
        if mode == "ulp":
            direction = draw(st.sampled_from([math.inf, -math.inf]))
            vertices = [*vertices[:7], _off_the_ray(vertices, direction), *vertices[8:]]
        return vertices

    return build().filter(_valid)


def _off_the_ray(vertices: Vertices, direction: float) -> tuple[Fraction, Fraction]:
    """The V apex (vertex 7) moved by one ulp across the Lambda apex's (vertex 2) cone ray.

    Moving x leaves a horizontal ray's cross product unchanged, so y moves instead there.
    """
    (x, y), m = vertices[7], vertices[2]
    edges = ((vertices[1], m), (m, vertices[3]))

    def on_a_ray(px: Fraction, py: Fraction) -> bool:
        # cross(nu, p - m) with nu = (-(b.y - a.y), b.x - a.x), the inward normal of a -> b
        return any(
            -(b[1] - a[1]) * (py - m[1]) - (b[0] - a[0]) * (px - m[0]) == 0 for a, b in edges
        )

    moved_x = (Fraction(math.nextafter(float(x), direction)), y)
    if not on_a_ray(*moved_x):
        return moved_x
    return (x, Fraction(math.nextafter(float(y), direction)))


def feet_at_edge_ends(*, decimal_places: tuple[int, int] = (1, 2)) -> st.SearchStrategy[Vertices]:
    """A concave vertex whose perpendicular foot falls exactly on an end of another edge.

    A Lambda-notch of apex ``m`` in the bottom of ``[0, 10] x [0, 6]``, and a roof vertex
    ``E = (e, 6)`` whose next roof edge runs from ``F = E + s * perp(E - m)`` to ``E``: the
    foot of ``m`` on that edge is ``E`` itself, the boundary case of type 2. Decimals with
    ``decimal_places`` digits. Shrinks towards fewer digits and a small roof kink.
    """
    _check_places(decimal_places)

    @st.composite
    def build(draw: Callable[[st.SearchStrategy[Any]], Any]) -> Vertices:
        q = 10 ** draw(st.integers(*decimal_places))
        w, h = 10 * q, 6 * q
        b0 = draw(st.integers(q, 4 * q))
        apex_x, depth = b0 + draw(st.integers(1, q)), draw(st.integers(1, max(1, q)))
        b1 = 2 * apex_x - b0
        e = draw(st.integers(2 * q, 8 * q).filter(lambda v: v != apex_x))
        p, r = e - apex_x, h - depth  # E - m
        s = Fraction(draw(st.integers(1, 8)), 8 * max(abs(p), r))
        far = (e + s * r * 2 * q, h - s * p * 2 * q)  # F = E + s' (r, -p), to the right of E
        vertices = [
            (0, 0), (b0, 0), (apex_x, depth), (b1, 0), (w, 0), (w, h), far, (e, h), (0, h),
        ]  # fmt: skip
        return [(Fraction(x) / q, Fraction(y) / q) for x, y in vertices]

    return build().filter(_valid)


def collinear_decimal_polygons(
    *, decimal_places: tuple[int, int] = (1, 2)
) -> st.SearchStrategy[Vertices]:
    """Exact collinearity in decimal coordinates, which binary floats do not see.

    In ``[0, 10] x [0, 6]`` with a Lambda-notch below and a V-notch above, one of two
    constructions (drawn): the V-notch's right side exactly antiparallel to the Lambda's
    left side (``-lambda`` times its direction), so the two can hold an exact type-3
    family that floats see as not quite parallel; or the Lambda apex exactly on the line
    of a V-notch side, like the decimal triple (0, 0), (0.7, 0.4), (2.1, 1.2). Note that a
    vertex on an edge's line always has its foot outside that edge, so the second kind
    never decides a grasp; it exercises orientation tests. Shrinks towards fewer digits.
    """
    _check_places(decimal_places)

    @st.composite
    def build(draw: Callable[[st.SearchStrategy[Any]], Any]) -> Vertices:
        q = 10 ** draw(st.integers(*decimal_places))
        w, h = 10 * q, 6 * q
        b0 = draw(st.integers(q, 4 * q))
        apex_x, depth = b0 + draw(st.integers(1, 2 * q)), draw(st.integers(1, 2 * q))
        b1 = apex_x + draw(st.integers(1, 2 * q))
        top: list[tuple[Fraction, int]]
        if draw(st.booleans()):
            # V apex a, right corner (t1, h) with (a - (t1, h)) = -lam (m - (b0, 0)).
            lam = Fraction(draw(st.integers(1, 10)), 10)
            v_depth = lam * depth
            tax = Fraction(draw(st.integers(apex_x - q, apex_x + 3 * q)))
            t1 = tax + lam * (apex_x - b0)
            t0 = tax - draw(st.integers(1, 2 * q))
            top = [(t1, h), (tax, h), (t0, h)]
            v_apex = (tax, h - v_depth)
        else:
            t0 = Fraction(draw(st.integers(q, 9 * q)))
            lam = Fraction(draw(st.integers(1, 9)), 10)  # V apex on [(t0, h), m]
            v_apex = (t0 + lam * (apex_x - t0), h + lam * (depth - h))
            t1 = t0 + draw(st.integers(1, 2 * q)) * (1 if v_apex[0] >= t0 else -1)
            right, left = max(t0, t1), min(t0, t1)
            top = [(right, h), (v_apex[0], h), (left, h)]
        vertices = [
            (0, 0), (b0, 0), (apex_x, depth), (b1, 0), (w, 0), (w, h),
            top[0], v_apex, top[2], (0, h),
        ]  # fmt: skip
        return [(Fraction(x) / q, Fraction(y) / q) for x, y in vertices]

    return build().filter(_valid)


def kettner_polygons() -> st.SearchStrategy[Vertices]:
    """Kettner et al.'s classroom example as a polygon: a nearly straight vertex.

    ``p = (0.5 + i u, 0.5 + j u)`` with ``u = 2**-53`` (one ulp of 0.5) and ``0 <= i, j < 256``,
    then ``q = (12, 12)`` and ``r = (24, 24)``, closed by ``(0, 30)`` and ``(-5, 5)``. The turn at
    ``q`` is ``orientation(p, q, r)``, which floats get wrong on much of that grid. Every
    coordinate is a double, so the twin sees the exact input. Exactly collinear choices
    (a straight vertex) are filtered. A nearly straight vertex has a nearly degenerate
    cone, so it takes part in no strict grasp: this family tests orientation and turn
    decisions (``exactcap check`` reports their flips), not grasp lists. Shrinks towards
    ``i = j = 0``.
    """

    @st.composite
    def build(draw: Callable[[st.SearchStrategy[Any]], Any]) -> Vertices:
        i, j = draw(st.integers(0, 255)), draw(st.integers(0, 255))
        ulp = Fraction(1, 2**53)
        p = (Fraction(1, 2) + i * ulp, Fraction(1, 2) + j * ulp)
        rest = [(12, 12), (24, 24), (0, 30), (-5, 5)]
        return [p, *((Fraction(x), Fraction(y)) for x, y in rest)]

    return build().filter(_valid)


def scaled_polygons(
    base: st.SearchStrategy[Vertices] | None = None,
    *,
    min_exponent: int = -330,
    max_exponent: int = 330,
    radix: int = 10,
) -> st.SearchStrategy[Vertices]:
    """Polygons from ``base`` (default :func:`star_polygons`) scaled by ``radix**k``.

    With ``k`` up to a few hundred the coordinates, and more so their products, leave the
    range of doubles: overflow to infinity, underflow to zero and subnormals. Exact
    arithmetic is unaffected (results scale by ``radix**k`` and ``radix**2k``). Shrinks
    towards ``k = 0`` and the base strategy's own shrinking.
    """
    if min_exponent > max_exponent:
        raise ValueError("min_exponent must not exceed max_exponent")
    _check_int("radix", radix, 2)
    source = star_polygons(max_vertices=10) if base is None else base

    @st.composite
    def build(draw: Callable[[st.SearchStrategy[Any]], Any]) -> Vertices:
        vertices = draw(source)
        factor = Fraction(radix) ** draw(st.integers(min_exponent, max_exponent))
        return [(x * factor, y * factor) for x, y in vertices]

    return build()


def near_degenerate_polygons() -> st.SearchStrategy[Vertices]:
    """Any of the near-degenerate families above, with decimal coordinates where they apply."""
    return st.one_of(
        notched_rectangles(decimal_places=(1, 3)),
        cone_ray_polygons(),
        feet_at_edge_ends(),
        collinear_decimal_polygons(),
        kettner_polygons(),
        scaled_polygons(),
    )


def staircase_polygons(*, max_steps: int = 6, max_height: int = 6) -> st.SearchStrategy[Vertices]:
    """x-monotone rectilinear polygons: a flat bottom and a staircase of integer heights."""
    _check_int("max_steps", max_steps, 1)
    _check_int("max_height", max_height, 1)

    @st.composite
    def build(draw: Callable[[st.SearchStrategy[Any]], Any]) -> Vertices:
        widths = draw(st.lists(st.integers(1, 3), min_size=1, max_size=max_steps))
        heights = draw(
            st.lists(st.integers(1, max_height), min_size=len(widths), max_size=len(widths))
        )
        top: list[tuple[int, int]] = []
        x = 0
        for w, h in zip(widths, heights, strict=True):
            top += [(x, h), (x + w, h)]
            x += w
        points = [(0, 0), (x, 0), *reversed(top)]
        points = _without_straight_corners(list(dict.fromkeys(points)))
        return _scaled(points, 1)

    return build().filter(_valid)


def simple_polygons(
    *, min_vertices: int = 4, max_vertices: int = 10, bound: int = 12
) -> st.SearchStrategy[Vertices]:
    """General simple polygons on the integer grid ``[-bound, bound]**2``.

    Random distinct points are joined in the drawn order, then 2-opt moves (reversing the
    path between two crossing edges, which shortens the tour) untangle them; examples that
    stay tangled after a bounded number of moves, or have degenerate corners, are filtered.
    """
    _check_int("min_vertices", min_vertices, 3)
    _check_int("max_vertices", max_vertices, min_vertices)
    _check_int("bound", bound, 2)
    grid_points = _distinct_grid_points(bound, min_vertices, max_vertices)

    @st.composite
    def build(draw: Callable[[st.SearchStrategy[Any]], Any]) -> Vertices:
        points = draw(grid_points)
        for _ in range(10 * len(points) ** 2):
            crossing = _first_crossing(points)
            if crossing is None:
                break
            i, j = crossing
            points[i + 1 : j + 1] = reversed(points[i + 1 : j + 1])
        return _scaled(_without_straight_corners(points), 1)

    return build().filter(_valid)


def _first_crossing(points: list[tuple[int, int]]) -> tuple[int, int] | None:
    """The first pair ``i < j`` of non-adjacent edges of the closed path that meet."""
    n = len(points)

    def orient(a: tuple[int, int], b: tuple[int, int], c: tuple[int, int]) -> int:
        value = (b[0] - a[0]) * (c[1] - a[1]) - (b[1] - a[1]) * (c[0] - a[0])
        return (value > 0) - (value < 0)

    def on(a: tuple[int, int], b: tuple[int, int], c: tuple[int, int]) -> bool:
        return min(a[0], b[0]) <= c[0] <= max(a[0], b[0]) and min(a[1], b[1]) <= c[1] <= max(
            a[1], b[1]
        )

    for i in range(n):
        for j in range(i + 2, n):
            if i == 0 and j == n - 1:
                continue
            a, b, c, d = points[i], points[i + 1], points[j], points[(j + 1) % n]
            o1, o2, o3, o4 = orient(a, b, c), orient(a, b, d), orient(c, d, a), orient(c, d, b)
            if (o1 * o2 < 0 and o3 * o4 < 0) or any(
                o == 0 and on(p, q, r)
                for o, p, q, r in ((o1, a, b, c), (o2, a, b, d), (o3, c, d, a), (o4, c, d, b))
            ):
                return i, j
    return None


def _valid(vertices: Vertices) -> bool:
    from exactcap.errors import PolygonError
    from exactcap.geometry.polygon import Polygon

    try:
        Polygon(vertices)
    except PolygonError:
        return False
    return True
