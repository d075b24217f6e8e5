"""Whole-polygon openings: capture and convergence (squeezing), release (stretching).

Hand-worked polygons first (each answer derived in its test's docstring), including the
counterexample to "paper interval within convergence interval"; then the properties that do
hold (paper hi <= capture, paper hi <= contact-space convergence, convergence <= capture <=
contact-only capture, invariance under exact similarities); then the pieces: the
free-space triangulation and the merge sweep. The independent grid validation is in
``tests/cages/test_escape_grid.py`` (slow).
"""

from __future__ import annotations

import itertools
import json
from collections.abc import Sequence
from dataclasses import replace
from fractions import Fraction

import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from exactcap import GraspKind, Polygon, analyse
from exactcap.analysis import Analysis
from exactcap.cages.analysis import global_results
from exactcap.cages.capture import (
    FreeSpaceCover,
    GlobalOpenings,
    GraspSink,
    global_openings,
    grasp_sinks,
    ranked_sinks,
)
from exactcap.cages.contact_space import contact_openings
from exactcap.cages.free_space import Triangulation, triangulate_free_space
from exactcap.cages.merge_tree import exact_order, sweep_merges
from exactcap.cages.release import StretchingSink, VertexPairCover, release_openings
from exactcap.cli import main
from exactcap.errors import InvariantError
from tests.grasps.test_metamorphic import Similarity, polygons, similarities
from tests.helpers import NOTCHED_RECTANGLE, ROOT, as_fractions, point_location

EXAMPLES = ROOT / "examples"


def _example(name: str) -> list[list[int]]:
    vertices: list[list[int]] = json.loads((EXAMPLES / f"{name}.json").read_text())["vertices"]
    return vertices


#: Two spikes pointing left, the lower one shorter, with a valley between them whose root
#: V = (3, -5) lies deep under the upper spike's thick root (see test_fork_...).
FORK = _example("fork")
#: A block with a dovetail cavity opening upwards: a stretching grasp at its floor corners.
DOVETAIL = _example("dovetail")
#: A bar 6 thick with two notch pairs and a flange at each end (1 thick, 12 tall).
FLANGED_BAR = _example("flanged-bar")
C_SHAPE = [[0, 0], [12, 0], [12, 5], [4, 4], [4, 8], [12, 7], [12, 12], [0, 12]]
#: A rectangle with a thin spike lying on its bottom, a slot above it, and a deep top notch.
OVERHANG_NOTCH = _example("overhang-notch")


def _contact(analysis: Analysis) -> list[GlobalOpenings]:
    return contact_openings(analysis.polygon.ring, ranked_sinks(analysis))


def _points(*pairs: tuple[int | str, int | str]) -> set[tuple[Fraction, Fraction]]:
    return {(Fraction(x), Fraction(y)) for x, y in pairs}


def test_notched_rectangle_capture_opening_is_six() -> None:
    """The one type-1 grasp, fingers (5, 1) and (5, 5), paper interval [4, sqrt(26)].

    To escape, the fingers must get round an end of the rectangle: they stay on opposite
    sides of it until then, and at either end the top and bottom edges are 6 apart, so
    d+ >= 6; sliding both fingers out of the notches and along the flat parts to an end
    keeps them at most 6 apart (the type-3 families of edges 0, 8 and 3, 5 at distance 6
    are the saddle), so d+ = 6 > D* = 5.099. There is no other minimum, so the convergence
    opening is the capture opening and the merge is the escape.
    """
    analysis = analyse(Polygon(NOTCHED_RECTANGLE))
    (grasp,) = analysis.ranked
    (openings,) = global_openings(analysis)
    assert grasp.interval is not None and grasp.interval.hi_squared == 26
    assert openings.capture.squared == 36
    assert openings.convergence.squared == 36
    assert openings.meets == "escape"
    (top, bottom) = sorted(openings.capture.fingers, key=lambda p: -p[1])
    assert top[1] == 6 and bottom[1] == 0 and top[0] == bottom[0]  # across a flat part


