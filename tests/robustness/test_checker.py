"""The checker: certified where floats are provably right, and every disagreement explained."""

from __future__ import annotations

import json
from pathlib import Path

import pytest
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

from exactcap import Polygon
from exactcap.cli import main
from exactcap.reports.check import check_document, render_check
from exactcap.robustness.checker import check
from exactcap.strategies import (
    near_degenerate_polygons,
    notched_rectangles,
    simple_polygons,
    star_polygons,
)
from tests.helpers import NOTCHED_RECTANGLE, ROOT

EXAMPLE = ROOT / "examples" / "notched-rectangle.json"
#: Found by the fuzzer on the decimal notched-rectangle family (tests/robustness/test_fuzz.py): the
#: V apex (0.3, 0.5) lies exactly on the ray of the Lambda apex (0.1, 0.1)'s cone, where
#: binary floats compute a positive cross product.
FUZZED = [[0, 0], ["0.1", 0], ["0.1", "0.1"], ["0.3", 0], [10, 0], [10, 6], ["0.4", 6],
          ["0.3", "0.5"], ["0.2", 6], [0, 6]]  # fmt: skip


def test_notched_rectangle_is_certified_throughout() -> None:
    report = check(Polygon(NOTCHED_RECTANGLE))
    assert report.ok and report.exit_code == 0
    assert report.grasps and all(g.verdict == "certified" for g in report.grasps)
    assert all(g.found_by == "both" for g in report.grasps)
    assert report.census.certified == report.census.total == 170
    assert report.inexact_coordinates == ()


def test_fuzzed_polygon_is_wrong_with_the_flipped_predicate() -> None:
    report = check(Polygon(FUZZED))
    assert report.exit_code == 1
    (wrong,) = [g for g in report.grasps if g.verdict == "wrong"]
    assert wrong.found_by == "float only" and wrong.float_type == 1
    assert [f.index for f in wrong.features] == [2, 7]
    (flipped,) = wrong.flipped
    assert flipped.name == "cone at the first vertex, first ray"
    assert flipped.exact_value == 0 and flipped.float_value > 0
    assert flipped.float_value <= flipped.bound  # inside its bound: the filter would not certify it
    text = render_check(report)
    assert "flipped: vertices 2 and 7: cone at the first vertex, first ray" in text
    assert "nearest doubles" in text


def test_t_shape_boundary_cases_are_fragile_not_wrong() -> None:
    t_shape = [["-1.65", "-7.15"], ["1.65", "-7.15"], ["1.65", "1.1"], ["5.15", "1.1"],
               ["5.15", "4.65"], ["-5.15", "4.65"], ["-5.15", "1.1"], ["-1.65", "1.1"]]  # fmt: skip
    report = check(Polygon(t_shape))
    assert not report.ok
    assert not any(g.verdict == "wrong" for g in report.grasps)
    assert any(g.verdict == "fragile" for g in report.grasps)
    assert report.census.fragile  # the squeeze direction on the cone rays, rejected by luck


@settings(max_examples=120, deadline=None, suppress_health_check=list(HealthCheck))
@given(
    st.one_of(near_degenerate_polygons(), star_polygons(), simple_polygons(), notched_rectangles())
)
def test_every_disagreement_is_explained_and_certification_is_sound(vertices) -> None:
    report = check(Polygon(vertices))
    for grasp in report.grasps:
        disagrees = grasp.found_by != "both" or grasp.exact_type != grasp.float_type
        if disagrees:
            assert grasp.verdict == "wrong" and grasp.flipped
        for record in grasp.decisions:
            if record.status == "certified":  # certified means the float outcome is right
                assert record.status != "flipped"
    everything_certified = report.census.certified == report.census.total and all(
        d.status == "certified" for d in report.ring_decisions
    )
    if everything_certified:
        assert all(g.found_by == "both" and g.exact_type == g.float_type for g in report.grasps)


def test_json_document(tmp_path: Path) -> None:
    document = check_document(check(Polygon(FUZZED)))
    assert document["certified"] is False
    assert document["float_input"]["inexact_coordinates"][0]["exact"] == "1/10"
    wrong = [g for g in document["grasps"] if g["verdict"] == "wrong"]
    assert wrong[0]["found_by"] == "float only"
    assert any(d["status"] == "flipped" and d["exact_value"] == "0" for d in wrong[0]["decisions"])
    json.dumps(document, allow_nan=False)


def test_cli_exit_codes(tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    assert main(["check", str(EXAMPLE)]) == 0
    assert "Every float decision is certified." in capsys.readouterr().out
    path = tmp_path / "fuzzed.json"
    path.write_text(json.dumps({"vertices": FUZZED}))
    assert main(["check", str(path), "--json"]) == 1
    assert json.loads(capsys.readouterr().out)["certified"] is False
    bad = tmp_path / "bad.json"
    bad.write_text('{"vertices": [[0, 0], [1, 1], [2, 2]]}')
    assert main(["check", str(bad)]) == 2
    assert capsys.readouterr().err.count("\n") == 1
    assert main(["check", str(EXAMPLE), "--eps", "-1"]) == 2


def test_fuzzer_counterexample_checks_as_wrong() -> None:
    # The acceptance chain: fuzz the twin on the decimal notched rectangles, then run the
    # checker on the polygon the fuzzer returns.
    from exactcap.fuzz import fuzz, twin_function
    from exactcap.strategies import notched_rectangles

    found = fuzz(
        twin_function(),
        polygons=notched_rectangles(decimal_places=(1, 3)),
        oracle="exact-input",
        max_examples=300,
    )
    assert found.counterexample is not None
    report = check(Polygon(found.counterexample))
    wrong = [g for g in report.grasps if g.verdict == "wrong"]
    assert wrong and all(g.flipped for g in wrong)
    assert report.exit_code == 1
