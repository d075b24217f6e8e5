"""Fuzz your own float grasp code against the exact core, with shrunk counterexamples.

Your function takes the polygon as the doubles a float program would read and returns the
grasps it finds, in this format (indices into the list it was given; edge ``j`` runs from
vertex ``j`` to vertex ``j + 1``)::

    def my_grasps(vertices: list[tuple[float, float]]) -> list[dict]:
        return [
            {"type": 1, "features": [{"vertex": 2}, {"vertex": 7}]},
            {"type": 2, "kind": "squeezing", "features": [{"vertex": 3}, {"edge": 5}]},
        ]

``"kind"`` defaults to ``"squeezing"``; features may also be written ``["vertex", 2]``.
Only the types and kinds you say you compute are compared (``types=(1, 2)`` and
``kinds=("squeezing",)`` by default: the immobilizing squeezing grasps).

:func:`fuzz` draws polygons from a hypothesis strategy (default: random and
near-degenerate families, :mod:`exactcap.strategies`), runs your function and the exact
core, and when they disagree lets hypothesis shrink the polygon to a minimal one. The
exact side (``oracle="doubles"``, the default) analyses the very doubles your function
received, so every reported disagreement is your arithmetic's, not input rounding's;
``oracle="exact-input"`` analyses the exact rational polygon instead (decimals as
decimals), as ``exactcap check`` does. Each disagreement carries its exact reason: the
decision that fails or holds, and its exact value. Runs are deterministic for a seed.
"""

from __future__ import annotations

import importlib
import sys
import time
from collections.abc import Callable, Iterable, Mapping
from dataclasses import dataclass
from fractions import Fraction
from random import Random
from typing import Any, Literal

from exactcap.arithmetic.radicals import nearest_float
from exactcap.errors import InputError, PolygonError
from exactcap.geometry.polygon import Polygon
from exactcap.grasps.analysis import analyse
from exactcap.grasps.equilibrium import GraspKind
from exactcap.grasps.explain import ExactView, explain
from exactcap.grasps.model import EdgeFeature, Feature, GraspType, VertexFeature
from exactcap.robustness.float_twin import float_analyse

try:
    from hypothesis import HealthCheck, find, settings
    from hypothesis import strategies as st
    from hypothesis.errors import NoSuchExample
except ImportError as error:  # pragma: no cover - exercised only without hypothesis
    raise ImportError("exactcap.fuzz needs hypothesis: pip install '.[fuzz]'") from error

from exactcap.robustness import strategies

__all__ = [
    "FAMILIES",
    "Disagreement",
    "FuzzReport",
    "exact_function",
    "fuzz",
    "load_function",
    "twin_function",
]

FloatVertices = list[tuple[float, float]]
GraspFunction = Callable[[FloatVertices], Iterable[Any]]
Key = tuple[GraspKind, frozenset[tuple[str, int]]]


def _random_family() -> st.SearchStrategy[list[tuple[Fraction, Fraction]]]:
    return st.one_of(
        strategies.star_polygons(max_vertices=12),
        strategies.simple_polygons(),
        strategies.notched_rectangles(),
    )


#: Named polygon families for :func:`fuzz` and ``exactcap fuzz --family``.
FAMILIES: dict[str, Callable[[], st.SearchStrategy[list[tuple[Fraction, Fraction]]]]] = {
    "random": _random_family,
    "near-degenerate": strategies.near_degenerate_polygons,
    "notched-decimal": lambda: strategies.notched_rectangles(decimal_places=(1, 3)),
    "cone-ray": strategies.cone_ray_polygons,
    "feet-at-edge-ends": strategies.feet_at_edge_ends,
    "collinear-decimal": strategies.collinear_decimal_polygons,
    "kettner": strategies.kettner_polygons,
    "scaled": strategies.scaled_polygons,
    "all": lambda: st.one_of(_random_family(), strategies.near_degenerate_polygons()),
}


@dataclass(frozen=True, slots=True)
class Disagreement:
    """One difference between the function and the exact core, with the exact reason.

    ``what`` is ``"missing"`` (exact finds it, the function does not), ``"extra"`` (the
    function reports a grasp the exact core does not) or ``"type"`` (both find the pair,
    with different types).
    """

    what: Literal["missing", "extra", "type"]
    kind: GraspKind
    features: tuple[Feature, Feature]
    exact_type: int | None
    function_type: int | None
    reason: str

    def __str__(self) -> str:
        where = ", ".join(
            f"{'edge' if isinstance(f, EdgeFeature) else 'vertex'} {f.index}" for f in self.features
        )
        kind = self.kind.value
        if self.what == "missing":
            head = f"missing: exact finds a {kind} type-{self.exact_type} grasp at {where}"
        elif self.what == "extra":
            head = (
                f"extra: the function reports a {kind} type-{self.function_type} grasp "
                f"at {where}, which is not one"
            )
        else:
            head = (
                f"type: at {where} exact says type {self.exact_type}, "
                f"the function {self.function_type}"
            )
        return f"{head}; {self.reason}"