def test_fork_contact_only_search_overstates_capture() -> None:
    """The handle-like case: a finger must leave the boundary to escape cheaply.

    Vertices: P = (2, 1), A = (0, 0) (concave), T1 = (-6, 2) (the upper spike's tip),
    V = (3, -5) (the valley's root), T2 = (-5, -4) (the lower spike's tip), B = (3, -6),
    then the block. The type-2 grasp: A with edge 4 (T2 -> B), foot (-21/17, -84/17).

    True d+ = D* = 17/sqrt(10). Lower bound: the paper's theorem (no escape below D*);
    D*^2 = 289/10 is the squared distance from T2 to the line of edge A -> T1, direction
    (-3, 1): (T2.x + 3 T2.y)^2 / 10 = 17^2 / 10. Upper bound, an explicit escape: slide the
    fingers linearly to T2 and to the foot F = (-33/10, 11/10) of T2 on A -> T1 (the
    distance is convex along a linear motion, so it peaks at an end: max(d0, |F - T2|) =
    17/sqrt(10)); move the lower finger straight towards F, across the valley's mouth, until
    it meets the upper spike's underside (the distance only falls); then slide both to the
    tip T1 along the two sides of the upper spike (again at most the start). So d+ = D*.

    Contact-only: on the boundary the lower finger cannot cross the valley; after rounding
    T2 it must reach the valley's root V, and the upper finger is then at best at the foot
    (2/5, 1/5) on edge P -> A: squared distance cross((2, 1), V - A)^2 / 5 = 13^2 / 5, which
    the contact search reports (13/sqrt(5) = 5.81 > 5.38). The grid search in
    tests/cages/test_escape_grid.py finds a real escape below 5.81, so 169/5 is not d+.
    """
    analysis = analyse(Polygon(FORK))
    (grasp,) = [g for g in analysis.ranked if g.features[0].index == 1]
    index = list(analysis.ranked).index(grasp)
    assert grasp.fingers == ((0, 0), (Fraction(-21, 17), Fraction(-84, 17)))
    assert grasp.interval is not None and grasp.interval.hi_squared == Fraction(289, 10)
    free = global_openings(analysis)[index]
    contact = _contact(analysis)[index]
    assert free.capture.squared == Fraction(289, 10)
    assert set(free.capture.fingers) == _points((-5, -4), ("-33/10", "11/10"))
    assert contact.capture.squared == Fraction(169, 5)
    assert set(contact.capture.fingers) == _points((3, -5), ("2/5", "1/5"))


def test_flanged_bar_basins_merge_before_the_escape() -> None:
    """Two notch pairs in a bar 6 thick, with a flange (1 thick, y from -3 to 9) at each end.

    Convergence: between the notches the fingers are on opposite sides of the bar, whose
    faces are 6 apart, so the basins meet at 6 (sliding along the flat middle costs exactly
    6): convergence^2 = 36, and each grasp's basin meets the other's. Capture: the escape
    goes over a flange; the cheapest order takes the top finger over the flange first while
    the bottom one waits in the corner (20, 0): at the outer top corner (21, 9) they are
    sqrt(1 + 81) apart, and then the bottom finger rounds the flange's foot (closer). So
    capture^2 = 82, well above the convergence opening.
    """
    analysis = analyse(Polygon(FLANGED_BAR))
    assert [[f.index for f in g.features] for g in analysis.ranked] == [[4, 19], [7, 16]]
    first, second = global_openings(analysis)
    for this, other in ((first, 1), (second, 0)):
        assert this.convergence.squared == 36
        assert this.meets == "grasp" and this.other_grasp == other
        assert this.capture.squared == 82
    assert set(first.capture.fingers) == _points((21, 9), (20, 0))


def test_dovetail_release_opening() -> None:
    """Stretching type 1 at the cavity's floor corners (5, 0) and (-5, 0), 10 apart.

    Hold the finger at (5, 0) and slide the other up the left wall, from (-5, 0) along
    (3, 10) to the mouth (-2, 10) and out: its distance to (5, 0) is least at the foot of
    (5, 0) on that wall, cross((3, 10), (10, 0))^2 / 109 = 100^2 / 109, then grows. So
    d-^2 >= 10000/109; the sweep finds nothing better (and the grid in the slow suite finds
    no release above it).
    """
    analysis = analyse(Polygon(DOVETAIL))
    results = global_results(analysis)
    ((row, opening),) = results.release.items()
    assert [f.index for f in analysis.grasps[row].features] == [4, 5]
    assert opening.squared == Fraction(10000, 109)
    assert (Fraction(5), Fraction(0)) in opening.fingers


