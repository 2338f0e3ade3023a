#!/usr/bin/env python3
"""Exact centroid of the K_P table with gaussian output terms (engines/kp_gauss.ini), in closed form.

Independent of the C++ engine: the aggregated set max_k min(d_k, g_k(z)) of clipped gaussians is
split at every point where its formula can change (clip points m ± s·sqrt(-2 ln d), crossings of two
gaussians, of a gaussian with another set's clip level), and on each piece the dominant function is
a constant or one gaussian, integrated with erf. Inputs: the 5 triangles of rules/paper on e and de,
min / max / min / max. Writes kp_gauss_exact.csv (e,de,value) for the points of paper_points.csv.

    /usr/bin/python3 generate/gaussian_reference.py      (run in tests/data)
"""
import csv
import math

PEAKS = [-1.0, -0.5, 0.0, 0.5, 1.0]
NAMES = ["NB", "NS", "Z", "PS", "PB"]
OUT = {"ZE": 0.0, "PS": 1.0 / 3.0, "PM": 2.0 / 3.0, "PL": 1.0}
SIGMA = 1.0 / 6.0
TABLE = [
    "ZE PS PS PS ZE",
    "PS PS PM PS PS",
    "PM PS PM PM PM",
    "PM PM PM PS PL",
    "PL PM PM PS PL",
]


def tri(x, c):
    return max(0.0, 1.0 - abs(x - c) / 0.5)


def gauss(z, m):
    return math.exp(-((z - m) ** 2) / (2 * SIGMA * SIGMA))


def gauss_area_moment(m, a, b):
    """∫_a^b g and ∫_a^b z g for g = exp(-(z-m)^2 / 2s^2)."""
    s = SIGMA
    k = s * math.sqrt(math.pi / 2)
    ea = math.erf((a - m) / (s * math.sqrt(2)))
    eb = math.erf((b - m) / (s * math.sqrt(2)))
    area = k * (eb - ea)
    # ∫ (z - m) g = -s^2 [g]_a^b
    moment = m * area - s * s * (gauss(b, m) - gauss(a, m))
    return area, moment


def centroid(e, de):
    levels = {}
    for i, row in enumerate(TABLE):
        for j, term in enumerate(row.split()):
            d = min(tri(e, PEAKS[i]), tri(de, PEAKS[j]))
            if d > 0:
                levels[term] = max(levels.get(term, 0.0), d)
    sets = [(OUT[t], d) for t, d in levels.items()]
    pts = {0.0, 1.0}
    for m, d in sets:
        if d < 1:
            r = SIGMA * math.sqrt(-2 * math.log(d))
            pts.update([m - r, m + r])
    for m1, d1 in sets:
        for m2, d2 in sets:
            if m1 < m2:
                pts.add(0.5 * (m1 + m2))  # equal sigmas: the gaussians cross half-way
            if d2 < 1 and (m1, d1) != (m2, d2):
                r = SIGMA * math.sqrt(-2 * math.log(d2))  # g1 = d2
                pts.update([m1 - r, m1 + r])
    pts = sorted(p for p in pts if 0.0 <= p <= 1.0)
    area = moment = 0.0
    for a, b in zip(pts, pts[1:]):
        if b <= a:
            continue
        mid = 0.5 * (a + b)
        best, kind = -1.0, None
        for m, d in sets:
            g = gauss(mid, m)
            v = min(d, g)
            if v > best:
                best, kind = v, (("const", d) if d <= g else ("gauss", m))
        if kind[0] == "const":
            area += kind[1] * (b - a)
            moment += kind[1] * 0.5 * (b * b - a * a)
        else:
            A, M = gauss_area_moment(kind[1], a, b)
            area += A
            moment += M
    return moment / area


def main():
    with open("paper_points.csv") as f, open("kp_gauss_exact.csv", "w", newline="") as out:
        rows = list(csv.DictReader(f))
        out.write("e,de,value\n")
        for r in rows:
            e, de = float(r["e"]), float(r["de"])
            out.write("%s,%s,%.17g\n" % (r["e"], r["de"], centroid(e, de)))


if __name__ == "__main__":
    main()
