"""Fuzz your own float grasp code against the exact core, with shrunk counterexamples.

Your function takes the polygon as the doubles a float program would read (and, for disc
fingers, the radius as a double) and returns the grasps it finds (format:
:mod:`~exactcap.robustness.fuzz_format`)::

    def my_grasps(vertices: list[tuple[float, float]]) -> list[dict]:
        return [
            {"type": 1, "features": [{"vertex": 2}, {"vertex": 7}]},
            {"type": 2, "kind": "squeezing", "features": [{"vertex": 3}, {"edge": 5}]},
        ]

Only the types and kinds you say you compute are compared (``types=(1, 2)`` and
``kinds=("squeezing",)`` by default: the immobilizing squeezing grasps; ``kinds="both"``).

- :func:`fuzz` draws polygons from a hypothesis strategy (default: random and
  near-degenerate families, :mod:`exactcap.strategies`) and returns a :class:`FuzzReport`,
  true when nothing was found; :func:`assert_agrees` raises ``AssertionError`` with the
  shrunk counterexample instead (for pytest);
- :func:`compare` checks one polygon, for use inside your own ``@given`` test.

Each disagreement is *decisive* (the float decision behind it is beyond its error bound:
a logic bug) or *within rounding* (a near-tie no float code can be trusted to decide),
with that decision's float value, bound and exact value; the search counts both and goes
on until a decisive one or a failure of the function (an exception, malformed output, a
missed deadline), each reported with its shrunk polygon. The exact side analyses the very
doubles your function received (``oracle="doubles"``), so every reported disagreement is
your arithmetic's, not input rounding's; ``oracle="exact-input"`` analyses the exact
polygon instead, as ``exactcap check`` does. Hypothesis settings come from ``settings=``
or the loaded profile (example count, database, phases); ``deadline`` applies to your
function's own time. Runs are reproducible from ``seed``
(:mod:`~exactcap.robustness.fuzz_search`), and saved counterexamples replay exactly.
"""

from __future__ import annotations

import hashlib
import importlib
import sys
from collections.abc import Callable, Iterable
from dataclasses import replace
from datetime import timedelta
from fractions import Fraction
from pathlib import Path
from typing import Any

try:
    from hypothesis import Phase
    from hypothesis import settings as Settings  # noqa: N812 - the class, not the decorator
    from hypothesis import strategies as st
except ImportError as error:  # pragma: no cover - exercised only without hypothesis
    raise ImportError("exactcap.fuzz needs hypothesis: pip install '.[fuzz]'") from error

from exactcap.discs.grasps import analyse_disc
from exactcap.errors import InputError
from exactcap.geometry.polygon import Polygon
from exactcap.grasps.analysis import analyse
from exactcap.grasps.equilibrium import GraspKind
from exactcap.grasps.model import EdgeFeature
from exactcap.inputs.polygon_files import load_polygon
from exactcap.robustness import strategies
from exactcap.robustness.float_twin import float_analyse
from exactcap.robustness.fuzz_compare import CompareOptions, Comparison, compare, compare_with
from exactcap.robustness.fuzz_discs import disc_keys
from exactcap.robustness.fuzz_evidence import Disagreement, Evidence
from exactcap.robustness.fuzz_format import Key, MalformedOutputError
from exactcap.robustness.fuzz_report import Finding, FuzzReport
from exactcap.robustness.fuzz_search import refuse_nested_given, search

__all__ = [
    "FAMILIES",
    "Comparison",
    "Disagreement",
    "Evidence",
    "Finding",
    "FuzzReport",
    "MalformedOutputError",
    "assert_agrees",
    "compare",
    "exact_function",
    "fuzz",
    "load_function",
    "replay",
    "twin_function",
]

FloatVertices = list[tuple[float, float]]
GraspFunction = Callable[..., Iterable[Any]]
Strategy = st.SearchStrategy[Any]


def _random_family() -> Strategy:
    return st.one_of(
        strategies.star_polygons(max_vertices=12),
        strategies.simple_polygons(),
        strategies.notched_rectangles(),
        strategies.staircase_polygons(),
    )


#: Named polygon families for :func:`fuzz` and ``exactcap fuzz --family``; every one can
#: produce a grasp-list disagreement, and every one draws clockwise polygons half the time.
FAMILIES: dict[str, Callable[[], Strategy]] = {
    "random": _random_family,
    "near-degenerate": strategies.near_degenerate_polygons,
    "star": strategies.star_polygons,
    "simple": strategies.simple_polygons,
    "staircase": strategies.staircase_polygons,
    "notched": strategies.notched_rectangles,
    "notched-decimal": lambda: strategies.notched_rectangles(decimal_places=(1, 3)),
    "cone-ray": strategies.cone_ray_polygons,
    "feet-at-edge-ends": strategies.feet_at_edge_ends,
    "collinear-decimal": strategies.collinear_decimal_polygons,
    "scaled": strategies.scaled_polygons,
    "all": lambda: st.one_of(_random_family(), strategies.near_degenerate_polygons()),
}


