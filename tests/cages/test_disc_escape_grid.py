"""Independent validation of the disc capture brackets by a grid escape search (slow).

``tests/disc_escape_grid.py`` shares no code with exactcap's disc, bracket or sweep code:
its free grid points keep the disc centre more than ``r`` from the polygon, exactly, and
every escape it finds is real. So for each disc grasp: none found just below the bracket's
``lower`` (from grid points next to the grasp's fingers) and one found not far above its
``upper`` is independent evidence for the bracket (``exactcap.cages.disc_capture``).
"""

from __future__ import annotations

from fractions import Fraction

import pytest

from exactcap import Polygon
from exactcap.cages.disc_capture import disc_captures
from exactcap.discs.grasps import analyse_disc
from tests.cages.test_disc_capture import STAR10, STAR12, check_brackets
from tests.disc_escape_grid import DiscEscapeGrid
from tests.helpers import NOTCHED_RECTANGLE, ROOT, as_fractions

pytestmark = pytest.mark.slow


def _grid_check(vertices, radius: Fraction, spacing: Fraction, above: float) -> int:
    polygon = Polygon(vertices)
    grid = DiscEscapeGrid(list(polygon.vertices), radius, spacing, margin=3)
    checked = 0
    for capture in disc_captures(analyse_disc(polygon, radius), max_samples=64):
        assert capture.upper is not None
        start = tuple(grid.nearest_free((float(x), float(y))) for x, y in capture.grasp.fingers)
        lower, upper = float(capture.lower.value), float(capture.upper.value)
        (px, py), (qx, qy) = start
        if float((px - qx) ** 2 + (py - qy) ** 2) < (lower * 0.99) ** 2:
            # the grid's start fits below the lower end: the caging claim can be tested
            assert not grid.escapes(start, lower * 0.99), capture.grasp
            checked += 1
        assert grid.escapes(start, upper * above), capture.grasp
    return checked


def test_notched_rectangle_escapes_only_above_six_plus_two_r() -> None:
    """r = 3/8: d+ = 27/4 exactly; the grid (spacing 1/4) has free rows at y = -1/2 and
    6 + 1/2, 7 apart: no escape at 0.99 d+, one at 7.01."""
    r = Fraction(3, 8)
    (capture,) = disc_captures(analyse_disc(Polygon(NOTCHED_RECTANGLE), r))
    assert capture.exact and capture.lower.squared.rational_value() == Fraction(27, 4) ** 2
    grid = DiscEscapeGrid(as_fractions(NOTCHED_RECTANGLE), r, Fraction(1, 4), margin=4)
    start = ((Fraction(5), Fraction(1, 4)), (Fraction(5), Fraction(23, 4)))
    assert not grid.escapes(start, 6.75 * 0.99)
    assert grid.escapes(start, 7.01)


@pytest.mark.parametrize(
    ("vertices", "radius"),
    [(STAR10, Fraction(1, 2)), (STAR10, Fraction(1))],
)
def test_stars_escape_between_the_bracket_ends(vertices, radius) -> None:
    """Grid spacing 1/4: a grid path pays a few per cent on slanted edges and in passages
    only a little wider than the disc, hence the 10 per cent above ``upper`` (at spacing 1/2
    one star10 grasp needs 30 per cent)."""
    assert _grid_check(vertices, radius, Fraction(1, 4), above=1.10) >= 1


@pytest.mark.parametrize("radius", [Fraction(1), Fraction(2)])
def test_star12_brackets_at_larger_radii(radius: Fraction) -> None:
    """Star12's grid at spacing 1/4 is too slow for the suite; its brackets are checked for
    order (lower <= upper, local hi <= upper) at two more radii."""
    assert check_brackets(Polygon(STAR12), radius, max_samples=64) >= 1


@pytest.mark.parametrize("name", ["notched-rectangle", "fork", "t-shape", "flanged-bar",
                                  "overhang-notch", "dovetail", "lambda-notch"])  # fmt: skip
@pytest.mark.parametrize("radius", [Fraction(1, 10), Fraction(1, 2)])
def test_bundled_examples_have_ordered_brackets(name: str, radius: Fraction) -> None:
    """lower <= upper and the proven local hi <= upper on every bundled example."""
    import json

    from exactcap.errors import PolygonError

    vertices = json.loads((ROOT / "examples" / f"{name}.json").read_text())["vertices"]
    try:
        check_brackets(Polygon(vertices), radius, max_samples=64)
    except PolygonError as error:  # the grown boundary touches itself: nothing to bracket
        pytest.skip(str(error))
