"""The command line: the acceptance example, JSON shape, and one-line errors with exit 2."""

from __future__ import annotations

import json
import shutil
import subprocess
from pathlib import Path

import pytest

from exactcap.cli import main
from tests.helpers import NOTCHED_RECTANGLE, ROOT

EXAMPLE = ROOT / "examples" / "notched-rectangle.json"


def run(capsys: pytest.CaptureFixture[str], *args: str) -> tuple[int, str, str]:
    code = main(list(args))
    out, err = capsys.readouterr()
    return code, out, err


def write(tmp_path: Path, content: str | bytes, name: str = "polygon.json") -> str:
    path = tmp_path / name
    if isinstance(content, bytes):
        path.write_bytes(content)
    else:
        path.write_text(content)
    return str(path)


def immobilizing_squeezing(document: dict) -> list[dict]:
    return [
        g for g in document["grasps"]
        if g["kind"] == "squeezing" and g["type"] in (1, 2) and g["immobilizing"]
    ]  # fmt: skip


def test_acceptance_notched_rectangle(capsys: pytest.CaptureFixture[str], tmp_path: Path) -> None:
    code, out, err = run(capsys, "analyse", str(EXAMPLE), "--json")
    assert code == 0 and err == ""
    document = json.loads(out)
    (grasp,) = immobilizing_squeezing(document)
    assert grasp["type"] == 1
    assert grasp["features"] == [{"vertex": 2}, {"vertex": 7}]
    assert grasp["fingers"] == [["5", "1"], ["5", "5"]]
    assert grasp["interval"]["lo_squared"] == "16"
    assert grasp["interval"]["hi_squared"] == "26"
    assert grasp["interval"]["lo"] == 4.0
    assert grasp["interval"]["hi"] == 26**0.5
    assert grasp["interval"]["width"] == 1.099019513592785
    assert document["grasps"][0] == grasp  # ranked grasps come first
    reversed_file = write(tmp_path, json.dumps({"vertices": NOTCHED_RECTANGLE[::-1]}))
    code, out, _ = run(capsys, "analyse", reversed_file, "--json")
    (backward,) = immobilizing_squeezing(json.loads(out))
    assert backward["features"] == [{"vertex": 2}, {"vertex": 7}]  # 9 - 7 and 9 - 2
    assert backward["fingers"] == [["5", "5"], ["5", "1"]]
    assert backward["interval"] == grasp["interval"] | {
        "attained": backward["interval"]["attained"]
    }


def test_every_grasp_has_the_documented_keys(capsys: pytest.CaptureFixture[str]) -> None:
    _, out, _ = run(capsys, "analyse", str(EXAMPLE), "--json", "--stretching", "all")
    document = json.loads(out)
    assert document["polygon"]["reflex_vertices"] == [2, 7]
    for grasp in document["grasps"]:
        assert grasp["type"] in range(1, 7)
        assert grasp["kind"] in ("squeezing", "stretching")
        assert isinstance(grasp["immobilizing"], bool)
        assert all(set(f) <= {"vertex", "edge", "merged_edges"} for f in grasp["features"])
        if grasp["type"] == 3:
            assert grasp["fingers"] is None and len(grasp["family"]) == 2
        else:
            assert all(isinstance(c, str) for p in grasp["fingers"] for c in p)
        has_interval = grasp["kind"] == "squeezing" and grasp["type"] in (1, 2)
        assert ("interval" in grasp) == has_interval


def test_json_output_is_deterministic(capsys: pytest.CaptureFixture[str]) -> None:
    first = run(capsys, "analyse", str(EXAMPLE), "--json")[1]
    second = run(capsys, "analyse", str(EXAMPLE), "--json")[1]
    assert first == second


def test_text_report(capsys: pytest.CaptureFixture[str]) -> None:
    code, out, _ = run(capsys, "analyse", str(EXAMPLE))
    assert code == 0
    assert "v2, v7" in out and "5.099019514" in out and "26" in out


BAD_INPUTS = {
    "too few": '{"vertices": [[0, 0], [1, 0]]}',
    "repeated": '{"vertices": [[0, 0], [1, 0], [1, 1], [0, 0]]}',
    "zero area": '{"vertices": [[0, 0], [1, 1], [2, 2]]}',
    "crossing": '{"vertices": [[0, 0], [2, 2], [2, 0], [0, 2]]}',
    "touching": '{"vertices": [[0, 0], [4, 0], [4, 2], [1, 0], [0, 2]]}',
    "overlapping adjacent": '{"vertices": [[0, 0], [2, 0], [1, 0], [1, 1]]}',
    "straight": '{"vertices": [[0, 0], [0.7, 0.4], [2.1, 1.2], [0, 3]]}',
    "NaN": '{"vertices": [[0, 0], [NaN, 0], [0, 1]]}',
    "Infinity": '{"vertices": [[0, 0], [Infinity, 0], [0, 1]]}',
    "boolean": '{"vertices": [[0, 0], [true, 0], [0, 1]]}',
    "null": '{"vertices": [[0, 0], [null, 0], [0, 1]]}',
    "garbage number": '{"vertices": [[0, 0], ["1/0", 0], [0, 1]]}',
    "huge exponent": '{"vertices": [[0, 0], [1e999999, 0], [0, 1]]}',
    "not a pair": '{"vertices": [[0, 0], [1, 0, 0], [0, 1]]}',
    "not a list": '{"vertices": {"a": 1}}',
    "missing vertices": '{"name": "x"}',
    "unknown key": '{"vertices": [[0, 0], [1, 0], [0, 1]], "colour": "red"}',
    "duplicate key": '{"vertices": [[0, 0], [1, 0], [0, 1]], "vertices": []}',
    "malformed": '{"vertices": [[0, 0], [1, 0], [0, 1]',
    "top level list": "[[0, 0], [1, 0], [0, 1]]",
    "name not a string": '{"vertices": [[0, 0], [1, 0], [0, 1]], "name": 5}',
    "deep nesting": "[" * 100000 + "]" * 100000,
}


