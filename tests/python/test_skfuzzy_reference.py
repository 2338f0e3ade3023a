"""The benchmark's scikit-fuzzy model of K_P (bench/python/skfuzzy_models.py) is the engine of
rules/paper/kp.ini: on the 321 points of tests/data/paper_exact.csv (the exact rational centroid)
its answers are within scikit-fuzzy's sampling error, so docs/python.md, "Benchmark against scikit-fuzzy" compares the same
engine. Needs scikit-fuzzy through SKFUZZY_PATH (a folder holding skfuzzy/); skipped without it.

The bound, for an output universe of step h on [0, 1] (the inputs' triangle vertices are samples
of their universes, so the rule strengths are exact up to rounding): scikit-fuzzy interpolates
each output term linearly between the samples, clips it, and integrates the aggregated set linearly
between the samples and the points where each interpolated term meets its clip level. The exact set
is piecewise linear with slopes within [-3, 3]. On [0, 1] two output terms overlap at a time, so
the set has one crossing of two clipped terms per pair of neighbours (3), and two vertices off the
samples (1/3 and 2/3). Outside the intervals that hold one of these 5 points scikit-fuzzy's set is
the exact one. Inside, a linear interpolant of a set whose slope changes by at most 6 is off by
at most 6 h / 4 = 1.5 h; in the 2 intervals around 1/3 and 2/3 its end values may be off by as
much again (they come from the interpolated terms): 3 h. So the area A and the moment M (|z| <= 1)
are each off by at most dA = 2 * 3 h^2 + 3 * 1.5 h^2 = 10.5 h^2. Some rule fires at 0.5 or more
(neighbouring input terms cross at 0.5) and the smallest term clipped at 0.5 (ZE, cut at 0) has
area 1/8, so A >= 1/8 and the centroid is off by at most
(dM + |c| dA) / (A - dA) <= 21 h^2 / (1/8 - 10.5 h^2): 1.7e-2 at h = 0.01, 1.7e-6 at h = 1e-4.
"""
import csv
import importlib
import os
import pathlib
import sys

import numpy as np
import pytest


def centroid_bound(h):
    return 21 * h * h / (1 / 8 - 10.5 * h * h)


@pytest.fixture(scope="module")
def skfuzzy():
    path = os.environ.get("SKFUZZY_PATH", "")
    if not path or not (pathlib.Path(path) / "skfuzzy" / "__init__.py").is_file():
        pytest.skip("scikit-fuzzy not found (set SKFUZZY_PATH)")
    sys.path.insert(0, path)
    module = importlib.import_module("skfuzzy")
    importlib.import_module("skfuzzy.control")
    return module


@pytest.fixture(scope="module")
def models():
    sys.path.insert(0, str(pathlib.Path(os.environ.get("FUZZYTRACK_SOURCE_DIR", pathlib.Path(__file__).parents[2]))
                           / "bench" / "python"))
    return importlib.import_module("skfuzzy_models")


@pytest.fixture(scope="module")
def exact_kp():
    data = pathlib.Path(os.environ.get("FUZZYTRACK_DATA_DIR", pathlib.Path(__file__).parents[1] / "data"))
    with open(data / "paper_exact.csv", encoding="utf-8") as f:
        rows = [r for r in csv.DictReader(f) if r["engine"] == "kp" and r["defuzzifier"] == "centroid"]
    assert len(rows) == 321
    return (np.array([[float(r["e"]), float(r["de"])] for r in rows]),
            np.array([float(r["value"]) for r in rows]))


@pytest.mark.parametrize("points,count", [(101, 321), (10001, 12)])
def test_kp_model_within_its_sampling_error(skfuzzy, models, exact_kp, points, count):
    x, exact = exact_kp
    # the first points of the file are the grid's corner rows; take them spread over the file
    pick = np.linspace(0, len(x) - 1, count).astype(int)
    system, inputs, outputs = models.kp_model(skfuzzy, points)
    sim = skfuzzy.control.ControlSystemSimulation(system)
    got = models.evaluate_batch(sim, inputs, outputs, x[pick])[:, 0]
    h = 1.0 / (points - 1)
    error = np.max(np.abs(got - exact[pick]))
    assert error <= centroid_bound(h), (error, centroid_bound(h))
