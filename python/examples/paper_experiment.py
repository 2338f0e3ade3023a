#!/usr/bin/python3
"""Reruns the paper's tracking experiment (rules/scenarios/paper.ini) from Python and plots it.

    PYTHONPATH=build/python /usr/bin/python3 python/examples/paper_experiment.py --out out/
    ... --scenario my.ini --case dist --controller fpid --controller flc --seed 7

Prints the metrics table of every case (the one build/apps/track prints) and writes into --out:
metrics.csv (one row per run), <case>_<controller>.csv (the time series, the columns of
track --out) and, when matplotlib is installed, PNG figures (Agg backend, no display needed):
<case>_paths.png (x-y paths with the reference) and <case>_errors.png (position and heading
errors against time). Without matplotlib it says so and writes the CSV files only.
"""
import argparse
import pathlib
import sys

import numpy as np

import fuzzytrack
import fuzzytrack.robot as fr

DEFAULT_SCENARIO = pathlib.Path(__file__).resolve().parents[2] / "rules" / "scenarios" / "paper.ini"


def parse_args(argv):
    p = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    p.add_argument("--scenario", type=pathlib.Path, default=DEFAULT_SCENARIO, help="scenario file (INI)")
    p.add_argument("--out", type=pathlib.Path, help="folder for the CSV files and figures")
    p.add_argument("--case", action="append", help="run only this case (repeatable)")
    p.add_argument("--controller", action="append", help="run only this controller (repeatable)")
    p.add_argument("--seed", type=int, help="noise seed of the random cases (default: the scenario's)")
    p.add_argument("--threads", type=int, default=2, help="runs at a time (default 2)")
    return p.parse_args(argv)


def write_csv(path, header, rows):
    with open(path, "w", encoding="utf-8") as f:
        f.write(",".join(header) + "\n")
        for row in rows:
            f.write(",".join(row) + "\n")


def write_data(out, runs):
    write_csv(out / "metrics.csv", ["case", "controller", *fr.metric_names],
              ([case, controller, *("%.17g" % v for v in r.metrics.values())]
               for (case, controller), r in runs.items()))
    for (case, controller), r in runs.items():
        columns = r.to_dict()
        data = np.column_stack(list(columns.values()))
        np.savetxt(out / f"{case}_{controller}.csv", data, fmt="%.17g", delimiter=",",
                   header=",".join(columns), comments="")


def plot(out, scenario, runs):
    try:
        import matplotlib
    except ImportError:
        print("paper_experiment: matplotlib is not installed: no figures (the CSV files are written)",
              file=sys.stderr)
        return []
    try:
        matplotlib.use("Agg")  # no display needed
        import matplotlib.pyplot as plt
    except Exception as e:  # an installation that imports but cannot plot
        print(f"paper_experiment: matplotlib does not load ({e}): no figures (the CSV files are written)",
              file=sys.stderr)
        return []

    written = []
    for case in dict.fromkeys(c for c, _ in runs):
        of_case = [r for (c, _), r in runs.items() if c == case]
        fig, ax = plt.subplots(figsize=(6, 5))
        ax.plot(of_case[0].x_r, of_case[0].y_r, "k--", lw=1, label="reference")
        for r in of_case:
            ax.plot(r.x, r.y, lw=1, label=r.controller)
        ax.set(xlabel="x [m]", ylabel="y [m]", title=f"{scenario.name}: case {case}", aspect="equal")
        ax.legend(fontsize="small")
        written.append(out / f"{case}_paths.png")
        fig.savefig(written[-1], dpi=120, bbox_inches="tight")
        plt.close(fig)

        fig, (ep, eh) = plt.subplots(2, 1, sharex=True, figsize=(7, 5))
        for r in of_case:
            ep.semilogy(r.t, np.maximum(r.e_p, 1e-7), lw=1, label=r.controller)
            eh.semilogy(r.t, np.maximum(np.abs(r.e_phi), 1e-7), lw=1, label=r.controller)
        ep.set(ylabel="hypot(e_x, e_y) [m]", title=f"{scenario.name}: case {case}")
        eh.set(xlabel="t [s]", ylabel="|e_phi| [rad]")
        ep.legend(fontsize="small")
        written.append(out / f"{case}_errors.png")
        fig.savefig(written[-1], dpi=120, bbox_inches="tight")
        plt.close(fig)
    return written


def main(argv=None):
    args = parse_args(argv)
    try:
        scenario = fr.Scenario(args.scenario)
        runs = fr.run(scenario, cases=args.case, controllers=args.controller, seed=args.seed,
                      threads=args.threads)
    except (fuzzytrack.Error, ValueError, TypeError) as e:  # a bad file, name or seed
        print(f"paper_experiment: error: {e}", file=sys.stderr)
        return 1
    print(f"scenario {scenario.name} ({scenario.path}): {scenario.trajectory}, Ts = {scenario.step:g} s, "
          f"T_end = {scenario.horizon:g} s, lap-2 window from {scenario.metrics_settings['steady_from']:g} s\n")
    for case in dict.fromkeys(c for c, _ in runs):
        print(fr.metrics_table(runs, case))
    diverged = [r for r in runs.values() if r.status != "ok"]
    for r in diverged:
        print(f"paper_experiment: {r.message}", file=sys.stderr)
    if args.out:
        args.out.mkdir(parents=True, exist_ok=True)
        write_data(args.out, runs)
        figures = plot(args.out, scenario, runs)
        print(f"paper_experiment: wrote {len(runs) + 1} CSV files and {len(figures)} figures to {args.out}",
              file=sys.stderr)
    return 1 if diverged else 0


if __name__ == "__main__":
    sys.exit(main())
