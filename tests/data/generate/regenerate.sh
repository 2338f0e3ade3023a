#!/bin/bash
# Regenerates every reference table of tests/data/ made by other programs (tests/data/README.md),
# then cross-checks them. Needs fuzzylite 6.0 and Octave's fuzzy-logic-toolkit:
#   apt-get install g++ libfuzzylite-dev octave octave-fuzzy-logic-toolkit python3
# Run from anywhere: bash tests/data/generate/regenerate.sh   (about 3.5 minutes, most of it
# fuzzylite at resolution 1e6).
set -euo pipefail
cd "$(dirname "$0")/.."  # tests/data
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
py=/usr/bin/python3
# Octave prints "error: ignoring const execution_exception& while preparing to exit" when it exits
# without a display; it is harmless (exit status 0) and filtered here.
octave() { octave-cli --quiet "$@" 2> >(grep -v 'ignoring const execution_exception' >&2); }

g++ -std=c++17 -O2 -o "$tmp/fl_reference" generate/fl_reference.cpp -lfuzzylite

# 1. membership functions
$py generate/membership_cases.py
"$tmp/fl_reference" membership generate/membership_cases_fuzzylite.csv > membership_fuzzylite.csv
octave generate/octave_membership.m generate/membership_cases_octave.csv membership_octave.csv

# 2. norms and hedges; fuzzylite's Tsukamoto inverses
"$tmp/fl_reference" operators > norms_hedges_fuzzylite.csv
g++ -std=c++17 -O2 -o "$tmp/fl_tsukamoto" generate/fl_tsukamoto.cpp -lfuzzylite
"$tmp/fl_tsukamoto" > tsukamoto_fuzzylite.csv
g++ -std=c++17 -O2 -o "$tmp/fl_weighted_custom" generate/fl_weighted_custom.cpp -lfuzzylite
"$tmp/fl_weighted_custom" > weighted_custom_fuzzylite.csv

# fuzzylite's lenient readings of hand-written .fll files (its command line)
bash generate/fll_wild.sh  # fll_wild/*.csv

# 3. the paper's engines
$py generate/paper_reference.py  # paper_points.csv, paper_exact.csv, engines/*.fll, engines/*.fis
engines="engines/kp.fll=centroid,bisector,mom,som,lom engines/ki.fll=centroid engines/kd.fll=centroid engines/flc.fll=centroid"
"$tmp/fl_reference" engines paper_points.csv 100 $engines > paper_fuzzylite100.csv
"$tmp/fl_reference" engines paper_points.csv 1000000 $engines > paper_fuzzylite1e6.csv
octave generate/octave_paper.m  # paper_octave101.csv

# 4. the toolkit's six demo systems (reference of the .fis conformance test)
octave generate/octave_demos.m  # octave_demos/*.csv

# 5. .fis files as people write them (reference of test_fis_wild.cpp)
$py generate/fis_wild.py  # fis_wild/*.fis
octave generate/octave_fis_wild.m  # fis_wild/octave.csv

# cross-checks (exit non-zero on a disagreement)
$py generate/check_membership.py membership_fuzzylite.csv membership_octave.csv
$py generate/check_operators.py norms_hedges_fuzzylite.csv
$py generate/check_paper.py
