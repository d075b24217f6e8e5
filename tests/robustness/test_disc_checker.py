"""The disc-finger float twin (bounded floats) and ``exactcap check --radius``."""

from __future__ import annotations

import json
import math
import os
import subprocess
import sys
from fractions import Fraction
from pathlib import Path

import pytest
import sympy
from hypothesis import given, settings
from hypothesis import strategies as st

from exactcap import Polygon
from exactcap.arithmetic.bounded_floats import BoundedFloat, FloatContext
from exactcap.arithmetic.surds import SqrtTower
from exactcap.cli import main
from exactcap.discs.grasps import analyse_disc
from exactcap.inputs.polygon_files import load_polygon
from exactcap.robustness.disc_checker import check_disc
from tests.helpers import ROOT

EXAMPLES = ROOT / "examples"
# Large coprime-ish integers: no parallel edges, right angles or other exact coincidences.
GENERIC = [[0, 0], [701, 13], [903, 517], [611, 402], [297, 911], [-103, 488], [211, 309]]

rationals = st.fractions(min_value=-1000, max_value=1000, max_denominator=10**6)


def _exact_of(expression: list[tuple[str, Fraction]]) -> tuple[BoundedFloat, sympy.Expr]:
    context = FloatContext()
    value = context(expression[0][1])
    exact: sympy.Expr = sympy.Rational(expression[0][1])
    for op, operand in expression[1:]:
        other, other_exact = context(operand), sympy.Rational(operand)
        if op == "+":
            value, exact = value + other, exact + other_exact
        elif op == "-":
            value, exact = value - other, exact - other_exact
        elif op == "*":
            value, exact = value * other, exact * other_exact
        elif op == "/" and operand != 0:
            value, exact = value / other, exact / other_exact
        elif op == "sqrt" and value.value > value.bound:
            value, exact = context.sqrt(value), sympy.sqrt(exact)
    return value, exact


@settings(max_examples=300, deadline=None)
@given(
    st.lists(
        st.tuples(st.sampled_from("+-*/") | st.just("sqrt"), rationals), min_size=1, max_size=8
    )
)
def test_bounds_hold(expression: list[tuple[str, Fraction]]) -> None:
    value, exact = _exact_of(expression)
    if not math.isfinite(value.bound):
        return
    error = abs(sympy.Rational(Fraction(value.value)) - exact)
    assert (error - sympy.Rational(Fraction(value.bound))).evalf(60) <= 0


def test_exact_operations_keep_a_zero_bound() -> None:
    context = FloatContext()
    a, b = context(3), context(Fraction(1, 4))
    assert (a * b + a - b).bound == 0  # all exact in binary
    tenth = context(Fraction(1, 10))
    assert tenth.bound > 0 and (tenth - tenth).bound == 0  # x - x is exactly 0
    zero = a * b - context(Fraction(3, 4))
    assert zero.value == 0 and zero.bound == 0
    zero.sign()
    assert context.decisions[-1].certified
    close = tenth * 3 - context(Fraction(3, 10))  # 0.1*3 != 0.3 in binary, exact value 0
    close.sign()
    assert not context.decisions[-1].certified
    with pytest.raises(TypeError):
        context(0.5)


def test_generic_polygon_is_certified_and_agrees_with_exact() -> None:
    polygon = Polygon(GENERIC)
    for radius in (Fraction(1, 3), Fraction(25), Fraction(150)):
        report = check_disc(polygon, radius)
        assert report.exit_code == 0 and report.uncertified == 0
        assert report.grasps and all(g.verdict == "certified" for g in report.grasps)
        exact = analyse_disc(polygon, radius)
        assert len(report.grasps) == len(exact.grasps) + len(exact.others)
        for g in report.grasps:
            if g.lo_error is not None and g.hi_error is not None:
                assert g.lo_error[1] < 1e-14 and g.hi_error[1] < 1e-14
    # Decimal input is not exact in binary, and still certified here.
    decimals = [[f"{x / 100}", f"{y / 100}"] for x, y in GENERIC]
    assert check_disc(Polygon(decimals), "0.1").exit_code == 0


