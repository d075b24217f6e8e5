"""Independent validation of the disc capture brackets by a grid escape search (slow), and
of the release brackets by the mirrored search (:func:`release_check`, at the end).

``tests/disc_escape_grid.py`` shares no code with exactcap's disc, bracket or sweep code:
its free grid points and moves keep the disc centre more than ``r`` from the polygon,
exactly, and every escape it finds is real. For each disc grasp ``g`` with bracket
``lower <= d+(g) <= upper`` (``exactcap.cages.disc_capture``) and each *start* ``s`` (a pair
of free grid points near ``g``'s fingers whose straight joins to them keep ``r`` from the
polygon, checked in doubles), the grid's escape level ``L(s)`` (exact, squared cells) is
compared with the bracket:

* **lower side**: moving the fingers straight from ``g`` to ``s`` keeps the opening within
  ``max(|g|, |s|)`` (the difference of the fingers moves affinely, its length is convex), so
  ``d+(g) <= max(|g|, |s|, d+(s)) <= max(|g|, |s|, L(s))``. Where ``max(|g|, |s|) < lower``
  (the start *fits* below the lower end), a grid escape below ``lower`` would put ``d+(g)``
  below ``lower``: so ``L(s) >= lower`` exactly, no tolerance. Starts that do not fit check
  nothing on this side (``L(s) >= |s|`` always).
* **upper side**: by the same join, ``d+(s) <= max(|s|, d+(g)) <= max(|s|, upper)``, and the
  grid finds an escape within its discretisation cost of that: ``L(s) <= max(|s|, upper) +
  5 h``. The allowance: a grid path's centres must sit on grid points more than ``r`` from
  the polygon, and its unit moves must keep that clearance too, so where the continuous
  escape's bottleneck has a centre touching the grown boundary the grid's nearest usable
  point can be about ``(1 + sqrt 2) h`` farther out along a slanted edge or round a corner
  (a staircase of free moves along a slanted wall), ``2.5 h`` a centre, ``5 h`` the pair. On
  these polygons (openings 4 to 35, ``h = 1/4``) that is a factor 1.04 to 1.3 above
  ``upper``; the worst seen is ``3.6 h`` (overhang-notch's notch grasps).

A grasp is checked on both sides when every finger has a joined start and some start fits
below ``lower``; the rest are checked on the upper side only (at ``h = 1/4``: brackets within
a few per cent of ``|g|``, or a finger deep in a notch narrower than the grid). Last counted:
18 of 24 example grasps and 37 of 47 random-star grasps on both sides, all on the upper.

Every grasp is also checked for order: ``|g| <= lower <= upper`` and the proven local
``hi <= upper``. The counts of grasps checked on both sides are asserted, so the tests are
not vacuous.
"""

from __future__ import annotations

import itertools
import json
import math
from dataclasses import dataclass, field
from fractions import Fraction

import pytest

from benchmarks.polygons import random_star_polygon
from exactcap import Polygon
from exactcap.cages.disc_capture import disc_captures
from exactcap.cages.disc_release import disc_releases
from exactcap.discs.grasps import analyse_disc
from exactcap.errors import PolygonError
from tests.cages.test_disc_capture import STAR10, STAR12
from tests.disc_escape_grid import DiscEscapeGrid
from tests.helpers import NOTCHED_RECTANGLE, ROOT, as_fractions

pytestmark = pytest.mark.slow

SPACING = Fraction(1, 4)
# overhang-notch's brackets at r = 1/2 are only 1 to 4 per cent above |g|: at h = 1/4 no start
# fits below lower, at 1/8 three of four do (19 s; at r = 1/10 it would take 40 s, and two of
# four fit at 1/4 already)
FINER = {("overhang-notch", Fraction(1, 2)): Fraction(1, 8)}
ALLOWANCE = 5  # grid spacings above max(|s|, upper): the module docstring
EXAMPLES = ["notched-rectangle", "fork", "t-shape", "flanged-bar", "overhang-notch", "dovetail",
            "lambda-notch"]  # fmt: skip
RADII = [Fraction(1, 10), Fraction(1, 2)]
STARS = [(10, 1), (11, 3), (12, 3), (13, 2), (14, 5), (12, 6)]  # (n, seed), all simple
STAR_SIZE = 8  # vertices at 2..8 from the origin: features of about 1, four grid spacings


