"""How the engine turns float values into decisions: the twin's policy and the exact one.

One loop structure (:mod:`exactcap.grasps.enumeration`) visits every candidate pair row by
row and evaluates the :mod:`exactcap.geometry.float_kernel` forms of
:mod:`exactcap.grasps.decisions` on whole rows at once with numpy. What differs is the
*policy* that turns float values into decisions:

* :class:`FloatPolicy` (the twin): the sign of the float value, with ``eps``.
* :class:`ExactPolicy` (the exact analysis): a filtered predicate in the style of CGAL's
  filtered kernels. Each value is first compared with a semi-static bound computed once
  from the largest coordinate; the few that fail get their own static bound
  (:func:`~exactcap.geometry.float_kernel.bound_of`); the few that fail that are tested for
  an exact float evaluation by error-free transformations; only what is still undecided is
  decided by the exact integer predicates of :mod:`exactcap.grasps.equilibrium`. The float
  inputs are the ring's integer coordinates (the common-denominator frame) as doubles,
  exactly representable below ``2**53``, so exact ties are usually certified in floats.

Complexity: O(1) vectorised float work per candidate, and O(f) exact evaluations for the
f candidates no filter decided.
"""

from __future__ import annotations

import math
from collections.abc import Callable
from dataclasses import dataclass
from typing import Any

import numpy as np

from exactcap.geometry.float_kernel import (
    THETA,
    UNIT_ROUNDOFF,
    Decision,
    Form,
    FormDifference,
    bound_of,
    exactly_evaluated_of,
    value_of,
)
from exactcap.geometry.polygon import Ring
from exactcap.grasps.decisions import (
    RingView,
    edge_edge_decisions,
    satisfied,
    vertex_edge_decisions,
    vertex_vertex_decisions,
)
from exactcap.grasps.equilibrium import (
    GraspKind,
    edge_edge_equilibrium,
    vertex_edge_equilibrium,
    vertex_vertex_equilibrium,
)

__all__ = [
    "KINDS",
    "UNCERTIFIED",
    "ExactPolicy",
    "FilterStats",
    "FloatPolicy",
    "Requirements",
    "exact_view",
    "flags_exact",
]

KINDS = (GraspKind.SQUEEZING, GraspKind.STRETCHING)
Requirements = dict[str, dict[GraspKind, int]]
#: Marker, in arrays of certified signs, of a sign no filter stage proved.
UNCERTIFIED = 2


@dataclass
class FilterStats:
    """How the exact policy decided: by which filter stage, and how often it fell back.

    ``small_integers`` counts decisions certified wholesale because every coordinate is an
    integer of at most ``2**24`` in the frame (then every float operation of a form is
    exact); the other stages count decisions each certified.
    """

    pairs: int = 0
    decisions: int = 0
    small_integers: int = 0
    semi_static: int = 0
    static: int = 0
    exact_float: int = 0
    exact_fallback_pairs: int = 0
    interval_grasps: int = 0
    interval_fallbacks: int = 0

    def add(self, other: FilterStats) -> None:
        for name in self.__dataclass_fields__:
            setattr(self, name, getattr(self, name) + getattr(other, name))


def _nearest_double(value: int) -> float:
    """The double nearest an integer, infinite beyond the range (then nothing certifies)."""
    try:
        return float(value)
    except OverflowError:
        return math.inf if value > 0 else -math.inf


def exact_view(ring: Ring) -> tuple[RingView, np.ndarray, np.ndarray]:
    """The exact ring as the filter sees it: frame integers as doubles, exact structure.

    Returns the view and the per-coordinate flags "this double is the integer exactly".
    """
    xs = np.array([_nearest_double(x) for x in ring.xs], dtype=np.float64)
    ys = np.array([_nearest_double(y) for y in ring.ys], dtype=np.float64)
    flags_x = np.array([math.isfinite(f) and int(f) == x for f, x in zip(xs, ring.xs, strict=True)])
    flags_y = np.array([math.isfinite(f) and int(f) == y for f, y in zip(ys, ring.ys, strict=True)])
    reflex = np.array(ring.reflex, dtype=bool)
    view = RingView.with_cones(xs, ys, np.array(ring.user_vertex), True, reflex)
    return view, flags_x, flags_y


