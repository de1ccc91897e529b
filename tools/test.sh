#!/usr/bin/env bash
# The test command (README, .ci/run): installs what is missing, builds, runs the test suite.
# Default: the unit tests and the gates (ctest labels unit, gate). Pass ctest arguments to
# choose others, e.g. `tools/test.sh -L paper` for the full paper sequences.
# --sanitize[=LIST] first: the same in a build instrumented with LIST (default
# address,undefined; or thread) under build-sanitize-<LIST>/; any sanitizer report fails the
# test that made it. E.g. `tools/test.sh --sanitize=thread -R 'render|dataset'`.
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
sanitize=""
case "${1:-}" in
  --sanitize) sanitize=address,undefined; shift ;;
  --sanitize=*) sanitize=${1#--sanitize=}; shift ;;
esac
bash "$root/tools/setup.sh"
if [ $# -eq 0 ]; then
  set -- -L 'unit|gate'
  # qemu-user (the renderer's baseline-CPU tests) cannot host a sanitizer's shadow memory.
  [ -n "$sanitize" ] && set -- "$@" -E '_baseline_cpu_test$'
fi
if [ -z "$sanitize" ]; then
  bash "$root/tools/build.sh"
  build="$root/build"
else
  case "$sanitize" in
    address,undefined | address | undefined | thread) ;;
    *) echo "test.sh: --sanitize takes address,undefined, address, undefined or thread" >&2; exit 2 ;;
  esac
  build="$root/build-sanitize-${sanitize//,/-}"
  mkdir -p "$build"
  cmake -S "$root" -B "$build" -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo \
    -DMMVO_SANITIZE="$sanitize" > "$build/configure.log" 2>&1 ||
    { cat "$build/configure.log"; exit 1; }
  ninja -C "$build"
  # Reports abort the process (a failed test) and name the source line.
  export ASAN_OPTIONS=${ASAN_OPTIONS:-detect_leaks=1:abort_on_error=1:strict_string_checks=1}
  export UBSAN_OPTIONS=${UBSAN_OPTIONS:-print_stacktrace=1:halt_on_error=1}
  export TSAN_OPTIONS=${TSAN_OPTIONS:-halt_on_error=1:second_deadlock_stack=1}
  # Leaks inside Debian's libraries (OSMesa) are theirs, not ours.
  export LSAN_OPTIONS=${LSAN_OPTIONS:-suppressions=$root/tests/sanitizers/lsan.supp}
fi
ctest --test-dir "$build" --output-on-failure -j2 "$@"
