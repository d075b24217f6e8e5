"""``exactcap fuzz``: a user's float grasp function against the exact core (hypothesis)."""

from __future__ import annotations

import argparse

from exactcap.cli.common import EXIT_OK, Commands, type_list
from exactcap.errors import InputError

__all__ = ["add_parser", "run"]


def add_parser(commands: Commands) -> argparse.ArgumentParser:
    """Add ``exactcap fuzz`` and its options to the subcommands."""
    fuzz_parser = commands.add_parser(
        "fuzz",
        help="fuzz a float grasp function against the exact core",
        description=(
            "Fuzz MODULE:FUNCTION, a function from a list of (x, y) floats to a list of "
            "grasps ({'type': 1, 'features': [{'vertex': 2}, {'vertex': 7}]}, see "
            "exactcap.fuzz), against the exact core; print the shrunk counterexample with "
            "the exact reason. Exit status 0 when nothing was found, 1 when a disagreement "
            "was found."
        ),
    )
    fuzz_parser.add_argument("function", metavar="MODULE:FUNCTION")
    fuzz_parser.add_argument("--max-examples", type=int, default=200)
    fuzz_parser.add_argument("--family", default="all", help="polygon family (default: all)")
    fuzz_parser.add_argument("--oracle", choices=["doubles", "exact-input"], default="doubles")
    fuzz_parser.add_argument("--types", default="1,2", help="grasp types to compare, e.g. 1,2")
    fuzz_parser.add_argument(
        "--kinds", default="squeezing", help="kinds to compare: squeezing, stretching or both"
    )
    fuzz_parser.add_argument("--seed", type=int, default=0)
    return fuzz_parser


def run(arguments: argparse.Namespace) -> int:
    """Fuzz the user's function; print the report."""
    try:
        from exactcap.robustness.fuzz import FAMILIES, fuzz, load_function
    except ImportError as error:
        raise InputError(str(error)) from None

    if arguments.family not in FAMILIES:
        raise InputError(
            f"unknown family {arguments.family!r} (choose from {', '.join(sorted(FAMILIES))})"
        )
    if arguments.max_examples < 1:
        raise InputError(f"--max-examples must be at least 1, got {arguments.max_examples}")
    types = type_list(arguments.types)
    kinds = arguments.kinds.split(",")
    if not set(kinds) <= {"squeezing", "stretching"}:
        raise InputError(f"--kinds takes squeezing and/or stretching, got {arguments.kinds!r}")
    function = load_function(arguments.function)
    report = fuzz(
        function,
        polygons=FAMILIES[arguments.family](),
        max_examples=arguments.max_examples,
        oracle=arguments.oracle,
        types=types,
        kinds=kinds,
        seed=arguments.seed,
    )
    print(report)
    return 1 if report.found else EXIT_OK
