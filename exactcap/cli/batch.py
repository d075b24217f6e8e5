"""``exactcap batch``: a folder or a JSON Lines file of polygons, resumably, on every core."""

from __future__ import annotations

import argparse
import sys

from exactcap.cli.common import (
    EXIT_OK,
    Commands,
    add_max_vertices_option,
    add_quiet_option,
    add_radius_option,
    add_selection_options,
    add_stretching_option,
    bounded_int,
    limits_of,
    seconds,
    selection_of,
)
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
    batch_parser.add_argument(
        "-o",
        "--output",
        required=True,
        help="JSON Lines output (OUTPUT.partial until the last record is in)",
    )
    batch_parser.add_argument(
        "--executor",
        choices=["process", "dask"],
        default=None,
        help="where the polygons are analysed: a local process pool (default) or Dask",
    )
    batch_parser.add_argument(
        "--engine",
        choices=["process", "dask"],
        default=None,
        help="the old name of --executor (still taken)",
    )
    batch_parser.add_argument(
        "--workers",
        type=bounded_int(1, 4096),
        help="processes or Dask workers (default: every core)",
    )
    batch_parser.add_argument(
        "--scheduler", help="Dask scheduler address (default: a LocalCluster)"
    )
    batch_parser.add_argument(
        "--scheduler-timeout",
        type=seconds,
        default=10.0,
        help="seconds to wait for the Dask scheduler to answer (default 10)",
    )
    batch_parser.add_argument(
        "--merge-collinear",
        action="store_true",
        help="merge straight (collinear) vertices instead of refusing them",
    )
    add_stretching_option(batch_parser)
    add_selection_options(batch_parser)
    add_max_vertices_option(batch_parser)
    add_radius_option(batch_parser, "finger radius as for analyse (default 0: point fingers)")
    batch_parser.add_argument(
        "--progress",
        action=argparse.BooleanOptionalAction,
        default=None,
        help="show a progress bar (default: when stderr is a terminal)",
    )
    add_quiet_option(batch_parser)
    return batch_parser


def run(arguments: argparse.Namespace) -> int:
    """Run the batch; print the summary on stderr."""
    from exactcap.batch import BatchOptions, run_batch

    if arguments.engine and arguments.executor and arguments.engine != arguments.executor:
        raise InputError("--engine is the old name of --executor: give one of them")
    if arguments.scheduler is not None and (arguments.executor or arguments.engine) != "dask":
        raise InputError("--scheduler is a Dask scheduler: add --executor dask")
    types, stretching = selection_of(arguments)
    options = BatchOptions(
        merge_collinear=arguments.merge_collinear,
        stretching=stretching,
        limits=limits_of(arguments),
        radius=arguments.radius,
        types=types,
        immobilizing=arguments.immobilizing,
        top=arguments.top or None,
    )
    summary = run_batch(
        arguments.input,
        arguments.output,
        options,
        executor=arguments.executor or arguments.engine or "process",
        workers=arguments.workers,
        scheduler=arguments.scheduler,
        scheduler_timeout=arguments.scheduler_timeout,
        progress=False if arguments.quiet else arguments.progress,
    )
    print(f"exactcap batch: {summary}", file=sys.stderr)
    return EXIT_OK if summary.errors == 0 else 1
