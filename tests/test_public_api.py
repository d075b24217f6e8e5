"""Every documented import works, and names the same object as the module that defines it.

The documented paths: everything in ``exactcap.__all__``; the public modules
``exactcap.strategies``, ``exactcap.fuzz``, ``exactcap.plotting``, ``exactcap.interop``,
``exactcap.glyphs``, ``exactcap.verify`` (also as ``python -m``), ``exactcap.analysis``
(``iter_tables``) and ``exactcap.cli`` (also as ``python -m``); and every dotted
``exactcap.`` name the README mentions.
"""

from __future__ import annotations

import importlib
import re
import subprocess
import sys
from pathlib import Path

import pytest

import exactcap
from tests.helpers import ROOT

#: Public path -> (names it documents, the module that defines them).
FACADES = {
    "exactcap.analysis": (["Analysis", "analyse", "iter_tables"], "exactcap.grasps.analysis"),
    "exactcap.fuzz": (
        ["FAMILIES", "Comparison", "Disagreement", "Evidence", "Finding", "FuzzReport",
         "MalformedOutputError", "assert_agrees", "compare", "exact_function", "fuzz",
         "load_function", "replay", "twin_function"],
        "exactcap.robustness.fuzz",
    ),
    "exactcap.strategies": (
        ["ORIENTATIONS", "Orientation", "collinear_decimal_polygons", "cone_ray_polygons",
         "feet_at_edge_ends", "kettner_polygons", "near_degenerate_polygons",
         "notched_rectangles", "scaled_polygons", "simple_polygons", "staircase_polygons",
         "star_polygons"],
        "exactcap.robustness.strategies",
    ),
    "exactcap.verify": (["FORMAT", "VerificationError", "main", "verify"],
                        "exactcap.certificates.verify"),
    "exactcap.plotting": (
        ["plot_analysis", "plot_check", "gallery", "draw_polygon", "draw_grasp", "draw_cone",
         "draw_decisions", "GraspDrawing", "TYPE_COLOURS", "VERDICT_COLOURS"],
        "exactcap.plotting.grasps",
    ),
}  # fmt: skip
#: Public modules that are themselves where their code lives.
MODULES = {
    "exactcap.interop": [
        "polygon_from_shapely", "polygon_from_numpy", "polygon_to_shapely", "grasp_geometries",
    ],
    "exactcap.glyphs": ["glyph_polygon", "glyph_outline", "GALLERY", "write_gallery"],
    "exactcap.cli": ["main"],
    "exactcap.batch": ["BatchOptions", "run_batch", "iter_items", "analyse_item"],
}  # fmt: skip


@pytest.mark.parametrize("name", exactcap.__all__)
def test_package_names(name: str) -> None:
    assert getattr(exactcap, name) is not None


def test_package_names_are_the_defining_objects() -> None:
    for name in exactcap.__all__:
        value = getattr(exactcap, name)
        home = getattr(value, "__module__", None)
        if home is None or name == "__version__":
            continue
        assert getattr(importlib.import_module(home), name) is value, name


@pytest.mark.parametrize("path", sorted(FACADES))
def test_facades_re_export_the_real_objects(path: str) -> None:
    names, home = FACADES[path]
    facade, real = importlib.import_module(path), importlib.import_module(home)
    for name in names:
        assert getattr(facade, name) is getattr(real, name), f"{path}.{name}"
    assert set(names) <= set(facade.__all__)


@pytest.mark.parametrize("path", sorted(MODULES))
def test_public_modules(path: str) -> None:
    module = importlib.import_module(path)
    for name in MODULES[path]:
        assert hasattr(module, name), f"{path}.{name}"


def test_disc_plots_are_public_too() -> None:
    from exactcap.plotting import draw_grown_boundary, plot_disc_analysis
    from exactcap.plotting.discs import draw_grown_boundary as real_draw
    from exactcap.plotting.discs import plot_disc_analysis as real_plot

    assert (draw_grown_boundary, plot_disc_analysis) == (real_draw, real_plot)


def test_find_grasps_keeps_its_documented_home() -> None:
    from exactcap.grasps.reference import find_grasps

    assert exactcap.find_grasps is find_grasps


def _readme_names() -> list[str]:
    text = (ROOT / "README.md").read_text()
    return sorted(set(re.findall(r"`(exactcap(?:\.[A-Za-z_][A-Za-z_0-9]*)+)", text)))


@pytest.mark.parametrize("dotted", _readme_names())
def test_readme_names_resolve(dotted: str) -> None:
    """Each ``exactcap.x.y`` the README names is a module, or an attribute of one."""
    parts = dotted.split(".")
    for cut in range(len(parts), 0, -1):
        try:
            target: object = importlib.import_module(".".join(parts[:cut]))
        except ModuleNotFoundError:
            continue
        for attribute in parts[cut:]:
            target = getattr(target, attribute)
        return
    pytest.fail(f"{dotted} does not resolve")


def _certificate(tmp_path: Path) -> Path:
    out = tmp_path / "cert.json"
    examples = ROOT / "examples"
    from exactcap.cli import main

    main(
        [
            "certify",
            str(examples / "notched-rectangle.json"),
            str(examples / "notched-rectangle.grasps.json"),
            "-o",
            str(out),
        ]
    )
    return out


def test_python_m_verify_and_cli(tmp_path: Path) -> None:
    certificate = _certificate(tmp_path)
    verified = subprocess.run(
        [sys.executable, "-m", "exactcap.verify", str(certificate)],
        capture_output=True,
        text=True,
        check=False,
    )
    assert verified.returncode == 0, verified.stderr
    assert verified.stdout.startswith("certificate verified: 5 claims")
    version = subprocess.run(
        [sys.executable, "-m", "exactcap.cli", "--version"],
        capture_output=True,
        text=True,
        check=False,
    )
    assert (version.returncode, version.stdout) == (0, f"exactcap {exactcap.__version__}\n")
