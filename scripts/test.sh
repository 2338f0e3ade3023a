#!/usr/bin/env bash
# The whole test suite: set up, build with warnings as errors, run ctest.
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
"$root/scripts/setup.sh" "$root/build" -DFUZZYTRACK_WERROR=ON
"$root/scripts/peers.sh"   # the peers' example files read by tests/conformance (skipped if absent)
cd "$root/build"
ctest --output-on-failure -j"$(nproc)"
