"""Writes tests/data/encodings/*: one small engine per format (.fll, .fcl, .ini, .xml) and per
Windows code page (1250 Polish, 1252 French, 1254 Turkish, 1251 Russian), saved in that code page, whose names
are non-ASCII letters; names_cp1252.json, a JSON file that is not UTF-8 (JSON is UTF-8 by
definition: its reader refuses it unless --encoding names the encoding); and rules_cp1250.ini, a
UTF-8 description whose rule file rules_cp1250.rules is in windows-1250.

    cd tests/data && /usr/bin/python3 generate/encodings.py

.ini and .xml write the names as written directly; .fll and .fcl need identifiers and keep the
names as written in their `fuzzytrack: names` comment (docs/formats.md, "Names as written").
test_encoding.cpp checks that each file reads with its code page detected and its names decoded
to the right UTF-8 (the same names as the `names` lists below). Every engine is the same
two-rule Mamdani system: x in [0, 10] low/high -> y in [0, 30] small/big."""
import os
import re

HERE = os.path.dirname(os.path.abspath(__file__))
OUT = os.path.join(HERE, "..", "encodings")

# input, its two terms, output, its two terms
PAGES = {
    "cp1250": ["Obsługa", "słaba", "dobra", "Napiwek", "mały", "duży"],
    "cp1252": ["Qualité", "médiocre", "élevée", "Résultat", "faible", "énorme"],
    "cp1254": ["Sıcaklık", "Düşük", "Yüksek", "Hız", "yavaş", "hızlı"],
    "cp1251": ["Скорость", "низкая", "высокая", "Тяга", "малая", "большая"],
}


def ident(name, taken=()):
    out = re.sub(r"[^A-Za-z0-9_]+", "_", name)
    out = out if not out[0].isdigit() else "_" + out
    k, candidate = 2, out
    while candidate in taken:  # distinct, as the readers number them (written_names.hpp)
        candidate, k = f"{out}_{k}", k + 1
    return candidate


def idents(n):
    """The identifiers of the two variables and of the terms of each, distinct within each."""
    i = [ident(x) for x in n]
    i[2] = ident(n[2], [i[1]])
    i[3] = ident(n[3], [i[0]])
    i[5] = ident(n[5], [i[4]])
    return i


def fll(n):
    i = idents(n)
    names = " ".join(
        [f"{i[0]}='{n[0]}'", f"{i[0]}.{i[1]}='{n[1]}'", f"{i[0]}.{i[2]}='{n[2]}'",
         f"{i[3]}='{n[3]}'", f"{i[3]}.{i[4]}='{n[4]}'", f"{i[3]}.{i[5]}='{n[5]}'"])
    return f"""# An engine saved in a Windows code page: {n[0]} -> {n[3]}
# fuzzytrack: names {names}
Engine: tip
InputVariable: {i[0]}
  enabled: true
  range: 0 10
  lock-range: false
  term: {i[1]} Triangle -10 0 10
  term: {i[2]} Triangle 0 10 20
OutputVariable: {i[3]}
  enabled: true
  range: 0 30
  lock-range: false
  aggregation: Maximum
  defuzzifier: Centroid 100
  default: nan
  lock-previous: false
  term: {i[4]} Triangle 0 5 10
  term: {i[5]} Triangle 20 25 30
RuleBlock: rules
  enabled: true
  conjunction: none
  disjunction: none
  implication: Minimum
  activation: General
  rule: if {i[0]} is {i[1]} then {i[3]} is {i[4]}
  rule: if {i[0]} is {i[2]} then {i[3]} is {i[5]}
"""


