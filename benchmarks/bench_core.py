"""Time of the exact analysis against the naive Fraction brute force, on star polygons.

Usage: ``python -m benchmarks.bench_core [--sizes 30 300 3000] [--naive-up-to 3000]``

For each n: the time of ``Polygon(...)`` plus ``analyse(..., include_stretching="all")``
(validation, enumeration of all types, intervals, exact ranking), the time of the naive
brute force in ``tests/reference.py`` (Fractions, same output), their ratio, and the
growth exponent log(t2/t1)/log(n2/n1) between consecutive sizes. Both produce the same
grasps (checked). Timings are the best of ``--repeat`` runs, on this machine.
"""

from __future__ import annotations

import argparse
import math
import time
from collections import Counter
from collections.abc import Callable
from typing import TypeVar

from benchmarks.polygons import random_star_polygon
from exactcap import Analysis, Polygon, analyse
from tests.helpers import canonical
from tests.reference import Record, reference_grasps

T = TypeVar("T")


def best_time(job: Callable[[], T], repeat: int) -> tuple[float, T]:
    best = math.inf
    for _ in range(repeat):
        start = time.perf_counter()
        result = job()
        best = min(best, time.perf_counter() - start)
    return best, result


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--sizes", type=int, nargs="+", default=[30, 300, 3000])
    parser.add_argument("--naive-up-to", type=int, default=3000)
    parser.add_argument("--repeat", type=int, default=3)
    arguments = parser.parse_args()
    print(f"{'n':>6} {'grasps':>8} {'exact s':>10} {'naive s':>10} {'naive/exact':>12} "
          f"{'exact growth':>13} {'naive growth':>13}")  # fmt: skip
    previous: tuple[int, float, float | None] | None = None
    for n in arguments.sizes:
        vertices = random_star_polygon(n, seed=n)
        repeat = arguments.repeat if n <= 300 else 1

        def exact(vertices: list[tuple[int, int]] = vertices) -> Analysis:
            return analyse(Polygon(vertices), include_stretching="all")

        def naive(vertices: list[tuple[int, int]] = vertices) -> list[Record]:
            return reference_grasps(list(vertices))

        exact_time, analysis = best_time(exact, repeat)
        naive_time: float | None = None
        if n <= arguments.naive_up_to:
            naive_time, records = best_time(naive, repeat)
            assert canonical(analysis) == Counter(records), "exact and naive disagree"
        grasps = len(analysis.grasps)
        ratio = f"{naive_time / exact_time:12.1f}" if naive_time else f"{'-':>12}"
        naive_text = f"{naive_time:10.3f}" if naive_time else f"{'-':>10}"
        growth_exact = growth_naive = f"{'-':>13}"
        if previous is not None:
            scale = math.log(n / previous[0])
            growth_exact = f"{math.log(exact_time / previous[1]) / scale:13.2f}"
            if naive_time and previous[2]:
                growth_naive = f"{math.log(naive_time / previous[2]) / scale:13.2f}"
        columns = [f"{n:>6}", f"{grasps:>8}", f"{exact_time:10.3f}", naive_text, ratio]
        print(" ".join([*columns, growth_exact, growth_naive]))
        previous = (n, exact_time, naive_time)


if __name__ == "__main__":
    main()
