"""The certified bracket of the disc-finger capture opening (issue 19).

Hand-worked case, the notched rectangle ``[0, 10] x [0, 6]`` with V notches at ``(5, 1)`` and
``(5, 5)``, fingers of radius ``r``. The immobilizing grasp holds the disc centres in the two
notches. The grown polygon's top and bottom are the offset segments ``y = 6 + r`` and
``y = -r`` over ``x in [0, 4]`` and ``[6, 10]``, joined to the notches by the arcs of the
convex corners ``(4, 0), (6, 0), (4, 6), (6, 6)`` (at ``r >= 1`` the notch vanishes and the
two arcs meet in an arc-arc corner, the grasp of issue 19's "not covered" case).

* *No escape below ``6 + 2r``.* In the strip ``0 <= x <= 10`` the polygon holds the segment
  ``1 <= y <= 5`` of every vertical line, so the centres' free points there fall into a part
  ``B`` below (``y < 1``) and a part ``A`` above (``y > 5``); the grasp has one centre in each,
  and to meet, one of them must leave the strip. At the first moment one does, say ``a``
  from ``B`` at ``x = 10``, it is at ``y_a <= -r`` (the grown polygon's section of ``x = 10``
  is ``[-r, 6 + r]``) and ``b`` is still in ``A`` at some ``x_b`` in ``[0, 10]``, above the
  grown polygon: ``y_b >= 6 + r`` over the flat parts, and over the notch ``4 < x_b < 6``
  ``y_b >= 5 + r sqrt(2)`` (points up to ``r sqrt(2)`` above a 45-degree edge are within
  ``r`` of it) with ``|x_b - 10| >= 4``. So ``|a - b|^2 >= (6 + 2r)^2`` over the flats, and
  ``>= 16 + (5 + r + r sqrt(2))^2 = 41 + 24.14 r + 5.83 r^2 > (6 + 2r)^2`` over the notch.
  The other three cases are mirror images.
* *An escape at ``6 + 2r``.* Move the centres mirror-symmetrically about ``y = 3`` out of
  the notches along the grown boundary to the right: their distance is twice the upper
  centre's height above 3, at most ``6 + 2r`` (the top of the grown polygon from the notch
  to ``x = 10`` is nowhere higher than ``6 + r``), then down the side ``x = 10 + r`` until
  they meet at ``y = 3``.

So ``d+ = 6 + 2r``, attained by centres facing each other on the flat parts, which both
approximations keep exactly (rational, with their smooth junctions): the bracket closes.
"""

from __future__ import annotations

from fractions import Fraction

import pytest

from exactcap import Polygon, analyse
from exactcap.cages import disc_chains
from exactcap.cages.capture import global_openings
from exactcap.cages.disc_capture import disc_captures, segment_clear
from exactcap.cages.disc_chains import (
    ApproximationError,
    ArcSamples,
    build_inner,
    build_outer,
    rational_unit,
)
from exactcap.discs.grasps import analyse_disc
from exactcap.discs.grown import grow
from tests.helpers import NOTCHED_RECTANGLE

STAR10 = [[0, 0], [6, -1], [4, 2], [8, 4], [4, 5], [5, 9], [1, 6], [-3, 8], [-2, 4], [-5, 1]]
STAR12 = [[1, -6], [3, -2], [7, -3], [5, 1], [8, 5], [3, 4], [1, 8], [-1, 4], [-6, 6],
          [-4, 1], [-7, -3], [-2, -2]]  # fmt: skip


