"""fuzzytrack.robot: the paper's trajectory-tracking experiment from Python (docs/python.md, "The
robot part"; the experiment itself: docs/tracking.md).

    import fuzzytrack.robot as fr
    s = fr.Scenario("rules/scenarios/paper.ini")
    r = s.simulate("fpid", "dist")               # or fr.simulate("fpid", "dist", scenario=s)
    r.t, r.x, r.y, r.x_r, r.y_r, r.e_p           # float64 arrays, one value per sample
    r.metrics["RMS_p_lap2"]                      # the metrics of track's tables
    runs = fr.run(s)                             # every case x controller: {(case, controller): Result}
    print(fr.metrics_table(runs, "dist"))        # the table track prints for that case

Scenario, Result, controller_names and metric_names are the compiled part (fuzzytrack._core.robot);
the functions here are plain Python on top of it.
"""
from __future__ import annotations

import os
from concurrent.futures import ThreadPoolExecutor

try:
    from ._core import robot as _core_robot
except ImportError as e:  # _core was built without the robot part (FUZZYTRACK_BUILD_ROBOT=OFF)
    raise ImportError("fuzzytrack.robot: this build of fuzzytrack has no robot part "
                      "(configure with -DFUZZYTRACK_BUILD_ROBOT=ON)") from e

Scenario = _core_robot.Scenario
Result = _core_robot.Result
controller_names = _core_robot.controller_names
metric_names = _core_robot.metric_names

#: The unit of each metric, as track's tables print them (SI² s: (m/s)²·s + (rad/s)²·s).
METRIC_UNITS = {
    "IAE_p": "m s", "ISE_p": "m² s", "RMS_p": "m", "MAX_p": "m", "RMS_p_lap2": "m", "MAX_p_lap2": "m",
    "IAE_phi": "rad s", "ISE_phi": "rad² s", "RMS_phi": "rad", "MAX_phi": "rad", "RMS_phi_lap2": "rad",
    "MAX_phi_lap2": "rad", "IAE_ex": "m s", "IAE_ey": "m s", "Ts_p": "s", "Ts_phi": "s", "TV_v": "m/s",
    "TV_w": "rad/s", "E_u": "SI² s", "E_fb": "SI² s",
}

__all__ = ["Scenario", "Result", "simulate", "run", "metrics_table", "controller_names", "metric_names",
           "METRIC_UNITS"]


def _as_scenario(scenario):
    if isinstance(scenario, Scenario):
        return scenario
    if isinstance(scenario, (str, os.PathLike)):
        return Scenario(scenario)
    raise TypeError(f"scenario: expected a fuzzytrack.robot.Scenario or a path, found {type(scenario).__name__}")


def simulate(controller, case, *, scenario, seed=None):
    """Runs `controller` on case `case` of `scenario` and returns a Result.

    scenario: a Scenario, or the path of a scenario file (read on each call; keep a Scenario to
    run it several times). controller, case, seed: as Scenario.simulate, which this calls.
    """
    return _as_scenario(scenario).simulate(controller, case, seed=seed)


def run(scenario, *, cases=None, controllers=None, seed=None, threads=1):
    """Every case x controller of `scenario` (a Scenario or a path), as track runs them.

    cases, controllers: lists of names to keep (default: the scenario's, in its order).
    seed: the noise seed of the random cases (default: each case's own), as track --seed.
    threads: how many runs at a time (each releases the GIL; None = os.cpu_count()).
    Returns {(case, controller): Result} in the scenario's order, cases first. Unknown names raise
    ValueError before any run.
    """
    s = _as_scenario(scenario)
    keep_cases = list(s.cases if cases is None else cases)
    keep_controllers = list(s.controllers if controllers is None else controllers)
    for name in keep_cases:
        s.case(name)  # ValueError with a suggestion for an unknown case
    for name in keep_controllers:
        s._check_controller(name)  # ValueError with a suggestion, as simulate raises it
    order = [(c, k) for c in keep_cases for k in keep_controllers]
    workers = threads if threads is not None else (os.cpu_count() or 1)
    if workers < 1:
        raise ValueError(f"threads: expected at least 1, found {workers}")
    if workers == 1:
        results = [s.simulate(k, c, seed=seed) for c, k in order]
    else:
        with ThreadPoolExecutor(max_workers=workers) as pool:
            results = list(pool.map(lambda ck: s.simulate(ck[1], ck[0], seed=seed), order))
    return dict(zip(order, results))


def _show(value):
    return "%.4g" % value  # "inf" and "nan" as track prints them


def metrics_table(results, case=None):
    """The metrics of one case's runs as track prints them (metric, unit, one column per controller).

    results: the dict of run() (then `case` picks the case; default: its first) or a list of Results
    of one case. Returns the text, a title line first.
    """
    if isinstance(results, dict):
        runs = list(results.values())
        case = runs[0].case if case is None and runs else case
        runs = [r for r in runs if r.case == case]
    else:
        runs = list(results)
    if not runs:
        raise ValueError(f"metrics_table: no runs{'' if case is None else f' of case {case!r}'}")
    first = runs[0]
    title = (f"case {first.case} (disturbance: {first.disturbance}" +
             ("" if first.seed is None else f", seed {first.seed}") + ")")
    lines = [title, "metric".ljust(14) + "unit".ljust(8) + "".join(r.controller.rjust(11) for r in runs),
             "-" * (22 + 11 * len(runs))]
    for name in metric_names:
        lines.append(name.ljust(14) + METRIC_UNITS[name].ljust(8) +
                     "".join(_show(r.metrics[name]).rjust(11) for r in runs))
    return "\n".join(lines) + "\n"
