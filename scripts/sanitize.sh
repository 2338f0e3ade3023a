#!/usr/bin/env bash
# The sanitized suite (docs/reliability.md): the whole test suite built with g++ under
# AddressSanitizer + UndefinedBehaviorSanitizer (any report fails the test that triggered it),
# then run by ctest. The benchmarks are left out, and so are the consumer: tests and
# docs:shell_blocks, which link the library into separate, unsanitized programs, and the Python module
# (-DFUZZYTRACK_BUILD_PYTHON=OFF: a sanitized extension module only loads into a python3 started
# with the ASan runtime preloaded). Warnings are not errors here:
# the normal build checks them, and GCC warns falsely under -fsanitize (-Wmaybe-uninitialized in
# libstdc++'s <regex>, which Catch2 includes).
# -g1 (line tables only): the reports keep file:line, and the build is faster than with -g (the
# CI budget).
# Usage: scripts/sanitize.sh [BUILD_DIR]
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
build="${1:-$root/build-asan}"
flags="-fsanitize=address,undefined -fno-sanitize-recover=all -fno-omit-frame-pointer"
cmake -S "$root" -B "$build" -DCMAKE_BUILD_TYPE=RelWithDebInfo "-DCMAKE_CXX_FLAGS_RELWITHDEBINFO=-O1 -g1" \
  "-DCMAKE_CXX_FLAGS=$flags" "-DCMAKE_EXE_LINKER_FLAGS=-fsanitize=address,undefined" \
  -DFUZZYTRACK_WERROR=OFF -DFUZZYTRACK_BUILD_BENCH=OFF -DFUZZYTRACK_BUILD_PYTHON=OFF >/dev/null
cmake --build "$build" -j2
cd "$build"
export ASAN_OPTIONS=detect_leaks=1:abort_on_error=1:strict_string_checks=1:detect_stack_use_after_return=1
export UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1
# The codegen tests' generated C is compiled without sanitizers; what runs sanitized is the
# generator and the engine they compare with, whose coverage does not grow with the points: 300
# per engine (the suite stage runs the full counts, docs/codegen.md).
export FUZZYTRACK_CODEGEN_POINTS=300
ctest --output-on-failure -j2 -E '^(consumer|docs):'
