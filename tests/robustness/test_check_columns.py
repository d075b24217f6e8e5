"""The columnar checker against the one-grasp-at-a-time reference, and check's selections.

The checker judges all grasps a column at a time (``check_pairs``, ``verdict_table``,
``interval_errors``, the blocked census, the filtered ranking); ``check_reference`` does
it the old way, one grasp object and one-element arrays at a time. They must give the
same verdicts, records (exact values included), interval errors and inversions on every
polygon, in particular where the filter falls back: fragile and flipped decisions,
grasps only one side finds, inexact (decimal) coordinates, ranking inversions.
"""

from __future__ import annotations

import json
import random
import re
from fractions import Fraction
from pathlib import Path
from typing import Any

import pytest
from hypothesis import HealthCheck, given, seed, settings

from exactcap import Polygon
from exactcap.arithmetic.radicals import nearest_float
from exactcap.cli import main
from exactcap.grasps.analysis import analyse
from exactcap.robustness.checker import check
from exactcap.robustness.float_twin import float_analyse
from exactcap.robustness.twin_ring import TwinRing
from exactcap.strategies import (
    collinear_decimal_polygons,
    cone_ray_polygons,
    feet_at_edge_ends,
    near_degenerate_polygons,
    scaled_polygons,
    staircase_polygons,
)
from tests.helpers import NOTCHED_RECTANGLE, ROOT
from tests.robustness.check_reference import reference_grasp_checks, reference_inversions

#: Two mirrored notches: type-1 grasps of equal width, until tiny offsets (below the
#: doubles' resolution at these decimal coordinates) make one slightly wider.
TWO_NOTCHES = [(0, 0), (4, 0), (5, 1), (6, 0), (14, 0), (15, 1), (16, 0), (20, 0), (20, 6),
               (16, 6), (15, 5), (14, 6), (6, 6), (5, 5), (4, 6), (0, 6)]  # fmt: skip


def _two_notch_polygons(count: int) -> list[list[tuple[Fraction, Fraction]]]:
    chance = random.Random(3)
    polygons = []
    for _ in range(count):
        eps = Fraction(chance.randint(1, 9), 10 ** chance.randint(14, 17))
        polygons.append(
            [
                (
                    x + Fraction(1, 10) + eps * chance.choice([0] * 14 + [-3, -2, -1, 1, 2, 3]),
                    y + Fraction(1, 10),
                )
                for x, y in TWO_NOTCHES
            ]
        )  # fmt: skip
    return polygons


def _drawn(strategy: Any, count: int, which: int) -> list[Any]:
    """``count`` polygons a strategy draws under a fixed seed (the same every run)."""
    found: list[Any] = []

    @seed(which)
    @settings(
        max_examples=count, database=None, deadline=None, suppress_health_check=list(HealthCheck)
    )
    @given(strategy)
    def draw(vertices: Any) -> None:
        found.append(vertices)

    draw()
    return found  # fmt: skip


def _corpus() -> list[Any]:
    families = [
        near_degenerate_polygons(),
        cone_ray_polygons(),
        feet_at_edge_ends(),
        collinear_decimal_polygons(),
        scaled_polygons(),
        staircase_polygons(),
    ]
    drawn = [v for k, family in enumerate(families) for v in _drawn(family, 12, k)]
    examples = [
        json.loads(path.read_text())["vertices"]
        for path in sorted((ROOT / "examples").glob("*.json"))
        if not path.name.endswith(".grasps.json")
    ]
    return drawn + examples + _two_notch_polygons(12)


def _sides(polygon: Polygon, eps: float) -> tuple[TwinRing, Any, Any]:
    exact = analyse(polygon, include_stretching="all")
    kept = sorted(polygon.ring.user_vertex)
    points = [polygon.vertices[i] for i in kept]
    doubles = [(nearest_float(x), nearest_float(y)) for x, y in points]
    twin = float_analyse(doubles, eps=eps, include_stretching="all")
    return TwinRing(polygon, twin.ring, points, kept, eps), exact, twin


def _compare(polygon: Polygon, eps: float, seen: dict[str, int]) -> None:
    report = check(polygon, eps=eps, include_stretching="all", max_listed=10**6)
    ring, exact, twin = _sides(polygon, eps)
    expected = reference_grasp_checks(ring, exact, twin)
    # By repr: a twin overflowing to NaN makes equal records compare unequal.
    assert [repr(g) for g in report.grasps] == [repr(g) for g in expected]
    inverted, uncertified = reference_inversions(ring, exact, twin)
    assert [(i.narrower, i.wider) for i in report.inversions] == inverted
    assert report.uncertified_comparisons == uncertified
    for grasp in expected:
        seen[grasp.verdict] += 1
        seen[grasp.found_by] += 1
        seen["interval"] += grasp.interval is not None
    seen["inversions"] += len(inverted)
    seen["uncertified comparisons"] += uncertified


