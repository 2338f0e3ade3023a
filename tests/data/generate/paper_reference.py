#!/usr/bin/python3
"""The paper's engines (rules/paper/{kp,ki,kd,flc}.ini): exact reference values, and the same engines
for the peers.

  /usr/bin/python3 tests/data/generate/paper_reference.py        (from the repository root)

Reads the engine definitions from rules/paper/*.ini and the rule tables from rules/paper/*.rules (a
minimal reader of exactly what those files use: triangles, min/max/min/max, centroid, table blocks;
anything else is an error, so a change to the files cannot go unnoticed). Writes into tests/data/:

  paper_points.csv        e,de: the 11x11 grid over [-1, 1]^2 (step 0.2) and 200 seeded random points,
                          printed with %.17g; the peers read their inputs from this file
  paper_exact.csv         engine,defuzzifier,e,de,value: exact values, computed here in rational
                          arithmetic (fractions.Fraction) from the exact double inputs; centroid for
                          kp, ki, kd, flc; bisector, mom, som, lom for kp
  engines/*.fll           the four engines for fuzzylite 6.0 (17 significant digits)
  engines/*.fis           the four engines for Octave's fuzzy-logic-toolkit (17 significant digits)

Exact method. With min implication and max aggregation the aggregated set
mu(z) = max_L min(W_L, mu_L(z)) on the output range is piecewise linear. The breakpoints are the
vertices of every fired output triangle, the two points where each triangle crosses its clip level
W_L, the ends of the range, and every crossing of two clipped terms inside an interval where both
are linear. On each resulting piece mu is linear and is integrated exactly (area and first moment of
a trapezoid). The centroid is moment/area. The bisector solves a quadratic inside the piece where the
running area reaches half (square root taken with 60 significant digits). The maximisers are the
pieces (or points) where mu equals its maximum height: som = smallest, lom = largest,
mom = (som + lom) / 2 (the midpoint of the smallest and largest maximiser, as fuzzylite does; MATLAB
and Octave average the sampled maximisers instead, which differs when the maximisers are not one
interval: this script reports how often that happens).
"""
import decimal
import os
import random
import re
import sys
from fractions import Fraction as F

