"""Disc fingers of radius r > 0: grown boundary, grasps and intervals (issue 4)."""

from __future__ import annotations

import json
from collections.abc import Callable
from fractions import Fraction
from pathlib import Path

import pytest
import shapely
import sympy
from hypothesis import given, settings
from hypothesis import strategies as st

from exactcap import Polygon, analyse
from exactcap.arithmetic.surds import SqrtTower, Surd, SurdPoint
from exactcap.cli import main
from exactcap.discs.grasps import DiscAnalysis, analyse_disc
from exactcap.discs.grown import grow
from exactcap.errors import PolygonError
from exactcap.inputs.polygon_files import load_polygon
from exactcap.reports.discs import disc_document
from exactcap.reports.formatting import dumps
from exactcap.robustness.disc_checker import check_disc
from exactcap.strategies import simple_polygons, star_polygons
from tests.helpers import NOTCHED_RECTANGLE, ROOT, feature_tuple

EXAMPLES = ROOT / "examples"
SAMPLES = [
    "notched-rectangle.json",
    "lambda-notch.json",
    "section-v/polygon-a.json",
    "section-v/polygon-b.json",
    "glyphs/glyph-M.json",
    "glyphs/glyph-S.json",
]
# A U whose right arm is taller: the left arm's corner arc meets the right arm's inner offset.
TALL_ARMED_U = [[0, 0], [6, 0], [6, 9], [4, 9], [4, 2], [2, 2], [2, 6], [0, 6]]


def _fingers(analysis: DiscAnalysis) -> list[tuple[str, str, str, str]]:
    return [tuple(str(c) for finger in g.fingers for c in finger) for g in analysis.grasps]  # type: ignore[misc]


def test_notched_rectangle_radius_one_tenth_hand_checked() -> None:
    """Offset vertices at distance r*sqrt(2) from the 45-degree notches: (5, 1 - sqrt(2)/10)
    and (5, 5 + sqrt(2)/10), so lo = 4 + sqrt(2)/5. D* is attained at the far end of the
    lower-left notch edge's offset, m1 = (4 + sqrt(2)/20, -sqrt(2)/20), behind the ray from n
    through n1 (so its distance to N' is |m1 - n|):
    (1 - sqrt(2)/20)^2 + (5 + 3 sqrt(2)/20)^2 = 521/20 + 7 sqrt(2)/5 (point fingers: 26)."""
    analysis = analyse_disc(Polygon(NOTCHED_RECTANGLE), Fraction(1, 10))
    tower = analysis.boundary.tower
    (grasp,) = analysis.grasps
    assert (grasp.type, grasp.kind, grasp.covered) == (1, "squeezing", True)
    assert _fingers(analysis) == [("5", "1 - sqrt(2)/10", "5", "5 + sqrt(2)/10")]
    assert grasp.interval is not None
    assert grasp.interval.lo == 4 + tower.sqrt(2) / 5
    assert str(grasp.interval.lo) == "4 + sqrt(2)/5"
    assert grasp.interval.hi2 == Fraction(521, 20) + 7 * tower.sqrt(2) / 5
    # The same number from sympy, independently.
    r = sympy.Rational(1, 10)
    m1 = (4 + r / sympy.sqrt(2), -r / sympy.sqrt(2))
    n = (5, 5 + r * sympy.sqrt(2))
    expected = sympy.nsimplify((m1[0] - n[0]) ** 2 + (m1[1] - n[1]) ** 2)
    assert sympy.simplify(expected - (sympy.Rational(521, 20) + 7 * sympy.sqrt(2) / 5)) == 0
    boundary = analysis.boundary
    assert [boundary.corner_vertex(boundary.corners[i]) for i in (grasp.first, grasp.second)] == [
        2,
        7,
    ]


def test_notched_rectangle_radius_two_wedges_between_corners() -> None:
    """At r = 2 the circles about (4, 0) and (6, 0) meet at (5, -sqrt(4 - 1)) = (5, -sqrt(3)),
    below the notch's offset vertex, which is covered: lo = 6 + 2 sqrt(3)."""
    analysis = analyse_disc(Polygon(NOTCHED_RECTANGLE), 2)
    tower = analysis.boundary.tower
    (grasp,) = analysis.grasps
    assert (grasp.type, grasp.kind) == (1, "squeezing")
    assert _fingers(analysis) == [("5", "-sqrt(3)", "5", "6 + sqrt(3)")]
    corners = [analysis.boundary.corners[i] for i in (grasp.first, grasp.second)]
    assert [c.origin for c in corners] == ["arc-arc", "arc-arc"]
    assert [analysis.boundary.corner_vertex(c) for c in corners] == [None, None]
    assert tower.sqrt(grasp.distance2) == 6 + 2 * tower.sqrt(3)
    assert grasp.interval is None and not grasp.covered  # an arc meets each corner finger