def test_c_shape_release_opening() -> None:
    """Stretching type 1 at (4, 4) and (4, 8) (``test_grasps``'s flared C), 4 apart.

    Hold (4, 4) and slide the other finger along the arm's underside (4, 8) + t (8, -1):
    squared distance 65 t^2 - 8 t + 16, least at t = 4/65 where it is 16 - 16/65 =
    1024/65, then growing to the mouth. The sweep finds exactly that bottleneck.
    """
    analysis = analyse(Polygon(C_SHAPE))
    (opening,) = global_results(analysis).release.values()
    assert opening.squared == Fraction(1024, 65)
    assert set(opening.fingers) == _points((4, 4), ("292/65", "516/65"))


def test_overhang_notch_converges_below_the_paper_interval() -> None:
    """The issue's "paper interval within convergence interval" is false in free space.

    Vertices 0-3, (0, 0), (8, 0), (1, 1), (15, 0), make a thin spike lying on the bottom
    (tip v1 = (8, 0)) with a thin slot above it, between the spike's top (edge 1) and edge 2,
    closed at v2 = (1, 1) and open to the right. Grasp A: v7 = (7, 17) with edge 2, the
    lower finger inside the slot. Paper IV-B: D*^2 = |v2 - v7|^2 = 36 + 256 = 292, the
    edge finger having to reach the end v2 of its edge: a contact-space argument, and the
    contact-only sweep agrees (its convergence opening is 292). But a point finger can leave
    edge 2 through free space: slide under edge 2 to the slot's mouth, slip round the tip v1
    (|v1 - v7|^2 = 1 + 289 = 290) and onto the spike's underside, edge 0, to (7, 0): grasp B,
    d^2 = 289. Every step is checked below, exactly, by the test helpers' own geometry. So
    at any opening in [sqrt(290), sqrt(292)) grasp A's component holds grasp B, and
    squeezing from there may end in B: A's convergence opening is sqrt(290), below the
    paper's D*. (Both stay caged: the capture opening is sqrt(338).)
    """
    from tests.escape_grid import _crosses_interior

    vertices = OVERHANG_NOTCH
    analysis = analyse(Polygon(vertices))
    grasps = {tuple(f.index for f in g.features): i for i, g in enumerate(analysis.ranked)}
    a, b = grasps[(7, 2)], grasps[(7, 0)]
    grasp_a = analysis.ranked[a]
    assert grasp_a.interval is not None and grasp_a.interval.hi_squared == 292
    openings = global_openings(analysis)[a]
    assert openings.convergence.squared == 290 and openings.meets == "grasp"
    assert openings.other_grasp == b
    assert openings.capture.squared == 338
    assert _contact(analysis)[a].convergence.squared == 292
    # The motion: the upper finger stays at v7, the lower one goes foot -> (8, 1/4) -> tip
    # -> (7, 0). Along a straight move the distance is convex: it peaks at an end.
    assert grasp_a.fingers is not None
    top = grasp_a.fingers[0]
    assert top == (7, 17)
    path = [grasp_a.fingers[1], (Fraction(8), Fraction(1, 4)), (Fraction(8), Fraction(0)),
            (Fraction(7), Fraction(0))]  # fmt: skip
    exact = as_fractions(vertices)
    for start, end in itertools.pairwise(path):
        assert not _crosses_interior(start, end, exact)
    assert max((p[0] - top[0]) ** 2 + (p[1] - top[1]) ** 2 for p in path) == 290
    assert analysis.ranked[b].fingers == (top, path[-1])


