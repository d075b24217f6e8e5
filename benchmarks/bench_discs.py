"""Disc fingers: cost of the exact analysis with square-root towers, by polygon size.

For random star polygons of n vertices and radius r = 1/100 of the polygon's width, prints
the time of the point-finger analysis, of the grown boundary, of the disc analysis (types
1-6 with intervals), and of ``check --radius`` (the exact run with logging plus the
bounded-float twin); the ratio disc / point; the number of square-root symbols; and how many
surd signs the interval filter decided vs the exact method (repeated squaring). Best of 3
runs for anything under a second. No timing is asserted anywhere.

    python -m benchmarks.bench_discs [--sizes 30 100 300]
"""

from __future__ import annotations

import argparse
from fractions import Fraction
from typing import Any

from benchmarks.polygons import random_star_polygon, timed


def row(n: int, check: bool) -> str:
    """One line of the table for a random star polygon of ``n`` vertices."""
    from exactcap import Polygon, analyse
    from exactcap.arithmetic.surds import SqrtTower
    from exactcap.discs.grasps import analyse_disc
    from exactcap.discs.grown import grow
    from exactcap.robustness.disc_checker import check_disc

    vertices = random_star_polygon(n, seed=n)
    polygon = Polygon(vertices)
    xs = [Fraction(x) for x, _ in vertices]
    radius = (max(xs) - min(xs)) / 100
    point, _ = timed(lambda: analyse(polygon, include_stretching="immobilizing"))
    grow_time, boundary = timed(lambda: grow(polygon, radius))
    towers: list[SqrtTower] = []

    def disc_job() -> Any:
        tower = SqrtTower()
        towers.append(tower)
        return analyse_disc(polygon, radius, tower=tower)

    disc, analysis = timed(disc_job)
    tower = towers[-1]
    grasps = len(analysis.grasps) + len(analysis.others)
    check_text, verdict = "-", "-"
    if check:
        check_time, report = timed(lambda: check_disc(polygon, radius))
        check_text = f"{check_time:8.2f}"
        verdict = f"exit {report.exit_code}"
    return (
        f"{n:5d} {point:8.3f} {grow_time:8.3f} {disc:8.3f} {disc / point:8.1f} {check_text:>8} "
        f"{len(boundary.pieces):6d} {grasps:6d} {len(tower.symbols):7d} "
        f"{tower.filtered:9d} {tower.exact_fallbacks:6d} {verdict:>8}"
    )


def main() -> None:
    parser = argparse.ArgumentParser(description=(__doc__ or "").splitlines()[0])
    parser.add_argument("--sizes", type=int, nargs="+", default=[30, 100, 300])
    parser.add_argument("--check-up-to", type=int, default=100)
    arguments = parser.parse_args()
    print(
        f"{'n':>5} {'point s':>8} {'grow s':>8} {'disc s':>8} {'disc/pt':>8} {'check s':>8} "
        f"{'pieces':>6} {'grasps':>6} {'symbols':>7} {'filtered':>9} {'exact':>6} {'check':>8}"
    )
    for n in arguments.sizes:
        print(row(n, n <= arguments.check_up_to), flush=True)


if __name__ == "__main__":
    main()
