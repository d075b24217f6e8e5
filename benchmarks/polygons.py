"""Deterministic random test polygons for the benchmarks, and their timing helper."""

from __future__ import annotations

import math
import random
import time
from collections.abc import Callable
from typing import Any


def random_star_polygon(n: int, seed: int = 0, radius: int = 10**6) -> list[tuple[int, int]]:
    """A simple star-shaped polygon with ``n`` integer vertices, reproducible from ``seed``.

    Angles are ``n`` evenly spaced slots jittered within their slot (so every angular gap
    stays below a half-turn and the polygon is simple), radii uniform in
    ``[radius/4, radius]``: about half of the vertices come out concave. Floats only pick
    the input; the polygon itself is exact integers. Rounding to integers can break that
    when ``radius`` is small next to ``n`` (at ``radius = 8``, ``n = 13`` seed 4 repeats a
    vertex and ``n = 11`` seed 2 has a straight one): callers with small radii pick seeds
    that give simple polygons (``Polygon`` refuses the others).
    """
    rng = random.Random(seed)
    points: list[tuple[int, int]] = []
    for k in range(n):
        angle = 2 * math.pi * (k + rng.uniform(0.1, 0.9)) / n
        r = rng.uniform(radius / 4, radius)
        points.append((round(r * math.cos(angle)), round(r * math.sin(angle))))
    return points


def comb_polygon(n: int) -> list[tuple[int, int]]:
    """A comb-like polygon of about ``n`` vertices: facing rows of notches.

    A rectangle whose bottom edge carries ``k`` Lambda-notches and whose top edge carries
    ``k`` V-notches straight above them (``n = 6k + 4``): every notch apex is a concave
    vertex facing the other row, so type-1 and type-2 grasps number Theta(n**2), and the
    notches' 45-degree sides put many directions exactly on cone rays (exact ties).
    """
    k = max(1, (n - 4) // 6)
    height = 4 * k
    bottom = [(0, 0)]
    for i in range(k):
        x = 4 * i
        bottom += [(x + 1, 0), (x + 2, 1), (x + 3, 0)]
    top = []
    for i in reversed(range(k)):  # right to left along the top
        x = 4 * i
        top += [(x + 3, height), (x + 2, height - 1), (x + 1, height)]
    width = 4 * k
    return [*bottom, (width, 0), (width, height), *top, (0, height)]


def timed(job: Callable[[], Any]) -> tuple[float, Any]:
    """Best of three wall-clock runs of ``job`` (one run if it takes over a second), and
    its result."""
    best, result = float("inf"), None
    for _ in range(3):
        start = time.perf_counter()
        result = job()
        best = min(best, time.perf_counter() - start)
        if best > 1.0:
            break
    return best, result
