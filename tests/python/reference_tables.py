"""Reading the reference tables of tests/data (tests/data/README.md) for the Python tests."""
import csv
import math
import pathlib

import numpy as np

FUZZYLITE_EXAMPLES = pathlib.Path("/usr/share/doc/fuzzylite/examples")
OCTAVE_DEMOS = pathlib.Path("/usr/share/octave/packages/fuzzy-logic-toolkit-0.4.6")


def number(text):
    t = text.strip()
    if t.lower() in ("nan", "-nan"):
        return math.nan
    return float(t)


def paper(path, engine, defuzzifier="centroid"):
    """(points (n, 2) as e, de; values (n,)) of one engine and defuzzifier of a paper_*.csv table."""
    pts, vals = [], []
    with open(path, newline="") as f:
        for row in csv.DictReader(f):
            if row["engine"] == engine and row["defuzzifier"] == defuzzifier:
                pts.append((number(row["e"]), number(row["de"])))
                vals.append(number(row["value"]))
    assert len(pts) == 11 * 11 + 200, f"{path}: {engine} {defuzzifier}: {len(pts)} points"
    return np.array(pts), np.array(vals)


def table(path):
    """(header, rows as a float array) of a CSV (comma) or a fuzzylite .fld (space separated)."""
    text = pathlib.Path(path).read_text().splitlines()
    sep = "," if str(path).endswith(".csv") else None
    lines = [line for line in text if line.strip() and not line.startswith("#")]
    header = [h.lstrip("@") for h in lines[0].split(sep)]
    rows = [[number(c) for c in line.split(sep)] for line in lines[1:]]
    return header, np.array(rows, dtype=float)


def normalised(name):
    """A name with '-' and '_' left out: a .fis 'Food-Quality' is the identifier Food__Quality."""
    return name.replace("-", "").replace("_", "")


def columns(header, variables):
    """The column of `header` of each variable (by normalised name), or None where there is none."""
    index = {normalised(h): k for k, h in enumerate(header)}
    return [index.get(normalised(v.name)) for v in variables]


def max_difference(got, expected):
    """max |got - expected| with NaN equal to NaN (and inf where one is NaN and not the other)."""
    got, expected = np.asarray(got, dtype=float), np.asarray(expected, dtype=float)
    both_nan = np.isnan(got) & np.isnan(expected)
    one_nan = np.isnan(got) ^ np.isnan(expected)
    if one_nan.any():
        return math.inf
    d = np.abs(np.where(both_nan, 0.0, got - expected))
    return float(d.max()) if d.size else 0.0