@pytest.mark.parametrize("radius", ["1/10", "1/2", "1", "2", "5/2"])
def test_notched_rectangle_capture_is_exactly_six_plus_two_r(radius: str) -> None:
    """The module docstring's derivation: d+ = 6 + 2r, reported exact (both ends equal)."""
    r = Fraction(radius)
    analysis = analyse_disc(Polygon(NOTCHED_RECTANGLE), r)
    (capture,) = disc_captures(analysis)
    assert capture.grasp.type == 1
    assert capture.exact and capture.converged
    assert capture.lower.squared.rational_value() == (6 + 2 * r) ** 2
    assert capture.upper is not None
    assert capture.upper.squared.rational_value() == (6 + 2 * r) ** 2
    # the bottleneck: a pair facing each other across the flat parts
    assert capture.upper.fingers is not None
    (p, q) = capture.upper.fingers
    assert p[0] == q[0] and 0 <= p[0] <= 10
    assert {p[1], q[1]} == {-r, 6 + r}


def test_not_covered_grasp_gets_a_bracket() -> None:
    """At r = 2 the paper's interval does not apply (an arc meets the corner); the capture
    bracket does: d+ = 10, above lo = 6 + 2 sqrt(3)."""
    analysis = analyse_disc(Polygon(NOTCHED_RECTANGLE), 2)
    (capture,) = disc_captures(analysis)
    assert capture.grasp.interval is None
    assert capture.upper is not None and capture.upper.squared.rational_value() == 100
    assert (capture.lower.squared - capture.grasp.distance2).sign() > 0


def check_brackets(polygon: Polygon, radius: Fraction, max_samples: int = 32) -> int:
    """lower <= upper, |g| <= lower and the proven local hi <= upper for every grasp."""
    analysis = analyse_disc(polygon, radius)
    checked = 0
    for capture in disc_captures(analysis, max_samples=max_samples):
        assert capture.upper is not None, capture.reason
        assert (capture.upper.squared - capture.lower.squared).sign() >= 0
        assert (capture.lower.squared - capture.grasp.distance2).sign() >= 0
        if capture.grasp.interval is not None:  # the local hi, where proven, is caged too
            assert (capture.upper.squared - capture.grasp.interval.hi2).sign() >= 0
        checked += 1
    return checked


@pytest.mark.parametrize("vertices", [STAR10, STAR12])
@pytest.mark.parametrize("radius", [Fraction(1, 20), Fraction(1, 2)])
def test_brackets_are_ordered_and_above_the_local_hi(vertices, radius) -> None:
    assert check_brackets(Polygon(vertices), radius) >= 1


def test_small_radius_approaches_the_point_finger_sweep() -> None:
    """r -> 0: each disc grasp near a point grasp has d+ within a few r of the point-finger
    d+ (the free space moves by r, so escape levels move by about 2r)."""
    polygon = Polygon(STAR10)
    points = analyse(polygon, types={1, 2})
    point_values = [
        (grasp.fingers, openings.capture.value)
        for grasp, openings in zip(points.ranked, global_openings(points), strict=True)
    ]
    r = Fraction(1, 10**4)
    matched = 0
    for capture in disc_captures(analyse_disc(polygon, r), max_samples=32):
        a, b = ((float(x), float(y)) for x, y in capture.grasp.fingers)
        for fingers, value in point_values:
            assert fingers is not None
            (p, q) = ((float(x), float(y)) for x, y in fingers)
            near = sorted([max(_gap(a, p), _gap(b, q)), max(_gap(a, q), _gap(b, p))])[0]
            if near < 10 * float(r):
                assert capture.upper is not None
                assert abs(float(capture.lower.value) - value) <= 4 * float(r)
                assert abs(float(capture.upper.value) - value) <= 4 * float(r)
                matched += 1
    assert matched >= 2


def _gap(a: tuple[float, float], b: tuple[float, float]) -> float:
    return max(abs(a[0] - b[0]), abs(a[1] - b[1]))


def _moved(vertices, cos: Fraction, sin: Fraction, shift: tuple[Fraction, Fraction]):
    return [
        [cos * x - sin * y + shift[0], sin * x + cos * y + shift[1]]
        for x, y in ((Fraction(x), Fraction(y)) for x, y in vertices)
    ]


