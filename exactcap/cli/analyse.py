"""``exactcap analyse``: every equilibrium grasp of a polygon, ranked, in text or JSON.

Point fingers by default (the exact core, or ``--engine float`` for the float twin),
disc fingers with ``--radius``, and the whole-polygon openings with ``--global``.
"""

from __future__ import annotations

import argparse
import sys
from fractions import Fraction
from typing import TYPE_CHECKING

from exactcap.cli.common import (
    EXIT_OK,
    Commands,
    add_polygon_options,
    add_radius_option,
    add_selection_options,
    add_stretching_option,
    bounded_int,
    exact_number,
    limits_of,
    selection_of,
)
from exactcap.errors import InputError
from exactcap.inputs.polygon_files import load_polygon

if TYPE_CHECKING:
    from exactcap.cages.disc_capture import DiscCapture
    from exactcap.cages.disc_convergence import DiscBrackets
    from exactcap.geometry.polygon import Polygon

__all__ = ["add_parser", "run"]


def add_parser(commands: Commands) -> argparse.ArgumentParser:
    """Add ``exactcap analyse`` and its options to the subcommands."""
    analyse_parser = commands.add_parser(
        "analyse",
        aliases=["analyze"],
        help="find every equilibrium grasp and rank the immobilizing ones",
        description=(
            "Find every strict equilibrium grasp of a polygon for point fingers, classify it "
            "(types 1-6), and rank the immobilizing squeezing grasps by the width of their "
            "capturing interval (Sudsang et al., Section IV-B). Everything is decided exactly."
        ),
    )
    add_polygon_options(analyse_parser, help='polygon file: {"vertices": [[x, y], ...]}')
    output = analyse_parser.add_mutually_exclusive_group()
    output.add_argument("--json", action="store_true", help="machine-readable output")
    output.add_argument(
        "--jsonl",
        action="store_true",
        help="JSON Lines, streamed in bounded memory: a header line, one grasp a line in the "
        "order found (not ranked), a counts line",
    )
    add_stretching_option(analyse_parser)
    add_selection_options(analyse_parser)
    add_radius_option(
        analyse_parser,
        "finger radius, an exact rational such as 1/10 or 0.25 (default 0: point fingers); "
        "r > 0 analyses the grasps of the grown boundary",
    )
    analyse_parser.add_argument(
        "--global",
        dest="global_openings",
        action="store_true",
        help=(
            "also compute, over the whole polygon, each immobilizing grasp's capture and "
            "convergence openings (squeezing) or release opening (stretching), exactly"
        ),
    )
    analyse_parser.add_argument(
        "--full-exact",
        action="store_true",
        help="with --radius, print every exact value in full in text (long nested surds are "
        "otherwise shown rounded, marked ~; JSON always has them)",
    )
    analyse_parser.add_argument(
        "--tolerance",
        type=exact_number("--tolerance"),
        default=None,
        help=(
            "with --radius and --global: refine each capture bracket until upper - lower <= "
            "TOLERANCE * upper (an exact rational in (0, 1), default 1e-9)"
        ),
    )
    analyse_parser.add_argument(
        "--arc-samples",
        type=bounded_int(0, 1 << 16),
        default=None,
        help=(
            "with --radius and --global: how many arc samples the refinement of the capture "
            "and release brackets may add (default 256); more narrows the brackets, each "
            "round costs two sweeps over the polygon and the samples"
        ),
    )
    analyse_parser.add_argument(
        "--engine",
        choices=["exact", "float"],
        default="exact",
        help="exact (default), or the float64 twin on the nearest doubles (for comparison)",
    )
    return analyse_parser