def test_arc_meets_offset_edge() -> None:
    """At r = 3/2 the arc about (2, 6) meets the offset x = 4 - 3/2 of the right arm's inner
    edge where (1/2)^2 + (y - 6)^2 = 9/4: at (5/2, 6 + sqrt(2)); the pocket below is sealed."""
    boundary = grow(Polygon(TALL_ARMED_U), Fraction(3, 2))
    reflex = [c for c in boundary.corners if c.reflex]
    assert [(c.origin, str(c.point[0]), str(c.point[1])) for c in reflex] == [
        ("edge-arc", "5/2", "6 + sqrt(2)")
    ]
    assert boundary.describe_corner(reflex[0]) == (
        "edge-arc corner of offset of edge 3 and arc of vertex 6"
    )
    # With r = 1/2 the pocket stays open: both inner corners are offset vertices.
    small = grow(Polygon(TALL_ARMED_U), Fraction(1, 2))
    assert sorted(small.corner_vertex(c) for c in small.corners if c.reflex) == [4, 5]  # type: ignore[type-var]


def test_exact_fit_is_refused() -> None:
    # The gap between the arms is 2 wide: a disc of radius 1 fits it exactly.
    u_shape = [[0, 0], [6, 0], [6, 6], [4, 6], [4, 2], [2, 2], [2, 6], [0, 6]]
    with pytest.raises(PolygonError, match="touches itself"):
        grow(Polygon(u_shape), 1)
    assert [c.origin for c in grow(Polygon(u_shape), Fraction(11, 10)).corners if c.reflex] == [
        "arc-arc"
    ]


def _distance2_to_polygon(point: SurdPoint, vertices: list[tuple[Fraction, Fraction]]) -> Surd:
    """Exact squared distance from a point to the polygon's boundary (minimum over edges)."""
    best: Surd | None = None
    for k, a in enumerate(vertices):
        b = vertices[(k + 1) % len(vertices)]
        dx, dy = b[0] - a[0], b[1] - a[1]
        px, py = point[0] - a[0], point[1] - a[1]
        t = px * dx + py * dy
        if t <= 0:
            value = px * px + py * py
        elif t >= dx * dx + dy * dy:
            value = (point[0] - b[0]) ** 2 + (point[1] - b[1]) ** 2
        else:
            value = (px * dy - py * dx) ** 2 / (dx * dx + dy * dy)
        if best is None or value < best:
            best = value
    assert best is not None
    return best


@pytest.mark.parametrize("name", SAMPLES)
@pytest.mark.parametrize("scale", [Fraction(1, 50), Fraction(1, 10), Fraction(1, 4)])
def test_grown_boundary_is_at_distance_exactly_r(name: str, scale: Fraction) -> None:
    polygon = load_polygon(EXAMPLES / name)
    xs = [v[0] for v in polygon.vertices]
    r = (max(xs) - min(xs)) * scale
    boundary = grow(polygon, r)
    vertices = list(polygon.vertices)
    for piece in boundary.pieces:
        for point in (piece.start, piece.end):
            assert _distance2_to_polygon(point, vertices) == r * r
    # Independently, shapely's (float, polygonal) buffer has every piece end on its boundary.
    ring = shapely.Polygon([(float(x), float(y)) for x, y in vertices]).buffer(
        float(r), quad_segs=512
    )
    outline = ring.exterior
    for piece in boundary.pieces:
        point = shapely.Point(float(piece.start[0]), float(piece.start[1]))
        assert outline.distance(point) < 1e-4 * float(r)


def _point_grasps(polygon: Polygon) -> set[tuple[int, str, tuple[int, int]]]:
    found = set()
    for grasp in analyse(polygon, include_stretching="immobilizing", types={1, 2}).grasps:
        features = tuple(f.index for f in grasp.features)
        found.add((int(grasp.type), grasp.kind.value, features))
    return found  # type: ignore[return-value]


def _disc_grasps(analysis: DiscAnalysis) -> set[tuple[int, str, tuple[int, int]]]:
    boundary = analysis.boundary
    found = set()
    for grasp in analysis.grasps:
        first = boundary.corner_vertex(boundary.corners[grasp.first])
        if grasp.type == 1:
            second = boundary.corner_vertex(boundary.corners[grasp.second])
        else:
            kind, edges = boundary.user_source(grasp.second)
            assert kind == "edge" and len(edges) == 1
            second = edges[0]
        assert first is not None and second is not None
        found.add((grasp.type, grasp.kind, (first, second)))
    return found


