"""The two benchmark engines written for scikit-fuzzy's `skfuzzy.control` (docs/python.md, "Benchmark against scikit-fuzzy").

Each model is the engine file rewritten term for term as a scikit-fuzzy user would write it: one
`Antecedent`/`Consequent` per variable on a universe of `points` evenly spaced samples over the
variable's range (default POINTS = 101, np.linspace(lo, hi, 101): step 0.02 on K_P's [-1, 1], 0.01 on [0, 1]; the same
count as Octave's evalfis default), the membership functions from `skfuzzy.membership`, one `Rule`
per rule of the file, centroid defuzzification (scikit-fuzzy's default).

    kp_model(skfuzzy)       rules/paper/kp.ini + kp.rules: 5 x 5 triangles, 25 rules, min/max
    tipper_model(skfuzzy)   fuzzylite's mamdani/octave/mamdani_tip_calculator.fll (the Octave
                            toolkit's demo): trapezoid inputs, gaussian outputs, product AND,
                            probabilistic-sum aggregation, two outputs

`skfuzzy` is passed in (found through SKFUZZY_PATH by the caller), so that importing this file
needs nothing but NumPy.
"""
import numpy as np

POINTS = 101

# K_P (rules/paper/kp.ini): rows e, columns de, as in kp.rules.
KP_TERMS_IN = {"NB": (-1.5, -1.0, -0.5), "NS": (-1.0, -0.5, 0.0), "Z": (-0.5, 0.0, 0.5),
               "PS": (0.0, 0.5, 1.0), "PB": (0.5, 1.0, 1.5)}
KP_TERMS_OUT = {"ZE": (-1 / 3, 0.0, 1 / 3), "PS": (0.0, 1 / 3, 2 / 3), "PM": (1 / 3, 2 / 3, 1.0),
                "PL": (2 / 3, 1.0, 4 / 3)}
KP_COLUMNS = ["NB", "NS", "Z", "PS", "PB"]
KP_TABLE = {
    "NB": ["ZE", "PS", "PS", "PS", "ZE"],
    "NS": ["PS", "PS", "PM", "PS", "PS"],
    "Z": ["PM", "PS", "PM", "PM", "PM"],
    "PS": ["PM", "PM", "PM", "PS", "PL"],
    "PB": ["PL", "PM", "PM", "PS", "PL"],
}

# mamdani_tip_calculator.fll: inputs FoodQuality, Service on [1, 10]; outputs Tip on [0, 30],
# CheckPlusTip on [1, 1.3].
TIP_TERMS_IN = {"Bad": (0.0, 1.0, 3.0, 7.0), "Good": (3.0, 7.0, 10.0, 11.0)}
TIP_TERMS = {"AboutTenPercent": (10.0, 2.0), "AboutFifteenPercent": (15.0, 2.0),
             "AboutTwentyPercent": (20.0, 2.0)}
CHECK_TERMS = {"PlusAboutTenPercent": (1.10, 0.02), "PlusAboutFifteenPercent": (1.15, 0.02),
               "PlusAboutTwentyPercent": (1.20, 0.02)}
TIP_RULES = [("Bad", "Bad", "AboutTenPercent", "PlusAboutTenPercent"),
             ("Bad", "Good", "AboutFifteenPercent", "PlusAboutFifteenPercent"),
             ("Good", "Bad", "AboutFifteenPercent", "PlusAboutFifteenPercent"),
             ("Good", "Good", "AboutTwentyPercent", "PlusAboutTwentyPercent")]


def universe(lo, hi, points):
    return np.linspace(lo, hi, points)


def kp_model(skfuzzy, points=POINTS):
    """The control system of K_P, its input names and its output names."""
    ctrl = skfuzzy.control
    e = ctrl.Antecedent(universe(-1.0, 1.0, points), "e")
    de = ctrl.Antecedent(universe(-1.0, 1.0, points), "de")
    kp = ctrl.Consequent(universe(0.0, 1.0, points), "kp")
    for var in (e, de):
        for name, abc in KP_TERMS_IN.items():
            var[name] = skfuzzy.trimf(var.universe, list(abc))
    for name, abc in KP_TERMS_OUT.items():
        kp[name] = skfuzzy.trimf(kp.universe, list(abc))
    rules = [ctrl.Rule(e[row] & de[col], kp[out])
             for row, outs in KP_TABLE.items() for col, out in zip(KP_COLUMNS, outs)]
    return ctrl.ControlSystem(rules), ["e", "de"], ["kp"]


def probabilistic_sum(a, b):
    return a + b - a * b


def tipper_model(skfuzzy, points=POINTS):
    """The control system of mamdani_tip_calculator, its input names and its output names.

    The file's AlgebraicSum aggregation becomes each Consequent's accumulation_method; scikit-fuzzy
    applies it to the firing levels of rules that share a consequent term, and always joins the
    clipped sets of different terms with max (docs/python.md, "Benchmark against scikit-fuzzy").
    """
    ctrl = skfuzzy.control
    food = ctrl.Antecedent(universe(1.0, 10.0, points), "FoodQuality")
    service = ctrl.Antecedent(universe(1.0, 10.0, points), "Service")
    tip = ctrl.Consequent(universe(0.0, 30.0, points), "Tip")
    check = ctrl.Consequent(universe(1.0, 1.3, points), "CheckPlusTip")
    for var in (food, service):
        for name, abcd in TIP_TERMS_IN.items():
            var[name] = skfuzzy.trapmf(var.universe, list(abcd))
    for var, terms in ((tip, TIP_TERMS), (check, CHECK_TERMS)):
        var.accumulation_method = probabilistic_sum
        for name, (mean, sigma) in terms.items():
            var[name] = skfuzzy.gaussmf(var.universe, mean, sigma)
    rules = [ctrl.Rule(food[f] & service[s], [tip[t], check[c]], and_func=np.multiply)
             for f, s, t, c in TIP_RULES]
    return ctrl.ControlSystem(rules), ["FoodQuality", "Service"], ["Tip", "CheckPlusTip"]


def evaluate_single(sim, inputs, outputs, row):
    """One inference through ControlSystemSimulation (NaN for an output it leaves undefined)."""
    for name, value in zip(inputs, row):
        sim.input[name] = float(value)
    sim.compute()
    return [sim.output.get(name, np.nan) for name in outputs]


def evaluate_batch(sim, inputs, outputs, rows):
    """All rows at once through ControlSystemSimulation's array inputs."""
    for k, name in enumerate(inputs):
        sim.input[name] = np.ascontiguousarray(rows[:, k])
    sim.compute()
    return np.column_stack([np.asarray(sim.output[name], dtype=float) for name in outputs])
