#!/usr/bin/env bash
# The test command (README, .ci/run): installs what is missing, builds, runs the test suite.
# Default: the unit tests and the gates (ctest labels unit, gate). Pass ctest arguments to
# choose others, e.g. `tools/test.sh -L paper` for the full paper sequences.
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
bash "$root/tools/setup.sh"
bash "$root/tools/build.sh"
if [ $# -eq 0 ]; then
  set -- -L 'unit|gate'
fi
ctest --test-dir "$root/build" --output-on-failure -j2 "$@"
