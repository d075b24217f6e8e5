"""Capturing intervals of squeezing immobilizing grasps (paper Section IV-B).

For a type-1 grasp at concave vertices ``m`` and ``n`` the boundary near each finger is
extended to infinity: ``M'`` is the pair of rays from ``m`` through its neighbours ``m1`` and
``m2``, ``N'`` likewise at ``n``. The paper's critical opening is

    D* = min(ds(n1, M'), ds(n2, M'), ds(m1, N'), ds(m2, N'))

and the capturing interval is ``[|mn|, D*]``. For a type-2 grasp at concave vertex ``m`` and
edge ``j = [a, b]``, ``N'`` is the whole line of edge ``j`` and the finger on it sits at the foot
``p`` of the perpendicular from ``m``:

    D* = min(ds(a, M'), ds(b, M'), dist(m1, line j), dist(m2, line j)),  interval [|mp|, D*].

Both ends are kept as exact squares (rationals in the user's units). By Lemma 1 every
immobilizing grasp has ``D* > |mn|`` strictly (``proofs/lemma1.py``); a violation raises
:class:`~exactcap.errors.InvariantError`. Each interval costs O(1) integer operations.
"""

from __future__ import annotations

from dataclasses import dataclass
from fractions import Fraction
from typing import Literal

from exactcap.constructions import (
    RatioPair,
    foot_on_line,
    squared_distance_to_line,
    squared_distance_to_ray,
)
from exactcap.errors import InvariantError
from exactcap.polygon import Ring
from exactcap.radicals import nearest_float_sqrt, nearest_float_sqrt_difference

__all__ = ["CapturingInterval", "DStarWitness", "type1_interval", "type2_interval"]


@dataclass(frozen=True, slots=True)
class DStarWitness:
    """Which endpoint and which extended boundary attain ``D*`` (user indices).

    ``endpoint`` is the vertex whose distance to the other finger's extended boundary is
    ``D*``. That boundary is either the ray from vertex ``ray[0]`` through vertex ``ray[1]``
    or the line of edge ``line``; ``nearest`` says whether the closest point is the ray's
    apex or the foot of a perpendicular.
    """

    endpoint: int
    ray: tuple[int, int] | None
    line: int | None
    nearest: Literal["apex", "perpendicular"]


@dataclass(frozen=True, slots=True)
class CapturingInterval:
    """The capturing interval ``[sqrt(lo_squared), sqrt(hi_squared)]``, exactly.

    ``lo_squared`` is the squared finger distance of the grasp and ``hi_squared`` is
    ``D*^2``, both in the user's units. The float views are correctly rounded from the exact
    values (ties to even).
    """

    lo_squared: Fraction
    hi_squared: Fraction
    witness: DStarWitness

    @property
    def lo(self) -> float:
        """``|mn|``, correctly rounded."""
        return nearest_float_sqrt(self.lo_squared)

    @property
    def hi(self) -> float:
        """``D*``, correctly rounded."""
        return nearest_float_sqrt(self.hi_squared)

    @property
    def width(self) -> float:
        """``D* - |mn|``, correctly rounded (not the difference of the rounded ends)."""
        return nearest_float_sqrt_difference(self.hi_squared, self.lo_squared)


# A candidate for D*^2: (squared distance, endpoint, ray apex, ray through, line edge, at apex),
# ring indices; the witness object is built only for the winner.
_Candidate = tuple[RatioPair, int, int, int, int, bool]


def _ray_candidates(ring: Ring, endpoint: int, apex: int) -> list[_Candidate]:
    """Squared distances from ring vertex ``endpoint`` to both rays of ring vertex ``apex``."""
    size = len(ring.xs)
    xs, ys = ring.xs, ring.ys
    found = []
    for through in ((apex - 1) % size, (apex + 1) % size):
        nearest = squared_distance_to_ray(
            xs[endpoint],
            ys[endpoint],
            xs[apex],
            ys[apex],
            xs[through] - xs[apex],
            ys[through] - ys[apex],
        )
        found.append((nearest.squared, endpoint, apex, through, -1, nearest.at_apex))
    return found


def _interval_of_smallest(
    ring: Ring, lo_squared: Fraction, candidates: list[_Candidate], line_edge: int = -1
) -> CapturingInterval:
    """The interval whose ``D*^2`` is the first least candidate (candidates in fixed order)."""
    best = candidates[0]
    for candidate in candidates[1:]:
        if candidate[0].less_than(best[0]):
            best = candidate
    squared, endpoint, apex, through, _, at_apex = best
    hi_squared = squared.to_fraction(ring.frame.scale**2)
    # Both are over scale**2, so compare the frame values by cross-multiplication.
    lo_numerator, lo_denominator = lo_squared.numerator, lo_squared.denominator
    hi_numerator, hi_denominator = hi_squared.numerator, hi_squared.denominator
    if hi_numerator * lo_denominator <= lo_numerator * hi_denominator:
        raise InvariantError(
            f"D*^2 = {hi_squared} <= |mn|^2 = {lo_squared}: contradicts Lemma 1 (a bug)"
        )
    user = ring.user_vertex
    if apex >= 0:
        witness = DStarWitness(
            user[endpoint],
            (user[apex], user[through]),
            None,
            "apex" if at_apex else "perpendicular",
        )
    else:
        witness = DStarWitness(user[endpoint], None, line_edge, "perpendicular")
    return CapturingInterval(lo_squared, hi_squared, witness)


def type1_interval(ring: Ring, m: int, n: int) -> CapturingInterval:
    """The paper's capturing interval of the type-1 grasp at ring vertices ``m`` and ``n``.

    Candidates are tried in the order n1, n2 against M', then m1, m2 against N' (neighbours
    before and after in ring order, the ray before the ray after); the first least one is
    the witness.
    """
    size = len(ring.xs)
    candidates: list[_Candidate] = []
    for endpoint in ((n - 1) % size, (n + 1) % size):
        candidates += _ray_candidates(ring, endpoint, m)
    for endpoint in ((m - 1) % size, (m + 1) % size):
        candidates += _ray_candidates(ring, endpoint, n)
    dx, dy = ring.xs[n] - ring.xs[m], ring.ys[n] - ring.ys[m]
    lo_squared = ring.frame.squared_length(dx * dx + dy * dy)
    return _interval_of_smallest(ring, lo_squared, candidates)


def type2_interval(ring: Ring, m: int, j: int) -> CapturingInterval:
    """The paper's capturing interval of the type-2 grasp at ring vertex ``m`` and ring edge ``j``.

    Candidates: edge j's ends a, b against M', then m's neighbours against the line of j.
    The line is named by the user edge of edge j's chain that holds the grasp's foot.
    """
    size = len(ring.xs)
    xs, ys = ring.xs, ring.ys
    a, b = j, (j + 1) % size
    candidates: list[_Candidate] = []
    for endpoint in (a, b):
        candidates += _ray_candidates(ring, endpoint, m)
    dx, dy = xs[b] - xs[a], ys[b] - ys[a]
    line_edge = ring.user_edge_at(j, *foot_on_line(xs[m], ys[m], xs[a], ys[a], dx, dy))
    for neighbour in ((m - 1) % size, (m + 1) % size):
        squared = squared_distance_to_line(xs[neighbour], ys[neighbour], xs[a], ys[a], dx, dy)
        candidates.append((squared, neighbour, -1, -1, j, False))
    lo_pair = squared_distance_to_line(xs[m], ys[m], xs[a], ys[a], dx, dy)
    lo_squared = lo_pair.to_fraction(ring.frame.scale**2)
    return _interval_of_smallest(ring, lo_squared, candidates, line_edge)
