"""The certified bracket of the disc-finger release opening (issue 19's stretching grasps).

Hand-worked case, the dovetail ``[[-10, -4], [10, -4], [10, 10], [2, 10], [5, 0], [-5, 0],
[-2, 10], [-10, 10]]``: a cavity with floor ``y = 0`` from ``(-5, 0)`` to ``(5, 0)`` whose
walls lean inwards to the mouth ``(-2, 10)``-``(2, 10)``. The stretching grasp holds the disc
centres in the two floor corners, pushing apart. With point fingers ``d- = 100 / sqrt(109)``
(``analyse --global``): the distance from ``(-5, 0)`` to the line of the right wall, whose
direction is ``(-3, 10)``. For discs of radius ``r`` (while ``r`` leaves the mouth open):

* the left centre's corner ``b`` is where the offsets of the floor (``y = r``) and of the
  left wall meet. The left wall's line through ``(-5, 0)`` along ``(3, 10)`` has the inward
  unit normal ``(10, -3) / sqrt(109)``, so ``10 (b_x + 5) - 3 r = r sqrt(109)``:
  ``b = (-5 + r (3 + sqrt(109)) / 10, r)``;
* its distance to the right wall's line (through ``(5, 0)``, normal ``(10, 3) / sqrt(109)``)
  is ``|10 (b_x - 5) + 3 r| / sqrt(109) = (100 - 6 r - r sqrt(109)) / sqrt(109)``, and to
  that line's offset ``r`` less: ``D(r) = (100 - 6 r) / sqrt(109) - 2 r``;
* *a release at ``D(r)``*: keep ``b`` at its corner and slide the right centre from its
  corner up the right wall's offset and out through the mouth. Its distance to ``b`` falls
  to ``D(r)`` at the foot of the perpendicular from ``b`` (on the offset segment: ``t = 30 /
  109`` of the wall at ``r = 0``) and grows again beyond it, all the way out: ``d- >= D(r)``.
* *held above ``D(r)``*: the centres' free region in the cavity is the cavity shrunk by
  ``r``, a trapezoid with the same wall directions whose floor corners are the grasp (the
  mouth's corners become arcs, away from the bottleneck), so the point-finger argument
  applies to it unchanged; at ``r = 0`` exactcap's exact, complete point-finger sweep
  gives ``100 / sqrt(109) = D(0)`` (checked below), the distance from a floor corner to the
  far wall's line. This side is by that analogy, not derived here step by step.

So ``d-(r) = D(r)`` for ``r`` from ``1/1000`` to ``1``, and ``D(r) -> 100 / sqrt(109)``. The
corners are surd points the approximations move by ``r 2^-52``: the bracket is not exact
but closes to a relative width far below ``1e-12``.
"""

from __future__ import annotations

import json
import math
import random
from fractions import Fraction

import pytest

from exactcap import Polygon, analyse
from exactcap.cages import disc_capture
from exactcap.cages.disc_capture import NO_MOVE
from exactcap.cages.disc_release import disc_releases, stretching_grasps
from exactcap.cages.release import StretchingSink, release_openings
from exactcap.discs.grasps import analyse_disc
from tests.cages.test_disc_capture import MOTIONS, _moved

DOVETAIL = [[-10, -4], [10, -4], [10, 10], [2, 10], [5, 0], [-5, 0], [-2, 10], [-10, 10]]


def hand_value2(tower, r: Fraction):
    """``D(r)^2`` of the module docstring, exactly in the boundary's surd tower."""
    root109 = tower.sqrt(tower(109))
    value = tower(100 - 6 * r) / root109 - tower(2 * r)
    return value * value


@pytest.mark.parametrize("radius", ["1/1000", "1/10", "1/2", "1"])
def test_dovetail_release_is_the_hand_value(radius: str) -> None:
    r = Fraction(radius)
    analysis = analyse_disc(Polygon(DOVETAIL), r)
    (release,) = disc_releases(analysis)
    assert release.upper is not None
    expected = hand_value2(analysis.boundary.tower, r)
    assert (
        (release.lower.squared - expected).sign() <= 0 <= (release.upper.squared - expected).sign()
    )
    assert release.converged and release.reason is None
    assert float(release.width or 0) <= 1e-12 * float(release.upper.value)
    assert release.lower.attained_by == release.upper.attained_by == "release"
    assert (release.upper.squared - release.grasp.distance2).sign() < 0  # below |g|