@pytest.mark.parametrize("case", sorted(BAD_INPUTS))
def test_bad_input_is_one_line_and_exit_2(
    capsys: pytest.CaptureFixture[str], tmp_path: Path, case: str
) -> None:
    code, out, err = run(capsys, "analyse", write(tmp_path, BAD_INPUTS[case]), "--json")
    assert code == 2, err
    assert out == ""
    assert err.count("\n") == 1 and err.startswith("exactcap: error: ")
    assert "Traceback" not in err
    assert "polygon.json" in err


def test_specific_messages(capsys: pytest.CaptureFixture[str], tmp_path: Path) -> None:
    expectations = {
        "straight": "vertex 1 (7/10, 2/5) is straight",
        "crossing": "edges 0 and 2 cross at (1, 1)",
        "duplicate key": "duplicate key 'vertices'",
        "NaN": "NaN is not an exact number",
        "boolean": "vertex 1: x: True is a boolean",
        "huge exponent": "exponent outside",
        "malformed": "invalid JSON at line 1",
    }
    for case, expected in expectations.items():
        _, _, err = run(capsys, "analyse", write(tmp_path, BAD_INPUTS[case]))
        assert expected in err, (case, err)


def test_unreadable_files(capsys: pytest.CaptureFixture[str], tmp_path: Path) -> None:
    code, _, err = run(capsys, "analyse", str(tmp_path / "missing.json"))
    assert code == 2 and "cannot read" in err and err.count("\n") == 1
    code, _, err = run(capsys, "analyse", write(tmp_path, b'{"vertices": "\xff"}'))
    assert code == 2 and "not UTF-8" in err


def test_merge_collinear_option(capsys: pytest.CaptureFixture[str], tmp_path: Path) -> None:
    path = write(tmp_path, BAD_INPUTS["straight"])
    code, out, _ = run(capsys, "analyse", path, "--json", "--merge-collinear")
    assert code == 0
    assert json.loads(out)["polygon"]["merged_vertices"] == [1]


def test_usage_errors_are_one_line(capsys: pytest.CaptureFixture[str]) -> None:
    assert main(["analyse"]) == 2  # main returns every status, usage errors included
    assert capsys.readouterr().err.count("\n") == 1


@pytest.mark.skipif(shutil.which("exactcap") is None, reason="console script not installed")
def test_console_script(tmp_path: Path) -> None:
    done = subprocess.run(
        ["exactcap", "analyse", str(EXAMPLE), "--json"], capture_output=True, text=True, check=False
    )
    assert done.returncode == 0
    assert json.loads(done.stdout)["grasps"][0]["interval"]["hi_squared"] == "26"
    bad = subprocess.run(
        ["exactcap", "analyse", write(tmp_path, BAD_INPUTS["crossing"])],
        check=False,
        capture_output=True,
        text=True,
    )
    assert bad.returncode == 2 and bad.stderr.count("\n") == 1


def test_float_engine_has_the_same_shape(capsys: pytest.CaptureFixture[str]) -> None:
    assert main(["analyse", str(EXAMPLE), "--json", "--engine", "float"]) == 0
    document = json.loads(capsys.readouterr().out)
    assert document["engine"].startswith("float64")
    (grasp,) = immobilizing_squeezing(document)
    assert grasp["features"] == [{"vertex": 2}, {"vertex": 7}]
    assert grasp["interval"]["hi_squared"] == 26.0
    assert main(["analyse", str(EXAMPLE), "--engine", "float"]) == 0
    assert "float64 twin" in capsys.readouterr().out


def test_selection_options(capsys: pytest.CaptureFixture[str]) -> None:
    """--types searches fewer types, --immobilizing only types 1-2 (and stretching 1),
    --top lists the first K in output order and says how many more were found."""
    flanged = str(ROOT / "examples" / "flanged-bar.json")
    code, out, _ = run(capsys, "analyse", flanged, "--immobilizing", "--json")
    document = json.loads(out)
    assert code == 0 and all(g["immobilizing"] for g in document["grasps"])
    assert set(document["counts"]["squeezing"]) == {"1", "2"}
    code, out, _ = run(capsys, "analyse", flanged, "--types", "5,6", "--json")
    assert {g["type"] for g in json.loads(out)["grasps"]} <= {5, 6}
    code, out, _ = run(capsys, "analyse", flanged, "--top", "2")
    every = run(capsys, "analyse", flanged, "--json")[1]
    more = len(json.loads(every)["grasps"]) - 2
    assert f"... and {more} more grasps (--top 2)" in out
    code, out, _ = run(capsys, "analyse", flanged, "--top", "2", "--json")
    assert json.loads(out)["grasps"] == json.loads(every)["grasps"][:2]
    code, _, err = run(capsys, "analyse", flanged, "--jsonl", "--top", "2")
    assert code == 2 and "unranked" in err
    code, out, _ = run(capsys, "analyse", flanged, "--radius", "1/10", "--immobilizing", "--json")
    assert code == 0 and json.loads(out)["others"] == []


def test_every_option_has_help() -> None:
    """Every option and argument of every subcommand says what it is for in --help."""
    import argparse

    from exactcap.cli import _parser

    parser = _parser()
    missing = [
        f"{name} {action.option_strings or action.dest}"
        for group in parser._subparsers._group_actions  # type: ignore[union-attr]
        for name, sub in group.choices.items()  # type: ignore[union-attr]
        for action in sub._actions
        if not isinstance(action, argparse._HelpAction) and not action.help
    ]
    assert missing == []