def _check_properties(vertices: Sequence[tuple[Fraction, Fraction]]) -> None:
    """What holds for every grasp: paper hi <= capture (the paper's caging claim), paper hi
    <= the contact-space convergence opening (its convergence claim, which is a contact-space
    argument), convergence <= capture <= contact-only capture."""
    analysis = analyse(Polygon(list(vertices)))
    results = global_results(analysis)
    for grasp, openings, contact in zip(
        analysis.ranked, results.squeezing, _contact(analysis), strict=True
    ):
        assert grasp.interval is not None
        assert grasp.interval.hi_squared <= openings.capture.squared
        assert grasp.interval.hi_squared <= contact.convergence.squared
        assert openings.convergence.squared <= openings.capture.squared
        assert openings.capture.squared <= contact.capture.squared
        for fingers, squared in (
            (openings.capture.fingers, openings.capture.squared),
            (openings.convergence.fingers, openings.convergence.squared),
        ):
            (px, py), (qx, qy) = fingers
            assert (px - qx) ** 2 + (py - qy) ** 2 == squared
            for point in fingers:  # the bottleneck is a configuration of the free space
                assert point_location(list(vertices), point) <= 0
        if openings.meets == "escape":
            assert openings.convergence.squared == openings.capture.squared
    for row, opening in results.release.items():
        assert 0 < opening.squared < analysis.grasps[row].distance_squared


@st.composite
def dovetails(draw: st.DrawFn) -> list[tuple[Fraction, Fraction]]:
    """Blocks with a cavity opening upwards, wider at the floor than at the mouth: they
    often have an immobilizing stretching grasp at the floor's corners."""
    a, b = draw(st.integers(2, 9)), draw(st.integers(2, 9))
    ya, yb = draw(st.integers(-2, 2)), draw(st.integers(-2, 2))
    height = draw(st.integers(max(ya, yb) + 3, 12))
    right = draw(st.integers(-b + 2, a - 1))
    left = draw(st.integers(-b + 1, right - 1))
    vertices = [(-12, -5), (12, -5), (12, 14), (right, height), (a, ya), (-b, yb),
                (left, height), (-12, 14)]  # fmt: skip
    return [(Fraction(x), Fraction(y)) for x, y in vertices]


with_stretching = st.one_of(polygons, dovetails())


@settings(max_examples=150, deadline=None, derandomize=True)
@given(with_stretching)
def test_paper_convergence_and_capture_are_ordered(
    vertices: list[tuple[Fraction, Fraction]],
) -> None:
    _check_properties(vertices)


@pytest.mark.parametrize(
    "vertices", [NOTCHED_RECTANGLE, FORK, FLANGED_BAR, DOVETAIL, C_SHAPE, OVERHANG_NOTCH]
)
def test_properties_on_the_hand_cases(vertices: list[list[int]]) -> None:
    _check_properties(as_fractions(vertices))


def _depth(analysis: Analysis, index: int | None, scale: Fraction) -> Fraction | None:
    """The other grasp met, by its squared distance (its identity can tie)."""
    return None if index is None else analysis.ranked[index].distance_squared * scale


def _transformed(vertices: list[tuple[Fraction, Fraction]], t: Similarity) -> dict:
    before = {}
    analysis = analyse(Polygon(vertices))
    results = global_results(analysis)
    for grasp, openings in zip(analysis.ranked, results.squeezing, strict=True):
        assert grasp.fingers is not None
        key = frozenset(t.point(p) for p in grasp.fingers)
        before[key] = (
            openings.capture.squared * t.squared_scale,
            openings.convergence.squared * t.squared_scale,
            openings.meets,
            openings.other_minimum.squared * t.squared_scale,
            _depth(analysis, openings.other_grasp, t.squared_scale),
        )
    for row, opening in results.release.items():
        fingers = analysis.grasps[row].fingers
        assert fingers is not None
        before[frozenset(t.point(p) for p in fingers)] = (
            opening.squared * t.squared_scale,
            None,
            "release",
            None,
            None,
        )
    return before


def _after(vertices: list[tuple[Fraction, Fraction]], t: Similarity) -> dict:
    analysis = analyse(Polygon(t.vertices(vertices)))
    results = global_results(analysis)
    after = {}
    for grasp, openings in zip(analysis.ranked, results.squeezing, strict=True):
        assert grasp.fingers is not None
        after[frozenset(grasp.fingers)] = (
            openings.capture.squared,
            openings.convergence.squared,
            openings.meets,
            openings.other_minimum.squared,
            _depth(analysis, openings.other_grasp, Fraction(1)),
        )
    for row, opening in results.release.items():
        fingers = analysis.grasps[row].fingers
        assert fingers is not None
        after[frozenset(fingers)] = (opening.squared, None, "release", None, None)
    return after


