"""Progress: shown on a terminal, absent on a pipe and with --quiet, never in the output."""

from __future__ import annotations

import json
import os
import pty
import subprocess
import sys
import threading
from pathlib import Path

import pytest

from benchmarks.polygons import random_star_polygon
from exactcap.progress import showing, task


class Recorder:
    """A sink that remembers every call."""

    def __init__(self) -> None:
        self.calls: list[tuple[str, object]] = []

    def start(self, label: str, total: int | None) -> None:
        self.calls.append(("start", (label, total)))

    def advance(self, steps: int) -> None:
        self.calls.append(("advance", steps))

    def stop(self) -> None:
        self.calls.append(("stop", None))


def test_tasks_report_to_the_installed_sink_only() -> None:
    with task("nothing installed", 3) as advance:
        advance(1)  # a no-op: nothing to check but that it does not fail
    recorder = Recorder()
    with showing(recorder), task("outer", 2) as outer:
        outer(1)
        with task("inner", None) as inner:
            inner(5)
        outer(1)
    assert recorder.calls == [
        ("start", ("outer", 2)),
        ("advance", 1),
        ("start", ("inner", None)),
        ("advance", 5),
        ("stop", None),
        ("advance", 1),
        ("stop", None),
    ]
    with task("after", 1) as advance:
        advance(1)
    assert len(recorder.calls) == 7  # the sink is gone outside its block


def test_the_analysis_advances_once_per_row_to_the_total() -> None:
    from exactcap import Polygon, analyse

    recorder = Recorder()
    with showing(recorder):
        analyse(Polygon(random_star_polygon(40, seed=2)))
    (start,) = [value for call, value in recorder.calls if call == "start"]
    label, total = start  # type: ignore[misc]
    steps = sum(value for call, value in recorder.calls if call == "advance")  # type: ignore[misc]
    assert label.startswith("exact search") and steps == total == 3 * 40


def _run(arguments: list[str], terminal: bool, delay: str | None = "0") -> tuple[bytes, bytes]:
    """Run the CLI with stderr on a pseudo-terminal or a pipe: ``(stdout, stderr)``."""
    environment = {k: v for k, v in os.environ.items() if k != "EXACTCAP_PROGRESS_DELAY"}
    if delay is not None:
        environment["EXACTCAP_PROGRESS_DELAY"] = delay
    command = [sys.executable, "-m", "exactcap.cli", *arguments]
    if not terminal:
        done = subprocess.run(command, capture_output=True, env=environment, check=False)
        return done.stdout, done.stderr
    leader, follower = pty.openpty()
    captured = bytearray()

    def drain() -> None:
        while True:
            try:
                chunk = os.read(leader, 65536)
            except OSError:  # the terminal closed
                return
            if not chunk:
                return
            captured.extend(chunk)

    reader = threading.Thread(target=drain)
    reader.start()
    try:
        done = subprocess.run(
            command, stdout=subprocess.PIPE, stderr=follower, env=environment, check=False
        )
    finally:
        os.close(follower)
        reader.join(timeout=30)
        os.close(leader)
    return done.stdout, bytes(captured)


@pytest.fixture(scope="module")
def star(tmp_path_factory: pytest.TempPathFactory) -> Path:
    path = tmp_path_factory.mktemp("progress") / "star.json"
    vertices = [[str(x), str(y)] for x, y in random_star_polygon(150, seed=1)]
    path.write_text(json.dumps({"name": "star", "vertices": vertices}))
    return path


@pytest.mark.parametrize(
    ("arguments", "label"),
    [
        (["analyse", "{star}", "--json"], b"exact search"),
        (["analyse", "{star}"], b"laying out the report"),
        (["check", "{star}"], b"census"),
        (["analyse", "{star}", "--global", "--types", "1,2"], b"whole polygon: sweep"),
        (["analyse", "{star}", "--radius", "1/10"], b"disc grasps: corner pairs"),
    ],
)
def test_progress_on_a_terminal_only(star: Path, arguments: list[str], label: bytes) -> None:
    arguments = [a.replace("{star}", str(star)) for a in arguments]
    piped_out, piped_err = _run(arguments, terminal=False)
    shown_out, shown_err = _run(arguments, terminal=True)
    quiet_out, quiet_err = _run([*arguments, "--quiet"], terminal=True)
    assert piped_err == b"" and quiet_err == b""
    assert label in shown_err
    assert piped_out == shown_out == quiet_out and piped_out


def test_a_short_command_shows_nothing_on_a_terminal() -> None:
    """Bars appear after a second of work (the default delay): a small analysis is done
    before."""
    example = Path(__file__).parents[2] / "examples" / "notched-rectangle.json"
    out, err = _run(["analyse", str(example)], terminal=True, delay=None)
    assert out and err == b""
