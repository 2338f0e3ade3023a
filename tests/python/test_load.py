"""The issue's first example: the paper's K_P at the origin is 2/3 (closed form, docs/paper.md)."""
import pathlib
import subprocess
import sys

import numpy as np
import pytest

import fuzzytrack as f


def test_kp_at_origin_is_two_thirds(source_dir):
    e = f.load(str(source_dir / "rules" / "paper" / "kp.ini"))
    out = e.evaluate(np.zeros((1, 2)))
    assert out.shape == (1, 1)
    assert abs(out[0, 0] - 2.0 / 3.0) <= 2.0**-52


def test_printed_as_the_readme_shows(source_dir):
    code = ("import fuzzytrack as f, numpy as np; e = f.load('rules/paper/kp.ini'); "
            "print(e.evaluate(np.zeros((1, 2))))")
    r = subprocess.run([sys.executable, "-c", code], cwd=source_dir, capture_output=True, text=True, check=True)
    assert r.stdout == "[[0.66666667]]\n"


def test_error_points_into_the_file(tmp_path):
    bad = tmp_path / "bad.ini"
    bad.write_text("[engine]\nname = x\nfoo = 3\n")
    try:
        f.load(str(bad))
    except f.Error as e:
        assert (e.file, e.line, e.column) == (str(bad), 3, 1)
        assert isinstance(e, ValueError)
    else:
        raise AssertionError("no error")


# The positions tests/fuzzy/test_description.cpp expects of the hand-written broken files of
# tests/data/bad_description (file reported, line, column, words of the message).
BROKEN = [
    ("unknown_key.ini", "unknown_key.ini", 4, 1, "did you mean 'conjunction'?"),
    ("bad_number.ini", "bad_number.ini", 9, 24, "expected a number, found '1x'"),
    ("duplicate_term.ini", "duplicate_term.ini", 9, 6, "duplicate term 'low'"),
    ("rule_error.ini", "rule_error.rules", 3, 9, "did you mean 'low'?"),
    ("inline_rule_error.ini", "inline_rule_error.ini", 5, 30, "unknown term 'smal'"),
    ("missing_rules_file.ini", "missing_rules_file.ini", 4, 19, "cannot read rule file"),
    ("syntax.json", "syntax.json", 6, None, ""),
    ("unknown_key.json", "unknown_key.json", None, None, "engine.conjuction"),
]


@pytest.mark.parametrize("name,reported,line,column,words", BROKEN)
def test_errors_carry_the_position_in_the_file(data_dir, name, reported, line, column, words):
    path = data_dir / "bad_description" / name
    with pytest.raises(f.Error) as info:
        f.load(str(path))
    e = info.value
    assert pathlib.Path(e.file).resolve() == (data_dir / "bad_description" / reported).resolve()
    assert (e.line, e.column) == (line, column)
    assert words in e.message
    assert str(e).startswith(e.file)
    assert isinstance(e, ValueError)


def test_loads_names_the_text_string():
    with pytest.raises(f.Error) as info:
        f.loads("[engine]\nname = x\nconjuction = min\n", "ini")
    assert (info.value.file, info.value.line, info.value.column) == ("<string>", 3, 1)
    assert "did you mean 'conjunction'?" in info.value.message


def test_a_file_that_cannot_be_read_names_its_path(tmp_path):
    for path, words in [(tmp_path / "none.ini", "no such file"), (tmp_path, "it is a directory"),
                        (tmp_path / "kp.txt", "unsupported extension '.txt'")]:
        with pytest.raises(f.Error) as info:
            f.load(str(path))
        assert info.value.file == str(path)
        assert info.value.line is None and info.value.column is None
        assert words in info.value.message


def test_unknown_format_and_compat_are_value_errors(source_dir):
    with pytest.raises(ValueError, match="unknown format 'yaml'"):
        f.loads("", "yaml")
    with pytest.raises(ValueError, match="did you mean 'fuzzylite'"):
        f.load(str(source_dir / "rules/paper/kp.ini"), compat="fuzzylit")


