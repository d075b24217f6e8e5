"""The glyph loader: every vertex exactly on the true outline, every polygon simple.

The true outline is read independently of :mod:`exactcap.glyphs`: through fontTools' pen
protocol, whose ``qCurveTo`` decomposition (implied on-curve midpoints) is fontTools' own.
A vertex is on the outline when it lies on one of the outline's straight segments, or when
some parameter ``t`` in ``[0, 1]`` puts a quadratic arc exactly on it; ``t`` is solved for
exactly with sympy, so an approximated vertex (say, rounded to integers) fails.
"""

from __future__ import annotations

import json
from fractions import Fraction
from pathlib import Path
from typing import Any

import pytest
import shapely
import sympy
from fontTools.pens.basePen import decomposeQuadraticSegment
from fontTools.pens.recordingPen import RecordingPen
from fontTools.ttLib import TTFont

from exactcap import Polygon
from exactcap.errors import InputError
from exactcap.glyphs import (
    GALLERY,
    Outline,
    dejavu_sans_path,
    glyph_polygon,
    outline_polygon,
    write_gallery,
)
from exactcap.inputs.polygon_files import load_polygon
from tests.helpers import ROOT

EXAMPLES = ROOT / "examples" / "glyphs"
Point = tuple[Fraction, Fraction]
Segment = tuple[Point, ...]


def true_outline(character: str) -> list[list[Segment]]:
    """Each contour of the glyph as lines (P0, P1) and quadratic arcs (P0, P1, P2)."""
    font = TTFont(str(dejavu_sans_path()))
    name = font.getBestCmap()[ord(character)]
    pen = RecordingPen()
    font.getGlyphSet()[name].draw(pen)
    contours: list[list[Segment]] = []
    current: Point | None = None
    start: Point | None = None

    def exact(p: tuple[Any, Any]) -> Point:
        return (Fraction(p[0]), Fraction(p[1]))

    for operator, arguments in pen.value:
        if operator == "moveTo":
            contours.append([])
            current = start = exact(arguments[0])
        elif operator == "lineTo":
            assert current is not None
            point = exact(arguments[0])
            contours[-1].append((current, point))
            current = point
        elif operator == "qCurveTo":
            assert current is not None
            points = list(arguments)
            if points[-1] is None:  # a closed contour of control points only
                points = points[:-1]
            for control, end in decomposeQuadraticSegment(points):
                contours[-1].append((current, exact(control), exact(end)))
                current = exact(end)
        elif operator in ("closePath", "endPath"):
            assert current is not None and start is not None
            if current != start:
                contours[-1].append((current, start))
    return contours


def on_line(point: Point, a: Point, b: Point) -> bool:
    cross = (b[0] - a[0]) * (point[1] - a[1]) - (b[1] - a[1]) * (point[0] - a[0])
    dot = (point[0] - a[0]) * (b[0] - a[0]) + (point[1] - a[1]) * (b[1] - a[1])
    length2 = (b[0] - a[0]) ** 2 + (b[1] - a[1]) ** 2
    return cross == 0 and 0 <= dot <= length2


def on_arc(point: Point, p0: Point, p1: Point, p2: Point) -> bool:
    t = sympy.Symbol("t")

    def coordinate(axis: int) -> sympy.Expr:
        values = [sympy.Rational(p[axis].numerator, p[axis].denominator) for p in (p0, p1, p2)]
        return (1 - t) ** 2 * values[0] + 2 * t * (1 - t) * values[1] + t**2 * values[2]

    target = [sympy.Rational(c.numerator, c.denominator) for c in point]
    equations = [sympy.expand(coordinate(axis) - target[axis]) for axis in (0, 1)]
    for equation in equations:  # solve the non-constant one, check both
        if equation.free_symbols:
            for root in sympy.solve(equation, t):
                if (
                    root.is_real
                    and 0 <= root <= 1
                    and all(sympy.simplify(e.subs(t, root)) == 0 for e in equations)
                ):
                    return True
            return False
    return all(e == 0 for e in equations)


def on_outline(point: Point, contour: list[Segment]) -> bool:
    box_hits = [
        s
        for s in contour
        if min(p[0] for p in s) <= point[0] <= max(p[0] for p in s)
        and min(p[1] for p in s) <= point[1] <= max(p[1] for p in s)
    ]  # fmt: skip  (an arc lies in its control points' box)
    return any(
        on_line(point, *s) if len(s) == 2 else on_arc(point, *s)  # type: ignore[arg-type]
        for s in box_hits
    )


@pytest.mark.parametrize("character", list(GALLERY))
def test_every_vertex_is_exactly_on_the_outer_contour(character: str) -> None:
    polygon = load_polygon(EXAMPLES / f"glyph-{character}.json")
    contours = true_outline(character)
    # the outer contour: the one every vertex lies on (holes and dots are elsewhere)
    hits = [c for c in contours if all(on_outline(v, c) for v in polygon.vertices[:3])]
    assert len(hits) == 1
    missing = [v for v in polygon.vertices if not on_outline(v, hits[0])]
    assert missing == []


