"""The fuzz harness: catches a wrong function, passes the exact core, finds the twin's flips."""

from __future__ import annotations

import subprocess
import sys
from pathlib import Path

import pytest

from exactcap import strategies as strats
from exactcap.errors import InputError
from exactcap.fuzz import FAMILIES, exact_function, fuzz, load_function, twin_function


def inclusive_cones(vertices: list[tuple[float, float]]) -> list[dict]:
    """A deliberately wrong float type-1 finder: it counts a cone's bounding rays as inside."""
    n = len(vertices)
    area = sum(
        vertices[i][0] * vertices[(i + 1) % n][1] - vertices[(i + 1) % n][0] * vertices[i][1]
        for i in range(n)
    )
    order = list(range(n)) if area > 0 else list(reversed(range(n)))
    v = [vertices[i] for i in order]

    def normal(a, b):
        return (-(b[1] - a[1]), b[0] - a[0])

    def cross(p, q):
        return p[0] * q[1] - p[1] * q[0]

    cones = []
    for k in range(n):
        d_in = (v[k][0] - v[k - 1][0], v[k][1] - v[k - 1][1])
        d_out = (v[(k + 1) % n][0] - v[k][0], v[(k + 1) % n][1] - v[k][1])
        concave = cross(d_in, d_out) < 0
        a, b = normal(v[k - 1], v[k]), normal(v[k], v[(k + 1) % n])
        cones.append((concave, (b, a) if concave else (a, b)))
    found = []
    for m in range(n):
        for k in range(m + 1, n):
            if not (cones[m][0] and cones[k][0]):
                continue
            w = (v[k][0] - v[m][0], v[k][1] - v[m][1])
            back = (-w[0], -w[1])
            (am, bm), (ak, bk) = cones[m][1], cones[k][1]
            if (
                cross(am, w) >= 0
                and cross(w, bm) >= 0
                and cross(ak, back) >= 0
                and cross(back, bk) >= 0
            ):
                found.append({"type": 1, "features": [{"vertex": order[m]}, {"vertex": order[k]}]})
    return found


def test_wrong_function_is_caught_with_a_shrunk_example() -> None:
    report = fuzz(
        inclusive_cones,
        polygons=strats.cone_ray_polygons(offset="exact"),
        types=(1,),
        max_examples=100,
    )
    assert report.found
    assert report.counterexample is not None and len(report.counterexample) <= 10
    (extra,) = [d for d in report.disagreements if d.what == "extra"]
    assert "= 0 (needs > 0: fails)" in extra.reason or "= 0 (needs < 0: fails)" in extra.reason
    assert "extra: the function reports" in str(report)


def test_exact_core_finds_nothing_against_itself() -> None:
    report = fuzz(
        exact_function(), max_examples=150, types=range(1, 7), kinds=("squeezing", "stretching")
    )
    assert not report.found and report.examples >= 100


def test_twin_disagrees_on_decimal_notched_rectangles() -> None:
    family = strats.notched_rectangles(decimal_places=(1, 3))
    report = fuzz(twin_function(), polygons=family, oracle="exact-input", max_examples=300)
    assert report.found
    assert any("exact:" in d.reason for d in report.disagreements)
    doubles_report = fuzz(twin_function(), polygons=family, oracle="doubles", max_examples=600)
    assert doubles_report.found


def test_fuzz_validates_arguments() -> None:
    with pytest.raises(TypeError):
        fuzz(42)  # type: ignore[arg-type]
    with pytest.raises(ValueError, match="max_examples"):
        fuzz(exact_function(), max_examples=0)
    with pytest.raises(ValueError, match="oracle"):
        fuzz(exact_function(), oracle="floats")  # type: ignore[arg-type]
    with pytest.raises(ValueError, match="types"):
        fuzz(exact_function(), types=(7,))
    with pytest.raises(InputError, match="MODULE:FUNCTION"):
        load_function("nocolon")
    assert set(FAMILIES) >= {"random", "near-degenerate", "notched-decimal", "all"}


def test_cli_fuzz(tmp_path: Path) -> None:
    (tmp_path / "usercode.py").write_text(
        "from exactcap.fuzz import twin_function\ngrasps = twin_function()\n"
    )
    run = subprocess.run(
        [sys.executable, "-m", "exactcap.cli", "fuzz", "usercode:grasps", "--family", "cone-ray",
         "--max-examples", "100"],
        cwd=tmp_path, capture_output=True, text=True, check=False,
    )  # fmt: skip
    assert run.returncode == 1, run.stderr
    assert "Disagreement found" in run.stdout
    missing = subprocess.run(
        [sys.executable, "-m", "exactcap.cli", "fuzz", "nothere:f"],
        cwd=tmp_path, capture_output=True, text=True, check=False,
    )  # fmt: skip
    assert missing.returncode == 2 and missing.stderr.count("\n") == 1
