#!/usr/bin/env bash
# Fuzzes every reader of outside input with libFuzzer (tests/fuzz/): installs clang and
# libFuzzer, builds the targets with ASan and UBSan under build-fuzz/, then runs each for
# SECONDS (default 60) from its seed corpus (tests/fuzz/corpus/<target>/, copied into
# build-fuzz/corpus/<target>/, which keeps what the run found), the YAML targets with
# tests/fuzz/yaml.dict. Prints per target the executions per second, the coverage and the
# findings; a finding's input is saved under build-fuzz/artifacts/<target>/.
# Usage: tools/fuzz.sh [SECONDS] [TARGET...]   Exit status 1 when any target found anything.
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
seconds=${1:-60}
shift || true
if ! [[ "$seconds" =~ ^[0-9]+$ ]] || [ "$seconds" -lt 1 ]; then
  echo "fuzz.sh: SECONDS must be a positive whole number, got '$seconds'" >&2
  exit 2
fi
all=(tum kitti_poses times calib png8 png16 labels run_config correspondences scenario)
targets=("$@")
[ ${#targets[@]} -eq 0 ] && targets=("${all[@]}")
for t in "${targets[@]}"; do
  if [[ ! " ${all[*]} " =~ " $t " ]]; then
    echo "fuzz.sh: unknown target '$t' (targets: ${all[*]})" >&2
    exit 2
  fi
done
bash "$root/tools/setup.sh" --fuzz
build="$root/build-fuzz"
mkdir -p "$build"
CXX=clang++ cmake -S "$root" -B "$build" -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo \
  -DMMVO_FUZZ=ON > "$build/configure.log" 2>&1 || { cat "$build/configure.log"; exit 1; }
ninja -C "$build" "${targets[@]/#/fuzz_}"
# The targets write each input to a file: in memory where there is a tmpfs, in a folder of
# this run's that goes when it ends.
scratch_root=/tmp
[ -d /dev/shm ] && [ -w /dev/shm ] && scratch_root=/dev/shm
TMPDIR=$(mktemp -d "$scratch_root/mmvo-fuzz.XXXXXX")
export TMPDIR
trap 'rm -rf "$TMPDIR"' EXIT
export ASAN_OPTIONS=${ASAN_OPTIONS:-detect_leaks=1}
export UBSAN_OPTIONS=${UBSAN_OPTIONS:-print_stacktrace=1:halt_on_error=1}
found=0
printf '%-16s %10s %8s %8s %8s %s\n' target execs exec/s cov corpus findings
for t in "${targets[@]}"; do
  corpus="$build/corpus/$t" artifacts="$build/artifacts/$t/"
  mkdir -p "$corpus" "$artifacts"
  cp -n "$root/tests/fuzz/corpus/$t/"* "$corpus/" 2>/dev/null || true
  dict=()
  [[ "$t" = scenario || "$t" = run_config ]] && dict=(-dict="$root/tests/fuzz/yaml.dict")
  log="$build/fuzz_$t.log"
  status=0
  "$build/tests/fuzz/fuzz_$t" "$corpus" "${dict[@]}" -max_total_time="$seconds" -timeout=10 \
    -rss_limit_mb=2048 -artifact_prefix="$artifacts" -print_final_stats=1 > "$log" 2>&1 ||
    status=$?
  execs=$(grep -o 'stat::number_of_executed_units: *[0-9]*' "$log" | grep -o '[0-9]*$' || echo 0)
  rate=$(grep -o 'stat::average_exec_per_sec: *[0-9]*' "$log" | grep -o '[0-9]*$' || echo 0)
  cov=$(grep -o 'cov: [0-9]*' "$log" | tail -n1 | grep -o '[0-9]*' || echo 0)
  size=$(find "$corpus" -type f | wc -l)
  findings=$(find "$artifacts" -type f | wc -l)
  printf '%-16s %10s %8s %8s %8s %s\n' "$t" "$execs" "$rate" "$cov" "$size" "$findings"
  if [ "$status" -ne 0 ] || [ "$findings" -ne 0 ]; then
    found=1
    echo "fuzz.sh: $t: exit status $status, $findings finding(s) in $artifacts; log $log" >&2
    grep -m1 -A12 'ERROR\|SUMMARY\|threw' "$log" >&2 || true
  fi
done
exit $found
