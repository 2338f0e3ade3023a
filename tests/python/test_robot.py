"""fuzzytrack.robot against references computed here, never the module's own output: the scenario
file read by the standard library's configparser, the closed forms of the reference trajectories,
classical RK4 and the exact arc of the unicycle, an independent NumPy implementation of the
Kanayama loop and of the metrics' formulas (robot/include/robot/metrics.hpp), NumPy's own
RandomState for the disturbance, and the values the spec publishes (docs/tracking.md)."""
import configparser
import importlib.util
import math
import subprocess
import sys
import threading
import time

import numpy as np
import pytest

import fuzzytrack

try:
    import fuzzytrack.robot as fr
except ImportError as e:  # built with FUZZYTRACK_BUILD_ROBOT=OFF; any other import error is a failure
    if "has no robot part" not in str(e):
        raise
    fr = None
pytestmark = pytest.mark.skipif(fr is None, reason="fuzzytrack was built without the robot part "
                                                   "(FUZZYTRACK_BUILD_ROBOT=OFF)")

BASE_COLUMNS = ["t", "x", "y", "phi", "x_r", "y_r", "phi_r", "v_r", "w_r", "e_x", "e_y", "e_phi",
                "v", "w", "v_ff", "w_ff", "d_v", "d_w"]
FACTOR_COLUMNS = [f"F_{g}_{c}" for c in ("x", "y", "phi") for g in ("kp", "ki", "kd")]


@pytest.fixture(scope="module")
def paper_path():
    from conftest import SOURCE_DIR
    return SOURCE_DIR / "rules" / "scenarios" / "paper.ini"


@pytest.fixture(scope="module")
def paper(paper_path):
    return fr.Scenario(paper_path)


@pytest.fixture(scope="module")
def ini(paper_path):
    """The scenario file as configparser reads it (an independent reader of the same INI text)."""
    p = configparser.ConfigParser(comment_prefixes=(";", "#"), inline_comment_prefixes=(";", "#"))
    p.read(paper_path)
    return p


@pytest.fixture(scope="module")
def runs(paper):
    return {(c, k): paper.simulate(k, c) for c in paper.cases for k in paper.controllers}


# ---- the scenario ------------------------------------------------------------------------------

def test_scenario_properties_are_the_file_s(paper, paper_path, ini):
    assert paper.name == ini["scenario"]["name"]
    assert paper.path == str(paper_path)
    assert paper.cases == ini["scenario"]["cases"].split()
    assert paper.controllers == ini["scenario"]["controllers"].split()
    assert paper.step == float(ini["simulation"]["step"])
    assert paper.horizon == float(ini["simulation"]["horizon"])
    assert paper.steps == round(paper.horizon / paper.step)
    assert paper.trajectory == ini["trajectory"]["type"]
    traj = paper.trajectory_settings
    for key in ("center_x", "center_y", "amplitude_x", "amplitude_y", "period"):
        assert traj[key] == float(ini["trajectory"][key])
    sim = paper.simulation
    for key in ("x0", "y0", "phi0", "v_max", "w_max"):
        assert sim[key] == float(ini["robot"][key])
    assert sim["max_position_error"] == float(ini["simulation"]["max_position_error"])
    for key, value in paper.metrics_settings.items():
        assert value == float(ini["metrics"][key])
    dist = paper.case("dist")
    section = ini["case dist"]
    assert dist["disturbance"] == section["disturbance"]
    for key in ("bias_v", "bias_w", "sigma_v", "sigma_w", "bound"):
        assert dist[key] == float(section[key])
    assert (dist["hold"], dist["seed"]) == (int(section["hold"]), int(section["seed"]))
    assert paper.case("nominal") == {"name": "nominal", "disturbance": "none"}
    assert paper.warnings == []
    assert set(paper.controllers) <= set(fr.controller_names)


# ---- the log: shapes, time grid, reference -----------------------------------------------------

