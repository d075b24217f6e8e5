"""The machine-checked proofs hold, and each fails when its claim is altered."""

from __future__ import annotations

import pytest
import sympy

from proofs import (
    MODULES,
    capture_pieces,
    cone,
    convex_convex,
    convex_escape,
    disc_bracket,
    disc_convergence,
    disc_release,
    dstar_bound,
    endpoints,
    grown_boundary,
    lemma1,
    rounding_test,
    type2_reduction,
)
from proofs.support import ProofFailure, cross, dot, sub


@pytest.mark.parametrize("module", MODULES)
def test_proof_holds(module) -> None:
    assert module.verify()


def test_cone_fails_with_swapped_coefficients() -> None:
    with pytest.raises(ProofFailure, match="w = alpha a \\+ beta b"):
        cone.verify(alpha=lambda a, b, w: cross(a, w) / cross(a, b))


def test_lemma1_fails_with_wrong_factor() -> None:
    with pytest.raises(ProofFailure, match=r"\(m1 - m\)\.w"):
        lemma1.verify(m1_factor=lambda alpha, beta: alpha)
    with pytest.raises(ProofFailure, match=r"\(m2 - m\)\.w"):
        lemma1.verify(m2_factor=lambda alpha, beta: -alpha)


def test_lemma1_sign_step_fails_for_a_factor_of_unknown_sign() -> None:
    # If the claimed coefficient were not known positive, the sign step cannot be proved.
    with pytest.raises(ProofFailure):
        lemma1.verify(m1_factor=lambda alpha, beta: beta - alpha)


def test_type2_fails_with_wrong_foot() -> None:
    with pytest.raises(ProofFailure, match="moment balance fixes the foot"):
        type2_reduction.verify(foot=lambda m, a, d: dot(sub(m, a), d) / (2 * dot(d, d)))
    with pytest.raises(ProofFailure, match="moment balance fixes the foot"):
        type2_reduction.verify(foot=lambda m, a, d: cross(sub(m, a), d) / dot(d, d))


def test_dstar_bound_fails_with_wrong_expansion() -> None:
    with pytest.raises(ProofFailure, match="expansion"):
        dstar_bound.verify(expansion=lambda n_i, y, m, n, w: dot(w, w) + dot(sub(n_i, n), w))


def test_convex_escape_fails_with_wrong_identity() -> None:
    with pytest.raises(ProofFailure, match="Binet-Cauchy"):
        convex_escape.verify(
            binet=lambda t, nu1, nu2: sympy.Integer(2) * dot(t, t) * cross(nu1, nu2)
        )


def test_disc_release_fails_with_a_wrong_lagrange_identity() -> None:
    with pytest.raises(ProofFailure, match="Lagrange"):
        disc_release.verify(lagrange=lambda delta, y: dot(delta, y) ** 2)


def test_disc_convergence_fails_with_a_wrong_arc_distance() -> None:
    """A claimed distance with the other centre on the arc's side (``- 2 s r cos``) has a
    minimum at the normal: the proof must refuse it."""
    with pytest.raises(ProofFailure, match="along the arc"):
        disc_convergence.verify(
            arc_distance=lambda s, r, theta: s**2 - 2 * s * r * sympy.cos(theta) + r**2
        )


def test_rounding_test_fails_with_bounds_too_small() -> None:
    """The worst corners reach about 2e, 10e and the margin needs 8e: smaller claims fail."""
    with pytest.raises(ProofFailure, match="one root"):
        rounding_test.verify(root_bound=1)
    with pytest.raises(ProofFailure, match="difference of squares"):
        rounding_test.verify(refined_bound=9)
    with pytest.raises(ProofFailure, match="margin"):
        rounding_test.verify(margin=6)


def test_proofs_run_as_a_module() -> None:
    import subprocess
    import sys

    result = subprocess.run(
        [sys.executable, "-m", "proofs"], capture_output=True, text=True, check=True
    )
    assert result.stdout.count("checked") == sum(len(module.verify()) for module in MODULES)


def test_endpoints_fails_with_a_wrong_closed_form() -> None:
    with pytest.raises(ProofFailure, match="closed form"):
        endpoints.verify(
            closed=lambda a, p, q, h, b: (a**2 * q**2 - a * p * q * (h + b)) / (p**2 + q**2)
        )


def test_convex_convex_fails_for_adjacent_corners_and_for_a_concave_corner() -> None:
    with pytest.raises(ProofFailure, match="not strictly inside"):
        convex_convex.verify(corners=(0, 1))  # along an edge of the square: on a cone ray
    dart = [(0, 0), (4, 2), (0, 4), (1, 2)]
    with pytest.raises(ProofFailure, match="not convex"):
        convex_convex.verify(corners=(1, 3), vertices=dart)


def test_convex_convex_agrees_with_the_analysis() -> None:
    from exactcap import Polygon, analyse

    grasps = {
        (int(g.type), tuple(f.index for f in g.features))
        for g in analyse(Polygon(convex_convex.SQUARE)).grasps
    }
    assert (6, (0, 2)) in grasps


def test_grown_boundary_fails_with_a_wrong_far_end_form() -> None:
    # Claiming r^2 t^2 s (1 - s) is wrong as an identity, and r^2 t^2 s (s - 2) is negative.
    with pytest.raises(ProofFailure, match="far end"):
        grown_boundary.verify(far_end=lambda r, t, s: r**2 * t**2 * s * (1 - s))


def test_capture_pieces_fail_with_wrong_claims() -> None:
    with pytest.raises(ProofFailure, match="Hessian eigenvalues"):
        capture_pieces.verify(eigenvalues=(0, 2, 2, 4))
    with pytest.raises(ProofFailure, match="homotopy identity"):
        capture_pieces.verify(homotopy=lambda u, v, t: t * (dot(u, u) - dot(v, v)))
    with pytest.raises(ProofFailure, match="value at t"):
        capture_pieces.verify(segment=lambda a, d, b: cross(d, sub(b, a)) ** 2 / dot(d, d) ** 2)


def test_disc_bracket_fails_with_a_wrong_meeting_point() -> None:
    with pytest.raises(ProofFailure, match="meeting point is on line"):
        disc_bracket.verify(
            meet=lambda u, ru, v, rv: ((ru * v[1] - rv * u[1]) / cross(u, v), (ru - rv) / 2)
        )


def test_disc_bracket_fails_with_a_point_off_the_circle() -> None:
    with pytest.raises(ProofFailure, match="rational points of the circle"):
        disc_bracket.verify(unit=lambda t: ((1 - t**2) / (1 + t**2), t / (1 + t**2)))