def test_small_radius_approaches_the_point_finger_release() -> None:
    """r -> 0: the disc bracket tends to the point-finger sweep's 100 / sqrt(109)."""
    polygon = Polygon(DOVETAIL)
    point = analyse(polygon)
    (row,) = [
        k for k, g in enumerate(point.grasps) if g.kind.value == "stretching" and g.immobilizing
    ]
    grasp = point.grasps[row]
    ring = polygon.ring
    ring_of = {u: k for k, u in enumerate(ring.user_vertex)}
    first, second = (ring_of[f.index] for f in grasp.features)  # type: ignore[attr-defined]
    (opening,) = release_openings(ring, [StretchingSink(first, second)])
    assert opening.squared == Fraction(10000, 109)
    r = Fraction(1, 10**4)
    (release,) = disc_releases(analyse_disc(polygon, r))
    value = math.sqrt(opening.squared)
    assert release.upper is not None
    assert value - 3 * float(r) <= float(release.lower.value) <= value
    assert value - 3 * float(r) <= float(release.upper.value) <= value


def undercut(seed: int) -> list[list[int]]:
    """A random polygon with an undercut cavity (so a stretching grasp): the dovetail with
    its four cavity corners and outer box moved at random, integers, reproducible."""
    rng = random.Random(seed)
    floor_left, floor_right = -rng.randint(5, 7), rng.randint(5, 7)
    mouth_left, mouth_right = floor_left + rng.randint(3, 4), floor_right - rng.randint(3, 4)
    depth, tilt = rng.randint(5, 8), rng.randint(-1, 1)
    return [
        [-12, -5], [12, -5], [12, depth + 2], [mouth_right, depth + 2],
        [floor_right, tilt], [floor_left, 0], [mouth_left, depth + 2], [-12, depth + 2],
    ]  # fmt: skip


@pytest.mark.parametrize("seed", range(4))
@pytest.mark.parametrize("radius", [Fraction(1, 20), Fraction(1, 2)])
def test_random_undercuts_are_bracketed_below_the_grasp(seed: int, radius: Fraction) -> None:
    analysis = analyse_disc(Polygon(undercut(seed)), radius)
    releases = disc_releases(analysis, max_samples=16)
    assert len(releases) == len(stretching_grasps(analysis)) >= 1
    for release in releases:
        assert release.upper is not None
        assert (release.upper.squared - release.lower.squared).sign() >= 0
        assert (release.grasp.distance2 - release.upper.squared).sign() >= 0
        assert release.lower.attained_by in ("release", "move")


@pytest.mark.parametrize(("cos", "sin", "shift"), MOTIONS)
def test_brackets_are_invariant_under_rigid_motions(cos, sin, shift) -> None:
    """A rotated and translated copy brackets the same d-: the two brackets overlap, and
    both hold the hand value."""
    r = Fraction(1, 10)
    (a,) = disc_releases(analyse_disc(Polygon(DOVETAIL), r))
    copy = analyse_disc(Polygon(_moved(DOVETAIL, cos, sin, shift)), r)
    (b,) = disc_releases(copy)
    assert a.upper is not None and b.upper is not None
    assert float(a.lower.squared) <= float(b.upper.squared) * (1 + 1e-12)
    assert float(b.lower.squared) <= float(a.upper.squared) * (1 + 1e-12)
    expected = hand_value2(copy.boundary.tower, r)
    assert (b.lower.squared - expected).sign() <= 0 <= (b.upper.squared - expected).sign()


def test_a_move_that_leaves_the_free_space_gives_the_trivial_lower_end(monkeypatch) -> None:
    """Without a certified move onto the outer polygon the lower end is 0 (d- >= 0 always)
    and the reason is given; the upper end stands."""
    # the moves are checked where every bracket's are: GraspMarks.check_moves
    monkeypatch.setattr(disc_capture, "segment_clear", lambda *args: False)
    (release,) = disc_releases(analyse_disc(Polygon(DOVETAIL), Fraction(1, 10)), max_rounds=1)
    assert release.lower.squared.sign() == 0 and release.lower.attained_by == "nothing"
    assert release.reason == NO_MOVE and not release.converged
    assert release.upper is not None and release.upper.attained_by == "release"


def test_cli_global_disc_release_text_and_json(capsys, tmp_path) -> None:
    from exactcap.cli import main
    from exactcap.reports.disc_capture import RELEASE_RULE

    path = tmp_path / "dovetail.json"
    path.write_text(json.dumps({"vertices": DOVETAIL}))
    assert main(["analyse", str(path), "--radius", "1/10", "--global"]) == 0
    text = capsys.readouterr().out
    assert "release opening d- of the disc centres" in text and "9.320793275" in text
    assert main(["analyse", str(path), "--radius", "1/10", "--global", "--json"]) == 0
    grasps = json.loads(capsys.readouterr().out)["grasps"]
    (stretching,) = [g for g in grasps if g.get("kind") == "stretching"]
    release = stretching["release"]
    assert release["rule"] == RELEASE_RULE and release["converged"]
    assert set(release) >= {"lower", "upper", "exact", "width", "bottleneck", "rounds"}
    assert release["lower"]["float"] == pytest.approx(9.320793275098245, rel=1e-12)
    assert all("release" not in g for g in grasps if g.get("kind") == "squeezing")