def fuzz(
    function: GraspFunction,
    *,
    polygons: Strategy | None = None,
    max_examples: int | None = None,
    settings: Settings | None = None,
    oracle: str = "doubles",
    types: Iterable[int] = (1, 2),
    kinds: Iterable[str | GraspKind] | str = ("squeezing",),
    radius: object = 0,
    seed: int | None = 0,
    allow_rounding: bool = False,
    save: str | Path | None = None,
) -> FuzzReport:
    """Search for polygons on which ``function`` and the exact core disagree.

    Returns a :class:`FuzzReport`: true when nothing was found (with ``allow_rounding``,
    when nothing decisive was), false too when most drawn polygons had to be skipped.
    ``max_examples`` (default: from ``settings``, else the loaded hypothesis profile)
    counts compared polygons. ``radius > 0`` fuzzes disc fingers: the function is called
    as ``function(vertices, radius)``. An int ``seed`` pins the run, and then (as with
    hypothesis's ``@seed``) the example database is not used; ``seed=None`` leaves the
    randomness to hypothesis (or ``derandomize``) and replays the database's earlier
    counterexamples first. ``save``
    writes the counterexamples and ``report.json`` there. Arguments are checked before
    anything runs (``TypeError``/``ValueError``); ``RuntimeError`` inside ``@given``.
    """
    if not callable(function):
        raise TypeError(f"function must be callable, not {type(function).__name__}")
    if polygons is not None and not isinstance(polygons, st.SearchStrategy):
        raise TypeError(f"polygons must be a hypothesis strategy, not {type(polygons).__name__}")
    if max_examples is not None and (
        isinstance(max_examples, bool) or not isinstance(max_examples, int) or max_examples < 1
    ):
        raise ValueError(f"max_examples must be a positive int, got {max_examples!r}")
    if settings is not None and not isinstance(settings, Settings):
        raise TypeError(f"settings must be hypothesis.settings, not {type(settings).__name__}")
    if seed is not None and (isinstance(seed, bool) or not isinstance(seed, int)):
        raise TypeError(f"seed must be an int or None, not {seed!r}")
    parent = settings if settings is not None else Settings()  # the loaded profile
    options = CompareOptions.build(
        radius=radius, oracle=oracle, types=types, kinds=kinds, deadline=_seconds(parent.deadline)
    )
    refuse_nested_given()
    # The explain phase traces every call once a target is found (a few times slower) for
    # a report find() never prints; the deadline is applied to the function alone.
    run_settings = Settings(
        parent,
        max_examples=max_examples or parent.max_examples,
        deadline=None,
        phases=[phase for phase in parent.phases if phase != Phase.explain],
    )
    source = polygons if polygons is not None else FAMILIES["all"]()
    result = search(
        lambda vertices: compare_with(function, vertices, options),
        source,
        run_settings,
        seed,
        _database_key(function, source, options),
    )
    report = FuzzReport(
        result.examples,
        result.skipped,
        result.skip_samples,
        result.rounding_examples,
        result.findings,
        result.seconds,
        options,
        seed,
        allow_rounding,
    )
    if save is not None:
        report = replace(report, saved=report.save(save))
    return report


def assert_agrees(function: GraspFunction, **arguments: Any) -> FuzzReport:
    """:func:`fuzz`, raising ``AssertionError`` with the report when it is false."""
    report = fuzz(function, **arguments)
    if not report:
        raise AssertionError(str(report))
    return report


def replay(function: GraspFunction, path: str | Path, **options: Any) -> Comparison:
    """Compare ``function`` on a saved counterexample file again (options as for
    :func:`compare`; use those of the run that saved it). Bad files raise ``InputError``."""
    polygon = load_polygon(path)
    return compare(function, list(polygon.vertices), **options)


def _seconds(deadline: timedelta | int | float | None) -> float | None:
    if deadline is None:
        return None
    if isinstance(deadline, timedelta):
        return deadline.total_seconds()
    return float(deadline) / 1000  # hypothesis takes a bare number as milliseconds


def _database_key(function: GraspFunction, polygons: Strategy, options: CompareOptions) -> bytes:
    """A key naming the function, the strategy and the options, for the example database."""
    name = f"{getattr(function, '__module__', '?')}.{getattr(function, '__qualname__', '?')}"
    described = "|".join(
        [
            name,
            repr(polygons),
            options.oracle,
            ",".join(map(str, sorted(options.types))),
            ",".join(sorted(k.value for k in options.kinds)),
            str(options.radius),
        ]
    )
    return hashlib.sha256(b"exactcap fuzz|" + described.encode()).digest()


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


def _format_keys(found: dict[Key, int]) -> list[dict[str, Any]]:
    def feature(name: tuple[str, Any]) -> dict[str, Any]:
        kind, payload = name
        return {"corner": [feature(p) for p in payload]} if kind == "corner" else {kind: payload}

    return [
        {"type": t, "kind": kind.value, "features": [feature(f) for f in sorted(names, key=repr)]}
        for (kind, names), t in found.items()
    ]


def twin_function(eps: float = 0.0) -> GraspFunction:
    """exactcap's float twins in the harness's format: a float implementation to fuzz.

    ``f(vertices)`` is the point-finger twin (tolerance ``eps``); ``f(vertices, radius)``
    the disc twin (the same algorithm in float64, :mod:`exactcap.robustness.disc_checker`).
    """

    def grasps(vertices: FloatVertices, radius: float = 0.0) -> list[dict[str, Any]]:
        if radius:
            from exactcap.robustness.disc_checker import run_disc_twin

            runs = run_disc_twin(Polygon.from_floats(vertices), Fraction(radius))
            if runs.twin is None:
                raise ArithmeticError(runs.failure)
            return _format_keys(disc_keys(runs.twin))
        return _format(float_analyse(vertices, eps=eps, include_stretching="all").grasps)

    return grasps


def exact_function() -> GraspFunction:
    """The exact core on the doubles it is given (finds nothing against ``oracle="doubles"``)."""

    def grasps(vertices: FloatVertices, radius: float = 0.0) -> list[dict[str, Any]]:
        polygon = Polygon.from_floats(vertices)
        if radius:
            return _format_keys(disc_keys(analyse_disc(polygon, Fraction(radius))))
        return _format(analyse(polygon, include_stretching="all").grasps)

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
