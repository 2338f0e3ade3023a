#!/usr/bin/env bash
# The whole test suite: set up, build with warnings as errors, run ctest; then the reliability
# stages of docs/reliability.md: clang-tidy, the suite under ASan+UBSan, and the fuzz harnesses
# (FUZZ_SECONDS each, default 25). STAGES selects some of them (default: all four):
#   STAGES="suite tidy" bash scripts/test.sh
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
stages="${STAGES:-suite tidy sanitize fuzz}"
start=$SECONDS
failed=()
summary=()
stage() {  # name command...; a failed stage is reported at the end, the later stages still run
  local name="$1" t=$SECONDS rc=0
  shift
  case " $stages " in *" $name "*) ;; *) summary+=("$name: skipped (STAGES)"); return 0 ;; esac
  echo "test: ==== stage $name"
  "$@" || rc=$?
  if ((rc)); then
    failed+=("$name")
    summary+=("$name: FAILED (exit $rc) in $((SECONDS - t)) s")
  else
    summary+=("$name: passed in $((SECONDS - t)) s")
  fi
  echo "test: ==== stage ${summary[-1]}"
}
suite() {
  # peers.sh: the peers' example files read by tests/conformance (their tests skip if absent)
  "$root/scripts/peers.sh" &&
    "$root/scripts/setup.sh" "$root/build" -DFUZZYTRACK_WERROR=ON -DCMAKE_EXPORT_COMPILE_COMMANDS=ON &&
    (cd "$root/build" && ctest --output-on-failure -j"$(nproc)")
}
stage suite suite
stage tidy "$root/scripts/tidy.sh" "$root/build"
stage sanitize "$root/scripts/sanitize.sh" "$root/build-asan"
stage fuzz "$root/scripts/fuzz.sh" "$root/build-fuzz"
printf 'test: %s\n' "${summary[@]}"
if ((${#failed[@]})); then
  echo "test: FAILED stages: ${failed[*]} ($((SECONDS - start)) s in all)"
  exit 1
fi
echo "test: all stages passed in $((SECONDS - start)) s"