def test_columns_shapes_and_dtypes(runs, paper):
    n = paper.steps + 1
    for (case, controller), r in runs.items():
        assert (r.case, r.controller, r.status, r.message) == (case, controller, "ok", "")
        pid_family = controller in ("pid", "fpid")
        assert r.columns == BASE_COLUMNS + (FACTOR_COLUMNS if pid_family else [])
        assert len(r) == n
        for name, a in r.to_dict().items():
            assert a.dtype == np.float64 and a.shape == (n,) and a.flags.c_contiguous
            assert not a.flags.writeable
            assert np.array_equal(a, r[name], equal_nan=True)
        assert np.array_equal(r.x, r["x"])
        if pid_family:
            assert r.factors.shape == (3, 3, n)
            assert np.array_equal(r.factors[1, 2], r["F_kd_y"], equal_nan=True)
        else:
            assert r.factors is None
        assert list(r.metrics) == list(fr.metric_names)
        # at k = N there is a state but no command (docs/tracking.md, "Order of a step")
        for name in ("v", "w", "v_ff", "w_ff", "d_v", "d_w"):
            assert math.isnan(r[name][-1]) and np.isfinite(r[name][:-1]).all()


def test_arrays_outlive_their_result(paper):
    x = paper.simulate("kanayama", "nominal").x
    import gc
    gc.collect()
    assert x.shape == (paper.steps + 1,) and x[0] == paper.simulation["x0"]


def resident_bytes():
    with open("/proc/self/statm") as f:
        return int(f.read().split()[1]) * 4096


def test_results_and_their_arrays_are_freed(paper):
    # one Result holds 18 columns x 6001 samples (0.86 MB): 100 leaked ones would be 86 MB
    def work():
        r = paper.simulate("kanayama", "nominal")
        return r.to_dict(), r.x, r.metrics

    for _ in range(10):
        work()
    before = resident_bytes()
    for _ in range(100):
        work()
    assert resident_bytes() - before < 16 * 2**20


def test_time_grid_is_k_times_the_step(runs, paper):
    t = runs["nominal", "fpid"].t
    k = np.arange(paper.steps + 1)
    np.testing.assert_array_equal(t, k * paper.step)
    np.testing.assert_allclose(np.diff(t), paper.step, rtol=0, atol=1e-12)
    assert t[-1] == pytest.approx(paper.horizon, abs=1e-12)


def lemniscate(t, s):
    om = 2 * np.pi / s["period"]
    x = s["center_x"] + s["amplitude_x"] * np.sin(om * t)
    y = s["center_y"] + s["amplitude_y"] * np.sin(2 * om * t)
    dx, dy = s["amplitude_x"] * om * np.cos(om * t), 2 * s["amplitude_y"] * om * np.cos(2 * om * t)
    ddx, ddy = -s["amplitude_x"] * om**2 * np.sin(om * t), -4 * s["amplitude_y"] * om**2 * np.sin(2 * om * t)
    return x, y, np.arctan2(dy, dx), np.hypot(dx, dy), (dx * ddy - dy * ddx) / (dx**2 + dy**2)


def test_reference_is_the_lemniscate_closed_form(runs, ini):
    s = {k: float(v) for k, v in ini["trajectory"].items() if k != "type"}
    r = runs["dist", "pid"]
    x, y, phi, v, w = lemniscate(r.t, s)
    for name, expected in (("x_r", x), ("y_r", y), ("phi_r", phi), ("v_r", v), ("w_r", w)):
        np.testing.assert_allclose(r[name], expected, rtol=0, atol=1e-12, err_msg=name)
    # the spec's ranges (docs/tracking.md, "Reference trajectory")
    assert r.v_r.max() == pytest.approx(0.3278, abs=5e-5) and r.v_r.min() == pytest.approx(0.1020, abs=5e-5)
    assert np.abs(r.w_r).max() == pytest.approx(1.2213, abs=5e-4)


