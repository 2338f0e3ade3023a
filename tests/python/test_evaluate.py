"""Engine.evaluate: shapes, dtypes, memory orders, statuses and errors, on the paper's K_P against
the exact centroid of tests/data/paper_exact.csv (tolerance 1e-12, as tests/fuzzy/test_paper_engines.cpp)."""
import math

import numpy as np
import pytest

import fuzzytrack as f
from conftest import DATA_DIR, SOURCE_DIR
from reference_tables import paper

TOL = 1e-12


@pytest.fixture(scope="module")
def kp():
    return f.load(str(SOURCE_DIR / "rules/paper/kp.ini"))


@pytest.fixture(scope="module")
def exact():
    return paper(DATA_DIR / "paper_exact.csv", "kp")


def test_batch_against_the_exact_centroid(kp, exact):
    pts, values = exact
    out = kp.evaluate(pts)
    assert out.shape == (len(pts), 1) and out.dtype == np.float64
    assert np.max(np.abs(out[:, 0] - values)) <= TOL


def test_single_points_and_calls_by_name(kp, exact):
    pts, values = exact
    for (e, de), v in zip(pts[::10], values[::10]):
        one = kp.evaluate([e, de])
        assert one.shape == (1,)
        assert abs(one[0] - v) <= TOL
        assert abs(kp(e=e, de=de)["kp"] - v) <= TOL


def test_dtypes_and_memory_orders_give_the_same_values(kp, exact):
    pts, values = exact
    ref = kp.evaluate(pts)
    assert np.array_equal(kp.evaluate(np.asfortranarray(pts)), ref)
    assert np.array_equal(kp.evaluate(pts.tolist()), ref)
    assert np.array_equal(kp.evaluate(pts[:, ::-1][:, ::-1]), ref)  # negative strides
    big_endian = pts.astype(">f8")
    assert np.array_equal(kp.evaluate(big_endian), ref)
    # float32 and ints: the values converted to float64 first
    assert np.array_equal(kp.evaluate(pts.astype(np.float32)), kp.evaluate(pts.astype(np.float32).astype(np.float64)))
    ints = np.array([[0, 0], [-1, -1], [1, 0]], dtype=np.int16)
    assert np.max(np.abs(kp.evaluate(ints)[:, 0] - [2 / 3, 1 / 9, kp.evaluate([1.0, 0.0])[0]])) <= TOL
    assert np.array_equal(kp.evaluate(np.array([0, 0], dtype=np.uint8)), kp.evaluate([0.0, 0.0]))


def test_c_contiguous_float64_is_read_in_place(kp, exact):
    """The binding counts the calls that converted x (fuzzytrack._core._input_copies)."""
    from fuzzytrack import _core
    pts, values = exact
    read_only = np.ascontiguousarray(pts)
    read_only.setflags(write=False)
    before = _core._input_copies()
    out = kp.evaluate(read_only)
    kp.evaluate(read_only[0])
    kp.evaluate(read_only[5:9])  # a slice of rows is still C-contiguous
    assert _core._input_copies() == before
    assert np.max(np.abs(out[:, 0] - values)) <= TOL
    for converted in [np.asfortranarray(pts), pts.astype(np.float32), pts.tolist(), pts[::2], pts.astype(">f8")]:
        kp.evaluate(converted)
    assert _core._input_copies() == before + 5


def test_empty_batches_keep_their_shape(kp):
    out = kp.evaluate(np.empty((0, 2)))
    assert out.shape == (0, 1) and out.dtype == np.float64
    values, status = kp.evaluate(np.empty((0, 2)), return_status=True)
    assert values.shape == (0, 1) and status.shape == (0,)


@pytest.mark.parametrize("x", [[], [0.0], [0.0, 0.0, 0.0], [[0.0, 0.0, 0.0]], np.zeros((2, 2, 2)), 0.5,
                               np.zeros((3, 1)), np.zeros((1_000_000, 3))])
def test_bad_shapes_name_the_expected_one(kp, x):
    with pytest.raises(ValueError, match=r"expected \(2,\) for one point or \(n, 2\) for n points \(columns e, de\)"):
        kp.evaluate(x)


@pytest.mark.parametrize("x,words", [(None, "dtype object"), ("0 0", "dtype <U3"), (["a", "b"], "dtype <U1"),
                                     ([1 + 2j, 0], "complex"), (np.array([True, False]), "dtype bool"),
                                     ([[0, 0], [0]], "cannot read"), ({"e": 0}, "dtype object"),
                                     ([object(), 0], "dtype object")])
def test_values_that_are_not_real_numbers_are_type_errors(kp, x, words):
    with pytest.raises(TypeError, match=words):
        kp.evaluate(x)