@dataclass
class Tally:
    """Grasps seen, checked on the upper side (all must be) and on both sides."""

    grasps: int = 0
    upper: int = 0
    both: int = 0
    cases: list[str] = field(default_factory=list)

    def add(self, other: Tally, label: str) -> None:
        self.grasps += other.grasps
        self.upper += other.upper
        self.both += other.both
        self.cases.append(f"{label}: {other.both}/{other.grasps}")

    def summary(self) -> str:
        return (
            f"{self.both} of {self.grasps} grasps checked on both sides, {self.upper} above; "
            + ", ".join(self.cases)
        )


def _d2(p, q) -> Fraction:
    return (p[0] - q[0]) ** 2 + (p[1] - q[1]) ** 2


def grid_check(vertices, radius: Fraction, spacing: Fraction = SPACING) -> Tally:
    """Order and grid checks for every disc grasp of ``vertices`` at ``radius``."""
    polygon = Polygon(vertices)
    captures = disc_captures(analyse_disc(polygon, radius), max_samples=64)
    tally = Tally()
    if not captures:
        return tally
    for capture in captures:
        assert capture.upper is not None, capture.reason
        assert (capture.upper.squared - capture.lower.squared).sign() >= 0, capture.grasp
        assert (capture.lower.squared - capture.grasp.distance2).sign() >= 0, capture.grasp
        if capture.grasp.interval is not None:  # the local hi, where proven, is caged too
            assert (capture.upper.squared - capture.grasp.interval.hi2).sign() >= 0
    top = max(float(c.upper.value) for c in captures if c.upper is not None)
    slack = ALLOWANCE * spacing
    cap = Fraction(top) + 2 * slack + 1
    grid = DiscEscapeGrid(list(polygon.vertices), radius, spacing, margin=3, cap=cap)
    for capture in captures:
        assert capture.upper is not None
        fingers = [(float(x), float(y)) for x, y in capture.grasp.fingers]
        near = [grid.near_free(f, 8) for f in fingers]
        joined = all(near)  # else no start is joined to the grasp: the upper side only
        starts = (
            list(itertools.product(*near))
            if joined
            else [tuple(grid.nearest_free(f) for f in fingers)]
        )
        fits = False
        upper_float = float(capture.upper.value)
        for start in starts:
            level2 = grid.escape_level2(start)
            opening2 = _d2(*start)
            where = (capture.grasp, start, level2)
            bound = max(upper_float, float(opening2) ** 0.5) + float(slack)
            assert level2 is not None and float(level2) ** 0.5 <= bound, where
            if (
                joined
                and (capture.lower.squared - opening2).sign() > 0
                and (capture.lower.squared - capture.grasp.distance2).sign() > 0
            ):
                fits = True
                assert (capture.lower.squared - level2).sign() <= 0, ("below lower", *where)
        tally.grasps += 1
        tally.upper += 1
        tally.both += fits
    return tally


def _example(name: str) -> list[list[object]]:
    return json.loads((ROOT / "examples" / f"{name}.json").read_text())["vertices"]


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
    [(STAR10, Fraction(1, 2)), (STAR10, Fraction(1)), (STAR12, Fraction(1)), (STAR12, Fraction(2))],
    ids=["star10-1/2", "star10-1", "star12-1", "star12-2"],
)
def test_stars_escape_between_the_bracket_ends(vertices, radius) -> None:
    tally = grid_check(vertices, radius)
    assert tally.grasps >= 1 and 2 * tally.both >= tally.grasps, tally.summary()


def test_bundled_examples_escape_between_the_bracket_ends() -> None:
    """Every bundled example at r = 1/10 and 1/2 (t-shape has no disc grasps at either)."""
    total = Tally()
    for name, radius in itertools.product(EXAMPLES, RADII):
        try:
            tally = grid_check(_example(name), radius, FINER.get((name, radius), SPACING))
        except PolygonError as error:  # the grown boundary touches itself: nothing to bracket
            total.cases.append(f"{name} r={radius}: skipped ({error})")
            continue
        total.add(tally, f"{name} r={radius}")
    print(total.summary())  # shown with -s
    assert total.grasps >= 20 and 3 * total.both >= 2 * total.grasps, total.summary()


def over_stars(check, stars, radii, total: Tally) -> Tally:
    """``total`` with ``check(vertices, radius)`` added for each random star ``(n, seed)``
    and radius; a star whose grown boundary touches itself is skipped and said so."""
    for (n, seed), radius in itertools.product(stars, radii):
        vertices = random_star_polygon(n, seed, radius=STAR_SIZE)
        try:
            tally = check(vertices, radius)
        except PolygonError as error:
            total.cases.append(f"star({n}, {seed}) r={radius}: skipped ({error})")
            continue
        total.add(tally, f"star({n}, {seed}) r={radius}")
    return total


