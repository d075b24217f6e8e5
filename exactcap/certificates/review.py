"""The review document: one self-contained HTML page a safety reviewer reads.

``exactcap certify ... --report review.html`` writes, from the certificate alone: the
polygon with every claim drawn (fingers, at their radius for disc fingers; the opening
between them; for a cage, the escape chain's bottleneck link: the edge crossed and the other
finger's triangle; for a release, the edge a finger slides along and its least distance to
the other finger), each claim's verdict and reasons in words with the exact values behind
them (``|mn|``, ``D*``, ``d+``, ``d-``), the certificate's SHA-256 and the command that
re-verifies it. No script, no external resource: inline SVG and CSS only.

Floats appear only as drawing coordinates (rounded to 4 decimals, deterministic); every
number a reviewer reads is the certificate's exact one. Cost: O(n + size of the witnesses).
"""

from __future__ import annotations

import html
import math
from fractions import Fraction
from typing import Any

__all__ = ["review_page"]

_WIDTH = 560
_STYLE = """
body { font: 15px/1.45 sans-serif; margin: 2em auto; max-width: 60em; color: #1b1b1b; }
code { background: #f2f2f2; padding: 0 .25em; }
.claim { border-left: 6px solid #888; margin: 1.5em 0; padding: .2em 1em; }
.holds { border-color: #2e7d32; } .fails { border-color: #c62828; }
.badge { color: #fff; padding: .1em .5em; border-radius: .3em; font-weight: bold; }
.holds .badge { background: #2e7d32; } .fails .badge { background: #c62828; }
svg { background: #ffffff; border: 1px solid #ccc; }
"""
_POLYGON = "#8fb3d9"
_FINGER = {"holds": "#2e7d32", "fails": "#c62828"}
_TYPES = {1: "concave vertex, concave vertex", 2: "concave vertex, edge", 3: "parallel edges",
          4: "convex vertex, edge", 5: "convex vertex, concave vertex",
          6: "convex vertex, convex vertex"}  # fmt: skip


def _value(record: Any) -> float:
    """A recorded exact number (a string, or square-root terms) as a float, for drawing."""
    if isinstance(record, str):
        return float(Fraction(record))
    return sum(float(Fraction(c)) * math.sqrt(math.prod(r)) for c, r in record)


def _root(squared: str) -> str:
    value = Fraction(squared)
    top, bottom = math.isqrt(value.numerator), math.isqrt(value.denominator)
    if top * top == value.numerator and bottom * bottom == value.denominator:
        return str(Fraction(top, bottom))
    return f"sqrt({squared}) = {math.sqrt(value):.6g}"


def _terms(record: Any) -> str:
    """Square-root terms in words: ``402/25 + 8/5*sqrt(2)``."""
    if isinstance(record, str):
        return record
    parts = [c + "".join(f"*sqrt({r})" for r in radicands) for c, radicands in record]
    return " + ".join(parts).replace("+ -", "- ") or "0"


class _Canvas:
    """User coordinates to SVG pixels (y up), fitted to the polygon with a margin."""

    def __init__(self, vertices: list[tuple[float, float]]) -> None:
        xs, ys = [x for x, _ in vertices], [y for _, y in vertices]
        span = max(max(xs) - min(xs), max(ys) - min(ys), 1e-12)
        self.x0, self.y1 = min(xs) - 0.35 * span, max(ys) + 0.35 * span
        self.scale = _WIDTH / (1.7 * span)
        self.height = round((max(ys) - min(ys) + 0.7 * span) * self.scale)

    def point(self, x: float, y: float) -> str:
        return f"{(x - self.x0) * self.scale:.4f},{(self.y1 - y) * self.scale:.4f}"

    def svg(self, body: list[str], label: str) -> str:
        return (f'<svg xmlns="http://www.w3.org/2000/svg" width="{_WIDTH}" height="{self.height}" '
                f'role="img" aria-label="{html.escape(label)}">{"".join(body)}</svg>')  # fmt: skip


def _vertices(certificate: dict[str, Any]) -> list[tuple[float, float]]:
    return [(float(Fraction(x)), float(Fraction(y))) for x, y in certificate["polygon"]["vertices"]]


