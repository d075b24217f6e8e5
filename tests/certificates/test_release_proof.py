"""The release certificate's proof module holds, and fails when its claims are altered."""

from __future__ import annotations

import pytest

from proofs import MODULES, release_certificate
from proofs.support import ProofFailure, dot, sub


def test_release_proof_holds_and_runs_with_the_others() -> None:
    steps = release_certificate.verify()
    assert [step[:2] for step in steps] == ["1.", "2."]
    assert release_certificate in MODULES


def test_release_proof_fails_with_a_wrong_ray_factor() -> None:
    with pytest.raises(ProofFailure, match=r"1\. the ray's distance"):
        release_certificate.verify(factor=lambda t: 1 + t)
    # The identity would hold for a shrinking factor only with another ray: not this one.
    with pytest.raises(ProofFailure, match=r"1\. the ray's distance"):
        release_certificate.verify(factor=lambda t: (1 - t) ** 2)


def test_release_proof_fails_with_a_wrong_remainder() -> None:
    def half(x1, x2, y1, y2):
        gap = sub(sub(y1, y2), sub(x1, x2))
        return dot(gap, gap) / 2

    with pytest.raises(ProofFailure, match=r"2\. remainder"):
        release_certificate.verify(remainder=half)
