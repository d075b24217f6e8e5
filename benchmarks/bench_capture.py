"""Whole-polygon openings: cost of the exact sweeps, by polygon size.

For random star polygons of n vertices (coordinates up to 10^6, the same generator as the
other benchmarks), prints: the point-finger analysis; the free-space triangulation; the
squeezing sweep's cover (vertex-segment distances, piece minima, links) and the sweep itself
(exact sort and union-find); the contact-only sweep; the stretching (release) sweep; the
number of pieces and links; how many grasps got openings; and the growth of the squeezing
sweep's time against n^2 log n from the previous row (1.0 = on target). Best of 3 runs for
anything under a second. No timing is asserted anywhere.

    python -m benchmarks.bench_capture [--sizes 50 100 200 400]
"""

from __future__ import annotations

import argparse
import math
from typing import Any

from benchmarks.polygons import random_star_polygon, timed


def measure(n: int) -> dict[str, Any]:
    """Times and counts for a random star polygon of ``n`` vertices."""
    from exactcap import Polygon, analyse
    from exactcap.cages.capture import FreeSpaceCover, openings_from_events, ranked_sinks
    from exactcap.cages.contact_space import contact_openings
    from exactcap.cages.free_space import triangulate_free_space
    from exactcap.cages.merge_tree import sweep_merges
    from exactcap.cages.release import (
        StretchingSink,
        VertexPairCover,
        release_openings,
        stretching_rows,
    )

    polygon = Polygon(random_star_polygon(n, seed=n))
    ring = polygon.ring
    analysis_time, analysis = timed(lambda: analyse(polygon, include_stretching="immobilizing"))
    table = analysis.table
    sinks = ranked_sinks(analysis)
    triangulation_time, _ = timed(lambda: triangulate_free_space(ring))
    cover_time, cover = timed(lambda: FreeSpaceCover(ring))
    pieces = [cover.sink_piece(sink) for sink in sinks]

    def sweep() -> Any:
        events = sweep_merges(
            cover.node_values, cover.link_ends, cover.link_values, cover.root, pieces
        )
        return openings_from_events(
            ring, events, cover.link_witness, cover.node_witness, cover.node_values
        )

    sweep_time, openings = timed(sweep)
    contact_time, _ = timed(lambda: contact_openings(ring, sinks))
    stretching = [
        StretchingSink(int(table.first[r]), int(table.second[r])) for r in stretching_rows(analysis)
    ]

    def release() -> Any:
        # The cover and the whole descending sweep, run even when the polygon has no
        # stretching grasp (release_openings would then return at once), to measure them.
        if stretching:
            return release_openings(ring, stretching)
        pairs = VertexPairCover(ring)
        sweep_merges(
            pairs.node_values, pairs.link_ends, pairs.link_values, pairs.root, [], descending=True
        )
        return []

    release_time, releases = timed(release)
    above = sum(
        1
        for grasp, o in zip(analysis.ranked, openings, strict=True)
        if grasp.interval is not None and o.capture.squared > grasp.interval.hi_squared
    )
    return {
        "n": n,
        "analysis": analysis_time,
        "triangulation": triangulation_time,
        "cover": cover_time,
        "sweep": sweep_time,
        "contact": contact_time,
        "release": release_time,
        "pieces": len(cover.node_values),
        "links": len(cover.link_values),
        "grasps": len(openings),
        "above": above,
        "stretching": len(releases),
    }


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--sizes", type=int, nargs="+", default=[50, 100, 200, 400])
    sizes = parser.parse_args().sizes
    print(
        "| n | analyse s | triangulate s | cover s | sweep s | squeezing total s | growth vs "
        "n^2 log n | contact-only s | release s | pieces | links | grasps | d+ > D* | "
        "stretching |"
    )
    print("|---" * 14 + "|")
    previous: tuple[int, float] | None = None
    for n in sizes:
        m = measure(n)
        total = m["cover"] + m["sweep"]
        growth = "-"
        if previous is not None:
            p, t = previous
            expected = (n * n * math.log(n)) / (p * p * math.log(p))
            growth = f"{(total / t) / expected:.2f}"
        previous = (n, total)
        print(
            f"| {n} | {m['analysis']:.3f} | {m['triangulation']:.3f} | {m['cover']:.2f} | "
            f"{m['sweep']:.2f} | {total:.2f} | {growth} | {m['contact']:.2f} | "
            f"{m['release']:.2f} | {m['pieces']} | {m['links']} | {m['grasps']} | "
            f"{m['above']} | {m['stretching']} |",
            flush=True,
        )


if __name__ == "__main__":
    main()
