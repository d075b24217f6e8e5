"""Reports of the disc-finger checker (``exactcap check --radius R``): text and JSON.

The verdicts of :func:`exactcap.robustness.disc_checker.check_disc`, grasp by grasp, with
the flipped decision where one was found and the float decisions left within their error
bound (at most ``max_listed`` of them in text, all in JSON).
"""

from __future__ import annotations

from typing import Any

from exactcap._version import __version__
from exactcap.arithmetic.rationals import format_rational
from exactcap.reports.formatting import printable
from exactcap.robustness.disc_checker import DiscCheckReport, Flip, scope_text

__all__ = ["disc_check_document", "render_disc_check"]


def render_disc_check(report: DiscCheckReport, max_listed: int = 20) -> str:
    """The text report of :func:`check_disc` (at most ``max_listed`` undecided decisions)."""
    name = printable(report.name or "polygon")
    lines = [
        f"{name}, disc fingers of radius {format_rational(report.radius)}: the float twin runs the "
        "same algorithm in float64 on the nearest doubles of the input",
        f"grown boundary: exact {report.exact_pieces} pieces, float "
        f"{report.float_pieces if report.float_pieces is not None else '-'} pieces; "
        f"float decisions: {report.decisions}, within their error bound: {report.uncertified}",
    ]
    if report.float_failure:
        lines.append(report.float_failure)
    if report.boundary_flip is not None:
        lines.append("flipped while growing: " + _flip_text(report.boundary_flip))
    both = sum(g.in_exact and g.in_float for g in report.grasps)
    only_exact = sum(g.in_exact and not g.in_float for g in report.grasps)
    only_float = sum(g.in_float and not g.in_exact for g in report.grasps)
    lines.append(
        f"grasps: found by both {both}, exact only {only_exact}, float only {only_float}; "
        f"ranking inversions: {report.ranking_inversions}"
    )
    for g in report.grasps:
        errors = []
        if g.finger_error is not None:
            errors.append(f"finger error {g.finger_error:.2g}")
        if g.lo_error is not None and g.hi_error is not None:
            errors.append(f"lo error {g.lo_error[0]:.2g} (rel {g.lo_error[1]:.2g})")
            errors.append(f"hi error {g.hi_error[0]:.2g} (rel {g.hi_error[1]:.2g})")
        detail = f"; {', '.join(errors)}" if errors else ""
        lines.append(f"  {g.verdict:<9} type {g.type} {g.kind}: {g.features}: {g.reason}{detail}")
        if g.flip is not None:
            lines.append(f"            flipped: {_flip_text(g.flip)}")
    if report.undecided:
        lines.append(f"float decisions within their error bound ({len(report.undecided)}):")
    for decision in report.undecided[:max_listed]:
        lines.append(
            f"  {decision.predicate} in {scope_text(decision.scope)}: "
            f"{decision.value:.3g} +- {decision.bound:.2g}"
        )
    if len(report.undecided) > max_listed:
        lines.append(f"  ... and {len(report.undecided) - max_listed} more")
    verdict = (
        "every float decision certified"
        if report.exit_code == 0
        else "some float decisions are fragile or wrong"
    )
    lines.append(f"exit {report.exit_code}: {verdict}")
    return "\n".join(lines) + "\n"


def _flip_text(flip: Flip) -> str:
    return (
        f"{flip.predicate} in {flip.scope}: float {flip.float_value:.3g} +- {flip.bound:.2g}, "
        f"exact {flip.exact_value} (sign {flip.exact_sign})"
    )


def disc_check_document(report: DiscCheckReport) -> dict[str, Any]:
    """The JSON document of :func:`check_disc`."""

    def flip(f: Flip | None) -> dict[str, Any] | None:
        if f is None:
            return None
        return {"scope": f.scope, "predicate": f.predicate, "float": f.float_value,
                "bound": f.bound, "exact": f.exact_value, "exact_sign": f.exact_sign}  # fmt: skip

    return {
        "exactcap": __version__,
        "polygon": report.name,
        "radius": format_rational(report.radius),
        "float_input": "nearest doubles of the exact input",
        "grown_boundary": {
            "exact_pieces": report.exact_pieces,
            "float_pieces": report.float_pieces,
        },
        "float_failure": report.float_failure,
        "decisions": report.decisions,
        "uncertified": report.uncertified,
        "boundary_flip": flip(report.boundary_flip),
        "ranking_inversions": report.ranking_inversions,
        "undecided": [
            {
                "scope": scope_text(d.scope),
                "predicate": d.predicate,
                "float": d.value,
                "bound": d.bound,
            }
            for d in report.undecided
        ],
        "grasps": [
            {
                "type": g.type,
                "kind": g.kind,
                "features": g.features,
                "verdict": g.verdict,
                "found_by": [
                    side for side, yes in (("exact", g.in_exact), ("float", g.in_float)) if yes
                ],
                "finger_error": g.finger_error,
                "lo_error": g.lo_error,
                "hi_error": g.hi_error,
                "reason": g.reason,
                "flip": flip(g.flip),
            }
            for g in report.grasps
        ],
        "exit_code": report.exit_code,
    }
