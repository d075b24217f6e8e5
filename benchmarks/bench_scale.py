"""Exact analysis against the float twin and the naive Fraction brute force, n = 30 ... 10^5.

Usage: ``python -m benchmarks.bench_scale [--sizes 30 1000 10000 100000] [--families star comb]``

Every measurement runs in a fresh subprocess (wall time and peak resident memory of that
process alone). Modes: ``all`` enumerates every grasp type (n <= 10^4); ``types12`` only
the immobilizing types 1 and 2 (every n), streamed in bounded memory at n = 10^5 (the
rows are counted, nothing else is stored). A measurement shorter than a second is repeated
in the same process (up to five runs, about a second in all) and the fastest run is
reported, so that first-call costs (lazy imports, numpy warm-up) do not dominate the
sub-second rows; longer ones run once. The naive brute
force (``tests/reference.py``, Fractions throughout, all types) runs where it finishes in
reasonable time (n <= 1000). Printed: seconds, peak MiB, rows, the ratios exact / twin and
naive / exact, how the exact filter decided (certified wholesale as small integers, by
the semi-static, static or exact-float stage, or by integer fallback), and the growth
exponent between consecutive sizes. ``--per-call`` adds the paper's scale (n = 30): mean
seconds per call over many calls.
"""

from __future__ import annotations

import argparse
import json
import math
import resource
import subprocess
import sys
import time
from typing import Any

from benchmarks.polygons import comb_polygon, random_star_polygon

FAMILIES = {"star": lambda n: random_star_polygon(n, seed=n), "comb": comb_polygon}


def measure(family: str, n: int, engine: str, mode: str) -> dict[str, Any]:
    """One measurement, in this process: returns seconds, rows and the exact filter's stats."""
    from exactcap import Polygon, analyse
    from exactcap.analysis import iter_tables
    from exactcap.grasps.policies import FilterStats
    from exactcap.robustness.float_twin import float_analyse, iter_float_rows
    from tests.reference import reference_grasps

    vertices = FAMILIES[family](n)
    types = None if mode == "all" else {1, 2}
    result: dict[str, Any] = {}

    def job() -> int:
        if engine == "exact":
            polygon = Polygon(vertices)
            if mode == "stream":
                stats = FilterStats()
                rows = 0
                for table in iter_tables(polygon, types={1, 2}, stats=stats):
                    rows += len(table)
                result["stats"] = stats.__dict__
                return rows
            analysis = analyse(polygon, include_stretching="all", types=types)
            result["stats"] = analysis.stats.__dict__
            return len(analysis.table)
        if engine == "twin":
            doubles = [(float(x), float(y)) for x, y in vertices]
            if mode == "stream":
                return sum(len(part.shape) for part in iter_float_rows(doubles, types={1, 2}))
            return len(float_analyse(doubles, include_stretching="all", types=types))
        records = reference_grasps(vertices)
        if mode == "all":
            return len(records)
        return sum(1 for r in records if r[0] in (1, 2) and r[1] == "squeezing")

    timings: list[float] = []
    while not timings or (sum(timings) < 1.0 and len(timings) < 5):
        start = time.perf_counter()
        result["rows"] = job()
        timings.append(time.perf_counter() - start)
    result["seconds"] = min(timings)
    result["runs"] = len(timings)
    result["peak_mib"] = resource.getrusage(resource.RUSAGE_SELF).ru_maxrss / 1024
    return result


def run(family: str, n: int, engine: str, mode: str) -> dict[str, Any]:
    done = subprocess.run(
        [sys.executable, "-m", "benchmarks.bench_scale", "--measure", family, str(n), engine, mode],
        capture_output=True,
        text=True,
        check=True,
    )
    measured: dict[str, Any] = json.loads(done.stdout.strip().splitlines()[-1])
    return measured