def test_every_format_reads_the_same_engine(source_dir, tmp_path):
    """K_P saved in each format and read back (from the file and from its text) computes the same
    values: the exact centroid of paper_exact.csv at three points."""
    kp = f.load(str(source_dir / "rules/paper/kp.ini"))
    x = np.array([[0.0, 0.0], [-1.0, -1.0], [0.3, -0.7]])
    expected = kp.evaluate(x)
    assert abs(expected[0, 0] - 2 / 3) <= 1e-15 and abs(expected[1, 0] - 1 / 9) <= 1e-15
    for ext in ["ini", "json", "xml", "fis", "fll", "fcl"]:
        written = kp.save(str(tmp_path / f"kp.{ext}"))
        assert written[0] == str(tmp_path / f"kp.{ext}")
        if ext == "ini":
            assert written[1:] == [str(tmp_path / "kp.rules")]  # the rule file next to it
        back = f.load(written[0])
        assert back.name == "kp"
        if ext in ("fis", "fll", "fcl"):  # their readers set the peer's semantics: clamp is lost
            continue
        assert np.array_equal(back.evaluate(x), expected), ext
        if ext != "ini":
            text = (tmp_path / f"kp.{ext}").read_text()
            assert np.array_equal(f.loads(text, ext).evaluate(x), expected), ext


def test_peer_formats_read_inside_the_range(source_dir, tmp_path):
    kp = f.load(str(source_dir / "rules/paper/kp.ini"))
    x = np.array([[0.0, 0.0], [-1.0, -1.0], [0.3, -0.7]])
    for ext in ["fis", "fll", "fcl"]:
        kp.save(str(tmp_path / f"kp.{ext}"))
        text = (tmp_path / f"kp.{ext}").read_text()
        assert np.array_equal(f.loads(text, ext).evaluate(x), kp.evaluate(x)), ext


def test_save_refuses_what_the_format_cannot_hold(source_dir, tmp_path):
    kp = f.load(str(source_dir / "rules/paper/kp.ini"))
    with pytest.raises(f.Error, match="unsupported extension"):
        kp.save(str(tmp_path / "kp.yaml"))


def test_variables_and_rules_as_the_file_spells_them(source_dir):
    kp = f.load(str(source_dir / "rules/paper/kp.ini"))
    assert kp.name == "kp"
    assert [v.name for v in kp.inputs] == ["e", "de"]
    assert kp.inputs[0].range == (-1.0, 1.0)
    assert kp.inputs[0].terms[0] == f.Term("NB", "triangle", (-1.5, -1.0, -0.5), None)
    assert [t.name for t in kp.outputs[0].terms] == ["ZE", "PS", "PM", "PL"]
    assert kp.outputs[0].terms[2].parameters == (1 / 3, 2 / 3, 1.0)
    assert len(kp.rules) == 25 and kp.rules[0] == "if e is NB and de is NB then kp is ZE"
    assert not kp.stateful
    assert repr(kp) == ("<fuzzytrack.Engine 'kp': 2 inputs (e, de), 1 output (kp), 25 rules, "
                        f"from {source_dir / 'rules/paper/kp.ini'}>")


def test_fis_names_keep_their_spelling(tmp_path):
    fis = """[System]
Name='t'
Type='mamdani'
NumInputs=1
NumOutputs=1
NumRules=1
AndMethod='min'
OrMethod='max'
ImpMethod='min'
AggMethod='max'
DefuzzMethod='centroid'

[Input1]
Name='Food-Quality'
Range=[0 10]
NumMFs=1
MF1='Very-Good':'trimf',[0 10 20]

[Output1]
Name='Tip'
Range=[0 30]
NumMFs=1
MF1='High':'trimf',[0 30 60]

[Rules]
1, 1 (1) : 1
"""
    e = f.loads(fis, "fis")
    assert e.inputs[0].name == "Food-Quality" and e.inputs[0].terms[0].name == "Very-Good"
    # both spellings name the input; the result is keyed by the file's spelling
    a = e(**{"Food-Quality": 5.0})
    b = e(Food__Quality=5.0)
    assert a == b and list(a) == ["Tip"]
    # Clipped at 0.5: the set is the trapezoid 0, 15, 30 truncated at 30 -> centroid in closed form
    # (area-weighted: triangle 0..15 of height .5 and rectangle 15..30 of height .5).
    area = 0.5 * 15 * 0.5 + 15 * 0.5
    moment = 0.5 * 15 * 0.5 * 10 + 15 * 0.5 * 22.5
    assert abs(a["Tip"] - moment / area) <= 1e-12