def _fingers(certificate: dict[str, Any], entry: dict[str, Any]) -> list[tuple[float, float]]:
    """The claim's finger centres, for drawing (empty when the claim names none)."""
    witnesses = entry.get("witnesses", {})
    if "corners" in witnesses:
        return [(_value(x), _value(y)) for x, y in witnesses["corners"]]
    if "cage" in witnesses:
        return [(_value(x), _value(y)) for x, y in witnesses["cage"]["fingers"]]
    vertices = _vertices(certificate)
    features = [next(iter(f.items())) for f in entry.get("features", [])]
    points = [vertices[i] for kind, i in features if kind == "vertex"]
    edges = [j for kind, j in features if kind == "edge"]
    if points and edges:
        (ax, ay), (bx, by) = vertices[edges[0]], vertices[(edges[0] + 1) % len(vertices)]
        (px, py), dx, dy = points[0], bx - ax, by - ay
        t = ((px - ax) * dx + (py - ay) * dy) / (dx * dx + dy * dy)
        points.append((ax + t * dx, ay + t * dy))
    if len(points) != 2 and len(entry.get("matches", [])) == 2:  # the given finger centres
        return [(float(Fraction(x)), float(Fraction(y))) for x, y in
                (m["finger"] for m in entry["matches"])]  # fmt: skip
    return points if len(points) == 2 else []


def _drawing(certificate: dict[str, Any], entries: list[dict[str, Any]], label: str) -> str:
    vertices = _vertices(certificate)
    canvas = _Canvas(vertices)
    outline = " ".join(canvas.point(x, y) for x, y in vertices)
    body = [f'<polygon points="{outline}" fill="{_POLYGON}" stroke="#24476b" stroke-width="1.5"/>']
    for entry in entries:
        colour = _FINGER[entry["verdict"]]
        cage = entry.get("witnesses", {}).get("cage")
        if cage and cage["escape"] and len(entries) == 1:
            body += _bottleneck(certificate, cage, canvas)
        release = entry.get("witnesses", {}).get("release")
        if release and len(entries) == 1:
            body += _release_bottleneck(certificate, release, canvas)
        fingers = _fingers(certificate, entry)
        radius = float(Fraction(entry.get("radius", "0"))) * canvas.scale
        if len(fingers) == 2:
            (a, b) = (canvas.point(*f) for f in fingers)
            line = f'points="{a} {b}" stroke="{colour}" stroke-dasharray="6 4" fill="none"'
            body.append(f"<polyline {line}/>")
        for x, y in fingers:
            cx, cy = canvas.point(x, y).split(",")
            opacity = 0.45 if radius > 4 else 1
            body.append(
                f'<circle cx="{cx}" cy="{cy}" r="{max(radius, 4.0):.4f}" fill="{colour}" '
                f'fill-opacity="{opacity}" stroke="{colour}"/>'
            )
    return canvas.svg(body, label)


def _bottleneck(certificate: dict[str, Any], cage: dict[str, Any], canvas: _Canvas) -> list[str]:
    """The escape link at the highest level: its triangle (fixed finger) and edge (moved)."""
    space = certificate["free_space"]
    points = [(float(Fraction(x)), float(Fraction(y))) for x, y in space["vertices"]]
    link = max(cage["escape"], key=lambda step: Fraction(step["d2"]))
    triangle = " ".join(canvas.point(*points[v]) for v in space["triangles"][link["fixed"]])
    u, v = (canvas.point(*points[i]) for i in link["across"])
    return [
        f'<polygon points="{triangle}" fill="#f5c542" fill-opacity="0.5" stroke="#b58900"/>',
        f'<polyline points="{u} {v}" stroke="#b58900" stroke-width="4" fill="none"/>',
    ]


def _release_bottleneck(
    certificate: dict[str, Any], release: dict[str, Any], canvas: _Canvas
) -> list[str]:
    """The escape link at the lowest level: the edge the finger slides along, and the span
    from the waiting finger to its nearest point there (``d-``)."""
    points = [(float(Fraction(x)), float(Fraction(y))) for x, y in
              certificate["free_space"]["vertices"]]  # fmt: skip
    link = min(release["escape"], key=lambda step: Fraction(step["d2"]))
    (ax, ay), (bx, by) = (points[i] for i in link["moved"])
    px, py = points[link["fixed"]]
    t = ((px - ax) * (bx - ax) + (py - ay) * (by - ay)) / ((bx - ax) ** 2 + (by - ay) ** 2)
    t = min(1.0, max(0.0, t))
    near = canvas.point(ax + t * (bx - ax), ay + t * (by - ay))
    u, v, fixed = canvas.point(ax, ay), canvas.point(bx, by), canvas.point(px, py)
    return [
        f'<polyline points="{u} {v}" stroke="#b58900" stroke-width="4" fill="none"/>',
        f'<polyline points="{fixed} {near}" stroke="#b58900" stroke-width="2" fill="none"/>',
    ]


