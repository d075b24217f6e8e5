"""The hypothesis search behind :func:`exactcap.fuzz.fuzz`: count, classify, shrink, reproduce.

Phase 1 draws polygons and compares each (:func:`~exactcap.robustness.fuzz_compare.compare_with`).
Skipped polygons are rejected (``hypothesis.reject``: they do not use up the example
budget, and are counted by reason). Disagreements within rounding are counted and the
first one remembered, and the search goes on: it stops, and hypothesis shrinks, only at a
*target*: a decisive disagreement or a failure of the function (an exception, malformed
output, a missed deadline). While shrinking, a polygon counts only if it keeps the
target's signature (the category, and an exception's type). Phase 2, when a disagreement
within rounding was seen, repeats the search from the same seed for that category and
shrinks it too (if it cannot be found again, the first one is reported as drawn; without
a seed the second search is a fresh random one, and may shrink another such polygon).

Reproducibility: a run is pinned by its seed, the strategy, the settings and the versions
of exactcap and hypothesis; as with hypothesis's ``@seed``, a seeded run does not use the
example database. Without a seed, hypothesis's own randomness (or ``derandomize``) and
the settings' database apply: earlier counterexamples, saved under a key naming the
function, the strategy and the options, are replayed first. In both cases hypothesis
also draws, now and then, integer and float constants it finds in the source of every
loaded module that is not installed in site-packages (the user's scripts, an editable
install); that pool depends on which modules a process happened to import, so two scripts
making the same call drew different polygons. The search runs with that pool empty
(:func:`without_local_constants`).

Cost: one comparison per example, plus shrinking (typically a few hundred comparisons).
"""

from __future__ import annotations

import hashlib
import time
from collections import Counter
from collections.abc import Callable, Iterator
from contextlib import contextmanager
from dataclasses import dataclass, field
from random import Random
from typing import Any

from hypothesis import HealthCheck, currently_in_test_context, find, reject, settings
from hypothesis import strategies as st
from hypothesis.errors import NoSuchExample, Unsatisfiable

from exactcap.robustness.fuzz_compare import Comparison
from exactcap.robustness.fuzz_report import Finding

__all__ = ["SearchResult", "refuse_nested_given", "search", "without_local_constants"]

#: Categories that end the search (everything but agreement, skips and rounding).
TARGETS = ("decisive", "error", "malformed", "deadline")


@contextmanager
def without_local_constants() -> Iterator[None]:
    """Run hypothesis with an empty pool of constants from local source (module docstring).

    Hypothesis keeps the pool in a private module; when that is not where this version
    keeps it, nothing is changed. Not thread-safe: other hypothesis runs in other threads
    see the empty pool meanwhile.
    """
    try:
        from hypothesis.internal.conjecture import providers
        from hypothesis.internal.constants_ast import Constants
    except ImportError:  # pragma: no cover - another hypothesis layout
        yield
        return
    original = getattr(providers, "_get_local_constants", None)
    cache = getattr(getattr(providers, "CONSTANTS_CACHE", None), "cache", None)
    if original is None or cache is None:  # pragma: no cover - another hypothesis layout
        yield
        return
    empty = Constants()
    setattr(providers, "_get_local_constants", lambda: empty)  # noqa: B010
    cache.clear()  # permitted constants are cached per draw kind: computed from the old pool
    try:
        yield
    finally:
        setattr(providers, "_get_local_constants", original)  # noqa: B010
        cache.clear()


def refuse_nested_given() -> None:
    """Refuse to start a search inside a hypothesis test (unless nesting is allowed there)."""
    if not currently_in_test_context():
        return
    if HealthCheck.nested_given in settings().suppress_health_check:
        return
    raise RuntimeError(
        "fuzz() runs a hypothesis search of its own and cannot run inside @given: call "
        "exactcap.fuzz.compare(function, polygon) on the polygon your test drew instead "
        "(or suppress HealthCheck.nested_given on the outer test)"
    )


