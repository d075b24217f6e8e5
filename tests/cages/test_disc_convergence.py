"""The certified bracket of the disc-finger convergence opening (issue 19).

Hand-worked cases (disc fingers of radius ``r``; ``tests/cages/test_disc_capture.py`` derives
the grown polygons' shapes):

* **Notched rectangle**, one immobilizing grasp (the centres in the two V notches). Its
  capture opening is ``6 + 2r`` (derived there). Convergence is at most capture (the
  diagonal is one of the components met), and to meet any other basin below ``c`` some
  other local minimum must have opening below ``c``: there is no other immobilizing grasp,
  and the other minima are the three type-3 families (the flats facing each other across
  the rectangle, at ``6 + 2r`` twice and ``10 + 2r``). So ``conv = 6 + 2r`` exactly.
* **Flanged bar** (``examples/flanged-bar.json``): the bar ``[0, 20] x [0, 6]`` with V notches
  at ``x = 5`` and ``x = 15`` in its top and bottom and flanges at both ends, two immobilizing
  grasps ``g1``, ``g2`` in the notch pairs. *At most ``6 + 2r``:* the centres climb out of
  ``g1``'s notches mirror-symmetrically about ``y = 3`` (their distance is twice the upper
  centre's height above 3, at most ``6 + 2r`` since the grown top is nowhere higher than
  ``6 + r`` between the flanges), slide along the flats to ``x = 15`` and down into ``g2``'s
  notches, whose basin exists below (``|g2| < 6 + 2r``). *At least ``6 + 2r``:* with the
  bar between them, one centre is above it and one below while both are between the
  flanges; over the flats their heights differ by at least ``6 + 2r``, so below that opening
  one centre is in a notch, at height at most ``1 - r sqrt 2`` (bottom) or at least ``5 + r
  sqrt 2`` (top), and the other within ``sqrt((6 + 2r)^2 - (5 + r + r sqrt 2)^2) < 3.4``
  (``r <= 1/10``) of that notch's column: configurations near the two notch columns
  ``[0.6, 9.4]`` and ``[10.6, 19.4]`` never meet, and leaving between the flanges' ends takes
  more (the capture opening, about 9.27 at ``r = 1/10``). The only other minima in a column
  are type-3 families and corner pairs at ``6 + 2r``. So ``conv = 6 + 2r < d+`` for both.

Beyond these: the ``r -> 0`` limit against the point-finger sweep, rigid-motion invariance,
the sweep against a brute-force minimax, the degenerate corner pairs, and the CLI.
"""

from __future__ import annotations

import heapq
import json
import random
from fractions import Fraction

import pytest

from exactcap import Polygon, analyse
from exactcap.cages.capture import FreeSpaceCover, global_openings
from exactcap.cages.disc_convergence import disc_brackets, first_meetings
from exactcap.cages.disc_minima import local_minima
from exactcap.cages.merge_tree import exact_order
from exactcap.cli import main
from exactcap.discs.grasps import analyse_disc, select_grasps
from exactcap.discs.grown import grow
from exactcap.inputs.polygon_files import load_polygon
from tests.cages.test_disc_capture import MOTIONS, STAR10, STAR12, _moved
from tests.helpers import NOTCHED_RECTANGLE, ROOT


def _ends(bracket) -> tuple[Fraction, Fraction]:
    assert bracket.upper is not None, bracket.reason
    return bracket.lower.squared, bracket.upper.squared


@pytest.mark.parametrize("radius", ["1/10", "1/2", "2"])
def test_notched_rectangle_converges_up_to_its_capture_opening(radius: str) -> None:
    """The module docstring: conv = d+ = 6 + 2r, both ends exact."""
    r = Fraction(radius)
    brackets = disc_brackets(analyse_disc(Polygon(NOTCHED_RECTANGLE), r))
    (convergence,) = brackets.convergences
    lower, upper = _ends(convergence)
    assert convergence.exact
    assert lower.rational_value() == (6 + 2 * r) ** 2 == upper.rational_value()


@pytest.mark.parametrize("radius", [Fraction(1, 10), Fraction(1, 20)])
def test_flanged_bar_basins_meet_below_the_capture_opening(radius: Fraction) -> None:
    """The module docstring: conv = 6 + 2r exactly for both grasps, each upper end meeting
    the other grasp, while the capture opening is near 9.27."""
    analysis = analyse_disc(load_polygon(ROOT / "examples" / "flanged-bar.json"), radius)
    brackets = disc_brackets(analysis, tolerance=Fraction(1, 10**6))
    assert len(brackets.convergences) == 2
    grasps = {id(c.grasp) for c in brackets.convergences}
    for capture, convergence in zip(brackets.captures, brackets.convergences, strict=True):
        lower, upper = _ends(convergence)
        assert (upper - lower).sign() == 0
        assert convergence.exact and lower.rational_value() == (6 + 2 * radius) ** 2
        assert float(capture.lower.value) > 9
        assert convergence.upper is not None and convergence.upper.attained_by == "meeting"
        other = next(g for g in analysis.grasps if id(g) in grasps - {id(convergence.grasp)})
        assert convergence.upper.meets == f"grasp c{other.first}, c{other.second}"


