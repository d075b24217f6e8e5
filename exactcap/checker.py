"""The robustness checker: the float twin next to the exact core, every decision accounted for.

:func:`check` runs the exact analysis of a polygon and the float twin on the nearest doubles
of its coordinates (what a float user's program sees), then, for every decision the twin
made, decides whether it is *certified*: provably the same as the exact decision, either
because the float value is beyond its static error bound (:func:`exactcap.float_kernel.
static_bound`), or because error-free transformations show the float evaluation was exact
on exactly representable inputs. A decision that is not certified is *fragile* when it
happens to agree with the exact one and *flipped* when it does not; the exact value of the
same expression on the exact input says which.

Reported: grasps found by both, only by the exact core, only by the twin; type mismatches;
per grasp a verdict (``certified``, ``fragile`` or ``wrong``) with its deciding predicates;
capturing-interval errors of the twin against the exact ends; inversions of the ranking by
width; and a census of all candidate decisions (so that a correct rejection that was luck
is visible too). The exit status of ``exactcap check`` is 0 only when every decision is
certified and nothing disagrees.

Cost: the twin plus one vectorised pass over all O(n**2) candidates for the bounds, and
exact arithmetic only for the decisions that are not certified and for the grasps.
"""

from __future__ import annotations

import itertools
import math
from collections.abc import Iterable
from dataclasses import dataclass, field
from fractions import Fraction
from typing import Any, Literal

import numpy as np

from exactcap.analysis import Analysis, analyse
from exactcap.decisions import (
    EDGE_EDGE_REQUIREMENTS,
    VERTEX_EDGE_REQUIREMENTS,
    VERTEX_VERTEX_REQUIREMENTS,
    RingView,
    edge_edge_decisions,
    line_candidate_forms,
    orientation_terms,
    ray_candidate_forms,
    satisfied,
    turn_decisions,
    vertex_edge_decisions,
    vertex_vertex_decisions,
)
from exactcap.equilibrium import GraspKind
from exactcap.float_kernel import (
    UNIT_ROUNDOFF,
    Decision,
    Form,
    FormDifference,
    bound_of,
    difference,
    dot_form,
    evaluated_exactly,
    exactly_evaluated_of,
    value,
    value_of,
)
from exactcap.float_twin import FloatAnalysis, FloatGrasp, float_analyse
from exactcap.grasps import EdgeFeature, Feature, Grasp, GraspType, StretchingChoice, VertexFeature
from exactcap.polygon import Polygon
from exactcap.radicals import compare_sqrt_differences, nearest_float

__all__ = [
    "CandidateCensus",
    "CheckReport",
    "DecisionRecord",
    "GraspCheck",
    "IntervalError",
    "RankingInversion",
    "check",
]

Status = Literal["certified", "fragile", "flipped"]
Verdict = Literal["certified", "fragile", "wrong"]
_UNCERTIFIED = 2  # marker in arrays of certified signs


@dataclass(frozen=True, slots=True)
class DecisionRecord:
    """One float decision: what was tested, on which features, and how it stands.

    ``required`` is the sign the tested outcome needs: +1 ``value > 0``, -1 ``value < 0``,
    0 ``value == 0`` (the twin applies its ``eps``). For a turn decision the outcome is
    "concave"; for the orientation decision, "counter-clockwise as the twin ordered it".
    ``status`` compares the twin's outcome with the exact outcome of the same expression on
    the exact input: ``flipped`` if they differ, else ``certified`` if the float sign is
    proven, ``fragile`` if not.
    """

    name: str
    subject: str
    required: int
    float_value: float
    bound: float
    exact_value: Fraction
    status: Status


@dataclass(frozen=True, slots=True)
class IntervalError:
    """The twin's capturing interval against the exact one."""

    lo_absolute: float
    lo_relative: float
    hi_absolute: float
    hi_relative: float
    same_witness: bool


@dataclass(frozen=True, slots=True)
class GraspCheck:
    """The verdict on one grasp found by either side (features in the user's indices)."""

    kind: GraspKind
    features: tuple[Feature, Feature]
    exact_type: GraspType | None
    float_type: GraspType | None
    verdict: Verdict
    decisions: tuple[DecisionRecord, ...]
    interval: IntervalError | None

    @property
    def found_by(self) -> str:
        if self.exact_type is not None and self.float_type is not None:
            return "both"
        return "exact only" if self.exact_type is not None else "float only"

    @property
    def flipped(self) -> tuple[DecisionRecord, ...]:
        return tuple(d for d in self.decisions if d.status == "flipped")