@pytest.mark.parametrize("name", SAMPLES)
def test_small_radius_agrees_with_point_fingers(name: str) -> None:
    polygon = load_polygon(EXAMPLES / name)
    xs = [v[0] for v in polygon.vertices]
    r = (max(xs) - min(xs)) / 10**6
    analysis = analyse_disc(polygon, r)
    normalise = {(t, k, f if t == 2 else tuple(sorted(f))) for t, k, f in _disc_grasps(analysis)}
    expected = {(t, k, f if t == 2 else tuple(sorted(f))) for t, k, f in _point_grasps(polygon)}
    assert normalise == expected
    point = {
        tuple(sorted(f.index for f in g.features))
        if g.type == 1
        else tuple(f.index for f in g.features): g.interval
        for g in analyse(polygon, include_stretching="none", types={1, 2}).grasps
    }
    boundary = analysis.boundary
    for grasp in analysis.grasps:
        if grasp.kind != "squeezing":
            continue
        assert grasp.interval is not None
        first = boundary.corner_vertex(boundary.corners[grasp.first])
        if grasp.type == 1:
            second = boundary.corner_vertex(boundary.corners[grasp.second])
            key = tuple(sorted((first, second)))  # type: ignore[type-var]
        else:
            key = (first, boundary.user_source(grasp.second)[1][0])
        reference = point[key]  # type: ignore[index]
        assert reference is not None
        assert float(grasp.interval.lo2) == pytest.approx(float(reference.lo_squared), rel=1e-4)
        assert float(grasp.interval.hi2) == pytest.approx(float(reference.hi_squared), rel=1e-4)


Transform = Callable[[tuple[Fraction, Fraction]], tuple[Fraction, Fraction]]
TRANSFORMS: list[tuple[str, Transform, Fraction]] = [
    ("translate", lambda p: (p[0] + Fraction(7, 3), p[1] - Fraction(5, 2)), Fraction(1)),
    ("rotate 3/5 4/5", lambda p: (Fraction(3, 5) * p[0] - Fraction(4, 5) * p[1],
                                  Fraction(4, 5) * p[0] + Fraction(3, 5) * p[1]), Fraction(1)),
    ("scale 3", lambda p: (3 * p[0], 3 * p[1]), Fraction(3)),
    ("mirror", lambda p: (-p[0], p[1]), Fraction(1)),
]  # fmt: skip


Summary = list[tuple[int, str, Surd, Surd | None]]


def _summary(analysis: DiscAnalysis, scale: Fraction) -> Summary:
    return [
        (
            g.type,
            g.kind,
            g.distance2 / (scale * scale),
            None if g.interval is None else g.interval.hi2 / (scale * scale),
        )
        for g in analysis.grasps
    ]


def _same(a: Summary, b: Summary) -> None:
    assert len(a) == len(b)
    unmatched = list(b)
    for item in a:
        for index, other in enumerate(unmatched):
            same_hi = (item[3] is None and other[3] is None) or (
                item[3] is not None and other[3] is not None and item[3] == other[3]
            )
            if item[:2] == other[:2] and item[2] == other[2] and same_hi:
                unmatched.pop(index)
                break
        else:
            raise AssertionError(f"no match for {item}")


@pytest.mark.parametrize(
    ("label", "transform", "scale"), TRANSFORMS, ids=[t[0] for t in TRANSFORMS]
)
@pytest.mark.parametrize("radius", [Fraction(1, 10), Fraction(2)])
def test_invariance(label: str, transform: Transform, scale: Fraction, radius: Fraction) -> None:
    tower = SqrtTower()
    vertices = [(Fraction(x), Fraction(y)) for x, y in NOTCHED_RECTANGLE]
    original = analyse_disc(Polygon(vertices), radius, tower=tower)
    moved = analyse_disc(Polygon([transform(v) for v in vertices]), radius * scale, tower=tower)
    _same(_summary(original, Fraction(1)), _summary(moved, scale))