def test_a_rounded_vertex_is_caught() -> None:
    """The exactness check is not vacuous: a curve vertex moved to integers is off the outline."""
    polygon = load_polygon(EXAMPLES / "glyph-3.json")
    contour = true_outline("3")[0]
    curved = next(v for v in polygon.vertices if v[0].denominator > 1)
    assert on_outline(curved, contour)
    assert not on_outline((Fraction(round(curved[0])), curved[1]), contour)


@pytest.mark.parametrize("character", list(GALLERY))
def test_every_bundled_glyph_is_simple_and_strictly_non_degenerate(character: str) -> None:
    document = json.loads((EXAMPLES / f"glyph-{character}.json").read_text())
    polygon = load_polygon(EXAMPLES / f"glyph-{character}.json")  # exact validation
    vertices = polygon.vertices
    assert len(set(vertices)) == len(vertices) == len(document["vertices"])
    for i in range(len(vertices)):
        a, b, c = vertices[i - 1], vertices[i], vertices[(i + 1) % len(vertices)]
        assert (b[0] - a[0]) * (c[1] - b[1]) - (b[1] - a[1]) * (c[0] - b[0]) != 0
    # an independent simplicity check: glyph coordinates are small dyadic rationals, so the
    # doubles are the exact values and shapely's robust predicates decide exactly
    doubles = [(float(x), float(y)) for x, y in vertices]
    assert all(
        Fraction(d[0]) == v[0] and Fraction(d[1]) == v[1]
        for d, v in zip(doubles, vertices, strict=True)
    )
    ring = shapely.geometry.LinearRing(doubles)
    assert ring.is_simple and shapely.geometry.Polygon(ring).is_valid


def shoelace(contour: list[Segment]) -> Fraction:
    points = [s[0] for s in contour]
    return sum(
        (a[0] * b[1] - b[0] * a[1] for a, b in zip(points, points[1:] + points[:1], strict=True)),
        Fraction(0),
    )


def test_the_outer_contour_is_kept_and_holes_are_dropped() -> None:
    # "O" is an outer contour and a hole: every vertex is on the outer one, none on the hole
    polygon = glyph_polygon("O")
    outer, hole = sorted(true_outline("O"), key=lambda c: -abs(shoelace(c)))
    assert all(on_outline(v, outer) for v in polygon.vertices)
    assert not any(on_outline(v, hole) for v in polygon.vertices)


def test_bundled_gallery_is_reproduced_by_the_rule(tmp_path: Path) -> None:
    written = write_gallery(tmp_path, GALLERY)
    assert [p.name for p in written] == [f"glyph-{c}.json" for c in GALLERY]
    for path in written:
        assert path.read_bytes() == (EXAMPLES / path.name).read_bytes(), path.name


def test_missing_glyphs_are_clear_errors() -> None:
    with pytest.raises(InputError, match="no glyph"):
        glyph_polygon("\u6f22")  # a CJK ideograph: DejaVu Sans has none
    with pytest.raises(InputError, match="no simple contour"):
        glyph_polygon(" ")


def test_glyph_polygons_are_polygons() -> None:
    assert isinstance(glyph_polygon("L"), Polygon)
    assert glyph_polygon("L").name == "DejaVu Sans 'L'"


def test_sampling_is_refined_until_the_chords_stop_crossing() -> None:
    """Arc y = 200 t (1 - t) over x = 100 t, closed by two lines through (62.5, 45).

    (62.5, 45) is under the arc (46.875 there) but above the chord between the arc's
    points at t = 1/2 and 3/4 (43.75 there): at s = 4 the closing line crosses that chord,
    at s = 8 the arc's point (62.5, 46.875) is directly above it and the polygon is simple.
    """
    f = Fraction
    apex, inner = (f(62.5), f(45)), [(f(0), f(0)), (f(50), f(100)), (f(100), f(0))]
    outline = Outline(((inner[0], inner[1], inner[2]), (inner[2], apex), (apex, inner[0])))
    polygon = outline_polygon(outline, name="crescent")
    assert (f(62.5), f(46.875)) in polygon.vertices  # t = 5/8: sampled at s = 8
    assert len(polygon) == 10  # the two ends, the 7 arc points of s = 8, the apex
    # (56.25, 49) is above the chords of s = 4 and 8 there (46.875, 48.4375) and under the
    # arc (49.21875, its point at t = 9/16): s = 16 is needed
    tighter = Outline(((inner[0], inner[1], inner[2]), (inner[2], (f(56.25), f(49))),
                       ((f(56.25), f(49)), inner[0])))  # fmt: skip
    assert len(outline_polygon(tighter)) == 18
    crossing = Outline(((inner[0], inner[1], inner[2]), (inner[2], (f(50), f(60))),
                        ((f(50), f(60)), inner[0])))  # fmt: skip
    with pytest.raises(InputError, match="gives no simple polygon"):
        outline_polygon(crossing)  # (50, 60) is above the arc itself: never simple
