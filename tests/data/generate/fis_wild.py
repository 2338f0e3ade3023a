"""Writes tests/data/fis_wild/*.fis: small .fis files, one per construct that MATLAB reads and that
files in the wild use (names with spaces, dots, '*', '/', parentheses and non-ASCII letters, in
UTF-8 and in the Windows code pages 1250, 1252 and 1254; lower-case section headers; NumRules
disagreeing with the rules; degenerate triangles and trapezoids; the keys of R2018b and later;
MATLAB's parameter orders of smf, zmf, gbellmf, pimf, dsigmf, psigmf, gauss2mf). plain.fis is the
twin of the name files with plain names: Octave's readfis stops at a name with a space, so the
reference values of the name files are plain.fis's (names do not change what a file computes).

    cd tests/data && /usr/bin/python3 generate/fis_wild.py
    octave-cli --quiet generate/octave_fis_wild.m     # the reference values, fis_wild/octave.csv

Every file is a Takagi-Sugeno system (constant outputs, wtaver): Octave's evalfis computes those
exactly, so the reference values are exact. The files are written as bytes (CRLF is made by the
test from the LF file)."""
import os

HERE = os.path.dirname(os.path.abspath(__file__))
OUT = os.path.join(HERE, "..", "fis_wild")

SYSTEM = """[{system}]
Name='{name}'
Type='sugeno'
Version=2.0
NumInputs=2
NumOutputs=1
NumRules={numrules}
AndMethod='prod'
OrMethod='max'
ImpMethod='prod'
AggMethod='sum'
DefuzzMethod='wtaver'
{extra}"""

VARS = """
[{input}1]
Name='{in1}'
Range=[0 10]
NumMFs={n1}
{mf1}

[{input}2]
Name='{in2}'
Range=[0 1]
NumMFs={n2}
{mf2}

[{output}1]
Name='{out}'
Range=[0 100]
NumMFs=3
MF1='{o1}':'constant',[10]
MF2='{o2}':'constant',[50]
MF3='{o3}':'constant',[90]

[{rules}]
1 1, 1 (1) : 1
1 2, 2 (1) : 1
2 1, 2 (0.5) : 1
2 2, 3 (1) : 2
"""


def mfs(names, defs):
    return "\n".join("MF%d='%s':%s" % (i + 1, n, d) for i, (n, d) in enumerate(zip(names, defs)))


IN1 = ["'trimf',[-10 0 10]", "'trimf',[0 10 20]"]
IN2 = ["'gaussmf',[0.3 0]", "'gaussmf',[0.3 1]"]


def fis(name, in1, t1, in2, t2, out, o, numrules=4, extra="", lower=False, defs1=IN1, defs2=IN2):
    sec = dict(system="system", input="input", output="output", rules="rules") if lower else dict(
        system="System", input="Input", output="Output", rules="Rules")
    return SYSTEM.format(system=sec["system"], name=name, numrules=numrules, extra=extra) + VARS.format(
        input=sec["input"], output=sec["output"], rules=sec["rules"], in1=in1, in2=in2, out=out,
        n1=len(t1), n2=len(t2), mf1=mfs(t1, defs1), mf2=mfs(t2, defs2), o1=o[0], o2=o[1], o3=o[2])


def write(file, text, encoding="utf-8"):
    with open(os.path.join(OUT, file), "wb") as f:
        f.write(text.encode(encoding))


ASCII = ("far left", ["Neg.Big", "a*b (hot)"], "obstacle.pos", ["x/y", "not"], "Light Level",
         ["dim", "mid level", "very"])
write("plain.fis", fis("plain", "x", ["a", "b"], "y", ["c", "d"], "z", ["e", "f", "g"]))
write("names_ascii.fis", fis("names ascii", *ASCII))
write("names_utf8.fis", fis("Sıcaklık", "Sıcaklık", ["Düşük", "Yüksek"], "Obsługa", ["słaba", "dobra"],
                            "Dochód", ["niski", "średni", "wysoki"]))
write("names_cp1250.fis", fis("Obsługa", "Obsługa", ["słaba", "dobra"], "Jakość", ["zła", "świetna"],
                              "Napiwek", ["mały", "średni", "duży"]), "cp1250")
write("names_cp1252.fis", fis("Qualité", "Qualité", ["médiocre", "élevée"], "Größe", ["klein", "groß"],
                              "Résultat", ["faible", "moyen", "très élevé"]), "cp1252")
write("names_cp1254.fis", fis("Sıcaklık", "Sıcaklık", ["Düşük", "Yüksek"], "Işık", ["az", "çok"],
                              "Hız", ["yavaş", "orta", "hızlı"]), "cp1254")
write("lowercase_sections.fis", fis("lower", *ASCII, lower=True))
write("numrules_mismatch.fis", fis("numrules", *ASCII, numrules=7))
write("r2018b_keys.fis", fis("r2018b", *ASCII, extra="DisableStructuralChecks=0\n"))
write("degenerate_terms.fis", fis(
    "degenerate", "x", ["left", "right", "point"], "y", ["low", "high", "point"], "z", ["a", "b", "c"],
    defs1=["'trimf',[0 0 5]", "'trimf',[5 10 10]", "'trimf',[5 5 5]"],
    defs2=["'trapmf',[0 0 0 0.5]", "'trapmf',[0.5 1 1 1]", "'trapmf',[0.5 0.5 0.5 0.5]"]).replace(
        "[Rules]\n", "[Rules]\n3 3, 3 (1) : 1\n3 0, 1 (1) : 1\n0 3, 2 (1) : 1\n").replace("NumRules=4", "NumRules=7"))
write("mf_params.fis", fis(
    "mf params", "x", ["s", "z", "bell", "pi"], "y", ["dsig", "psig", "g2"], "z", ["a", "b", "c"],
    defs1=["'smf',[1 8]", "'zmf',[2 9]", "'gbellmf',[2 3 5]", "'pimf',[1 4 6 9]"],
    defs2=["'dsigmf',[20 0.2 15 0.7]", "'psigmf',[20 0.3 -15 0.8]", "'gauss2mf',[0.1 0.3 0.2 0.6]"]).replace(
        "[Rules]\n", "[Rules]\n3 3, 3 (1) : 1\n4 1, 1 (1) : 1\n4 2, 2 (0.7) : 1\n").replace("NumRules=4", "NumRules=7"))
