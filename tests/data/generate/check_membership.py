#!/usr/bin/python3
"""Cross-checks the membership reference data (never writes it).

  /usr/bin/python3 check_membership.py ../membership_fuzzylite.csv ../membership_octave.csv

1. fuzzylite vs Octave on the cases both have (the Octave rows are the same functions in MATLAB's
   parameter order, mapped back here).
2. Both vs the formulas documented in fuzzy/include/fuzzy/membership.hpp, written out below from the
   header's text (a check that the header means what the peers compute; it is not reference data).
Prints the largest difference per type and every row above 1e-12; exits 1 if there is one.
"""
import csv
import math
import sys
from collections import defaultdict


def header_mu(t, p, x):
    """Our header's documented semantics (fuzzy/membership.hpp), long names and our order."""
    if t == "triangle":
        a, b, c = p
        if x < a or x > c:
            return 0.0
        if x == b:
            return 1.0
        return (x - a) / (b - a) if x < b else (c - x) / (c - b)
    if t == "trapezoid":
        a, b, c, d = p
        if x < a or x > d:
            return 0.0
        if x < b:
            return (x - a) / (b - a)
        if x <= c:
            return 1.0
        return (d - x) / (d - c)
    if t == "rectangle":
        return 1.0 if p[0] <= x <= p[1] else 0.0
    if t == "gaussian":
        m, s = p
        return math.exp(-(x - m) ** 2 / (2 * s * s))
    if t == "gaussian2":
        m1, s1, m2, s2 = p
        if x < m1:
            return math.exp(-(x - m1) ** 2 / (2 * s1 * s1))
        if x <= m2:
            return 1.0
        return math.exp(-(x - m2) ** 2 / (2 * s2 * s2))
    if t == "bell":
        c, w, s = p
        return 1 / (1 + abs((x - c) / w) ** (2 * s))
    sig = lambda x, i, s: 1 / (1 + math.exp(-s * (x - i)))
    if t == "sigmoid":
        return sig(x, p[0], p[1])
    if t == "dsigmoid":
        left, rising, falling, right = p
        return sig(x, left, rising) - sig(x, right, falling)
    if t == "psigmoid":
        left, rising, falling, right = p
        return sig(x, left, rising) * sig(x, right, falling)

    def s_shape(x, a, b):
        if x <= a:
            return 0.0
        if x <= (a + b) / 2:
            return 2 * ((x - a) / (b - a)) ** 2
        if x < b:
            return 1 - 2 * ((x - b) / (b - a)) ** 2
        return 1.0
    if t == "sshape":
        return s_shape(x, *p)
    if t == "zshape":
        return 1 - s_shape(x, *p)
    if t == "pishape":
        bl, tl, tr, br = p
        if x <= tl:
            return s_shape(x, bl, tl)
        if x <= tr:
            return 1.0
        return 1 - s_shape(x, tr, br)
    if t == "ramp":
        s, e = p
        if s < e:
            return 0.0 if x <= s else 1.0 if x >= e else (x - s) / (e - s)
        return 0.0 if x >= s else 1.0 if x <= e else (s - x) / (s - e)
    if t == "cosine":
        c, w = p
        return 0.5 * (1 + math.cos(2 * math.pi * (x - c) / w)) if abs(x - c) <= w / 2 else 0.0
    if t == "concave":
        i, e = p
        if i <= e:
            return (e - i) / (2 * e - i - x) if x < e else 1.0
        return (i - e) / (-2 * e + i + x) if x > e else 1.0
    if t == "spike":
        c, w = p
        return math.exp(-abs(10 * (x - c) / w))
    if t == "binary":
        s, d = p
        return (1.0 if x >= s else 0.0) if d > 0 else (1.0 if x <= s else 0.0)
    if t == "points":
        xs, ys = p[0::2], p[1::2]
        if x <= xs[0]:
            return ys[0]
        if x >= xs[-1]:
            return ys[-1]
        for k in range(len(xs) - 1):
            if xs[k] <= x <= xs[k + 1]:
                return ys[k] + (ys[k + 1] - ys[k]) * (x - xs[k]) / (xs[k + 1] - xs[k])
    raise ValueError(t)


def matlab_to_long(t, p):
    if t == "trimf":
        return "triangle", p
    if t == "trapmf":
        return "trapezoid", p
    if t == "gaussmf":
        return "gaussian", [p[1], p[0]]
    if t == "gauss2mf":
        return "gaussian2", [p[1], p[0], p[3], p[2]]
    if t == "gbellmf":
        return "bell", [p[2], p[0], p[1]]
    if t == "sigmf":
        return "sigmoid", [p[1], p[0]]
    if t in ("dsigmf", "psigmf"):
        return ("dsigmoid" if t == "dsigmf" else "psigmoid"), [p[1], p[0], p[2], p[3]]
    if t == "smf":
        return "sshape", p
    if t == "zmf":
        return "zshape", p
    if t == "pimf":
        return "pishape", p
    raise ValueError(t)


def rows(path):
    with open(path) as f:
        for r in csv.DictReader(f):
            p = [float(v) for v in r["params"].split()]
            yield r["type"], r["params"], p, float(r["x"]), float(r["mu"])


def main():
    fl_path, oct_path = sys.argv[1], sys.argv[2]
    worst = defaultdict(float)
    bad = []
    fl = {}
    for t, ps, p, x, mu in rows(fl_path):
        fl[(t, tuple(p), x)] = mu
        d = abs(mu - header_mu(t, p, x))
        worst[("fuzzylite-vs-header", t)] = max(worst[("fuzzylite-vs-header", t)], d)
        if d > 1e-12:
            bad.append(("fuzzylite-vs-header", t, ps, x, mu, header_mu(t, p, x)))
    for t, ps, p, x, mu in rows(oct_path):
        lt, lp = matlab_to_long(t, p)
        d = abs(mu - header_mu(lt, lp, x))
        worst[("octave-vs-header", t)] = max(worst[("octave-vs-header", t)], d)
        if d > 1e-12:
            bad.append(("octave-vs-header", t, ps, x, mu, header_mu(lt, lp, x)))
        key = (lt, tuple(lp), x)
        if key in fl:
            d = abs(mu - fl[key])
            worst[("octave-vs-fuzzylite", t)] = max(worst[("octave-vs-fuzzylite", t)], d)
            if d > 1e-12:
                bad.append(("octave-vs-fuzzylite", t, ps, x, mu, fl[key]))
        else:
            bad.append(("octave case missing from fuzzylite", t, ps, x, mu, float("nan")))
    for (what, t), d in sorted(worst.items()):
        print("%-22s %-10s max |diff| = %.3g" % (what, t, d))
    for b in bad:
        print("DIFF %s %s [%s] x=%r: %r vs %r" % b)
    return 1 if bad else 0


if __name__ == "__main__":
    sys.exit(main())
