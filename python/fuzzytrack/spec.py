"""Engines in code: Engine.from_spec(dict) and a small Builder (docs/python.md, "Engines in code").

A spec is the tree of the JSON description format (docs/engine-files.md, "JSON and XML"): the
sections "engine", "input NAME", "output NAME" (and "block NAME") as keys, their keys as members.
Values may be strings ("triangle 0 5 10"), numbers, booleans or lists (["triangle", 0, 5, 10],
[0, 10] for a range); "rule" holds a list of rules::

    spec = {
        "engine": {"name": "tipper", "rule": ["if service is poor then tip is cheap"]},
        "input service": {"range": [0, 10], "term poor": ["gaussian", 0, 1.5]},
        "output tip": {"range": [0, 30], "term cheap": ["trapezoid", 0, 3, 7, 12]},
    }
    engine = fuzzytrack.Engine.from_spec(spec)

The Builder writes the same tree::

    b = fuzzytrack.Builder("tipper")
    b.input("service", (0, 10), poor=fuzzytrack.gaussian(0, 1.5))
    b.output("tip", (0, 30), cheap=fuzzytrack.trapezoid(0, 3, 7, 12), default=15)
    b.rule("if service is poor then tip is cheap")
    engine = b.build()
"""
import json
import math

from . import _core

__all__ = ["Builder", "from_spec", "term", "triangle", "trapezoid", "rectangle", "gaussian", "gaussian2",
           "bell", "sigmoid", "ramp", "singleton", "points", "linear", "function"]

SPEC_FILE = "<spec>"


def _plain(value, where):
    """The spec with non-finite floats as text (JSON has no NaN) and tuples as lists."""
    if isinstance(value, dict):
        out = {}
        for k, v in value.items():
            if not isinstance(k, str):
                raise TypeError(f"{where}: keys must be strings, got {type(k).__name__} {k!r}")
            out[k] = _plain(v, f"{where}.{k}" if where else k)
        return out
    if isinstance(value, (list, tuple)):
        return [_plain(v, f"{where}[{i}]") for i, v in enumerate(value)]
    if isinstance(value, bool) or value is None or isinstance(value, str):
        return value
    if isinstance(value, (int, float)) or hasattr(value, "__float__"):
        x = float(value) if not isinstance(value, int) else value
        if isinstance(x, float) and not math.isfinite(x):
            return "nan" if math.isnan(x) else ("inf" if x > 0 else "-inf")
        return x
    raise TypeError(f"{where}: expected a string, number, boolean, list or dict, got {type(value).__name__}")


def from_spec(spec, compat=None):
    """Builds an Engine from a dict in the structure of the JSON format (docs/engine-files.md).

    The dict is written as JSON and read by the JSON reader, so every check and message of the
    files applies; errors name '<spec>' and the key path (e.file == '<spec>'), e.g.
    "<spec>: error: output tip.defuzzifer: unknown key 'defuzzifer' in [output tip] (did you
    mean 'defuzzifier'?)". Rule files named by "rules" are read relative to the current
    directory; inline rules go in "rule" (a list). compat as in fuzzytrack.load().
    """
    if not isinstance(spec, dict):
        raise TypeError(f"from_spec takes a dict (the JSON format's tree), got {type(spec).__name__}")
    text = json.dumps(_plain(spec, ""), indent=1)
    return _core.loads(text, "json", compat=compat, file=SPEC_FILE)


def term(type, *parameters):
    """A term's value in a spec: term('triangle', 0, 5, 10) -> ['triangle', 0, 5, 10].

    type is any name of docs/membership-functions.md (long names and MATLAB's: 'trimf', 'gaussmf'
    with MATLAB's parameter order, ...)."""
    return [type, *parameters]


def triangle(a, b, c):
    """Triangle with feet a, c and peak b."""
    return term("triangle", a, b, c)


