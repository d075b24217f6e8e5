"""Disc fingers (``radius=``, ``--radius``) and stretching grasps (``kinds="both"``) are
fuzzed with the same contract: findings classified, shrunk, saved and replayed."""

from __future__ import annotations

import json
import subprocess
import sys
from pathlib import Path

from hypothesis import settings

from exactcap.fuzz import FAMILIES, compare, exact_function, fuzz, replay, twin_function
from examples.planted_grasps import Bugs, ignores_the_radius, paper_grasps

QUIET = settings(database=None, deadline=None)
ALL_TYPES = range(1, 7)


def describe(feature) -> str:
    """A harness feature name as ``exactcap analyse --radius`` describes it."""
    name, payload = feature
    if name == "corner":
        first, second = payload
        return f"{first[0]}-{second[0]} corner of {describe(first)} and {describe(second)}"
    return {"vertex": "offset vertex of vertex", "edge": "offset of edge",
            "arc": "arc of vertex"}[name] + f" {payload}"  # fmt: skip


def test_exact_disc_code_agrees_on_every_type_and_kind() -> None:
    report = fuzz(exact_function(), radius="1/10", kinds="both", types=ALL_TYPES,
                  max_examples=20, settings=QUIET)  # fmt: skip
    assert report and report.examples == 20


def test_the_disc_twin_is_never_decisive() -> None:
    report = fuzz(twin_function(), polygons=FAMILIES["random"](), radius="1/4", kinds="both",
                  types=ALL_TYPES, max_examples=15, settings=QUIET)  # fmt: skip
    assert all(f.category == "within rounding" for f in report.findings)


def test_point_code_for_disc_fingers_is_caught_decisively(tmp_path: Path) -> None:
    report = fuzz(ignores_the_radius, radius=2, max_examples=30, settings=QUIET, save=tmp_path)
    (finding,) = report.findings
    assert finding.category == "decisive" and finding.examples <= 30
    comparison = finding.comparison
    texts = [str(d) for d in comparison.disagreements]
    assert any("is not a corner of the grown boundary" in t for t in texts)
    missing = [d for d in comparison.disagreements if d.what == "missing"]
    assert missing and any(f[0] == "corner" for d in missing for f in d.features)
    assert "disc radius 2" in str(report)
    # The saved file replays, and exactcap analyse --radius sees the exact side.
    path = tmp_path / "decisive.json"
    assert str(replay(ignores_the_radius, path, radius=2)) == str(comparison)
    analysed = subprocess.run(
        [sys.executable, "-m", "exactcap.cli", "analyse", str(path), "--radius", "2", "--json"],
        capture_output=True, text=True, check=True,
    )  # fmt: skip
    document = json.loads(analysed.stdout)
    listed = {
        (g["type"], frozenset(f["description"] for f in g["features"]))
        for g in document["grasps"] + document["others"]
    }
    for disagreement in missing:
        names = frozenset(describe(f) for f in disagreement.features)
        assert (disagreement.exact_type, names) in listed


def test_disc_features_are_checked() -> None:
    square = [(0.0, 0.0), (4.0, 0.0), (4.0, 4.0), (0.0, 4.0)]
    pinches = [{"type": 6, "features": [{"arc": a}, {"arc": a + 2}]} for a in (0, 1)]
    arc = compare(lambda v, r: pinches, square, radius=1, types=(6,))
    assert arc, arc  # the two diagonal pinches of a square, at its arcs
    assert not compare(lambda v, r: pinches[:1], square, radius=1, types=(6,))
    corner = compare(
        lambda v, r: [{"type": 2, "features": [{"corner": [{"arc": 0}, {"vertex": 1}]},
                                               {"edge": 2}]}],
        square, radius=1,
    )  # fmt: skip
    assert corner.status == "malformed" and "edges or arcs" in corner.problem
    point_names = compare(lambda v: [{"type": 6, "features": [{"arc": 0}, {"arc": 2}]}], square)
    assert point_names.status == "malformed"


def test_stretching_is_fuzzed_too() -> None:
    assert fuzz(exact_function(), kinds="both", types=ALL_TYPES, max_examples=50, settings=QUIET)
    careful = fuzz(lambda v: paper_grasps(v, stretching=True), kinds="both",
                   max_examples=100, settings=QUIET)  # fmt: skip
    assert all(f.category == "within rounding" for f in careful.findings)
    swapped = fuzz(lambda v: paper_grasps(v, Bugs(stretching_unswapped=True), stretching=True),
                   kinds="both", max_examples=50, settings=QUIET)  # fmt: skip
    (finding,) = [f for f in swapped.findings if f.category == "decisive"]
    assert any(d.kind.value == "stretching" for d in finding.comparison.decisive)


def test_cli_takes_radius_and_kinds_both(tmp_path: Path) -> None:
    (tmp_path / "usercode.py").write_text(
        "from exactcap.fuzz import exact_function\ngrasps = exact_function()\n"
    )
    run = subprocess.run(
        [sys.executable, "-m", "exactcap.cli", "fuzz", "usercode:grasps", "--kinds", "both",
         "--types", "1,2,3,4,5,6", "--radius", "1/10", "--max-examples", "10"],
        cwd=tmp_path, capture_output=True, text=True, check=False,
    )  # fmt: skip
    assert run.returncode == 0, run.stderr + run.stdout
    assert "No disagreement in 10 examples" in run.stdout
