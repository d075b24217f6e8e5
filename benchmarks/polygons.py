"""Deterministic random test polygons for the benchmarks."""

from __future__ import annotations

import math
import random


def random_star_polygon(n: int, seed: int = 0, radius: int = 10**6) -> list[tuple[int, int]]:
    """A simple star-shaped polygon with ``n`` integer vertices, reproducible from ``seed``.

    Angles are ``n`` evenly spaced slots jittered within their slot (so every angular gap
    stays below a half-turn and the polygon is simple), radii uniform in
    ``[radius/4, radius]``: about half of the vertices come out concave. Floats only pick
    the input; the polygon itself is exact integers.
    """
    rng = random.Random(seed)
    points: list[tuple[int, int]] = []
    for k in range(n):
        angle = 2 * math.pi * (k + rng.uniform(0.1, 0.9)) / n
        r = rng.uniform(radius / 4, radius)
        points.append((round(r * math.cos(angle)), round(r * math.sin(angle))))
    return points
