#!/usr/bin/env bash
# The pipeline's cost against the number of movers in view (docs/performance.md): simulates the
# four stress scenarios (a dataset already written under OUTPUT is reused), runs mode multi on
# each and evaluates it (robot accuracy, movers in view per frame), then benchmarks each on one
# thread and fits ms per frame against movers in view (tools/movers_cost.py).
# Usage: tools/movers_cost.sh [OUTPUT]   (default: out/movers_cost)
# Writes OUTPUT/<scenario>/{dataset,multi,eval.json,bench.json} and OUTPUT/movers_cost.svg.
# Takes about 25 minutes on the project's 2-core machine (most of it simulating).
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
output=${1:-$root/out/movers_cost}
mmvo="$root/build/tools/mmvo/mmvo"
bash "$root/tools/setup.sh"
bash "$root/tools/build.sh" mmvo
mkdir -p "$output"
pairs=()
for scenario in traffic_10 traffic_20 traffic_50 physics_boxes; do
  dir="$output/$scenario"
  mkdir -p "$dir"  # mmvo simulate writes into an existing folder only
  if [ ! -f "$dir/dataset/meta.json" ]; then
    "$mmvo" simulate "$root/scenarios/stress/$scenario.yaml" -o "$dir/dataset"
  fi
  "$mmvo" run "$dir/dataset" -o "$dir/multi"
  "$mmvo" eval "$dir/dataset" "$dir/multi" --json "$dir/eval.json"
  pairs+=("$scenario=$dir/bench.json,$dir/eval.json")
done
# The benchmarks last, one after the other, so that each has a core to itself.
for scenario in traffic_10 traffic_20 traffic_50 physics_boxes; do
  "$mmvo" bench run "$output/$scenario/dataset" --frames 100000 \
    --json "$output/$scenario/bench.json"
done
python3 "$root/tools/movers_cost.py" --svg "$output/movers_cost.svg" "${pairs[@]}"
