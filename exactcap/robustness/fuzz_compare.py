"""One polygon: run the user's float grasp function and the exact core, and compare them.

:func:`compare` is the unit of the fuzzer and usable on its own, inside a user's own
hypothesis test. The polygon's coordinates may be floats (each double is taken as it is;
its exact value is the named conversion ``from_float(x, "binary")``) or exact numbers
(ints, ``Fraction``, ``Decimal``, strings: rounded to the nearest double for the
function). The exact side analyses the very doubles the function received
(``oracle="doubles"``) or the exact input (``oracle="exact-input"``).

Everything that goes wrong *in the function* is the function's finding, never an error
of exactcap: an exception (``status="error"``, with where it was raised), output that is
not a grasp list (``"malformed"``, e.g. ``None``), a call slower than ``deadline``
(``"deadline"``, confirmed by a second call). A polygon that is not valid where it must
be (not simple once rounded to doubles, a coordinate beyond the double range, a disc that
fits a gap exactly) is ``"skipped"`` with the reason, and the function is not called.

Cost: the exact analysis (O(n^2) candidates), the function, and for each disagreement an
O(1) judgement after an O(n) float ring (point fingers) or one run of the disc float twin.
"""

from __future__ import annotations

import dataclasses
import math
import numbers
import operator
import time
import traceback
from collections.abc import Callable, Iterable, Sequence
from dataclasses import dataclass
from fractions import Fraction
from pathlib import Path
from typing import Any, Literal, Protocol

from exactcap.arithmetic.radicals import nearest_float
from exactcap.arithmetic.rationals import format_rational, from_float, to_rational
from exactcap.errors import InputError
from exactcap.geometry.polygon import Polygon
from exactcap.grasps.equilibrium import GraspKind
from exactcap.grasps.model import GraspType
from exactcap.robustness.fuzz_discs import DiscOracle
from exactcap.robustness.fuzz_evidence import Disagreement, Judgement
from exactcap.robustness.fuzz_format import (
    Key,
    MalformedOutputError,
    features_of,
    key_sort,
    parse_grasps,
)
from exactcap.robustness.fuzz_point import PointOracle

__all__ = ["CompareOptions", "Comparison", "Status", "compare", "compare_with"]

Status = Literal["agree", "disagree", "error", "malformed", "deadline", "skipped"]
FloatVertices = list[tuple[float, float]]
Oracle = Literal["doubles", "exact-input"]
#: Frames in exactcap itself are not where the function failed.
_PACKAGE = str(Path(__file__).resolve().parent.parent)


class _Oracle(Protocol):
    disc: bool

    def grasps(self) -> dict[Key, int]: ...

    def judge(self, key: Key, exact_type: int | None, claimed_type: int | None) -> Judgement: ...


@dataclass(frozen=True)
class CompareOptions:
    """What to compare, checked once: build it with :meth:`build`."""

    oracle: Oracle
    types: frozenset[int]
    kinds: frozenset[GraspKind]
    radius: Fraction
    radius_double: float
    deadline: float | None

    @classmethod
    def build(
        cls,
        *,
        radius: object = 0,
        oracle: str = "doubles",
        types: Iterable[int] = (1, 2),
        kinds: Iterable[str | GraspKind] = ("squeezing",),
        deadline: float | None = None,
    ) -> CompareOptions:
        """Validated options; ``ValueError`` or ``TypeError`` names a bad argument.

        ``radius`` is an exact rational or a float (taken as that double); 0 means point
        fingers. ``kinds`` may be ``"both"``. ``deadline`` is in seconds (None: none).
        """
        if oracle not in ("doubles", "exact-input"):
            raise ValueError(f"oracle must be 'doubles' or 'exact-input', not {oracle!r}")
        types = (types,) if isinstance(types, int) else tuple(types)
        if any(isinstance(t, bool) or not hasattr(t, "__index__") for t in types):
            raise TypeError(f"types must be integers 1..6, not {types!r}")
        wanted_types = frozenset(operator.index(t) for t in types)
        if not wanted_types or not wanted_types <= {int(t) for t in GraspType}:
            raise ValueError(f"types must be among 1..6, got {sorted(wanted_types)}")
        if isinstance(kinds, str | GraspKind):
            kinds = (kinds,)
        names = [k.value if isinstance(k, GraspKind) else k for k in kinds]
        if "both" in names:
            names = [n for n in names if n != "both"] + ["squeezing", "stretching"]
        if not names or not set(names) <= {"squeezing", "stretching"}:
            raise ValueError(f"kinds are 'squeezing', 'stretching' or 'both', not {names}")
        exact_radius = from_float(radius) if isinstance(radius, float) else to_rational(radius)
        double = nearest_float(exact_radius)
        if exact_radius < 0 or not math.isfinite(double) or (exact_radius and not double):
            raise ValueError(f"radius must be 0 or a positive double-sized number, not {radius!r}")
        if oracle == "doubles":
            exact_radius = Fraction(double)
        if deadline is not None and not (isinstance(deadline, int | float) and deadline > 0):
            raise ValueError(f"deadline must be a positive number of seconds, not {deadline!r}")
        return cls(
            oracle,  # type: ignore[arg-type]
            wanted_types,
            frozenset(GraspKind(n) for n in names),
            exact_radius,
            double,
            None if deadline is None else float(deadline),
        )