@dataclass(frozen=True, slots=True)
class RankingInversion:
    """Two ranked grasps the twin orders against the exact widths."""

    wider: tuple[Feature, Feature]
    narrower: tuple[Feature, Feature]
    exact_widths: tuple[float, float]
    float_widths: tuple[float, float]


@dataclass(frozen=True)
class CandidateCensus:
    """How the twin's accept/reject decision stands for every candidate pair."""

    total: int
    certified: int
    fragile: list[tuple[str, tuple[DecisionRecord, ...]]] = field(default_factory=list)


@dataclass(frozen=True)
class CheckReport:
    """Everything :func:`check` found; :attr:`exit_code` is the command's exit status."""

    polygon: Polygon
    eps: float
    inexact_coordinates: tuple[tuple[int, str, Fraction, float], ...]
    grasps: tuple[GraspCheck, ...]
    census: CandidateCensus
    ring_decisions: tuple[DecisionRecord, ...]
    inversions: tuple[RankingInversion, ...]
    uncertified_comparisons: int
    exact: Analysis
    twin: FloatAnalysis

    @property
    def ok(self) -> bool:
        """True when every float decision is certified and nothing disagrees."""
        return (
            all(g.verdict == "certified" for g in self.grasps)
            and not self.census.fragile
            and self.census.certified == self.census.total
            and all(d.status == "certified" for d in self.ring_decisions)
            and not self.inversions
            and self.uncertified_comparisons == 0
        )

    @property
    def exit_code(self) -> int:
        return 0 if self.ok else 1


def check(
    polygon: Polygon,
    *,
    eps: float = 0.0,
    include_stretching: StretchingChoice = "immobilizing",
    max_listed: int = 20,
) -> CheckReport:
    """Compare the float twin with the exact core on ``polygon`` (see the module docstring)."""
    exact = analyse(polygon, include_stretching=include_stretching)
    kept = sorted(polygon.ring.user_vertex)
    exact_points = [polygon.vertices[i] for i in kept]
    doubles = [(nearest_float(x), nearest_float(y)) for x, y in exact_points]
    inexact = tuple(
        (kept[i], axis, exact_value, double)
        for i, (point, pair) in enumerate(zip(exact_points, doubles, strict=True))
        for axis, exact_value, double in zip("xy", point, pair, strict=True)
        if not _is_exactly(double, exact_value)
    )
    twin = float_analyse(doubles, eps=eps, include_stretching=include_stretching)
    context = _Context(polygon, twin.ring, exact_points, kept, eps)
    ring_decisions = context.ring_decisions()
    grasps = context.grasp_checks(exact, twin)
    census = context.census(max_listed)
    inversions, uncertified = context.ranking(exact, twin, max_listed)
    return CheckReport(
        polygon,
        eps,
        inexact,
        grasps,
        census,
        ring_decisions,
        inversions,
        uncertified,
        exact,
        twin,
    )


def _is_exactly(double: float, exact: Fraction) -> bool:
    """Whether a double is exactly the given rational (infinities never are)."""
    return math.isfinite(double) and Fraction(double) == exact


def _certified_signs(values: Any, bounds: Any, exact_eval: Any, inputs_exact: Any) -> Any:
    """The sign each decision provably has, or ``_UNCERTIFIED`` (elementwise int array)."""
    with np.errstate(invalid="ignore"):
        signs = np.sign(values)
        beyond = np.abs(values) > bounds
    proven = (exact_eval & inputs_exact) | beyond
    return np.where(proven & np.isfinite(values), signs, _UNCERTIFIED).astype(np.int8)


