"""The package's layering, read from its imports: every import points down.

The layers are those of the package docstring (``exactcap/__init__.py``) and the README's
Architecture section. A module may import its own subpackage, or a package on a lower
level; packages on one level do not import each other; nothing inside exactcap imports the
facades (``exactcap`` itself and the public re-export paths). Imports are read with ``ast``
from every file, those inside functions and under ``TYPE_CHECKING`` included, so a lazy
import cannot hide an upward arrow. The rooms stay small: no module above 600 lines, no
class above 150.
"""

from __future__ import annotations

import ast
from collections.abc import Iterator
from pathlib import Path

import pytest

from tests.helpers import ROOT

PACKAGE = ROOT / "exactcap"

#: Level of every top-level unit of the package (a subpackage or a module).
LAYERS = {
    "errors": 0,
    "_version": 0,
    "files": 1,
    "progress": 1,
    "arithmetic": 1,
    "geometry": 2,
    "inputs": 3,
    "grasps": 3,
    "discs": 3,
    "cages": 4,
    "robustness": 4,
    "certificates": 5,
    "reports": 6,
    "plotting": 6,
    "batch": 7,
    "interop": 7,
    "glyphs": 7,
    "cli": 8,
}
#: Thin re-exports kept for users; they import down, nothing imports them.
FACADES = {"__init__", "analysis", "fuzz", "strategies", "verify"}
MAX_MODULE_LINES = 600
#: The one exception: the certificate verifier stays ONE standard-library-only module a
#: reviewer reads whole (point, disc and cage witnesses; its own square-root arithmetic).
LONGER_MODULES = {"exactcap/certificates/verify.py": 1065}
MAX_CLASS_LINES = 150


def module_name(path: Path, root: Path = ROOT) -> str:
    parts = path.relative_to(root).with_suffix("").parts
    return ".".join(parts[:-1] if parts[-1] == "__init__" else parts)


def unit_of(module: str) -> str:
    """The top-level unit of a module path: ``exactcap.grasps.model`` -> ``grasps``."""
    parts = module.split(".")
    return parts[1] if len(parts) > 1 else "__init__"


def imported_modules(path: Path, root: Path = ROOT) -> Iterator[tuple[int, str]]:
    """``(line, module)`` for every exactcap module the file imports, anywhere in it."""
    package = module_name(path if path.name == "__init__.py" else path.parent, root)
    for node in ast.walk(ast.parse(path.read_text(), str(path))):
        if isinstance(node, ast.Import):
            for alias in node.names:
                if alias.name.split(".")[0] == "exactcap":
                    yield node.lineno, alias.name
        elif isinstance(node, ast.ImportFrom):
            if node.level:
                base = package.split(".")[: len(package.split(".")) - node.level + 1]
                module = ".".join([*base, node.module] if node.module else base)
            else:
                module = node.module or ""
            if module.split(".")[0] != "exactcap":
                continue
            if module == "exactcap":  # ``from exactcap import x``: maybe a submodule
                for alias in node.names:
                    is_module = (PACKAGE / alias.name).is_dir() or (
                        PACKAGE / f"{alias.name}.py"
                    ).is_file()  # the real package decides what is a submodule
                    yield node.lineno, f"exactcap.{alias.name}" if is_module else "exactcap"
            else:
                yield node.lineno, module


def source_files() -> list[Path]:
    return sorted(PACKAGE.rglob("*.py"))


def layering_violations(files: list[Path], root: Path = ROOT) -> list[str]:
    """Every import that breaks the layering, as ``file:line: message``."""
    problems = []
    for path in files:
        unit = unit_of(module_name(path, root))
        if path.parent == root / "exactcap" and path.stem in FACADES:
            continue
        level = LAYERS[unit]
        for line, target in sorted(imported_modules(path, root)):
            where = f"{path.relative_to(root)}:{line}"
            target_unit = unit_of(target)
            if target == "exactcap" or (target.count(".") == 1 and target_unit in FACADES):
                problems.append(f"{where}: imports the facade {target}")
            elif target_unit == unit:
                continue
            elif target_unit not in LAYERS:
                problems.append(f"{where}: imports {target}, which has no layer")
            elif LAYERS[target_unit] >= level:
                problems.append(
                    f"{where}: {unit} (layer {level}) imports {target} "
                    f"({target_unit}, layer {LAYERS[target_unit]})"
                )
    return problems