def test_scenario_reference_at_any_times(paper):
    t = np.linspace(0.0, 7.3, 12).reshape(3, 4)
    ref = paper.reference(t)
    expected = lemniscate(t, paper.trajectory_settings)
    for name, e in zip(("x", "y", "phi", "v", "w"), expected):
        assert ref[name].shape == (3, 4)
        np.testing.assert_allclose(ref[name], e, rtol=0, atol=1e-12, err_msg=name)
    assert float(paper.reference(0.0)["x"]) == pytest.approx(1.1, abs=1e-15)


@pytest.mark.parametrize("period", [20.0, -12.5])
def test_circle_reference_closed_form(tmp_path, period):
    text = f"""[scenario]
controllers = kanayama
cases = calm
[simulation]
horizon = 5
[robot]
x0 = 2.4
y0 = -0.1
[trajectory]
type = circle
center_x = 0.5
center_y = -1.0
radius = 2.0
period = {period}
phase = 0.3
[metrics]
steady_from = 2.5
[case calm]
disturbance = none
"""
    s = fr.Scenario.from_string(text, tmp_path / "circle.ini")
    assert (s.name, s.trajectory, s.steps) == ("circle", "circle", 500)
    r = s.simulate("kanayama", "calm")
    om = 2 * np.pi / period
    a = 0.3 + om * r.t
    np.testing.assert_allclose(r.x_r, 0.5 + 2.0 * np.cos(a), rtol=0, atol=1e-12)
    np.testing.assert_allclose(r.y_r, -1.0 + 2.0 * np.sin(a), rtol=0, atol=1e-12)
    heading = a + np.sign(period) * np.pi / 2
    np.testing.assert_allclose(np.angle(np.exp(1j * (r.phi_r - heading))), 0.0, atol=1e-12)
    np.testing.assert_allclose(r.v_r, 2.0 * abs(om), rtol=1e-14)
    np.testing.assert_allclose(r.w_r, om, rtol=1e-12)
    assert r.status == "ok"


@pytest.mark.parametrize("disturbance", ["sinusoid", "step"])
def test_line_and_deterministic_disturbances_closed_form(tmp_path, disturbance):
    settings = {"sinusoid": "bias_v = 0.01\nbias_w = -0.03\namplitude_v = 0.02\namplitude_w = 0.04\n"
                            "frequency = 0.7\nphase = 0.4\nbound = 0.05",
                "step": "time = 1.25\nbefore_v = 0.01\nbefore_w = -0.2\nafter_v = -0.03\nafter_w = 0.04\n"
                        "bound = 0.05"}[disturbance]
    text = f"""[scenario]
controllers = samson
cases = c
[simulation]
horizon = 3
[metrics]
steady_from = 1
[robot]
x0 = -0.5
y0 = 0.1
[trajectory]
type = line
x0 = -0.4
y0 = 0.2
heading = 2.5
speed = 0.3
[case c]
disturbance = {disturbance}
{settings}
"""
    s = fr.Scenario.from_string(text, tmp_path / "line.ini")
    c = s.case("c")
    assert c["disturbance"] == disturbance and s.trajectory_settings["speed"] == 0.3
    r = s.simulate("samson", "c", seed=5)
    assert r.seed is None
    t = r.t[:-1]
    np.testing.assert_allclose(r.x_r, -0.4 + 0.3 * r.t * math.cos(2.5), rtol=0, atol=1e-14)
    np.testing.assert_allclose(r.y_r, 0.2 + 0.3 * r.t * math.sin(2.5), rtol=0, atol=1e-14)
    assert (r.phi_r == pytest.approx(2.5, abs=1e-15)) and (r.w_r == 0).all()
    if disturbance == "sinusoid":
        s_ = np.sin(2 * np.pi * c["frequency"] * t + c["phase"])
        dv, dw = c["bias_v"] + c["amplitude_v"] * s_, c["bias_w"] + c["amplitude_w"] * s_
    else:
        dv = np.where(t < c["time"], c["before_v"], c["after_v"])
        dw = np.where(t < c["time"], c["before_w"], c["after_w"])
    np.testing.assert_allclose(r.d_v[:-1], np.clip(dv, -0.05, 0.05), rtol=0, atol=1e-15)
    np.testing.assert_allclose(r.d_w[:-1], np.clip(dw, -0.05, 0.05), rtol=0, atol=1e-15)


