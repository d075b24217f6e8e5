"""How fast the fuzzer finds the float twin's first disagreement, by polygon family.

Usage: ``python -m benchmarks.bench_fuzz [--seeds 5] [--max-examples 1000] [--oracle doubles]``

For each family and seed, runs :func:`exactcap.fuzz.fuzz` on the float twin (squeezing
grasps of the ``--types`` given, 1 and 2 by default) and prints the median and range of
the number of examples and the seconds to the first disagreement (shrinking excluded),
and how many seeds found one within the budget. The twin's disagreements are all within
rounding, so every run also searches its whole budget for a decisive one. Random families
are general position; the others are the near-degenerate ones of :mod:`exactcap.strategies`.
"""

from __future__ import annotations

import argparse
import statistics

from hypothesis import settings

from exactcap.fuzz import FAMILIES, fuzz, twin_function


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--seeds", type=int, default=5)
    parser.add_argument("--max-examples", type=int, default=1000)
    parser.add_argument("--oracle", choices=["doubles", "exact-input"], default="doubles")
    parser.add_argument("--types", default="1,2", help="grasp types compared, e.g. 1,2,3,4,5,6")
    arguments = parser.parse_args()
    types = [int(t) for t in arguments.types.split(",")]
    print(
        f"oracle: {arguments.oracle}; types {arguments.types}; "
        f"budget {arguments.max_examples} examples per seed"
    )
    header = f"{'family':22} {'found':>7} {'examples (median, range)':>26}"
    print(f"{header} {'seconds (median, range)':>26}")
    for family in [name for name in FAMILIES if name != "all"]:
        examples, seconds, found = [], [], 0
        for seed in range(arguments.seeds):
            report = fuzz(
                twin_function(),
                polygons=FAMILIES[family](),
                settings=settings(database=None, deadline=None),
                max_examples=arguments.max_examples,
                oracle=arguments.oracle,
                types=types,
                seed=seed,
            )
            first = report.first
            if first is not None:
                found += 1
                examples.append(first.examples)
                seconds.append(first.seconds_to_first)
        if examples:
            ex = f"{statistics.median(examples):>8.0f} ({min(examples)}-{max(examples)})"
            sec = f"{statistics.median(seconds):>8.2f} ({min(seconds):.2f}-{max(seconds):.2f})"
        else:
            ex = sec = f"{'none':>8}"
        print(f"{family:22} {found:>3}/{arguments.seeds:<3} {ex:>26} {sec:>26}")


if __name__ == "__main__":
    main()
