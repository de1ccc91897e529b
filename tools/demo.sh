#!/usr/bin/env bash
# The main job (README): installs what is missing, builds, simulates a paper scenario, runs the
# multi-motion visual odometry on it and prints the Table-I style evaluation, then the classic
# single-motion VO on the same dataset beside it (what the method is for).
# Usage: tools/demo.sh [SCENARIO] [OUTPUT]
# (default: paper sequence III, the L-shaped corridor with one box walking ahead of the robot).
# OUTPUT/dataset is the simulated folder; OUTPUT/estimate and OUTPUT/estimate_classic the two
# runs; OUTPUT/eval.json, OUTPUT/eval_classic.json and OUTPUT/report/index.html the evaluation.
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
scenario=${1:-$root/scenarios/paper/seq3_l_shaped_one_box.yaml}
output=${2:-$root/out/$(basename "$scenario" .yaml)}
mmvo="$root/build/tools/mmvo/mmvo"
bash "$root/tools/setup.sh"
bash "$root/tools/build.sh" mmvo
mkdir -p "$output"
"$mmvo" simulate "$scenario" -o "$output/dataset"
"$mmvo" run "$output/dataset" -o "$output/estimate" --mode multi
"$mmvo" run "$output/dataset" -o "$output/estimate_classic" --mode classic
echo
echo "== multi-motion VO (mode multi): the robot's odometry on the static label only =="
"$mmvo" eval "$output/dataset" "$output/estimate" --json "$output/eval.json" \
  --report "$output/report"
echo
echo "== classic VO (mode classic), same dataset: one motion for the whole image =="
"$mmvo" eval "$output/dataset" "$output/estimate_classic" --json "$output/eval_classic.json"