# ---- the plant ---------------------------------------------------------------------------------

def rk4(q, u, dt):
    """Classical RK4 of ζ̇ = (u_v cos φ, u_v sin φ, u_w) with u held; q: (3, n), u: (2, n)."""
    def f(s):
        return np.stack([u[0] * np.cos(s[2]), u[0] * np.sin(s[2]), u[1]])
    k1 = f(q)
    k2 = f(q + 0.5 * dt * k1)
    k3 = f(q + 0.5 * dt * k2)
    k4 = f(q + dt * k3)
    return q + dt / 6.0 * (k1 + 2.0 * k2 + 2.0 * k3 + k4)


@pytest.mark.parametrize("key", [("dist", "fpid"), ("nominal", "flc"), ("dist", "samson")])
def test_states_follow_the_unicycle(runs, key):
    r = runs[key]
    dt = r.step
    q = np.stack([r.x, r.y, r.phi])
    u = np.stack([r.v + r.d_v, r.w + r.d_w])[:, :-1]  # applied command plus disturbance, held
    # one RK4 step of the logged input from each logged state is the next state (up to rounding)
    np.testing.assert_allclose(rk4(q[:, :-1], u, dt), q[:, 1:], rtol=0, atol=1e-13)
    # the exact arc for a held (v, w): Δx = v dt cos(φ + w dt/2) sinc(w dt/2), and the same with sin
    # for Δy; RK4 is 4th order, its local error at most |v| dt (|w| dt)^4 / 24
    phi0, phi1 = q[2, :-1], q[2, :-1] + u[1] * dt
    chord = u[0] * dt * np.sinc(u[1] * dt / (2 * np.pi))
    x1 = q[0, :-1] + chord * np.cos(phi0 + u[1] * dt / 2)
    y1 = q[1, :-1] + chord * np.sin(phi0 + u[1] * dt / 2)
    bound = np.abs(u[0]) * dt * (np.abs(u[1]) * dt) ** 4 / 24 + 1e-14
    assert (np.abs(x1 - q[0, 1:]) <= bound).all() and (np.abs(y1 - q[1, 1:]) <= bound).all()
    np.testing.assert_allclose(q[2, 1:], phi1, rtol=0, atol=1e-13)
    # finite differences: |Δx/dt − v cos φ| ≤ |v| |w| dt / 2 (φ moves by at most |w| dt in a step)
    fd_bound = np.abs(u[0] * u[1]) * dt / 2 + 1e-12
    assert (np.abs(np.diff(r.x) / dt - u[0] * np.cos(phi0)) <= fd_bound).all()
    assert (np.abs(np.diff(r.y) / dt - u[0] * np.sin(phi0)) <= fd_bound).all()
    # the tracking error is the reference pose seen from the robot (docs/tracking.md, "Tracking error")
    dx, dy = r.x_r - r.x, r.y_r - r.y
    np.testing.assert_allclose(r.e_x, np.cos(r.phi) * dx + np.sin(r.phi) * dy, rtol=0, atol=1e-14)
    np.testing.assert_allclose(r.e_y, -np.sin(r.phi) * dx + np.cos(r.phi) * dy, rtol=0, atol=1e-14)
    np.testing.assert_allclose(r.e_phi, np.angle(np.exp(1j * (r.phi_r - r.phi))), rtol=0, atol=1e-12)
    np.testing.assert_allclose(r.e_p, np.hypot(r.e_x, r.e_y), rtol=1e-15)


