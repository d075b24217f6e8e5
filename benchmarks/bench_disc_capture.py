"""Disc-finger capture brackets (``analyse --radius R --global``): width and time.

For random star polygons of n vertices (coordinates up to 10^6, the benchmarks' generator)
and a radius of 10^4, prints per sample budget (``max_samples``, the arc samples the
refinement may add after the first round): the disc analysis's time, the brackets' time,
rounds, arc samples, how many brackets met the tolerance (relative 1e-9) or closed exactly,
and the median and largest relative width ``(upper - lower) / upper``. One run each; no
timing is asserted anywhere.

    python -m benchmarks.bench_disc_capture [--sizes 24 50 100 200] [--budgets 0 64 256]
"""

from __future__ import annotations

import argparse
import time
from fractions import Fraction
from typing import Any

from benchmarks.polygons import random_star_polygon


def measure(n: int, budget: int, radius: Fraction) -> dict[str, Any]:
    """One row: the star of ``n`` vertices at ``radius`` with ``budget`` extra samples."""
    from exactcap import Polygon
    from exactcap.cages.disc_capture import disc_captures
    from exactcap.discs.grasps import analyse_disc

    polygon = Polygon(random_star_polygon(n, seed=n))
    start = time.perf_counter()
    analysis = analyse_disc(polygon, radius)
    analysed = time.perf_counter()
    captures = disc_captures(analysis, max_samples=budget, max_rounds=8 if budget else 1)
    done = time.perf_counter()
    widths = sorted(
        float(c.width) / float(c.upper.value)
        for c in captures
        if c.upper is not None and c.width is not None
    )
    return {
        "n": n,
        "budget": budget,
        "grasps": len(captures),
        "analyse": analysed - start,
        "brackets": done - analysed,
        "rounds": max((c.rounds for c in captures), default=0),
        "samples": max((c.samples for c in captures), default=0),
        "converged": sum(c.converged for c in captures),
        "exact": sum(c.exact for c in captures),
        "median": widths[len(widths) // 2] if widths else float("nan"),
        "largest": widths[-1] if widths else float("nan"),
    }


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--sizes", type=int, nargs="+", default=[24, 50, 100, 200])
    parser.add_argument("--budgets", type=int, nargs="+", default=[0, 64, 256])
    parser.add_argument("--radius", type=Fraction, default=Fraction(10**4))
    arguments = parser.parse_args()
    print(
        f"{'n':>5} {'budget':>6} {'grasps':>6} {'analyse s':>9} {'brackets s':>10} "
        f"{'rounds':>6} {'samples':>7} {'met tol':>7} {'exact':>5} {'median w':>9} {'max w':>9}"
    )
    for n in arguments.sizes:
        for budget in arguments.budgets:
            row = measure(n, budget, arguments.radius)
            print(
                f"{row['n']:>5} {row['budget']:>6} {row['grasps']:>6} {row['analyse']:>9.2f} "
                f"{row['brackets']:>10.2f} {row['rounds']:>6} {row['samples']:>7} "
                f"{row['converged']:>7} {row['exact']:>5} {row['median']:>9.2g} "
                f"{row['largest']:>9.2g}",
                flush=True,
            )


if __name__ == "__main__":
    main()