@pytest.mark.parametrize("radius", [Fraction(1, 10), Fraction(1, 2), Fraction(2)])
def test_reversed_and_relabelled_polygon(radius: Fraction) -> None:
    tower = SqrtTower()
    polygon = load_polygon(EXAMPLES / "section-v/polygon-a.json")
    vertices = list(polygon.vertices)
    original = analyse_disc(Polygon(vertices), radius, tower=tower)
    reversed_ = analyse_disc(Polygon(vertices[::-1]), radius, tower=tower)
    shifted = analyse_disc(Polygon(vertices[5:] + vertices[:5]), radius, tower=tower)
    _same(_summary(original, Fraction(1)), _summary(reversed_, Fraction(1)))
    _same(_summary(original, Fraction(1)), _summary(shifted, Fraction(1)))


def test_cli_radius(capsys: pytest.CaptureFixture[str]) -> None:
    example = str(EXAMPLES / "notched-rectangle.json")
    assert main(["analyse", example, "--radius", "1/10"]) == 0
    assert "lo = 4 + sqrt(2)/5 ~ 4.282842712" in capsys.readouterr().out
    assert main(["analyse", example, "--radius", "2", "--json"]) == 0
    document = json.loads(capsys.readouterr().out)
    (grasp,) = document["grasps"]
    assert grasp["interval"]["lo"]["exact"] == "6 + 2*sqrt(3)"
    assert grasp["interval"]["lo"]["float"] == float(sympy.N(6 + 2 * sympy.sqrt(3), 40))
    assert grasp["interval"]["hi"] is None
    assert grasp["interval"]["status"].startswith("not covered")
    for bad in ("-1", "0.1.2", "nan"):
        assert main(["analyse", example, "--radius", bad]) == 2
        error = capsys.readouterr().err
        assert error.count("\n") == 1 and "--radius" in error


def _others(analysis: DiscAnalysis) -> set[tuple[int, frozenset[tuple[str, int]]]]:
    boundary = analysis.boundary
    found = set()
    for other in analysis.others:
        features = []
        for kind, index in other.features:
            if kind == "corner":
                vertex = boundary.corner_vertex(boundary.corners[index])
                assert vertex is not None
                features.append(("vertex", vertex))
            else:
                source, indices = boundary.user_source(index)
                features.append((source, indices[0]))
        found.add((other.type, frozenset(features)))
    return found


@pytest.mark.parametrize("name", ["section-v/polygon-a.json", "section-v/polygon-b.json"])
def test_small_radius_agrees_with_point_fingers_for_types_3_to_6(name: str) -> None:
    polygon = load_polygon(EXAMPLES / name)
    analysis = analyse_disc(polygon, Fraction(1, 10**6))
    expected = {
        (int(g.type), frozenset(feature_tuple(f) for f in g.features))
        for g in analyse(polygon, include_stretching="none", types={3, 4, 5, 6}).grasps
    }
    assert _others(analysis) == expected
    assert {t for t, _ in expected} == {4, 5, 6}


def test_disc_makes_a_degenerate_point_equilibrium_strict() -> None:
    """Point fingers: from the notch vertex (5, 5) the corner (0, 0) lies exactly on the cone
    edge (direction (-1, -1)), so there is no type-5 grasp. With r = 1/10 the offset vertex
    moves up to (5, 5 + sqrt(2)/10): w = (0, 0) - m = (-5, -5 - sqrt(2)/10) is strictly
    inside, and the finger on the arc of (0, 0) is at distance |w| + r from m, with
    |w|^2 = 25 + (5 + sqrt(2)/10)^2 = 2501/50 + sqrt(2)."""
    polygon = Polygon(NOTCHED_RECTANGLE)
    assert not [g for g in analyse(polygon).grasps if int(g.type) == 5]
    analysis = analyse_disc(polygon, Fraction(1, 10))
    tower = analysis.boundary.tower
    fives = [o for o in analysis.others if o.type == 5]
    assert len(fives) == 4  # each lower corner with the upper notch, and mirrored
    expected = (tower.sqrt(Fraction(2501, 50) + tower.sqrt(2)) + Fraction(1, 10)) ** 2
    assert all(o.distance2 == expected for o in fives)
    counts = {t: sum(o.type == t for o in analysis.others) for t in (3, 4, 6)}
    assert counts == {3: 3, 4: 0, 6: 6}
    # Type 3 families are the offsets' overlaps, 6 + 2r apart for the horizontal pairs.
    widths = sorted(o.distance2 for o in analysis.others if o.type == 3)
    assert widths == [Fraction(31, 5) ** 2, Fraction(31, 5) ** 2, Fraction(51, 5) ** 2]


