"""Disc-finger brackets (``analyse --radius R --global``): width and time.

For random star polygons of n vertices (coordinates up to 10^6, the benchmarks' generator)
and a radius of 10^4, prints per sample budget (``max_samples``, the arc samples the
refinement may add after the first round) two rows: the capture brackets alone
(``disc_captures``) and the capture and convergence brackets refined together
(``disc_brackets``, what the CLI runs). Per row: the disc analysis's and the brackets' CPU
seconds, rounds, arc samples, how many capture brackets met the tolerance (relative 1e-9)
or closed exactly, and the median and largest relative width ``(upper - lower) / upper``;
the second row also gives the convergence brackets' widths and how many lie wholly below
their capture bracket (another basin met before the escape). One run each; no timing is
asserted anywhere.

    python -m benchmarks.bench_disc_capture [--sizes 24 50 100 200] [--budgets 0 64 256]
"""

from __future__ import annotations

import argparse
import time
from fractions import Fraction
from typing import Any

from benchmarks.polygons import random_star_polygon


def measure(n: int, budget: int, radius: Fraction, convergence: bool) -> dict[str, Any]:
    """One row: the star of ``n`` vertices at ``radius`` with ``budget`` extra samples, the
    capture brackets alone or (``convergence``) with the convergence brackets."""
    from exactcap import Polygon
    from exactcap.cages.disc_capture import disc_captures
    from exactcap.cages.disc_convergence import disc_brackets
    from exactcap.discs.grasps import analyse_disc

    polygon = Polygon(random_star_polygon(n, seed=n))
    start = time.process_time()
    analysis = analyse_disc(polygon, radius)
    analysed = time.process_time()
    rounds = 8 if budget else 1
    convergences = []
    if convergence:
        both = disc_brackets(analysis, max_samples=budget, max_rounds=rounds)
        captures, convergences = both.captures, both.convergences
    else:
        captures = disc_captures(analysis, max_samples=budget, max_rounds=rounds)
    done = time.process_time()
    below = sum(
        (v.upper.squared - c.lower.squared).sign() < 0
        for c, v in zip(captures, convergences, strict=False)  # none without convergence
        if v.upper is not None
    )
    return {
        "n": n,
        "budget": budget,
        "kind": "+ conv" if convergence else "capture",
        "grasps": len(captures),
        "analyse": analysed - start,
        "brackets": done - analysed,
        "rounds": max((c.rounds for c in captures), default=0),
        "samples": max((c.samples for c in captures), default=0),
        "converged": sum(c.converged for c in captures),
        "exact": sum(c.exact for c in captures),
        "widths": _widths(captures),
        "conv widths": _widths(convergences) if convergence else None,
        "below": below if convergence else None,
    }


def _widths(brackets: list[Any]) -> tuple[float, float]:
    """Median and largest relative width (NaN for none)."""
    widths = sorted(
        float(c.width) / float(c.upper.value)
        for c in brackets
        if c.upper is not None and c.width is not None
    )
    if not widths:
        return (float("nan"), float("nan"))
    return widths[len(widths) // 2], widths[-1]


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--sizes", type=int, nargs="+", default=[24, 50, 100, 200])
    parser.add_argument("--budgets", type=int, nargs="+", default=[0, 64, 256])
    parser.add_argument("--radius", type=Fraction, default=Fraction(10**4))
    arguments = parser.parse_args()
    print(
        f"{'n':>5} {'budget':>6} {'kind':>7} {'grasps':>6} {'analyse s':>9} {'brackets s':>10} "
        f"{'rounds':>6} {'samples':>7} {'met tol':>7} {'exact':>5} {'median w':>9} {'max w':>9} "
        f"{'conv med':>9} {'conv max':>9} {'below':>5}"
    )
    for n in arguments.sizes:
        for budget in arguments.budgets:
            for convergence in (False, True):
                row = measure(n, budget, arguments.radius, convergence)
                median, largest = row["widths"]
                conv = row["conv widths"]
                tail = (
                    f"{conv[0]:>9.2g} {conv[1]:>9.2g} {row['below']:>5}"
                    if conv is not None
                    else f"{'':>9} {'':>9} {'':>5}"
                )
                print(
                    f"{row['n']:>5} {row['budget']:>6} {row['kind']:>7} {row['grasps']:>6} "
                    f"{row['analyse']:>9.2f} {row['brackets']:>10.2f} {row['rounds']:>6} "
                    f"{row['samples']:>7} {row['converged']:>7} {row['exact']:>5} "
                    f"{median:>9.2g} {largest:>9.2g} {tail}",
                    flush=True,
                )


if __name__ == "__main__":
    main()