def test_phantom_grasp_on_section_v_polygon_b() -> None:
    """Edges 11 and 21 of polygon (b) are parallel, so the inward normal of offset edge 21 is
    exactly the end direction of vertex 12's arc: no strict type-4 grasp. The float twin
    computes 1.1e-13 (bound 1.1e-13) and reports one: a phantom, flagged as wrong."""
    report = check_disc(load_polygon(EXAMPLES / "section-v/polygon-b.json"), Fraction(1, 10))
    (wrong,) = [g for g in report.grasps if g.verdict == "wrong"]
    assert (wrong.type, wrong.in_exact, wrong.in_float) == (4, False, True)
    assert wrong.features == "arc of vertex 12; offset of edge 21"
    assert wrong.flip is not None
    assert wrong.flip.exact_sign == 0 and wrong.flip.float_value > 0
    assert abs(wrong.flip.float_value) <= wrong.flip.bound
    assert report.exit_code == 1


def test_float_twin_loses_an_exact_fit() -> None:
    """The U's gap is 2 wide; r = 1 + 10^-17 rounds to 1.0, where the disc fits exactly and
    the float boundary pinches. Exactly, the arcs cross at height sqrt(r^2 - 1) > 0."""
    u_shape = [[0, 0], [6, 0], [6, 6], [4, 6], [4, 2], [2, 2], [2, 6], [0, 6]]
    report = check_disc(Polygon(u_shape), 1 + Fraction(1, 10**17))
    assert report.float_failure is not None
    assert report.grasps and all(g.verdict == "wrong" and not g.in_float for g in report.grasps)
    assert report.boundary_flip is not None and report.boundary_flip.exact_sign == 1
    assert report.exit_code == 1


def test_degenerate_notched_rectangle_is_fragile_not_certified() -> None:
    # Collinear edges on both sides of each notch make offset edges exactly tangent to arcs.
    report = check_disc(Polygon([[0, 0], [4, 0], [5, 1], [6, 0], [10, 0], [10, 6], [6, 6],
                                 [5, 5], [4, 6], [0, 6]]), Fraction(1, 10))  # fmt: skip
    assert {g.verdict for g in report.grasps} == {"fragile"}
    assert report.exit_code == 1


def test_cli_check_radius(capsys: pytest.CaptureFixture[str], tmp_path: Path) -> None:
    path = tmp_path / "generic.json"
    path.write_text(json.dumps({"name": "generic", "vertices": GENERIC}))
    assert main(["check", str(path), "--radius", "1/3"]) == 0
    out = capsys.readouterr().out
    assert "exit 0: every float decision certified" in out
    example = str(EXAMPLES / "section-v/polygon-b.json")
    assert main(["check", example, "--radius", "1/10", "--json"]) == 1
    document = json.loads(capsys.readouterr().out)
    assert document["float_input"] == "nearest doubles of the exact input"
    assert sum(g["verdict"] == "wrong" for g in document["grasps"]) == 1
    assert main(["check", example, "--radius", "1/10", "--eps", "1e-9"]) == 2
    assert "--eps" in capsys.readouterr().err


def test_sqrt_bound_covers_propagated_error() -> None:
    # fl(1e10 + 0.1) - 1e10 is 0.1 + 3.8e-7: the square root inherits about 6e-7 of error,
    # far above its own rounding, so the propagated part of the bound is what is tested.
    context = FloatContext()
    x = context(10**10 + Fraction(1, 10)) - context(10**10)
    root = context.sqrt(x)
    error = abs(sympy.Rational(Fraction(root.value)) - sympy.sqrt(sympy.Rational(1, 10)))
    assert error.evalf(30) > 1e-7
    assert (error - sympy.Rational(Fraction(root.bound))).evalf(60) <= 0


