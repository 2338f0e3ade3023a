#!/usr/bin/env bash
# The code generator's full matrix, outside ctest (docs/codegen.md, "Embedded targets"): every
# engine among rules/, tests/data/ and the installed peers' examples x scalar type x compiler (gcc,
# clang) x ARM target (Cortex-M4F; Cortex-M0 for q15, q31): generated, compiled with the strict
# flags, sized (.text/.rodata/.data, worst-case stack) and run on the host against `fuzzy eval`.
# Needs a build with the fuzzy CLI (scripts/setup.sh), gcc-arm-none-eabi + libnewlib-arm-none-eabi
# for the ARM columns (left empty without them) and the peers (scripts/peers.sh) for their rows.
# Usage: bash scripts/codegen-matrix.sh BUILD_DIR [--md FILE] [--csv FILE] [--points N] [--jobs N]
#        [--only REGEX]      (exit 1 when a row fails: a warning, a run or a bound)
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
(($#)) || { sed -n '2,9p' "${BASH_SOURCE[0]}" >&2; exit 2; }
exec /usr/bin/python3 "$root/scripts/codegen_matrix.py" --root "$root" "$@"
