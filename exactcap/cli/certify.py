"""``exactcap certify``: claimed grasps checked exactly, written as a re-checkable certificate."""

from __future__ import annotations

import argparse

from exactcap.cli.common import (
    EXIT_OK,
    Commands,
    add_max_vertices_option,
    exact_number,
    limits_of,
)
from exactcap.errors import InputError
from exactcap.files import check_writable_target, refuse_inputs, write_atomically
from exactcap.inputs.polygon_files import decode_text, polygon_from_bytes, read_input
from exactcap.reports.formatting import dumps, printable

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
            "opening range inside the capturing interval (disc fingers when a claim has a "
            "radius; the whole polygon's capture opening with --global). Writes a certificate "
            "with every witness; exit status 0 when every claim holds, 1 when any fails."
        ),
    )
    certify_parser.add_argument("polygon", help="polygon file")
    certify_parser.add_argument("grasps", help="claimed grasps file")
    certify_parser.add_argument("-o", "--output", required=True, help="certificate file to write")
    certify_parser.add_argument(
        "--tolerance",
        type=exact_number("--tolerance"),
        help="absolute tolerance for matching finger coordinates (exact number; default "
        "1e-9 times the bounding-box diagonal)",
    )
    certify_parser.add_argument(
        "--global",
        dest="whole_polygon",
        action="store_true",
        help="certify the whole-polygon capture opening d+ of every immobilizing squeezing "
        "point-finger claim (free-space triangulation, caged component, escape chain) and "
        "the release opening d- of every immobilizing stretching one; needed by claims "
        "asking 'capture', 'caged', 'converges', 'release' or 'held'",
    )
    certify_parser.add_argument(
        "--report",
        metavar="REVIEW.html",
        help="also write a self-contained review page: the polygon, every claim drawn, its "
        "verdict and reasons, the certificate's hash and the command that re-verifies it",
    )
    add_max_vertices_option(certify_parser)
    return certify_parser


def run(arguments: argparse.Namespace) -> int:
    """Certify the claims, write the certificate atomically, print each verdict.

    The output may not be one of the inputs; the inputs are read once, and the bytes
    hashed into the certificate are the bytes parsed.
    """
    import hashlib

    from exactcap.certificates.certify import certify, parse_claims
    from exactcap.inputs.exact_json import parse_json

    refuse_inputs(arguments.output, [arguments.polygon, arguments.grasps], "certificate")
    check_writable_target(arguments.output)
    if arguments.report is not None:
        inputs = [arguments.polygon, arguments.grasps, arguments.output]
        refuse_inputs(arguments.report, inputs, "review document")
        check_writable_target(arguments.report)
    limits = limits_of(arguments)
    polygon_bytes = read_input(arguments.polygon, limits)
    polygon = polygon_from_bytes(polygon_bytes, arguments.polygon, limits=limits)
    grasps_bytes = read_input(arguments.grasps)
    where = arguments.grasps
    try:
        claims, tolerance = parse_claims(parse_json(decode_text(grasps_bytes, where)))
        if not claims:
            raise InputError("the grasp list claims nothing: there is nothing to certify")
        if arguments.tolerance is not None:
            tolerance = arguments.tolerance
        certificate = certify(
            polygon,
            claims,
            polygon_sha256=hashlib.sha256(polygon_bytes).hexdigest(),
            grasps_sha256=hashlib.sha256(grasps_bytes).hexdigest(),
            tolerance=tolerance,
            cages=arguments.whole_polygon,
        )
    except InputError as error:
        raise error.at(where) from None
    write_atomically(arguments.output, dumps(certificate))
    if arguments.report is not None:
        from exactcap.certificates.review import review_page

        write_atomically(arguments.report, review_page(certificate, arguments.output))
    for entry in certificate["claims"]:
        label = f"claim {entry['index']}" + (f" ({entry['id']})" if entry["id"] else "")
        reasons = "; ".join(entry["reasons"])
        print(printable(f"{label}: {entry['verdict']}" + (f": {reasons}" if reasons else "")))
    summary = certificate["summary"]
    print(
        printable(
            f"{summary['hold']} of {summary['claims']} claims hold; certificate: {arguments.output}"
        )
    )
    return EXIT_OK if summary["fail"] == 0 else 1
