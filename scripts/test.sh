#!/usr/bin/env bash
# The whole test suite: set up, build with warnings as errors, run ctest; then the reliability
# stages of docs/reliability.md: clang-tidy, the suite under ASan+UBSan, and the fuzz harnesses
# (FUZZ_SECONDS each, default 60). STAGES selects some of them (default: all four):
#   STAGES="suite tidy" bash scripts/test.sh
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
stages="${STAGES:-suite tidy sanitize fuzz}"
start=$SECONDS
stage() {  # name command...
  local name="$1" t=$SECONDS
  shift
  case " $stages " in *" $name "*) ;; *) echo "test: stage $name skipped (STAGES)"; return 0 ;; esac
  echo "test: ==== stage $name"
  "$@"
  echo "test: ==== stage $name passed in $((SECONDS - t)) s"
}
suite() {
  "$root/scripts/setup.sh" "$root/build" -DFUZZYTRACK_WERROR=ON -DCMAKE_EXPORT_COMPILE_COMMANDS=ON
  (cd "$root/build" && ctest --output-on-failure -j"$(nproc)")
}
stage suite suite
stage tidy "$root/scripts/tidy.sh" "$root/build"
stage sanitize "$root/scripts/sanitize.sh" "$root/build-asan"
stage fuzz "$root/scripts/fuzz.sh" "$root/build-fuzz"
echo "test: all stages passed in $((SECONDS - start)) s"
