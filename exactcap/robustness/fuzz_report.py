"""What a fuzzing run found: counts, shrunk counterexamples, text, JSON and saved files.

A :class:`FuzzReport` is true when nothing was found and the run was conclusive (most
drawn polygons were compared, not skipped); with ``allow_rounding`` disagreements within
rounding do not make it false. Each :class:`Finding` is one category (``decisive``,
``within rounding``, ``error``, ``malformed``, ``deadline``) with its shrunk polygon.

Counterexamples are written as exactcap polygon files that reproduce exactly: with the
default oracle the coordinates are the exact decimal values of the doubles the function
received (JSON numbers: a float reader gets the very doubles back, exactcap's exact reader
their exact values), so ``exactcap analyse`` and ``exactcap check`` on the file see what
the fuzzer saw; with ``oracle="exact-input"`` they are the exact input itself. The
conversion is named in the file's ``"name"``. O(size of the report) throughout.
"""

from __future__ import annotations

import json
import math
from dataclasses import dataclass, field
from decimal import Decimal
from fractions import Fraction
from pathlib import Path
from typing import Any

from exactcap._version import __version__
from exactcap.arithmetic.rationals import format_rational
from exactcap.errors import OutputError
from exactcap.files import write_atomically
from exactcap.robustness.fuzz_compare import CompareOptions, Comparison

__all__ = ["Finding", "FuzzReport", "double_text", "exact_number_text", "polygon_file_text"]

_HEADS = {
    "decisive": "Decisive disagreement",
    "within rounding": "Disagreement within rounding",
    "error": "The function raised an exception",
    "malformed": "The function returned malformed output",
    "deadline": "The function missed its deadline",
}
_FILES = {
    "decisive": "decisive.json",
    "within rounding": "within-rounding.json",
    "error": "error.json",
    "malformed": "malformed.json",
    "deadline": "deadline.json",
}


def double_text(value: float) -> str:
    """A double's exact decimal value as a JSON number (``0.1000000000000000055511...``;
    integral values and ``-0.0`` keep a decimal point, so float readers get a float)."""
    text = str(Decimal(value))
    return text if "E" in text or "." in text else f"{text}.0"


