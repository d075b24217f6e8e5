"""Independent validation of the disc convergence brackets by a grid search (slow).

``tests/disc_escape_grid.py`` (no exactcap disc, bracket or sweep code) gives every
configuration of grid points its *meeting level* ``L(s)``: the least, over real grid paths
from ``s`` to the diagonal or to a *seed*, of the largest opening along the path. For a grasp
``g`` the seeds are the other immobilizing grasps ``m`` (strict local minima): one start
``s_m`` each, a pair of free grid points joined straight to ``m``'s fingers, entering at
``max(|s_m|, |m|)`` (squared cells, rounded up). For each start ``s`` joined to ``g``:

* **lower side** (proof, exact): the joins keep the opening within their ends' (the
  difference of the fingers moves affinely), so the grid path gives ``conn(g, m) <=
  max(|g|, |s|, L(s))`` for the seed ``m`` (or the diagonal) it reaches, and the
  convergence opening is at most the joining level to any strict minimum:
  ``lower <= max(|g|, |s|, L(s))``. A start *fits* when ``max(|g|, |s|) < lower``, where
  the check has teeth.
* **upper side** (evidence): the grid finds a meeting within its discretisation cost of
  the bracket's upper end (whose candidates are the seeds' grasps and the diagonal):
  ``L(s) <= max(|s|, upper) + 5 h``, the allowance argued in
  ``tests/cages/test_disc_escape_grid.py``.

Grasps whose fingers have no joined start are checked for order only. The counts of
grasps checked on both sides are asserted, so the tests are not vacuous.
"""

from __future__ import annotations

import itertools
import math
from dataclasses import dataclass
from fractions import Fraction

import pytest

from exactcap import Polygon
from exactcap.cages.disc_convergence import disc_brackets
from exactcap.cages.disc_minima import local_minima
from exactcap.discs.grasps import analyse_disc
from tests.cages.test_disc_escape_grid import (
    ALLOWANCE,
    RADII,
    SPACING,
    STARS,
    Tally,
    _d2,
    _example,
    over_stars,
)
from tests.disc_escape_grid import DiscEscapeGrid

pytestmark = pytest.mark.slow

EXAMPLES = ["notched-rectangle", "fork", "flanged-bar", "overhang-notch", "dovetail"]


@dataclass
class Counts(Tally):
    """:class:`Tally` and the grasps whose convergence bracket is wholly below the capture
    bracket (another basin is met before the escape: the part the capture check misses)."""

    below: int = 0

    def add(self, other: Tally, label: str) -> None:
        super().add(other, label)
        self.below += getattr(other, "below", 0)

    def summary(self) -> str:
        return f"{self.below} converging below capture; " + super().summary()


def convergence_check(vertices, radius: Fraction, spacing: Fraction = SPACING) -> Counts:
    """Order and grid checks of every convergence bracket of ``vertices`` at ``radius``."""
    analysis = analyse_disc(Polygon(vertices), radius)
    brackets = disc_brackets(analysis, max_samples=64)
    tally = Counts()
    if not brackets.convergences:
        return tally
    for capture, convergence in zip(brackets.captures, brackets.convergences, strict=True):
        assert convergence.upper is not None and capture.upper is not None
        assert (convergence.upper.squared - convergence.lower.squared).sign() >= 0
        assert (convergence.lower.squared - convergence.grasp.distance2).sign() >= 0
        assert (capture.upper.squared - convergence.upper.squared).sign() >= 0
        tally.below += (convergence.upper.squared - capture.lower.squared).sign() < 0
    top = max(float(c.upper.value) for c in brackets.convergences if c.upper is not None)
    slack = ALLOWANCE * spacing
    grid = DiscEscapeGrid(
        list(analysis.boundary.polygon.vertices), radius, spacing, margin=3,
        cap=Fraction(top) + 2 * slack + 1,
    )  # fmt: skip
    grasps = [m for m in local_minima(analysis) if m.grasp is not None]
    seeds: dict[int, tuple[tuple, int]] = {}
    for m in grasps:
        near = [grid.near_free((float(x), float(y)), 1) for x, y in m.fingers]
        if all(near):
            start = (near[0][0], near[1][0])
            enter = max(_d2(*start), m.distance2.enclosure(64)[1])
            seeds[id(m.grasp)] = (start, math.ceil(enter / spacing**2))
    tower = analysis.boundary.tower
    for convergence in brackets.convergences:
        grasp = convergence.grasp
        assert convergence.upper is not None
        tally.grasps += 1
        near = [grid.near_free((float(x), float(y)), 6) for x, y in grasp.fingers]
        if not all(near):
            continue
        others = [seed for key, seed in seeds.items() if key != id(grasp)]
        levels = grid.meeting_levels(others)
        upper, fits = float(convergence.upper.value), False
        for start in itertools.product(*near):
            p, q = (grid.index[grid._cell(point)] for point in start)
            level2 = int(levels[p, q]) * spacing**2
            opening2 = _d2(*start)
            where = (grasp.first, grasp.second, start, float(level2) ** 0.5)
            assert level2 < grid.cap * spacing**2, ("no meeting below the cap", *where)
            assert math.sqrt(level2) <= max(upper, math.sqrt(opening2)) + float(slack), where
            bound = max(tower(opening2), tower(level2), key=float)
            if (grasp.distance2 - bound).sign() > 0:
                bound = grasp.distance2
            assert (convergence.lower.squared - bound).sign() <= 0, ("above a grid path", *where)
            if (
                convergence.lower.squared - max(tower(opening2), grasp.distance2, key=float)
            ).sign() > 0:
                fits = True
        tally.upper += 1
        tally.both += fits
    return tally


def test_bundled_examples_converge_between_the_bracket_ends() -> None:
    """Last counted: 11 grasps, 9 with joined starts (two of overhang-notch's have a centre
    in a notch narrower than the grid at h = 1/4; at 1/8 one of them joins, in 2 minutes),
    6 checked on both sides, 6 converging below capture."""
    total = Counts()
    for name in EXAMPLES:
        total.add(convergence_check(_example(name), Fraction(1, 10)), f"{name} r=1/10")
    print(total.summary())  # shown with -s
    assert total.grasps >= 10 and total.upper >= total.grasps - 2, total.summary()
    assert 2 * total.both >= total.grasps and total.below >= 4, total.summary()


def test_random_stars_converge_between_the_bracket_ends() -> None:
    """Last counted: 29 grasps, all with joined starts, 23 checked on both sides, 4
    converging below capture."""
    total = over_stars(convergence_check, STARS[:4], RADII, Counts())
    print(total.summary())  # shown with -s
    assert total.grasps >= 20 and total.upper >= total.grasps - 2, total.summary()
    assert 2 * total.both >= total.grasps and total.below >= 2, total.summary()