@dataclass(frozen=True)
class Comparison:
    """The outcome on one polygon; true when the function agrees with the exact core.

    ``vertices`` is the exact input, ``doubles`` what the function received; ``problem``
    says what went wrong for ``error``, ``malformed``, ``deadline`` and ``skipped``;
    ``seconds`` is the function's own time.
    """

    vertices: tuple[tuple[Fraction, Fraction], ...]
    doubles: tuple[tuple[float, float], ...]
    options: CompareOptions
    status: Status
    disagreements: tuple[Disagreement, ...] = ()
    problem: str | None = None
    seconds: float = 0.0

    def __bool__(self) -> bool:
        return self.status == "agree"

    @property
    def decisive(self) -> tuple[Disagreement, ...]:
        return tuple(d for d in self.disagreements if d.decisive)

    @property
    def within_rounding(self) -> tuple[Disagreement, ...]:
        return tuple(d for d in self.disagreements if not d.decisive)

    @property
    def category(self) -> str:
        """``agree``, ``skipped``, ``error``, ``malformed``, ``deadline``, ``decisive`` (some
        disagreement is) or ``within rounding`` (all are)."""
        if self.status != "disagree":
            return self.status
        return "decisive" if self.decisive else "within rounding"

    @property
    def signature(self) -> tuple[str, ...]:
        """What a shrunk example must keep: the category, and an exception's type."""
        if self.status == "error" and self.problem is not None:
            return (self.category, self.problem.split(":", 1)[0])
        return (self.category,)

    def summary(self) -> str:
        """One line: the category and the first disagreement or problem."""
        if self.status == "agree":
            return f"agrees with the exact core ({len(self.vertices)} vertices)"
        if self.status != "disagree":
            return f"{self.status}: {self.problem}"
        first = (self.decisive or self.disagreements)[0]
        more = len(self.disagreements) - 1
        return f"{self.category}: {first}" + (f" (and {more} more)" if more else "")

    def __str__(self) -> str:
        if self.status != "disagree":
            return self.summary()
        return "\n".join(str(d) for d in self.disagreements)

    def __repr__(self) -> str:
        return f"<Comparison {self.summary()}>"


def compare(
    function: Callable[..., Any],
    polygon: Polygon | Sequence[Sequence[object]],
    *,
    radius: object = 0,
    oracle: str = "doubles",
    types: Iterable[int] = (1, 2),
    kinds: Iterable[str | GraspKind] = ("squeezing",),
    deadline: float | None = None,
) -> Comparison:
    """Compare ``function`` with the exact core on one polygon (see the module docstring).

    ``function(vertices)`` (or ``function(vertices, radius)`` for disc fingers) gets a list
    of ``(x, y)`` floats and returns a grasp list (:mod:`~exactcap.robustness.fuzz_format`).
    Returns a :class:`Comparison`, true when they agree; usable inside ``@given``.
    """
    options = CompareOptions.build(
        radius=radius, oracle=oracle, types=types, kinds=kinds, deadline=deadline
    )
    return compare_with(function, polygon, options)


def compare_with(
    function: Callable[..., Any],
    polygon: Polygon | Sequence[Sequence[object]],
    options: CompareOptions,
) -> Comparison:
    """:func:`compare` with options already built (the fuzzer's inner loop)."""
    exact, doubles, skip = _inputs(polygon)
    base = Comparison(tuple(exact), tuple(doubles), options, "skipped", problem=skip)
    if skip is not None:
        return base
    try:
        exact_polygon = (
            Polygon.from_floats(doubles) if options.oracle == "doubles" else (Polygon(exact))
        )
    except InputError as error:
        where = "once rounded to doubles" if options.oracle == "doubles" else "as given"
        return _with(base, problem=f"not a simple polygon {where}: {error}")
    oracle: _Oracle
    try:
        if options.radius:
            oracle = DiscOracle(exact_polygon, options.radius)
        else:
            oracle = PointOracle(exact_polygon, doubles)
        exact_grasps = oracle.grasps()
    except InputError as error:  # a disc that fits a gap exactly
        return _with(base, problem=f"the exact analysis refuses it: {error}")
    arguments: tuple[Any, ...] = ([tuple(p) for p in doubles],)
    if options.radius:
        arguments += (options.radius_double,)
    status, value, seconds = _call(function, arguments, options.deadline)
    if status != "ok":
        return _with(base, status=status, problem=value, seconds=seconds)
    try:
        claimed = parse_grasps(value, len(doubles), disc=oracle.disc)
    except MalformedOutputError as error:
        return _with(
            base, status="malformed", problem=f"malformed output: {error}", seconds=seconds
        )
    found = _disagreements(exact_grasps, claimed, oracle, options)
    return _with(
        base, status="disagree" if found else "agree", disagreements=found, seconds=seconds
    )