ROOT = os.path.abspath(os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", ".."))
RULES = os.path.join(ROOT, "rules", "paper")
DATA = os.path.join(ROOT, "tests", "data")
ENGINES = ("kp", "ki", "kd", "flc")
SEED = 20240611
N_RANDOM = 200


# ---------------------------------------------------------------------------------------------
# Reading rules/paper
# ---------------------------------------------------------------------------------------------
class Variable:
    def __init__(self, name):
        self.name = name
        self.lo = self.hi = None
        self.terms = []  # (name, (a, b, c)) with Fractions, as written in the file
        self.defuzzifier = None


class Engine:
    def __init__(self, name):
        self.name = name
        self.settings = {}
        self.inputs = []
        self.output = None
        self.rules = []  # (e term, de term, output term)


def strip_comment(line):
    return re.split(r"[;#]", line, 1)[0].strip()


def read_engine(name):
    eng = Engine(name)
    section = None
    var = None
    with open(os.path.join(RULES, name + ".ini")) as f:
        for raw in f:
            line = strip_comment(raw)
            if not line:
                continue
            m = re.fullmatch(r"\[(\w+)(?:\s+(\w+))?\]", line)
            if m:
                section = m.group(1)
                if section in ("input", "output"):
                    var = Variable(m.group(2))
                    (eng.inputs.append(var) if section == "input" else setattr(eng, "output", var))
                elif section != "engine":
                    raise SystemExit("%s.ini: unexpected section %s" % (name, line))
                continue
            key, value = [s.strip() for s in line.split("=", 1)]
            if section == "engine":
                eng.settings[key] = value
            elif key == "range":
                var.lo, var.hi = [F(v) for v in value.split()]
            elif key.startswith("term "):
                words = value.split()
                if words[0] != "triangle" or len(words) != 4:
                    raise SystemExit("%s.ini: only triangles are expected: %s" % (name, line))
                a, b, c = [F(v) for v in words[1:]]
                if not (a < b < c):
                    raise SystemExit("%s.ini: expected a < b < c: %s" % (name, line))
                var.terms.append((key.split()[1], (a, b, c)))
            elif key == "defuzzifier":
                var.defuzzifier = value
            elif key == "default":
                pass  # never used: at least one rule fires everywhere in [-1, 1]^2
            else:
                raise SystemExit("%s.ini: unexpected key %s" % (name, key))
    s = eng.settings
    expected = {"conjunction": "min", "disjunction": "max", "implication": "min", "aggregation": "max"}
    for k, v in expected.items():
        if s.get(k) != v:
            raise SystemExit("%s.ini: this script implements %s = %s only" % (name, k, v))
    if eng.output.defuzzifier != "centroid":
        raise SystemExit("%s.ini: expected defuzzifier = centroid" % name)
    if [v.name for v in eng.inputs] != ["e", "de"]:
        raise SystemExit("%s.ini: expected inputs e, de" % name)
    read_table(eng, os.path.join(RULES, s["rules"]))
    return eng


def read_table(eng, path):
    """The table block of the rule language: 'table ROW \\ COL -> OUT', a header row, one row per term."""
    lines = [strip_comment(l) for l in open(path)]
    lines = [l for l in lines if l]
    m = re.fullmatch(r"table\s+(\w+)\s*\\\s*(\w+)\s*->\s*(\w+)", lines[0])
    if not m or lines[-1] != "end":
        raise SystemExit("%s: expected exactly one table block" % path)
    row_var, col_var, out = m.groups()
    if out != eng.output.name or {row_var, col_var} != {"e", "de"}:
        raise SystemExit("%s: unexpected table header %s" % (path, lines[0]))
    cols = lines[1].split()
    for line in lines[2:-1]:
        words = line.split()
        if len(words) != len(cols) + 1:
            raise SystemExit("%s: bad table row %s" % (path, line))
        for col, cell in zip(cols, words[1:]):
            e, de = (words[0], col) if row_var == "e" else (col, words[0])
            eng.rules.append((e, de, cell))
    names_in = {n for n, _ in eng.inputs[0].terms}
    names_out = {n for n, _ in eng.output.terms}
    for e, de, o in eng.rules:
        if e not in names_in or de not in names_in or o not in names_out:
            raise SystemExit("%s: unknown term in rule %s %s %s" % (path, e, de, o))
    if len(eng.rules) != 25:
        raise SystemExit("%s: expected a 5x5 table" % path)


# ---------------------------------------------------------------------------------------------
# Exact evaluation
# ---------------------------------------------------------------------------------------------
def tri(t, z):
    a, b, c = t
    if z <= a or z >= c:
        return F(0)
    if z == b:
        return F(1)
    return (z - a) / (b - a) if z < b else (c - z) / (c - b)


def activations(eng, e, de):
    """W_L per output term: max over rules with consequent L of min(mu_e, mu_de) (exact)."""
    mu_e = {n: tri(t, e) for n, t in eng.inputs[0].terms}
    mu_de = {n: tri(t, de) for n, t in eng.inputs[1].terms}
    w = {n: F(0) for n, _ in eng.output.terms}
    for te, tde, to in eng.rules:
        w[to] = max(w[to], min(mu_e[te], mu_de[tde]))
    return w


def pieces(eng, w):
    """The aggregated set as linear pieces [(p, q, mu(p), mu(q))] covering the output range."""
    lo, hi = eng.output.lo, eng.output.hi
    fired = [(t, w[n]) for n, t in eng.output.terms if w[n] > 0]
    if not fired:
        raise SystemExit("no rule fired")

    def f(k, z):
        t, level = fired[k]
        return min(level, tri(t, z))

    pts = {lo, hi}
    for (a, b, c), level in fired:
        pts.update([a, b, c, a + level * (b - a), c - level * (c - b)])
    pts = sorted(p for p in pts if lo <= p <= hi)
    fine = set(pts)
    for p, q in zip(pts, pts[1:]):  # every clipped term is linear on [p, q]: add pairwise crossings
        for i in range(len(fired)):
            for j in range(i + 1, len(fired)):
                dp = f(i, p) - f(j, p)
                dq = f(i, q) - f(j, q)
                if dp * dq < 0:
                    fine.add(p + (q - p) * dp / (dp - dq))
    fine = sorted(fine)
    mu = lambda z: max(f(k, z) for k in range(len(fired)))
    out = [(p, q, mu(p), mu(q)) for p, q in zip(fine, fine[1:])]
    # on each piece mu must be linear: check at the midpoint (and the thirds)
    for p, q, mp, mq in out:
        for s in (F(1, 3), F(1, 2), F(2, 3)):
            assert mu(p + s * (q - p)) == mp + s * (mq - mp)
    return out


def centroid(ps):
    area = sum((q - p) * (mp + mq) / 2 for p, q, mp, mq in ps)
    moment = sum((q - p) * (p * (2 * mp + mq) + q * (mp + 2 * mq)) / 6 for p, q, mp, mq in ps)
    return moment / area


def bisector(ps):
    """z with area(lo..z) = area/2; unique unless mu vanishes on an interval around it (reported)."""
    decimal.getcontext().prec = 60
    area = sum((q - p) * (mp + mq) / 2 for p, q, mp, mq in ps)
    half = area / 2
    acc = F(0)
    for p, q, mp, mq in ps:
        a = (q - p) * (mp + mq) / 2
        if acc + a >= half and a > 0:
            r = half - acc  # area needed inside [p, q]: mp*t + s*t^2/2 = r, t = z - p
            s = (mq - mp) / (q - p)
            if s == 0:
                return float(p + r / mp), False
            # t = 2r / (mp + sqrt(mp^2 + 2 s r)) (no cancellation)
            disc = mp * mp + 2 * s * r
            D = decimal.Decimal
            root = (D(disc.numerator) / D(disc.denominator)).sqrt()
            t = D(2 * r.numerator) / D(r.denominator) / (D(mp.numerator) / D(mp.denominator) + root)
            z = D(p.numerator) / D(p.denominator) + t
            # not unique when the half is reached exactly at q and mu is 0 right after q
            ambiguous = (acc + a == half and mq == 0)
            return float(z), ambiguous
        acc += a
    raise AssertionError("bisector not found")


def maxima(ps):
    """(som, lom, mom, number of disjoint maximiser intervals)."""
    h = max(max(mp, mq) for _, _, mp, mq in ps)
    ivs = []
    for p, q, mp, mq in ps:
        if mp == h and mq == h:
            ivs.append([p, q])
        else:
            if mp == h:
                ivs.append([p, p])
            if mq == h:
                ivs.append([q, q])
    ivs.sort()
    merged = [ivs[0]]
    for a, b in ivs[1:]:
        if a <= merged[-1][1]:
            merged[-1][1] = max(merged[-1][1], b)
        else:
            merged.append([a, b])
    som, lom = merged[0][0], merged[-1][1]
    return som, lom, (som + lom) / 2, len(merged)


# ---------------------------------------------------------------------------------------------
# Points and peer files
# ---------------------------------------------------------------------------------------------
def points():
    grid = [float(F(i - 5, 5)) for i in range(11)]  # -1, -0.8, ..., 1 (nearest doubles)
    pts = [(e, de) for e in grid for de in grid]
    rng = random.Random(SEED)
    pts += [(rng.uniform(-1.0, 1.0), rng.uniform(-1.0, 1.0)) for _ in range(N_RANDOM)]
    return pts


def g17(x):
    return "%.17g" % float(x)


def write_fll(eng, path):
    out = ["Engine: %s" % eng.name]
    for v in eng.inputs:
        out += ["InputVariable: %s" % v.name, "  enabled: true",
                "  range: %s %s" % (g17(v.lo), g17(v.hi)), "  lock-range: false"]
        out += ["  term: %s Triangle %s" % (n, " ".join(g17(x) for x in t)) for n, t in v.terms]
    v = eng.output
    out += ["OutputVariable: %s" % v.name, "  enabled: true",
            "  range: %s %s" % (g17(v.lo), g17(v.hi)), "  lock-range: false",
            "  aggregation: Maximum", "  defuzzifier: Centroid 100", "  default: nan",
            "  lock-previous: false"]
    out += ["  term: %s Triangle %s" % (n, " ".join(g17(x) for x in t)) for n, t in v.terms]
    out += ["RuleBlock: table", "  enabled: true", "  conjunction: Minimum", "  disjunction: Maximum",
            "  implication: Minimum", "  activation: General"]
    out += ["  rule: if e is %s and de is %s then %s is %s" % (e, de, v.name, o) for e, de, o in eng.rules]
    with open(path, "w") as f:
        f.write("\n".join(out) + "\n")


def write_fis(eng, path):
    v = eng.output
    out = ["[System]", "Name='%s'" % eng.name, "Type='mamdani'", "Version=2.0", "NumInputs=2",
           "NumOutputs=1", "NumRules=%d" % len(eng.rules), "AndMethod='min'", "OrMethod='max'",
           "ImpMethod='min'", "AggMethod='max'", "DefuzzMethod='centroid'", ""]
    for k, var in enumerate(eng.inputs + [v]):
        kind = "Input%d" % (k + 1) if k < 2 else "Output1"
        out += ["[%s]" % kind, "Name='%s'" % var.name, "Range=[%s %s]" % (g17(var.lo), g17(var.hi)),
                "NumMFs=%d" % len(var.terms)]
        out += ["MF%d='%s':'trimf',[%s]" % (i + 1, n, " ".join(g17(x) for x in t))
                for i, (n, t) in enumerate(var.terms)]
        out.append("")
    idx_in = {n: i + 1 for i, (n, _) in enumerate(eng.inputs[0].terms)}
    idx_de = {n: i + 1 for i, (n, _) in enumerate(eng.inputs[1].terms)}
    idx_out = {n: i + 1 for i, (n, _) in enumerate(v.terms)}
    out.append("[Rules]")
    out += ["%d %d, %d (1) : 1" % (idx_in[e], idx_de[de], idx_out[o]) for e, de, o in eng.rules]
    with open(path, "w") as f:
        f.write("\n".join(out) + "\n")


def main():
    engines = {n: read_engine(n) for n in ENGINES}
    pts = points()
    os.makedirs(os.path.join(DATA, "engines"), exist_ok=True)
    with open(os.path.join(DATA, "paper_points.csv"), "w") as f:
        f.write("e,de\n")
        for e, de in pts:
            f.write("%s,%s\n" % (g17(e), g17(de)))
    for n, eng in engines.items():
        write_fll(eng, os.path.join(DATA, "engines", n + ".fll"))
        write_fis(eng, os.path.join(DATA, "engines", n + ".fis"))

    # closed forms (exact rational results)
    def exact(n, e, de):
        return centroid(pieces(engines[n], activations(engines[n], F(e), F(de))))
    checks = [("kp", 0, 0, F(2, 3)), ("kp", -1, -1, F(1, 9)), ("ki", -1, -1, F(1, 6)),
              ("ki", 0, 0, F(1, 2)), ("kd", 0, 0, F(1, 2))]
    for n, e, de, want in checks:
        got = exact(n, e, de)
        if got != want:
            raise SystemExit("closed form failed: F_%s(%d, %d) = %s, expected %s" % (n, e, de, got, want))
    print("closed forms: F_KP(0,0)=2/3 F_KP(-1,-1)=1/9 F_KI(-1,-1)=1/6 F_KI(0,0)=F_KD(0,0)=1/2 hold exactly",
          file=sys.stderr)

    rows = []
    stats = {"not_interval": 0, "tied_terms": 0, "ambiguous_bisector": 0, "float_membership_inexact": 0}
    for n in ENGINES:
        eng = engines[n]
        for e, de in pts:
            w = activations(eng, F(e), F(de))
            ps = pieces(eng, w)
            rows.append((n, "centroid", e, de, float(centroid(ps))))
            if n != "kp":
                continue
            z, ambiguous = bisector(ps)
            stats["ambiguous_bisector"] += ambiguous
            rows.append((n, "bisector", e, de, z))
            som, lom, mom, count = maxima(ps)
            stats["not_interval"] += count > 1
            top = max(w.values())
            stats["tied_terms"] += sum(1 for v in w.values() if v == top) > 1
            rows += [(n, "mom", e, de, float(mom)), (n, "som", e, de, float(som)),
                     (n, "lom", e, de, float(lom))]
            # Are the input memberships exact in double arithmetic (plain formula)? If so, an
            # engine in doubles sees exactly the same W_L (and the same ties) as this script.
            for t in (t for _, t in eng.inputs[0].terms):
                for x in (e, de):
                    a, b, c = [float(v) for v in t]
                    fx = 0.0 if x <= a or x >= c else (x - a) / (b - a) if x < b else (c - x) / (c - b)
                    if F(fx) != tri(t, F(x)):
                        stats["float_membership_inexact"] += 1
    with open(os.path.join(DATA, "paper_exact.csv"), "w") as f:
        f.write("engine,defuzzifier,e,de,value\n")
        for n, d, e, de, v in rows:
            f.write("%s,%s,%s,%s,%s\n" % (n, d, g17(e), g17(de), g17(v)))
    print("points: %d; rows: %d; kp: maximisers not one interval at %d points, several output terms "
          "tied at the maximum at %d points, ambiguous bisector at %d points; input memberships not "
          "exact in doubles: %d of %d" % (len(pts), len(rows), stats["not_interval"], stats["tied_terms"],
                                          stats["ambiguous_bisector"], stats["float_membership_inexact"],
                                          len(pts) * 10), file=sys.stderr)


if __name__ == "__main__":
    main()