def exact_number_text(value: Fraction) -> str:
    """A JSON literal of ``value`` exactly: a decimal number when it terminates, else the
    string ``"p/q"``."""
    denominator = value.denominator
    twos = (denominator & -denominator).bit_length() - 1
    rest = denominator >> twos
    fives = 0
    while rest % 5 == 0:
        rest //= 5
        fives += 1
    if rest != 1:
        return json.dumps(format_rational(value))
    digits = max(twos, fives)
    return str(Decimal(value.numerator * 10**digits // denominator).scaleb(-digits))


def polygon_file_text(name: str, pairs: list[tuple[str, str]]) -> str:
    """An exactcap polygon file whose coordinates are the given JSON literals."""
    listed = ", ".join(f"[{x}, {y}]" for x, y in pairs)
    return f'{{"name": {json.dumps(name)}, "vertices": [{listed}]}}\n'


@dataclass(frozen=True)
class Finding:
    """One shrunk counterexample and how it was found.

    ``examples`` counts the polygons the function ran on up to the first one of this
    category (that one included); ``seconds_to_first`` is the time to it, and
    ``shrink_seconds`` the time spent shrinking. ``shrunk`` is False when shrinking could
    not reproduce it and the first polygon is reported as it was drawn.
    """

    category: str
    comparison: Comparison
    examples: int
    seconds_to_first: float
    shrink_seconds: float
    shrunk: bool = True

    @property
    def file_name(self) -> str:
        return _FILES[self.category]

    def polygon_file(self) -> str:
        """The counterexample as an exactcap polygon file (see the module docstring)."""
        comparison = self.comparison
        if comparison.options.oracle == "doubles":
            pairs = [(double_text(x), double_text(y)) for x, y in comparison.doubles]
            conversion = "the exact decimal values of the doubles the function received"
        else:
            pairs = [(exact_number_text(x), exact_number_text(y)) for x, y in comparison.vertices]
            conversion = "the exact input; the function received its nearest doubles"
        return polygon_file_text(f"exactcap fuzz, {self.category}: {conversion}", pairs)

    def text(self) -> str:
        comparison = self.comparison
        head = _HEADS[self.category]
        shrunk = "shrunk" if self.shrunk else "as drawn (shrinking did not reproduce it)"
        lines = [
            f"{head} after {self.examples} examples (found in {self.seconds_to_first:.2f} s; "
            f"shrinking took {self.shrink_seconds:.2f} s); polygon {shrunk}, "
            f"{len(comparison.doubles)} vertices (exact side: {_side(comparison.options)}):",
            "  vertices as the function received them (Python floats): "
            + "[" + ", ".join(f"[{x!r}, {y!r}]" for x, y in comparison.doubles) + "]",
            "  polygon file (exact; exactcap analyse and check read it as the fuzzer saw it): "
            + self.polygon_file().rstrip(),
        ]  # fmt: skip
        if comparison.status == "disagree":
            lines += [f"  {d}" for d in comparison.disagreements]
        else:
            lines.append(f"  {comparison.problem}")
        return "\n".join(lines)

    def document(self) -> dict[str, Any]:
        comparison = self.comparison
        return {
            "category": self.category,
            "examples": self.examples,
            "seconds_to_first": self.seconds_to_first,
            "shrink_seconds": self.shrink_seconds,
            "shrunk": self.shrunk,
            "polygon_file": self.file_name,
            "doubles_hex": [[x.hex(), y.hex()] for x, y in comparison.doubles],
            "exact_input": [
                [format_rational(x), format_rational(y)] for x, y in comparison.vertices
            ],
            "problem": comparison.problem,
            "disagreements": [d.document() for d in comparison.disagreements],
        }


def _side(options: CompareOptions) -> str:
    side = "the doubles it received" if options.oracle == "doubles" else "the exact input"
    if options.radius:
        side += f"; disc radius {format_rational(options.radius)}"
    return side


@dataclass(frozen=True)
class FuzzReport:
    """The outcome of a fuzzing run (see the module docstring).

    ``examples`` counts the polygons the function ran on (up to the first decisive or
    failing one, when one was found); ``skipped`` counts, by reason, the polygons that
    could not be compared; ``rounding_examples`` those with disagreements within rounding
    only. ``seconds`` is the whole run, shrinking included.
    """

    examples: int
    skipped: dict[str, int]
    skip_samples: dict[str, str]
    rounding_examples: int
    findings: tuple[Finding, ...]
    seconds: float
    options: CompareOptions
    seed: int | None
    allow_rounding: bool = False
    saved: tuple[Path, ...] = field(default=())

    @property
    def skipped_total(self) -> int:
        return sum(self.skipped.values())

    @property
    def inconclusive(self) -> bool:
        """Whether most drawn polygons were skipped (or none was compared)."""
        return self.examples == 0 or self.skipped_total > self.examples

    @property
    def failures(self) -> tuple[Finding, ...]:
        """The findings that make the report false."""
        return tuple(
            f
            for f in self.findings
            if not (self.allow_rounding and f.category == "within rounding")
        )

    def __bool__(self) -> bool:
        return not self.inconclusive and not self.failures

    @property
    def found(self) -> bool:
        """Whether anything was found (a disagreement of either kind, or a failure)."""
        return bool(self.findings)

    @property
    def first(self) -> Finding | None:
        return self.findings[0] if self.findings else None

    @property
    def counterexample(self) -> list[tuple[Fraction, Fraction]] | None:
        """The first finding's polygon: the exact input (the doubles' values by default)."""
        return None if self.first is None else list(self.first.comparison.vertices)

    @property
    def doubles(self) -> list[tuple[float, float]] | None:
        return None if self.first is None else list(self.first.comparison.doubles)

    @property
    def disagreements(self) -> tuple[Any, ...]:
        return () if self.first is None else self.first.comparison.disagreements

    @property
    def seconds_to_first(self) -> float | None:
        return None if self.first is None else self.first.seconds_to_first

    @property
    def oracle(self) -> str:
        return self.options.oracle

    def counts(self) -> str:
        """``"200 examples (seed 0; 3 skipped: 3 not simple once rounded to doubles)"``."""
        skipped = "nothing skipped"
        if self.skipped:
            reasons = ", ".join(f"{n} {reason}" for reason, n in sorted(self.skipped.items()))
            skipped = f"{self.skipped_total} skipped: {reasons}"
        seed = "no seed" if self.seed is None else f"seed {self.seed}"
        return f"{self.examples} examples ({seed}; {skipped})"

    def __str__(self) -> str:
        lines = []
        if self.inconclusive:
            drawn = self.examples + self.skipped_total
            sample = next(iter(self.skip_samples.values()), "no polygon was drawn")
            lines.append(
                f"INCONCLUSIVE: {self.skipped_total} of {drawn} drawn polygons were skipped and "
                f"only {self.examples} compared, so the run tests almost nothing; for example, "
                f"{sample}."
            )
        if not self.findings:
            lines.append(f"No disagreement in {self.counts()}, {self.seconds:.1f} s.")
            return "\n".join(lines)
        stopped = any(f.category != "within rounding" for f in self.findings)
        end = (
            "stopped at the first decisive disagreement or failure"
            if stopped
            else "no decisive disagreement and no failure of the function"
        )
        lines.append(
            f"Fuzzed {self.counts()} in {self.seconds:.1f} s, shrinking included: {end}; "
            f"disagreements within rounding in {self.rounding_examples} of them."
        )
        lines += [f.text() for f in self.findings]
        if self.saved:
            lines.append("saved: " + ", ".join(str(p) for p in self.saved))
        return "\n".join(lines)

    def document(self) -> dict[str, Any]:
        """The report as JSON values."""
        options = self.options
        return {
            "exactcap": __version__,
            "ok": bool(self),
            "inconclusive": self.inconclusive,
            "options": {
                "oracle": options.oracle,
                "types": sorted(options.types),
                "kinds": sorted(k.value for k in options.kinds),
                "radius": format_rational(options.radius),
                "deadline": options.deadline,
                "seed": self.seed,
                "allow_rounding": self.allow_rounding,
            },
            "counts": {
                "examples": self.examples,
                "skipped": dict(sorted(self.skipped.items())),
                "rounding_examples": self.rounding_examples,
            },
            "seconds": self.seconds if math.isfinite(self.seconds) else None,
            "findings": [f.document() for f in self.findings],
        }

    def save(self, directory: str | Path) -> tuple[Path, ...]:
        """Write each finding's polygon file and ``report.json`` into ``directory``, each
        atomically (:func:`exactcap.files.write_atomically`)."""
        folder = Path(directory)
        try:
            folder.mkdir(parents=True, exist_ok=True)
        except OSError as error:
            raise OutputError(f"{folder}: cannot write: {error.strerror or error}") from None
        written = []
        for finding in self.findings:
            path = folder / finding.file_name
            write_atomically(path, finding.polygon_file())
            written.append(path)
        report = folder / "report.json"
        write_atomically(report, json.dumps(self.document(), indent=2, allow_nan=False) + "\n")
        return (*written, report)