@settings(max_examples=120, deadline=None, derandomize=True)
@given(with_stretching, similarities)
def test_openings_transform_exactly(
    vertices: list[tuple[Fraction, Fraction]], t: Similarity
) -> None:
    """Translations, scalings, rational rotations, mirroring, reversal, relabelling."""
    assert _after(vertices, t) == _transformed(vertices, t)


@pytest.mark.parametrize("vertices", [FORK, FLANGED_BAR, DOVETAIL])
def test_hand_cases_under_similarities(vertices: list[list[int]]) -> None:
    from tests.grasps.test_metamorphic import MIRROR, REVERSE, ROTATIONS, cyclic, rotation, scaling

    exact = as_fractions(vertices)
    for t in [MIRROR, REVERSE, cyclic(3), scaling(Fraction(2, 7)), rotation(*ROTATIONS[0])]:
        assert _after(exact, t) == _transformed(exact, t), t.name


@settings(max_examples=100, deadline=None)
@given(polygons)
def test_free_space_triangulation(vertices: list[tuple[Fraction, Fraction]]) -> None:
    """n + 6 counter-clockwise triangles, edge to edge, none inside the polygon, every
    polygon edge a side of exactly one triangle, the box's sides of one, the rest of two."""
    polygon = Polygon(vertices)
    ring = polygon.ring
    n = len(ring)
    tri = triangulate_free_space(ring)
    assert len(tri.triangles) == n + 6
    xs, ys = tri.xs, tri.ys
    for a, b, c in tri.triangles:
        assert (xs[b] - xs[a]) * (ys[c] - ys[a]) - (ys[b] - ys[a]) * (xs[c] - xs[a]) > 0
        centroid = (Fraction(xs[a] + xs[b] + xs[c], 3), Fraction(ys[a] + ys[b] + ys[c], 3))
        inner = [(Fraction(x), Fraction(y)) for x, y in zip(ring.xs, ring.ys, strict=True)]
        assert point_location(inner, centroid) < 0
    polygon_edges = {(min(k, (k + 1) % n), max(k, (k + 1) % n)) for k in range(n)}
    for edge, triangles in zip(tri.edges, tri.edge_triangles, strict=True):
        on_box = min(edge) >= n and (
            (xs[edge[0]] == xs[edge[1]] and xs[edge[0]] in (min(xs), max(xs)))
            or (ys[edge[0]] == ys[edge[1]] and ys[edge[0]] in (min(ys), max(ys)))
        )
        assert len(triangles) == (1 if edge in polygon_edges or on_box else 2), edge
    assert polygon_edges <= set(tri.edges)


def test_merge_sweep_by_hand() -> None:
    """A path of pieces 0 - 1 - 2 - 3 with minima 0, 5, 2, 9 (units), links 6, 7, 10.

    Piece 1 (value 5) and piece 2 (value 2) are sinks, piece 0 the root. At 6 the root
    joins 1: sink 1 escapes and first merges there. At 7, 2 joins that class (minimum 0 <
    7): sink 2's first merge and escape are both at 7. Piece 3 never matters.
    """
    values = [(0, 1), (5, 1), (2, 1), (9, 1)]
    ends = [(2, 3), (0, 1), (1, 2)]
    links = [(10, 1), (6, 1), (14, 2)]
    events = sweep_merges(values, ends, links, 0, [1, 2])
    assert [e.escape.value if e.escape else None for e in events] == [(6, 1), (14, 2)]
    assert [e.first_merge.value if e.first_merge else None for e in events] == [(6, 1), (14, 2)]
    # Descending (superlevel) mode: sinks are maxima, the root is "infinity".
    values = [(100, 1), (5, 1), (8, 1)]
    events = sweep_merges(values, [(1, 2), (2, 0)], [(4, 1), (7, 1)], 0, [1, 2], descending=True)
    assert [e.escape.value if e.escape else None for e in events] == [(4, 1), (7, 1)]
    # Sink 1 (max 5) meets the class holding sink 2 and the root at 4: its first merge.
    assert events[0].first_merge is not None and events[0].first_merge.value == (4, 1)


