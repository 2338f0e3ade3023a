"""Engine.explain and Engine.surface against closed forms and the exact references (paper_exact.csv)."""
import math

import numpy as np
import pytest

import fuzzytrack as f
from conftest import DATA_DIR, SOURCE_DIR
from reference_tables import paper


@pytest.fixture(scope="module")
def kp():
    return f.load(str(SOURCE_DIR / "rules/paper/kp.ini"))


def test_kp_at_the_origin(kp):
    """Only rule (Z, Z) fires, fully: the aggregated set is the PM triangle (1/3, 2/3, 1), its
    centroid the peak 2/3."""
    x = kp.explain([0.0, 0.0])
    assert x["status"] == f.Status.OK and isinstance(x["status"], f.Status)
    assert x["inputs"]["e"] == {"NB": 0.0, "NS": 0.0, "Z": 1.0, "PS": 0.0, "PB": 0.0}
    assert x["inputs"]["de"]["Z"] == 1.0
    rules = x["rules"]
    assert rules.shape == (25,) and rules.sum() == 1.0
    fired = int(np.argmax(rules))
    assert x["rule_text"][fired] == "if e is Z and de is Z then kp is PM" == kp.rules[fired]
    out = x["outputs"]["kp"]
    assert out["terms"] == {"ZE": 0.0, "PS": 0.0, "PM": 1.0, "PL": 0.0}
    assert out["value"] == kp.evaluate([0.0, 0.0])[0] and abs(out["value"] - 2 / 3) <= 1e-15
    assert out["defuzzifier"] == "centroid"
    z, mu = out["z"], out["membership"]
    assert z[0] == 0.0 and z[-1] == 1.0 and np.all(np.diff(z) > 0)
    assert 2 / 3 in z and 1 / 3 in z  # the terms' vertices are sampled
    triangle = np.clip(1 - np.abs(z - 2 / 3) * 3, 0, None)
    assert np.max(np.abs(mu - triangle)) <= 1e-15
    # the trapezoid rule on these samples is exact for a piecewise-linear set with its vertices sampled
    area = np.trapz(mu, z)
    assert abs(area - 1 / 3) <= 1e-12
    assert abs(np.trapz(mu * z, z) / area - 2 / 3) <= 1e-3  # (z mu is quadratic: the rule is not exact)


def test_degrees_sum_to_one_on_a_partition(kp):
    """The input terms of K_P are a triangular partition of [-1, 1]: the degrees sum to 1 anywhere."""
    rng = np.random.default_rng(7)
    for e, de in rng.uniform(-1, 1, (20, 2)):
        x = kp.explain([e, de])
        for name in ("e", "de"):
            assert abs(sum(x["inputs"][name].values()) - 1) <= 1e-15
        # min of two partitions: the fired rules' degrees are the products' mins; each degree in [0, 1]
        assert np.all((x["rules"] >= 0) & (x["rules"] <= 1))
        assert x["outputs"]["kp"]["value"] == kp.evaluate([e, de])[0]


def test_a_refused_point_explains_with_nan(kp):
    x = kp.explain([math.nan, 0.0])
    assert x["status"] == f.Status.NAN_INPUT
    assert all(math.isnan(v) for v in x["inputs"]["e"].values())
    assert np.isnan(x["rules"]).all() and math.isnan(x["outputs"]["kp"]["value"])


def test_explain_takes_one_point(kp):
    with pytest.raises(ValueError, match="explain takes one point"):
        kp.explain(np.zeros((2, 2)))
    with pytest.raises(ValueError, match="expected"):
        kp.explain([0.0])
    with pytest.raises(ValueError, match="points must be in"):
        kp.explain([0.0, 0.0], points=1)


def test_surface_on_the_reference_grid(kp):
    """n = 11 over [-1, 1]^2 is the 11x11 grid of paper_points.csv (the same doubles up to an ulp)."""
    X, Y, Z = kp.surface("kp", ["e", "de"], n=11)
    assert X.shape == Y.shape == Z.shape == (11, 11)
    assert np.array_equal(X[0], np.linspace(-1, 1, 11)) or np.max(np.abs(X[0] - np.linspace(-1, 1, 11))) <= 2**-52
    assert np.all(X[:, 3] == X[0, 3]) and np.all(Y[4, :] == Y[4, 0])
    pts, values = paper(DATA_DIR / "paper_exact.csv", "kp")
    grid = {(round(e, 6), round(de, 6)): v for (e, de), v in zip(pts[:121], values[:121])}
    for i in range(11):
        for j in range(11):
            assert abs(Z[i, j] - grid[(round(X[i, j], 6), round(Y[i, j], 6))]) <= 1e-12
    assert abs(Z[5, 5] - 2 / 3) <= 1e-15
    assert abs(Z[0, 0] - 1 / 9) <= 1e-15  # (-1, -1)


def test_surface_of_one_input_holds_the_others(kp):
    x, y = kp.surface("kp", "e", n=5, fixed={"de": -1.0})
    assert x.tolist() == [-1.0, -0.5, 0.0, 0.5, 1.0]
    assert np.array_equal(y, kp.evaluate(np.column_stack([x, np.full(5, -1.0)]))[:, 0])
    # by default the other input is at the middle of its range
    x, y = kp.surface(inputs=["de"], n=3)
    assert np.array_equal(y, kp.evaluate([[0.0, -1.0], [0.0, 0.0], [0.0, 1.0]])[:, 0])
    # swapping the inputs transposes the surface
    X, Y, Z = kp.surface(inputs=["de", "e"], n=7)
    X2, Y2, Z2 = kp.surface(inputs=["e", "de"], n=7)
    assert np.array_equal(Z, Z2.T)


def test_surface_arguments_are_checked(kp):
    with pytest.raises(f.Error, match="did you mean 'e'"):
        kp.surface(inputs=["ee"])
    with pytest.raises(f.Error, match="unknown output 'k'"):
        kp.surface("k")
    with pytest.raises(ValueError, match=r"n must be in \[2, 100000\]"):
        kp.surface(n=1)
    with pytest.raises(ValueError, match=r"n must be in \[2, 100000\]"):
        kp.surface(n=10**9)
    with pytest.raises(TypeError, match="fixed: input 'de': expected a number"):
        kp.surface(inputs="e", fixed={"de": "a"})
    with pytest.raises(TypeError, match="inputs: expected input names, got int"):
        kp.surface(inputs=[3])
    with pytest.raises(TypeError, match="inputs: expected a name or a sequence"):
        kp.surface(inputs=3)
    with pytest.raises(ValueError, match="one or two inputs"):
        kp.surface(inputs=[])
    with pytest.raises(ValueError, match="the same input twice"):
        kp.surface(inputs=["e", "e"])
    with pytest.raises(ValueError, match="is one of the varied inputs"):
        kp.surface(inputs=["e"], fixed={"e": 0.0})
