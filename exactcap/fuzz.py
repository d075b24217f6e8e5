"""Public path of the fuzzing harness: :mod:`exactcap.robustness.fuzz`.

``from exactcap.fuzz import fuzz`` and ``exactcap.fuzz.fuzz(f)`` work as documented; the code
lives in :mod:`exactcap.robustness.fuzz` (hypothesis needed: ``pip install '.[fuzz]'``).
"""

from exactcap.robustness.fuzz import (
    FAMILIES,
    Comparison,
    Disagreement,
    Evidence,
    Finding,
    FuzzReport,
    MalformedOutputError,
    assert_agrees,
    compare,
    exact_function,
    fuzz,
    load_function,
    replay,
    twin_function,
)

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