@dataclass(frozen=True)
class FuzzReport:
    """The outcome of a fuzzing run.

    ``examples`` counts the polygons tried up to the first disagreement (all of them when
    none was found); ``seconds_to_first`` is the time to that first disagreement and
    ``seconds`` the whole run, shrinking included.
    """

    examples: int
    seconds: float
    seconds_to_first: float | None
    counterexample: list[tuple[Fraction, Fraction]] | None
    doubles: FloatVertices | None
    disagreements: tuple[Disagreement, ...]
    oracle: str

    @property
    def found(self) -> bool:
        return self.counterexample is not None

    def __str__(self) -> str:
        if not self.found:
            return f"No disagreement in {self.examples} examples ({self.seconds:.1f} s)."
        assert self.doubles is not None
        lines = [
            f"Disagreement found after {self.examples} examples ({self.seconds:.1f} s); "
            f"shrunk polygon ({len(self.doubles)} vertices; exact side: {self.oracle}):",
            "  vertices as the function saw them: "
            + "["
            + ", ".join(f"[{x!r}, {y!r}]" for x, y in self.doubles)
            + "]",
        ]
        lines += [f"  {d}" for d in self.disagreements]
        return "\n".join(lines)


def _parse_feature(raw: Any) -> tuple[str, int]:
    if isinstance(raw, Mapping) and len(raw) == 1:
        ((name, index),) = raw.items()
    elif isinstance(raw, list | tuple) and len(raw) == 2:
        name, index = raw
    else:
        raise ValueError(f"a feature must be {{'vertex': i}} or ['edge', j], got {raw!r}")
    if name not in ("vertex", "edge") or isinstance(index, bool) or not isinstance(index, int):
        raise ValueError(f"a feature must name a vertex or an edge by index, got {raw!r}")
    return name, index


def _parse_grasps(output: Iterable[Any]) -> dict[Key, int]:
    found: dict[Key, int] = {}
    for raw in output:
        if not isinstance(raw, Mapping) or "type" not in raw or "features" not in raw:
            raise ValueError(
                f"each grasp must be a mapping with 'type' and 'features', got {raw!r}"
            )
        kind = GraspKind(raw.get("kind", "squeezing"))
        features = raw["features"]
        if len(features) != 2:
            raise ValueError(f"a grasp has two features, got {features!r}")
        key = (kind, frozenset(_parse_feature(f) for f in features))
        found[key] = int(raw["type"])
    return found


def _feature_objects(key: Key) -> tuple[Feature, Feature]:
    features: list[Feature] = [
        VertexFeature(index) if name == "vertex" else EdgeFeature(index, (index,))
        for name, index in sorted(key[1])
    ]
    if len(features) == 1:  # the same feature twice
        features.append(features[0])
    return features[0], features[1]


def _exact_grasps(polygon: Polygon, types: set[int], kinds: set[GraspKind]) -> dict[Key, int]:
    found: dict[Key, int] = {}
    for grasp in analyse(polygon, include_stretching="all").grasps:
        if grasp.kind in kinds and int(grasp.type) in types:
            key = (
                grasp.kind,
                frozenset(
                    ("edge", f.index) if isinstance(f, EdgeFeature) else ("vertex", f.index)
                    for f in grasp.features
                ),
            )
            found[key] = int(grasp.type)
    return found


def _reason(view: ExactView, key: Key) -> str:
    """The exact decision that settles the candidate: a failing one, or the tightest."""
    kind, _ = key
    try:
        reasons = explain(view, kind, _feature_objects(key))
    except (KeyError, ValueError) as error:
        return f"exact: not a candidate pair ({error})"
    failing = [r for r in reasons if not r.holds and "turn" not in r.name]
    if failing:
        return f"exact: {failing[0]}"
    decisive = [r for r in reasons if "turn" not in r.name and r.required != 0]
    tightest = min(decisive, key=lambda r: abs(r.exact_value)) if decisive else None
    turns = "; ".join(str(r) for r in reasons if "turn" in r.name)
    parts = ["exact: every condition holds strictly"]
    if tightest is not None:
        parts.append(f"the tightest is {tightest}")
    if turns:
        parts.append(turns)
    return "; ".join(parts)


def _compare(exact: dict[Key, int], claimed: dict[Key, int], view: ExactView) -> list[Disagreement]:
    found: list[Disagreement] = []
    for key in sorted(set(exact) | set(claimed), key=lambda k: (k[0].value, sorted(k[1]))):
        exact_type, claimed_type = exact.get(key), claimed.get(key)
        if exact_type == claimed_type:
            continue
        what: Literal["missing", "extra", "type"]
        if claimed_type is None:
            what = "missing"
        elif exact_type is None:
            what = "extra"
        else:
            what = "type"
        found.append(
            Disagreement(
                what,
                key[0],
                _feature_objects(key),
                exact_type,
                claimed_type,
                _reason(view, key),
            )
        )
    return found


