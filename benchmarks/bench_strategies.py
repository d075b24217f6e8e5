"""What each polygon family draws: validity, degeneracies, grasps and speed, measured.

Usage: ``python -m benchmarks.bench_strategies [--draws 300]``

For every fuzzing family (:data:`exactcap.fuzz.FAMILIES`, and the Kettner strategy, which
is not one) it draws ``--draws`` polygons (hypothesis, derandomized, generation only) and
prints a Markdown table: the share of draws that are valid polygons exactly and once
rounded to doubles, clockwise, with three vertices exactly collinear, with an exact tie
of a type-1 or type-2 candidate (a direction exactly on a cone ray, a foot exactly at an
edge's end), with at least one strict immobilizing squeezing grasp; and draws per second
(generation alone). Every share is decided exactly; only the timing is a float.
"""

from __future__ import annotations

import argparse
import platform
import time
from collections.abc import Callable
from fractions import Fraction
from itertools import combinations
from typing import Any

from hypothesis import HealthCheck, Phase, given, settings
from hypothesis import strategies as st

from exactcap.arithmetic.radicals import nearest_float
from exactcap.errors import InputError
from exactcap.fuzz import FAMILIES
from exactcap.geometry.polygon import Polygon
from exactcap.grasps.analysis import analyse
from exactcap.grasps.equilibrium import GraspKind
from exactcap.grasps.explain import ExactView, explain
from exactcap.grasps.model import EdgeFeature, VertexFeature
from exactcap.strategies import kettner_polygons

Vertices = list[tuple[Fraction, Fraction]]


def draw(strategy: st.SearchStrategy[Vertices], count: int) -> tuple[list[Vertices], float]:
    """``count`` derandomized draws and the seconds hypothesis took to generate them."""
    seen: list[Vertices] = []

    @settings(max_examples=count, database=None, derandomize=True, deadline=None,
              suppress_health_check=list(HealthCheck), phases=[Phase.generate])  # fmt: skip
    @given(strategy)
    def collect(vertices: Vertices) -> None:
        seen.append(vertices)

    start = time.perf_counter()
    collect()
    return seen, time.perf_counter() - start


def collinear(vertices: Vertices) -> bool:
    """Whether some three vertices lie exactly on one line. O(n^3)."""
    return any(
        (b[0] - a[0]) * (c[1] - a[1]) == (b[1] - a[1]) * (c[0] - a[0])
        for a, b, c in combinations(vertices, 3)
    )


def exact_tie(polygon: Polygon) -> bool:
    """Whether a type-1 or type-2 candidate has a cone or foot test exactly zero. O(n^2)."""
    view = ExactView(polygon)
    n = len(polygon.vertices)
    concave = [i for i in range(n) if view.turn(i).exact_value < 0]
    pairs: list[Any] = [(VertexFeature(a), VertexFeature(b)) for a, b in combinations(concave, 2)]
    pairs += [
        (VertexFeature(m), EdgeFeature(j, (j,)))
        for m in concave
        for j in range(n)
        if j not in (m, (m - 1) % n)
    ]
    return any(
        reason.exact_value == 0 and ("cone" in reason.name or reason.name.startswith("foot"))
        for pair in pairs
        for reason in explain(view, GraspKind.SQUEEZING, pair)
    )


def measure(make: Callable[[], st.SearchStrategy[Vertices]], count: int) -> list[str]:
    drawn, seconds = draw(make(), count)
    polygons = []
    on_doubles = clockwise = lines = ties = grasps = 0
    for vertices in drawn:
        try:
            polygon = Polygon(vertices)
        except InputError:
            continue
        polygons.append(polygon)
        try:
            Polygon.from_floats([(nearest_float(x), nearest_float(y)) for x, y in vertices])
            on_doubles += 1
        except InputError:
            pass
        clockwise += polygon.orientation.value == "clockwise"
        lines += collinear(vertices)
        ties += exact_tie(polygon)
        grasps += bool(analyse(polygon, types={1, 2}, include_stretching="none").ranked)

    def share(value: int) -> str:
        return f"{100 * value / len(drawn):.0f}%"

    return [
        share(len(polygons)), share(on_doubles), share(clockwise), share(lines), share(ties),
        share(grasps), f"{len(drawn) / seconds:.0f}",
    ]  # fmt: skip


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--draws", type=int, default=300)
    arguments = parser.parse_args()
    families: dict[str, Callable[[], st.SearchStrategy[Vertices]]] = dict(FAMILIES)
    families["kettner (not a fuzzing family)"] = kettner_polygons
    print(f"{arguments.draws} draws per family; Python {platform.python_version()}")
    header = ["family", "valid", "valid as doubles", "clockwise", "collinear", "exact tie",
              "grasp", "draws/s"]  # fmt: skip
    print("| " + " | ".join(header) + " |")
    print("|" + "|".join("---" for _ in header) + "|")
    for name, make in families.items():
        print("| " + " | ".join([name, *measure(make, arguments.draws)]) + " |", flush=True)


if __name__ == "__main__":
    main()
