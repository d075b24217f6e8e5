"""``exactcap check``: the float twin against the exact core, every decision certified or not."""

from __future__ import annotations

import argparse
import sys

from exactcap.cli.common import (
    Commands,
    add_polygon_options,
    add_radius_option,
    add_selection_options,
    add_stretching_option,
    bounded_int,
    limits_of,
    selection_of,
)
from exactcap.errors import InputError
from exactcap.inputs.polygon_files import load_polygon
from exactcap.reports.formatting import dumps

__all__ = ["add_parser", "run"]


def add_parser(commands: Commands) -> argparse.ArgumentParser:
    """Add ``exactcap check`` and its options to the subcommands."""
    check_parser = commands.add_parser(
        "check",
        help="compare the float twin with the exact core and certify every float decision",
        description=(
            "Run the exact analysis and its float64 twin (on the nearest doubles of the "
            "coordinates) and report every disagreement, the errors of the twin's intervals "
            "and rankings, and for each grasp whether the float answer is certified, fragile "
            "or wrong. Exit status 0 when every float decision is certified, 1 otherwise."
        ),
    )
    add_polygon_options(check_parser)
    check_parser.add_argument("--json", action="store_true", help="machine-readable output")
    check_parser.add_argument(
        "--eps", type=float, default=0.0, help="the twin's tolerance for strict tests (default 0)"
    )
    add_stretching_option(check_parser)
    add_selection_options(check_parser)
    check_parser.add_argument(
        "--all",
        action="store_true",
        dest="list_all",
        help="list every grasp with its decisions (default: a summary and what is not certified)",
    )
    check_parser.add_argument(
        "--max-listed",
        type=bounded_int(0, 1_000_000),
        default=20,
        help="how many uncertified candidates to list in text (default 20)",
    )
    add_radius_option(
        check_parser, "finger radius (exact rational, default 0); r > 0 checks the disc-finger twin"
    )
    return check_parser


def run(arguments: argparse.Namespace) -> int:
    """Check the float twin of one polygon (point or disc fingers) against the exact core."""
    from exactcap.reports.check import check_document, render_check
    from exactcap.robustness.checker import check

    if not (arguments.eps >= 0 and arguments.eps != float("inf")):
        raise InputError(f"--eps must be a finite number >= 0, got {arguments.eps}")
    radius = arguments.radius
    polygon = load_polygon(
        arguments.polygon, merge_collinear=arguments.merge_collinear, limits=limits_of(arguments)
    )
    if radius > 0:
        from exactcap.reports.disc_check import disc_check_document, render_disc_check
        from exactcap.robustness.disc_checker import check_disc

        if arguments.eps:
            raise InputError("--eps applies to point fingers only: the disc twin has no tolerance")
        if arguments.types or arguments.immobilizing or arguments.top or arguments.list_all:
            raise InputError("--types, --immobilizing, --top and --all apply to point fingers only")
        disc_report = check_disc(polygon, radius, include_stretching=arguments.stretching != "none")
        if arguments.json:
            sys.stdout.write(dumps(disc_check_document(disc_report)))
        else:
            sys.stdout.write(render_disc_check(disc_report, arguments.max_listed))
        return disc_report.exit_code
    types, stretching = selection_of(arguments)
    report = check(
        polygon,
        eps=arguments.eps,
        include_stretching=stretching,
        max_listed=arguments.max_listed,
        types=types,
        top=arguments.top,
    )
    if arguments.json:
        sys.stdout.write(dumps(check_document(report, arguments.list_all)))
    else:
        sys.stdout.write(render_check(report, arguments.list_all))
    return report.exit_code
