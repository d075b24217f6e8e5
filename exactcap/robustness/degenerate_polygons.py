"""Hypothesis strategies for near-degenerate polygons: where float code meets exact ties.

Each family plants one boundary case of the algorithm (a direction on a cone ray, a foot
at an edge's end, exact collinearity in decimals, a nearly straight vertex, coordinates
beyond the double range), in either orientation (``orientation=``; the indices below are
those of the counter-clockwise draw, see :mod:`~exactcap.robustness.strategy_tools` for
the clockwise ones). Arguments are checked when the strategy is built; a bad one raises
:class:`hypothesis.errors.InvalidArgument`.
"""

from __future__ import annotations

import math
from collections.abc import Callable
from fractions import Fraction
from typing import Any

from hypothesis import strategies as st
from hypothesis.errors import InvalidArgument

from exactcap.robustness.random_polygons import notched_rectangles, star_polygons
from exactcap.robustness.strategy_tools import (
    Orientation,
    Vertices,
    check_choice,
    check_int,
    check_orientation,
    check_places,
    oriented,
    valid,
)

__all__ = [
    "collinear_decimal_polygons",
    "cone_ray_polygons",
    "feet_at_edge_ends",
    "kettner_polygons",
    "near_degenerate_polygons",
    "scaled_polygons",
]

Draw = Callable[[st.SearchStrategy[Any]], Any]
#: Scaled coordinates stay well inside exactcap's 4096-bit limit per coordinate.
MAX_SCALE_BITS = 3000


def cone_ray_polygons(
    *,
    decimal_places: tuple[int, int] = (1, 3),
    offset: str = "either",
    orientation: Orientation = "any",
) -> st.SearchStrategy[Vertices]:
    """A concave vertex exactly on (or one ulp off) a bounding ray of another's cone.

    :func:`~exactcap.robustness.random_polygons.notched_rectangles` with
    ``alignment="cone-ray"``: the V apex ``n`` (vertex 7) lies on a bounding ray of the
    Lambda apex ``m``'s (vertex 2) cone, so ``n - m`` is the boundary case of a type-1
    grasp. With ``offset="ulp"`` the V apex's x-coordinate is moved to the next double up
    or down (exactly that double), so one ulp decides the exact answer; ``"exact"`` keeps
    the tie and ``"either"`` draws. Shrinks like the notched rectangles, and towards the
    exact tie.
    """
    check_places(decimal_places)
    check_choice("offset", offset, ("exact", "ulp", "either"))
    check_orientation(orientation)
    base = notched_rectangles(
        decimal_places=decimal_places, alignment="cone-ray", orientation="counterclockwise"
    )

    @st.composite
    def build(draw: Draw) -> Vertices:
        vertices: Vertices = draw(base)
        mode = draw(st.sampled_from(["exact", "ulp"])) if offset == "either" else offset
        if mode == "ulp":
            direction = draw(st.sampled_from([math.inf, -math.inf]))
            vertices = [*vertices[:7], _off_the_ray(vertices, direction), *vertices[8:]]
        return vertices

    return oriented(build().filter(valid), orientation)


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


def feet_at_edge_ends(
    *, decimal_places: tuple[int, int] = (1, 2), orientation: Orientation = "any"
) -> st.SearchStrategy[Vertices]:
    """A concave vertex whose perpendicular foot falls exactly on an end of another edge.

    A Lambda-notch of apex ``m`` (vertex 2) in the bottom of ``[0, 10] x [0, 6]``, and a
    roof vertex ``E = (e, 6)`` whose next roof edge (edge 6) runs from
    ``F = E + s * perp(E - m)`` to ``E``: the foot of ``m`` on that edge is ``E`` itself,
    the boundary case of type 2. Decimals with ``decimal_places`` digits. Shrinks towards
    fewer digits and a small roof kink.
    """
    places = check_places(decimal_places)
    assert places is not None
    check_orientation(orientation)

    @st.composite
    def build(draw: Draw) -> Vertices:
        q = 10 ** draw(st.integers(*places))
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

    return oriented(build().filter(valid), orientation)


def collinear_decimal_polygons(
    *, decimal_places: tuple[int, int] = (1, 2), orientation: Orientation = "any"
) -> st.SearchStrategy[Vertices]:
    """Exact collinearity in decimal coordinates, which binary floats do not see.

    In ``[0, 10] x [0, 6]`` with a Lambda-notch below and a V-notch above, one of two
    constructions (drawn): the V-notch's right side (edge 6) exactly antiparallel to the
    Lambda's left side (edge 1, ``-lambda`` times its direction), so the two can hold an
    exact type-3 family that floats see as not quite parallel; or the Lambda apex (vertex
    2) exactly on the line of a V-notch side (edge 6 or 7), like the decimal triple
    (0, 0), (0.7, 0.4), (2.1, 1.2). Note that a vertex on an edge's line always has its
    foot outside that edge, so the second kind never decides a grasp; it exercises
    orientation tests. Shrinks towards fewer digits.
    """
    places = check_places(decimal_places)
    assert places is not None
    check_orientation(orientation)

    @st.composite
    def build(draw: Draw) -> Vertices:
        q = 10 ** draw(st.integers(*places))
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

    return oriented(build().filter(valid), orientation)


