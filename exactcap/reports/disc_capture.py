"""Text and JSON output of the whole-polygon brackets of disc grasps (``--global``): the
capture and convergence openings of squeezing grasps and the release opening of
stretching ones.

Each bracket end is an exact square root (``exactcap.cages.disc_capture``,
``exactcap.cages.disc_convergence``, ``exactcap.cages.disc_release``); text shows the
correctly rounded value and the exact square when it is short, JSON both in full. The
order is the disc analysis's, so the output is deterministic.
"""

from __future__ import annotations

from collections.abc import Callable, Sequence
from typing import Any

from exactcap.arithmetic.rationals import format_rational
from exactcap.arithmetic.surds import Surd
from exactcap.cages.disc_capture import CaptureEnd, DiscCapture
from exactcap.discs.grasps import DiscAnalysis, DiscGrasp
from exactcap.geometry.polygon import Point

__all__ = [
    "CONVERGENCE_RULE",
    "LOCAL",
    "RELEASE_RULE",
    "RULE",
    "attach_captures",
    "capture_entry",
    "render_capture_table",
    "render_convergence_table",
    "render_release_table",
]

#: What makes the two ends a bracket, in one line (text and JSON).
RULE = (
    "lower = escape level of the grasp on a rational polygon inside the grown one, upper = on "
    "one around it, reached from the grasp by straight moves checked to stay free"
)
#: The same for the release bracket of a stretching grasp.
RELEASE_RULE = (
    "upper = release level of the grasp on a rational polygon inside the grown one, lower = on "
    "one around it, reached from the grasp by straight moves checked to stay free"
)
#: The same for the convergence bracket of a squeezing grasp.
CONVERGENCE_RULE = (
    "lower = least level joining the grasp to another candidate minimum of the distance or "
    "escaping, on a rational polygon inside the grown one; upper = the same to another "
    "immobilizing grasp or escaping on one around it, reached by straight moves checked to "
    "stay free"
)
#: What stands for the paper's interval where IV-B does not cover a grasp.
LOCAL = (
    "IV-B does not cover this grasp; the whole-polygon convergence bracket's lower end is "
    "proven instead: from any opening below it in this grasp's component, squeezing ends "
    "in this grasp"
)
_SHORT = 40


def _fingers(fingers: tuple[Point, Point] | None) -> list[list[str]] | None:
    if fingers is None:
        return None
    return [[format_rational(x), format_rational(y)] for x, y in fingers]


def _end(end: CaptureEnd | None) -> dict[str, Any] | None:
    if end is None:
        return None
    value = end.value
    out = {
        "exact": str(value),
        "float": float(value),
        "squared": str(end.squared),
        "attained_by": end.attained_by,
    }
    if end.meets is not None:
        out["meets"] = end.meets
    return out


def capture_entry(capture: DiscCapture, rule: str = RULE) -> dict[str, Any]:
    """The ``"capture"`` object of one grasp in ``analyse --radius R --global --json`` (with
    :data:`RELEASE_RULE`, the ``"release"`` object of a stretching grasp: the same keys)."""
    width = capture.width
    return {
        "lower": _end(capture.lower),
        "upper": _end(capture.upper),
        "exact": capture.exact,
        "converged": capture.converged,
        "width": None if width is None else float(width),
        "bottleneck": {
            "lower": _fingers(capture.lower.fingers),
            "upper": None if capture.upper is None else _fingers(capture.upper.fingers),
        },
        "rounds": capture.rounds,
        "arc_samples": capture.samples,
        "reason": capture.reason,
        "rule": rule,
    }


def attach_captures(
    document: dict[str, Any],
    analysis: DiscAnalysis,
    captures: Sequence[DiscCapture],
    releases: Sequence[DiscCapture] = (),
    convergences: Sequence[DiscCapture] = (),
) -> dict[str, Any]:
    """Add ``"capture"`` (and ``"convergence"``, when given) to each squeezing grasp of a
    :func:`disc_document` and ``"release"`` to each stretching grasp with a bracket (in
    place)."""
    by_grasp = {id(c.grasp): c for c in captures}
    converging = {id(c.grasp): c for c in convergences}
    released = {id(r.grasp): r for r in releases}
    for entry, grasp in zip(document["grasps"], analysis.grasps, strict=True):
        capture = by_grasp.get(id(grasp))
        if capture is not None:
            entry["capture"] = capture_entry(capture)
        convergence = converging.get(id(grasp))
        if convergence is not None:
            entry["convergence"] = capture_entry(convergence, CONVERGENCE_RULE)
            if grasp.interval is None:
                entry["interval"]["local"] = LOCAL
        release = released.get(id(grasp))
        if release is not None:
            entry["release"] = capture_entry(release, RELEASE_RULE)
    return document


