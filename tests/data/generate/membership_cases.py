#!/usr/bin/python3
"""Membership-function test cases: which functions, which parameters, which x.

Writes (into the directory given as the only argument, default: tests/data/generate/):
  membership_cases_fuzzylite.csv   type,params,x  long names, fuzzylite's (= our) parameter order
  membership_cases_octave.csv      type,params,x  MATLAB names, MATLAB's parameter order
and, next to them in tests/data/, the closed-form rows for the one type no peer has:
  ../membership_closed_form.csv    source,type,params,x,mu   (singleton)

The values themselves are computed by the peers: generate/fl_reference.cpp (fuzzylite 6.0) and
generate/octave_reference.m (Octave fuzzy-logic-toolkit). This script only chooses the cases.
Parameters and x are written with repr() (shortest round-trip decimal), so every program reads back
exactly the same double.

Cases where the peers disagree with each other or with our header's documented semantics are
deliberately NOT listed (see DISPUTED below and tests/data/README.md).
"""
import os
import sys

# (type, params in our order). Long names = fuzzylite classes with the same parameter order:
#   triangle=Triangle(a b c)  trapezoid=Trapezoid(a b c d)  rectangle=Rectangle(start end)
#   gaussian=Gaussian(mean sd)  gaussian2=GaussianProduct(meanA sdA meanB sdB)
#   bell=Bell(center width slope)  sigmoid=Sigmoid(inflection slope)
#   dsigmoid=SigmoidDifference(left rising falling right)
#   psigmoid=SigmoidProduct(left rising falling right)  sshape=SShape(start end)
#   zshape=ZShape(start end)  pishape=PiShape(bl tl tr br)  ramp=Ramp(start end)
#   cosine=Cosine(center width)  concave=Concave(inflection end)  spike=Spike(center width)
#   binary=Binary(start direction)  points=Discrete(x0 y0 x1 y1 ...)
CASES = [
    ("triangle", [-1, 0, 1]),
    ("triangle", [0, 0.25, 1]),
    ("triangle", [0.5, 1, 1.5]),
    ("triangle", [0, 0, 1]),          # left shoulder (a == b)
    ("triangle", [-1, 1, 1]),         # right shoulder (b == c)
    ("trapezoid", [-1, -0.5, 0.5, 1]),
    ("trapezoid", [0, 0.2, 0.2, 1]),  # b == c: a triangle
    ("trapezoid", [0, 0, 0.5, 1]),    # left shoulder
    ("trapezoid", [-2, -1, 3, 3.5]),
    ("trapezoid", [0, 0.5, 1, 1]),    # right shoulder
    ("rectangle", [-0.5, 0.5]),
    ("rectangle", [0.2, 1.7]),
    ("gaussian", [0, 1]),
    ("gaussian", [0.3, 0.15]),
    ("gaussian", [-2, 2.5]),
    ("gaussian2", [0, 0.5, 1, 0.3]),  # 1 on [0, 1]
    ("gaussian2", [0.5, 0.2, 0.5, 0.4]),
    ("gaussian2", [-1, 1, 2, 0.25]),
    ("bell", [0, 2, 3]),
    ("bell", [1, 0.5, 1]),
    ("bell", [-1, 1.5, 0.5]),         # non-integer slope (fuzzylite only; the toolkit wants integers)
    ("sigmoid", [0, 5]),
    ("sigmoid", [0.5, -10]),
    ("sigmoid", [-1, 0.8]),
    ("dsigmoid", [-1, 5, 5, 1]),
    ("dsigmoid", [0, 10, 10, 2]),
    ("dsigmoid", [0.2, 3, 3, 0.8]),
    ("psigmoid", [-1, 5, -5, 1]),
    ("psigmoid", [0, 2, -8, 3]),
    ("psigmoid", [0.5, 10, 4, 1]),    # two rising sigmoids
    ("sshape", [0, 1]),
    ("sshape", [-2, 3]),
    ("zshape", [0, 1]),
    ("zshape", [-1, 2]),
    ("pishape", [-1, 0, 0.5, 2]),
    ("pishape", [0, 1, 1, 2]),        # b == c
    ("pishape", [0, 0.5, 0.75, 1]),
    ("ramp", [0, 1]),
    ("ramp", [1, -1]),                # falling
    ("ramp", [-0.5, 2]),
    ("cosine", [0, 2]),
    ("cosine", [0.5, 0.5]),
    ("concave", [0.5, 1]),            # increasing (inflection <= end)
    ("concave", [0.5, 0]),            # decreasing (inflection > end)
    ("concave", [-1, 2]),
    ("spike", [0, 1]),
    ("spike", [0.5, 2]),
    ("binary", [0.5, 1]),             # rising: direction > start and > 0 (both conventions agree)
    ("binary", [0.5, -1]),            # falling: direction < start and < 0
    ("binary", [-0.3, 5]),
    ("binary", [0.2, -3]),
    ("points", [0, 0, 0.5, 1, 1, 0]),
    ("points", [-1, 0.2, 0, 0.2, 0.3, 1, 0.7, 1, 1, 0]),  # ends held at 0.2 and 0 outside
    ("points", [-2, 1, -1, 0.25, 1, 0.75, 2, 0]),
]

