#!/bin/bash
# fuzzylite 6.0 at resolution 1e6 on every example of /usr/share/doc/fuzzylite/examples that has a
# .fld table (every 8th row): tests/data/fuzzylite_examples/<folder>_<name>.csv. About 5 minutes.
#   apt-get install g++ libfuzzylite-dev fuzzylite && bash tests/data/generate/fl_examples.sh
set -euo pipefail
cd "$(dirname "$0")/.."  # tests/data
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
g++ -std=c++17 -O2 -o "$tmp/fl_examples" generate/fl_examples.cpp -lfuzzylite
ex=/usr/share/doc/fuzzylite/examples
mkdir -p fuzzylite_examples
for fld in $(cd "$ex" && find . -name '*.fld' -not -path './original/*' | sort); do
  name=$(echo "${fld#./}" | sed 's|/|_|g; s|\.fld$||')
  "$tmp/fl_examples" "$ex/${fld%.fld}.fll" "$ex/$fld" 1000000 8 > "fuzzylite_examples/$name.csv"
  echo "$name: $(($(wc -l < "fuzzylite_examples/$name.csv") - 1)) rows"
done
