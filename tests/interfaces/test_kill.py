"""Nothing exactcap writes is ever left truncated: ``certify`` and ``batch`` killed at random.

Each command is started 20 times and killed with SIGKILL (the whole process group), some
runs after a random delay spread over its run time, others the moment a polled file shows
the writer at a chosen step (so the outcome does not hang on the machine's speed). After
every kill, each output file is absent, the old file, or complete and valid: a certificate
that parses and verifies; a batch output byte for byte the uninterrupted run's, its
``.partial`` journal a prefix of it (a torn last line allowed, as the resume drops it).
Only hidden temporary files (``.NAME.*``), which a
killed process cannot remove, may be left beside them.
"""

from __future__ import annotations

import contextlib
import json
import os
import random
import signal
import subprocess
import sys
import time
from collections.abc import Callable
from pathlib import Path

from benchmarks.polygons import random_star_polygon
from exactcap.certificates.verify import verify
from exactcap.cli import main
from tests.helpers import ROOT

RUNS = 20


def _kill_after(
    command: list[str], delay: float, cwd: Path, trigger: Callable[[], bool] | None = None
) -> None:
    """Run ``command`` and SIGKILL its group after ``delay`` seconds, or as soon as
    ``trigger()`` holds (polled), whichever comes first."""
    process = subprocess.Popen(
        command, cwd=cwd, start_new_session=True, stdout=subprocess.DEVNULL,
        stderr=subprocess.DEVNULL,
    )  # fmt: skip
    deadline = time.monotonic() + delay
    while time.monotonic() < deadline and process.poll() is None:
        if trigger is not None and trigger():
            break
        time.sleep(0.0005)
    with contextlib.suppress(ProcessLookupError):  # it may have finished
        os.killpg(process.pid, signal.SIGKILL)
    process.wait()


def _timed(command: list[str], cwd: Path) -> float:
    start = time.monotonic()
    subprocess.run(command, cwd=cwd, check=False, capture_output=True)
    return time.monotonic() - start


def _visible(folder: Path) -> set[str]:
    return {p.name for p in folder.iterdir() if not p.name.startswith(".")}


def test_certify_killed_at_random(tmp_path: Path) -> None:
    examples = ROOT / "examples"
    grasps = json.loads((examples / "notched-rectangle.grasps.json").read_text())
    grasps["grasps"] = [dict(c, id=f"#{i}") for i in range(200) for c in grasps["grasps"]]
    (tmp_path / "g.json").write_text(json.dumps(grasps))
    (tmp_path / "p.json").write_bytes((examples / "notched-rectangle.json").read_bytes())
    old = b'{"an": "old certificate"}\n'
    command = [sys.executable, "-m", "exactcap.cli", "certify", "p.json", "g.json", "-o", "c.json"]
    duration = _timed(command, tmp_path)
    reference = (tmp_path / "c.json").read_bytes()
    rng = random.Random(15)
    seen = {"old": 0, "new": 0}

    def writing() -> bool:  # a temporary certificate exists: the writer is mid-write
        return any(p.name.startswith(".c.json.") for p in tmp_path.iterdir())

    def changed() -> bool:  # the output no longer holds the old bytes: it has been renamed
        with contextlib.suppress(OSError):
            return (tmp_path / "c.json").read_bytes() != old
        return True

    # a third of the runs die at a random moment; a third the moment the temporary file
    # appears (before the rename, so both sides of it are observed on any machine, however
    # fast or loaded); a third the moment the output changes (just after the rename)
    modes: list[tuple[float, Callable[[], bool] | None]] = [
        (rng.uniform(0.2, 1.2), None) if run % 3 == 0 else (20.0, (writing, changed)[run % 3 - 1])
        for run in range(RUNS)
    ]
    for factor, trigger in modes:
        (tmp_path / "c.json").write_bytes(old)
        _kill_after(command, factor * duration, tmp_path, trigger)
        data = (tmp_path / "c.json").read_bytes()
        if data == old:
            seen["old"] += 1
        else:
            assert data == reference
            assert verify(json.loads(data)).startswith("certificate verified")
            seen["new"] += 1
        assert _visible(tmp_path) == {"c.json", "g.json", "p.json"}
    assert seen["old"] and seen["new"], seen  # both sides of the rename were observed


def test_batch_killed_at_random_then_resumed(tmp_path: Path) -> None:
    source = tmp_path / "in"
    source.mkdir()
    for k in range(60):
        vertices = random_star_polygon(20 + k % 15, seed=k)
        (source / f"p{k:03d}.json").write_text(json.dumps({"vertices": vertices}))
    assert main(["batch", str(source), "-o", str(tmp_path / "ref.jsonl"), "--workers", "1",
                 "--no-progress"]) == 0  # fmt: skip
    reference = (tmp_path / "ref.jsonl").read_bytes()
    lines = reference.splitlines(keepends=True)
    out, journal = tmp_path / "out.jsonl", tmp_path / "out.jsonl.partial"
    command = [sys.executable, "-m", "exactcap.cli", "batch", "in", "-o", "out.jsonl",
               "--workers", "1", "--no-progress"]  # fmt: skip
    duration = _timed(command, tmp_path)
    out.unlink()
    rng = random.Random(16)

    def grown(before: int) -> Callable[[], bool]:
        def check() -> bool:
            with contextlib.suppress(OSError):
                return journal.stat().st_size > before
            return False

        return check

    for run in range(RUNS):
        # each run resumes the last one's journal, so the kills land ever later in the work;
        # every other run dies the moment its first new record starts to reach the journal
        size = journal.stat().st_size if journal.exists() else 0
        trigger = grown(size) if run % 2 else None
        _kill_after(command, rng.uniform(0.2, 0.6) * duration, tmp_path, trigger)
        if out.exists():
            assert out.read_bytes() == reference
            assert not journal.exists()
            break
        if journal.exists():
            committed = journal.read_bytes().splitlines(keepends=True)
            complete = [line for line in committed if line.endswith(b"\n")]
            assert complete == lines[: len(complete)]
            assert len(committed) - len(complete) <= 1  # at most one torn last line
            if len(committed) > len(complete):
                assert lines[len(complete)].startswith(committed[-1])
    subprocess.run(command, cwd=tmp_path, check=False, capture_output=True)
    assert out.read_bytes() == reference
    assert not journal.exists()