def fuzz(
    function: GraspFunction,
    *,
    polygons: st.SearchStrategy[list[tuple[Fraction, Fraction]]] | None = None,
    max_examples: int = 200,
    oracle: Literal["doubles", "exact-input"] = "doubles",
    types: Iterable[int] = (1, 2),
    kinds: Iterable[str | GraspKind] = ("squeezing",),
    seed: int = 0,
) -> FuzzReport:
    """Search for a polygon on which ``function`` and the exact core disagree.

    Returns a :class:`FuzzReport`; ``report.found`` tells whether a disagreement was found,
    and if so ``report.counterexample`` is the shrunk polygon and ``report.disagreements``
    the differences with their exact reasons. Arguments are checked before anything runs.
    """
    if not callable(function):
        raise TypeError(f"function must be callable, not {type(function).__name__}")
    if isinstance(max_examples, bool) or not isinstance(max_examples, int) or max_examples < 1:
        raise ValueError(f"max_examples must be a positive int, got {max_examples!r}")
    if oracle not in ("doubles", "exact-input"):
        raise ValueError(f"oracle must be 'doubles' or 'exact-input', not {oracle!r}")
    wanted_types = {int(t) for t in types}
    if not wanted_types <= {int(t) for t in GraspType}:
        raise ValueError(f"types must be among 1..6, got {sorted(wanted_types)}")
    wanted_kinds = {GraspKind(k) for k in kinds}
    source = polygons if polygons is not None else FAMILIES["all"]()
    counter = {"calls": 0, "first": 0}
    first_seen: list[float] = []

    start = time.perf_counter()

    def disagreements(vertices: list[tuple[Fraction, Fraction]]) -> list[Disagreement]:
        doubles = [(nearest_float(x), nearest_float(y)) for x, y in vertices]
        try:
            exact_polygon = (
                Polygon.from_floats(doubles) if oracle == "doubles" else Polygon(vertices)
            )
        except (PolygonError, InputError):
            return []  # e.g. decimals that round onto a straight line: not a polygon
        claimed = _parse_grasps(function([(x, y) for x, y in doubles]))
        claimed = {k: t for k, t in claimed.items() if k[0] in wanted_kinds and t in wanted_types}
        view = ExactView(exact_polygon)
        return _compare(_exact_grasps(exact_polygon, wanted_types, wanted_kinds), claimed, view)

    def disagrees(vertices: list[tuple[Fraction, Fraction]]) -> bool:
        counter["calls"] += 1
        result = bool(disagreements(vertices))
        if result and not counter["first"]:
            counter["first"] = counter["calls"]
            first_seen.append(time.perf_counter() - start)
        return result

    try:
        shrunk = find(
            source,
            disagrees,
            settings=settings(
                max_examples=max_examples,
                database=None,
                deadline=None,
                suppress_health_check=list(HealthCheck),
            ),
            random=Random(seed),
        )
    except NoSuchExample:
        elapsed = time.perf_counter() - start
        return FuzzReport(counter["calls"], elapsed, None, None, None, (), oracle)
    elapsed = time.perf_counter() - start
    doubles = [(nearest_float(x), nearest_float(y)) for x, y in shrunk]
    found = tuple(disagreements(shrunk))
    return FuzzReport(
        counter["first"], elapsed, first_seen[0], list(shrunk), doubles, found, oracle
    )


def _format(grasps: Iterable[Any]) -> list[dict[str, Any]]:
    return [
        {
            "type": int(g.type),
            "kind": g.kind.value,
            "features": [
                {"edge": f.index} if isinstance(f, EdgeFeature) else {"vertex": f.index}
                for f in g.features
            ],
        }
        for g in grasps
    ]


def twin_function(eps: float = 0.0) -> GraspFunction:
    """The float twin in the harness's format (a float implementation to fuzz)."""

    def grasps(vertices: FloatVertices) -> list[dict[str, Any]]:
        return _format(float_analyse(vertices, eps=eps, include_stretching="all").grasps)

    return grasps


def exact_function() -> GraspFunction:
    """The exact core on the doubles it is given (finds nothing against ``oracle="doubles"``)."""

    def grasps(vertices: FloatVertices) -> list[dict[str, Any]]:
        return _format(analyse(Polygon.from_floats(vertices), include_stretching="all").grasps)

    return grasps


def load_function(spec: str) -> GraspFunction:
    """Import ``MODULE:FUNCTION`` (the current directory is searched first)."""
    module_name, sep, attribute = spec.partition(":")
    if not sep or not module_name or not attribute:
        raise InputError(f"expected MODULE:FUNCTION, got {spec!r}")
    if "" not in sys.path:
        sys.path.insert(0, "")
    try:
        module = importlib.import_module(module_name)
    except Exception as error:  # any import failure is the user's input problem
        raise InputError(
            f"cannot import {module_name!r}: {type(error).__name__}: {error}"
        ) from None
    function = getattr(module, attribute, None)
    if function is None or not callable(function):
        raise InputError(f"{module_name!r} has no function {attribute!r}")
    return function  # type: ignore[no-any-return]
