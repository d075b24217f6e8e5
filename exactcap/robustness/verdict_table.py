"""The deciding decisions of every matched grasp at once, and the verdicts they give.

:func:`~exactcap.robustness.verdicts.deciding_records` judges one grasp: the decisions
that make its features a grasp of its kind on the twin's ring (its candidate decisions,
the orientation, the turns at its vertices), each ``certified``, ``fragile`` or
``flipped``. A :class:`VerdictTable` gives the same statuses for all grasps of a check,
a shape at a time: the candidate decisions are built once on index arrays (the forms of
:mod:`exactcap.grasps.decisions` take arrays of rows as well as of columns), a value
beyond its static bound is proven by its sign, and only the rest are looked at again:
error-free transformations on the doubles, then the exact value in the polygon's integer
frame. For a proven decision the exact outcome is the proven sign's, so no exact value
is computed for it unless its record is asked for (:meth:`VerdictTable.records`, which
builds the same :class:`~exactcap.robustness.decision_records.DecisionRecord` objects
as the one-grasp path, exact values included).

Complexity: O(g) vectorised float work for g grasps, exact work for the decisions within
their bounds and for the records asked for.
"""

from __future__ import annotations

from fractions import Fraction
from typing import Any

import numpy as np

from exactcap.geometry.float_kernel import bound_of, exactly_evaluated_of, value_of
from exactcap.grasps.decisions import (
    EDGE_EDGE_REQUIREMENTS,
    VERTEX_EDGE_REQUIREMENTS,
    VERTEX_VERTEX_REQUIREMENTS,
    edge_edge_decisions,
    vertex_edge_decisions,
    vertex_vertex_decisions,
)
from exactcap.grasps.equilibrium import GraspKind
from exactcap.grasps.model import Feature
from exactcap.grasps.policies import UNCERTIFIED, flags_exact
from exactcap.robustness.check_pairs import CheckPairs
from exactcap.robustness.decision_records import DecisionRecord, Status, certified_signs
from exactcap.robustness.twin_ring import TwinRing

__all__ = ["CERTIFIED", "FLIPPED", "FRAGILE", "STATUS_NAMES", "VerdictTable"]

#: Status codes, ordered so that the worst status of a grasp is the largest code.
CERTIFIED, FRAGILE, FLIPPED = 0, 1, 2
STATUS_NAMES: tuple[Status, Status, Status] = ("certified", "fragile", "flipped")
_CODES = {name: code for code, name in enumerate(STATUS_NAMES)}
_PLANS: tuple[tuple[Any, dict[str, dict[GraspKind, int]]], ...] = (
    (vertex_vertex_decisions, VERTEX_VERTEX_REQUIREMENTS),
    (vertex_edge_decisions, VERTEX_EDGE_REQUIREMENTS),
    (edge_edge_decisions, EDGE_EDGE_REQUIREMENTS),
)
_KINDS = (GraspKind.SQUEEZING, GraspKind.STRETCHING)
#: Records asked for one at a time before a shape's exact values are computed in bulk.
_SINGLE_RECORDS = 32


class VerdictTable:
    """Statuses of every matched grasp's deciding decisions (module docstring).

    ``worst[p]`` is the worst status code of grasp ``p``'s decisions, the ring's included.
    """

    def __init__(self, ring: TwinRing, pairs: CheckPairs) -> None:
        self.ring, self.pairs = ring, pairs
        self.groups = [
            _ShapeDecisions(ring, pairs, shape, np.flatnonzero(pairs.shape == shape))
            for shape in range(len(_PLANS))
        ]
        self.group_index = np.zeros(len(pairs), dtype=np.int64)
        worst = np.zeros(len(pairs), dtype=np.int8)
        for group in self.groups:
            self.group_index[group.positions] = np.arange(len(group.positions))
            worst[group.positions] = group.worst
        ring_status = np.array([_CODES[r.status] for r in ring.ring_records], dtype=np.int8)
        turns = ring_status[1:]
        worst = np.maximum(worst, ring_status[0])
        with_turns = np.flatnonzero(pairs.shape < 2)
        worst[with_turns] = np.maximum(worst[with_turns], turns[pairs.rows[with_turns]])
        both_vertices = np.flatnonzero(pairs.shape == 0)
        worst[both_vertices] = np.maximum(worst[both_vertices], turns[pairs.columns[both_vertices]])
        self.worst = worst

    def records(self, position: int, features: tuple[Feature, Feature]) -> list[DecisionRecord]:
        """Grasp ``position``'s decisions as records: its candidate's, then the ring's."""
        ring, pairs = self.ring, self.pairs
        shape = int(pairs.shape[position])
        row, column = int(pairs.rows[position]), int(pairs.columns[position])
        first, second = features
        if shape == 0:
            subject = f"vertices {ring.user_vertices[row]} and {ring.user_vertices[column]}"
            tail = [ring.turn_record[row], ring.turn_record[column]]
        elif shape == 1:
            subject = f"vertex {first.index} and edge {second.index}"
            tail = [ring.turn_record[row]]
        else:
            subject = f"edges {first.index} and {second.index}"
            tail = []
        found = self.groups[shape].records(int(self.group_index[position]), subject)
        return [*found, ring.ring_records[0], *tail]


