#!/usr/bin/env bash
# Fault test (ctest label fault): `mmvo simulate` and `mmvo run` killed with SIGKILL at random
# moments (seeded) never leave an incomplete folder under the final name, and the next run on
# the same output removes the partial folders the killed ones left.
# Usage: kill_writers.sh MMVO SCENARIO WORK [KILLS]
set -euo pipefail
mmvo=$1 scenario=$2 work=$3 kills=${4:-8}
frames=12
RANDOM=20261225  # the kill moments are the same on every run
rm -rf "$work"
mkdir -p "$work"
fail() { echo "FAIL: $*" >&2; exit 1; }

complete_dataset() {  # a dataset of $frames frames
  [ -f "$1/meta.json" ] && [ "$(ls "$1/image_0" | wc -l)" -eq "$frames" ] &&
    [ "$(ls "$1/image_1" | wc -l)" -eq "$frames" ]
}
complete_estimate() {  # an estimate of $frames frames
  [ -f "$1/run.json" ] && [ -f "$1/cam0.tum" ] && [ "$(ls "$1/labels" | wc -l)" -eq "$frames" ]
}
stale() { find "$work" -maxdepth 1 -name ".$1.partial-*" | wc -l; }

# One full run of each first: how long they take bounds the kill moments.
start=$(date +%s%N)
"$mmvo" simulate "$scenario" --frames "$frames" -o "$work/data" > /dev/null 2>&1
simulate_ms=$(( ($(date +%s%N) - start) / 1000000 ))
start=$(date +%s%N)
"$mmvo" run "$work/data" --frames "$frames" -o "$work/est" > /dev/null 2>&1
run_ms=$(( ($(date +%s%N) - start) / 1000000 ))
complete_dataset "$work/data" || fail "the first simulate wrote an incomplete dataset"
complete_estimate "$work/est" || fail "the first run wrote an incomplete estimate"

injected=0 incomplete=0
for ((k = 0; k < kills; ++k)); do
  for tool in simulate run; do
    out="$work/${tool}_out" total_ms=$simulate_ms
    [ "$tool" = run ] && total_ms=$run_ms
    [ $((k % 2)) -eq 1 ] || rm -rf "$out"  # odd rounds: an older complete output is there
    delay_ms=$(( RANDOM % (total_ms + 1) ))
    if [ "$tool" = simulate ]; then
      "$mmvo" simulate "$scenario" --frames "$frames" -o "$out" > /dev/null 2>&1 &
    else
      "$mmvo" run "$work/data" --frames "$frames" -o "$out" > /dev/null 2>&1 &
    fi
    pid=$!
    sleep "$(printf '0.%03d' $((delay_ms % 1000)))"
    sleep $((delay_ms / 1000))
    kill -KILL "$pid" 2> /dev/null && injected=$((injected + 1))
    wait "$pid" 2> /dev/null || true
    if [ -e "$out" ]; then
      if [ "$tool" = simulate ]; then complete_dataset "$out" || incomplete=$((incomplete + 1))
      else complete_estimate "$out" || incomplete=$((incomplete + 1)); fi
    fi
  done
done
[ "$incomplete" -eq 0 ] || fail "$incomplete of $injected killed writers left an incomplete output"
# The next run on each output removes what the killed ones left, and completes.
"$mmvo" simulate "$scenario" --frames "$frames" -o "$work/simulate_out" > /dev/null 2>&1
"$mmvo" run "$work/data" --frames "$frames" -o "$work/run_out" > /dev/null 2>&1
complete_dataset "$work/simulate_out" || fail "simulate after the kills: incomplete"
complete_estimate "$work/run_out" || fail "run after the kills: incomplete"
for name in simulate_out run_out; do
  [ "$(stale "$name")" -eq 0 ] || fail "$(stale "$name") stale partial folder(s) of $name remain"
done
echo "kill_writers: $injected SIGKILLs injected (simulate ${simulate_ms} ms, run ${run_ms} ms" \
     "a full run), 0 incomplete outputs, 0 stale partial folders after the next runs"