def test_small_radius_approaches_the_point_finger_convergence() -> None:
    """r -> 0: each disc grasp's convergence bracket is within a few r of the point-finger
    convergence opening of the grasp it comes from (the free space moves by r; near a
    sharp corner a bottleneck moves by a few r). On these examples convergence is below
    capture, so a bracket that ignored the other basins would be far off."""
    r = Fraction(1, 1000)
    checked = 0
    for name in ("dovetail", "overhang-notch"):
        polygon = load_polygon(ROOT / "examples" / f"{name}.json")
        points = analyse(polygon, types={1, 2})
        point_values = [
            (grasp.fingers, openings.convergence.value, openings.capture.value)
            for grasp, openings in zip(points.ranked, global_openings(points), strict=True)
        ]
        for convergence in disc_brackets(analyse_disc(polygon, r)).convergences:
            a, b = ((float(x), float(y)) for x, y in convergence.grasp.fingers)
            for fingers, value, capture in point_values:
                assert fingers is not None
                p, q = ((float(x), float(y)) for x, y in fingers)
                if min(max(_gap(a, p), _gap(b, q)), max(_gap(a, q), _gap(b, p))) < 10 * r:
                    assert convergence.upper is not None
                    assert abs(float(convergence.lower.value) - value) <= 10 * float(r)
                    assert abs(float(convergence.upper.value) - value) <= 10 * float(r)
                    checked += value < capture - 1
    assert checked >= 4


def _gap(a: tuple[float, float], b: tuple[float, float]) -> float:
    return max(abs(a[0] - b[0]), abs(a[1] - b[1]))


@pytest.mark.parametrize("vertices", [STAR10, STAR12])
@pytest.mark.parametrize("radius", [Fraction(1, 20), Fraction(1, 2)])
def test_convergence_brackets_are_ordered_below_capture(vertices, radius) -> None:
    """|g| <= lower <= upper, and each end at most the capture bracket's."""
    brackets = disc_brackets(analyse_disc(Polygon(vertices), radius), max_samples=32)
    assert brackets.convergences
    for capture, convergence in zip(brackets.captures, brackets.convergences, strict=True):
        assert convergence.grasp is capture.grasp
        lower, upper = _ends(convergence)
        assert (lower - convergence.grasp.distance2).sign() >= 0
        assert (upper - lower).sign() >= 0
        assert (lower - capture.lower.squared).sign() <= 0
        assert capture.upper is not None and (upper - capture.upper.squared).sign() <= 0
        assert convergence.lower.meets and convergence.upper.meets


@pytest.mark.parametrize(("cos", "sin", "shift"), MOTIONS)
def test_convergence_is_invariant_under_rigid_motions(cos, sin, shift) -> None:
    """A rotated and translated copy brackets the same opening: the brackets overlap (the
    approximations are built in each frame, on a grid that rotated flats miss, so only
    axis-parallel ones stay exact); exact ones agree, and the flanged bar's hand value is
    inside each moved copy's bracket."""
    r = Fraction(1, 2)
    original = disc_brackets(analyse_disc(Polygon(STAR12), r), max_samples=16).convergences
    moved_polygon = Polygon(_moved(STAR12, cos, sin, shift))
    copy = disc_brackets(analyse_disc(moved_polygon, r), max_samples=16).convergences
    assert len(original) == len(copy) >= 2
    for a, b in zip(*(sorted(x, key=lambda c: float(c.grasp.distance2)) for x in (original, copy)),
                    strict=True):  # fmt: skip
        (la, ua), (lb, ub) = _ends(a), _ends(b)
        assert float(la) <= float(ub) * (1 + 1e-12) and float(lb) <= float(ua) * (1 + 1e-12)
        if a.exact and b.exact:
            assert (la - lb).sign() == 0
    bar = [
        [Fraction(x), Fraction(y)]
        for x, y in load_polygon(ROOT / "examples" / "flanged-bar.json").vertices
    ]
    turned = disc_brackets(
        analyse_disc(Polygon(_moved(bar, cos, sin, shift)), Fraction(1, 10)),
        tolerance=Fraction(1, 10**6),
    )
    for convergence in turned.convergences:  # the hand value 6 + 2r, inside every bracket
        lower, upper = _ends(convergence)
        assert (lower - Fraction(961, 25)).sign() <= 0 <= (upper - Fraction(961, 25)).sign()
        assert convergence.converged


