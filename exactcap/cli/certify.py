"""``exactcap certify``: claimed grasps checked exactly, written as a re-checkable certificate."""

from __future__ import annotations

import argparse

from exactcap.cli.common import EXIT_OK, Commands
from exactcap.errors import InputError
from exactcap.inputs.polygon_files import load_polygon
from exactcap.reports.formatting import dumps

__all__ = ["add_parser", "run"]


def add_parser(commands: Commands) -> argparse.ArgumentParser:
    """Add ``exactcap certify`` and its options to the subcommands."""
    certify_parser = commands.add_parser(
        "certify",
        help="certify a list of claimed grasps exactly, writing a re-checkable certificate",
        description=(
            "Check each claimed grasp in GRASPS.json "
            "(exactcap/certificates/schemas/grasps.schema.json) "
            "exactly: an equilibrium of the claimed type that immobilizes, with the intended "
            "opening range inside the capturing interval. Writes a certificate with every "
            "witness; exit status 0 when every claim holds, 1 when any fails."
        ),
    )
    certify_parser.add_argument("polygon", help="polygon file")
    certify_parser.add_argument("grasps", help="claimed grasps file")
    certify_parser.add_argument("-o", "--output", required=True, help="certificate file to write")
    certify_parser.add_argument(
        "--tolerance",
        help="absolute tolerance for matching finger coordinates (exact number; default "
        "1e-9 times the bounding-box diagonal)",
    )
    return certify_parser


def run(arguments: argparse.Namespace) -> int:
    """Certify the claims, write the certificate, print each verdict."""
    import hashlib
    from pathlib import Path

    from exactcap.arithmetic.rationals import to_rational
    from exactcap.certificates.certify import certify, parse_claims
    from exactcap.inputs.exact_json import parse_json

    polygon = load_polygon(arguments.polygon)
    path = Path(arguments.grasps)
    try:
        grasps_bytes = path.read_bytes()
        polygon_bytes = Path(arguments.polygon).read_bytes()
    except OSError as error:
        raise InputError(f"{path}: cannot read: {error.strerror or error}") from None
    try:
        claims, tolerance = parse_claims(parse_json(grasps_bytes.decode("utf-8")))
    except UnicodeDecodeError:
        raise InputError(f"{path}: not UTF-8 text") from None
    except InputError as error:
        raise InputError(f"{path}: {error}") from None
    if arguments.tolerance is not None:
        tolerance = to_rational(arguments.tolerance)
    certificate = certify(
        polygon,
        claims,
        polygon_sha256=hashlib.sha256(polygon_bytes).hexdigest(),
        grasps_sha256=hashlib.sha256(grasps_bytes).hexdigest(),
        tolerance=tolerance,
    )
    try:
        Path(arguments.output).write_text(dumps(certificate))
    except OSError as error:
        raise InputError(f"{arguments.output}: cannot write: {error.strerror or error}") from None
    for entry in certificate["claims"]:
        label = f"claim {entry['index']}" + (f" ({entry['id']})" if entry["id"] else "")
        reasons = "; ".join(entry["reasons"])
        print(f"{label}: {entry['verdict']}" + (f": {reasons}" if reasons else ""))
    summary = certificate["summary"]
    print(f"{summary['hold']} of {summary['claims']} claims hold; certificate: {arguments.output}")
    return EXIT_OK if summary["fail"] == 0 else 1