def trapezoid(a, b, c, d):
    """Trapezoid with feet a, d and plateau [b, c]."""
    return term("trapezoid", a, b, c, d)


def rectangle(start, end):
    """1 on [start, end], 0 elsewhere."""
    return term("rectangle", start, end)


def gaussian(mean, sigma):
    """exp(-(x - mean)^2 / (2 sigma^2))."""
    return term("gaussian", mean, sigma)


def gaussian2(mean1, sigma1, mean2, sigma2):
    """Left gaussian below mean1, 1 on [mean1, mean2], right gaussian above mean2."""
    return term("gaussian2", mean1, sigma1, mean2, sigma2)


def bell(center, width, slope):
    """Generalized bell 1 / (1 + |(x - center) / width|^(2 slope))."""
    return term("bell", center, width, slope)


def sigmoid(inflection, slope):
    """1 / (1 + exp(-slope (x - inflection)))."""
    return term("sigmoid", inflection, slope)


def ramp(start, end):
    """0 at start to 1 at end (falling when end < start)."""
    return term("ramp", start, end)


def singleton(value):
    """1 at value: a Sugeno constant, or a location in a Mamdani output."""
    return term("singleton", value)


def points(*xy):
    """Piecewise linear through (x, y) pairs: points((0, 0), (5, 1), (10, 0))."""
    flat = []
    for p in xy:
        flat.extend(p)
    return term("points", *flat)


def linear(*coefficients):
    """First-order Takagi-Sugeno term c_1 x_1 + ... + c_n x_n + c_0 (coefficients in input order,
    then the constant)."""
    return term("linear", *coefficients)


def function(formula):
    """A formula over the inputs and outputs (fuzzylite's Function term), e.g. 'sin(x) / x'."""
    return "function " + formula


class Builder:
    """Builds a spec step by step; build() makes the Engine (from_spec).

    Builder(name, **engine_keys): keys of [engine] (conjunction='min', disjunction='max',
    implication='min', aggregation='max', out_of_range='clamp', ...; docs/engine-files.md).
    """

    def __init__(self, name="engine", **engine_keys):
        self._spec = {"engine": {"name": name, **engine_keys}}
        self._rules = []

    def _variable(self, kind, name, range, terms, keys):
        section = f"{kind} {name}"
        if section in self._spec:
            raise ValueError(f"{kind} '{name}' is already defined")
        body = {"range": list(range), **keys}
        for term_name, value in terms.items():
            body[f"term {term_name}"] = value
        self._spec[section] = body
        return self

    def input(self, name, range, terms=None, **named_terms):
        """Adds an input: range (min, max), terms as name=value (triangle(...), ...) or a dict
        `terms` (for names that are not Python identifiers). Returns the builder."""
        return self._variable("input", name, range, {**(terms or {}), **named_terms}, {})

    def output(self, name, range, terms=None, defuzzifier="centroid", default=None, **named_terms):
        """Adds an output: range, terms as in input(), its defuzzifier ('centroid', 'bisector',
        'mom', 'som', 'lom', 'weighted_average', ...) and default (the value when no rule fires;
        None: the middle of the range). Returns the builder."""
        keys = {"defuzzifier": defuzzifier}
        if default is not None:
            keys["default"] = default
        return self._variable("output", name, range, {**(terms or {}), **named_terms}, keys)

    def rule(self, *rules):
        """Adds rules in the rule language (docs/rule-language.md), one per argument:
        'if service is poor or food is rancid then tip is cheap'. Returns the builder."""
        self._rules.extend(rules)
        return self

    def spec(self):
        """The spec dict (a copy), as Engine.from_spec takes it."""
        spec = json.loads(json.dumps(_plain(self._spec, "")))
        if self._rules:
            spec["engine"]["rule"] = list(self._rules)
        return spec

    def build(self, compat=None):
        """The Engine (Engine.from_spec(self.spec(), compat))."""
        return from_spec(self.spec(), compat)