def test_random_stars_escape_between_the_bracket_ends() -> None:
    """Random stars (10 to 14 integer vertices at 2..8 from the origin) at r = 1/10, 1/2."""
    total = over_stars(grid_check, STARS, RADII, Tally())
    print(total.summary())  # shown with -s
    assert total.grasps >= 20 and 3 * total.both >= 2 * total.grasps, total.summary()


# -- release brackets (stretching grasps) ----------------------------------------------------
def _least_along_join(grasp_fingers, start) -> float:
    """The least opening while both centres move straight from the grasp to ``start`` (the
    distance from the origin to the segment of differences; doubles)."""
    (ax, ay), (bx, by) = ((float(x), float(y)) for x, y in grasp_fingers)
    (px, py), (qx, qy) = ((float(x), float(y)) for x, y in start)
    d0, d1 = (ax - bx, ay - by), (px - qx, py - qy)
    ex, ey = d1[0] - d0[0], d1[1] - d0[1]
    length2 = ex * ex + ey * ey
    t = 0.0 if length2 == 0 else min(max(-(d0[0] * ex + d0[1] * ey) / length2, 0.0), 1.0)
    return math.hypot(d0[0] + t * ex, d0[1] + t * ey)


def release_check(vertices, radius: Fraction, spacing: Fraction = SPACING) -> Tally:
    """Grid checks of every release bracket of ``vertices`` at ``radius``
    (``exactcap.cages.disc_release``; the grid's :meth:`~tests.disc_escape_grid.
    DiscEscapeGrid.release_levels`).

    The grid's release level ``R(s)`` of a start ``s`` is the least opening of a real path
    to the frame, so ``d-(s) >= R(s)``; joining the grasp straight to ``s`` keeps the
    opening at least ``j`` (the least along the join), so ``d-(g) >= min(j, R(s))``:

    * **upper side** (proof): where ``j > upper`` (the start *fits* above the upper end) a
      grid release above ``upper`` would put ``d-(g)`` above it: ``R(s) <= upper``, exactly.
    * **lower side** (evidence): ``d-(s) >= min(j, d-(g)) >= min(j, lower)`` and the grid finds
      a release within its discretisation cost, ``5 h`` (as for capture, mirrored):
      ``R(s) >= min(j, lower) - 5 h``.
    """
    polygon = Polygon(vertices)
    releases = disc_releases(analyse_disc(polygon, radius), max_samples=64)
    tally = Tally()
    if not releases:
        return tally
    top = max(float(r.grasp.distance2) ** 0.5 for r in releases)
    slack = float(ALLOWANCE * spacing)
    grid = DiscEscapeGrid(list(polygon.vertices), radius, spacing, margin=3, cap=Fraction(top) + 4)
    for release in releases:
        assert release.upper is not None
        assert (release.upper.squared - release.lower.squared).sign() >= 0
        assert (release.grasp.distance2 - release.upper.squared).sign() >= 0
        fingers = [(float(x), float(y)) for x, y in release.grasp.fingers]
        near = [grid.near_free(f, 8) for f in fingers]
        tally.grasps += 1
        if not all(near):
            continue
        fits = False
        upper, lower = float(release.upper.value), float(release.lower.value)
        for start in itertools.product(*near):
            level2 = grid.release_level2(start)
            join = _least_along_join(release.grasp.fingers, start)
            where = (release.grasp.first, release.grasp.second, start, float(level2) ** 0.5)
            if join > upper * (1 + 1e-9):
                fits = True
                assert (release.upper.squared - release.upper.squared.tower(level2)).sign() >= 0, (
                    where
                )
            assert float(level2) ** 0.5 >= min(join, lower) - slack, ("far below lower", *where)
        tally.upper += 1
        tally.both += fits
    return tally


UNDERCUT_SEEDS = range(4)


def test_release_brackets_hold_on_the_grid() -> None:
    """The dovetail and random undercuts (tests/cages/test_disc_release.py) at r = 1/10, 1/2:
    every grasp with joined starts is checked on the lower side, most on the upper one
    (``Tally.upper`` counts the lower side here, ``both`` the grasps with a start that fits
    above ``upper``)."""
    from tests.cages.test_disc_release import DOVETAIL, undercut

    total = Tally()
    polygons = [("dovetail", DOVETAIL)] + [(f"undercut {s}", undercut(s)) for s in UNDERCUT_SEEDS]
    for (name, vertices), radius in itertools.product(polygons, RADII):
        total.add(release_check(vertices, radius), f"{name} r={radius}")
    print(total.summary())  # shown with -s
    assert total.grasps >= 10 and total.upper == total.grasps, total.summary()
    assert 3 * total.both >= 2 * total.grasps, total.summary()  # last run: 10 of 10
