#!/usr/bin/env bash
# clang-tidy on the tree with the committed .clang-tidy (docs/reliability.md), through the
# compile_commands.json of BUILD_DIR (configured here with CMAKE_EXPORT_COMPILE_COMMANDS). Every
# finding is an error (WarningsAsErrors in .clang-tidy): the stage fails on any.
# Usage: scripts/tidy.sh [BUILD_DIR]
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
build="${1:-$root/build}"
cmake -S "$root" -B "$build" -DCMAKE_EXPORT_COMPILE_COMMANDS=ON >/dev/null
tidy="$(command -v run-clang-tidy-14 || command -v run-clang-tidy)"
# The sources of the project (not the build's generated files): libraries, apps, tests, benchmarks.
files="^$root/(fuzzy|robot|apps|tests|bench)/.*\\.cpp\$"
# GCC-only warning flags of the build are unknown to clang: not a finding.
"$tidy" -p "$build" -j 2 -quiet -extra-arg=-Wno-unknown-warning-option "$files" >"$build/clang-tidy.log" 2>&1 ||
  { cat "$build/clang-tidy.log"; echo "tidy: clang-tidy found problems (log: $build/clang-tidy.log)" >&2; exit 1; }
findings="$(grep -c ': \(warning\|error\): ' "$build/clang-tidy.log" || true)"
echo "tidy: $(grep -c '"file"' "$build/compile_commands.json") translation units, $findings findings"
if [ "$findings" != 0 ]; then
  grep -A3 ': \(warning\|error\): ' "$build/clang-tidy.log"
  exit 1
fi