def test_saturation_bounds_the_commands(runs, paper):
    sim = paper.simulation
    for r in runs.values():
        assert np.abs(r.v[:-1]).max() <= sim["v_max"] and np.abs(r.w[:-1]).max() <= sim["w_max"]


# ---- the disturbance: numpy's own generator -----------------------------------------------------

def expected_disturbance(case, steps, seed):
    rows = -(-steps // case["hold"])
    n = np.random.RandomState(seed).uniform(-1.0, 1.0, size=(rows, 2))
    k = np.arange(steps) // case["hold"]
    dv = np.clip(case["bias_v"] + case["sigma_v"] * n[k, 0], -case["bound"], case["bound"])
    dw = np.clip(case["bias_w"] + case["sigma_w"] * n[k, 1], -case["bound"], case["bound"])
    return dv, dw


@pytest.mark.parametrize("seed", [None, 7])
def test_disturbance_is_numpy_randomstate_bit_for_bit(paper, runs, seed):
    case = paper.case("dist")
    r = runs["dist", "kanayama"] if seed is None else paper.simulate("kanayama", "dist", seed=seed)
    assert r.seed == (case["seed"] if seed is None else seed)
    dv, dw = expected_disturbance(case, paper.steps, r.seed)
    np.testing.assert_array_equal(r.d_v[:-1], dv)
    np.testing.assert_array_equal(r.d_w[:-1], dw)


def test_seed_is_ignored_by_a_deterministic_case(paper, runs):
    r = paper.simulate("fpid", "nominal", seed=99)
    assert r.seed is None
    assert np.array_equal(r.x, runs["nominal", "fpid"].x) and (r.d_v[:-1] == 0).all()


# ---- an independent implementation of the Kanayama loop and of the metrics ----------------------

def kanayama_loop(paper, ini):
    """The closed loop of docs/tracking.md ("Order of a step") with Kanayama's law, in plain Python."""
    s = {k: float(v) for k, v in ini["trajectory"].items() if k != "type"}
    kx, ky, kt = (float(ini["kanayama"][k]) for k in ("kx", "ky", "ktheta"))
    sim = paper.simulation
    dt, n = paper.step, paper.steps
    t = np.arange(n + 1) * dt
    xr, yr, phir, vr, wr = lemniscate(t, s)
    q = np.array([sim["x0"], sim["y0"], sim["phi0"]])
    out = {name: np.full(n + 1, np.nan) for name in ("x", "y", "phi", "e_x", "e_y", "e_phi", "v", "w",
                                                     "v_ff", "w_ff")}
    for k in range(n + 1):
        c, sn = math.cos(q[2]), math.sin(q[2])
        ex = c * (xr[k] - q[0]) + sn * (yr[k] - q[1])
        ey = -sn * (xr[k] - q[0]) + c * (yr[k] - q[1])
        ephi = math.atan2(math.sin(phir[k] - q[2]), math.cos(phir[k] - q[2]))
        for name, value in (("x", q[0]), ("y", q[1]), ("phi", q[2]), ("e_x", ex), ("e_y", ey), ("e_phi", ephi)):
            out[name][k] = value
        if k == n:
            break
        v_ff, w_ff = vr[k] * math.cos(ephi), wr[k]
        v = min(max(v_ff + kx * ex, -sim["v_max"]), sim["v_max"])
        w = min(max(w_ff + vr[k] * (ky * ey + kt * math.sin(ephi)), -sim["w_max"]), sim["w_max"])
        out["v"][k], out["w"][k], out["v_ff"][k], out["w_ff"][k] = v, w, v_ff, w_ff
        q = rk4(q[:, None], np.array([[v], [w]]), dt)[:, 0]
    out["t"] = t
    return out


def reference_metrics(r, dt, settings):
    """The metric formulas of robot/include/robot/metrics.hpp, written again with NumPy."""
    n = len(r["t"]) - 1
    k0 = min(n, round(settings["steady_from"] / dt))

    def trap(f, a=0):
        return dt * (f[a:].sum() - 0.5 * (f[a] + f[-1]))

    def settle(f, threshold):
        above = np.nonzero(f > threshold)[0]
        if len(above) == 0:
            return 0.0
        return math.inf if above[-1] == n else r["t"][above[-1] + 1]

    m = {}
    ep, eh = np.hypot(r["e_x"], r["e_y"]), np.abs(r["e_phi"])
    for tag, f in (("p", ep), ("phi", eh)):
        m[f"IAE_{tag}"] = trap(f)
        m[f"ISE_{tag}"] = trap(f**2)
        m[f"RMS_{tag}"] = math.sqrt(m[f"ISE_{tag}"] / (n * dt))
        m[f"MAX_{tag}"] = f.max()
        m[f"RMS_{tag}_lap2"] = math.sqrt(trap(f**2, k0) / ((n - k0) * dt))
        m[f"MAX_{tag}_lap2"] = f[k0:].max()
    m["IAE_ex"], m["IAE_ey"] = trap(np.abs(r["e_x"])), trap(np.abs(r["e_y"]))
    m["Ts_p"] = settle(ep, settings["settle_position"])
    m["Ts_phi"] = settle(eh, settings["settle_heading"])
    v, w, v_ff, w_ff = (r[k][:-1] for k in ("v", "w", "v_ff", "w_ff"))
    m["TV_v"], m["TV_w"] = np.abs(np.diff(v)).sum(), np.abs(np.diff(w)).sum()
    m["E_u"] = dt * (v**2 + w**2).sum()
    m["E_fb"] = dt * ((v - v_ff) ** 2 + (w - w_ff) ** 2).sum()
    return m


def test_kanayama_run_equals_an_independent_implementation(paper, ini, runs):
    ours = runs["nominal", "kanayama"]
    theirs = kanayama_loop(paper, ini)
    for name in ("x", "y", "phi", "e_x", "e_y", "e_phi", "v", "w", "v_ff", "w_ff"):
        np.testing.assert_allclose(ours[name], theirs[name], rtol=0, atol=1e-12, err_msg=name)
    expected = reference_metrics(theirs, paper.step, paper.metrics_settings)
    assert list(expected) == list(ours.metrics)
    for name, value in ours.metrics.items():
        assert value == pytest.approx(expected[name], rel=1e-10, abs=1e-15), name


@pytest.mark.parametrize("key", [("dist", "fpid"), ("nominal", "flc"), ("dist", "pid")])
def test_metrics_follow_their_formulas(paper, runs, key):
    r = runs[key]
    expected = reference_metrics(r.to_dict(), paper.step, paper.metrics_settings)
    for name, value in r.metrics.items():
        assert value == pytest.approx(expected[name], rel=1e-12, abs=1e-15), name


# ---- the paper's experiment: the spec's numbers and the claims the C++ tests check -------------

def test_flc_nominal_iae_is_the_spec_s(runs):
    # the spec reports IAE_p = 0.101 for the FLC's tuning (docs/tracking.md, "Results")
    assert runs["nominal", "flc"].metrics["IAE_p"] == pytest.approx(0.101, abs=5e-4)


def test_every_controller_settles_within_lap_one(runs, paper):
    m = paper.metrics_settings
    for controller in paper.controllers:
        r = runs["nominal", controller].metrics
        assert r["Ts_p"] < m["steady_from"] and r["Ts_phi"] < m["steady_from"], controller
        assert r["MAX_p_lap2"] < m["settle_position"] and r["MAX_phi_lap2"] < m["settle_heading"], controller


def test_integral_action_beats_the_fuzzy_pd_under_the_bias(runs):
    assert runs["dist", "flc"].metrics["RMS_p_lap2"] / runs["dist", "fpid"].metrics["RMS_p_lap2"] > 3.0


def test_gain_factors(runs):
    # the plain PID holds its factors at the settings 2/3, 1/2, 1/2 (docs/tracking.md, "Fixed factors")
    f = runs["nominal", "pid"].factors[:, :, :-1]
    assert (f[:, 0] == 2.0 / 3.0).all() and (f[:, 1:] == 0.5).all()
    # the F-PID's move in the transient and return to their zero-error values, the exact centroids
    fp = runs["nominal", "fpid"].factors
    assert fp[1, 2, :-1].min() < 0.25
    np.testing.assert_allclose(fp[:, :, -2], [[2 / 3, 0.5, 0.5]] * 3, atol=0.02)


# ---- errors -----------------------------------------------------------------------------------

def position(text, needle, occurrence=0):
    """1-based line and column of the `occurrence`-th `needle` in `text`."""
    at = -1
    for _ in range(occurrence + 1):
        at = text.index(needle, at + 1)
    line = text.count("\n", 0, at) + 1
    return line, at - (text.rfind("\n", 0, at) + 1) + 1


def test_a_bad_value_points_into_the_file(tmp_path, paper_path):
    text = paper_path.read_text().replace("gp = 6.0", "gp = six")
    bad = tmp_path / "bad.ini"
    bad.write_text(text.replace("../paper/", str(paper_path.parent.parent / "paper") + "/"))
    with pytest.raises(fuzzytrack.Error) as info:
        fr.Scenario(bad)
    e = info.value
    assert isinstance(e, ValueError)
    assert (e.file, (e.line, e.column)) == (str(bad), position(bad.read_text(), "six"))
    assert "gp" in e.message and "six" in e.message
    assert str(e).startswith(f"{bad}:{e.line}:{e.column}: error: ")


def test_an_unknown_key_gets_a_suggestion(tmp_path):
    text = "[scenario]\ncontrollers = kanayama\ncases = a\n[simulation]\nhorizn = 5\n[case a]\n"
    with pytest.raises(fuzzytrack.Error) as info:
        fr.Scenario.from_string(text, tmp_path / "typo.ini")
    assert (info.value.line, info.value.column) == position(text, "horizn")
    assert "horizon" in info.value.message


def test_missing_files_are_errors(tmp_path, paper_path):
    with pytest.raises(fuzzytrack.Error, match="no such file"):
        fr.Scenario(tmp_path / "nothere.ini")
    text = paper_path.read_text().replace("engine = ../paper/flc.ini", "engine = nothere.ini")
    with pytest.raises(fuzzytrack.Error) as info:
        fr.Scenario.from_string(text, paper_path)
    assert "nothere.ini" in info.value.message
    assert (info.value.line, info.value.column) == position(text, "nothere.ini")


def test_unknown_names_get_a_suggestion(paper):
    with pytest.raises(ValueError, match=r"unknown controller 'fpdi'.*did you mean 'fpid'"):
        paper.simulate("fpdi", "nominal")
    with pytest.raises(ValueError, match=r"no case 'nominl'.*did you mean 'nominal'"):
        paper.simulate("fpid", "nominl")
    with pytest.raises(ValueError, match=r"no case 'dits'.*did you mean 'dist'"):
        paper.case("dits")
    only = fr.Scenario.from_string("[scenario]\ncontrollers = kanayama\ncases = a\n[case a]\n")
    with pytest.raises(ValueError, match=r"controller 'fpid' is not among the controllers .*kanayama"):
        only.simulate("fpid", "a")
    with pytest.raises(ValueError, match="did you mean 'fpid'"):
        fr.run(paper, controllers=["fpdi"])


@pytest.mark.parametrize("seed, error", [(-1, ValueError), (2**32, ValueError), (1.5, TypeError),
                                         ("7", TypeError), (True, TypeError)])
def test_bad_seeds(paper, seed, error):
    with pytest.raises(error, match="seed"):
        paper.simulate("kanayama", "dist", seed=seed)


def test_a_diverged_run_is_a_status(paper_path):
    text = paper_path.read_text().replace("max_position_error = 100", "max_position_error = 0.05")
    s = fr.Scenario.from_string(text, paper_path)
    r = s.simulate("fpid", "nominal")  # q0 is 0.1 m off the reference
    assert (r.status, len(r)) == ("diverged", 1)
    assert r.message.startswith("the simulation diverged: case 'nominal', controller 'fpid': "
                                "position error beyond the bound at t = 0.000000 s")
    assert all(math.isnan(v) for v in r.metrics.values())


# ---- module-level functions, threads ----------------------------------------------------------

def test_module_simulate_takes_the_scenario_as_a_keyword(paper, paper_path, runs):
    for scenario in (paper, paper_path, str(paper_path)):
        r = fr.simulate("samson", "dist", scenario=scenario)
        assert np.array_equal(r.y, runs["dist", "samson"].y)
    with pytest.raises(TypeError):
        fr.simulate("samson", "dist", scenario=3)


def test_threads_give_the_serial_results(paper, runs):
    keys = [("dist", "fpid"), ("nominal", "fpid"), ("dist", "flc"), ("nominal", "pid")]
    got = {}

    def work(key):
        got[key] = paper.simulate(key[1], key[0])

    threads = [threading.Thread(target=work, args=(k,)) for k in keys]
    for t in threads:
        t.start()
    for t in threads:
        t.join()
    for k in keys:
        assert got[k].metrics == runs[k].metrics
        for name in runs[k].columns:
            assert np.array_equal(got[k][name], runs[k][name], equal_nan=True), (k, name)
    parallel = fr.run(paper, threads=2)
    assert list(parallel) == list(runs)
    assert all(parallel[k].metrics == runs[k].metrics for k in runs)


def test_the_run_releases_the_gil(paper_path):
    # a Python thread counts while another runs a 10-lap simulation: with the GIL held it could
    # only count in the few switch intervals around the call
    long = fr.Scenario.from_string(paper_path.read_text().replace("horizon = 60", "horizon = 600"), paper_path)
    count, stop = [0], threading.Event()

    def counter():
        while not stop.is_set():
            count[0] += 1

    c = threading.Thread(target=counter)
    c.start()
    try:
        start = count[0]
        time.sleep(0.05)
        rate = (count[0] - start) / 0.05  # increments per second with the GIL free
        before = count[0]
        long.simulate("fpid", "dist")
        during = count[0] - before
    finally:
        stop.set()
        c.join()
    assert during > rate * 4 * sys.getswitchinterval()


def test_metrics_table_has_every_metric_and_controller(runs, paper):
    text = fr.metrics_table(runs, "dist")
    lines = text.splitlines()
    assert lines[0] == "case dist (disturbance: bias_noise, seed 2016)"
    assert lines[1].split() == ["metric", "unit"] + paper.controllers
    for name, line in zip(fr.metric_names, lines[3:]):
        assert line.split()[0] == name
        assert float(line.split()[-1]) == pytest.approx(runs["dist", "flc"].metrics[name], rel=1e-3)


def test_the_example_runs_headless(tmp_path, source_dir):
    script = source_dir / "python" / "examples" / "paper_experiment.py"
    out = tmp_path / "out"
    r = subprocess.run([sys.executable, str(script), "--out", str(out), "--case", "nominal",
                        "--controller", "kanayama", "--controller", "fpid"],
                       capture_output=True, text=True, timeout=60)
    assert r.returncode == 0, r.stderr
    assert "case nominal" in r.stdout and "IAE_p" in r.stdout
    metrics = (out / "metrics.csv").read_text().splitlines()
    assert metrics[0] == "case,controller," + ",".join(fr.metric_names)
    assert len(metrics) == 3
    header = (out / "nominal_fpid.csv").read_text().splitlines()[0]
    assert header.split(",") == BASE_COLUMNS + FACTOR_COLUMNS
    if importlib.util.find_spec("matplotlib") is None:
        assert "matplotlib is not installed" in r.stderr
    else:
        assert (out / "nominal_paths.png").exists() or "matplotlib does not load" in r.stderr
