"""Engines in code: Engine.from_spec and Builder, against the files they copy (rules/examples/tipper.ini)
and the exact K_P values of tests/data/paper_exact.csv."""
import math

import numpy as np
import pytest

import fuzzytrack as f
from conftest import DATA_DIR, SOURCE_DIR
from reference_tables import paper

TIPPER = {
    "engine": {
        "name": "tipper", "conjunction": "min", "disjunction": "max", "implication": "min",
        "aggregation": "max", "out_of_range": "clamp",
        "rule": ["if service is poor or food is rancid then tip is cheap",
                 "if service is good then tip is average",
                 "if service is excellent or food is delicious then tip is generous"],
    },
    "input service": {"range": [0, 10], "term poor": "gaussian 0 1.5", "term good": ["gaussian", 5, 1.5],
                      "term excellent": ["gaussian", 10, 1.5]},
    "input food": {"range": [0, 10], "term rancid": ["trapezoid", 0, 0, 1.5, 5.5],
                   "term delicious": ["trapezoid", 4.5, 8.5, 10, 10]},
    "output tip": {"range": [0, 30], "defuzzifier": "centroid", "default": 15,
                   "term cheap": ["trapezoid", 0, 3, 7, 12], "term average": ["trapezoid", 9, 13, 17, 21],
                   "term generous": ["trapezoid", 18, 23, 27, 30]},
}

GRID = np.array([[s, q] for s in np.linspace(0, 10, 11) for q in np.linspace(0, 10, 11)])


@pytest.fixture(scope="module")
def tipper_file():
    return f.load(str(SOURCE_DIR / "rules/examples/tipper.ini"))


def test_from_spec_tipper_is_the_file(tipper_file):
    e = f.Engine.from_spec(TIPPER)
    assert e.name == "tipper" and e.inputs == tipper_file.inputs and e.outputs == tipper_file.outputs
    assert np.array_equal(e.evaluate(GRID), tipper_file.evaluate(GRID))
    assert e.rules == tipper_file.rules


def test_builder_tipper_is_the_file(tipper_file):
    b = f.Builder("tipper", conjunction="min", disjunction="max")
    b.input("service", (0, 10), poor=f.gaussian(0, 1.5), good=f.gaussian(5, 1.5), excellent=f.gaussian(10, 1.5))
    b.input("food", (0, 10), rancid=f.trapezoid(0, 0, 1.5, 5.5), delicious=f.trapezoid(4.5, 8.5, 10, 10))
    b.output("tip", (0, 30), default=15, cheap=f.trapezoid(0, 3, 7, 12), average=f.trapezoid(9, 13, 17, 21),
             generous=f.trapezoid(18, 23, 27, 30))
    b.rule("if service is poor or food is rancid then tip is cheap", "if service is good then tip is average")
    b.rule("if service is excellent or food is delicious then tip is generous")
    e = b.build()
    assert np.array_equal(e.evaluate(GRID), tipper_file.evaluate(GRID))
    assert f.Engine.from_spec(b.spec()).rules == e.rules


def test_from_spec_kp_against_the_exact_centroid():
    """The paper's K_P typed in code (its table as 25 rules) gives paper_exact.csv to 1e-12."""
    names = ["NB", "NS", "Z", "PS", "PB"]
    table = ["ZE PS PS PS ZE", "PS PS PM PS PS", "PM PS PM PM PM", "PM PM PM PS PL", "PL PM PM PS PL"]
    table = [row.split() for row in table]  # rules/paper/kp.rules: rows e, columns de
    rules = [f"if e is {a} and de is {b} then kp is {table[i][j]}" for i, a in enumerate(names)
             for j, b in enumerate(names)]
    assert rules == f.load(str(SOURCE_DIR / "rules/paper/kp.ini")).rules
    partition = {n: f.triangle(c - 0.5, c, c + 0.5) for n, c in zip(names, [-1, -0.5, 0, 0.5, 1])}
    b = f.Builder("kp")
    b.input("e", (-1, 1), **partition).input("de", (-1, 1), **partition)
    b.output("kp", (0, 1), ZE=f.triangle(-1 / 3, 0, 1 / 3), PS=f.triangle(0, 1 / 3, 2 / 3),
             PM=f.triangle(1 / 3, 2 / 3, 1), PL=f.triangle(2 / 3, 1, 4 / 3))
    e = b.rule(*rules).build()
    pts, values = paper(DATA_DIR / "paper_exact.csv", "kp")
    assert np.max(np.abs(e.evaluate(pts)[:, 0] - values)) <= 1e-12


def test_spec_errors_name_the_key_path():
    bad = {**TIPPER, "output tip": {**TIPPER["output tip"], "defuzzifer": "centroid"}}
    with pytest.raises(f.Error) as info:
        f.Engine.from_spec(bad)
    assert info.value.file == "<spec>"
    assert "output tip.defuzzifer" in str(info.value) and "did you mean 'defuzzifier'?" in info.value.message
    bad_rule = {**TIPPER, "engine": {**TIPPER["engine"], "rule": ["if service is pooor then tip is cheap"]}}
    with pytest.raises(f.Error, match="did you mean 'poor'"):
        f.Engine.from_spec(bad_rule)
    with pytest.raises(TypeError, match="takes a dict"):
        f.Engine.from_spec("tipper.ini")
    with pytest.raises(TypeError, match="input x.term a"):
        f.Engine.from_spec({"input x": {"term a": object()}})


def test_non_finite_values_in_a_spec():
    """NaN (not JSON) is written as text: a NaN default is an output where no rule fires."""
    b = f.Builder("t").input("x", (0, 1), low=f.triangle(0, 0, 0.5))
    b.output("y", (0, 1), default=math.nan, a=f.triangle(0, 0.5, 1)).rule("if x is low then y is a")
    e = b.build()
    assert abs(e.evaluate([0.0])[0] - 0.5) <= 1e-15  # the symmetric triangle's centroid
    assert math.isnan(e.evaluate([0.9])[0])  # no rule fires
    with pytest.raises(ValueError, match="already defined"):
        b.input("x", (0, 1), low=f.triangle(0, 0, 1))