def test_sweep_is_the_least_minimax_over_candidates() -> None:
    """first_meetings against a brute force: for each target, min over the other candidates
    (and the diagonal at 0) of max(its level, theirs, the bottleneck path between the two
    pieces), the bottleneck by a widest-path search over the cover's links."""
    cover = FreeSpaceCover(Polygon(STAR10).ring)
    tower = grow(Polygon(STAR10), Fraction(1, 2)).tower
    frame = cover.ring.frame
    link_level = [frame.squared_length(Fraction(*v)) for v in cover.link_values]
    neighbours: dict[int, list[tuple[int, Fraction]]] = {}
    for (a, b), level in zip(cover.link_ends, link_level, strict=True):
        neighbours.setdefault(a, []).append((b, level))
        neighbours.setdefault(b, []).append((a, level))

    def bottlenecks(source: int) -> dict[int, Fraction]:
        best = {source: Fraction(0)}
        queue = [(Fraction(0), source)]
        while queue:
            level, node = heapq.heappop(queue)
            if level > best[node]:
                continue
            for other, step in neighbours.get(node, ()):
                value = max(level, step)
                if other not in best or value < best[other]:
                    best[other] = value
                    heapq.heappush(queue, (value, other))
        return best

    rng = random.Random(5)
    order = exact_order(cover.link_values)
    nodes = sorted(neighbours)
    top = max(link_level)
    for _ in range(6):
        count = rng.randint(2, 9)
        pieces = [rng.choice(nodes) for _ in range(count)]
        levels = [Fraction(rng.randint(0, 1000), 1000) * top for _ in range(count)]
        targets = rng.sample(range(count), rng.randint(1, count))
        meetings = first_meetings(cover, order, pieces, [tower(v) for v in levels], targets, tower)
        for t in targets:
            reach = bottlenecks(pieces[t])
            others = [(max(levels[t], levels[k], reach[pieces[k]]), k)
                      for k in range(count) if k != t]  # fmt: skip
            others.append((max(levels[t], reach[cover.root]), None))
            expected = min(value for value, _ in others)
            assert meetings[t].squared.rational_value() == expected
            met = meetings[t].other
            assert any(value == expected and k == met for value, k in others)


def test_degenerate_corner_pairs_are_candidates() -> None:
    """A step whose reflex corner ``m = (0, 0)`` (free quadrant below-left) lies, after
    growing by ``r = 1/10``, straight below a V notch's corner: the grown corners ``(-r, -r)``
    and ``(-r, 2 + r sqrt 2)`` face each other along the normal of ``m``'s offset edge, on
    the edge of ``m``'s cone. Moving the lower centre along that edge raises the distance at
    second order, into the free quadrant at first order: a strict local minimum the strict
    type-1 tests leave out, so :func:`local_minima` must list it."""
    tenth = Fraction(1, 10)
    vertices = [(0, -2), (4, -2), (4, 3), (1 - tenth, 3), (-tenth, 2), (-1 - tenth, 3),
                (-4, 3), (-4, 0), (0, 0)]  # fmt: skip
    analysis = analyse_disc(Polygon(vertices), tenth)
    assert not [g for g in analysis.grasps if g.kind == "squeezing"]
    corners = [m for m in local_minima(analysis) if m.label.startswith("corners")]
    assert len(corners) == 1
    (low, high) = sorted(corners[0].fingers, key=lambda p: float(p[1]))
    assert (low[0] - (-tenth)).sign() == 0 and (high[0] - (-tenth)).sign() == 0
    assert (low[1] - (-tenth)).sign() == 0
    assert (
        corners[0].distance2 - (2 + tenth + tenth * analysis.boundary.tower.sqrt(2)) ** 2
    ).sign() == 0


def test_narrowed_listing_keeps_every_basin(capsys, tmp_path) -> None:
    """--top 1 lists one grasp of the flanged bar, and its convergence still meets the
    other (unlisted) grasp: the minima come from the whole analysis."""
    polygon = str(ROOT / "examples" / "flanged-bar.json")
    quick = ["--radius", "1/10", "--global", "--tolerance", "1/1000000"]
    assert main(["analyse", polygon, *quick, "--json", "--top", "1"]) == 0
    document = json.loads(capsys.readouterr().out)
    (entry,) = [g for g in document["grasps"] if "convergence" in g]
    convergence = entry["convergence"]
    assert convergence["exact"] and convergence["lower"]["squared"] == "961/25"
    assert convergence["upper"]["meets"].startswith("grasp c")
    assert set(convergence) == set(entry["capture"])
    whole = analyse_disc(load_polygon(polygon), Fraction(1, 10))
    narrowed = select_grasps(whole, top=1)
    with pytest.raises(ValueError, match="not among the minima"):
        disc_brackets(narrowed, minima=local_minima(narrowed)[1:])
    assert main(["analyse", polygon, *quick]) == 0
    text = capsys.readouterr().out
    assert "convergence opening of the disc centres" in text
    assert text.count("upper meets grasp c") == 2
