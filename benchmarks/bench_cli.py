"""What a user runs against the library call it wraps: CPU time and peak memory, per n.

Usage: ``python -m benchmarks.bench_cli [--sizes 200 600 2000 10000] [--repeat 3]
[--repeat-large 1] [--only analyse-json check ...] [--disc-up-to 200] [--global-up-to 800]``

For random star polygons (``benchmarks.polygons.random_star_polygon``, seed 1, coordinates
up to 10^6) each command runs as a fresh process, ``python -m exactcap.cli ...`` with its
output to ``/dev/null``, and is measured by the kernel (``os.wait4``: user + system CPU
seconds and peak resident memory, the interpreter's start-up included), started from a
small launcher process so that its peak is its own. Next to it, the
library call the command wraps runs in this process (CPU seconds): ``analyse()`` for the
analyse variants and ``check``, ``analyse_disc`` for ``--radius``, ``analyse`` plus
``global_results`` for ``--global``. Printed per row: both times, ``cli/api`` (the cost of
being a command: reading, writing, start-up), ``cli/analyse`` (against the plain API
analysis, the yardstick of the performance issue) and the peak memory. At n = 10^4 only
types 1 and 2 are searched (``--types 1,2``). Times are the best of ``--repeat`` runs
(``--repeat-large`` at n >= 2000, default one), taken in turn (the command, its library
call, the plain analysis, the command again, ...), so that on a shared machine whose speed
drifts each ratio compares runs seconds apart; compare rows of one run, not runs. The package's
bytecode is compiled first (``compileall``), as ``pip install`` leaves an installed package,
so that no command counts compiling exactcap's sources (with ``PYTHONDONTWRITEBYTECODE``
set, an uncompiled source tree would be compiled again by every process: ~0.1 s).
"""

from __future__ import annotations

import argparse
import compileall
import json
import math
import os
import platform
import subprocess
import sys
import tempfile
import time
from collections.abc import Callable
from dataclasses import dataclass
from fractions import Fraction
from pathlib import Path

from benchmarks.polygons import random_star_polygon

#: The disc radius of the ``--radius`` rows (the issue's 1/10).
RADIUS = Fraction(1, 10)


@dataclass(frozen=True)
class Job:
    """One row: a CLI command and the API call it wraps."""

    name: str
    arguments: tuple[str, ...]
    api: str  # "analyse", "check", "disc" or "global"


JOBS = (
    Job("analyse", (), "analyse"),
    Job("analyse-json", ("--json",), "analyse"),
    Job("analyse-jsonl", ("--jsonl",), "analyse"),
    Job("check", (), "check"),
    Job("radius", ("--radius", str(RADIUS)), "disc"),
    Job("global", ("--global",), "global"),
    Job("global-json", ("--global", "--json"), "global"),
)


#: Run by a fresh small interpreter: starts the command and prints its CPU time and peak
#: memory. A child forked straight from this process would count this process's memory (the
#: library calls' results) in its peak: Linux keeps the high-water mark across ``exec``.
LAUNCHER = """
import os, subprocess, sys
with open(os.devnull, "wb") as sink:
    child = subprocess.Popen(sys.argv[1:], stdout=sink, stderr=subprocess.PIPE)
    error = child.stderr.read().decode(errors="replace")
    _, status, usage = os.wait4(child.pid, 0)
print(os.waitstatus_to_exitcode(status), usage.ru_utime + usage.ru_stime, usage.ru_maxrss)
sys.stderr.write(error)
"""


def cli_run(command: list[str]) -> tuple[float, float]:
    """CPU seconds (user + system) and peak memory (MiB) of one process, by the kernel."""
    done = subprocess.run(
        [sys.executable, "-c", LAUNCHER, *command], capture_output=True, text=True, check=True
    )
    code, cpu, peak = done.stdout.split()
    if int(code) not in (0, 1):  # check exits 1 when something is not certified
        raise SystemExit(f"{' '.join(command)} failed ({code}): {done.stderr.strip()}")
    return float(cpu), int(peak) / 1024


