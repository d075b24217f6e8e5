"""``exactcap verify``: a certificate re-checked by the standard-library-only verifier."""

from __future__ import annotations

import argparse

from exactcap.cli.common import Commands

__all__ = ["add_parser", "run"]


def add_parser(commands: Commands) -> argparse.ArgumentParser:
    """Add ``exactcap verify`` and its options to the subcommands."""
    verify_parser = commands.add_parser(
        "verify",
        help="re-check a certificate from scratch (standard-library-only verifier)",
        description="Re-check every witness of a certificate with "
        "exactcap/certificates/verify.py, which imports nothing else of exactcap. "
        "Exit status 0 when it verifies, 1 when not.",
    )
    verify_parser.add_argument("certificate", help="certificate file")
    return verify_parser


def run(arguments: argparse.Namespace) -> int:
    """Run the standalone verifier on the certificate."""
    from exactcap.certificates.verify import main as verify_main

    return verify_main([arguments.certificate])