def _short(value: Surd) -> str:
    return "(--json)" if value.text_longer_than(_SHORT) else str(value)


def _grasp_name(analysis: DiscAnalysis, grasp: DiscGrasp) -> str:
    second = f"c{grasp.second}" if grasp.type == 1 else f"p{grasp.second}"
    return f"c{grasp.first}, {second}"


def render_capture_table(analysis: DiscAnalysis, captures: Sequence[DiscCapture]) -> str:
    """The text table printed after the disc report with ``--global``."""
    if not captures:
        return "\nWhole polygon: no squeezing grasp to bracket.\n"
    title = (
        "Whole polygon, capture opening d+ of the disc centres (exact bracket "
        "lower <= d+ <= upper):"
    )
    lines = _table(analysis, captures, title, RULE, "upper")
    lines.append("  (features: c = grown-boundary corner, p = piece, as listed above)")
    return "\n".join(lines) + "\n"


def render_convergence_table(analysis: DiscAnalysis, convergences: Sequence[DiscCapture]) -> str:
    """The convergence brackets' text table (``--global``), after the capture table, with
    what each end's basin meets; empty when no squeezing grasp is listed."""
    if not convergences:
        return ""

    def notes(convergence: DiscCapture) -> list[str]:
        ends = [("lower", convergence.lower), ("upper", convergence.upper)]
        meets = [f"{name} meets {end.meets}" for name, end in ends if end and end.meets]
        out = [f"     {'; '.join(meets)}"]
        if convergence.grasp.interval is None:
            out.append(f"     local interval: {LOCAL}")
        return out

    title = (
        "Whole polygon, convergence opening of the disc centres (exact bracket lower <= "
        "convergence <= upper <= capture's upper):"
    )
    return "\n".join(_table(analysis, convergences, title, CONVERGENCE_RULE, "upper", notes)) + "\n"


def _table(
    analysis: DiscAnalysis,
    brackets: Sequence[DiscCapture],
    title: str,
    rule: str,
    missing: str,
    notes: Callable[[DiscCapture], list[str]] | None = None,
) -> list[str]:
    """A bracket table's lines: title, rule, header, then per bracket its row (numbered as
    in the report) and its ``notes``."""
    lines = ["", title, f"  {rule}", _HEADER]
    number = {id(g): k for k, g in enumerate(analysis.grasps, start=1)}
    for bracket in brackets:
        lines += _bracket_lines(analysis, number[id(bracket.grasp)], bracket, missing)
        if notes is not None:
            lines += notes(bracket)
    return lines


_HEADER = "  #  features  lower        upper        width     lower^2  upper^2"


def _bracket_lines(
    analysis: DiscAnalysis, number: int, bracket: DiscCapture, missing: str
) -> list[str]:
    """A bracket's row (grasp ``number`` of the report), and a line saying why it is not
    narrower (``missing``: the end a ``reason`` is about)."""
    upper, width = bracket.upper, bracket.width
    if upper is None:
        upper_text, upper_sq, width_text = "unknown", "-", "-"
    else:
        upper_text = f"{float(upper.value):.10g}"
        upper_sq = _short(upper.squared)
        width_text = "0 (exact)" if bracket.exact else f"{float(width or 0):.2g}"
    lines = [
        f"  {number:<2} {_grasp_name(analysis, bracket.grasp):<9} "
        f"{float(bracket.lower.value):<12.10g} {upper_text:<12} {width_text:<9} "
        f"{_short(bracket.lower.squared)}  {upper_sq}"
    ]
    if bracket.reason:
        lines.append(f"     {missing}: {bracket.reason}")
    elif not bracket.converged:
        lines.append(
            f"     not narrower than the tolerance after {bracket.rounds} rounds "
            f"({bracket.samples} arc samples)"
        )
    return lines


def render_release_table(analysis: DiscAnalysis, releases: Sequence[DiscCapture]) -> str:
    """The release brackets' text table (``--global``), after the capture table; empty
    when no stretching grasp is listed."""
    if not releases:
        return ""
    title = (
        "Whole polygon, release opening d- of the disc centres of stretching grasps (exact "
        "bracket lower <= d- <= upper):"
    )
    return "\n".join(_table(analysis, releases, title, RELEASE_RULE, "lower")) + "\n"