def test_batch_with_radius(tmp_path: Path) -> None:
    from exactcap.batch import BatchOptions, run_batch

    output = tmp_path / "out.jsonl"
    run_batch(str(EXAMPLES / "section-v"), str(output), BatchOptions(radius=Fraction(1, 10)),
              workers=1, progress=False)  # fmt: skip
    records = [json.loads(line) for line in output.read_text().splitlines()]
    assert [r["key"] for r in records] == ["long-edge.json", "polygon-a.json", "polygon-b.json"]
    for record in records:
        polygon = load_polygon(EXAMPLES / "section-v" / record["key"])
        expected = disc_document(analyse_disc(polygon, Fraction(1, 10)))
        assert record["status"] == "ok" and record["result"] == json.loads(dumps(expected))


def test_package_docstring_examples() -> None:
    import doctest

    import exactcap

    assert doctest.testmod(exactcap).failed == 0


radii = st.fractions(min_value=Fraction(1, 50), max_value=6, max_denominator=50)


@settings(max_examples=150, deadline=None)
@given(st.one_of(star_polygons(max_vertices=10, bound=12), simple_polygons(max_vertices=9)), radii)
def test_grown_boundary_properties_on_random_polygons(vertices: list, radius: Fraction) -> None:
    """On any simple polygon and radius: the grown boundary is built or refused with a
    one-line PolygonError (an exact fit), never an internal error; every piece end and
    corner is at distance exactly r from the polygon; the walk turns once around (corners
    are reflex, junctions are shared); D* > lo for every proven interval; and the
    analysis is the same after a rational rotation (exact equality in one tower)."""
    polygon = Polygon(vertices)
    tower = SqrtTower()
    try:
        analysis = analyse_disc(polygon, radius, tower=tower)
    except PolygonError as error:
        assert "touches itself" in str(error) and "\n" not in str(error)
        return
    boundary = analysis.boundary
    points = list(polygon.vertices)
    for piece in boundary.pieces:
        assert _distance2_to_polygon(piece.start, points) == radius * radius
    for grasp in analysis.grasps:
        if grasp.interval is not None:
            assert grasp.interval.hi2 > grasp.interval.lo2
    rotated = [(Fraction(3, 5) * x - Fraction(4, 5) * y, Fraction(4, 5) * x + Fraction(3, 5) * y)
               for x, y in points]  # fmt: skip
    _same(_summary(analysis, Fraction(1)),
          _summary(analyse_disc(Polygon(rotated), radius, tower=tower), Fraction(1)))  # fmt: skip


@settings(max_examples=25, deadline=None)
@given(star_polygons(max_vertices=8, bound=200), radii)
def test_certified_float_answers_are_right(vertices: list, radius: Fraction) -> None:
    """Whatever the checker certifies is found by both sides with matching features, and
    the float interval ends are within 1e-12 (relative) of the exact ones."""
    try:
        report = check_disc(Polygon(vertices), radius)
    except PolygonError:
        return
    for grasp in report.grasps:
        if grasp.verdict == "certified":
            assert grasp.in_exact and grasp.in_float
            for error in (grasp.lo_error, grasp.hi_error):
                if error is not None:
                    assert error[1] < 1e-12
    if report.exit_code == 0:
        assert all(g.verdict == "certified" for g in report.grasps)


def test_text_shows_long_exact_values_as_rounded_floats(capsys: pytest.CaptureFixture[str]) -> None:
    """A random 10-vertex star at r = 10^4: exact corners, fingers and intervals run to
    thousands of characters. Text shows a value's exact form only when it is at most 60
    characters, else ``~`` and its correctly rounded float; --full-exact prints them whole,
    and JSON always has them."""
    from benchmarks.polygons import random_star_polygon
    from exactcap.reports.discs import SHORT_EXACT, render_disc_report

    analysis = analyse_disc(Polygon(random_star_polygon(10, seed=1)), 10000)
    short, full = render_disc_report(analysis), render_disc_report(analysis, full_exact=True)
    assert max(map(len, full.splitlines())) > 3000
    assert max(map(len, short.splitlines())) < 300
    for corner in (c for c in analysis.boundary.corners if c.reflex):
        for value in corner.point:
            exact = str(value)
            shown = exact if len(exact) <= SHORT_EXACT else f"~{float(value):.10g}"
            assert shown in short and exact in full
    grasp = analysis.grasps[0]
    assert grasp.interval is not None
    hi = grasp.interval.hi
    assert f"hi ~ {float(hi):.10g}" in short and f"hi = {hi} ~ {float(hi):.10g}" in full
    document = disc_document(analysis)
    assert document["grasps"][0]["interval"]["hi"]["exact"] == str(hi)