def per_call(calls: int) -> None:
    from exactcap import Polygon, analyse
    from exactcap.robustness.float_twin import float_analyse
    from tests.reference import reference_grasps

    vertices = random_star_polygon(30, seed=30)
    doubles = [(float(x), float(y)) for x, y in vertices]
    timings = {}
    for name, job in (
        ("exact", lambda: analyse(Polygon(vertices), include_stretching="all")),
        ("twin", lambda: float_analyse(doubles, include_stretching="all")),
        ("naive", lambda: reference_grasps(list(vertices))),
    ):
        start = time.perf_counter()
        for _ in range(calls):
            job()
        timings[name] = (time.perf_counter() - start) / calls
    print(
        f"paper scale (star, n = 30), mean per call over {calls} calls: "
        f"exact {timings['exact'] * 1e3:.2f} ms, twin {timings['twin'] * 1e3:.2f} ms, "
        f"naive {timings['naive'] * 1e3:.2f} ms; "
        f"exact/twin {timings['exact'] / timings['twin']:.2f}, "
        f"naive/exact {timings['naive'] / timings['exact']:.1f}"
    )


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--sizes", type=int, nargs="+", default=[30, 1000, 10000, 100000])
    parser.add_argument("--families", nargs="+", default=["star", "comb"])
    parser.add_argument("--naive-up-to", type=int, default=1000)
    parser.add_argument("--all-up-to", type=int, default=10000)
    parser.add_argument("--per-call", type=int, default=200, help="calls at n = 30 (0: skip)")
    parser.add_argument("--measure", nargs=4, metavar=("FAMILY", "N", "ENGINE", "MODE"))
    arguments = parser.parse_args()
    if arguments.measure:
        family, n, engine, mode = arguments.measure
        print(json.dumps(measure(family, int(n), engine, mode)))
        return
    if arguments.per_call:
        per_call(arguments.per_call)
    header = (
        f"{'family':6} {'n':>7} {'mode':8} {'rows':>11} {'exact s':>9} {'twin s':>9} "
        f"{'ex/twin':>7} {'naive s':>9} {'nv/ex':>6} {'exact MiB':>9} {'twin MiB':>9} "
        f"{'fallback':>9} {'growth ex':>9} {'growth tw':>9}"
    )
    print(header)
    for family in arguments.families:
        for mode in ("all", "types12"):
            previous: tuple[int, float, float] | None = None
            for n in arguments.sizes:
                if mode == "all" and n > arguments.all_up_to:
                    continue
                kind = "stream" if (mode == "types12" and n > arguments.all_up_to) else mode
                exact = run(family, n, "exact", kind)
                twin = run(family, n, "twin", kind)
                naive = run(family, n, "naive", mode) if n <= arguments.naive_up_to else None
                stats = exact.get("stats", {})
                fallback = stats.get("exact_fallback_pairs", 0) + stats.get("interval_fallbacks", 0)
                growth = ["-", "-"]
                if previous is not None:
                    scale = math.log(n / previous[0])
                    growth = [
                        f"{math.log(exact['seconds'] / previous[1]) / scale:.2f}",
                        f"{math.log(twin['seconds'] / previous[2]) / scale:.2f}",
                    ]
                naive_s = f"{naive['seconds']:9.2f}" if naive else f"{'-':>9}"
                ratio_naive = (
                    f"{naive['seconds'] / exact['seconds']:6.1f}" if naive else f"{'-':>6}"
                )
                print(
                    f"{family:6} {n:>7} {kind:8} {exact['rows']:>11} {exact['seconds']:9.2f} "
                    f"{twin['seconds']:9.2f} {exact['seconds'] / twin['seconds']:7.2f} {naive_s} "
                    f"{ratio_naive} {exact['peak_mib']:9.0f} {twin['peak_mib']:9.0f} {fallback:>9} "
                    f"{growth[0]:>9} {growth[1]:>9}",
                    flush=True,
                )
                if stats:
                    decided = {
                        k: v for k, v in stats.items() if v and k not in ("pairs", "decisions")
                    }
                    print(
                        f"{'':6} {'':>7} filter: {stats['decisions']} decisions: {decided}",
                        flush=True,
                    )
                previous = (n, exact["seconds"], twin["seconds"])


if __name__ == "__main__":
    main()