# Left out on purpose: the peers' semantics differ from each other or from our header.
DISPUTED = [
    ("binary", [0.5, 0.2], "fuzzylite: direction compared with start (0.2 < 0.5: falling); "
                           "our header: sign of direction (> 0: rising)"),
    ("dsigmoid", [0, 10, 3, 2], "sig(left) - sig(right) < 0 for x < -0.86: fuzzylite returns |a - b|, "
                                "Octave max(0, min(1, a - b)), our header a - b"),
]


def vertices(t, p):
    """Abscissae worth sampling exactly: vertices, inflections, plateau ends."""
    if t == "triangle":
        return list(p)
    if t in ("trapezoid", "pishape"):
        return list(p) + [(p[0] + p[1]) / 2, (p[2] + p[3]) / 2]
    if t in ("rectangle", "ramp", "concave"):
        return list(p)
    if t in ("sshape", "zshape"):
        return list(p) + [(p[0] + p[1]) / 2]
    if t == "gaussian":
        return [p[0], p[0] - p[1], p[0] + p[1], p[0] - 3 * p[1], p[0] + 3 * p[1]]
    if t == "gaussian2":
        return [p[0], p[2], p[0] - p[1], p[2] + p[3], p[0] - 3 * p[1], p[2] + 3 * p[3]]
    if t == "bell":
        return [p[0], p[0] - p[1], p[0] + p[1], p[0] - 3 * p[1], p[0] + 3 * p[1]]
    if t == "sigmoid":
        return [p[0], p[0] - 3 / abs(p[1]), p[0] + 3 / abs(p[1])]
    if t in ("dsigmoid", "psigmoid"):
        return [p[0], p[3], p[0] - 3 / abs(p[1]), p[3] + 3 / abs(p[2])]
    if t == "cosine":
        return [p[0], p[0] - p[1] / 2, p[0] + p[1] / 2, p[0] - p[1] / 4, p[0] + p[1] / 4]
    if t == "spike":
        return [p[0], p[0] - p[1] / 2, p[0] + p[1] / 2, p[0] - p[1] / 10, p[0] + p[1] / 10]
    if t == "binary":
        return [p[0], p[0] - 1, p[0] + 1]
    if t == "points":
        return list(p[0::2])
    raise ValueError(t)


