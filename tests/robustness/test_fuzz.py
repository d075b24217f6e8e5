"""The fuzz harness as a hypothesis and pytest user meets it: findings, counts, reproduction.

Each numbered item of the fuzzing issue has a test here (the planted-bug suite is in
test_fuzz_planted.py, disc fingers and stretching in test_fuzz_discs.py).
"""

from __future__ import annotations

import json
import subprocess
import sys
from datetime import timedelta
from fractions import Fraction
from pathlib import Path

import numpy as np
import pytest
from hypothesis import HealthCheck, Phase, assume, given, settings
from hypothesis import strategies as st
from hypothesis.database import InMemoryExampleDatabase

from exactcap import Polygon, analyse
from exactcap.errors import InputError
from exactcap.fuzz import (
    FAMILIES,
    assert_agrees,
    compare,
    exact_function,
    fuzz,
    load_function,
    replay,
    twin_function,
)
from exactcap.inputs.polygon_files import load_polygon
from exactcap.strategies import cone_ray_polygons, staircase_polygons, star_polygons
from examples.planted_grasps import Bugs, careful, paper_grasps
from tests.helpers import NOTCHED_RECTANGLE

QUIET = settings(database=None, deadline=None)
NOTCHED = [(float(x), float(y)) for x, y in NOTCHED_RECTANGLE]
#: Found by the fuzzer (tests/robustness/test_checker.py): the twin flips a cone-ray tie.
FUZZED = [[0, 0], ["0.1", 0], ["0.1", "0.1"], ["0.3", 0], [10, 0], [10, 6], ["0.4", 6],
          ["0.3", "0.5"], ["0.2", 6], [0, 6]]  # fmt: skip


TWIN_MODULE = "from exactcap.fuzz import twin_function\ngrasps = twin_function()\n"


def inclusive(vertices):
    return paper_grasps(vertices, Bugs(inclusive_cones=True))


def cli(*arguments: str, cwd: Path) -> subprocess.CompletedProcess[str]:
    return subprocess.run(
        [sys.executable, "-m", "exactcap.cli", *arguments],
        cwd=cwd, capture_output=True, text=True, check=False,
    )  # fmt: skip


# -- 1: an exception or None from the function is its finding, with a shrunk polygon ----------
def crashes_on_seven(vertices):
    if len(vertices) >= 7:
        raise ZeroDivisionError("planted")
    return careful(vertices)


def test_an_exception_is_a_finding_with_a_shrunk_polygon() -> None:
    report = fuzz(crashes_on_seven, max_examples=100, settings=QUIET)
    assert not report
    (finding,) = report.findings
    assert finding.category == "error" and finding.comparison.status == "error"
    problem = finding.comparison.problem
    assert problem.startswith("ZeroDivisionError: planted (at ") and "test_fuzz.py" in problem
    assert len(finding.comparison.doubles) >= 7
    assert "The function raised an exception" in str(report)


def test_none_and_malformed_output_are_findings() -> None:
    report = fuzz(lambda v: None if len(v) > 6 else careful(v), max_examples=50, settings=QUIET)
    (finding,) = report.findings
    assert finding.category == "malformed" and "returned None" in finding.comparison.problem
    bad = compare(lambda v: [{"type": 1, "features": [{"vertex": 2}, {"vertex": 99}]}], NOTCHED)
    assert bad.status == "malformed" and "vertex 99 does not exist" in bad.problem
    typed = compare(lambda v: [{"type": 2, "features": [{"vertex": 2}, {"vertex": 7}]}], NOTCHED)
    assert "cannot join vertex 2 and vertex 7" in typed.problem


def test_cli_reports_a_crash_as_a_finding(tmp_path: Path) -> None:
    (tmp_path / "usercode.py").write_text("def grasps(vertices):\n    return 1 / 0\n")
    run = cli("fuzz", "usercode:grasps", "--max-examples", "20", cwd=tmp_path)
    assert run.returncode == 1, run.stderr
    assert "internal error" not in run.stderr and "ZeroDivisionError" in run.stdout
    assert '"vertices": [[' in run.stdout  # the shrunk polygon, as a polygon file


# -- 2: numpy integers are integers ------------------------------------------------------------
def numpy_exact(vertices):
    return [
        {
            "type": np.int64(g["type"]),
            "kind": np.str_(g["kind"]),
            "features": [{name: np.int32(i) for name, i in f.items()} for f in g["features"]],
        }
        for g in exact_function()(vertices)
    ]


