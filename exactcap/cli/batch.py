"""``exactcap batch``: a folder or a JSON Lines file of polygons, resumably, on every core."""

from __future__ import annotations

import argparse
import sys

from exactcap.cli.common import EXIT_OK, Commands, radius_option
from exactcap.errors import InputError

__all__ = ["add_parser", "run"]


def add_parser(commands: Commands) -> argparse.ArgumentParser:
    """Add ``exactcap batch`` and its options to the subcommands."""
    batch_parser = commands.add_parser(
        "batch",
        help="analyse a folder or a JSON Lines file of polygons, resumably, on every core",
        description=(
            "Analyse every polygon of INPUT (a folder of .json files, or a JSON Lines file) "
            "into OUTPUT, a JSON Lines file of one record per input in input order. Rerunning "
            "resumes where an interrupted run stopped. Exit status 0 when every polygon was "
            "analysed, 1 when some are error records."
        ),
    )
    batch_parser.add_argument("input", help="folder of polygon files, or a .jsonl file")
    batch_parser.add_argument("-o", "--output", required=True, help="JSON Lines output")
    batch_parser.add_argument("--engine", choices=["process", "dask"], default="process")
    batch_parser.add_argument("--workers", type=int, help="processes (default: every core)")
    batch_parser.add_argument(
        "--scheduler", help="Dask scheduler address (default: a LocalCluster)"
    )
    batch_parser.add_argument("--merge-collinear", action="store_true")
    batch_parser.add_argument(
        "--stretching", choices=["immobilizing", "all", "none"], default="immobilizing"
    )
    batch_parser.add_argument("--max-vertices", type=int, default=100_000)
    batch_parser.add_argument(
        "--radius", default="0", help="finger radius as for analyse (default 0: point fingers)"
    )
    batch_parser.add_argument("--progress", action=argparse.BooleanOptionalAction, default=None)
    return batch_parser


def run(arguments: argparse.Namespace) -> int:
    """Run the batch; print the summary on stderr."""
    from exactcap.batch import BatchOptions, run_batch
    from exactcap.inputs.limits import Limits

    if arguments.workers is not None and arguments.workers < 1:
        raise InputError(f"--workers must be at least 1, got {arguments.workers}")
    options = BatchOptions(
        merge_collinear=arguments.merge_collinear,
        stretching=arguments.stretching,
        limits=Limits(max_vertices=arguments.max_vertices),
        radius=radius_option(arguments.radius),
    )
    summary = run_batch(
        arguments.input,
        arguments.output,
        options,
        engine=arguments.engine,
        workers=arguments.workers,
        scheduler=arguments.scheduler,
        progress=arguments.progress,
    )
    print(f"exactcap batch: {summary}", file=sys.stderr)
    return EXIT_OK if summary.errors == 0 else 1