def test_columns_match_the_reference_on_a_fixed_corpus() -> None:
    seen = dict.fromkeys(
        ["certified", "fragile", "wrong", "both", "exact only", "float only", "interval",
         "inversions", "uncertified comparisons"], 0,
    )  # fmt: skip
    polygons = 0
    for vertices in _corpus():
        try:
            polygon = Polygon(vertices)
        except ValueError:
            continue
        polygons += 1
        for eps in (0.0, 1e-9):
            _compare(polygon, eps, seen)
    assert polygons >= 60
    # The corpus exercises every fallback: without these the comparison would prove little.
    assert all(count > 0 for count in seen.values()), seen


@settings(max_examples=40, deadline=None, suppress_health_check=list(HealthCheck))
@given(near_degenerate_polygons())
def test_columns_match_the_reference_on_near_degenerate_polygons(vertices: Any) -> None:
    try:
        polygon = Polygon(vertices)
    except ValueError:
        return
    _compare(polygon, 0.0, dict.fromkeys(["certified", "fragile", "wrong", "both", "exact only",
             "float only", "interval", "inversions", "uncertified comparisons"], 0))  # fmt: skip


def test_census_with_types_covers_what_their_search_examines() -> None:
    """The notched rectangle: 10 vertices, 2 concave. All types: 45 vertex pairs, 10 x 8
    vertex-edge pairs (no incident edge), 45 edge pairs = 170. Types 1 and 2: the one pair
    of concave vertices and 2 x 8 concave-vertex-edge pairs = 17. Type 3 only: 45."""
    polygon = Polygon(NOTCHED_RECTANGLE)
    assert check(polygon).census.total == 170
    assert check(polygon, types={1, 2}).census.total == 17
    assert check(polygon, types={3}).census.total == 45


def _grasp_lines(text: str) -> list[str]:
    """The report's grasp lines (not the decision lines under them, not the census's)."""
    return re.findall(r"^  (?:certified|fragile|wrong) +(?:squeezing|stretching) .*$", text, re.M)


def _cli(capsys: pytest.CaptureFixture[str], *arguments: str) -> tuple[int, str]:
    code = main(list(arguments))
    return code, capsys.readouterr().out


def test_check_lists_what_is_not_certified_unless_all(
    tmp_path: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    path = tmp_path / "fuzzed.json"
    path.write_text((ROOT / "examples" / "fuzzed.json").read_text())
    code, text = _cli(capsys, "check", str(path))
    report = check(Polygon(json.loads(path.read_text())["vertices"]))
    listed = _grasp_lines(text)
    not_certified = [g for g in report.grasps if g.verdict != "certified"]
    assert len(listed) == len(not_certified) > 0
    assert not any(line.startswith("  certified") for line in listed)
    certified = len(report.grasps) - len(not_certified)
    assert f"({certified} certified grasps not listed; --all lists them.)" in text
    code_all, text_all = _cli(capsys, "check", str(path), "--all")
    every = _grasp_lines(text_all)
    assert len(every) == len(report.grasps) and code == code_all == 1
    _, document = _cli(capsys, "check", str(path), "--json")
    data = json.loads(document)
    assert data["listed"] == "not certified"
    assert [g["verdict"] for g in data["grasps"]] == [g.verdict for g in not_certified]
    assert data["summary"]["verdicts"] == report.grasps.verdict_counts()
    _, document_all = _cli(capsys, "check", str(path), "--json", "--all")
    assert len(json.loads(document_all)["grasps"]) == len(report.grasps)  # fmt: skip


def test_check_types_top_and_immobilizing(
    tmp_path: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    path = ROOT / "examples" / "lambda-notch.json"
    _, everything = _cli(capsys, "check", str(path), "--json", "--all", "--stretching", "all")
    all_grasps = json.loads(everything)["grasps"]
    _, typed = _cli(capsys, "check", str(path), "--json", "--all", "--types", "1,2")
    typed_grasps = json.loads(typed)["grasps"]
    assert typed_grasps and {g["exact_type"] for g in typed_grasps} <= {1, 2}
    assert len(typed_grasps) < len(all_grasps)
    _, immobilizing = _cli(capsys, "check", str(path), "--json", "--all", "--immobilizing")
    assert {(g["kind"], g["exact_type"]) for g in json.loads(immobilizing)["grasps"]} <= {
        ("squeezing", 1),
        ("squeezing", 2),
        ("stretching", 1),
    }
    # --top 2: the grasps among the first two of the exact order (the twin agrees here).
    _, analysed = _cli(capsys, "analyse", str(path), "--json")
    first_two = [
        sorted((next(iter(f)), next(iter(f.values()))) for f in g["features"])
        for g in json.loads(analysed)["grasps"][:2]
    ]
    _, top = _cli(capsys, "check", str(path), "--json", "--all", "--top", "2")
    checked = [
        sorted((next(iter(f)), next(iter(f.values()))) for f in g["features"])
        for g in json.loads(top)["grasps"]
    ]
    assert sorted(checked) == sorted(first_two)
    assert json.loads(top)["selection"] == {"types": None, "top": 2}
    code, _ = _cli(capsys, "check", str(path), "--radius", "1", "--top", "2")
    assert code == 2  # fmt: skip