#: Exact rigid motions ``(cos, sin, shift)``: a translation and two rational rotations.
MOTIONS = [
    (Fraction(1), Fraction(0), (Fraction(7, 3), Fraction(-2))),
    (Fraction(3, 5), Fraction(4, 5), (Fraction(0), Fraction(0))),
    (Fraction(-5, 13), Fraction(12, 13), (Fraction(1, 2), Fraction(5))),
]


@pytest.mark.parametrize(("cos", "sin", "shift"), MOTIONS)
def test_brackets_are_invariant_under_rigid_motions(cos, sin, shift) -> None:
    """A rotated and translated copy brackets the same d+: its bracket overlaps the original's
    (each end may differ, the approximations are built in each frame); exact ones agree."""
    r = Fraction(1, 2)
    original = disc_captures(analyse_disc(Polygon(STAR10), r), max_samples=16)
    copy = disc_captures(analyse_disc(Polygon(_moved(STAR10, cos, sin, shift)), r), max_samples=16)
    assert len(original) == len(copy)
    order = sorted(original, key=lambda c: float(c.grasp.distance2))
    moved = sorted(copy, key=lambda c: float(c.grasp.distance2))
    for a, b in zip(order, moved, strict=True):
        assert float(a.grasp.distance2) == pytest.approx(float(b.grasp.distance2), rel=1e-12)
        assert a.upper is not None and b.upper is not None
        assert float(a.lower.squared) <= float(b.upper.squared) * (1 + 1e-12)
        assert float(b.lower.squared) <= float(a.upper.squared) * (1 + 1e-12)
        if a.exact and b.exact:
            assert (a.lower.squared - b.lower.squared).sign() == 0
    exact_copy = disc_captures(
        analyse_disc(Polygon(_moved(NOTCHED_RECTANGLE, Fraction(1), Fraction(0), shift)), r)
    )
    assert exact_copy[0].exact and exact_copy[0].lower.squared.rational_value() == 49


def test_tolerance_is_reached_or_reported() -> None:
    """A coarse tolerance stops after the first round; a fine one refines near the
    bottleneck (more samples, a narrower bracket) and says whether it got there."""
    analysis = analyse_disc(Polygon(STAR12), Fraction(1, 2))
    coarse = disc_captures(analysis, tolerance=Fraction(1, 10))
    fine = disc_captures(analysis, tolerance=Fraction(1, 10**12), max_rounds=3, max_samples=48)
    assert all(c.rounds == 1 and c.converged for c in coarse)
    for a, b in zip(coarse, fine, strict=True):
        assert b.samples >= a.samples
        assert a.width is not None and b.width is not None
        assert float(b.width) <= float(a.width) + 1e-15
        if b.converged:
            assert b.exact or float(b.width) <= 1e-12 * float(b.upper.value) * (1 + 1e-9)


def test_the_polygons_are_certified_inside_and_around() -> None:
    """The certificates pass on the construction and refuse polygons that break them."""
    boundary = grow(Polygon(NOTCHED_RECTANGLE), Fraction(1, 2))
    samples = ArcSamples.initial(boundary)
    inner = build_inner(boundary, samples)
    outer = build_outer(boundary, samples, {})
    arcs = sum(1 for p in boundary.pieces if p.kind == "arc")
    assert len(inner.points) == len(outer.points) - arcs  # a chain has one point more

    bad = list(outer.points)
    x, y = bad[0]
    ring = boundary.polygon.ring.points
    # pull one outer point onto the polygon: within r of an edge
    bad[0] = (int(ring[0][0] * outer.scale), int(ring[0][1] * outer.scale))
    with pytest.raises(ApproximationError):
        disc_chains._certify_outer(boundary, bad, outer.scale)
    bad_inner = list(inner.points)
    bad_inner[0] = (x, y - outer.scale)  # one unit farther out than the outer point
    features = [("edge", 0)] * len(bad_inner)
    with pytest.raises(ApproximationError):
        disc_chains._certify_inner(boundary, bad_inner, features, inner.scale)