def api_job(kind: str, path: Path, types: frozenset[int] | None) -> Callable[[], object]:
    """The library call a command wraps, on the polygon of ``path`` (loaded here, once)."""
    from exactcap import analyse
    from exactcap.inputs.polygon_files import load_polygon

    polygon = load_polygon(path)

    def job() -> object:
        if kind == "analyse":
            return analyse(polygon, types=types)
        if kind == "check":
            from exactcap.robustness.checker import check

            return check(polygon, types=types)
        if kind == "disc":
            from exactcap.discs.grasps import analyse_disc

            return analyse_disc(polygon, RADIUS)
        from exactcap.cages.analysis import global_results

        return global_results(analyse(polygon, types=types))

    return job


def cpu_seconds(job: Callable[[], object]) -> float:
    """CPU seconds of one call of ``job`` in this process."""
    start = time.process_time()
    job()
    return time.process_time() - start


@dataclass(frozen=True)
class Measured:
    """Best-of-``repeat`` CPU seconds of a command, its library call and plain analysis,
    measured in turn (command, call, analysis, command, ...), and the command's peak MiB."""

    cli: float
    api: float
    plain: float
    peak: float


def measure(
    command: list[str], kind: str, path: Path, types: frozenset[int] | None, repeat: int
) -> Measured:
    """Run the command, its library call and the plain analysis in turn, ``repeat`` times:
    on a shared machine whose speed drifts, each ratio compares runs seconds apart."""
    api = api_job(kind, path, types)
    plain = api if kind == "analyse" else api_job("analyse", path, types)
    cli_runs, api_runs, plain_runs = [], [], []
    for _ in range(repeat):
        cli_runs.append(cli_run(command))
        api_runs.append(cpu_seconds(api))
        plain_runs.append(api_runs[-1] if plain is api else cpu_seconds(plain))
    return Measured(
        cli=min(cpu for cpu, _ in cli_runs),
        api=min(api_runs),
        plain=min(plain_runs),
        peak=max(memory for _, memory in cli_runs),
    )


def polygon_file(folder: Path, n: int) -> Path:
    path = folder / f"star{n}.json"
    vertices = [[x, y] for x, y in random_star_polygon(n, seed=1)]
    path.write_text(json.dumps({"name": f"random star {n}", "vertices": vertices}))
    return path


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--sizes", type=int, nargs="+", default=[200, 600, 2000, 10000])
    parser.add_argument("--repeat", type=int, default=3)
    parser.add_argument("--repeat-large", type=int, default=1, help="repeats at n >= 2000")
    parser.add_argument("--only", nargs="+", choices=[job.name for job in JOBS])
    parser.add_argument("--disc-up-to", type=int, default=200, help="largest n for --radius")
    parser.add_argument("--global-up-to", type=int, default=800, help="largest n for --global")
    parser.add_argument("--check-up-to", type=int, default=2000, help="largest n for check")
    arguments = parser.parse_args()
    limits = {"disc": arguments.disc_up_to, "global": arguments.global_up_to}
    limits["check"] = arguments.check_up_to
    jobs = [job for job in JOBS if arguments.only is None or job.name in arguments.only]
    import exactcap

    compileall.compile_dir(Path(exactcap.__file__).parent, quiet=1)
    print(
        f"# {time.strftime('%Y-%m-%d')}, Python {platform.python_version()}, "
        f"{platform.machine()}, {os.cpu_count()} cores; CPU seconds, peak MiB"
    )
    header = f"{'n':>6} {'command':<14} {'cli s':>8} {'api s':>8} {'cli/api':>8} "
    print(header + f"{'cli/analyse':>12} {'peak MiB':>9}")
    with tempfile.TemporaryDirectory() as folder:
        for n in arguments.sizes:
            path = polygon_file(Path(folder), n)
            types = frozenset({1, 2}) if n >= 10000 else None
            extra = ("--types", "1,2") if types else ()
            repeat = arguments.repeat if n < 2000 else arguments.repeat_large
            for job in jobs:
                if n > limits.get(job.api, math.inf):
                    continue
                command = [sys.executable, "-m", "exactcap.cli", "analyse", str(path)]
                if job.api == "check":
                    command[3] = "check"
                command += [*job.arguments, *extra]
                got = measure(command, job.api, path, types, repeat)
                print(
                    f"{n:>6} {job.name:<14} {got.cli:>8.2f} {got.api:>8.3f} "
                    f"{got.cli / got.api:>8.1f} {got.cli / got.plain:>12.1f} {got.peak:>9.0f}",
                    flush=True,
                )


if __name__ == "__main__":
    main()
