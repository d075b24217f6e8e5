"""``exactcap plot``: the polygon with its grasps and capturing intervals (PNG, SVG, PDF)."""

from __future__ import annotations

import argparse
import sys

from exactcap.cli.common import (
    EXIT_OK,
    Commands,
    add_polygon_options,
    add_radius_option,
    add_stretching_option,
    bounded_int,
    limits_of,
    type_list,
)
from exactcap.errors import InputError
from exactcap.files import check_writable_target, refuse_inputs, write_atomically
from exactcap.inputs.polygon_files import load_polygon
from exactcap.reports.formatting import printable

__all__ = ["add_parser", "run"]


def add_parser(commands: Commands) -> argparse.ArgumentParser:
    """Add ``exactcap plot`` and its options to the subcommands."""
    plot_parser = commands.add_parser(
        "plot",
        help="draw the polygon with its grasps and capturing intervals (PNG, SVG or PDF)",
        description=(
            "Draw the polygon with its best grasps as in the paper's Fig. 8: the fingers of "
            "the immobilizing configuration as circles, the largest opening D* as a solid "
            "segment on the grasp axis. Colours are grasp types, or the float checker's "
            "verdicts with --colour-by verdict."
        ),
    )
    add_polygon_options(plot_parser)
    plot_parser.add_argument("-o", "--output", required=True, help="figure: .png, .svg or .pdf")
    plot_parser.add_argument(
        "--grasps",
        choices=["ranked", "all"],
        default="ranked",
        help="ranked: immobilizing squeezing grasps, widest interval first (default); "
        "all: every grasp in output order",
    )
    plot_parser.add_argument(
        "--top",
        type=bounded_int(0, 1_000_000),
        default=3,
        help="how many grasps to draw (default 3; 0 for all)",
    )
    plot_parser.add_argument("--types", help="only these grasp types, e.g. 1 or 1,2")
    plot_parser.add_argument(
        "--colour-by",
        "--color-by",
        choices=["type", "verdict"],
        default="type",
        help="type (default), or verdict: run the checker and draw every grasp it judged, "
        "coloured certified, fragile or wrong (--grasps, --top and --types do not apply)",
    )
    plot_parser.add_argument("--size", default="800x600", help="WIDTHxHEIGHT pixels (800x600)")
    plot_parser.add_argument(
        "--dpi", type=bounded_int(1, 2400), default=100, help="dots per inch (default 100)"
    )
    plot_parser.add_argument("--label-vertices", action="store_true", help="number the vertices")
    add_radius_option(
        plot_parser,
        "finger radius (default 0); r > 0 draws the grown boundary and the finger discs",
    )
    add_stretching_option(plot_parser)
    return plot_parser


def _size(text: str) -> tuple[int, int]:
    """``--size WxH`` in pixels."""
    width, _, height = text.lower().partition("x")
    if not (width.isdigit() and height.isdigit() and int(width) > 0 and int(height) > 0):
        raise InputError(f"--size must be WIDTHxHEIGHT in pixels, such as 800x600, got {text!r}")
    if int(width) > 20000 or int(height) > 20000:
        raise InputError(f"--size {text} is too large (at most 20000 pixels a side)")
    return int(width), int(height)


def run(arguments: argparse.Namespace) -> int:
    """Draw the figure atomically: whole or not at all, never over the polygon file."""
    from pathlib import Path

    output = Path(arguments.output)
    if output.suffix.lower() not in {".png", ".svg", ".pdf"}:
        raise InputError(f"{output}: the figure must be a .png, .svg or .pdf file")
    refuse_inputs(output, [arguments.polygon], "figure")
    check_writable_target(output)
    size = _size(arguments.size)
    types = None if arguments.types is None else set(type_list(arguments.types))
    try:
        import matplotlib  # noqa: F401  (plotting imports it lazily: check it is there)

        from exactcap.plotting.grasps import plot_analysis, plot_check
    except ImportError as error:
        raise InputError(
            f"exactcap plot needs matplotlib: pip install '.[plot]' in exactcap's folder ({error})"
        ) from None
    from exactcap.grasps.analysis import analyse

    radius = arguments.radius
    polygon = load_polygon(
        arguments.polygon, merge_collinear=arguments.merge_collinear, limits=limits_of(arguments)
    )
    if radius > 0:
        if arguments.colour_by == "verdict" or arguments.grasps == "all":
            raise InputError("with --radius, plot draws the immobilizing grasps coloured by type")
        from exactcap.discs.grasps import analyse_disc
        from exactcap.plotting.discs import plot_disc_analysis

        discs = analyse_disc(polygon, radius, include_stretching=arguments.stretching != "none")

        def draw(path: Path) -> None:
            plot_disc_analysis(
                discs,
                path,
                top=arguments.top or None,
                types=types,
                size=size,
                dpi=arguments.dpi,
                label_vertices=arguments.label_vertices,
            )

    elif arguments.colour_by == "verdict":
        from exactcap.robustness.checker import check

        report = check(polygon, include_stretching=arguments.stretching)

        def draw(path: Path) -> None:
            plot_check(report, path, size=size, dpi=arguments.dpi)

    else:
        analysis = analyse(polygon, include_stretching=arguments.stretching)

        def draw(path: Path) -> None:
            plot_analysis(
                analysis,
                path,
                grasps=arguments.grasps,
                top=arguments.top or None,
                types=types,
                size=size,
                dpi=arguments.dpi,
                label_vertices=arguments.label_vertices,
            )

    write_atomically(output, draw)
    print(printable(f"exactcap plot: wrote {output}"), file=sys.stderr)
    return EXIT_OK