def test_report_order_does_not_depend_on_the_hash_seed() -> None:
    """The dovetail at r = 1/10 has type-3 and type-5 rows whose keys hold frozensets; the
    report used to list them in the order of their reprs, which follows PYTHONHASHSEED."""
    outputs = set()
    for seed in ("0", "1", "2", "3"):
        done = subprocess.run(
            [sys.executable, "-m", "exactcap.cli", "check", str(EXAMPLES / "dovetail.json"),
             "--radius", "1/10"],
            capture_output=True, text=True, check=False,
            env={**os.environ, "PYTHONHASHSEED": seed},
        )  # fmt: skip
        assert done.returncode in (0, 1), done.stderr
        outputs.add(done.stdout)
    assert len(outputs) == 1


# A 12-vertex random star (benchmarks.polygons, seed 1) with vertex 2 moved to vertex 1's x:
# edge 1 is vertical, so the offset points along it share their x exactly.
VERTICAL_EDGE = [
    [880354, 96022], [275737, 344553], [275737, 566821], [-268950, 797408],
    [-156567, 221515], [-570364, 69442], [-234403, -91365], [-572081, -546488],
    [-351609, -892167], [113769, -248101], [363160, -546378], [534280, -41677],
]  # fmt: skip


def test_a_vertical_edge_does_not_make_a_generic_polygon_fragile() -> None:
    """Point coincidence on the grown boundary is one sign, of the squared distance: comparing
    x first made equal x's an exact zero the twin could not certify (every grasp of this
    polygon came out fragile, exit 1). Rotated a quarter turn the edge is horizontal; both
    certify, with the same grasps."""
    upright = check_disc(Polygon(VERTICAL_EDGE), Fraction(1, 10))
    turned = check_disc(Polygon([[-y, x] for x, y in VERTICAL_EDGE]), Fraction(1, 10))
    assert upright.exit_code == 0 and turned.exit_code == 0
    assert upright.uncertified == 0 and turned.uncertified == 0
    assert len(upright.grasps) == len(turned.grasps) > 20


@pytest.mark.parametrize(
    "name", ["section-v/polygon-b.json", "glyphs/glyph-S.json", "notched-rectangle.json"]
)
def test_every_equilibrium_is_judged_by_the_signs_of_its_own_tests(name: str) -> None:
    """The checker reads each grasp's decisions by the scope its search named. A type-4 pair
    whose arc comes after its edge in boundary order was looked up under the reversed pair,
    found no decision, and so could be called certified (and name no flipped predicate)
    whatever its tests took: 9 of 88 equilibria on polygon (b), 22 of 56 on the S."""
    from exactcap.robustness.disc_checker import _items, run_disc_twin

    runs = run_disc_twin(load_polygon(EXAMPLES / name), Fraction(1, 10))
    taken = {d.scope for d in runs.exact_decisions}
    items = _items(runs.exact)
    assert items and all(scope in taken for _, scope in items.values())


def test_a_float_interval_that_breaks_d_star_above_lo_fails_that_grasp_only() -> None:
    """Exactly, D* > |mn| is an invariant; a float run may round it away. That is the twin's
    finding for the one grasp, recorded on it, not an abort of the whole run."""
    from exactcap.discs.grasps import _Found
    from exactcap.errors import InvariantError

    def found(context: FloatContext | SqrtTower) -> _Found:
        origin = (context(0), context(0))
        far = (context(0), context(2))
        # |mn|^2 = 4 from the fingers; the one candidate, behind its ray, is also 4
        return _Found(1, "squeezing", 0, 1, (origin, far), True,
                      [(("ray", origin, far, (1, 0)), "end of a piece")], ("type 1",))  # fmt: skip

    context = FloatContext()
    grasp = found(context).grasp(context, None)  # type: ignore[arg-type]
    assert grasp.interval is None and grasp.covered
    assert grasp.interval_failure is not None and "D* <= |mn|" in grasp.interval_failure
    tower = SqrtTower()
    with pytest.raises(InvariantError, match="D"):
        found(tower).grasp(tower, None)
