"""Rendering a :class:`~exactcap.robustness.checker.CheckReport` as text or as a JSON-ready dict."""

from __future__ import annotations

import math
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


def render_check(report: CheckReport) -> str:
    """The text report of ``exactcap check``."""
    polygon = report.polygon
    lines = [
        f"{printable(polygon.name or 'polygon')}: {len(polygon)} vertices",
        _input_note(report),
    ]
    if report.eps:
        lines.append(f"The twin ran with eps = {report.eps!r}.")
    both = [g for g in report.grasps if g.found_by == "both"]
    exact_only = [g for g in report.grasps if g.found_by == "exact only"]
    float_only = [g for g in report.grasps if g.found_by == "float only"]
    mismatched = [g for g in both if g.exact_type != g.float_type]
    lines += [
        "",
        f"Grasps: {len(both)} found by both, {len(exact_only)} only exact, "
        f"{len(float_only)} only float, {len(mismatched)} type mismatches.",
    ]
    verdicts = {
        v: sum(1 for g in report.grasps if g.verdict == v)
        for v in ("certified", "fragile", "wrong")
    }
    lines.append(
        f"Verdicts: {verdicts['certified']} certified, {verdicts['fragile']} fragile, "
        f"{verdicts['wrong']} wrong."
    )
    for grasp in report.grasps:
        lines.append(_grasp_line(grasp))
        for record in grasp.decisions:
            if record.status != "certified":
                lines.append(f"      {record.status}: {_describe(record)}")
    intervals = [g.interval for g in report.grasps if g.interval is not None]
    if intervals:
        worst_lo = max(i.lo_relative for i in intervals)
        worst_hi = max(i.hi_relative for i in intervals)
        worst_abs = max(max(i.lo_absolute, i.hi_absolute) for i in intervals)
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


def _grasp_line(grasp: GraspCheck) -> str:
    types = (
        f"type {int(grasp.exact_type)}"
        if grasp.exact_type == grasp.float_type and grasp.exact_type is not None
        else f"exact type {grasp.exact_type and int(grasp.exact_type)}, float type "
        f"{grasp.float_type and int(grasp.float_type)}"
    )
    where = features_label(grasp.features)
    return f"  {grasp.verdict:9} {grasp.kind.value} {types} {where} ({grasp.found_by})"


def check_document(report: CheckReport) -> dict[str, Any]:
    """The report as a JSON-ready dict."""
    grasps = []
    for grasp in report.grasps:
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