def run(arguments: argparse.Namespace) -> int:
    """Analyse one polygon: point fingers (exact or the float twin) or disc fingers."""
    from exactcap.grasps.analysis import analyse
    from exactcap.reports.grasps import write_analysis_json, write_report

    radius = arguments.radius
    if arguments.global_openings and arguments.engine == "float":
        raise InputError("--global needs the exact engine")
    if arguments.full_exact and radius == 0:
        raise InputError("--full-exact is for disc fingers (--radius R)")
    if arguments.tolerance is not None and not (radius > 0 and arguments.global_openings):
        raise InputError("--tolerance is for disc fingers with --global (--radius R --global)")
    if arguments.arc_samples is not None and not (radius > 0 and arguments.global_openings):
        raise InputError("--arc-samples is for disc fingers with --global (--radius R --global)")
    if arguments.tolerance is not None and not 0 < arguments.tolerance < 1:
        raise InputError(f"--tolerance must be in (0, 1), not {arguments.tolerance}")
    if arguments.jsonl and (radius > 0 or arguments.engine == "float" or arguments.global_openings):
        raise InputError(
            "--jsonl streams the exact point-finger search: no --radius, --engine float or --global"
        )
    if arguments.jsonl and arguments.top:
        raise InputError("--top needs the ranking, and --jsonl streams unranked: use --json")
    types, stretching = selection_of(arguments)
    polygon = load_polygon(
        arguments.polygon, merge_collinear=arguments.merge_collinear, limits=limits_of(arguments)
    )
    if radius > 0:
        return _run_disc(polygon, radius, arguments, types)
    if arguments.engine == "float":
        if types is not None or arguments.top:
            raise InputError(
                "--engine float lists every grasp: no --types, --immobilizing or --top"
            )
        return _run_float(polygon, arguments)
    if arguments.jsonl:
        from exactcap.grasps.analysis import iter_tables
        from exactcap.reports.grasps import write_analysis_jsonl

        searched = frozenset(range(1, 7)) if types is None else types
        tables = iter_tables(polygon, include_stretching=stretching, types=searched)
        write_analysis_jsonl(polygon, tables, sys.stdout.write, stretching, searched)
        return EXIT_OK
    analysis = analyse(polygon, include_stretching=stretching, types=types)
    limit = arguments.top or None
    results = None
    if arguments.global_openings:
        from exactcap.cages.analysis import global_results

        results = global_results(analysis)
    if arguments.json:
        write_analysis_json(analysis, sys.stdout.write, limit, results)
    else:
        write_report(analysis, sys.stdout.write, results, limit)
    return EXIT_OK


def _run_disc(
    polygon: Polygon,
    radius: Fraction,
    arguments: argparse.Namespace,
    types: frozenset[int] | None,
) -> int:
    from exactcap.discs.grasps import analyse_disc, select_grasps
    from exactcap.reports.discs import disc_document, render_disc_report
    from exactcap.reports.formatting import dumps

    if arguments.engine == "float":
        raise InputError(
            "--engine float has no disc fingers yet: use --radius 0 or the exact engine"
        )
    whole = analyse_disc(polygon, radius, include_stretching=arguments.stretching != "none")
    analysis = whole
    if types is not None or arguments.immobilizing or arguments.top:
        analysis = select_grasps(whole, types, arguments.immobilizing, arguments.top or None)
    brackets: DiscBrackets | None = None
    releases: list[DiscCapture] = []
    if arguments.global_openings:
        from exactcap.cages.disc_capture import DEFAULT_SAMPLES, DEFAULT_TOLERANCE
        from exactcap.cages.disc_convergence import disc_brackets
        from exactcap.cages.disc_minima import local_minima
        from exactcap.cages.disc_release import disc_releases

        tolerance = arguments.tolerance or DEFAULT_TOLERANCE
        samples = DEFAULT_SAMPLES if arguments.arc_samples is None else arguments.arc_samples
        # every basin counts for convergence, listed or not: minima of the whole analysis
        brackets = disc_brackets(
            analysis, minima=local_minima(whole), tolerance=tolerance, max_samples=samples
        )
        releases = disc_releases(analysis, tolerance=tolerance, max_samples=samples)
    if arguments.json:
        document = disc_document(analysis)
        if brackets is not None:
            from exactcap.reports.disc_capture import attach_captures

            attach_captures(document, analysis, brackets.captures, releases, brackets.convergences)
        sys.stdout.write(dumps(document))
    else:
        sys.stdout.write(render_disc_report(analysis, full_exact=arguments.full_exact))
        if brackets is not None:
            from exactcap.reports.disc_capture import (
                render_capture_table,
                render_convergence_table,
                render_release_table,
            )

            sys.stdout.write(render_capture_table(analysis, brackets.captures))
            sys.stdout.write(render_convergence_table(analysis, brackets.convergences))
            sys.stdout.write(render_release_table(analysis, releases))
    return EXIT_OK


def _run_float(polygon: Polygon, arguments: argparse.Namespace) -> int:
    from exactcap.arithmetic.radicals import nearest_float
    from exactcap.reports.formatting import dumps
    from exactcap.reports.twin import float_analysis_document, render_float_report
    from exactcap.robustness.float_twin import float_analyse

    kept = sorted(polygon.ring.user_vertex)
    if len(kept) != len(polygon):
        raise InputError("--engine float does not merge collinear vertices; remove them first")
    doubles = [(nearest_float(x), nearest_float(y)) for x, y in polygon.vertices]
    analysis = float_analyse(doubles, include_stretching=arguments.stretching)
    if arguments.json:
        sys.stdout.write(dumps(float_analysis_document(analysis, polygon)))
    else:
        sys.stdout.write(render_float_report(analysis, polygon))
    return EXIT_OK