def test_arguments_are_checked(kp):
    with pytest.raises(ValueError, match="errors must be 'nan' or 'raise'"):
        kp.evaluate([0, 0], errors="ignore")
    with pytest.raises(ValueError, match="threads must be >= 0"):
        kp.evaluate([0, 0], threads=-1)
    with pytest.raises(TypeError):
        kp.evaluate([0, 0], threads="all")


def test_nan_rows_give_nan_and_their_status(kp):
    x = np.array([[0.0, 0.0], [np.nan, 0.0], [0.0, np.nan], [-1.0, -1.0]])
    out = kp.evaluate(x)
    assert np.isnan(out[1:3]).all() and abs(out[0, 0] - 2 / 3) <= TOL and abs(out[3, 0] - 1 / 9) <= TOL
    values, status = kp.evaluate(x, return_status=True)
    assert np.array_equal(values, out, equal_nan=True)
    assert status.dtype == np.int8 and status.tolist() == [f.Status.OK, f.Status.NAN_INPUT, f.Status.NAN_INPUT,
                                                           f.Status.OK]
    single, st = kp.evaluate([np.nan, 0.0], return_status=True)
    assert np.isnan(single).all() and st.shape == () and st == f.Status.NAN_INPUT
    assert [int(s) for s in f.Status] == [0, 1, 2]


def test_errors_raise_names_the_first_bad_row(kp):
    x = np.zeros((10, 2))
    x[7, 1] = np.nan
    x[9, 0] = np.nan
    with pytest.raises(ValueError, match=r"^row 7 of x: input 'de' is nan \(2 rows refused\)$"):
        kp.evaluate(x, errors="raise")
    with pytest.raises(ValueError, match=r"^x: input 'e' is nan$"):
        kp.evaluate([np.nan, 0.0], errors="raise")
    assert kp.evaluate(np.zeros((3, 2)), errors="raise").shape == (3, 1)


def test_out_of_range_follows_the_engine(kp, source_dir):
    """K_P clamps (the file's out_of_range); Octave's rule (compat='octave') refuses the point."""
    assert kp.evaluate([5.0, 0.0])[0] == kp.evaluate([1.0, 0.0])[0]
    assert kp.evaluate([np.inf, -np.inf])[0] == kp.evaluate([1.0, -1.0])[0]
    octave = f.load(str(source_dir / "rules/paper/kp.ini"), compat="octave")
    values, status = octave.evaluate([[0.0, 0.0], [1.5, 0.0]], return_status=True)
    assert status.tolist() == [f.Status.OK, f.Status.OUT_OF_RANGE] and math.isnan(values[1, 0])
    with pytest.raises(ValueError, match=r"row 1 of x: input 'e' = 1.5 is outside its range \[-1, 1\] "
                                         r"\(out_of_range = error\)"):
        octave.evaluate([[0.0, 0.0], [1.5, 0.0]], errors="raise")


def test_threads_give_the_same_values(kp):
    rng = np.random.default_rng(20261218)
    x = rng.uniform(-1, 1, (50_000, 2))
    x[12_345, 0] = np.nan
    one, s1 = kp.evaluate(x, return_status=True)
    for threads in (0, 2, 3):
        out, status = kp.evaluate(x, threads=threads, return_status=True)
        assert np.array_equal(out, one, equal_nan=True)
        assert np.array_equal(status, s1)
    assert s1[12_345] == f.Status.NAN_INPUT and (s1 != 0).sum() == 1
    with pytest.raises(ValueError, match="row 12345 of x"):
        kp.evaluate(x, threads=0, errors="raise")


def test_calls_by_name(kp):
    assert kp(e=0.0, de=0.0) == {"kp": kp.evaluate([0.0, 0.0])[0]}
    assert abs(kp(de=-1, e=-1)["kp"] - 1 / 9) <= TOL  # any order, ints
    with pytest.raises(f.Error, match=r"unknown input 'ee' of engine 'kp' \(did you mean 'e'\?\)"):
        kp(ee=0.0, de=0.0)
    with pytest.raises(f.Error, match=r"missing value for input 'de'"):
        kp(e=0.0)
    with pytest.raises(TypeError, match="input 'e': expected a number, got str"):
        kp(e="0", de=0.0)
    assert math.isnan(kp(e=math.nan, de=0.0)["kp"])


def test_a_one_input_engine_says_how_to_pass_n_points():
    e = f.loads("[engine]\nname = one\nrule = if x is low then y is a\n[input x]\nrange = 0 1\n"
                "term low = triangle 0 0 1\n[output y]\nrange = 0 1\nterm a = triangle 0 0 1\n", "ini")
    assert e.evaluate([0.0]).shape == (1,)
    with pytest.raises(ValueError, match=r"x has shape \(3,\).*use x.reshape\(-1, 1\)"):
        e.evaluate([0.0, 0.5, 1.0])
    assert e.evaluate(np.array([0.0, 0.5, 1.0]).reshape(-1, 1)).shape == (3, 1)