def test_numpy_integers_are_accepted() -> None:
    assert compare(numpy_exact, NOTCHED)
    assert fuzz(numpy_exact, max_examples=30, settings=QUIET)
    boolean = compare(
        lambda v: [{"type": True, "features": [["vertex", 2], ["vertex", 7]]}], NOTCHED
    )
    assert boolean.status == "malformed"


# -- 3: strategies of float coordinates --------------------------------------------------------
def test_float_coordinates_are_taken_as_the_doubles_they_are() -> None:
    floats = star_polygons().map(lambda vs: [(float(x) * 0.1, float(y) * 0.1) for x, y in vs])
    assert fuzz(exact_function(), polygons=floats, max_examples=40, settings=QUIET)
    shifted = [(x * 0.1, y * 0.1) for x, y in NOTCHED]
    result = compare(careful, shifted)
    assert result.doubles == tuple(shifted) and result.vertices[2] == (Fraction(0.5), Fraction(0.1))
    ties = staircase_polygons().map(lambda vs: [(float(x) / 4, float(y) / 4) for x, y in vs])
    report = fuzz(inclusive, polygons=ties, max_examples=50, settings=QUIET)
    assert [f.category for f in report.findings] == ["decisive"]


# -- 4: skipped polygons are counted, and a run of mostly skips fails loudly ------------------
#: Edges 0 and 2 of each cross: not a simple polygon, however it is rounded.
BOWTIES = st.tuples(st.integers(1, 1000), st.integers(1, 1000)).map(
    lambda ab: [(0, 0), ab, (ab[0], 0), (0, ab[1])]
)


def test_a_bowtie_only_strategy_is_inconclusive() -> None:
    report = fuzz(careful, polygons=BOWTIES, max_examples=50, settings=QUIET)
    assert not report and report.inconclusive and report.examples == 0
    assert report.skipped == {"not simple once rounded to doubles": report.skipped_total}
    assert report.skipped_total >= 9
    assert str(report).startswith("INCONCLUSIVE") and "edges 0 and 2 cross" in str(report)
    with pytest.raises(AssertionError, match="INCONCLUSIVE"):
        assert_agrees(careful, polygons=BOWTIES, max_examples=50, settings=QUIET)


def test_skips_do_not_use_up_the_budget() -> None:
    mostly_bowties = st.one_of(*[BOWTIES] * 4, star_polygons(orientation="clockwise"))
    ccw_only = lambda v: paper_grasps(v, Bugs(counterclockwise_only=True))  # noqa: E731
    report = fuzz(ccw_only, polygons=mostly_bowties, max_examples=40, settings=QUIET)
    assert [f.category for f in report.findings] == ["decisive"]
    clean = fuzz(careful, polygons=mostly_bowties, max_examples=40, settings=QUIET)
    assert clean.examples == 40 and clean.skipped_total >= 10  # 40 compared, skips aside


# -- 5: a counterexample that reproduces: files, analyse, check, replay -----------------------
def test_saved_counterexample_replays_to_the_same_disagreement(tmp_path: Path) -> None:
    family = cone_ray_polygons()
    report = fuzz(twin_function(), polygons=family, max_examples=30, settings=QUIET, save=tmp_path)
    (finding,) = report.findings
    comparison = finding.comparison
    path = tmp_path / "within-rounding.json"
    assert path in report.saved and (tmp_path / "report.json") in report.saved
    text = path.read_text()
    assert [tuple(v) for v in json.loads(text)["vertices"]] == list(comparison.doubles)
    assert load_polygon(path).vertices == tuple(
        (Fraction(x), Fraction(y)) for x, y in comparison.doubles
    )
    assert text.strip() in str(report)  # the printed polygon file is the saved one
    saved = json.loads((tmp_path / "report.json").read_text())
    assert saved["findings"][0]["polygon_file"] == "within-rounding.json"
    assert saved["findings"][0]["doubles_hex"][2] == [x.hex() for x in comparison.doubles[2]]
    # exactcap analyse sees the exact side of every disagreement
    analysed = json.loads(cli("analyse", str(path), "--json", cwd=tmp_path).stdout)
    exact = {
        (g["kind"], frozenset((k, v) for f in g["features"] for k, v in f.items()
                              if k in ("vertex", "edge"))): g["type"]
        for g in analysed["grasps"]
    }  # fmt: skip
    for d in comparison.disagreements:
        assert exact.get((d.kind.value, frozenset(d.features))) == d.exact_type
    # exactcap check finds the twin wrong at the very same features
    checked = json.loads(cli("check", str(path), "--json", cwd=tmp_path).stdout)
    wrong = {
        frozenset((k, v) for f in g["features"] for k, v in f.items() if k in ("vertex", "edge"))
        for g in checked["grasps"] if g["verdict"] == "wrong"
    }  # fmt: skip
    assert {frozenset(d.features) for d in comparison.disagreements} <= wrong
    # replay, in Python and on the command line
    assert str(replay(twin_function(), path)) == str(comparison)
    (tmp_path / "usercode.py").write_text(
        "from exactcap.fuzz import twin_function\nf = twin_function()\n"
    )
    replayed = cli("fuzz", "usercode:f", "--replay", str(path), cwd=tmp_path)
    assert replayed.returncode == 1 and replayed.stdout.strip() == str(comparison)


