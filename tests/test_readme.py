"""The README says what exactcap does: its example sessions run and print what it shows.

Every ``$ exactcap ...`` line of the README's code blocks is run, in order, in a folder
holding the bundled examples (and the two files the README makes by hand: a bowtie, and a
certificate with claim 0's ``hi2`` changed to ``"27"``). What the README shows after it,
cut at each ``...``, must appear in the command's output (stdout then stderr, spaces and
line breaks folded, since the README wraps long lines). Every ``--option`` the README
names in backquotes must be an option of some subcommand, and every file it names under
``examples/`` must exist.
"""

from __future__ import annotations

import contextlib
import io
import json
import re
import shlex
import shutil
from pathlib import Path

import pytest

from exactcap.cli import _parser, main
from tests.helpers import ROOT

README = (ROOT / "README.md").read_text()


def sessions() -> list[tuple[str, str]]:
    """``(command line, what the README shows after it)`` for every ``$ exactcap`` line."""
    found = []
    blocks, inside = [], False
    for line in README.splitlines():
        if line.startswith("```"):
            inside = not inside
            if inside:
                blocks.append([])
        elif inside:
            blocks[-1].append(line)
    for block in blocks:
        command, shown = None, []
        for line in block:
            if line.startswith("$ exactcap"):
                if command is not None:
                    found.append((command, "\n".join(shown)))
                command, shown = line[2:], []
            elif command is not None:
                shown.append(line)
        if command is not None:
            found.append((command, "\n".join(shown)))
    return found


def fold(text: str) -> str:
    """Spaces and line breaks folded, and times (``0.3 s``) written alike: they vary."""
    return re.sub(r"\b\d+(\.\d+)? s\b", "T s", " ".join(text.split()))


def test_every_session_runs_and_prints_what_is_shown(
    tmp_path: Path, monkeypatch: pytest.MonkeyPatch
) -> None:
    shutil.copytree(ROOT / "examples", tmp_path / "examples")
    monkeypatch.syspath_prepend(str(tmp_path))  # the README's fuzz example imports from there
    (tmp_path / "bowtie.json").write_text('{"vertices": [[0, 0], [2, 2], [2, 0], [0, 2]]}')
    monkeypatch.chdir(tmp_path)
    ran = 0
    for command, shown in sessions():
        if "cert-tampered.json" in command:
            document = json.loads((tmp_path / "cert.json").read_text())
            document["claims"][0]["witnesses"]["interval"]["hi2"] = "27"
            (tmp_path / "cert-tampered.json").write_text(json.dumps(document))
        out, err = io.StringIO(), io.StringIO()
        with contextlib.redirect_stdout(out), contextlib.redirect_stderr(err):
            code = main(shlex.split(command)[1:])
        assert code in (0, 1, 2), (command, err.getvalue())
        printed = fold(out.getvalue() + "\n" + err.getvalue())
        for piece in shown.split("..."):
            assert fold(piece) in printed, (command, piece)
        ran += 1
    assert ran >= 9


def _options() -> set[str]:
    parser = _parser()
    found = set(parser._option_string_actions)
    for action in parser._subparsers._group_actions:  # type: ignore[union-attr]
        for sub in action.choices.values():  # type: ignore[union-attr]
            found |= set(sub._option_string_actions)
    return found


def test_every_option_named_exists() -> None:
    named = set(re.findall(r"`[^`]*?(--[a-z][a-z-]+)", README))
    assert named, "the README names options"
    assert named - _options() == set()


def test_every_example_named_exists() -> None:
    for name in set(re.findall(r"examples/[\w./-]+\.json", README)):
        assert (ROOT / name).is_file(), name


def test_no_install_hint_names_an_index_package() -> None:
    """exactcap is installed from its clone: ``pip install '.[plot]'``, never
    ``'exactcap[plot]'``, which fails on a fresh machine."""
    assert "exactcap[" not in README
    for path in (ROOT / "exactcap").rglob("*.py"):
        assert "exactcap[" not in path.read_text(), path
