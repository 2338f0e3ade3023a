#!/usr/bin/env bash
# Installs the Debian packages the build needs (only those missing), configures and builds.
# Usage: scripts/setup.sh [BUILD_DIR] [extra cmake args...]   (run as root on Debian 12)
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
build="${1:-$root/build}"
shift || true

# libnlopt-cxx-dev: the tuner's optimisers (tune); libopenmpi-dev + openmpi-bin: ensemble_mpi and mpirun.
# clang, libclang-rt-14-dev (libFuzzer and clang's sanitizer runtimes) and clang-tidy: the fuzz and
# clang-tidy stages of scripts/test.sh (docs/reliability.md). pkgconf: the test of the installed
# fuzzytrack.pc. python3: the test that runs the README's and docs/cli.md's shell blocks.
# python3-dev, python3-numpy, pybind11-dev: the Python module fuzzytrack (python/, docs/python.md;
# the headers it compiles against, NumPy's arrays, the binding generator); python3-pytest: its tests.
packages=(cmake g++ make libeigen3-dev libboost-dev catch2 libcli11-dev nlohmann-json3-dev
          gnuplot-nox python3 libbenchmark-dev libfuzzylite-dev fuzzylite libnlopt-cxx-dev libopenmpi-dev openmpi-bin
          clang libclang-rt-14-dev clang-tidy pkgconf
          python3-dev python3-numpy pybind11-dev python3-pytest)
missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if ((${#missing[@]})); then
  echo "setup: installing ${missing[*]}" >&2
  if [ "$(id -u)" -ne 0 ]; then
    echo "setup: missing packages and not root; install them: apt-get install ${missing[*]}" >&2
    exit 1
  fi
  export DEBIAN_FRONTEND=noninteractive
  apt-get update -qq
  apt-get install -y -qq --no-install-recommends "${missing[@]}" >/dev/null
fi

cmake -S "$root" -B "$build" -DCMAKE_BUILD_TYPE=Release "$@" >/dev/null
cmake --build "$build" -j"$(nproc)"
