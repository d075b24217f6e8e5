"""One disagreement between a fuzzed function and the exact core, and the float decision behind it.

Every disagreement is classified:

- ``decisive``: the float decision that settles it is provably on the exact side (its
  value, computed in float64 on the same doubles the way exactcap's float twin computes
  it, is beyond its static error bound, or was computed without any rounding), so no
  rounding of that expression explains the function's answer: look for a logic bug;
- ``within rounding``: some decision it rests on is within its error bound, where no float
  code can be trusted to decide it (a near-tie, or input rounding).

:class:`Evidence` is that decision: its float value, its bound and its exact value (long
exact values are shortened in text; :meth:`Evidence.document` keeps them whole).
"""

from __future__ import annotations

import math
from collections.abc import Sequence
from dataclasses import dataclass
from typing import Any, Literal

from exactcap.grasps.equilibrium import GraspKind
from exactcap.robustness.fuzz_format import FeatureName, feature_text

__all__ = ["Disagreement", "Evidence", "Judgement", "Verdict", "short_exact", "tightest"]

Verdict = Literal["decisive", "within rounding"]
#: Longer exact values are written as their nearest double in text (whole in JSON).
SHORT_EXACT = 32


def short_exact(exact: str, nearest: float) -> str:
    """The exact value's text, or its nearest double and length when it is long."""
    if len(exact) <= SHORT_EXACT:
        return exact
    rounded = f"~{nearest:.6g}" if math.isfinite(nearest) else "beyond the double range"
    return f"{rounded} (exact value: {len(exact)} characters, in the JSON report)"


@dataclass(frozen=True, slots=True)
class Evidence:
    """The float decision a verdict rests on, as the float twin computes it on the doubles.

    ``required`` is the test the grasp needs (``"> 0"``, ``"< 0"``, ``"= 0"``, or ``""``
    when the code path, not one sign, decides); ``proven`` whether the float sign is
    provably the exact sign.
    """

    subject: str
    predicate: str
    required: str
    float_value: float
    bound: float
    exact: str
    exact_nearest: float
    proven: bool

    def __str__(self) -> str:
        needs = f" (needs {self.required})" if self.required else ""
        return (
            f"{self.subject}: {self.predicate}{needs}: float {self.float_value!r} "
            f"+- {self.bound:.3g}, exact {short_exact(self.exact, self.exact_nearest)}"
        )

    def document(self) -> dict[str, Any]:
        """The evidence as JSON values (floats finite or written as strings)."""
        return {
            "subject": self.subject,
            "predicate": self.predicate,
            "required": self.required,
            "float": _json_float(self.float_value),
            "bound": _json_float(self.bound),
            "exact": self.exact,
            "proven": self.proven,
        }


def _json_float(value: float) -> float | str:
    return value if math.isfinite(value) else repr(value)


@dataclass(frozen=True, slots=True)
class Judgement:
    """A verdict, the decision it rests on (None when no single one does) and why."""

    verdict: Verdict
    evidence: Evidence | None
    reason: str


def tightest(evidence: Sequence[Evidence]) -> Evidence:
    """The decision nearest to flipping: the least ``|float value| / bound``."""

    def margin(item: Evidence) -> float:
        if not math.isfinite(item.bound) or math.isnan(item.float_value):
            return 0.0
        if item.bound == 0:
            return 0.0 if item.float_value == 0 else math.inf
        return abs(item.float_value) / item.bound

    return min(evidence, key=margin)


@dataclass(frozen=True, slots=True)
class Disagreement:
    """One difference between the function and the exact core, classified.

    ``what`` is ``"missing"`` (exact finds it, the function does not), ``"extra"`` (the
    function reports a grasp the exact core does not) or ``"type"`` (both find the pair,
    with different types). ``features`` are in the harness's names (``("vertex", 2)``,
    ``("edge", 5)``, and for discs ``("arc", i)`` and ``("corner", (piece, piece))``).
    """

    what: Literal["missing", "extra", "type"]
    kind: GraspKind
    features: tuple[FeatureName, FeatureName]
    exact_type: int | None
    function_type: int | None
    judgement: Judgement

    @property
    def verdict(self) -> Verdict:
        return self.judgement.verdict

    @property
    def decisive(self) -> bool:
        return self.judgement.verdict == "decisive"

    @property
    def evidence(self) -> Evidence | None:
        return self.judgement.evidence

    @property
    def reason(self) -> str:
        return self.judgement.reason

    def head(self) -> str:
        """What differs, in one phrase."""
        where = ", ".join(feature_text(f) for f in self.features)
        kind = self.kind.value
        if self.what == "missing":
            return f"missing: exact finds a {kind} type-{self.exact_type} grasp at {where}"
        if self.what == "extra":
            return (
                f"extra: the function reports a {kind} type-{self.function_type} grasp "
                f"at {where}, which is not one"
            )
        return (
            f"type: at {where} ({kind}) exact says type {self.exact_type}, "
            f"the function {self.function_type}"
        )

    def __str__(self) -> str:
        return f"{self.head()}; {self.verdict}: {self.reason}"

    def document(self) -> dict[str, Any]:
        """The disagreement as JSON values."""
        return {
            "what": self.what,
            "kind": self.kind.value,
            "features": [_feature_document(f) for f in self.features],
            "exact_type": self.exact_type,
            "function_type": self.function_type,
            "verdict": self.verdict,
            "reason": self.reason,
            "evidence": None if self.evidence is None else self.evidence.document(),
        }


def _feature_document(feature: FeatureName) -> dict[str, Any]:
    name, payload = feature
    if name == "corner":
        return {"corner": [_feature_document(piece) for piece in payload]}
    return {name: payload}
