#!/usr/bin/env bash
# Installs the peer engines whose own example files the conformance tests read at test time
# (tests/conformance/): fuzzylite 6.0's examples (package fuzzylite) and Octave's
# fuzzy-logic-toolkit demos (package octave-fuzzy-logic-toolkit, which pulls in Octave); and the
# ARM tools of the code generator's tests (tests/codegen/embedded.cmake): a Linux ARM
# cross-compiler with its C library (gcc-arm-linux-gnueabihf, libc6-dev-armhf-cross) and the
# user-mode emulator that runs its programs (qemu-user-static).
# Not fatal: where they cannot be installed, those tests report "skipped: ..." instead of passing.
set -uo pipefail
packages=(fuzzylite octave-fuzzy-logic-toolkit gcc-arm-linux-gnueabihf libc6-dev-armhf-cross qemu-user-static)
missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
((${#missing[@]})) || exit 0
if [ "$(id -u)" -ne 0 ]; then
  echo "peers: not root, cannot install ${missing[*]}: their conformance tests will be skipped" >&2
  exit 0
fi
echo "peers: installing ${missing[*]}" >&2
export DEBIAN_FRONTEND=noninteractive
if ! { apt-get update -qq && apt-get install -y -qq --no-install-recommends "${missing[@]}" >/dev/null; }; then
  echo "peers: could not install ${missing[*]}: their conformance tests will be skipped" >&2
fi
exit 0