# -- 6: a seed pins a run, whatever else the script holds --------------------------------------
SCRIPT = """
import hashlib
from hypothesis import settings
from exactcap.fuzz import exact_function, fuzz
{extra}
seen = []
base = exact_function()
def f(vertices):
    seen.append(repr(vertices))
    return base(vertices)
settings.register_profile("pinned", database=None, deadline=None)
settings.load_profile("pinned")
fuzz(f, max_examples=60, seed={seed})
print(hashlib.sha256("".join(seen).encode()).hexdigest())
"""


def test_a_seed_pins_the_run_whatever_the_script_holds(tmp_path: Path) -> None:
    def digest(name: str, extra: str, seed: int = 0) -> str:
        (tmp_path / name).write_text(SCRIPT.format(extra=extra, seed=seed))
        run = subprocess.run(
            [sys.executable, name], cwd=tmp_path, capture_output=True, text=True, check=True
        )
        return run.stdout.strip()

    plain = digest("plain.py", "")
    # Integer literals >= 100 in a local module used to change what hypothesis drew.
    assert digest("constants.py", "CONSTANTS = [150, 250, 300, 1234, 4321, 777]") == plain
    assert digest("other_seed.py", "", seed=1) != plain


# -- 7: decisive or within rounding, with the float value, its bound and its exact value ------
def test_a_near_tie_is_within_rounding_with_its_numbers() -> None:
    result = compare(twin_function(), FUZZED, oracle="exact-input")
    (disagreement,) = result.disagreements
    assert disagreement.what == "extra" and disagreement.verdict == "within rounding"
    evidence = disagreement.evidence
    assert evidence.predicate == "cone at the first vertex, first ray" and evidence.exact == "0"
    assert 0 < evidence.float_value <= evidence.bound and not evidence.proven
    assert "float 1.3877787807814457e-17 +- 1.47e-16, exact 0" in str(disagreement)


def test_a_logic_bug_on_an_exact_tie_is_decisive() -> None:
    t_shape = [(-1.5, -7.0), (1.5, -7.0), (1.5, 1.0), (5.0, 1.0), (5.0, 4.5), (-5.0, 4.5),
               (-5.0, 1.0), (-1.5, 1.0)]  # fmt: skip
    assert compare(careful, t_shape)
    result = compare(inclusive, t_shape)
    assert not result and result.category == "decisive"
    for disagreement in result.disagreements:
        assert disagreement.what == "extra" and disagreement.evidence.proven
        assert disagreement.evidence.exact == "0" and disagreement.evidence.float_value == 0


# -- 8: raising forms, truth values, compare inside @given, settings and profiles --------------
def test_reports_are_false_when_something_was_found() -> None:
    assert fuzz(careful, polygons=star_polygons(), max_examples=30, settings=QUIET)
    assert not fuzz(inclusive, max_examples=50, settings=QUIET)
    with pytest.raises(AssertionError, match="Decisive disagreement") as raised:
        assert_agrees(inclusive, max_examples=50, settings=QUIET)
    assert '"vertices": [[' in str(raised.value)