def _subset(decision: Decision, index: np.ndarray) -> Decision:
    """The decision restricted to some columns (scalar fields stay as they are)."""

    def pick(form: Form) -> Form:
        fields = [f[index] if isinstance(f, np.ndarray) and f.ndim else f for f in form[:8]]
        return Form._make([*fields, form.sign])

    if isinstance(decision, FormDifference):
        return FormDifference(pick(decision.first), pick(decision.second))
    return pick(decision)


def flags_exact(flags: Decision, floats: Decision) -> Any:
    """Where the doubles are exactly the ring's integers for every term that matters."""
    result: Any = True
    for flag_form, float_form in zip(_forms(flags), _forms(floats), strict=True):
        for start in (0, 4):
            f = flag_form[start : start + 4]
            v = float_form[start : start + 4]
            first_exact = f[0] & f[1]
            second_exact = f[2] & f[3]
            result = result & (
                (first_exact & second_exact)
                | (first_exact & (v[0] == v[1]))
                | (second_exact & (v[2] == v[3]))
            )
    return result


def _forms(decision: Decision) -> tuple[Form, ...]:
    if isinstance(decision, FormDifference):
        return (decision.first, decision.second)
    return (decision,)


class FloatPolicy:
    """The twin's decisions: float signs with tolerance ``eps``."""

    def __init__(self, eps: float = 0.0) -> None:
        self.eps = eps

    def decide(
        self,
        build: Callable[..., dict[str, Decision]],
        requirements: Requirements,
        row: int,
        columns: np.ndarray,
    ) -> dict[GraspKind, np.ndarray]:
        ring = self.ring
        decisions = build(ring.xs, ring.ys, ring, row, columns)
        values = {name: value_of(d) for name, d in decisions.items()}
        masks = {}
        for kind in KINDS:
            mask: Any = np.ones(len(columns), dtype=bool)
            for name, needs in requirements.items():
                mask = mask & satisfied(values[name], needs[kind], self.eps)
            masks[kind] = mask
        return masks

    ring: RingView


