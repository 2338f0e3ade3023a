#!/usr/bin/python3
"""Cross-checks the paper's reference tables against each other (never writes them).

  /usr/bin/python3 check_paper.py       (from tests/data/)

For every file and every (engine, defuzzifier) it shares with paper_exact.csv: the largest absolute
difference from the exact value, and where. Exits 1 if fuzzylite at resolution 1e6 is not within
1e-10 of the exact centroid (the independent cross-check of the exact computation).
"""
import csv
import os
import sys

here = os.getcwd()


def load(name):
    out = {}
    with open(os.path.join(here, name)) as f:
        for r in csv.DictReader(f):
            out[(r["engine"], r["defuzzifier"], r["e"], r["de"])] = float(r["value"])
    return out


exact = load("paper_exact.csv")
status = 0
for name in ("paper_fuzzylite1e6.csv", "paper_fuzzylite100.csv", "paper_octave101.csv"):
    other = load(name)
    worst = {}
    for k, v in other.items():
        if k not in exact:
            print("%s: %s not in paper_exact.csv" % (name, k))
            status = 1
            continue
        d = abs(v - exact[k])
        g = k[:2]
        if d >= worst.get(g, (-1.0,))[0]:
            worst[g] = (d, k[2], k[3])
    counts = {}
    for k in other:
        counts[k[:2]] = counts.get(k[:2], 0) + 1
    for g, (d, e, de) in sorted(worst.items()):
        print("%-24s %-4s %-9s %3d points  max |value - exact| = %.3g  at e=%s de=%s"
              % (name, g[0], g[1], counts[g], d, e, de))
        if name == "paper_fuzzylite1e6.csv" and g[1] == "centroid" and d > 1e-10:
            status = 1
sys.exit(status)
