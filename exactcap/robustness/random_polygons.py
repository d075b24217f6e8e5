"""Hypothesis strategies for polygons in general position and on small grids.

Every strategy yields vertex lists (``(Fraction, Fraction)`` pairs) that
:class:`exactcap.Polygon` accepts, in either orientation (``orientation=``, see
:mod:`~exactcap.robustness.strategy_tools`); arguments are checked when the strategy is
built and a bad one raises :class:`hypothesis.errors.InvalidArgument`.

* :func:`star_polygons`: integer points sorted by angle about the origin, at least one in
  each open quadrant (so every angular gap is below a half-turn and the polygon is simple
  by construction, with no fallback shape), optionally divided by a common denominator.
* :func:`simple_polygons`: general simple polygons (spirals, C-shapes, combs: shapes with
  stretching grasps), untangled from random points by 2-opt moves.
* :func:`staircase_polygons`: x-monotone rectilinear polygons with a staircase above and
  below: strict type-1 grasps across the corridor, and every type-2 candidate exactly on a
  cone ray (a rectilinear edge's normal is a cone's bounding ray).
* :func:`notched_rectangles`: a rectangle with a Lambda-notch below and a V-notch above,
  the setting of the paper's type-1 and type-2 grasps.

Shrinking: each polygon is drawn from lists of small integers, which hypothesis shrinks
towards fewer vertices, coordinates nearer zero and the counter-clockwise orientation.
"""

from __future__ import annotations

import math
from collections.abc import Callable
from fractions import Fraction
from typing import Any, Literal

from hypothesis import strategies as st
from hypothesis.errors import InvalidArgument

from exactcap.robustness.strategy_tools import (
    Orientation,
    Vertices,
    angle_sorted,
    check_choice,
    check_int,
    check_orientation,
    check_places,
    distinct_grid_points,
    oriented,
    scaled,
    valid,
    without_straight_corners,
)

__all__ = ["notched_rectangles", "simple_polygons", "staircase_polygons", "star_polygons"]

Draw = Callable[[st.SearchStrategy[Any]], Any]
_QUADRANTS = ((1, 1), (-1, 1), (-1, -1), (1, -1))


