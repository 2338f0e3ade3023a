#!/usr/bin/python3
"""fuzzytrack against scikit-fuzzy from Python, in one run, on the same seeded points
(docs/python.md, "Benchmark against scikit-fuzzy").

    PYTHONPATH=build/python SKFUZZY_PATH=/path/to/folder-with-skfuzzy /usr/bin/python3 bench/python/bench_skfuzzy.py
    cmake --build build --target bench_python        (the same, with SKFUZZY_PATH from the environment)

Engines: the paper's K_P (rules/paper/kp.ini) and the tipper (fuzzylite's
mamdani/octave/mamdani_tip_calculator.fll, the Octave toolkit's demo; its exact values are checked by
the conformance tests against fuzzylite at resolution 10^6). scikit-fuzzy's models are in
skfuzzy_models.py (universes of 101 samples per variable).

Measured per engine:
  scikit-fuzzy single   ControlSystemSimulation: set the inputs, compute(), read the output; one
                        point at a time (--single points, default 200: ~17 ms each)
  scikit-fuzzy batch    the same simulation given NumPy arrays as inputs: one compute() for
                        --rows points (default 2000)
  fuzzytrack single     e.evaluate([x, y]) per point, on the --rows points
  fuzzytrack batch      one e.evaluate(X) on the (rows, 2) array
Times are wall-clock (time.perf_counter): scikit-fuzzy's are one pass, fuzzytrack's the median of
--repeat passes. Then scikit-fuzzy again on universes of 10001 samples (--fine points): its error
there is the part that sampling does not explain. Errors are against the exact centroid (fuzzytrack's batch result, which this script
first checks against the external references in tests/data/). The last line is
`speedup K_P python batch vs scikit-fuzzy: Nx`: scikit-fuzzy's batch time per row over fuzzytrack's.

Without scikit-fuzzy (SKFUZZY_PATH unset, or no skfuzzy/ in it) it prints
`skipped: scikit-fuzzy not found (set SKFUZZY_PATH)` and exits 0 (a benchmark, not a test).
"""
import argparse
import csv
import importlib
import os
import pathlib
import statistics
import sys
import time

import numpy as np

HERE = pathlib.Path(__file__).resolve().parent
SOURCE = HERE.parents[1]
TIPPER_FLL = "/usr/share/doc/fuzzylite/examples/mamdani/octave/mamdani_tip_calculator.fll"
SEED = 20261218
FINE = 10001


def import_skfuzzy():
    path = os.environ.get("SKFUZZY_PATH", "")
    if not path or not (pathlib.Path(path) / "skfuzzy" / "__init__.py").is_file():
        return None
    sys.path.insert(0, path)
    skfuzzy = importlib.import_module("skfuzzy")
    importlib.import_module("skfuzzy.control")
    return skfuzzy


def check_kp_reference(engine, data):
    """max |fuzzytrack - exact rational centroid| on the 321 points of tests/data/paper_exact.csv."""
    with open(data / "paper_exact.csv", encoding="utf-8") as f:
        rows = [r for r in csv.DictReader(f) if r["engine"] == "kp" and r["defuzzifier"] == "centroid"]
    x = np.array([[float(r["e"]), float(r["de"])] for r in rows])
    want = np.array([float(r["value"]) for r in rows])
    return len(rows), float(np.max(np.abs(engine.evaluate(x)[:, 0] - want)))


def check_tipper_reference(engine, data):
    """max |fuzzytrack - fuzzylite at resolution 10^6| over both outputs (tests/data/fuzzylite_examples)."""
    table = np.loadtxt(data / "fuzzylite_examples" / "mamdani_octave_mamdani_tip_calculator.csv",
                       delimiter=",", skiprows=1)
    return len(table), float(np.max(np.abs(engine.evaluate(table[:, :2]) - table[:, 2:])))


def timed(fn, repeat):
    """(result of the last call, median seconds of `repeat` calls)."""
    times = []
    for _ in range(repeat):
        t = time.perf_counter()
        result = fn()
        times.append(time.perf_counter() - t)
    return result, statistics.median(times)


def measure(name, engine, make_model, lo, hi, args, skfuzzy, models):
    rng = np.random.default_rng(SEED)
    rows = rng.uniform(lo, hi, size=(args.rows, 2))
    single_rows = rows[:args.single]
    system, inputs, outputs = make_model(skfuzzy)
    control = skfuzzy.control

    sim = control.ControlSystemSimulation(system)
    t = time.perf_counter()
    sk_single = np.array([models.evaluate_single(sim, inputs, outputs, r) for r in single_rows])
    sk_single_s = (time.perf_counter() - t) / len(single_rows)

    sim = control.ControlSystemSimulation(system)
    t = time.perf_counter()
    sk_batch = models.evaluate_batch(sim, inputs, outputs, rows)
    sk_batch_s = (time.perf_counter() - t) / len(rows)

    points = rows.tolist()
    ft_single, s = timed(lambda: [engine.evaluate([x, y]) for x, y in points], args.repeat)
    ft_single = np.array(ft_single)
    ft_single_s = s / len(rows)
    exact, s = timed(lambda: engine.evaluate(rows), args.repeat)
    ft_batch_s = s / len(rows)

    def errors(values, reference):
        d = np.abs(values - reference)
        return float(np.nanmax(d)), float(np.nanmean(d)), int(np.count_nonzero(np.isnan(values)))

    # The same model on universes of FINE samples, on the first --fine points: what is left of its
    # error when the sampling is 100 times finer (not timed).
    fine_rows = rows[:args.fine]
    fine_system, _, _ = make_model(skfuzzy, FINE)
    sk_fine = models.evaluate_batch(control.ControlSystemSimulation(fine_system), inputs, outputs, fine_rows)

    # The table's errors are those of the first output (kp, Tip); every output's follow it.
    return {
        "name": name,
        "outputs": outputs,
        "rows": [
            ("scikit-fuzzy", "single", len(single_rows), sk_single_s, errors(sk_single[:, 0], exact[:args.single, 0])),
            ("scikit-fuzzy", "batch", len(rows), sk_batch_s, errors(sk_batch[:, 0], exact[:, 0])),
            ("fuzzytrack", "single", len(rows), ft_single_s, errors(ft_single[:, 0], exact[:, 0])),
            ("fuzzytrack", "batch", len(rows), ft_batch_s, errors(exact[:, 0], exact[:, 0])),
        ],
        "per_output": [errors(sk_batch[:, k], exact[:, k]) for k in range(len(outputs))],
        "fine": [(errors(sk_fine[:, k], exact[:args.fine, k]), errors(sk_batch[:args.fine, k], sk_fine[:, k]))
                 for k in range(len(outputs))],
    }