def test_every_unit_has_a_layer() -> None:
    units = {p.stem for p in PACKAGE.glob("*.py")} | {
        p.name for p in PACKAGE.iterdir() if p.is_dir() and (p / "__init__.py").exists()
    }
    assert units - FACADES == set(LAYERS)


def test_imports_point_down() -> None:
    assert layering_violations(source_files()) == []


def test_an_upward_import_is_caught(tmp_path: Path) -> None:
    """The check itself works: a geometry module importing upwards, or the facade, is flagged;
    its own subpackage and lower layers are not."""
    probe = tmp_path / "exactcap" / "geometry" / "probe.py"
    probe.parent.mkdir(parents=True)
    probe.write_text(
        "from exactcap.geometry.polygon import Polygon\n"
        "from exactcap.arithmetic.rationals import to_rational\n"
        "def late():\n"
        "    from exactcap.grasps.model import Grasp\n"
        "from exactcap import Polygon\n"
    )
    problems = layering_violations([probe], tmp_path)
    assert len(problems) == 2
    assert "geometry (layer 2) imports exactcap.grasps.model (grasps, layer 3)" in problems[0]
    assert "imports the facade exactcap" in problems[1]


def _top_level_imports(path: Path, modules: set[str]) -> set[str]:
    """Modules imported when the file is executed (not inside functions or TYPE_CHECKING)."""
    found = set()
    tree = ast.parse(path.read_text())
    for node in tree.body:
        if isinstance(node, ast.ImportFrom) and node.module and node.module.startswith("exactcap"):
            for alias in node.names:  # ``from exactcap.cli import analyse``: a submodule
                submodule = f"{node.module}.{alias.name}"
                found.add(submodule if submodule in modules else node.module)
    return found


def test_no_import_cycle_within_a_subpackage() -> None:
    modules = {module_name(p) for p in source_files()}
    graph = {module_name(p): _top_level_imports(p, modules) for p in source_files()}
    state: dict[str, int] = {}

    def visit(node: str, path: list[str]) -> None:
        state[node] = 1
        for target in graph.get(node, ()):
            if target not in graph or unit_of(target) != unit_of(node):
                continue
            if state.get(target) == 1:
                pytest.fail(f"import cycle: {' -> '.join([*path, node, target])}")
            if target not in state:
                visit(target, [*path, node])
        state[node] = 2

    for module in graph:
        if module not in state:
            visit(module, [])


def test_rooms_stay_small() -> None:
    too_long = []
    for path in source_files():
        text = path.read_text()
        lines = text.count("\n")
        if lines > LONGER_MODULES.get(str(path.relative_to(ROOT)), MAX_MODULE_LINES):
            too_long.append(f"{path.relative_to(ROOT)}: {lines} lines")
        for node in ast.walk(ast.parse(text)):
            if isinstance(node, ast.ClassDef):
                length = (node.end_lineno or node.lineno) - node.lineno + 1
                if length > MAX_CLASS_LINES:
                    too_long.append(f"{path.relative_to(ROOT)}: class {node.name}: {length}")
    assert too_long == []


def test_no_top_level_module_carries_a_subpackage_prefix() -> None:
    """``disc_report.py`` beside ``discs/`` was a folder name written into a file name."""
    subpackages = {p.name for p in PACKAGE.iterdir() if (p / "__init__.py").exists()}
    prefixes = {name.rstrip("s") for name in subpackages} | subpackages
    offenders = [
        p.name
        for p in PACKAGE.glob("*.py")
        if any(
            p.stem.startswith(f"{prefix}_") or p.stem.endswith(f"_{prefix}") for prefix in prefixes
        )
    ]
    assert offenders == []