def _words(entry: dict[str, Any]) -> list[str]:
    """The claim's verdict in sentences, with the exact values behind it."""
    kind = entry["kind"]
    claimed = entry["claimed_type"]
    radius = entry.get("radius")
    lines = [f"Claimed: a {kind} grasp of type {claimed} ({_TYPES.get(claimed, '?')}) with "
             + (f"disc fingers of radius {radius}." if radius else "point fingers.")]  # fmt: skip
    features = entry.get("features")
    if features:
        names = " and ".join(f"{k} {i}" for f in features for k, i in f.items())
        where = " (finger centres at their offset vertices)." if radius else "."
        lines.append(f"Features: {names}{where}")
    witnesses = entry.get("witnesses", {})
    interval = witnesses.get("interval")
    if interval:
        lines.append(f"Capturing interval (paper IV-B): |mn|^2 = {_terms(interval['lo2'])}, "
                     f"D*^2 = {_terms(interval['hi2'])}.")  # fmt: skip
    if witnesses.get("opening"):
        lo, hi = witnesses["opening"]
        lines.append(f"Intended opening: [{lo}, {hi}].")
    cage = witnesses.get("cage")
    if cage:
        lines.append(
            "Whole polygon: the part cannot escape while the opening stays below "
            f"d+ = {_root(cage['d2'])} (a component of {len(cage['component'])} pieces, "
            f"{len(cage['leaving'])} links leaving it, none below d+^2 = {cage['d2']}); "
            f"at d+ it escapes along {len(cage['escape'])} links (bottleneck in yellow)."
        )
    if cage and "convergence" in cage:
        meeting = cage["convergence"]
        lines.append(
            f"Squeezing ends in this grasp from any opening below {_root(meeting['d2'])}, where "
            f"its basin meets another ({len(meeting['meet'])} links)."
        )
    release = witnesses.get("release")
    if release:
        pairs = len(release["component"])
        lines.append(
            "Whole polygon: held apart at any opening above "
            f"d- = {_root(release['d2'])}, the fingers cannot let the part go (a class of "
            f"{pairs} vertex pair{'s' * (pairs != 1)}, {len(release['leaving'])} links leaving "
            f"it, none above d-^2 = {release['d2']}); at d- they can, along "
            f"{len(release['escape'])} links to the box (bottleneck in yellow)."
        )
    for key, value in entry.get("question", {}).items():
        asked = {"capture": "capture opening d+ =", "caged": "caged at", "release":
                 "release opening d- =", "held": "held at"}.get(key, "converges from")  # fmt: skip
        lines.append(f"Question: {asked} {value}.")
    if entry["verdict"] == "holds":
        lines.append("Verdict: the claim holds; every fact above is re-checked by the verifier.")
    else:
        lines += [f"Verdict: the claim fails: {reason}." for reason in entry["reasons"]]
    return lines


def review_page(certificate: dict[str, Any], certificate_path: str) -> str:
    """The review document of ``certificate`` (written to ``certificate_path``)."""
    digest = certificate["certificate_sha256"]
    summary = certificate["summary"]
    command = f"exactcap verify {certificate_path}"
    claims = certificate["claims"]
    parts = [
        "<!DOCTYPE html>",
        '<html lang="en"><head><meta charset="utf-8">',
        f"<title>exactcap review: {summary['hold']} of {summary['claims']} claims hold</title>",
        f"<style>{_STYLE}</style></head><body>",
        "<h1>Grasp certificate review</h1>",
        f"<p>Certificate SHA-256 <code>{digest}</code> (format {certificate['format']}, "
        f"exactcap {html.escape(str(certificate['tool']['version']))}), polygon SHA-256 "
        f"<code>{certificate['polygon']['canonical_sha256']}</code>.</p>",
        f"<p>Re-verify with <code>{html.escape(command)}</code> (or <code>python -m "
        f"exactcap.verify {html.escape(certificate_path)}</code>: one standard-library "
        "module).</p>",
        f"<p><strong>{summary['hold']} of {summary['claims']} claims hold</strong>, "
        f"{summary['fail']} fail.</p>",
        _drawing(certificate, claims, "the polygon and every claim"),
    ]
    for entry in claims:
        label = f"Claim {entry['index']}" + (f" ({entry['id']})" if entry.get("id") else "")
        parts.append(f'<section class="claim {entry["verdict"]}" id="claim-{entry["index"]}">')
        parts.append(f'<h2>{html.escape(label)} <span class="badge">{entry["verdict"]}</span></h2>')
        parts.append(_drawing(certificate, [entry], label))
        items = "".join(f"<li>{html.escape(line)}</li>" for line in _words(entry))
        parts.append(f"<ul>{items}</ul>")
        parts.append("</section>")
    parts.append("</body></html>")
    return "\n".join(parts) + "\n"
