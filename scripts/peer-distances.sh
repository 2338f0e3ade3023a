#!/usr/bin/env bash
# How far the exact result is from each peer's default on the peers' own example engines: the
# table of docs/interoperability.md. Needs a build (scripts/setup.sh) and the peers' packages
# (scripts/peers.sh). Usage: bash scripts/peer-distances.sh [BUILD_DIR]
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
build="${1:-$root/build}"
fuzzy="$build/apps/fuzzy"
tool="$build/tests/conformance/peer_compare"
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
row() {  # engine reference label
  local engine=$1 ref=$2 label=$3
  [ -f "$engine" ] && [ -f "$ref" ] || { echo "| $label | (not installed) | |"; return; }
  "$tool" inputs "$engine" "$ref" "$tmp/in.csv"
  "$fuzzy" eval "$engine" "$tmp/in.csv" > "$tmp/exact.csv"
  local ins
  ins=$(head -1 "$tmp/in.csv" | tr ',' '\n' | wc -l)
  # Largest difference per output (the inputs, compared too, are skipped).
  local diffs
  diffs=$("$tool" compare "$ref" "$tmp/exact.csv" 1e300 | tail -n +$((ins + 1)) |
          awk '{printf "%s%s %s", (NR > 1 ? ", " : ""), $1, $5}')
  echo "| $label | $diffs |"
}
echo "| engine | max \|exact − peer's default\| per output |"
echo "|---|---|"
fl=/usr/share/doc/fuzzylite/examples
for f in $(cd "$fl" 2>/dev/null && find . -name '*.fld' -not -path './original/*' | sort); do
  base=${f#./}
  row "$fl/${base%.fld}.fll" "$fl/$base" "fuzzylite \`${base%.fld}\` (vs its .fld)"
done
oct=/usr/share/octave/packages/fuzzy-logic-toolkit-0.4.6
for n in investment_portfolio mamdani_tip_calculator cubic_approximator heart_disease_risk \
         linear_tip_calculator sugeno_tip_calculator; do
  row "$oct/$n.fis" "$root/tests/data/octave_demos/$n.csv" "Octave \`$n\` (vs evalfis)"
done