def test_compare_works_inside_a_users_given() -> None:
    @settings(max_examples=50, database=None, deadline=None, derandomize=True)
    @given(staircase_polygons())
    def property_of_mine(vertices) -> None:
        result = compare(inclusive, vertices)
        assume(result.status != "skipped")
        assert result, result

    with pytest.raises(AssertionError, match="decisive"):
        property_of_mine()


def test_fuzz_inside_given_says_to_use_compare() -> None:
    @settings(max_examples=1, database=None)
    @given(st.just(0))
    def nested(_) -> None:
        fuzz(careful, max_examples=5)

    with pytest.raises(RuntimeError, match="compare"):
        nested()

    @settings(max_examples=1, database=None, suppress_health_check=[HealthCheck.nested_given])
    @given(st.just(0))
    def allowed(_) -> None:
        assert fuzz(careful, polygons=star_polygons(), max_examples=5, settings=QUIET)

    allowed()


def test_settings_and_the_loaded_profile_are_honoured() -> None:
    assert fuzz(careful, settings=settings(QUIET, max_examples=23)).examples == 23
    previous = settings.get_current_profile_name()
    settings.register_profile("exactcap-fuzz-test", max_examples=37, database=None)
    settings.load_profile("exactcap-fuzz-test")
    try:
        assert fuzz(careful, polygons=star_polygons()).examples == 37
    finally:
        settings.load_profile(previous)


def test_without_a_seed_the_example_database_replays_a_counterexample_first() -> None:
    database = InMemoryExampleDatabase()
    with_database = settings(database=database, max_examples=50, derandomize=False)
    # the first, unseeded search must find the bug: 50 examples missed it in 1 of 225 runs
    # (a CI run hit that), so it may search longer; it stops at the first decisive finding
    first = fuzz(inclusive, settings=settings(with_database, max_examples=1000), seed=None)
    assert first.findings[0].examples > 1 and database.data  # saved
    second = fuzz(inclusive, settings=with_database, seed=None)
    assert second.findings[0].examples == 1 and "no seed" in str(second)
    assert second.findings[0].comparison.doubles == first.findings[0].comparison.doubles


def test_the_deadline_applies_to_the_function() -> None:
    def slow(vertices):
        import time

        time.sleep(0.02)
        return careful(vertices)

    report = fuzz(
        slow, polygons=st.just(NOTCHED), max_examples=1,
        settings=settings(database=None, deadline=timedelta(milliseconds=5)),
    )  # fmt: skip
    assert [f.category for f in report.findings] == ["deadline"]
    assert "deadline 5 ms" in report.findings[0].comparison.problem


# -- 9: every fuzzing family draws clockwise polygons and can hold a grasp --------------------
def draws(strategy: st.SearchStrategy, count: int) -> list:
    seen: list = []

    @settings(max_examples=count, database=None, derandomize=True, deadline=None,
              suppress_health_check=list(HealthCheck), phases=[Phase.generate])  # fmt: skip
    @given(strategy)
    def collect(vertices) -> None:
        seen.append(vertices)

    collect()
    return seen


@pytest.mark.parametrize("name", sorted(FAMILIES))
def test_every_family_is_often_clockwise_and_can_hold_a_grasp(name: str) -> None:
    drawn = draws(FAMILIES[name](), 100)
    clockwise = sum(Polygon(v).orientation.value == "clockwise" for v in drawn) / len(drawn)
    assert clockwise >= 0.2, clockwise
    with_grasps = sum(any(int(g.type) in (1, 2) for g in analyse(Polygon(v)).grasps) for v in drawn)
    assert with_grasps > 0  # a family that can never hold a grasp tests no grasp list
    assert "kettner" not in FAMILIES and "staircase" in FAMILIES


# -- 10: reasons that read well ----------------------------------------------------------------
def test_long_exact_values_are_shortened_and_kept_whole_in_json() -> None:
    near_tie = [(0.0, 0.0), (0.1, 0.0), (0.1, 0.1), (0.2, 0.0), (10.0, 0.0), (10.0, 6.0),
                (0.5, 6.0), (0.4000000000000001, 0.4), (0.3, 6.0), (0.0, 6.0)]  # fmt: skip
    result = compare(twin_function(), near_tie)
    (disagreement,) = result.disagreements
    evidence = disagreement.evidence
    assert disagreement.verdict == "within rounding" and not evidence.proven
    assert Fraction(evidence.exact) == Fraction(3602879701896397, 2**109)  # 50 characters
    assert "exact ~5.55112e-18 (exact value: 50 characters" in str(disagreement)
    assert len(str(disagreement)) < 400
    assert disagreement.document()["evidence"]["exact"] == evidence.exact