class _ShapeDecisions:
    """The candidate decisions of one shape's grasps, as arrays (decision x grasp)."""

    def __init__(self, ring: TwinRing, pairs: CheckPairs, shape: int, positions: Any) -> None:
        self.ring, self.positions = ring, positions
        self.build, requirements = _PLANS[shape]
        self.names = list(requirements)
        self.rows, self.columns = pairs.rows[positions], pairs.columns[positions]
        kinds = pairs.kind[positions]
        needs = np.array([[requirements[name][kind] for kind in _KINDS] for name in self.names])
        self.required = needs[:, kinds] if len(positions) else np.zeros((len(self.names), 0))
        count = len(positions)
        view = ring.ring
        self.values = np.zeros((len(self.names), count))
        self.bounds = np.zeros((len(self.names), count))
        proven = np.full((len(self.names), count), UNCERTIFIED, dtype=np.int8)
        if count:
            with np.errstate(all="ignore"):
                floats = self.build(view.xs, view.ys, view, self.rows, self.columns)
                for d, decision in enumerate(floats.values()):
                    self.values[d] = np.broadcast_to(value_of(decision), count)
                    self.bounds[d] = np.broadcast_to(bound_of(decision), count)
                beyond = (np.abs(self.values) > self.bounds) & np.isfinite(self.values)
                proven[beyond] = np.sign(self.values[beyond])
        exact_sign = proven.copy()
        open_grasps = np.flatnonzero((proven == UNCERTIFIED).any(axis=0))
        self._exact: dict[int, list[int]] = {}
        if len(open_grasps):
            self._settle(open_grasps, proven, exact_sign)
        self.proven = proven
        self.status = self._statuses(exact_sign)
        self.worst = self.status.max(axis=0) if count else np.zeros(0, dtype=np.int8)

    def _settle(self, grasps: Any, proven: Any, exact_sign: Any) -> None:
        """Signs of the decisions within their bounds: proven by error-free
        transformations on exact inputs, else the exact value's."""
        ring, view = self.ring, self.ring.ring
        rows, columns = self.rows[grasps], self.columns[grasps]
        with np.errstate(all="ignore"):
            floats = self.build(view.xs, view.ys, view, rows, columns)
            flags = self.build(ring.flag_x, ring.flag_y, view, rows, columns)
            for d, (name, decision) in enumerate(floats.items()):
                signs = certified_signs(
                    self.values[d, grasps],
                    self.bounds[d, grasps],
                    np.broadcast_to(exactly_evaluated_of(decision), len(grasps)),
                    np.broadcast_to(flags_exact(flags[name], decision), len(grasps)),
                )
                proven[d, grasps] = signs
        exact = self._exact_values(grasps)
        for d in range(len(self.names)):
            for k, grasp in enumerate(grasps.tolist()):
                if proven[d, grasp] == UNCERTIFIED:
                    value = exact[d][k]
                    exact_sign[d, grasp] = (value > 0) - (value < 0)
                else:
                    exact_sign[d, grasp] = proven[d, grasp]

    def _exact_values(self, grasps: Any) -> list[list[int]]:
        """The decisions' values in the integer frame (``scale**2`` times the exact ones)."""
        ring = self.ring
        decisions = self.build(
            ring.frame_x, ring.frame_y, ring.ring, self.rows[grasps], self.columns[grasps]
        )
        return [
            np.broadcast_to(np.asarray(value_of(d), dtype=object), len(grasps)).tolist()
            for d in decisions.values()
        ]

    def _statuses(self, exact_sign: Any) -> Any:
        """Flipped where the twin's outcome (with its ``eps``) is not the exact one."""
        eps, values, required = self.ring.eps, self.values, self.required
        with np.errstate(invalid="ignore"):
            float_outcome = np.where(
                required > 0,
                values > eps,
                np.where(required < 0, values < -eps, np.abs(values) <= eps),
            )
        exact_outcome = np.where(
            required > 0, exact_sign > 0, np.where(required < 0, exact_sign < 0, exact_sign == 0)
        )
        return np.where(
            float_outcome != exact_outcome,
            FLIPPED,
            np.where(self.proven != UNCERTIFIED, CERTIFIED, FRAGILE),
        ).astype(np.int8)

    def records(self, index: int, subject: str) -> list[DecisionRecord]:
        """Grasp ``index`` of this shape's decisions as records, exact values included."""
        exact = self._exact.get(index)
        if exact is None:
            if len(self._exact) >= _SINGLE_RECORDS and len(self._exact) < len(self.positions):
                everything = self._exact_values(np.arange(len(self.positions)))
                self._exact = {
                    k: [column[k] for column in everything] for k in range(len(self.positions))
                }
                exact = self._exact[index]
            else:
                exact = [column[0] for column in self._exact_values(np.array([index]))]
                self._exact[index] = exact
        scale2 = self.ring.scale2
        return [
            DecisionRecord(
                name,
                subject,
                int(self.required[d, index]),
                float(self.values[d, index]),
                float(self.bounds[d, index]),
                Fraction(exact[d], scale2),
                STATUS_NAMES[int(self.status[d, index])],
            )
            for d, name in enumerate(self.names)
        ]