@dataclass
class _Tally:
    """What phase 1 saw before its target (or to the end)."""

    examples: int = 0
    skipped: Counter[str] = field(default_factory=Counter)
    skip_samples: dict[str, str] = field(default_factory=dict)
    rounding: int = 0
    first_rounding: tuple[Comparison, int, float] | None = None
    target: tuple[tuple[str, ...], int, float] | None = None

    def count(self, comparison: Comparison, elapsed: float) -> None:
        if comparison.status == "skipped":
            assert comparison.problem is not None
            reason = _skip_class(comparison.problem)
            self.skipped[reason] += 1
            self.skip_samples.setdefault(reason, comparison.problem)
            return
        self.examples += 1
        if comparison.category == "within rounding":
            self.rounding += 1
            if self.first_rounding is None:
                self.first_rounding = (comparison, self.examples, elapsed)


def _skip_class(problem: str) -> str:
    if problem.startswith("not a simple polygon once rounded"):
        return "not simple once rounded to doubles"
    if problem.startswith("not a simple polygon"):
        return "not a simple polygon"
    if "not a finite double" in problem:
        return "not finite doubles"
    if "beyond the double range" in problem:
        return "beyond the double range"
    return "refused by the exact analysis"


def _random(seed: int | None) -> Random | None:
    """A seeded generator (hypothesis then leaves the database alone), or hypothesis's own."""
    return None if seed is None else Random(seed)


@dataclass(frozen=True)
class SearchResult:
    """Phase 1's counts and the findings of both phases (targets first)."""

    examples: int
    skipped: dict[str, int]
    skip_samples: dict[str, str]
    rounding_examples: int
    findings: tuple[Finding, ...]
    seconds: float


def search(
    compare_one: Callable[[Any], Comparison],
    polygons: st.SearchStrategy[Any],
    run_settings: settings,
    seed: int | None,
    key: bytes,
) -> SearchResult:
    """Run both phases (see the module docstring) and return what they found."""
    start = time.perf_counter()
    tally = _Tally()
    findings: list[Finding] = []
    with without_local_constants():
        target = _phase_one(compare_one, polygons, run_settings, seed, key, tally, start)
        if target is not None:
            findings.append(target)
        if tally.first_rounding is not None:
            findings.append(_phase_two(compare_one, polygons, run_settings, seed, key, tally))
    return SearchResult(
        tally.examples,
        dict(tally.skipped),
        tally.skip_samples,
        tally.rounding,
        tuple(findings),
        time.perf_counter() - start,
    )


def _phase_one(
    compare_one: Callable[[Any], Comparison],
    polygons: st.SearchStrategy[Any],
    run_settings: settings,
    seed: int | None,
    key: bytes,
    tally: _Tally,
    start: float,
) -> Finding | None:
    last: list[Comparison] = []

    def condition(vertices: Any) -> bool:
        comparison = compare_one(vertices)
        if tally.target is None:
            tally.count(comparison, time.perf_counter() - start)
            if comparison.status == "skipped":
                reject()
            if comparison.category not in TARGETS:
                return False
            tally.target = (comparison.signature, tally.examples, time.perf_counter() - start)
        elif comparison.status == "skipped":
            reject()
        if comparison.signature != tally.target[0]:
            return False
        last[:] = [comparison]
        return True

    try:
        find(polygons, condition, settings=run_settings, random=_random(seed), database_key=key)
    except (NoSuchExample, Unsatisfiable):
        return None
    assert tally.target is not None and last
    signature, examples, found_at = tally.target
    shrink = time.perf_counter() - start - found_at
    return Finding(signature[0], last[0], examples, found_at, shrink)


def _phase_two(
    compare_one: Callable[[Any], Comparison],
    polygons: st.SearchStrategy[Any],
    run_settings: settings,
    seed: int | None,
    key: bytes,
    tally: _Tally,
) -> Finding:
    assert tally.first_rounding is not None
    first, examples, found_at = tally.first_rounding
    start = time.perf_counter()
    last: list[Comparison] = []

    def condition(vertices: Any) -> bool:
        comparison = compare_one(vertices)
        if comparison.status == "skipped":
            reject()
        if comparison.category != "within rounding":
            return False
        last[:] = [comparison]
        return True

    rounding_key = hashlib.sha256(key + b"\0within rounding").digest()
    try:
        find(
            polygons, condition, settings=run_settings, random=_random(seed),
            database_key=rounding_key,
        )  # fmt: skip
    except (NoSuchExample, Unsatisfiable):
        return Finding("within rounding", first, examples, found_at, 0.0, shrunk=False)
    return Finding("within rounding", last[0], examples, found_at, time.perf_counter() - start)
