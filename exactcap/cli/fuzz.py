"""``exactcap fuzz``: a user's float grasp function against the exact core (hypothesis)."""

from __future__ import annotations

import argparse
import sys
from pathlib import Path

from exactcap.cli.common import EXIT_OK, Commands, add_radius_option, bounded_int, type_list
from exactcap.errors import InputError

__all__ = ["add_parser", "run"]

EXIT_FOUND = 1


def add_parser(commands: Commands) -> argparse.ArgumentParser:
    """Add ``exactcap fuzz`` and its options to the subcommands."""
    fuzz_parser = commands.add_parser(
        "fuzz",
        help="fuzz a float grasp function against the exact core",
        description=(
            "Fuzz MODULE:FUNCTION, a function from a list of (x, y) floats (and, with "
            "--radius, the radius as a float) to a list of grasps ({'type': 1, 'features': "
            "[{'vertex': 2}, {'vertex': 7}]}, see exactcap.fuzz), against the exact core. "
            "Each disagreement is decisive (beyond the float error bound: a logic bug) or "
            "within rounding; the search goes on until a decisive one or a failure of the "
            "function (an exception, malformed output) and prints each shrunk "
            "counterexample as an exact polygon file. Exit status 0 when nothing was found, "
            "1 when something was (or most polygons had to be skipped), 2 on bad usage."
        ),
    )
    fuzz_parser.add_argument(
        "function",
        metavar="MODULE:FUNCTION",
        help="your float grasp function, importable from the current folder",
    )
    fuzz_parser.add_argument(
        "--max-examples",
        type=bounded_int(1, 10_000_000),
        default=200,
        help="polygons to try (default 200)",
    )
    fuzz_parser.add_argument("--family", default="all", help="polygon family (default: all)")
    fuzz_parser.add_argument(
        "--oracle",
        choices=["doubles", "exact-input"],
        default="doubles",
        help="compare with the exact analysis of the doubles the function saw (default) "
        "or of the exact input",
    )
    fuzz_parser.add_argument("--types", default="1,2", help="grasp types to compare, e.g. 1,2")
    fuzz_parser.add_argument(
        "--kinds",
        default="squeezing",
        help="kinds to compare: squeezing, stretching or both (default squeezing)",
    )
    add_radius_option(fuzz_parser, "disc finger radius (exact rational; default 0: point fingers)")
    fuzz_parser.add_argument("--seed", type=int, default=0, help="pins the run (default 0)")
    fuzz_parser.add_argument(
        "--allow-rounding",
        action="store_true",
        help="exit 0 when every disagreement is within rounding",
    )
    fuzz_parser.add_argument(
        "--save", metavar="DIR", help="write the counterexamples and report.json into DIR"
    )
    fuzz_parser.add_argument(
        "--replay",
        metavar="FILE",
        help="compare the function on one saved counterexample instead of searching",
    )
    fuzz_parser.add_argument("--json", action="store_true", help="machine-readable report")
    return fuzz_parser


def _kinds(text: str) -> list[str]:
    kinds = text.split(",")
    if kinds == ["both"]:
        return ["squeezing", "stretching"]
    if not kinds or not set(kinds) <= {"squeezing", "stretching"}:
        raise InputError(f"--kinds takes squeezing, stretching or both, got {text!r}")
    return kinds


def run(arguments: argparse.Namespace) -> int:
    """Fuzz the user's function (or replay one counterexample); print the report."""
    try:
        from exactcap.robustness.fuzz import FAMILIES, fuzz, load_function, replay
    except ImportError as error:  # hypothesis is not installed: the message says how
        raise InputError(str(error)) from None
    from hypothesis import settings

    from exactcap.reports.formatting import dumps

    if arguments.family not in FAMILIES:
        raise InputError(
            f"unknown family {arguments.family!r} (choose from {', '.join(sorted(FAMILIES))})"
        )
    options = {
        "types": type_list(arguments.types),
        "kinds": _kinds(arguments.kinds),
        "radius": arguments.radius,
        "oracle": arguments.oracle,
    }
    function = load_function(arguments.function)
    if arguments.replay is not None:
        comparison = replay(function, Path(arguments.replay), **options)
        print(comparison if comparison.status != "agree" else comparison.summary())
        return EXIT_OK if comparison else EXIT_FOUND
    report = fuzz(
        function,
        polygons=FAMILIES[arguments.family](),
        settings=settings(database=None, deadline=None),
        max_examples=arguments.max_examples,
        seed=arguments.seed,
        allow_rounding=arguments.allow_rounding,
        save=arguments.save,
        **options,
    )
    if arguments.json:
        sys.stdout.write(dumps(report.document()))
    else:
        print(report)
        if report.saved:
            replay_line = f"{arguments.function} --replay {report.saved[0]} {_flags(arguments)}"
            print(f"replay: exactcap fuzz {replay_line}")
    return EXIT_OK if report else EXIT_FOUND


def _flags(arguments: argparse.Namespace) -> str:
    """The options that change a comparison, as given (for the replay line)."""
    from exactcap.arithmetic.rationals import format_rational

    flags = [f"--types {arguments.types}", f"--kinds {arguments.kinds}"]
    if arguments.radius:
        flags.append(f"--radius {format_rational(arguments.radius)}")
    if arguments.oracle != "doubles":
        flags.append(f"--oracle {arguments.oracle}")
    return " ".join(flags)