class ExactPolicy:
    """Filtered exact decisions on an exact ring (see the module docstring)."""

    def __init__(self, ring: Ring) -> None:
        self.exact_ring = ring
        self.ring, self.flags_x, self.flags_y = exact_view(ring)
        with np.errstate(all="ignore"):
            largest = float(max(np.max(np.abs(self.ring.xs)), np.max(np.abs(self.ring.ys)), 1.0))
            # Every form's magnitude sum is at most 8 M^2 (four inputs of size <= M per
            # product); a FormDifference adds two bounds and u times their values.
            form_bound = THETA * 8.0 * largest * largest * (1.0 + 2.0**-40) + 2.0**-1000
            self.semi_static_form = form_bound
            self.semi_static_difference = (
                2.0 * form_bound + 17.0 * UNIT_ROUNDOFF * largest * largest
            ) * (1.0 + 2.0**-30)
        # Frame integers of magnitude <= 2**24: differences < 2**25, products < 2**50, a
        # form's sum < 2**51 and a difference of two forms < 2**52, all exact in doubles.
        self.small_integers = bool(
            np.all(self.flags_x) and np.all(self.flags_y) and largest <= 2.0**24
        )
        self.stats = FilterStats()

    def certified_signs(
        self,
        decision: Decision,
        flags: Decision | Callable[[], Decision],
        values: np.ndarray,
    ) -> np.ndarray:
        """Provable signs of a decision's values (``UNCERTIFIED`` where none is proven).

        ``flags`` (the decision built on exactness flags) may be given as a callable, built
        only when the cheaper stages leave something undecided.
        """
        count = np.size(values)
        values = np.broadcast_to(values, (count,)) if np.ndim(values) == 0 else values
        bound = (
            self.semi_static_difference
            if isinstance(decision, FormDifference)
            else self.semi_static_form
        )
        self.stats.decisions += count
        if self.small_integers:
            self.stats.small_integers += count
            exact_signs: np.ndarray = np.sign(values).astype(np.int8)
            return exact_signs
        with np.errstate(all="ignore"):
            clear = np.abs(values) > bound
            signs: np.ndarray = np.sign(values).astype(np.int8)
        if clear.all():
            self.stats.semi_static += count
            return signs
        undecided = np.flatnonzero(~clear)
        signs[undecided] = UNCERTIFIED
        self.stats.semi_static += count - len(undecided)
        part = _subset(decision, undecided)
        part_values = values[undecided]
        with np.errstate(all="ignore"):
            precise = np.atleast_1d(bound_of(part))
            beyond = np.abs(part_values) > precise
        signs[undecided[beyond]] = np.sign(part_values[beyond])
        self.stats.static += int(np.count_nonzero(beyond))
        rest = undecided[~beyond]
        if len(rest) == 0:
            return signs
        all_flags = flags() if callable(flags) else flags
        part = _subset(decision, rest)
        part_flags = _subset(all_flags, rest)
        with np.errstate(all="ignore"):
            # A decision on fixed features only (an edge's own length) evaluates to scalars.
            exact = np.broadcast_to(
                np.asarray(exactly_evaluated_of(part)) & np.asarray(flags_exact(part_flags, part)),
                rest.shape,
            )
        signs[rest[exact]] = np.sign(values[rest[exact]])
        self.stats.exact_float += int(np.count_nonzero(exact))
        return signs

    def decide(
        self,
        build: Callable[..., dict[str, Decision]],
        requirements: Requirements,
        row: int,
        columns: np.ndarray,
    ) -> dict[GraspKind, np.ndarray]:
        ring = self.ring
        decisions = build(ring.xs, ring.ys, ring, row, columns)
        count = len(columns)
        self.stats.pairs += count
        if self.small_integers:
            # Every float sign is the exact sign (see __init__): decide as the twin does.
            self.stats.decisions += count * len(decisions)
            self.stats.small_integers += count * len(decisions)
            float_values = {name: value_of(d) for name, d in decisions.items()}
            fast: dict[GraspKind, np.ndarray] = {}
            for kind in KINDS:
                mask: Any = np.ones(count, dtype=bool)
                for name, needs in requirements.items():
                    mask = mask & satisfied(float_values[name], needs[kind], 0.0)
                fast[kind] = mask
            return fast
        flag_cache: list[dict[str, Decision]] = []

        def flags_of(name: str) -> Callable[[], Decision]:
            def build_flags() -> Decision:
                if not flag_cache:
                    flag_cache.append(build(self.flags_x, self.flags_y, ring, row, columns))
                return flag_cache[0][name]

            return build_flags

        signs = {}
        with np.errstate(all="ignore"):
            for name, decision in decisions.items():
                values = np.atleast_1d(value_of(decision))
                if len(values) != count:
                    values = np.broadcast_to(values, (count,)).copy()
                signs[name] = self.certified_signs(decision, flags_of(name), values)
        masks: dict[GraspKind, np.ndarray] = {}
        unsettled = np.zeros(count, dtype=bool)
        for kind in KINDS:
            accept = np.ones(count, dtype=bool)
            reject = np.zeros(count, dtype=bool)
            for name, needs in requirements.items():
                required = needs[kind]
                accept &= signs[name] == required
                reject |= (signs[name] != UNCERTIFIED) & (signs[name] != required)
            masks[kind] = accept
            unsettled |= ~(accept | reject)
        fallback = np.flatnonzero(unsettled)
        if len(fallback):
            self.stats.exact_fallback_pairs += len(fallback)
            exact_test = _EXACT_TESTS[build]
            for position in fallback:
                found = exact_test(self.exact_ring, row, int(columns[position]))
                for candidate in KINDS:
                    masks[candidate][position] = found is candidate
        return masks


_EXACT_TESTS: dict[Callable[..., Any], Callable[[Ring, int, int], GraspKind | None]] = {
    vertex_vertex_decisions: vertex_vertex_equilibrium,
    vertex_edge_decisions: vertex_edge_equilibrium,
    edge_edge_decisions: edge_edge_equilibrium,
}
