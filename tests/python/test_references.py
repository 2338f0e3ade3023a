"""Values against the external references of tests/data (tests/data/README.md), with the tolerances of
the C++ tests: tests/fuzzy/test_paper_engines.cpp, tests/fuzzy/test_engine.cpp and
tests/conformance/CMakeLists.txt."""
import numpy as np
import pytest

import fuzzytrack as f
from conftest import DATA_DIR, SOURCE_DIR
from reference_tables import FUZZYLITE_EXAMPLES, OCTAVE_DEMOS, columns, max_difference, paper, table

PAPER = ["kp", "ki", "kd", "flc"]


def engine(name, compat=None):
    return f.load(str(SOURCE_DIR / "rules" / "paper" / f"{name}.ini"), compat=compat)


@pytest.mark.parametrize("name", PAPER)
def test_exact_centroid(name):
    pts, values = paper(DATA_DIR / "paper_exact.csv", name)
    assert max_difference(engine(name).evaluate(pts)[:, 0], values) <= 1e-12


@pytest.mark.parametrize("name", PAPER)
def test_exact_centroid_against_fuzzylite_at_resolution_1e6(name):
    pts, values = paper(DATA_DIR / "paper_fuzzylite1e6.csv", name)
    assert max_difference(engine(name).evaluate(pts)[:, 0], values) <= 1.5e-10


@pytest.mark.parametrize("name", PAPER)
def test_compat_fuzzylite_against_fuzzylite_at_resolution_100(name):
    pts, values = paper(DATA_DIR / "paper_fuzzylite100.csv", name)
    assert max_difference(engine(name, "fuzzylite").evaluate(pts)[:, 0], values) <= 1e-9
    # and the exact mode is not within that tolerance of fuzzylite's sampling
    assert max_difference(engine(name).evaluate(pts)[:, 0], values) > 1e-6


@pytest.mark.parametrize("name", PAPER)
def test_compat_octave_against_the_toolkit_at_101_points(name):
    pts, values = paper(DATA_DIR / "paper_octave101.csv", name)
    assert max_difference(engine(name, "octave").evaluate(pts)[:, 0], values) <= 1e-9


def test_peer_formats_of_the_paper_engines(data_dir):
    """engines/kp.fll and kp.fis (the peers' copies of K_P) give fuzzylite's and Octave's values
    under the matching compat."""
    pts, fl = paper(DATA_DIR / "paper_fuzzylite100.csv", "kp")
    assert max_difference(f.load(str(data_dir / "engines/kp.fll"), "fuzzylite").evaluate(pts)[:, 0], fl) <= 1e-9
    pts, oct = paper(DATA_DIR / "paper_octave101.csv", "kp")
    assert max_difference(f.load(str(data_dir / "engines/kp.fis"), "octave").evaluate(pts)[:, 0], oct) <= 1e-9


def test_clipped_gaussians_adaptive_centroid():
    header, rows = table(DATA_DIR / "kp_gauss_exact.csv")
    e = f.load(str(DATA_DIR / "engines/kp_gauss.ini"))
    assert max_difference(e.evaluate(rows[:, :2])[:, 0], rows[:, 2]) <= 1e-12


# tests/conformance/CMakeLists.txt: the exact mode against fuzzylite at resolution 1e6, per example,
# to about 10x the measured difference (and only the outputs whose definitions agree).
FUZZYLITE_EXACT = {
    "hybrid/tipper": (5e-9, None),
    "mamdani/SimpleDimmer": (1e-10, None),
    "mamdani/Laundry": (1e-5, ["Cycle"]),
    "mamdani/octave/mamdani_tip_calculator": (5e-10, None),
    "takagi-sugeno/approximation": (1e-13, None),
    "takagi-sugeno/octave/sugeno_tip_calculator": (1e-5, None),
    "tsukamoto/tsukamoto": (1e-13, ["Ramps"]),
}


def needs(path):
    if not path.exists():
        pytest.skip(f"{path} is not installed (apt-get install fuzzylite octave-fuzzy-logic-toolkit)")


def compare(e, header, rows, outputs=None, tol=0.0):
    ins = columns(header, e.inputs)
    outs = columns(header, e.outputs)
    assert None not in ins
    got = e.evaluate(rows[:, ins])
    compared = 0
    for o, col in enumerate(outs):
        if col is None or (outputs and e.outputs[o].name not in outputs):
            continue
        d = max_difference(got[:, o], rows[:, col])
        assert d <= tol, f"{e.name}: output {e.outputs[o].name}: max difference {d:.3g} > {tol}"
        compared += 1
    assert compared > 0


@pytest.mark.parametrize("case", sorted(FUZZYLITE_EXACT))
def test_fuzzylite_examples_exact(case):
    path = FUZZYLITE_EXAMPLES / f"{case}.fll"
    needs(path)
    tol, outputs = FUZZYLITE_EXACT[case]
    header, rows = table(DATA_DIR / "fuzzylite_examples" / (case.replace("/", "_") + ".csv"))
    compare(f.load(str(path)), header, rows, outputs, tol)


@pytest.mark.parametrize("case", ["hybrid/tipper", "mamdani/SimpleDimmer", "takagi-sugeno/approximation",
                                  "mamdani/octave/investment_portfolio"])
def test_fuzzylite_examples_compat_fuzzylite_against_its_fld(case):
    """fuzzylite's own answers (its .fld, 9 decimals) in the fuzzylite mode: 1e-6."""
    path = FUZZYLITE_EXAMPLES / f"{case}.fll"
    needs(path)
    header, rows = table(FUZZYLITE_EXAMPLES / f"{case}.fld")
    compare(f.load(str(path), compat="fuzzylite"), header, rows, None, 1e-6)


@pytest.mark.parametrize("demo,tol", [("mamdani_tip_calculator", 1e-9), ("investment_portfolio", 1e-9),
                                      ("sugeno_tip_calculator", 1e-12), ("heart_disease_risk", 1e-12)])
def test_octave_demos_compat_octave(demo, tol):
    path = OCTAVE_DEMOS / f"{demo}.fis"
    needs(path)
    header, rows = table(DATA_DIR / "octave_demos" / f"{demo}.csv")
    compare(f.load(str(path), compat="octave"), header, rows, None, tol)
