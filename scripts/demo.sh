#!/usr/bin/env bash
# The main job: set up, build, and run the tracking demo on its default scenario.
# Extra arguments go to `track` (e.g. --out out/).
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
"$root/scripts/setup.sh" "$root/build" >&2
exec "$root/build/apps/track" "$@"
