"""Real shapes: exact rational polygons from TrueType glyph outlines (DejaVu Sans).

A TrueType glyph is a set of closed contours of integer points in font units, each point
on or off the curve; between two off-curve points lies an implied on-curve point at their
midpoint, and an off-curve point between two on-curve ones is the control point of a
quadratic Bezier arc. A point of such an arc at a rational parameter ``t`` is rational:
``(1-t)^2 P0 + 2t(1-t) P1 + t^2 P2``. So a polygon whose vertices are the on-curve points
and arc points at rational ``t`` has every vertex exactly on the glyph's true outline.

The rule, documented and deterministic:

1. take the glyph's outer contour: the contour of largest absolute area (holes, and the
   dots of ``i`` and ``j``, are dropped);
2. sample every quadratic arc at ``t = k/s``, ``k = 1 .. s-1`` (``s = 4`` to start);
3. drop consecutive repeated points, then straight vertices (exactly collinear with their
   neighbours), repeatedly until there are none (so the polygon is strictly
   non-degenerate: no repeated, straight or doubling-back vertex);
4. validate exactly; if the chords of a tight curve cross, double ``s`` (up to 32) and
   start again from 2.

Fonts come from matplotlib's own data (no download); parsing uses fontTools. Both are in
the ``plot`` extra (``pip install '.[plot]'``).
"""

from __future__ import annotations

import json
from collections.abc import Iterable
from dataclasses import dataclass
from fractions import Fraction
from pathlib import Path
from typing import Any

from exactcap.arithmetic.rationals import format_rational
from exactcap.errors import InputError, PolygonError
from exactcap.files import write_atomically
from exactcap.geometry.polygon import Polygon

__all__ = [
    "GALLERY",
    "Outline",
    "dejavu_sans_path",
    "glyph_outline",
    "glyph_polygon",
    "outline_polygon",
    "write_gallery",
]

Point = tuple[Fraction, Fraction]
#: Letters and digits bundled in ``examples/glyphs``: shapes with concavities to grasp.
GALLERY = "CEFGHKLMNSTUVWXYZ2357"


def dejavu_sans_path() -> Path:
    """The DejaVu Sans font file that matplotlib ships."""
    import matplotlib

    path = Path(matplotlib.get_data_path()) / "fonts" / "ttf" / "DejaVuSans.ttf"
    if not path.exists():  # pragma: no cover - matplotlib always ships it
        raise InputError(f"DejaVu Sans not found at {path}")
    return path


@dataclass(frozen=True)
class Outline:
    """One glyph contour as segments: lines ``(P0, P2)`` and quadratic arcs ``(P0, P1, P2)``."""

    segments: tuple[tuple[Point, ...], ...]


def _contours(font_path: Path, character: str) -> list[Outline]:
    from fontTools.ttLib import TTFont

    font = TTFont(str(font_path))
    name = font.getBestCmap().get(ord(character))
    if name is None:
        raise InputError(f"the font has no glyph for {character!r}")
    glyph = font["glyf"][name]
    if glyph.isComposite() or glyph.numberOfContours <= 0:
        raise InputError(f"the glyph for {character!r} has no simple contour")
    coordinates = [(Fraction(x), Fraction(y)) for x, y in glyph.coordinates]
    on_curve = [bool(flag & 1) for flag in glyph.flags]
    outlines = []
    start = 0
    for end in glyph.endPtsOfContours:
        outlines.append(_outline(coordinates[start : end + 1], on_curve[start : end + 1]))
        start = end + 1
    return outlines


def _outline(points: list[Point], on_curve: list[bool]) -> Outline:
    """Segments of one contour, with implied on-curve midpoints made explicit."""
    expanded: list[tuple[Point, bool]] = []
    for index, (point, on) in enumerate(zip(points, on_curve, strict=True)):
        following = (index + 1) % len(points)
        expanded.append((point, on))
        if not on and not on_curve[following]:
            nxt = points[following]
            expanded.append((((point[0] + nxt[0]) / 2, (point[1] + nxt[1]) / 2), True))
    first_on = next((i for i, (_, on) in enumerate(expanded) if on), None)
    if first_on is None:  # only control points: start at an implied midpoint
        a, b = expanded[0][0], expanded[1][0]
        expanded.insert(1, (((a[0] + b[0]) / 2, (a[1] + b[1]) / 2), True))
        first_on = 1
    expanded = expanded[first_on:] + expanded[:first_on]
    segments: list[tuple[Point, ...]] = []
    index = 0
    count = len(expanded)
    while index < count:
        start = expanded[index][0]
        nxt, nxt_on = expanded[(index + 1) % count]
        if nxt_on:
            segments.append((start, nxt))
            index += 1
        else:
            segments.append((start, nxt, expanded[(index + 2) % count][0]))
            index += 2
    return Outline(tuple(segments))


