"""Why exactcap computes with ints over a common denominator: one orientation test per type.

Usage: ``python -m benchmarks.bench_number_types``. Prints nanoseconds per orientation test
(cross product of two differences and a sign) for float, int, gmpy2 mpz and mpq, and
fractions.Fraction, on small (|x| <= 10**6) and large (|x| <= 10**30) coordinates, with
each type's cost relative to float.
"""

from __future__ import annotations

import random
import timeit
from collections.abc import Callable
from fractions import Fraction

import gmpy2

Points = list[tuple[object, object]]


def points(convert: Callable[[int], object], bound: int, count: int = 1000) -> Points:
    rng = random.Random(1)
    return [
        (convert(rng.randint(-bound, bound)), convert(rng.randint(-bound, bound)))
        for _ in range(count)
    ]


def nanoseconds_per_test(pts: Points) -> float:
    def run() -> int:
        positive = 0
        ox, oy = pts[0]
        for i in range(1, len(pts) - 1):
            ax, ay = pts[i]
            bx, by = pts[i + 1]
            if (ax - ox) * (by - oy) - (ay - oy) * (bx - ox) > 0:  # type: ignore[operator]
                positive += 1
        return positive

    return min(timeit.repeat(run, number=20, repeat=5)) / 20 / (len(pts) - 2) * 1e9


def main() -> None:
    types: dict[str, Callable[[int], object]] = {
        "float": float,
        "int": int,
        "gmpy2.mpz": gmpy2.mpz,
        "gmpy2.mpq": lambda v: gmpy2.mpq(v, 7),
        "Fraction": lambda v: Fraction(v, 7),
    }
    for label, bound in (("|x| <= 1e6", 10**6), ("|x| <= 1e30", 10**30)):
        print(f"coordinates {label}")
        baseline = nanoseconds_per_test(points(float, bound))
        for name, convert in types.items():
            cost = nanoseconds_per_test(points(convert, bound))
            print(f"  {name:10} {cost:8.0f} ns   {cost / baseline:5.1f}x float")


if __name__ == "__main__":
    main()
