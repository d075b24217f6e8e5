"""Equilibrium conditions of two point fingers (paper Section II, ``GEOMETRY.md``).

Each predicate decides whether a pair of boundary features of a counter-clockwise
:class:`~exactcap.geometry.polygon.Ring` holds a strict frictionless equilibrium grasp, and
of which kind, and returns a :class:`GraspKind` or ``None``. None constructs anything; where
the grasp is found is :mod:`exactcap.grasps.construction`'s job. Boundary cases (a direction
exactly on a cone's bounding ray, a foot exactly at an edge's end, overlapping projections
that meet in one point) are not strict and give ``None``. Each predicate is O(1) integer
operations.

The conditions, with ``cone(v)`` the open cone of inward normals at vertex ``v``:

* vertex ``m``, vertex ``n``: squeezing iff ``n - m`` in ``cone(m)`` and ``m - n`` in
  ``cone(n)``; stretching iff ``m - n`` in ``cone(m)`` and ``n - m`` in ``cone(n)``.
  (Types 1, 5 and 6 by the vertices' convexity.)
* vertex ``m``, edge ``j`` not incident to ``m``: the second finger sits at the foot ``p``
  of the perpendicular from ``m`` (the type-2 reduction, ``proofs/type2_reduction.py``); the
  foot must be strictly inside edge ``j``, ``-nu_j`` in ``cone(m)``, and ``m`` strictly on the
  inner side of edge ``j`` (squeezing) or strictly on its outer side (stretching).
  (Types 2 and 4.)
* edge ``a``, edge ``b``: antiparallel, with overlapping perpendicular projections (an
  overlap of positive length); squeezing when each lies on the inner side of the other,
  stretching when on the outer side. (Type 3.)
"""

from __future__ import annotations

from enum import Enum

from exactcap.geometry.polygon import Ring
from exactcap.geometry.predicates import strictly_inside_cone

__all__ = [
    "GraspKind",
    "edge_edge_equilibrium",
    "vertex_edge_equilibrium",
    "vertex_vertex_equilibrium",
]


class GraspKind(Enum):
    """Whether the fingers push towards each other or away from each other."""

    SQUEEZING = "squeezing"
    STRETCHING = "stretching"


def vertex_vertex_equilibrium(ring: Ring, m: int, n: int) -> GraspKind | None:
    """The kind of strict equilibrium with fingers at ring vertices ``m != n``, if any."""
    wx, wy = ring.xs[n] - ring.xs[m], ring.ys[n] - ring.ys[m]
    (m_ax, m_ay), (m_bx, m_by) = ring.cone_a[m], ring.cone_b[m]
    (n_ax, n_ay), (n_bx, n_by) = ring.cone_a[n], ring.cone_b[n]
    if strictly_inside_cone(wx, wy, m_ax, m_ay, m_bx, m_by):
        if strictly_inside_cone(-wx, -wy, n_ax, n_ay, n_bx, n_by):
            return GraspKind.SQUEEZING
        return None
    if strictly_inside_cone(-wx, -wy, m_ax, m_ay, m_bx, m_by) and strictly_inside_cone(
        wx, wy, n_ax, n_ay, n_bx, n_by
    ):
        return GraspKind.STRETCHING
    return None


def vertex_edge_equilibrium(ring: Ring, m: int, j: int) -> GraspKind | None:
    """The kind of strict equilibrium with fingers at vertex ``m`` and on edge ``j``, if any.

    Edges incident to ``m`` (``j == m`` or ``j == m - 1``) never qualify: the foot of the
    perpendicular from ``m`` on them is ``m`` itself, an end of the edge.
    """
    size = len(ring.xs)
    if j == m or (j + 1) % size == m:
        return None
    ax, ay = ring.xs[j], ring.ys[j]
    dx, dy = ring.xs[(j + 1) % size] - ax, ring.ys[(j + 1) % size] - ay
    px, py = ring.xs[m] - ax, ring.ys[m] - ay
    along = px * dx + py * dy
    if along <= 0 or along >= dx * dx + dy * dy:
        return None
    (cax, cay), (cbx, cby) = ring.cone_a[m], ring.cone_b[m]
    # -nu_j = (d.y, -d.x): the direction from m towards the edge for a squeezing grasp.
    if not strictly_inside_cone(dy, -dx, cax, cay, cbx, cby):
        return None
    side = dx * py - dy * px
    if side > 0:
        return GraspKind.SQUEEZING
    if side < 0:
        return GraspKind.STRETCHING
    return None


def edge_edge_equilibrium(ring: Ring, a: int, b: int) -> GraspKind | None:
    """The kind of strict equilibrium family with fingers on edges ``a != b``, if any."""
    size = len(ring.xs)
    ax, ay = ring.xs[a], ring.ys[a]
    dx, dy = ring.xs[(a + 1) % size] - ax, ring.ys[(a + 1) % size] - ay
    bx, by = ring.xs[b], ring.ys[b]
    ex, ey = ring.xs[(b + 1) % size] - bx, ring.ys[(b + 1) % size] - by
    if dx * ey - dy * ex != 0 or dx * ex + dy * ey >= 0:
        return None  # not antiparallel
    # Project b's ends on a's direction, measured from a's start: a covers [0, |d|^2],
    # b runs backwards from `start` down to `stop`.
    start = (bx - ax) * dx + (by - ay) * dy
    stop = start + ex * dx + ey * dy
    if min(dx * dx + dy * dy, start) <= max(0, stop):
        return None  # projections do not overlap in a segment of positive length
    side = dx * (by - ay) - dy * (bx - ax)
    if side > 0:
        return GraspKind.SQUEEZING
    if side < 0:
        return GraspKind.STRETCHING
    return None
