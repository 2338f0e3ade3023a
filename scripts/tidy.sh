#!/usr/bin/env bash
# clang-tidy on the tree with the committed .clang-tidy (docs/reliability.md), through the
# compile_commands.json of BUILD_DIR (configured here with CMAKE_EXPORT_COMPILE_COMMANDS). Every
# finding is an error (WarningsAsErrors in .clang-tidy): the stage fails on any.
# Checked: the libraries, the apps and the fuzz harnesses (fuzzy/, robot/, apps/, tests/fuzz/), and
# through HeaderFilterRegex their public headers. The Catch2 tests and the benchmarks are not: their
# macros expand to code clang-tidy flags (bugprone-macro-parentheses and the like), and they would
# double the stage's time. Nor are the Python bindings (python/src/, in compile_commands.json but
# not matched below): they are glue written in pybind11's idioms (lambdas with the signatures its
# API documents, e.g. exception translators taking std::exception_ptr by value, which
# performance-unnecessary-value-param flags), and the engine code they call is checked here.
# Usage: scripts/tidy.sh [BUILD_DIR]
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
build="${1:-$root/build}"
cmake -S "$root" -B "$build" -DCMAKE_EXPORT_COMPILE_COMMANDS=ON >/dev/null
tidy="$(command -v clang-tidy-14 || command -v clang-tidy)"
files="^$root/(fuzzy|robot|apps|tests/fuzz)/.*\\.cpp\$"
log="$build/clang-tidy.log"
mapfile -t sources < <(grep -oP '"file": "\K[^"]+' "$build/compile_commands.json" | grep -P "$files" | sort -u)
# Two files at a time; GCC-only warning flags of the build are unknown to clang: not a finding.
rc=0
printf '%s\0' "${sources[@]}" |
  xargs -0 -n 1 -P 2 "$tidy" -p "$build" --quiet --use-color=false -extra-arg=-Wno-unknown-warning-option \
    >"$log" 2>&1 || rc=$?
findings="$(grep -cE ': (warning|error): ' "$log" || true)"
echo "tidy: ${#sources[@]} translation units, $findings findings (log: $log)"
if [ "$rc" != 0 ] || [ "$findings" != 0 ]; then
  grep -E -A3 ': (warning|error): ' "$log" || tail -40 "$log"
  exit 1
fi