def _inputs_exact(flags: Decision, floats: Decision) -> Any:
    """Where the doubles a decision uses make its exact value that of the user's numbers.

    ``flags`` is the decision built on per-coordinate exactness flags, ``floats`` on the
    doubles. A product term qualifies when all four of its inputs are exact, or when one
    factor is a difference of two exact, equal doubles: that factor is exactly zero in
    both worlds, whatever the rounding of the other.
    """
    pairs = (
        ((flags.first, floats.first), (flags.second, floats.second))
        if isinstance(flags, FormDifference) and isinstance(floats, FormDifference)
        else ((flags, floats),)
    )
    result: Any = True
    for flag_form, float_form in pairs:
        assert not isinstance(flag_form, FormDifference)
        assert not isinstance(float_form, FormDifference)
        for start in (0, 4):
            f = flag_form[start : start + 4]
            v = float_form[start : start + 4]
            first_exact = f[0] & f[1]
            second_exact = f[2] & f[3]
            term = (
                (first_exact & second_exact)
                | (first_exact & (v[0] == v[1]))
                | (second_exact & (v[2] == v[3]))
            )
            result = result & term
    return result


def _exact_outcome(value_exact: Fraction, required: int) -> bool:
    if required > 0:
        return value_exact > 0
    if required < 0:
        return value_exact < 0
    return value_exact == 0


def _float_outcome(value_float: float, required: int, eps: float) -> bool:
    if required > 0:
        return value_float > eps
    if required < 0:
        return value_float < -eps
    return abs(value_float) <= eps


