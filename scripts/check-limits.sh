#!/usr/bin/env bash
# Fails when a source file under fuzzy/, robot/ or apps/ has more than MAX_LINES lines (800: the
# developers' guide's limit; docs/reliability.md, "Size limit"), naming each offender with its line
# count. Source files: C and C++ sources and headers (.c .cc .cpp .cxx .h .hh .hpp .hxx .ipp .inl).
# A last line without a newline counts as a line.
# Usage: scripts/check-limits.sh [ROOT]   (default: this repository)   MAX_LINES=800
set -euo pipefail
root="${1:-$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)}"
max="${MAX_LINES:-800}"

dirs=()
for d in fuzzy robot apps; do
  [ -d "$root/$d" ] && dirs+=("$root/$d")
done
if ((${#dirs[@]} == 0)); then
  echo "check-limits: none of fuzzy/, robot/, apps/ under $root" >&2
  exit 1
fi

mapfile -d '' files < <(find "${dirs[@]}" -type f \( -name '*.c' -o -name '*.cc' -o -name '*.cpp' \
  -o -name '*.cxx' -o -name '*.h' -o -name '*.hh' -o -name '*.hpp' -o -name '*.hxx' -o -name '*.ipp' \
  -o -name '*.inl' \) -print0 | sort -z)
if ((${#files[@]} == 0)); then
  echo "check-limits: no source files under ${dirs[*]}" >&2
  exit 1
fi

over=0
for f in "${files[@]}"; do
  n="$(awk 'END { print NR }' "$f")"
  if ((n > max)); then
    echo "check-limits: ${f#"$root"/}: $n lines (limit $max)"
    over=$((over + 1))
  fi
done
if ((over)); then
  echo "check-limits: $over of ${#files[@]} source files exceed $max lines" >&2
  exit 1
fi
echo "check-limits: ${#files[@]} source files under fuzzy/, robot/, apps/, none above $max lines"