def _with(base: Comparison, **changes: Any) -> Comparison:
    return dataclasses.replace(base, **changes)


def _disagreements(
    exact: dict[Key, int], claimed: dict[Key, int], oracle: _Oracle, options: CompareOptions
) -> tuple[Disagreement, ...]:
    found = []
    for key in sorted(set(exact) | set(claimed), key=key_sort):
        exact_type, claimed_type = exact.get(key), claimed.get(key)
        if key[0] not in options.kinds or exact_type == claimed_type:
            continue
        if exact_type not in options.types and claimed_type not in options.types:
            continue
        what: Literal["missing", "extra", "type"]
        what = "missing" if claimed_type is None else "extra" if exact_type is None else "type"
        found.append(
            Disagreement(
                what,
                key[0],
                features_of(key),
                exact_type,
                claimed_type,
                oracle.judge(key, exact_type, claimed_type),
            )
        )
    return tuple(found)


def _coordinate(value: object, where: str) -> tuple[Fraction | None, float, str | None]:
    """The exact value and the double of one input coordinate, or why it is skipped."""
    if isinstance(value, bool):
        raise TypeError(f"{where} is a boolean, not a coordinate")
    if isinstance(value, numbers.Real) and not isinstance(value, numbers.Rational):
        double = float(value)  # a float, or a narrower binary float: exactly representable
        if not math.isfinite(double):
            return None, double, f"{where} is {double!r}, not a finite double"
        return Fraction(double), double, None
    try:
        exact = to_rational(value)
    except InputError as error:
        raise TypeError(f"{where}: {error}") from None
    double = nearest_float(exact)
    if not math.isfinite(double):
        return exact, double, f"{where} = {format_rational(exact)[:40]} is beyond the double range"
    return exact, double, None


def _inputs(
    polygon: Polygon | Sequence[Sequence[object]],
) -> tuple[list[tuple[Fraction, Fraction]], FloatVertices, str | None]:
    """The exact vertices, the doubles, and a reason to skip (or None)."""
    raw = polygon.vertices if isinstance(polygon, Polygon) else polygon
    if isinstance(raw, str | bytes) or not isinstance(raw, Iterable):
        raise TypeError(f"a polygon is a list of (x, y) pairs, not {type(raw).__name__}")
    exact: list[tuple[Fraction, Fraction]] = []
    doubles: FloatVertices = []
    skip = None
    for index, vertex in enumerate(raw):
        if isinstance(vertex, str | bytes) or not isinstance(vertex, Sequence) or len(vertex) != 2:
            raise TypeError(f"vertex {index} must be an (x, y) pair, not {vertex!r}"[:200])
        (ex, dx, sx), (ey, dy, sy) = (
            _coordinate(c, f"vertex {index}: {axis}") for c, axis in zip(vertex, "xy", strict=True)
        )
        skip = skip or sx or sy
        exact.append((ex or Fraction(0), ey or Fraction(0)))
        doubles.append((dx, dy))
    return exact, doubles, skip


def _call(
    function: Callable[..., Any], arguments: tuple[Any, ...], deadline: float | None
) -> tuple[str, Any, float]:
    """``("ok", output, seconds)``, or a status and a one-line problem."""
    for attempt in (1, 2):
        start = time.perf_counter()
        try:
            output = function(*arguments)
        except Exception as error:  # the function's own failure is its finding
            seconds = time.perf_counter() - start
            return "error", _raised(error), seconds
        seconds = time.perf_counter() - start
        if deadline is None or seconds <= deadline:
            return "ok", output, seconds
        if attempt == 2:
            return (
                "deadline",
                f"the function took {seconds * 1000:.0f} ms, twice (deadline "
                f"{deadline * 1000:.0f} ms)",
                seconds,
            )
    raise AssertionError("unreachable")  # pragma: no cover


def _raised(error: Exception) -> str:
    """``"ZeroDivisionError: float division by zero (at user.py:12 in grasps)"``."""
    text = f"{type(error).__name__}: {error}".splitlines()[0][:300]
    frames = [
        frame
        for frame in traceback.extract_tb(error.__traceback__)
        if not str(Path(frame.filename).resolve()).startswith(_PACKAGE)
    ]
    if frames:
        last = frames[-1]
        text += f" (at {last.filename}:{last.lineno} in {last.name})"
    return text
