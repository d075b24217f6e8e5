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
from typing import Any, Literal

from exactcap.arithmetic.radicals import nearest_float_sqrt, nearest_float_sqrt_difference
from exactcap.errors import InvariantError
from exactcap.geometry.constructions import (
    RatioPair,
    foot_on_line,
    squared_distance_to_line,
    squared_distance_to_ray,
)
from exactcap.geometry.polygon import Ring

__all__ = [
    "CapturingInterval",
    "DStarWitness",
    "ScannedInterval",
    "candidate_entry",
    "candidate_plan",
    "interval_candidates",
    "interval_from_witness",
    "squared_ends",
    "type1_interval",
    "type2_interval",
]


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
# ring indices (-1 where not applicable); the witness object is built only for the winner.
_Candidate = tuple[RatioPair, int, int, int, int, bool]


@dataclass(frozen=True, slots=True)
class ScannedInterval:
    """An interval found by scanning every candidate, with the winner's position."""

    interval: CapturingInterval
    witness_index: int


def candidate_plan(size: int, shape: str, m: Any, other: Any) -> list[tuple[Any, Any, Any, Any]]:
    """The candidates of IV-B in their fixed order: ``(endpoint, apex, through, line edge)``.

    Type 1 (``shape="vertex-vertex"``, fingers at ring vertices ``m`` and ``other = n``):
    ``n``'s neighbours against the two rays at ``m``, then ``m``'s neighbours against the
    rays at ``n``. Type 2 (``other = j``, an edge): the ends of ``j`` against the rays at
    ``m``, then ``m``'s neighbours against the line of ``j`` (``apex = -1``). Indices may
    be ints or numpy arrays (the vectorised engine uses the same plan).
    """
    plan: list[tuple[Any, Any, Any, Any]] = []
    if shape == "vertex-vertex":
        n = other
        for endpoint in ((n - 1) % size, (n + 1) % size):
            plan += [(endpoint, m, through, -1) for through in ((m - 1) % size, (m + 1) % size)]
        for endpoint in ((m - 1) % size, (m + 1) % size):
            plan += [(endpoint, n, through, -1) for through in ((n - 1) % size, (n + 1) % size)]
        return plan
    j = other
    for endpoint in (j, (j + 1) % size):
        plan += [(endpoint, m, through, -1) for through in ((m - 1) % size, (m + 1) % size)]
    for neighbour in ((m - 1) % size, (m + 1) % size):
        plan.append((neighbour, -1, -1, j))
    return plan


def _candidate(ring: Ring, endpoint: int, apex: int, through: int, line: int) -> _Candidate:
    xs, ys = ring.xs, ring.ys
    size = len(xs)
    if apex >= 0:
        nearest = squared_distance_to_ray(
            xs[endpoint],
            ys[endpoint],
            xs[apex],
            ys[apex],
            xs[through] - xs[apex],
            ys[through] - ys[apex],
        )
        return (nearest.squared, endpoint, apex, through, -1, nearest.at_apex)
    a, b = line, (line + 1) % size
    squared = squared_distance_to_line(
        xs[endpoint], ys[endpoint], xs[a], ys[a], xs[b] - xs[a], ys[b] - ys[a]
    )
    return (squared, endpoint, -1, -1, line, False)


def _lo_squared(ring: Ring, shape: str, m: int, other: int) -> Fraction:
    xs, ys = ring.xs, ring.ys
    if shape == "vertex-vertex":
        dx, dy = xs[other] - xs[m], ys[other] - ys[m]
        return ring.frame.squared_length(dx * dx + dy * dy)
    size = len(xs)
    a, b = other, (other + 1) % size
    pair = squared_distance_to_line(xs[m], ys[m], xs[a], ys[a], xs[b] - xs[a], ys[b] - ys[a])
    return pair.to_fraction(ring.frame.scale**2)