def fmt_time(seconds):
    if seconds >= 1e-3:
        return f"{seconds * 1e3:.2f} ms"
    if seconds >= 1e-6:
        return f"{seconds * 1e6:.2f} µs"
    return f"{seconds * 1e9:.0f} ns"


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--single", type=int, default=200, help="scikit-fuzzy single calls (default 200)")
    ap.add_argument("--rows", type=int, default=2000, help="rows of the batches (default 2000)")
    ap.add_argument("--repeat", type=int, default=7, help="fuzzytrack passes, median taken (default 7)")
    ap.add_argument("--fine", type=int, default=50,
                    help=f"points for scikit-fuzzy on {FINE}-sample universes (default 50)")
    args = ap.parse_args()
    args.single = min(args.single, args.rows)
    args.fine = min(args.fine, args.rows)

    skfuzzy = import_skfuzzy()
    if skfuzzy is None:
        print("skipped: scikit-fuzzy not found (set SKFUZZY_PATH)")
        return 0
    sys.path.insert(0, str(HERE))
    import skfuzzy_models as models
    import fuzzytrack

    data = SOURCE / "tests" / "data"
    kp = fuzzytrack.load(str(SOURCE / "rules" / "paper" / "kp.ini"))
    n, err = check_kp_reference(kp, data)
    print(f"fuzzytrack K_P vs tests/data/paper_exact.csv (exact rational centroid, {n} points): max |diff| {err:.1e}")
    if err > 1e-12:
        print("bench_skfuzzy: fuzzytrack disagrees with the exact reference", file=sys.stderr)
        return 1
    if not os.path.isfile(TIPPER_FLL):
        print(f"bench_skfuzzy: {TIPPER_FLL} not found (apt-get install fuzzylite)", file=sys.stderr)
        return 1
    tipper = fuzzytrack.load(TIPPER_FLL)
    n, err = check_tipper_reference(tipper, data)
    print(f"fuzzytrack tipper vs tests/data/fuzzylite_examples (fuzzylite at resolution 1e6, {n} points): "
          f"max |diff| {err:.1e}")
    if err > 1e-5:
        print("bench_skfuzzy: fuzzytrack disagrees with fuzzylite's reference", file=sys.stderr)
        return 1

    version = getattr(skfuzzy, "__version__", "?")
    print(f"scikit-fuzzy {version} from {os.environ['SKFUZZY_PATH']}, NumPy {np.__version__}, "
          f"Python {sys.version.split()[0]}; universes of {models.POINTS} samples; "
          f"load average {os.getloadavg()[0]:.2f}; seed {SEED}")
    results = [
        measure("K_P", kp, models.kp_model, -1.0, 1.0, args, skfuzzy, models),
        measure("tipper", tipper, models.tipper_model, 1.0, 10.0, args, skfuzzy, models),
    ]

    print()
    print("| engine | implementation | call | points | time per point | max abs error (kp, Tip) | mean abs error |")
    print("|---|---|---|---:|---:|---:|---:|")
    for r in results:
        for impl, call, count, seconds, (emax, emean, nans) in r["rows"]:
            undefined = f" ({nans} undefined)" if nans else ""
            print(f"| {r['name']} | {impl} | {call} | {count} | {fmt_time(seconds)} | {emax:.2e}{undefined} | "
                  f"{emean:.2e} |")
    print()
    for r in results:
        parts = [f"{name} max {emax:.2e} mean {emean:.2e}" for name, (emax, emean, _) in zip(r["outputs"], r["per_output"])]
        print(f"scikit-fuzzy batch error per output, {r['name']}: " + "; ".join(parts))
    for r in results:
        parts = [f"{name} max {fine[0]:.2e} vs exact, max {coarse[0]:.2e} from {models.POINTS} samples"
                 for name, (fine, coarse) in zip(r["outputs"], r["fine"])]
        print(f"scikit-fuzzy on {FINE}-sample universes, {r['name']} (first {args.fine} points): " + "; ".join(parts))
    for r in results:
        sk = r["rows"][1][3]
        ft = r["rows"][3][3]
        ft_single = r["rows"][2][3]
        sk_single = r["rows"][0][3]
        print(f"speedup {r['name']} python single vs scikit-fuzzy: {sk_single / ft_single:.0f}x")
        print(f"speedup {r['name']} python batch vs scikit-fuzzy: {sk / ft:.0f}x")
    return 0


if __name__ == "__main__":
    sys.exit(main())
