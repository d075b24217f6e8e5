"""The base install (``pip install .``, no extras) runs the README's first command.

The test extra installs everything, so an import of a test-only package from the main
path would pass every other test and still break ``pip install . && exactcap analyse ...``
on a fresh machine. Here a fresh interpreter runs the main job (with and without
``--global``, and with disc fingers) and every third-party module it loaded must come from
the base dependencies in ``pyproject.toml``.
"""

from __future__ import annotations

import json
import re
import subprocess
import sys
import tomllib

from tests.helpers import ROOT

#: Distribution name -> top-level module, where they differ.
MODULE_OF = {"tqdm": "tqdm", "numpy": "numpy", "gmpy2": "gmpy2"}

SCRIPT = """
import contextlib, io, json, sys
from exactcap.cli import main
example = sys.argv[1]
with contextlib.redirect_stdout(io.StringIO()):
    codes = [main(["analyse", example]), main(["analyse", example, "--global", "--json"]),
             main(["analyse", example, "--radius", "1/10"])]
third_party = sorted(
    {name.split(".")[0] for name in sys.modules}
    - set(sys.stdlib_module_names) - {"exactcap", "__main__"}
)
print(json.dumps({"codes": codes, "modules": [m for m in third_party if not m.startswith("_")]}))
"""


def test_main_job_needs_only_the_base_dependencies() -> None:
    project = tomllib.loads((ROOT / "pyproject.toml").read_text())["project"]
    base = {re.split(r"[<>=\[ ;]", spec, maxsplit=1)[0] for spec in project["dependencies"]}
    allowed = {MODULE_OF.get(name, name) for name in base}
    result = subprocess.run(
        [sys.executable, "-c", SCRIPT, str(ROOT / "examples" / "notched-rectangle.json")],
        capture_output=True,
        text=True,
        check=True,
        cwd=ROOT,
    )
    report = json.loads(result.stdout.strip().splitlines()[-1])
    assert report["codes"] == [0, 0, 0]
    assert set(report["modules"]) <= allowed, set(report["modules"]) - allowed


def test_plot_without_matplotlib_is_a_clear_error() -> None:
    """With matplotlib missing (blocked here), ``plot`` says what to install, exit 2."""
    script = (
        "import sys; sys.modules['matplotlib'] = None\n"
        "from exactcap.cli import main\n"
        "sys.exit(main(['plot', sys.argv[1], '-o', sys.argv[2]]))\n"
    )
    result = subprocess.run(
        [sys.executable, "-c", script, str(ROOT / "examples" / "notched-rectangle.json"),
         str(ROOT / "unused.png")],
        check=False,
        capture_output=True,
        text=True,
        cwd=ROOT,
    )  # fmt: skip
    assert result.returncode == 2
    assert "pip install '.[plot]'" in result.stderr  # exactcap is installed from its clone
    assert "Traceback" not in result.stderr
    assert not (ROOT / "unused.png").exists()


def test_fuzz_without_hypothesis_is_a_clear_error() -> None:
    """With hypothesis missing (blocked here), ``fuzz`` says what to install, exit 2."""
    script = (
        "import sys; sys.modules['hypothesis'] = None\n"
        "from exactcap.cli import main\n"
        "sys.exit(main(['fuzz', 'json:dumps']))\n"
    )
    result = subprocess.run(
        [sys.executable, "-c", script], check=False, capture_output=True, text=True, cwd=ROOT
    )
    assert result.returncode == 2
    assert (
        result.stderr == "exactcap: error: exactcap.fuzz needs hypothesis: pip install '.[fuzz]'\n"
    )
