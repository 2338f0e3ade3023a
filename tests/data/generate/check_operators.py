#!/usr/bin/python3
"""Cross-checks norms_hedges_fuzzylite.csv against the formulas documented in fuzzy/norms.hpp and
fuzzy/hedge.hpp (written out below from the headers' text). Not reference data: a check that the
headers mean what fuzzylite computes. Exits 1 on any difference above 1e-15.

  /usr/bin/python3 check_operators.py ../norms_hedges_fuzzylite.csv
"""
import csv
import math
import sys

T = {
    "minimum": lambda a, b: min(a, b),
    "product": lambda a, b: a * b,
    "bounded_difference": lambda a, b: max(0.0, a + b - 1),
    "drastic": lambda a, b: b if a == 1 else a if b == 1 else 0.0,
    "einstein": lambda a, b: a * b / (2 - (a + b - a * b)),
    "hamacher": lambda a, b: 0.0 if a == b == 0 else a * b / (a + b - a * b),
    "nilpotent_minimum": lambda a, b: min(a, b) if a + b > 1 else 0.0,
}
S = {
    "maximum": lambda a, b: max(a, b),
    "probabilistic_sum": lambda a, b: a + b - a * b,
    "bounded_sum": lambda a, b: min(1.0, a + b),
    "drastic": lambda a, b: b if a == 0 else a if b == 0 else 1.0,
    "einstein": lambda a, b: (a + b) / (1 + a * b),
    "hamacher": lambda a, b: 1.0 if a == b == 1 else (a + b - 2 * a * b) / (1 - a * b),
    "nilpotent_maximum": lambda a, b: max(a, b) if a + b < 1 else 1.0,
    "normalized_sum": lambda a, b: (a + b) / max(1.0, a + b),
    "unbounded_sum": lambda a, b: a + b,
}
H = {
    "not": lambda m: 1 - m,
    "very": lambda m: m * m,
    "somewhat": lambda m: math.sqrt(m),
    "extremely": lambda m: 2 * m * m if m <= 0.5 else 1 - 2 * (1 - m) ** 2,
    "seldom": lambda m: math.sqrt(m / 2) if m <= 0.5 else 1 - math.sqrt((1 - m) / 2),
    "any": lambda m: 1.0,
}
bad = 0
worst = {}
for r in csv.DictReader(open(sys.argv[1])):
    a, v = float(r["a"]), float(r["value"])
    if r["kind"] == "hedge":
        want = H[r["name"]](a)
    else:
        b = float(r["b"])
        want = (T if r["kind"] == "tnorm" else S)[r["name"]](a, b)
    d = abs(v - want)
    k = (r["kind"], r["name"])
    worst[k] = max(worst.get(k, 0.0), d)
    if d > 1e-15:
        bad += 1
        print("DIFF", r, "header formula:", want)
for k, d in sorted(worst.items()):
    print("%-6s %-20s max |fuzzylite - header| = %.3g" % (k[0], k[1], d))
sys.exit(1 if bad else 0)