def star_polygons(
    *,
    min_vertices: int = 3,
    max_vertices: int = 16,
    bound: int = 30,
    max_denominator: int = 1,
    orientation: Orientation = "any",
) -> st.SearchStrategy[Vertices]:
    """Simple star-shaped polygons with coordinates ``k / q``.

    ``|k| <= bound`` and ``1 <= q <= max_denominator``. Between ``min_vertices`` and
    ``max_vertices`` points are drawn, one in each open quadrant among them (three about
    the origin when ``max_vertices == 3``); fewer remain when some share a ray or line up,
    never fewer than three.
    """
    check_int("bound", bound, 2)
    check_int("min_vertices", min_vertices, 3, (2 * bound + 1) ** 2 - 1)
    check_int("max_vertices", max_vertices, min_vertices)
    check_int("max_denominator", max_denominator, 1)
    check_orientation(orientation)
    anchors = 4 if max_vertices >= 4 else 3
    extra = distinct_grid_points(bound, max(0, min_vertices - anchors), max_vertices - anchors)
    inner, half = st.integers(1, bound), st.integers(1, bound // 2)

    @st.composite
    def build(draw: Draw) -> Vertices:
        if anchors == 4:
            base = [(sx * draw(inner), sy * draw(inner)) for sx, sy in _QUADRANTS]
        else:  # a triangle with its centroid at the origin
            a, b, c, d = draw(half), draw(half), draw(half), draw(half)
            base = [(a, b), (-c, d), (c - a, -(b + d))]
        points = without_straight_corners(angle_sorted(base + draw(extra)))
        return scaled(points, draw(st.integers(1, max_denominator)))

    return oriented(build(), orientation)


def simple_polygons(
    *,
    min_vertices: int = 4,
    max_vertices: int = 10,
    bound: int = 12,
    orientation: Orientation = "any",
) -> st.SearchStrategy[Vertices]:
    """General simple polygons on the integer grid ``[-bound, bound]**2``.

    Random distinct points are joined in the drawn order, then 2-opt moves (reversing the
    path between two crossing edges, which shortens the tour) untangle them; examples that
    stay tangled after a bounded number of moves, or have degenerate corners, are filtered.
    """
    check_int("bound", bound, 2)
    check_int("min_vertices", min_vertices, 3, (2 * bound + 1) ** 2)
    check_int("max_vertices", max_vertices, min_vertices)
    check_orientation(orientation)
    grid_points = distinct_grid_points(bound, min_vertices, max_vertices)

    @st.composite
    def build(draw: Draw) -> Vertices:
        points = draw(grid_points)
        for _ in range(10 * len(points) ** 2):
            crossing = _first_crossing(points)
            if crossing is None:
                break
            i, j = crossing
            points[i + 1 : j + 1] = reversed(points[i + 1 : j + 1])
        return scaled(without_straight_corners(points), 1)

    return oriented(build().filter(valid), orientation)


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


def staircase_polygons(
    *, max_steps: int = 6, max_height: int = 6, orientation: Orientation = "any"
) -> st.SearchStrategy[Vertices]:
    """x-monotone rectilinear polygons: a staircase of integer heights above and below.

    Column ``k`` (of width 1 to 3) spans heights ``b_k < t_k`` within ``[0, max_height]``,
    and neighbouring columns overlap (``max(b_k, b_k+1) < min(t_k, t_k+1)``), so the
    polygon is simple. A concave corner below and one above, diagonally across the
    corridor, make strict type-1 grasps; every type-2 candidate is an exact tie. Shrinks
    towards a flat bottom (the bottom heights go to 0) and fewer, narrower steps.
    """
    check_int("max_steps", max_steps, 1)
    check_int("max_height", max_height, 1)
    check_orientation(orientation)

    @st.composite
    def build(draw: Draw) -> Vertices:
        widths = draw(st.lists(st.integers(1, 3), min_size=1, max_size=max_steps))
        bottoms = [draw(st.integers(0, max_height - 1))]
        tops = [draw(st.integers(bottoms[0] + 1, max_height))]
        for _ in widths[1:]:
            bottom = draw(st.integers(0, tops[-1] - 1))
            tops.append(draw(st.integers(max(bottoms[-1], bottom) + 1, max_height)))
            bottoms.append(bottom)
        below: list[tuple[int, int]] = []
        above: list[tuple[int, int]] = []
        x = 0
        for width, bottom, top in zip(widths, bottoms, tops, strict=True):
            below += [(x, bottom), (x + width, bottom)]
            above += [(x, top), (x + width, top)]
            x += width
        points = without_straight_corners(list(dict.fromkeys([*below, *reversed(above)])))
        return scaled(points, 1)

    return oriented(build().filter(valid), orientation)


Alignment = Literal["any", "independent", "mirrored", "cone-ray"]
ALIGNMENTS: tuple[Alignment, ...] = ("any", "independent", "mirrored", "cone-ray")


def notched_rectangles(
    *,
    width: int = 10,
    height: int = 6,
    max_denominator: int = 4,
    decimal_places: tuple[int, int] | None = None,
    alignment: Alignment = "any",
    orientation: Orientation = "any",
) -> st.SearchStrategy[Vertices]:
    """The rectangle ``[0, width] x [0, height]`` with a Lambda-notch below and a V-notch above.

    Each notch is a triangle cut into its edge. Coordinates are multiples of
    ``1 / max_denominator``, or, with ``decimal_places=(lo, hi)``, decimals with ``lo`` to
    ``hi`` digits after the point: the family where binary floats misjudge exact ties.
    ``alignment`` places the V-notch: ``"independent"`` anywhere; ``"mirrored"`` straight
    above the Lambda-notch (vertical squeeze directions, parallel notch sides);
    ``"cone-ray"`` with its apex exactly on a bounding ray of the Lambda apex's cone (the
    boundary case of a type-1 grasp, oblique, so float arithmetic must round); ``"any"``
    draws one of these. Counter-clockwise, the Lambda apex is vertex 2 and the V apex
    vertex 7 (vertices 8 and 3 when clockwise). Shrinks towards narrow notches near the
    left, shallow depths and fewer digits.
    """
    check_int("width", width, 2)
    check_int("height", height, 2)
    check_int("max_denominator", max_denominator, 1)
    places = check_places(decimal_places)
    check_choice("alignment", alignment, ALIGNMENTS)
    check_orientation(orientation)
    q_min = max_denominator if places is None else 10 ** places[0]
    if width * q_min < 3 or height * q_min < 4:
        raise InvalidArgument(
            f"a {width} x {height} rectangle on a grid of 1/{q_min} has no room for two "
            "notches (needs width * q >= 3 and height * q >= 4)"
        )

    @st.composite
    def build(draw: Draw) -> Vertices:
        q = max_denominator if places is None else 10 ** draw(st.integers(*places))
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

    return oriented(build().filter(valid), orientation)


def _on_cone_ray(
    draw: Draw, notch: tuple[int, int, int, int], w: int, h: int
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