class _Context:
    """The twin's ring in three arithmetics: its doubles, exactness flags, exact rationals."""

    def __init__(
        self,
        polygon: Polygon,
        ring: RingView,
        exact_points: list[tuple[Fraction, Fraction]],
        kept: list[int],
        eps: float,
    ) -> None:
        self.polygon, self.ring, self.kept, self.eps = polygon, ring, kept, eps
        size = ring.size
        order = ring.user_vertex  # ring vertex -> index into the twin's input (kept) list
        self.exact_x = np.array([exact_points[i][0] for i in order], dtype=object)
        self.exact_y = np.array([exact_points[i][1] for i in order], dtype=object)
        self.flag_x = np.array(
            [_is_exactly(float(x), e) for x, e in zip(ring.xs, self.exact_x, strict=True)]
        )
        self.flag_y = np.array(
            [_is_exactly(float(y), e) for y, e in zip(ring.ys, self.exact_y, strict=True)]
        )
        self.user_vertices = [kept[int(i)] for i in order]
        self.ring_of_user = {user: k for k, user in enumerate(self.user_vertices)}
        # Every ring edge joins two kept vertices: the user chain between them.
        n = len(polygon)
        chain_by_ends = {
            frozenset((chain[0], (chain[-1] + 1) % n)): chain for chain in polygon.ring.user_chain
        }
        self.chains = [
            chain_by_ends[frozenset((self.user_vertices[k], self.user_vertices[(k + 1) % size]))]
            for k in range(size)
        ]
        self.ring_edge_of_chain = {chain: k for k, chain in enumerate(self.chains)}
        self.ring_edge_of_twin_edge = {ring.user_edge(k): k for k in range(size)}
        self._ring_records = self._ring_decisions()
        self.turn_record = {k: self._ring_records[k + 1] for k in range(size)}

    # -- evaluation ---------------------------------------------------------------------
    def records(
        self,
        build: Any,
        row: int,
        column: int,
        requirements: dict[str, dict[GraspKind, int]],
        kind: GraspKind,
        subject: str,
    ) -> list[DecisionRecord]:
        """Every decision of one candidate, with its bound, exact value and status."""
        ring, columns = self.ring, np.array([column])
        floats = build(ring.xs, ring.ys, ring, row, columns)
        flags = build(self.flag_x, self.flag_y, ring, row, columns)
        exacts = build(self.exact_x, self.exact_y, ring, row, columns)
        found = []
        for name, decision in floats.items():
            # Decisions on fixed features only (an edge's own length) come out scalar.
            with np.errstate(all="ignore"):
                float_value = np.atleast_1d(value_of(decision))
                bound = np.atleast_1d(bound_of(decision))
                certified = np.atleast_1d(
                    _certified_signs(
                        float_value,
                        bound,
                        np.atleast_1d(exactly_evaluated_of(decision)),
                        np.atleast_1d(_inputs_exact(flags[name], decision)),
                    )
                )
            exact_value = Fraction(np.atleast_1d(value_of(exacts[name]))[0])
            found.append(
                self._record(
                    name,
                    subject,
                    requirements[name][kind],
                    float(float_value[0]),
                    float(bound[0]),
                    exact_value,
                    int(certified[0]),
                )
            )
        return found

    def _record(
        self,
        name: str,
        subject: str,
        required: int,
        float_value: float,
        bound: float,
        exact_value: Fraction,
        certified_sign: int,
    ) -> DecisionRecord:
        if _float_outcome(float_value, required, self.eps) != _exact_outcome(exact_value, required):
            status: Status = "flipped"
        else:
            status = "certified" if certified_sign != _UNCERTIFIED else "fragile"
        return DecisionRecord(name, subject, required, float_value, bound, exact_value, status)

    def ring_decisions(self) -> tuple[DecisionRecord, ...]:
        return self._ring_records

    def _ring_decisions(self) -> tuple[DecisionRecord, ...]:
        """The orientation decision, then the turn decision of every ring vertex.

        The orientation is decided on the user's own order (the twin reverses the list when
        twice the signed area is not positive); turns on the twin's ring.
        """
        ring, size = self.ring, self.ring.size
        user_order = np.argsort(ring.user_vertex)  # ring positions in the user's order
        xs, ys = ring.xs[user_order], ring.ys[user_order]
        with np.errstate(all="ignore"):
            area = float(np.sum(orientation_terms(xs, ys)))
            magnitude = float(np.sum(np.abs(xs * np.roll(ys, -1)) + np.abs(np.roll(xs, -1) * ys)))
        # Summing 2n products of rounded inputs: each product is off by at most 3u of its
        # magnitude, the summation by (2n - 1)u of the magnitudes' sum.
        area_bound = (2 * size + 6) * UNIT_ROUNDOFF * (1 + 2.0**-40) * magnitude + 2.0**-1060
        exact_area = Fraction(_shoelace(self.exact_x[user_order], self.exact_y[user_order]))
        certified_area = 1 if abs(area) > area_bound else _UNCERTIFIED
        records = [
            DecisionRecord(
                "orientation: twice the signed area (counter-clockwise when positive)",
                "the polygon",
                1,
                area,
                area_bound,
                exact_area,
                "flipped"
                if (area > 0) != (exact_area > 0)
                else ("certified" if certified_area != _UNCERTIFIED else "fragile"),
            )
        ]
        turns = turn_decisions(ring.xs, ring.ys, size)
        with np.errstate(all="ignore"):
            values, bounds = value(turns), bound_of(turns)
            certified = _certified_signs(
                values,
                bounds,
                exactly_evaluated_of(turns),
                _inputs_exact(turn_decisions(self.flag_x, self.flag_y, size), turns),
            )
        exact_values = value(turn_decisions(self.exact_x, self.exact_y, size))
        for k in range(size):
            records.append(
                self._record(
                    "turn at the vertex (concave when negative)",
                    f"vertex {self.user_vertices[k]}",
                    -1,
                    float(values[k]),
                    float(bounds[k]),
                    Fraction(exact_values[k]),
                    int(certified[k]),
                )
            )
        return tuple(records)

    # -- grasps -------------------------------------------------------------------------
    @staticmethod
    def _identity(features: tuple[Feature, Feature]) -> frozenset[tuple[str, Any]]:
        return frozenset(
            ("e", f.chain) if isinstance(f, EdgeFeature) else ("v", f.index) for f in features
        )

    def _float_features(self, grasp: FloatGrasp) -> tuple[Feature, Feature]:
        """The twin's features in the user's indices (its input may omit merged vertices)."""
        mapped: list[Feature] = []
        for feature in grasp.features:
            if isinstance(feature, EdgeFeature):
                chain = self.chains[self.ring_edge_of_twin_edge[feature.index]]
                mapped.append(EdgeFeature(chain[0], chain))
            else:
                mapped.append(VertexFeature(self.kept[feature.index]))
        return mapped[0], mapped[1]

    def grasp_checks(self, exact: Analysis, twin: FloatAnalysis) -> tuple[GraspCheck, ...]:
        pairs: dict[tuple[GraspKind, frozenset[tuple[str, Any]]], list[Any]] = {}
        for grasp in exact.grasps:
            pairs.setdefault((grasp.kind, self._identity(grasp.features)), [None, None])[0] = grasp
        for float_grasp in twin.grasps:
            key = (float_grasp.kind, self._identity(self._float_features(float_grasp)))
            pairs.setdefault(key, [None, None])[1] = float_grasp
        checks = [self._grasp_check(kind, e, f) for (kind, _), (e, f) in pairs.items()]
        order = {"both": 0, "exact only": 1, "float only": 2}
        checks.sort(key=lambda c: (order[c.found_by], _feature_sort_key(c.features)))
        return tuple(checks)

    def _grasp_check(
        self, kind: GraspKind, exact_grasp: Grasp | None, float_grasp: FloatGrasp | None
    ) -> GraspCheck:
        if exact_grasp is not None:
            features = exact_grasp.features
        else:
            assert float_grasp is not None
            features = self._float_features(float_grasp)
        decisions = self._deciding(features, kind)
        exact_type = exact_grasp.type if exact_grasp is not None else None
        float_type = float_grasp.type if float_grasp is not None else None
        interval = None
        if exact_grasp is not None and float_grasp is not None:
            interval = _interval_error(exact_grasp, float_grasp, self.kept)
        if exact_type != float_type or any(d.status == "flipped" for d in decisions):
            verdict: Verdict = "wrong"
        elif any(d.status == "fragile" for d in decisions):
            verdict = "fragile"
        else:
            verdict = "certified"
        return GraspCheck(
            kind, features, exact_type, float_type, verdict, tuple(decisions), interval
        )

    def _deciding(self, features: tuple[Feature, Feature], kind: GraspKind) -> list[DecisionRecord]:
        """The decisions that make these features a grasp of this kind, on the twin's ring."""
        first, second = features
        ring_decisions = [self._ring_records[0]]
        if isinstance(first, VertexFeature) and isinstance(second, VertexFeature):
            a, b = sorted((self.ring_of_user[first.index], self.ring_of_user[second.index]))
            subject = f"vertices {self.user_vertices[a]} and {self.user_vertices[b]}"
            found = self.records(
                vertex_vertex_decisions, a, b, VERTEX_VERTEX_REQUIREMENTS, kind, subject
            )
            ring_decisions += [self.turn_record[a], self.turn_record[b]]
        elif isinstance(first, VertexFeature) and isinstance(second, EdgeFeature):
            m = self.ring_of_user[first.index]
            j = self.ring_edge_of_chain[second.chain]
            subject = f"vertex {first.index} and edge {second.index}"
            found = self.records(
                vertex_edge_decisions, m, j, VERTEX_EDGE_REQUIREMENTS, kind, subject
            )
            ring_decisions.append(self.turn_record[m])
        else:
            assert isinstance(first, EdgeFeature) and isinstance(second, EdgeFeature)
            a, b = sorted(
                (self.ring_edge_of_chain[first.chain], self.ring_edge_of_chain[second.chain])
            )
            subject = f"edges {first.index} and {second.index}"
            found = self.records(edge_edge_decisions, a, b, EDGE_EDGE_REQUIREMENTS, kind, subject)
        return found + ring_decisions

    # -- census of all candidates -------------------------------------------------------
    def census(self, max_listed: int) -> CandidateCensus:
        """Certify the twin's accept/reject outcome of every candidate pair, vectorised."""
        total = certified = 0
        fragile: list[tuple[str, tuple[DecisionRecord, ...]]] = []
        plans = (
            (vertex_vertex_decisions, VERTEX_VERTEX_REQUIREMENTS, "vertex-vertex"),
            (vertex_edge_decisions, VERTEX_EDGE_REQUIREMENTS, "vertex-edge"),
            (edge_edge_decisions, EDGE_EDGE_REQUIREMENTS, "edge-edge"),
        )
        for build, requirements, shape in plans:
            for row in range(self.ring.size):
                columns = self._columns(shape, row)
                if len(columns) == 0:
                    continue
                ok = self._row_certified(build, requirements, row, columns)
                total += len(columns)
                certified += int(np.count_nonzero(ok))
                for column in columns[~ok][: max(0, max_listed - len(fragile))]:
                    subject = self._subject(shape, row, int(column))
                    records = [
                        record
                        for kind in GraspKind
                        for record in self.records(
                            build, row, int(column), requirements, kind, subject
                        )
                    ]
                    # Both kinds test the same expressions: list each once (squeezing first).
                    uncertain: dict[str, DecisionRecord] = {}
                    for record in records:
                        if record.status != "certified":
                            uncertain.setdefault(record.name, record)
                    fragile.append((subject, tuple(uncertain.values())))
        return CandidateCensus(total, certified, fragile)

    def _columns(self, shape: str, row: int) -> Any:
        size = self.ring.size
        if shape == "vertex-edge":
            return np.array(
                [j for j in range(size) if j != row and (j + 1) % size != row], dtype=int
            )
        return np.arange(row + 1, size)

    def _subject(self, shape: str, row: int, column: int) -> str:
        if shape == "vertex-vertex":
            return f"vertices {self.user_vertices[row]} and {self.user_vertices[column]}"
        if shape == "vertex-edge":
            return f"vertex {self.user_vertices[row]} and edge {self.chains[column][0]}"
        return f"edges {self.chains[row][0]} and {self.chains[column][0]}"

    def _row_certified(
        self, build: Any, requirements: dict[str, dict[GraspKind, int]], row: int, columns: Any
    ) -> Any:
        """Where the twin's accept/reject outcome, for both kinds, is provably the exact one."""
        ring, eps = self.ring, self.eps
        floats = build(ring.xs, ring.ys, ring, row, columns)
        flags = build(self.flag_x, self.flag_y, ring, row, columns)
        values: dict[str, Any] = {}
        signs: dict[str, Any] = {}
        with np.errstate(all="ignore"):
            for name, decision in floats.items():
                values[name] = value_of(decision)
                signs[name] = _certified_signs(
                    values[name],
                    bound_of(decision),
                    exactly_evaluated_of(decision),
                    _inputs_exact(flags[name], decision),
                )
        ok: Any = np.ones(len(columns), dtype=bool)
        for kind in GraspKind:
            accepted: Any = np.ones(len(columns), dtype=bool)
            proven_accept: Any = np.ones(len(columns), dtype=bool)
            proven_reject: Any = np.zeros(len(columns), dtype=bool)
            for name, needs in requirements.items():
                required = needs[kind]
                accepted &= satisfied(values[name], required, eps)
                proven_accept &= signs[name] == required
                proven_reject |= (signs[name] != _UNCERTIFIED) & (signs[name] != required)
            ok &= np.where(accepted, proven_accept, proven_reject)
        return ok

    # -- ranking ------------------------------------------------------------------------
    def ranking(
        self, exact: Analysis, twin: FloatAnalysis, max_listed: int
    ) -> tuple[tuple[RankingInversion, ...], int]:
        """Adjacent pairs of the twin's ranking: inversions and uncertified comparisons."""
        exact_ranked = {self._identity(g.features): g for g in exact.ranked}
        common = [
            (exact_ranked[key], g)
            for g in twin.ranked
            if (key := self._identity(self._float_features(g))) in exact_ranked
        ]
        inversions: list[RankingInversion] = []
        uncertified = 0
        for (exact_a, float_a), (exact_b, float_b) in itertools.pairwise(common):
            ia, ib = exact_a.interval, exact_b.interval
            fa, fb = float_a.interval, float_b.interval
            assert ia is not None and ib is not None and fa is not None and fb is not None
            separated = fa.width - fb.width > _width_bound(float_a) + _width_bound(float_b)
            proven_tie = (fa.lo_squared, fa.hi_squared) == (fb.lo_squared, fb.hi_squared) and (
                self.interval_exact(float_a) and self.interval_exact(float_b)
            )
            if not (separated or proven_tie):
                uncertified += 1
            order = compare_sqrt_differences(
                ia.hi_squared, ia.lo_squared, ib.hi_squared, ib.lo_squared
            )
            if order < 0 and len(inversions) < max_listed:
                inversions.append(
                    RankingInversion(
                        exact_b.features,
                        exact_a.features,
                        (ib.width, ia.width),
                        (fb.width, fa.width),
                    )
                )
        return tuple(inversions), uncertified

    def interval_exact(self, grasp: FloatGrasp) -> bool:
        with np.errstate(all="ignore"):
            return self._interval_exact(grasp)

    def _interval_exact(self, grasp: FloatGrasp) -> bool:
        """Whether the twin computed both squared ends of this interval without rounding.

        Checked the way a float program could check itself: every form by error-free
        transformations, each square and quotient by multiplying back, on inputs that are
        exactly the user's numbers. Then equal squared ends prove equal widths.
        """
        ring, xs, ys = self.ring, self.ring.xs, self.ring.ys
        size = ring.size
        first, second = grasp.features
        m = self.ring_of_user[self.kept[first.index]]
        forms: list[Form] = []
        quotients: list[tuple[Form, Form]] = []
        if isinstance(second, VertexFeature):
            n = self.ring_of_user[self.kept[second.index]]
            w = difference(xs, ys, n, m)
            forms.append(dot_form(w, w))
            rays = [(e, m) for e in ((n - 1) % size, (n + 1) % size)]
            rays += [(e, n) for e in ((m - 1) % size, (m + 1) % size)]
        else:
            j = self.ring_edge_of_twin_edge[second.index]
            b = (j + 1) % size
            rays = [(j, m), (b, m)]
            for point in (m, (m - 1) % size, (m + 1) % size):
                quotients.append(line_candidate_forms(xs, ys, point, j, b))
        for endpoint, apex in rays:
            for through in ((apex - 1) % size, (apex + 1) % size):
                branch, apex_distance2, cross, length2 = ray_candidate_forms(
                    xs, ys, endpoint, apex, through
                )
                forms.append(branch)
                if float(value(branch)) <= 0:
                    forms.append(apex_distance2)
                else:
                    quotients.append((cross, length2))
        for numerator, denominator in quotients:
            forms += [numerator, denominator]
            c, squared_length = float(value(numerator)), float(value(denominator))
            square = c * c
            if Fraction(square) != Fraction(c) ** 2:
                return False
            if Fraction(square / squared_length) * Fraction(squared_length) != Fraction(square):
                return False
        flags = _inputs_exact_ring(self.flag_x, self.flag_y)
        return all(bool(evaluated_exactly(form)) for form in forms) and flags