def fcl(n):
    i = idents(n)
    names = " ".join(
        [f"{i[0]}='{n[0]}'", f"{i[0]}.{i[1]}='{n[1]}'", f"{i[0]}.{i[2]}='{n[2]}'",
         f"{i[3]}='{n[3]}'", f"{i[3]}.{i[4]}='{n[4]}'", f"{i[3]}.{i[5]}='{n[5]}'"])
    return f"""// An engine saved in a Windows code page: {n[0]} -> {n[3]}
// fuzzytrack: names {names}
FUNCTION_BLOCK tip

VAR_INPUT
  {i[0]} : REAL;
END_VAR

VAR_OUTPUT
  {i[3]} : REAL;
END_VAR

FUZZIFY {i[0]}
  RANGE := (0 .. 10);
  TERM {i[1]} := (-10, 0) (0, 1) (10, 0);
  TERM {i[2]} := (0, 0) (10, 1) (20, 0);
END_FUZZIFY

DEFUZZIFY {i[3]}
  RANGE := (0 .. 30);
  TERM {i[4]} := (0, 0) (5, 1) (10, 0);
  TERM {i[5]} := (20, 0) (25, 1) (30, 0);
  METHOD : COG;
  ACCU : MAX;
  DEFAULT := 15;
END_DEFUZZIFY

RULEBLOCK rules
  AND : MIN;
  ACT : MIN;
  RULE 1 : IF {i[0]} IS {i[1]} THEN {i[3]} IS {i[4]};
  RULE 2 : IF {i[0]} IS {i[2]} THEN {i[3]} IS {i[5]};
END_RULEBLOCK

END_FUNCTION_BLOCK
"""


def ini(n):
    return f"""; An engine saved in a Windows code page: {n[0]} -> {n[3]}
[engine]
name = tip
rule = if '{n[0]}' is '{n[1]}' then '{n[3]}' is '{n[4]}'
rule = if '{n[0]}' is '{n[2]}' then '{n[3]}' is '{n[5]}'

[input '{n[0]}']
range = 0 10
term '{n[1]}' = triangle -10 0 10
term '{n[2]}' = triangle 0 10 20

[output '{n[3]}']
range = 0 30
defuzzifier = centroid
term '{n[4]}' = triangle 0 5 10
term '{n[5]}' = triangle 20 25 30
"""


def xml(n, encoding):
    return f"""<?xml version="1.0" encoding="{encoding}"?>
<fuzzy>
  <engine>
    <name>tip</name>
    <rule>if '{n[0]}' is '{n[1]}' then '{n[3]}' is '{n[4]}'</rule>
    <rule>if '{n[0]}' is '{n[2]}' then '{n[3]}' is '{n[5]}'</rule>
  </engine>
  <input name="'{n[0]}'">
    <range>0 10</range>
    <term name="'{n[1]}'">triangle -10 0 10</term>
    <term name="'{n[2]}'">triangle 0 10 20</term>
  </input>
  <output name="'{n[3]}'">
    <range>0 30</range>
    <defuzzifier>centroid</defuzzifier>
    <term name="'{n[4]}'">triangle 0 5 10</term>
    <term name="'{n[5]}'">triangle 20 25 30</term>
  </output>
</fuzzy>
"""


def json(n):
    return f"""{{
  "engine": {{"name": "tip", "rule": ["if '{n[0]}' is '{n[1]}' then '{n[3]}' is '{n[4]}'"]}},
  "input '{n[0]}'": {{"range": "0 10", "term '{n[1]}'": "triangle -10 0 10"}},
  "output '{n[3]}'": {{"range": "0 30", "term '{n[4]}'": "triangle 0 5 10"}}
}}
"""


def rule_file(n):
    return f"""# The rules of rules_cp1250.ini, saved in windows-1250.
if '{n[0]}' is '{n[1]}' then '{n[3]}' is '{n[4]}'
if '{n[0]}' is '{n[2]}' then '{n[3]}' is '{n[5]}'
"""


def main():
    os.makedirs(OUT, exist_ok=True)
    polish = PAGES["cp1250"]
    with open(os.path.join(OUT, "rules_cp1250.ini"), "wb") as f:
        text = ini(polish).replace("rule = ", "; rule = ", 2).replace("[engine]\n", "[engine]\nrules = rules_cp1250.rules\n")
        text = text.replace("; An engine saved in a Windows code page", "; A UTF-8 engine whose rule file is in windows-1250", 1)
        f.write(text.encode("utf-8"))
    with open(os.path.join(OUT, "rules_cp1250.rules"), "wb") as f:
        f.write(rule_file(polish).encode("cp1250"))
    for page, names in PAGES.items():
        codec = page.replace("cp", "windows-")
        texts = {"fll": fll(names), "fcl": fcl(names), "ini": ini(names), "xml": xml(names, codec)}
        for ext, text in texts.items():
            with open(os.path.join(OUT, f"names_{page}.{ext}"), "wb") as f:
                f.write(text.encode(page))
    with open(os.path.join(OUT, "names_cp1252.json"), "wb") as f:
        f.write(json(PAGES["cp1252"]).encode("cp1252"))


if __name__ == "__main__":
    main()