def kettner_polygons(*, orientation: Orientation = "any") -> st.SearchStrategy[Vertices]:
    """Kettner et al.'s classroom example as a polygon: a nearly straight vertex.

    ``p = (0.5 + i u, 0.5 + j u)`` with ``u = 2**-53`` (one ulp of 0.5) and ``0 <= i, j < 256``,
    then ``q = (12, 12)`` and ``r = (24, 24)``, closed by ``(0, 30)`` and ``(-5, 5)``. The turn at
    ``q`` (vertex 1) is ``orientation(p, q, r)``, which floats get wrong on much of that grid.
    Every coordinate is a double, so the twin sees the exact input. Exactly collinear
    choices (a straight vertex) are filtered. A nearly straight vertex has a nearly
    degenerate cone, so it takes part in no strict grasp: this family tests orientation and
    turn decisions (``exactcap check`` reports their flips), never grasp lists, and is
    therefore not one of the fuzzing families nor part of :func:`near_degenerate_polygons`.
    Shrinks towards ``i = j = 0``.
    """
    check_orientation(orientation)

    @st.composite
    def build(draw: Draw) -> Vertices:
        i, j = draw(st.integers(0, 255)), draw(st.integers(0, 255))
        ulp = Fraction(1, 2**53)
        p = (Fraction(1, 2) + i * ulp, Fraction(1, 2) + j * ulp)
        rest = [(12, 12), (24, 24), (0, 30), (-5, 5)]
        return [p, *((Fraction(x), Fraction(y)) for x, y in rest)]

    return oriented(build().filter(valid), orientation)


def scaled_polygons(
    base: st.SearchStrategy[Vertices] | None = None,
    *,
    min_exponent: int = -330,
    max_exponent: int = 330,
    radix: int = 10,
    orientation: Orientation = "any",
) -> st.SearchStrategy[Vertices]:
    """Polygons from ``base`` (default :func:`star_polygons`) scaled by ``radix**k``.

    With ``k`` up to a few hundred the coordinates, and more so their products, leave the
    range of doubles: overflow to infinity, underflow to zero and subnormals. Exact
    arithmetic is unaffected (results scale by ``radix**k`` and ``radix**2k``). Shrinks
    towards ``k = 0`` and the base strategy's own shrinking.
    """
    if base is not None and not isinstance(base, st.SearchStrategy):
        raise InvalidArgument(f"base must be a hypothesis strategy, not {type(base).__name__}")
    check_int("min_exponent", min_exponent, -(10**4))
    check_int("max_exponent", max_exponent, min_exponent, 10**4)
    check_int("radix", radix, 2)
    check_orientation(orientation)
    if max(abs(min_exponent), abs(max_exponent)) * math.log2(radix) > MAX_SCALE_BITS:
        raise InvalidArgument(
            f"radix**k with |k| up to {max(abs(min_exponent), abs(max_exponent))} has more "
            f"than {MAX_SCALE_BITS} bits: beyond exactcap's coordinate limit"
        )
    source = base
    if source is None:
        source = star_polygons(max_vertices=10, orientation="counterclockwise")

    @st.composite
    def build(draw: Draw) -> Vertices:
        vertices = draw(source)
        factor = Fraction(radix) ** draw(st.integers(min_exponent, max_exponent))
        return [(x * factor, y * factor) for x, y in vertices]

    return oriented(build(), orientation)


def near_degenerate_polygons(*, orientation: Orientation = "any") -> st.SearchStrategy[Vertices]:
    """Any of the near-degenerate families that can decide a grasp, decimals where they apply.

    Decimal notched rectangles, cone rays, feet at edge ends, decimal collinearity and
    scaled polygons, in equal parts. :func:`kettner_polygons` is left out: its nearly
    straight vertex never takes part in a strict grasp.
    """
    check_orientation(orientation)
    return st.one_of(
        notched_rectangles(decimal_places=(1, 3), orientation=orientation),
        cone_ray_polygons(orientation=orientation),
        feet_at_edge_ends(orientation=orientation),
        collinear_decimal_polygons(orientation=orientation),
        scaled_polygons(orientation=orientation),
    )