def test_a_missed_convex_grasp_does_not_read_as_failing() -> None:
    result = compare(lambda v: [], [(0.0, 0.0), (4.0, 0.0), (2.0, 3.0)], types=(4,))
    assert result.disagreements and all(d.exact_type == 4 for d in result.disagreements)
    for disagreement in result.disagreements:
        assert "fails" not in str(disagreement) and "holds" in str(disagreement)


def test_cli_keeps_search_time_and_shrinking_apart(tmp_path: Path) -> None:
    (tmp_path / "usercode.py").write_text(
        "from exactcap.fuzz import twin_function\ngrasps = twin_function()\n"
    )
    run = cli(
        "fuzz", "usercode:grasps", "--family", "cone-ray", "--max-examples", "100", cwd=tmp_path
    )
    assert run.returncode == 1, run.stderr
    assert "found in" in run.stdout and "shrinking took" in run.stdout
    assert cli("fuzz", "usercode:grasps", "--family", "cone-ray", "--max-examples", "30",
               "--allow-rounding", cwd=tmp_path).returncode == 0  # fmt: skip
    as_json = cli("fuzz", "usercode:grasps", "--family", "cone-ray", "--max-examples", "30",
                  "--json", cwd=tmp_path)  # fmt: skip
    document = json.loads(as_json.stdout)
    assert document["ok"] is False and document["findings"][0]["category"] == "within rounding"


# -- arguments and the command line ------------------------------------------------------------
def test_fuzz_validates_arguments() -> None:
    with pytest.raises(TypeError):
        fuzz(42)  # type: ignore[arg-type]
    with pytest.raises(TypeError, match="strategy"):
        fuzz(careful, polygons=[NOTCHED])  # type: ignore[arg-type]
    with pytest.raises(ValueError, match="max_examples"):
        fuzz(careful, max_examples=0)
    with pytest.raises(ValueError, match="oracle"):
        fuzz(careful, oracle="floats")
    with pytest.raises(ValueError, match="types"):
        fuzz(careful, types=(7,))
    with pytest.raises(ValueError, match="kinds"):
        fuzz(careful, kinds=("pinching",))
    with pytest.raises(ValueError, match="radius"):
        fuzz(careful, radius=-1)
    with pytest.raises(TypeError, match="boolean"):
        compare(careful, [(True, 0), (1, 0), (0, 1)])
    with pytest.raises(InputError, match="MODULE:FUNCTION"):
        load_function("nocolon")
    assert set(FAMILIES) >= {"random", "near-degenerate", "notched-decimal", "staircase", "all"}


def test_cli_usage_errors_are_one_line(tmp_path: Path) -> None:
    for arguments in (
        ["fuzz", "nothere:f"],
        ["fuzz", "json:dumps", "--family", "kettner"],
        ["fuzz", "json:dumps", "--kinds", "pinching"],
        ["fuzz", "json:dumps", "--radius", "-1"],
        ["fuzz", "json:dumps", "--replay", "missing.json"],
    ):
        run = cli(*arguments, cwd=tmp_path)
        assert run.returncode == 2 and run.stderr.count("\n") == 1, (arguments, run.stderr)


def test_hostile_outputs_never_escape_as_internal_errors() -> None:
    pair = [{"vertex": 2}, {"vertex": 7}]
    for output in ("text", 42, {"type": 1}, [None], [{"type": "1", "features": []}],
                   [{"type": 1, "features": [{"vertex": 1.5}, {"vertex": 2}]}],
                   [{"type": 1, "kind": "pinching", "features": pair}],
                   [{"type": 1, "features": pair, "score": 1}]):  # fmt: skip
        result = compare(lambda v, out=output: out, NOTCHED)
        assert result.status == "malformed", output


def test_polygon_objects_and_exact_inputs_compare() -> None:
    assert compare(careful, Polygon(NOTCHED_RECTANGLE))
    assert compare(careful, NOTCHED_RECTANGLE)
    skipped = compare(careful, [(0, 0), (1, 1), (1, 0), (0, 1)])
    assert not skipped and skipped.status == "skipped" and "cross" in skipped.problem
