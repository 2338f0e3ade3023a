"""The issue's first example: the paper's K_P at the origin is 2/3 (closed form, docs/paper.md)."""
import subprocess
import sys

import numpy as np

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