def _area2(points: list[Point]) -> Fraction:
    """Twice the signed area (shoelace)."""
    total = Fraction(0)
    for (x0, y0), (x1, y1) in zip(points, points[1:] + points[:1], strict=True):
        total += x0 * y1 - x1 * y0
    return total


def _bezier_point(p0: Point, p1: Point, p2: Point, t: Fraction) -> Point:
    """The quadratic Bezier arc's point at ``t``: ``(1-t)^2 P0 + 2t(1-t) P1 + t^2 P2``."""
    u = 1 - t
    return (
        u * u * p0[0] + 2 * t * u * p1[0] + t * t * p2[0],
        u * u * p0[1] + 2 * t * u * p1[1] + t * t * p2[1],
    )


def _sampled(outline: Outline, steps: int) -> list[Point]:
    points: list[Point] = []
    for segment in outline.segments:
        points.append(segment[0])
        if len(segment) == 3:
            p0, p1, p2 = segment
            for k in range(1, steps):
                points.append(_bezier_point(p0, p1, p2, Fraction(k, steps)))
    return points


def _cleaned(points: list[Point]) -> list[Point]:
    """Drop repeated points, then straight and doubling-back vertices, until none remain."""
    changed = True
    while changed and len(points) >= 3:
        changed = False
        deduplicated = [p for i, p in enumerate(points) if p != points[i - 1]]
        if len(deduplicated) != len(points):
            points, changed = deduplicated, True
            continue
        for i in range(len(points)):
            a, b, c = points[i - 1], points[i], points[(i + 1) % len(points)]
            if (b[0] - a[0]) * (c[1] - b[1]) - (b[1] - a[1]) * (c[0] - b[0]) == 0:
                del points[i]
                changed = True
                break
    return points


def glyph_outline(character: str, font_path: Path | None = None) -> Outline:
    """The outer contour of a glyph (largest absolute area), as exact segments."""
    path = font_path or dejavu_sans_path()
    outlines = _contours(path, character)
    return max(outlines, key=lambda o: abs(_area2([s[0] for s in o.segments])))


def outline_polygon(outline: Outline, name: str | None = None) -> Polygon:
    """The exact simple polygon of one contour under the module's rule (steps 2 to 4).

    Arcs are sampled at ``t = k/s`` for ``s = 4, 8, 16, 32`` until the cleaned points
    form a valid simple polygon; :class:`InputError` names the last problem otherwise.
    Cost: O(s * m) points for ``m`` segments, then O(n log n) validation per attempt.
    """
    last_error: PolygonError | None = None
    steps = 4
    while steps <= 32:
        try:
            return Polygon(_cleaned(_sampled(outline, steps)), name=name)
        except PolygonError as error:
            last_error = error
            steps *= 2
    raise InputError(f"{name or 'the outline'} gives no simple polygon: {last_error}")


def glyph_polygon(character: str, font_path: Path | None = None) -> Polygon:
    """The exact simple polygon of a glyph's outer contour (DejaVu Sans by default)."""
    return outline_polygon(glyph_outline(character, font_path), name=f"DejaVu Sans {character!r}")


def write_gallery(folder: str | Path, characters: Iterable[str] = GALLERY) -> list[Path]:
    """Write ``glyph-<char>.json`` polygon files (exact strings) for the characters, each
    atomically (:func:`~exactcap.files.write_atomically`)."""
    folder = Path(folder)
    folder.mkdir(parents=True, exist_ok=True)
    written = []
    for character in characters:
        polygon = glyph_polygon(character)
        document: dict[str, Any] = {
            "name": polygon.name,
            "vertices": [[format_rational(x), format_rational(y)] for x, y in polygon.vertices],
        }
        path = folder / f"glyph-{character}.json"
        write_atomically(path, json.dumps(document, separators=(",", ":")) + "\n")
        written.append(path)
    return written


if __name__ == "__main__":  # python -m exactcap.glyphs [FOLDER]
    import sys

    for written_path in write_gallery(sys.argv[1] if len(sys.argv) > 1 else "examples/glyphs"):
        print(written_path)