def _build(ring: Ring, shape: str, m: int, other: int, best: _Candidate) -> CapturingInterval:
    lo_squared = _lo_squared(ring, shape, m, other)
    squared, endpoint, apex, through, line, at_apex = best
    hi_squared = squared.to_fraction(ring.frame.scale**2)
    # Both are over scale**2, so compare the frame values by cross-multiplication.
    if (
        hi_squared.numerator * lo_squared.denominator
        <= lo_squared.numerator * hi_squared.denominator
    ):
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
        xs, ys = ring.xs, ring.ys
        size = len(xs)
        a, b = other, (other + 1) % size
        foot = foot_on_line(xs[m], ys[m], xs[a], ys[a], xs[b] - xs[a], ys[b] - ys[a])
        witness = DStarWitness(
            user[endpoint], None, ring.user_edge_at(line, *foot), "perpendicular"
        )
    return CapturingInterval(lo_squared, hi_squared, witness)


def interval_candidates(ring: Ring, shape: str, m: int, other: int) -> ScannedInterval:
    """The interval by scanning every candidate exactly; the first least one is ``D*``."""
    plan = candidate_plan(len(ring.xs), shape, m, other)
    best_index, best = 0, _candidate(ring, *plan[0])
    for index, entry in enumerate(plan[1:], start=1):
        candidate = _candidate(ring, *entry)
        if candidate[0].less_than(best[0]):
            best_index, best = index, candidate
    return ScannedInterval(_build(ring, shape, m, other, best), best_index)


def candidate_entry(
    size: int, shape: str, m: int, other: int, index: int
) -> tuple[int, int, int, int]:
    """Entry ``index`` of :func:`candidate_plan`, without building the whole plan."""
    if shape == "vertex-vertex":
        group, side = divmod(index, 2)
        apex, far = (m, other) if group < 2 else (other, m)
        endpoint = (far - 1) % size if group % 2 == 0 else (far + 1) % size
        through = (apex - 1) % size if side == 0 else (apex + 1) % size
        return (endpoint, apex, through, -1)
    if index < 4:
        group, side = divmod(index, 2)
        endpoint = other if group == 0 else (other + 1) % size
        through = (m - 1) % size if side == 0 else (m + 1) % size
        return (endpoint, m, through, -1)
    neighbour = (m - 1) % size if index == 4 else (m + 1) % size
    return (neighbour, -1, -1, other)


def interval_from_witness(
    ring: Ring, shape: str, m: int, other: int, witness_index: int
) -> CapturingInterval:
    """The interval whose ``D*`` is the candidate at ``witness_index`` (certified elsewhere)."""
    entry = candidate_entry(len(ring.xs), shape, m, other, witness_index)
    return _build(ring, shape, m, other, _candidate(ring, *entry))


def squared_ends(
    ring: Ring, shape: str, m: int, other: int, witness_index: int
) -> tuple[Fraction, Fraction]:
    """``(|mn|^2, D*^2)`` in frame units, exactly, from the witness (no checks, no names)."""
    entry = candidate_entry(len(ring.xs), shape, m, other, witness_index)
    squared = _candidate(ring, *entry)[0]
    scale2 = ring.frame.scale**2
    return _lo_squared(ring, shape, m, other) * scale2, Fraction(
        squared.numerator, squared.denominator
    )


def type1_interval(ring: Ring, m: int, n: int) -> CapturingInterval:
    """The paper's capturing interval of the type-1 grasp at ring vertices ``m`` and ``n``.

    Candidates are tried in the order n1, n2 against M', then m1, m2 against N' (neighbours
    before and after in ring order, the ray before the ray after); the first least one is
    the witness.
    """
    return interval_candidates(ring, "vertex-vertex", m, n).interval


def type2_interval(ring: Ring, m: int, j: int) -> CapturingInterval:
    """The paper's capturing interval of the type-2 grasp at ring vertex ``m`` and ring edge ``j``.

    Candidates: edge j's ends a, b against M', then m's neighbours against the line of j.
    The line is named by the user edge of edge j's chain that holds the grasp's foot.
    """
    return interval_candidates(ring, "vertex-edge", m, j).interval
