"""Which IV-B candidate distances may be the least: a certified float filter before surds.

A covered disc grasp's ``D*^2`` is the least of up to eight squared distances, each from a
far end of a finger's piece to a ray (or, for the edge finger of type 2, a line) through the
other finger (paper Section IV-B; :mod:`exactcap.discs.grasps`). Computing every candidate in
square-root arithmetic costs far more than comparing them, and usually one candidate is far
below the rest. Here each candidate is enclosed in float64 with rigorous bounds
(:mod:`exactcap.arithmetic.float_filter`) and only those whose lower bound does not exceed
the least upper bound are kept. Every candidate equal to the true least value is kept
(its lower bound is below its value, which is below every candidate's upper bound), so the
exact minimum over the kept ones, in their original order, is the exact minimum over all,
attained by the same first candidate.

A ray candidate whose direction test (``(point - origin) . u <= 0``) the floats cannot
decide is enclosed by ``[0, inf]``: kept.

The same enclosures bound ``D*^2`` by ``[least lower bound, least upper bound]``; with the
fingers' squared distance ``|mn|^2`` enclosed from their doubles, :func:`least_candidates`
bounds each grasp's width ``D* - |mn|`` (square roots rounded outwards, one ulp each), so
grasps can be ranked without building their intervals.

Complexity: O(k) float operations for ``k`` candidates, plus one rounding per new point.
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from typing import Any, Literal

import numpy as np

from exactcap.arithmetic.float_filter import Enclosed, lower_bounds, upper_bounds
from exactcap.discs.boxes import rounded_point

__all__ = [
    "Candidate",
    "Least",
    "PointDoubles",
    "least_candidates",
    "possibly_least",
]

#: ``(kind, point, origin, u)``: the squared distance from ``point`` to the ray (``"ray"``)
#: or line (``"line"``) through ``origin`` along ``u``.
Candidate = tuple[Literal["ray", "line"], tuple[Any, Any], tuple[Any, Any], tuple[Any, Any]]


class PointDoubles:
    """Correctly rounded doubles of exact points, computed once per point object. O(1) a hit.

    Points are keyed by identity (the grown boundary shares its point tuples), and kept
    alive by the cache so that an identity is never reused.
    """

    def __init__(self) -> None:
        self._cache: dict[int, tuple[tuple[Any, Any], float, float]] = {}

    def __call__(self, point: tuple[Any, Any]) -> tuple[float, float]:
        hit = self._cache.get(id(point))
        if hit is None:
            hit = self._cache[id(point)] = (point, *rounded_point(point))
        return hit[1], hit[2]


@dataclass(frozen=True)
class Least:
    """One grasp's candidates that may be the least, and certified bounds of its width."""

    kept: list[bool]
    width_bounds: tuple[float, float]


def least_candidates(
    groups: list[list[Candidate]],
    fingers: list[tuple[tuple[Any, Any], tuple[Any, Any]]],
    doubles: PointDoubles,
) -> list[Least]:
    """For each grasp (its candidates and fingers): :func:`possibly_least` and bounds
    ``lower <= D* - |mn| <= upper`` (``-inf``/``inf`` where unknown). O(total)."""
    kept, low, high = _least_each(groups, doubles)
    if not groups:
        return []
    rows = [(*doubles(m), *doubles(n)) for m, n in fingers]
    table = np.array(rows, dtype=np.float64).reshape(len(fingers), 4)
    mx, my, nx, ny = (Enclosed.of_doubles(table[:, k]) for k in range(4))
    dx, dy = mx - nx, my - ny
    mn2 = dx * dx + dy * dy
    with np.errstate(all="ignore"):
        up, down = math.inf, -math.inf
        hi_low = np.nextafter(np.sqrt(np.maximum(low, 0.0)), down)
        hi_high = np.nextafter(np.sqrt(high), up)
        lo_low = np.nextafter(np.sqrt(np.maximum(lower_bounds(mn2), 0.0)), down)
        lo_high = np.nextafter(np.sqrt(upper_bounds(mn2)), up)
        width_low = np.nextafter(hi_low - lo_high, down)
        width_high = np.nextafter(hi_high - lo_low, up)
    width_low = np.where(np.isnan(width_low), -math.inf, width_low)
    width_high = np.where(np.isnan(width_high), math.inf, width_high)
    return [
        Least(k, (a, b))
        for k, a, b in zip(kept, width_low.tolist(), width_high.tolist(), strict=True)
    ]


def possibly_least(candidates: list[Candidate], doubles: PointDoubles) -> list[bool]:
    """For each candidate, whether it may be the least (see the module docstring). O(k)."""
    return _least_each([candidates], doubles)[0][0]


def _least_each(
    groups: list[list[Candidate]], doubles: PointDoubles
) -> tuple[list[list[bool]], Any, Any]:
    """Per group, in one pass over all candidates: the kept mask, the least lower and the
    least upper bound (``inf`` for an empty group). O(total)."""
    sizes = [len(group) for group in groups]
    flat = [candidate for group in groups for candidate in group]
    least_low = np.full(len(groups), math.inf)
    least_high = np.full(len(groups), math.inf)
    if not flat:
        return [[] for _ in groups], least_low, least_high
    low, high = _enclosures(flat, doubles)
    starts = np.cumsum([0, *sizes[:-1]])
    nonempty = np.array(sizes) > 0
    least_low[nonempty] = np.minimum.reduceat(low, starts[nonempty])
    least_high[nonempty] = np.minimum.reduceat(high, starts[nonempty])
    threshold = np.repeat(least_high, sizes)
    kept: list[bool] = (~(low > threshold)).tolist()
    masks = [kept[start : start + size] for start, size in zip(starts.tolist(), sizes, strict=True)]
    return masks, least_low, least_high


def _enclosures(candidates: list[Candidate], doubles: PointDoubles) -> tuple[Any, Any]:
    """Lower and upper bounds of every candidate's squared distance, as arrays."""
    rows = [(*doubles(point), *doubles(origin), *doubles(u)) for _, point, origin, u in candidates]
    table = np.array(rows, dtype=np.float64)
    px, py, ox, oy, ux, uy = (Enclosed.of_doubles(table[:, k]) for k in range(6))
    dx, dy = px - ox, py - oy
    cross = ux * dy - uy * dx
    perpendicular = (cross * cross) / (ux * ux + uy * uy)
    low, high = lower_bounds(perpendicular), upper_bounds(perpendicular)
    rays = np.array([kind == "ray" for kind, *_ in candidates])
    if rays.any():
        along = ux * dx + uy * dy
        behind = upper_bounds(along) <= 0  # certainly <= 0: the distance to the origin
        ahead = lower_bounds(along) > 0  # certainly > 0: the distance to the line
        offset2 = dx * dx + dy * dy
        low = np.where(rays & behind, lower_bounds(offset2), low)
        high = np.where(rays & behind, upper_bounds(offset2), high)
        unknown = rays & ~behind & ~ahead
        low = np.where(unknown, 0.0, low)
        high = np.where(unknown, math.inf, high)
    return low, high