def xs_for(t, p):
    """~20 abscissae: the vertices, 2 points outside on each side, and a grid across the span."""
    v = vertices(t, p)
    lo, hi = min(v), max(v)
    if hi - lo < 1e-9:
        lo, hi = lo - 1, hi + 1
    span = hi - lo
    xs = set(float(x) for x in v)
    extra = [lo - span, lo - 0.25 * span, hi + 0.25 * span, hi + span]
    n = 12
    extra += [lo + k * span / n for k in range(1, n)]
    for x in extra:
        x = round(x, 4)  # 4 decimals: readable
        if all(abs(x - w) > 1e-5 for w in xs):
            xs.add(x)
    out = sorted(xs)
    # never within 1e-6 of a vertex without being on it (fuzzylite compares with a 1e-6 tolerance)
    for x in out:
        for w in v:
            assert x == w or abs(x - w) > 1e-5, (t, p, x, w)
    return out


def fmt(x):
    x = float(x)
    return repr(int(x)) if x == int(x) and abs(x) < 1e15 else repr(x)


# MATLAB names and parameter orders, from our canonical parameters. None: no toolkit equivalent, or
# parameters the toolkit rejects (trimf needs a < b < c, trapmf a < b <= c < d, gbellmf an integer
# slope, smf/zmf a < b, pimf a < b <= c < d).
def to_matlab(t, p):
    if t == "triangle":
        return ("trimf", p) if p[0] < p[1] < p[2] else None
    if t == "trapezoid":
        return ("trapmf", p) if p[0] < p[1] <= p[2] < p[3] else None
    if t == "gaussian":
        return ("gaussmf", [p[1], p[0]])                  # sigma mean
    if t == "gaussian2":
        return ("gauss2mf", [p[1], p[0], p[3], p[2]])     # sigma1 mean1 sigma2 mean2
    if t == "bell":
        return ("gbellmf", [p[1], p[2], p[0]]) if float(p[2]).is_integer() else None  # a=width b=slope c
    if t == "sigmoid":
        return ("sigmf", [p[1], p[0]])                    # a=slope c=inflection
    if t == "dsigmoid":
        return ("dsigmf", [p[1], p[0], p[2], p[3]])       # a1 c1 a2 c2
    if t == "psigmoid":
        return ("psigmf", [p[1], p[0], p[2], p[3]])
    if t == "sshape":
        return ("smf", p)
    if t == "zshape":
        return ("zmf", p)
    if t == "pishape":
        return ("pimf", p) if p[0] < p[1] <= p[2] < p[3] else None
    return None


def main():
    here = sys.argv[1] if len(sys.argv) > 1 else os.path.dirname(os.path.abspath(__file__))
    data = os.path.dirname(here)
    n_fl = n_oct = 0
    with open(os.path.join(here, "membership_cases_fuzzylite.csv"), "w") as fl, \
         open(os.path.join(here, "membership_cases_octave.csv"), "w") as oc:
        fl.write("type,params,x\n")
        oc.write("type,params,x\n")
        for t, p in CASES:
            xs = xs_for(t, p)
            for x in xs:
                fl.write("%s,%s,%s\n" % (t, " ".join(fmt(v) for v in p), fmt(x)))
                n_fl += 1
            m = to_matlab(t, p)
            if m:
                for x in xs:
                    oc.write("%s,%s,%s\n" % (m[0], " ".join(fmt(v) for v in m[1]), fmt(x)))
                    n_oct += 1
    # Singleton: no peer has it as a membership function; 1 at the value, 0 elsewhere, by definition.
    with open(os.path.join(data, "membership_closed_form.csv"), "w") as f:
        f.write("source,type,params,x,mu\n")
        for value in (0.5, -1.25):
            for x in (value, value - 1, value + 1, value - 1e-3, value + 1e-3, 0.0 if value else 1.0):
                f.write("closed_form,singleton,%s,%s,%d\n" % (fmt(value), fmt(x), 1 if x == value else 0))
    print("cases: %d fuzzylite, %d octave" % (n_fl, n_oct), file=sys.stderr)


if __name__ == "__main__":
    main()