def test_merge_sweep_does_not_count_a_class_born_at_the_merge_level() -> None:
    """A class whose minimum equals the link's value is not a basin yet (module docstring)."""
    values = [(0, 1), (3, 1), (6, 1)]
    # 1 - 2 at 6 (piece 2 born at 6: no merge for sink 1), then 2 - 0 at 8: escape.
    events = sweep_merges(values, [(1, 2), (2, 0)], [(6, 1), (8, 1)], 0, [1])
    assert events[0].first_merge is not None and events[0].first_merge.value == (8, 1)
    assert events[0].escape is not None and events[0].escape.value == (8, 1)
    with pytest.raises(InvariantError):
        sweep_merges(values, [], [], 0, [1, 1])


def test_exact_order_resolves_float_ties() -> None:
    # 10**17 + 1 and 10**17 round to the same double; the order must still be exact.
    big = 10**17
    values = [(big + 1, 1), (big, 1), (1, 3), (3333333333333333, 10**16)]
    assert exact_order(values) == [3, 2, 1, 0]
    assert exact_order([(10**400, 1), (1, 1)]) == [1, 0]  # too large for a float key


def test_a_grasp_that_is_not_a_minimum_is_caught() -> None:
    """The sweeps check their own premise: the grasp's piece has its minimum at the grasp."""
    analysis = analyse(Polygon(NOTCHED_RECTANGLE))
    ring = analysis.polygon.ring
    (sink,) = grasp_sinks(ring, [0], [2], [7])
    from exactcap.cages.capture import sweep_free_space

    with pytest.raises(InvariantError, match="not the grasp's squared distance"):
        sweep_free_space(ring, [replace(sink, squared=(17, 1))])
    cover = VertexPairCover(ring)
    with pytest.raises(InvariantError, match="not a strict local maximum"):
        cover.sink_node(StretchingSink(2, 7))  # a squeezing grasp is no maximum
    assert release_openings(ring, []) == []


def test_cli_global_json_and_text(capsys: pytest.CaptureFixture[str], tmp_path) -> None:
    path = tmp_path / "fork.json"
    path.write_text(json.dumps({"name": "fork", "vertices": FORK}))
    assert main(["analyse", str(path), "--global", "--json"]) == 0
    document = json.loads(capsys.readouterr().out)
    (grasp,) = [g for g in document["grasps"] if g["features"] == [{"vertex": 1}, {"edge": 4}]]
    assert grasp["capture"]["squared"] == "289/10"
    assert grasp["capture"]["value"] == pytest.approx((289 / 10) ** 0.5, rel=1e-15)
    assert grasp["convergence"]["meets"] in ("escape", "grasp", "minimum")
    assert grasp["interval"]["hi_squared"] == "289/10"
    assert main(["analyse", str(path), "--global"]) == 0
    text = capsys.readouterr().out
    assert "Whole polygon" in text and "289/10" in text
    dovetail = tmp_path / "dovetail.json"
    dovetail.write_text(json.dumps({"vertices": DOVETAIL}))
    assert main(["analyse", str(dovetail), "--global", "--json"]) == 0
    document = json.loads(capsys.readouterr().out)
    (stretching,) = [g for g in document["grasps"] if g["kind"] == "stretching"]
    assert stretching["release"]["squared"] == "10000/109"
    assert main(["analyse", str(dovetail), "--global", "--radius", "1/10"]) == 0
    assert "capture opening d+ of the disc centres" in capsys.readouterr().out
    assert main(["analyse", str(dovetail), "--global", "--engine", "float"]) == 2
    assert "--global needs the exact engine" in capsys.readouterr().err
    assert main(["analyse", str(path)]) == 0
    assert "Whole polygon" not in capsys.readouterr().out


def test_release_requires_immobilizing_stretching_only() -> None:
    analysis = analyse(Polygon(C_SHAPE), include_stretching="all")
    results = global_results(analysis)
    for row in results.release:
        grasp = analysis.grasps[row]
        assert grasp.kind is GraspKind.STRETCHING and grasp.immobilizing


