"""Independent validation of capture openings by a grid escape search (slow).

``tests/escape_grid.py`` shares no code with exactcap's grasp, interval or sweep code. Every
escape it finds is a real motion of the two fingers to the diagonal with the opening never
exceeded; so finding none just below the sweep's ``d+`` (a grid search cannot prove caging,
but it looks hard for a way out) and finding one just above it is independent evidence for
the exact sweep (:mod:`exactcap.cages.capture`); likewise for the release opening of a
stretching grasp (:mod:`exactcap.cages.release`).
"""

from __future__ import annotations

import math
from fractions import Fraction

import pytest

from exactcap import GraspKind, GraspType, Polygon, analyse
from exactcap.cages.analysis import global_results
from exactcap.cages.capture import global_openings
from tests.cages.test_capture import DOVETAIL, FORK, OVERHANG_NOTCH
from tests.escape_grid import EscapeGrid
from tests.helpers import NOTCHED_RECTANGLE, as_fractions

pytestmark = pytest.mark.slow


def test_notched_rectangle_capture_opening_is_six() -> None:
    """The sweep's d+ = 6 (hand-derived in tests/cages/test_capture.py): no grid escape at 0.999 D*
    or at 5.99, one at 6.01."""
    analysis = analyse(Polygon(NOTCHED_RECTANGLE))
    (openings,) = global_openings(analysis)
    assert openings.capture.squared == 36
    grid = EscapeGrid(as_fractions(NOTCHED_RECTANGLE), Fraction(1, 4), margin=4)
    start = ((Fraction(5), Fraction(1)), (Fraction(5), Fraction(5)))
    assert not grid.escapes(start, math.sqrt(26) * 0.999)
    assert not grid.escapes(start, 5.99)
    assert grid.escapes(start, 6.01)


SMALL_STARS = {
    "star10": [[0, 0], [6, -1], [4, 2], [8, 4], [4, 5], [5, 9], [1, 6], [-3, 8], [-2, 4], [-5, 1]],
    "star12": [[1, -6], [3, -2], [7, -3], [5, 1], [8, 5], [3, 4], [1, 8], [-1, 4], [-6, 6],
               [-4, 1], [-7, -3], [-2, -2]],
}  # fmt: skip


@pytest.mark.parametrize("name", sorted(SMALL_STARS))
def test_no_escape_below_the_capture_opening(name: str) -> None:
    """For every type-1 grasp: no grid escape at 0.99 d+ (the sweep's value), one at
    1.03 d+ (the grid's spacing, 1/2, costs up to a few per cent on slanted edges)."""
    polygon = Polygon(SMALL_STARS[name])
    grid = EscapeGrid(list(polygon.vertices), Fraction(1, 2), margin=6)
    analysis = analyse(polygon, types={1})
    checked = 0
    for grasp, openings in zip(analysis.ranked, global_openings(analysis), strict=True):
        if grasp.type is not GraspType.CONCAVE_CONCAVE or grasp.kind is not GraspKind.SQUEEZING:
            continue
        assert grasp.fingers is not None
        d_plus = openings.capture.value
        assert not grid.escapes(grasp.fingers, d_plus * 0.99), grasp
        assert grid.escapes(grasp.fingers, d_plus * 1.03), grasp
        checked += 1
    assert checked >= 2


def test_fork_escapes_below_the_contact_only_value() -> None:
    """The handle-like polygon: d+ = 17/sqrt(10) = 5.376 (tests/cages/test_capture.py). No grid
    escape at 0.99 d+; one at 1.05 d+ = 5.645, below the contact-only search's 13/sqrt(5) =
    5.814: a real escape the contact-space search misses. The start is the grid point
    (-5/4, -5) next to the grasp's foot (-21/17, -84/17), joined to it by a straight move in
    free space below edge 4 that stays below 0.99 d+."""
    grid = EscapeGrid(as_fractions(FORK), Fraction(1, 4), margin=8)
    start = ((Fraction(0), Fraction(0)), (Fraction(-5, 4), Fraction(-5)))
    d_plus, contact = 17 / math.sqrt(10), 13 / math.sqrt(5)
    assert math.hypot(5 / 4, 5) < 0.99 * d_plus
    assert not grid.escapes(start, 0.99 * d_plus)
    assert grid.escapes(start, 1.05 * d_plus)
    assert 1.05 * d_plus < contact


def test_overhang_notch_basins_meet_below_the_paper_interval() -> None:
    """The counterexample of tests/cages/test_capture.py, searched independently: from grasp
    (v7, e2) (the lower finger at the slot's grid point (6, 1/2), a straight move inside
    the slot from the grasp's foot) the grid reaches grasp (v7, e0) at opening sqrt(291),
    below the paper's D* = sqrt(292), and not at sqrt(289.9), below the sweep's sqrt(290)."""
    grid = EscapeGrid(as_fractions(OVERHANG_NOTCH), Fraction(1, 2), margin=4)
    top = (Fraction(7), Fraction(17))
    start = (top, (Fraction(6), Fraction(1, 2)))
    target = (top, (Fraction(7), Fraction(0)))
    assert grid.connects(start, target, math.sqrt(291))
    assert not grid.connects(start, target, math.sqrt(289.9))


def test_dovetail_release_opening() -> None:
    """Stretching: d- = 100/sqrt(109) = 9.578 (tests/cages/test_capture.py). The grid releases the
    object at 0.95 d- and finds no release at 1.01 d- (its moves keep a margin of half a
    spacing, so releases need some room below d-)."""
    polygon = Polygon(DOVETAIL)
    (opening,) = global_results(analyse(polygon)).release.values()
    assert opening.squared == Fraction(10000, 109)
    grid = EscapeGrid(list(polygon.vertices), Fraction(1, 4), margin=4)
    start = ((Fraction(5), Fraction(0)), (Fraction(-5), Fraction(0)))
    assert grid.releases(start, 0.95 * opening.value)
    assert not grid.releases(start, 1.01 * opening.value)


def test_grid_moves_never_enter_the_polygon() -> None:
    # A bar 1/4 thick on a grid of spacing 1/2: (1, 0) and (1, 1/2) are both outside or on
    # the boundary, but the move between them crosses the bar and must be missing.
    bar = as_fractions([[0, 0], [4, 0], [4, "1/4"], [0, "1/4"]])
    grid = EscapeGrid(bar, Fraction(1, 2))
    on_edge, below = grid.index[(2, 0)], grid.index[(2, -1)]
    ups = dict(zip(*(m.tolist() for m in grid.moves[2]), strict=True))
    assert ups.get(below) == on_edge
    assert on_edge not in ups
    # So fingers on either side of the bar cannot meet through it: at opening 0.6 they
    # cannot even step sideways (one step apart diagonally is sqrt(1/2) > 0.6); at 1 they
    # walk round the end of the bar and meet.
    start = ((Fraction(2), Fraction(0)), (Fraction(2), Fraction(1, 2)))
    assert not grid.escapes(start, 0.6)
    assert grid.escapes(start, 1.0)
