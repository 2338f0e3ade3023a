#!/bin/bash
# fuzzylite 6.0 (its command line) on tests/data/fll_wild/*.fll at x = 0, 0.05, ..., 1:
# fll_wild/<name>.csv, header = the inputs then the outputs, 17 decimals. Run in tests/data/.
set -euo pipefail
points=$(mktemp)
trap 'rm -f "$points"' EXIT
for f in fll_wild/*.fll; do
  /usr/bin/python3 -c 'print("x"); [print(repr(i / 20)) for i in range(21)]' > "$points"
  fuzzylite -i "$f" -of fld -d "$points" -decimals 17 -dheader true -dinputs true |
    sed -e 's/^#* *//' -e 's/ \+/,/g' > "${f%.fll}.csv"
done