def _inputs_exact_ring(flag_x: Any, flag_y: Any) -> bool:
    """Whether every coordinate the twin saw is exactly the user's number."""
    return bool(np.all(flag_x) and np.all(flag_y))


def _shoelace(xs: Any, ys: Any) -> Any:
    """Twice the signed area, exactly, in the inputs' arithmetic."""
    size = len(xs)
    return sum(xs[k] * ys[(k + 1) % size] - xs[(k + 1) % size] * ys[k] for k in range(size))


def _width_bound(grasp: FloatGrasp) -> float:
    """A generous bound on the twin's width error: relative 64u on each end plus input error.

    The interval ends are a minimum of a few squared distances, each a form (relative error
    below 6u of its magnitude sum) or a quotient of forms; their square roots add u.
    """
    assert grasp.interval is not None
    lo, hi = grasp.interval.lo, grasp.interval.hi
    if not (math.isfinite(lo) and math.isfinite(hi)):
        return math.inf
    return 64 * UNIT_ROUNDOFF * (abs(lo) + abs(hi)) * 4 + 2.0**-1000


def _sqrt_error(approximation: float, square: Fraction) -> tuple[float, float]:
    """Absolute and relative error of a float against ``sqrt(square)`` (as floats)."""
    if not math.isfinite(approximation):
        return math.inf, math.inf
    if square == 0:
        return abs(approximation), (math.inf if approximation else 0.0)
    # Enough fractional bits for the root to carry about 120 significant bits.
    magnitude = square.numerator.bit_length() - square.denominator.bit_length()
    bits = max(0, 120 - magnitude // 2)
    scaled = (square.numerator << (2 * bits)) // square.denominator
    root = Fraction(math.isqrt(scaled), 1 << bits)
    absolute = abs(Fraction(approximation) - root)
    return nearest_float(absolute), nearest_float(absolute / root)


def _interval_error(exact: Grasp, twin: FloatGrasp, kept: list[int]) -> IntervalError | None:
    if exact.interval is None or twin.interval is None:
        return None
    lo_abs, lo_rel = _sqrt_error(twin.interval.lo, exact.interval.lo_squared)
    hi_abs, hi_rel = _sqrt_error(twin.interval.hi, exact.interval.hi_squared)
    exact_witness = exact.interval.witness
    float_witness = twin.interval.witness
    mapped_endpoint = kept[float_witness.endpoint]
    same = (
        mapped_endpoint == exact_witness.endpoint and float_witness.nearest == exact_witness.nearest
    )
    return IntervalError(lo_abs, lo_rel, hi_abs, hi_rel, same)


def _feature_sort_key(features: Iterable[Feature]) -> tuple[tuple[int, int], ...]:
    return tuple((1 if isinstance(f, EdgeFeature) else 0, f.index) for f in features)
