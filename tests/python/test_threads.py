"""Several Python threads on one Engine, resident memory over 10^6 calls, and the state of engines
with lock_previous outputs (docs/python.md, "State and threads")."""
import threading

import numpy as np
import pytest

import fuzzytrack as f
from conftest import DATA_DIR, SOURCE_DIR

# One input; the output's only term is the right triangle (0, 0, 1), and it keeps its last value
# when no rule fires (x > 0.5).
LOCKED = """[engine]
name = locked
rule = if x is low then y is a

[input x]
range = 0 1
term low = triangle 0 0 0.5

[output y]
range = 0 1
default = nan
lock_previous = true
term a = triangle 0 0 1
"""


def resident_bytes():
    import os
    with open("/proc/self/statm") as f_:
        return int(f_.read().split()[1]) * os.sysconf("SC_PAGE_SIZE")


def test_threads_on_one_engine_give_the_results_of_one():
    e = f.load(str(DATA_DIR / "engines/kp_gauss.ini"))  # the adaptive centroid: slow rows
    rng = np.random.default_rng(11)
    batches = [rng.uniform(-1, 1, (400, 2)) for _ in range(8)]
    singles = rng.uniform(-1, 1, (200, 2))
    expected_batches = [e.evaluate(b) for b in batches]
    expected_singles = [e.evaluate(p) for p in singles]
    failures = []

    def work(k):
        try:
            for _ in range(3):
                for b, want in zip(batches[k % 8:] + batches[:k % 8], expected_batches[k % 8:] + expected_batches[:k % 8]):
                    if not np.array_equal(e.evaluate(b), want):
                        failures.append(("batch", k))
                for p, want in zip(singles, expected_singles):
                    if not np.array_equal(e.evaluate(p), want) or e(e=p[0], de=p[1])["kp"] != want[0]:
                        failures.append(("single", k))
        except Exception as x:  # noqa: BLE001 - reported below
            failures.append(repr(x))

    threads = [threading.Thread(target=work, args=(k,)) for k in range(6)]
    for t in threads:
        t.start()
    for t in threads:
        t.join()
    assert failures == []


def test_no_leak_over_a_million_calls():
    e = f.load(str(SOURCE_DIR / "rules/paper/kp.ini"))
    x = np.zeros(2)
    batch = np.zeros((64, 2))
    for _ in range(100_000):  # warm-up: the allocator's pools, the workspace pool
        e.evaluate(x)
    e.evaluate(batch, return_status=True)
    e(e=0.0, de=0.0)
    before = resident_bytes()
    for _ in range(1_000_000):
        e.evaluate(x)
    for _ in range(20_000):
        e.evaluate(batch, return_status=True)
        e(e=0.0, de=0.0)
    grown = resident_bytes() - before
    assert grown < 1 << 20, f"resident memory grew by {grown} bytes"


def test_a_stateful_engine_carries_its_outputs_previous_values():
    e = f.loads(LOCKED, "ini")
    assert e.stateful
    # x = 0.25: degree 1/2; the set min(1/2, 1 - z) on [0, 1] has area 3/8 and moment 7/48: 7/18
    assert abs(e.evaluate([0.25])[0] - 7 / 18) <= 1e-15
    assert e.evaluate([0.9])[0] == e.evaluate([0.25])[0]  # nothing fires: the previous value
    e.reset()
    assert np.isnan(e.evaluate([0.9])[0])  # nothing fires, nothing before: the default
    assert abs(e.evaluate([0.0])[0] - 1 / 3) <= 1e-15  # the full triangle: 1/3
    assert abs(e.evaluate([0.7])[0] - 1 / 3) <= 1e-15  # carried from the call before
    assert abs(e(x=0.8)["y"] - 1 / 3) <= 1e-15
    # rows of a batch carry it from row to row, whatever the thread count
    xs = np.random.default_rng(3).uniform(0, 1, (10_000, 1))
    e.reset()
    one = e.evaluate(xs)
    e.reset()
    assert np.array_equal(e.evaluate(xs, threads=0), one, equal_nan=True)
    e.reset()
    split = np.concatenate([e.evaluate(xs[:5000]), e.evaluate(xs[5000:])])
    assert np.array_equal(split, one, equal_nan=True)
    assert np.isnan(one[: np.argmax(xs[:, 0] < 0.5)]).all()  # before the first fired row: the default
    # explain and surface start from the initial state and leave the engine's alone
    e.reset()
    e.evaluate([0.0])
    assert np.isnan(e.explain([0.9])["outputs"]["y"]["value"])
    e.surface(n=50)
    assert abs(e.evaluate([0.9])[0] - 1 / 3) <= 1e-15


def test_threads_on_a_stateful_engine_take_turns():
    e = f.loads(LOCKED, "ini")
    xs = np.linspace(0, 0.5, 2000).reshape(-1, 1)  # every row fires: no state read
    want = f.loads(LOCKED, "ini").evaluate(xs)
    failures = []

    def work():
        for _ in range(20):
            if not np.array_equal(e.evaluate(xs), want):
                failures.append(1)

    threads = [threading.Thread(target=work) for _ in range(4)]
    for t in threads:
        t.start()
    for t in threads:
        t.join()
    assert failures == []