def _refined(tri: Triangulation) -> Triangulation:
    """Every triangle cut into four at its edges' midpoints, coordinates doubled (so the
    midpoints are integers); the ring's vertices keep their indices."""
    xs, ys = [2 * x for x in tri.xs], [2 * y for y in tri.ys]
    midpoint: dict[tuple[int, int], int] = {}

    def middle(u: int, w: int) -> int:
        key = (min(u, w), max(u, w))
        if key not in midpoint:
            midpoint[key] = len(xs)
            xs.append((xs[u] + xs[w]) // 2)
            ys.append((ys[u] + ys[w]) // 2)
        return midpoint[key]

    triangles = []
    for a, b, c in tri.triangles:
        ab, bc, ca = middle(a, b), middle(b, c), middle(c, a)
        triangles += [(a, ab, ca), (ab, b, bc), (ca, bc, c), (ab, bc, ca)]
    return Triangulation.from_triangles(xs, ys, triangles, tri.polygon_vertex_count)


def _doubled(sink: GraspSink) -> GraspSink:
    return replace(
        sink,
        first=(2 * sink.first[0], 2 * sink.first[1]),
        second=(2 * sink.second[0], 2 * sink.second[1]),
        squared=(4 * sink.squared[0], sink.squared[1]),
    )


def _events(cover: FreeSpaceCover | VertexPairCover, pieces: list[int], descending: bool) -> list:
    events = sweep_merges(
        cover.node_values, cover.link_ends, cover.link_values, cover.root, pieces,
        descending=descending,
    )  # fmt: skip
    out = []
    for event in events:
        assert event.escape is not None and event.first_merge is not None
        out.append(
            (
                Fraction(*event.escape.value),
                Fraction(*event.first_merge.value),
                event.first_merge.with_root,
                event.first_merge.other_sink,
            )
        )
    return out


@settings(max_examples=60, deadline=None, derandomize=True)
@given(with_stretching)
def test_a_finer_triangulation_changes_nothing(vertices: list[tuple[Fraction, Fraction]]) -> None:
    """Completeness, checked: the sweeps' answers do not depend on the decomposition.

    Cutting every triangle into four adds pieces, links and vertex pairs the first cover
    did not have. If a sublevel set of some piece were disconnected, or a superlevel
    component of a product of triangles held no vertex pair, the finer cover would see
    connections (or separations) the coarse one missed. Values scale by 4 with the doubled
    coordinates; what each merge meets is unchanged.
    """
    analysis = analyse(Polygon(vertices))
    ring = analysis.polygon.ring
    table = analysis.table
    sinks = ranked_sinks(analysis)
    coarse = FreeSpaceCover(ring)
    fine = FreeSpaceCover(ring, _refined(coarse.triangulation))
    before = _events(coarse, [coarse.sink_piece(s) for s in sinks], False)
    after = _events(fine, [fine.sink_piece(_doubled(s)) for s in sinks], False)
    assert [(e / 4, m / 4, r, o) for e, m, r, o in after] == before
    stretching = [
        StretchingSink(int(table.first[r]), int(table.second[r]))
        for r in range(len(table))
        if r in global_results(analysis).release
    ]
    pairs = VertexPairCover(ring)
    finer_pairs = VertexPairCover(ring, _refined(pairs.triangulation))
    before = _events(pairs, [pairs.sink_node(s) for s in stretching], True)
    after = _events(finer_pairs, [finer_pairs.sink_node(s) for s in stretching], True)
    assert [(e / 4, m / 4, r, o) for e, m, r, o in after] == before


def test_merge_sweep_reads_a_level_whole() -> None:
    """Sink A (piece 1, value 3) meets sink B (piece 2, value 2) and a non-sink minimum
    (piece 3, value 1) at one level, 5, by two links. In either order of those links A's
    first merge names the deepest basin met (piece 3) and the deepest sink met (B)."""
    values = [(0, 1), (3, 1), (2, 1), (1, 1)]
    for ends in ([(1, 2), (1, 3), (3, 0)], [(1, 3), (1, 2), (3, 0)]):
        events = sweep_merges(values, ends, [(5, 1), (5, 1), (9, 1)], 0, [1, 2])
        first = events[0].first_merge
        assert first is not None
        assert (first.value, first.other_extreme, first.other_sink, first.with_root) == (
            (5, 1), 3, 1, False
        )  # fmt: skip
        assert events[0].escape is not None and events[0].escape.value == (9, 1)
        second = events[1].first_merge  # B meets piece 3's basin (deeper) and sink A
        assert second is not None and (second.other_extreme, second.other_sink) == (3, 0)
