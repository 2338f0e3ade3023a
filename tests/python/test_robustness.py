"""Bad arguments are Python exceptions of the documented kinds, never a crash or a SystemError, and the
type stubs describe what the module has."""
import ast
import math
import pathlib

import numpy as np
import pytest

import fuzzytrack as f
from conftest import SOURCE_DIR


@pytest.fixture(scope="module")
def kp():
    return f.load(str(SOURCE_DIR / "rules/paper/kp.ini"))


GARBAGE = [None, "", "abc", b"\x00\xff", 3, -1.5, math.nan, math.inf, [], [[]], [None, None], [[1, 2], [3]],
           {"e": 1}, object(), np.zeros((2, 2, 2)), np.full((100_000, 7), np.nan), np.array(["1", "2"]),
           np.zeros(2, dtype=complex), np.zeros(2, dtype="datetime64[s]"), np.zeros(2, dtype=object),
           np.zeros(2, dtype=[("a", "f8"), ("b", "f8")]), np.float64(1.0)]


@pytest.mark.parametrize("x", GARBAGE, ids=lambda x: type(x).__name__)
def test_garbage_points_raise_type_or_value_errors(kp, x):
    for call in (lambda: kp.evaluate(x), lambda: kp.evaluate(x, threads=0, errors="raise", return_status=True),
                 lambda: kp.explain(x)):
        with pytest.raises((TypeError, ValueError)):
            call()


@pytest.mark.parametrize("call", [
    lambda kp: kp(**{"e": None, "de": 0}), lambda kp: kp(e=[1], de=0), lambda kp: kp.surface(output=3),
    lambda kp: kp.surface(inputs={"e": 1}, fixed={"de": None}), lambda kp: kp.surface(fixed={1: 2}),
    lambda kp: kp.save(None), lambda kp: kp.save(""), lambda kp: f.load(None), lambda kp: f.load(""),
    lambda kp: f.loads(None, "ini"), lambda kp: f.loads("\x00\xff", "fis"), lambda kp: f.loads("", "xml"),
    lambda kp: f.loads("{", "json", compat="octave"), lambda kp: f.Engine(), lambda kp: f.Engine.from_spec(None),
    lambda kp: f.Engine.from_spec({"engine": None}), lambda kp: f.Engine.from_spec({"input x": {"range": [[1]]}}),
    lambda kp: f.Engine.from_spec({1: 2}),
])
def test_bad_arguments_raise_type_or_value_errors(kp, call):
    with pytest.raises((TypeError, ValueError)):
        call(kp)


def test_infinities_are_clamped_like_the_range_ends(kp):
    x = np.array([[np.inf, np.inf], [-np.inf, 0.0], [1e308, -1e308]])
    assert np.array_equal(kp.evaluate(x), kp.evaluate(np.array([[1.0, 1.0], [-1.0, 0.0], [1.0, -1.0]])))
    assert kp.explain([np.inf, 0.0])["outputs"]["kp"]["value"] == kp.evaluate([1.0, 0.0])[0]


def stub_names(tree):
    names = set()
    for node in tree.body:
        if isinstance(node, (ast.ClassDef, ast.FunctionDef)):
            names.add(node.name)
        elif isinstance(node, ast.ImportFrom) and node.module == "spec":
            names.update(a.asname or a.name for a in node.names)
    return names


def test_the_stubs_name_what_the_module_has():
    stub = pathlib.Path(f.__file__).with_name("__init__.pyi")
    tree = ast.parse(stub.read_text())
    assert set(f.__all__) - {"robot"} <= stub_names(tree)
    engine = next(n for n in tree.body if isinstance(n, ast.ClassDef) and n.name == "Engine")
    methods = {n.name for n in engine.body if isinstance(n, ast.FunctionDef)}
    public = {m for m in dir(f.Engine) if not m.startswith("_")} | {"__call__"}
    assert methods == public
    assert (pathlib.Path(f.__file__).with_name("py.typed")).exists()
    status = next(n for n in tree.body if isinstance(n, ast.ClassDef) and n.name == "Status")
    assert [t.targets[0].id for t in status.body if isinstance(t, ast.Assign)] == [s.name for s in f.Status]
