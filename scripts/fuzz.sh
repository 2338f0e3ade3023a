#!/usr/bin/env bash
# The fuzzing stage (docs/reliability.md): builds the libFuzzer harnesses of tests/fuzz with clang
# (-fsanitize=fuzzer,address,undefined), runs each for its share of the time, prints per harness
# the executions and the crashes, and fails if any harness found a crash (its input is then in
# BUILD_DIR/crashes/NAME/; once fixed, move it to tests/data/fuzz-regressions/NAME/).
# Usage: scripts/fuzz.sh [BUILD_DIR] [HARNESS...]
#   FUZZ_SECONDS=25  the mean seconds per harness: each harness runs weight(NAME) * FUZZ_SECONDS / 25
#                    seconds (the weights below; 250 s of fuzzing for the ten at the default)
#   FUZZ_JOBS=2  harnesses run at once (longest first)
#   FUZZ_MAX_LEN=2048  the largest input tried [bytes] (small inputs mutate faster)
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
build="${1:-$root/build-fuzz}"
shift || true
seconds="${FUZZ_SECONDS:-25}"  # 10 harnesses, 2 at a time: about 2 min of the 30-min CI budget

# Seconds per harness at FUZZ_SECONDS=25, so that each parser reaches 10^5 executions with a 20 %
# margin at the rates of the last fresh-clone run (docs/reliability.md, "Measured": scenario 3 300/s
# ... csv 10 900/s) and `evaluate` gets the rest. They sum to 250 (25 s each on average).
weight() {
  case "$1" in
    rules) echo 15 ;;
    description_ini) echo 30 ;;
    description_json) echo 17 ;;
    description_xml) echo 23 ;;
    csv) echo 12 ;;
    evaluate) echo 41 ;;
    fll) echo 29 ;;
    fis) echo 18 ;;
    fcl) echo 27 ;;
    scenario) echo 38 ;;
    *) echo 25 ;;
  esac
}
seconds_of() {  # the seconds of harness $1 at FUZZ_SECONDS
  local s=$(($(weight "$1") * seconds / 25))
  echo $((s > 0 ? s : 1))
}
jobs="${FUZZ_JOBS:-2}"
max_len="${FUZZ_MAX_LEN:-2048}"

CC=clang CXX=clang++ cmake -S "$root" -B "$build" -DCMAKE_BUILD_TYPE=RelWithDebInfo \
  "-DCMAKE_CXX_FLAGS_RELWITHDEBINFO=-O1 -g -fno-omit-frame-pointer" \
  "-DCMAKE_CXX_FLAGS=-fsanitize=fuzzer-no-link,address,undefined -fno-sanitize-recover=undefined" \
  "-DCMAKE_EXE_LINKER_FLAGS=-fsanitize=address,undefined" \
  -DFUZZYTRACK_FUZZ=ON -DFUZZYTRACK_BUILD_TESTS=OFF -DFUZZYTRACK_BUILD_APPS=OFF \
  -DFUZZYTRACK_BUILD_BENCH=OFF -DFUZZYTRACK_BUILD_PYTHON=OFF -DFUZZYTRACK_INSTALL=OFF >/dev/null
manifest="$build/tests/fuzz/fuzzers.txt"
names=()
while IFS=$'\t' read -r name _; do names+=("$name"); done <"$manifest"
if (($#)); then names=("$@"); fi
# longest first: the two job slots then finish at about the same time
mapfile -t names < <(for n in "${names[@]}"; do echo "$(seconds_of "$n") $n"; done | sort -k1,1nr -k2 | cut -d' ' -f2)
targets=()
for n in "${names[@]}"; do targets+=("fuzz_$n"); done
cmake --build "$build" -j2 --target "${targets[@]}"

run_one() {  # name binary dict seeds regressions
  local name="$1" bin="$2" dict="$3" seeds="$4" regressions="$5"
  local corpus="$build/corpus/$name" crashes="$build/crashes/$name/" log="$build/logs/$name.log"
  mkdir -p "$corpus" "$crashes" "$(dirname "$log")"
  # -entropic_scale_per_exec_time=1: a corpus entry's share of the mutations falls with its run
  # time, so that the few slow inputs (an evaluate engine whose adaptive integration runs to its
  # bisection budget: up to 0.2 s each natively) do not take most of the run: evaluate 4.4x the
  # executions and 1.4x the corpus in the same 41 s (docs/reliability.md, "Throughput of the
  # evaluate harness").
  local args=(-max_total_time="$(seconds_of "$name")" -print_final_stats=1 -timeout=10 -rss_limit_mb=2048
              -max_len="$max_len" -entropic_scale_per_exec_time=1 -artifact_prefix="$crashes")
  [ -f "$dict" ] && args+=(-dict="$dict")
  local rc=0
  # ASAN's leak checker is on: a leak is a crash too. The corpus directory collects new inputs.
  # malloc_context_size=0: no stack unwinding on each allocation (1.7x the executions of the
  # allocation-heavy parsers); a found input is replayed with full reports by the sanitized suite.
  ASAN_OPTIONS=malloc_context_size=0 UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1 "$bin" "${args[@]}" "$corpus" "$seeds" "$regressions" \
    >"$log" 2>&1 || rc=$?
  echo "$rc" >"$log.rc"
}

start=$SECONDS
running=0
for name in "${names[@]}"; do
  line="$(grep -P "^$name\t" "$manifest")"
  IFS=$'\t' read -r _ bin dict seeds regressions <<<"$line"
  rm -rf "$build/crashes/$name"
  run_one "$name" "$bin" "$dict" "$seeds" "$regressions" &
  running=$((running + 1))
  if ((running >= jobs)); then
    wait -n
    running=$((running - 1))
  fi
done
wait

failed=0
printf '%-18s %8s %12s %10s %8s %8s %s\n' harness seconds executions exec/s corpus crashes result
for name in "${names[@]}"; do
  log="$build/logs/$name.log"
  rc="$(cat "$log.rc")"
  execs="$(grep -oP 'stat::number_of_executed_units:\s*\K[0-9]+' "$log" | tail -1 || true)"
  rate="$(grep -oP 'stat::average_exec_per_sec:\s*\K[0-9]+' "$log" | tail -1 || true)"
  corpus="$(find "$build/corpus/$name" -type f | wc -l)"
  crashes="$(find "$build/crashes/$name" -type f | wc -l)"
  result=ok
  if [ "$rc" != 0 ] || [ "$crashes" != 0 ]; then
    result="FAILED (exit $rc; log $log)"
    failed=1
    [ "$crashes" = 0 ] && crashes=1
  fi
  printf '%-18s %8s %12s %10s %8s %8s %s\n' "$name" "$(seconds_of "$name")" "${execs:-?}" "${rate:-?}" "$corpus" \
    "$crashes" "$result"
done
total=0
for name in "${names[@]}"; do total=$((total + $(seconds_of "$name"))); done
echo "fuzz: ${#names[@]} harnesses, ${total} s of fuzzing (FUZZ_SECONDS=${seconds}), $((SECONDS - start)) s in all"
if ((failed)); then
  for name in "${names[@]}"; do
    if [ "$(cat "$build/logs/$name.log.rc")" != 0 ]; then
      echo "---- $name: the end of its log" >&2
      tail -40 "$build/logs/$name.log" >&2
      ls -l "$build/crashes/$name" >&2 || true
    fi
  done
  exit 1
fi
