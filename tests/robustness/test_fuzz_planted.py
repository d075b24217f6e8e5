"""Planted bugs: float implementations written from the paper (tests/robustness/planted.py),
each found within a stated example budget (seed 0; family "all", the default, unless named).

| implementation                | budget        | expected finding                            |
|-------------------------------|---------------|---------------------------------------------|
| careful, strict (no bug)      | 300           | within rounding only, never decisive        |
| tolerance eps = 1e-9          | 100, scaled   | decisive: a grasp missed, a value <= 1e-9   |
| `>=` at cone boundaries       | 50            | decisive: an extra grasp on an exact tie    |
| counter-clockwise input only  | 50            | decisive, on a clockwise polygon            |
| no foot-in-edge test          | 50            | decisive: an extra type 2, foot outside     |
| naive constructions           | 50, cone-ray  | a disagreement (mostly within rounding)     |
| exactcap's float twin         | 300           | within rounding only (proven: it computes   |
|                               |               | the very expressions the verdicts judge)    |

and no report at all in 10,000 examples for the same search in exact arithmetic on the
doubles (slow suite). Measured over seeds 0 to 4 (examples to the first decisive one):
eps on "scaled" 5-59, `>=` 3-20, counter-clockwise only 3-8, no foot test 2-3; the naive
constructions on "cone-ray" 1-9 to a first disagreement (a decisive one in 3 of 5 seeds,
by example 85).
"""

from __future__ import annotations

import time
from dataclasses import replace

import pytest
from hypothesis import settings

from exactcap.fuzz import FAMILIES, FuzzReport, fuzz, twin_function
from exactcap.strategies import star_polygons
from examples.planted_grasps import Bugs, careful, exact_grasps, paper_grasps

QUIET = settings(database=None)


def run(function, budget: int, family: str = "all") -> FuzzReport:
    return fuzz(function, polygons=FAMILIES[family](), max_examples=budget, settings=QUIET, seed=0)


@pytest.mark.parametrize("function", [careful, twin_function()], ids=["careful", "twin"])
def test_careful_float_code_disagrees_only_within_rounding(function) -> None:
    report = run(function, 300)
    assert not report and report.examples == 300  # searched the whole budget
    assert [f.category for f in report.findings] == ["within rounding"]
    assert report.rounding_examples >= 1
    (finding,) = report.findings
    for disagreement in finding.comparison.disagreements:
        assert not disagreement.decisive
        assert disagreement.evidence is not None and not disagreement.evidence.proven
        assert not abs(disagreement.evidence.float_value) > disagreement.evidence.bound
    assert replace(report, allow_rounding=True)  # nothing decisive: true when rounding is allowed


def found_decisive(report: FuzzReport, budget: int):
    findings = [f for f in report.findings if f.category == "decisive"]
    assert findings, str(report)
    (finding,) = findings
    assert finding.examples <= budget and not report
    disagreements = finding.comparison.decisive
    assert disagreements and all(d.evidence is None or d.evidence.proven for d in disagreements)
    return finding, disagreements


def test_tolerance_misses_grasps_with_small_values() -> None:
    report = run(lambda v: paper_grasps(v, Bugs(eps=1e-9)), 100, "scaled")
    _, disagreements = found_decisive(report, 100)
    missing = [d for d in disagreements if d.what == "missing"]
    assert missing
    evidence = missing[0].evidence
    assert evidence is not None and evidence.bound < abs(evidence.float_value) <= 1e-9


def test_the_search_goes_on_past_rounding_to_a_decisive_one() -> None:
    report = run(lambda v: paper_grasps(v, Bugs(inclusive_cones=True)), 50)
    assert [f.category for f in report.findings] == ["decisive", "within rounding"]
    rounding, decisive = report.findings[1], report.findings[0]
    assert rounding.examples < decisive.examples == report.examples
    assert report.rounding_examples >= 1


def test_inclusive_cone_tests_accept_exact_ties() -> None:
    report = run(lambda v: paper_grasps(v, Bugs(inclusive_cones=True)), 50)
    _, disagreements = found_decisive(report, 50)
    extra = [d for d in disagreements if d.what == "extra"]
    assert extra
    evidence = extra[0].evidence
    assert evidence is not None and evidence.exact == "0" and evidence.float_value == 0
    assert "cone" in evidence.predicate


def test_counterclockwise_only_code_fails_on_clockwise_polygons() -> None:
    report = run(lambda v: paper_grasps(v, Bugs(counterclockwise_only=True)), 50)
    finding, _ = found_decisive(report, 50)
    doubles = finding.comparison.doubles
    n = len(doubles)
    twice_area = sum(
        doubles[i][0] * doubles[(i + 1) % n][1] - doubles[(i + 1) % n][0] * doubles[i][1]
        for i in range(n)
    )
    assert twice_area < 0  # the shrunk counterexample is clockwise


def test_missing_foot_test_claims_feet_outside_the_edge() -> None:
    report = run(lambda v: paper_grasps(v, Bugs(no_foot_test=True)), 50)
    _, disagreements = found_decisive(report, 50)
    assert any(
        d.what == "extra" and d.function_type == 2 and d.evidence.predicate.startswith("foot")
        for d in disagreements
    )


def test_naive_constructions_are_caught() -> None:
    report = run(lambda v: paper_grasps(v, Bugs(naive=True)), 50, "cone-ray")
    assert not report and report.findings
    assert all(f.examples <= 50 for f in report.findings)


@pytest.mark.slow
def test_exact_code_has_no_report_in_ten_thousand_examples() -> None:
    start = time.perf_counter()
    report = fuzz(exact_grasps, max_examples=10_000, settings=QUIET, seed=2026)
    assert report, str(report)
    assert report.examples == 10_000 and not report.findings and not report.inconclusive
    print(f"10,000 examples, no report, {time.perf_counter() - start:.0f} s")


def test_exact_code_has_no_report_on_clockwise_stars() -> None:
    report = fuzz(
        exact_grasps, polygons=star_polygons(orientation="clockwise"), max_examples=100,
        settings=QUIET,
    )  # fmt: skip
    assert report and report.examples == 100
