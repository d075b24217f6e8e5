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


_Candidate = tuple[RatioPair, DStarWitness]


def _ray_candidates(ring: Ring, endpoint: int, apex: int) -> list[_Candidate]:
    """Squared distances from ring vertex ``endpoint`` to both rays of ring vertex ``apex``."""
    size = len(ring)
    xs, ys, user = ring.xs, ring.ys, ring.user_vertex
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
        witness = DStarWitness(
            user[endpoint],
            (user[apex], user[through]),
            None,
            "apex" if nearest.at_apex else "perpendicular",
        )
        found.append((nearest.squared, witness))
    return found


def _smallest(candidates: list[_Candidate]) -> _Candidate:
    """The first candidate of least squared distance (candidates come in a fixed order)."""
    best = candidates[0]
    for candidate in candidates[1:]:
        if candidate[0].less_than(best[0]):
            best = candidate
    return best


def _checked(ring: Ring, lo_squared: Fraction, best: _Candidate) -> CapturingInterval:
    hi_squared = best[0].to_fraction(ring.frame.scale**2)
    if hi_squared <= lo_squared:
        raise InvariantError(
            f"D*^2 = {hi_squared} <= |mn|^2 = {lo_squared}: contradicts Lemma 1 (a bug)"
        )
    return CapturingInterval(lo_squared, hi_squared, best[1])


def type1_interval(ring: Ring, m: int, n: int) -> CapturingInterval:
    """The paper's capturing interval of the type-1 grasp at ring vertices ``m`` and ``n``.

    Candidates are tried in the order n1, n2 against M', then m1, m2 against N' (neighbours
    before and after in ring order, the ray before the ray after); the first least one is
    the witness.
    """
    size = len(ring)
    candidates: list[_Candidate] = []
    for endpoint in ((n - 1) % size, (n + 1) % size):
        candidates += _ray_candidates(ring, endpoint, m)
    for endpoint in ((m - 1) % size, (m + 1) % size):
        candidates += _ray_candidates(ring, endpoint, n)
    dx, dy = ring.xs[n] - ring.xs[m], ring.ys[n] - ring.ys[m]
    lo_squared = ring.frame.squared_length(dx * dx + dy * dy)
    return _checked(ring, lo_squared, _smallest(candidates))


def type2_interval(ring: Ring, m: int, j: int) -> CapturingInterval:
    """The paper's capturing interval of the type-2 grasp at ring vertex ``m`` and ring edge ``j``.

    Candidates: edge j's ends a, b against M', then m's neighbours against the line of j.
    The line is named by the user edge of edge j's chain that holds the grasp's foot.
    """
    size = len(ring)
    xs, ys = ring.xs, ring.ys
    a, b = j, (j + 1) % size
    candidates: list[_Candidate] = []
    for endpoint in (a, b):
        candidates += _ray_candidates(ring, endpoint, m)
    dx, dy = xs[b] - xs[a], ys[b] - ys[a]
    line_edge = ring.user_edge_at(j, *foot_on_line(xs[m], ys[m], xs[a], ys[a], dx, dy))
    for neighbour in ((m - 1) % size, (m + 1) % size):
        squared = squared_distance_to_line(xs[neighbour], ys[neighbour], xs[a], ys[a], dx, dy)
        witness = DStarWitness(ring.user_vertex[neighbour], None, line_edge, "perpendicular")
        candidates.append((squared, witness))
    lo_pair = squared_distance_to_line(xs[m], ys[m], xs[a], ys[a], dx, dy)
    lo_squared = lo_pair.to_fraction(ring.frame.scale**2)
    return _checked(ring, lo_squared, _smallest(candidates))
