#!/usr/bin/env bash
# Configures and builds mmvo (Release) into build/ with every core. Usage: tools/build.sh [targets]
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
cmake -S "$root" -B "$root/build" -G Ninja -DCMAKE_BUILD_TYPE=Release > "$root/build.log" 2>&1 ||
  { cat "$root/build.log"; exit 1; }
ninja -C "$root/build" "$@"
