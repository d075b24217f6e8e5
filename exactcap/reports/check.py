"""Rendering a :class:`~exactcap.robustness.checker.CheckReport` as text or as a JSON-ready dict."""

from __future__ import annotations

import math
from collections.abc import Iterator
from decimal import Decimal
from typing import Any

from exactcap._version import __version__
from exactcap.arithmetic.rationals import format_rational
from exactcap.grasps.model import EdgeFeature, Feature, features_label
from exactcap.reports.formatting import printable
from exactcap.robustness.checker import CheckReport
from exactcap.robustness.decision_records import DecisionRecord
from exactcap.robustness.verdicts import GraspCheck

__all__ = ["check_document", "render_check"]

_TESTS = {1: "> 0", -1: "< 0", 0: "== 0"}


def _feature_list(features: tuple[Feature, Feature]) -> list[dict[str, int]]:
    return [
        {"edge": f.index} if isinstance(f, EdgeFeature) else {"vertex": f.index} for f in features
    ]


def _decision(record: DecisionRecord) -> dict[str, Any]:
    return {
        "predicate": record.name,
        "on": record.subject,
        "test": _TESTS[record.required],
        "float_value": record.float_value,
        "error_bound": record.bound,
        "exact_value": format_rational(record.exact_value),
        "status": record.status,
    }


def _describe(record: DecisionRecord) -> str:
    return (
        f"{record.subject}: {record.name} (needs {_TESTS[record.required]}): float "
        f"{record.float_value!r} +- {record.bound:.3g}, exact {format_rational(record.exact_value)}"
    )


def _input_note(report: CheckReport) -> str:
    count = len(report.inexact_coordinates)
    if count == 0:
        return "The float twin saw the exact coordinates: every one is a double."
    vertex, axis, exact, double = report.inexact_coordinates[0]
    stored = format(Decimal(double), ".25g") if math.isfinite(double) else repr(double)
    return (
        f"The float twin saw the nearest doubles of the exact coordinates; {count} are not "
        f"doubles (e.g. vertex {vertex} {axis} = {format_rational(exact)} was seen as "
        f"{double!r}, which is {stored}...)."
    )


def _listed(report: CheckReport, everything: bool) -> Iterator[GraspCheck]:
    """The grasps a report lists: every one, or those not certified (report order)."""
    grasps = report.grasps
    positions = range(len(grasps)) if everything else grasps.not_certified().tolist()
    return (grasps[p] for p in positions)


def _worst_interval_errors(report: CheckReport) -> tuple[float, float, float] | None:
    """The largest absolute error of either end, the largest relative of lo and of hi."""
    errors = report.grasps.errors
    if not len(errors):
        return None
    worst_abs = max(float(errors.lo_absolute.max()), float(errors.hi_absolute.max()))
    return worst_abs, float(errors.lo_relative.max()), float(errors.hi_relative.max())


def _selection_note(report: CheckReport) -> str | None:
    parts = []
    if report.types is not None:
        parts.append("types " + ", ".join(str(t) for t in sorted(report.types)))
    if report.top:
        parts.append(f"the first {report.top} grasps of either side's order")
    return f"Checked: {'; '.join(parts)}." if parts else None


def render_check(report: CheckReport, everything: bool = False) -> str:
    """The text report of ``exactcap check``: the summary, then the grasps not certified
    with their uncertain decisions (``everything``: every grasp)."""
    polygon = report.polygon
    lines = [
        f"{printable(polygon.name or 'polygon')}: {len(polygon)} vertices",
        _input_note(report),
    ]
    if report.eps:
        lines.append(f"The twin ran with eps = {report.eps!r}.")
    selection = _selection_note(report)
    if selection:
        lines.append(selection)
    grasps = report.grasps
    both, exact_only, float_only = grasps.found_by_counts()
    lines += [
        "",
        f"Grasps: {both} found by both, {exact_only} only exact, "
        f"{float_only} only float, {grasps.mismatched} type mismatches.",
    ]
    verdicts = grasps.verdict_counts()
    lines.append(
        f"Verdicts: {verdicts['certified']} certified, {verdicts['fragile']} fragile, "
        f"{verdicts['wrong']} wrong."
    )
    for grasp in _listed(report, everything):
        lines.append(_grasp_line(grasp))
        for record in grasp.decisions:
            if record.status != "certified":
                lines.append(f"      {record.status}: {_describe(record)}")
    if verdicts["certified"] and not everything:
        lines.append(f"  ({verdicts['certified']} certified grasps not listed; --all lists them.)")
    worst = _worst_interval_errors(report)
    if worst is not None:
        worst_abs, worst_lo, worst_hi = worst
        lines.append(
            f"Interval ends: largest absolute error {worst_abs:.3g}, largest relative error "
            f"{max(worst_lo, worst_hi):.3g} (lo {worst_lo:.3g}, hi {worst_hi:.3g})."
        )
    lines.append(
        f"Ranking: {len(report.inversions)} inversions, {report.uncertified_comparisons} "
        "uncertified comparisons of neighbours."
    )
    for inversion in report.inversions:
        lines.append(
            f"  float ranks {features_label(inversion.narrower)} above "
            f"{features_label(inversion.wider)}: "
            f"exact widths {inversion.exact_widths[1]!r} < {inversion.exact_widths[0]!r}"
        )
    census = report.census
    lines.append(
        f"Decisions: {census.certified} of {census.total} candidate pairs certified; "
        f"{sum(1 for d in report.ring_decisions if d.status == 'certified')} of "
        f"{len(report.ring_decisions)} orientation and turn decisions certified."
    )
    for _, records in census.fragile:
        for record in records:
            lines.append(f"  {record.status}: {_describe(record)}")
    for record in report.ring_decisions:
        if record.status != "certified":
            lines.append(f"  {record.status}: {_describe(record)}")
    lines.append("")
    lines.append(
        "Every float decision is certified."
        if report.ok
        else "Some float decisions are not certified."
    )
    return "\n".join(lines) + "\n"