def test_rational_units_are_on_the_circle() -> None:
    for angle in (0.0, 1.0, 2.0, 3.1, -1.5, -3.0, 6.0):
        x, y = rational_unit(angle)
        assert x * x + y * y == 1
        assert abs(float(x) - __import__("math").cos(angle)) < 1e-12


def test_segment_check_is_exact() -> None:
    """From the smooth junction (6, -1/2) straight down stays free; towards the polygon
    it does not."""
    boundary = grow(Polygon(NOTCHED_RECTANGLE), Fraction(1, 2))
    tower = boundary.tower
    start = (tower(6), tower(Fraction(-1, 2)))
    assert segment_clear(boundary, start, (Fraction(6), Fraction(-3, 5)))
    assert not segment_clear(boundary, start, (Fraction(6), Fraction(-2, 5)))
    assert not segment_clear(boundary, start, (Fraction(6), Fraction(-2)))  # too long


def test_cli_global_disc_text_and_json(capsys, tmp_path) -> None:
    """The table and the documented JSON keys; long nested surds print rounded in text
    unless --full-exact, in full in JSON."""
    import json

    from exactcap.cli import main
    from tests.helpers import ROOT

    notched = str(ROOT / "examples" / "notched-rectangle.json")
    assert main(["analyse", notched, "--radius", "1/10", "--global"]) == 0
    text = capsys.readouterr().out
    assert "lower <= d+ <= upper" in text and "961/25  961/25" in text
    assert main(["analyse", notched, "--radius", "2", "--global", "--json"]) == 0
    (grasp,) = json.loads(capsys.readouterr().out)["grasps"]
    capture = grasp["capture"]
    assert capture["exact"] and capture["lower"]["exact"] == capture["upper"]["exact"] == "10"
    assert set(capture) >= {"lower", "upper", "exact", "bottleneck", "width", "rule"}
    assert grasp["interval"]["hi"] is None and "local" in grasp["interval"]
    fork = str(ROOT / "examples" / "fork.json")
    assert main(["analyse", fork, "--radius", "1/4"]) == 0
    short = capsys.readouterr().out
    assert "~9.245236642" in short and max(len(line) for line in short.splitlines()) < 300
    assert main(["analyse", fork, "--radius", "1/4", "--full-exact"]) == 0
    assert "sqrt(331157/8836" in capsys.readouterr().out
    assert main(["analyse", fork, "--radius", "1/4", "--json"]) == 0
    assert "sqrt(331157/8836" in capsys.readouterr().out


def test_cli_arc_samples_is_the_refinement_budget(capsys, tmp_path) -> None:
    """``--arc-samples 0`` stops every bracket at the first round's samples; a budget lets
    the refinement add samples (never more than asked) and never widens a bracket: the
    same brackets as the API's ``max_samples``."""
    import json

    from exactcap.cli import main

    path = tmp_path / "star12.json"
    path.write_text(json.dumps({"vertices": STAR12}))
    base = ["analyse", str(path), "--radius", "1/2", "--global", "--json", "--tolerance", "1e-12"]
    captured = {}
    for budget in (0, 48):
        assert main([*base, "--arc-samples", str(budget)]) == 0
        document = json.loads(capsys.readouterr().out)
        captured[budget] = [g["capture"] for g in document["grasps"] if "capture" in g]
    initial = {c["arc_samples"] for c in captured[0]}
    assert len(initial) == 1 and all(c["rounds"] == 1 for c in captured[0])
    for none, some in zip(captured[0], captured[48], strict=True):
        assert none["arc_samples"] <= some["arc_samples"] <= none["arc_samples"] + 48
        assert some["width"] <= none["width"] + 1e-15
    api = disc_captures(
        analyse_disc(Polygon(STAR12), Fraction(1, 2)), tolerance=Fraction(1, 10**12), max_samples=48
    )
    assert [c.samples for c in api] == [c["arc_samples"] for c in captured[48]]
    pairs = zip(captured[0], captured[48], strict=True)
    assert any(some["arc_samples"] > none["arc_samples"] for none, some in pairs)