def _summary(report: CheckReport) -> dict[str, Any]:
    grasps = report.grasps
    both, exact_only, float_only = grasps.found_by_counts()
    worst = _worst_interval_errors(report)
    return {
        "found_by_both": both,
        "exact_only": exact_only,
        "float_only": float_only,
        "type_mismatches": grasps.mismatched,
        "verdicts": grasps.verdict_counts(),
        "interval_ends": None
        if worst is None
        else {
            "largest_absolute_error": worst[0],
            "largest_relative_error_lo": worst[1],
            "largest_relative_error_hi": worst[2],
        },
    }


def _grasp_line(grasp: GraspCheck) -> str:
    types = (
        f"type {int(grasp.exact_type)}"
        if grasp.exact_type == grasp.float_type and grasp.exact_type is not None
        else f"exact type {grasp.exact_type and int(grasp.exact_type)}, float type "
        f"{grasp.float_type and int(grasp.float_type)}"
    )
    where = features_label(grasp.features)
    return f"  {grasp.verdict:9} {grasp.kind.value} {types} {where} ({grasp.found_by})"


def check_document(report: CheckReport, everything: bool = False) -> dict[str, Any]:
    """The report as a JSON-ready dict: the summary, and the grasps not certified
    (``everything``: every grasp) with all their decisions."""
    grasps = []
    for grasp in _listed(report, everything):
        entry: dict[str, Any] = {
            "kind": grasp.kind.value,
            "features": _feature_list(grasp.features),
            "found_by": grasp.found_by,
            "exact_type": None if grasp.exact_type is None else int(grasp.exact_type),
            "float_type": None if grasp.float_type is None else int(grasp.float_type),
            "verdict": grasp.verdict,
            "decisions": [_decision(d) for d in grasp.decisions],
        }
        if grasp.interval is not None:
            entry["interval_error"] = {
                "lo_absolute": grasp.interval.lo_absolute,
                "lo_relative": grasp.interval.lo_relative,
                "hi_absolute": grasp.interval.hi_absolute,
                "hi_relative": grasp.interval.hi_relative,
                "same_witness": grasp.interval.same_witness,
            }
        grasps.append(entry)
    return {
        "exactcap": __version__,
        "polygon": {"name": report.polygon.name, "vertices": len(report.polygon)},
        "float_input": {
            "note": _input_note(report),
            "inexact_coordinates": [
                {"vertex": v, "axis": axis, "exact": format_rational(exact), "double": double}
                for v, axis, exact, double in report.inexact_coordinates
            ],
        },
        "eps": report.eps,
        "certified": report.ok,
        "selection": {
            "types": None if report.types is None else sorted(report.types),
            "top": report.top,
        },
        "summary": _summary(report),
        "listed": "all" if everything else "not certified",
        "grasps": grasps,
        "ranking": {
            "inversions": [
                {
                    "float_above": _feature_list(i.narrower),
                    "float_below": _feature_list(i.wider),
                    "exact_widths": [i.exact_widths[1], i.exact_widths[0]],
                    "float_widths": [i.float_widths[1], i.float_widths[0]],
                }
                for i in report.inversions
            ],
            "uncertified_comparisons": report.uncertified_comparisons,
        },
        "candidates": {
            "total": report.census.total,
            "certified": report.census.certified,
            "uncertified_examples": [
                {"on": subject, "decisions": [_decision(d) for d in records]}
                for subject, records in report.census.fragile
            ],
        },
        "ring_decisions": [_decision(d) for d in report.ring_decisions if d.status != "certified"],
    }
