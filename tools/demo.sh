#!/usr/bin/env bash
# The main job (README): installs what is missing, builds, simulates a paper scenario, runs the
# visual odometry on it and prints the Table-I style evaluation.
# Usage: tools/demo.sh [SCENARIO] [OUTPUT]
# (default: paper sequence III, the L-shaped corridor with one box walking ahead of the robot).
# OUTPUT/dataset is the simulated folder, OUTPUT/estimate the run, OUTPUT/eval.json and
# OUTPUT/report/index.html the evaluation.
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
scenario=${1:-$root/scenarios/paper/seq3_l_shaped_one_box.yaml}
output=${2:-$root/out/$(basename "$scenario" .yaml)}
mmvo="$root/build/tools/mmvo/mmvo"
bash "$root/tools/setup.sh"
bash "$root/tools/build.sh" mmvo
mkdir -p "$output"
"$mmvo" simulate "$scenario" -o "$output/dataset"
# Only the classic mode exists so far (issue 4): one stereo VO for the whole image.
"$mmvo" run "$output/dataset" -o "$output/estimate" --mode classic
"$mmvo" eval "$output/dataset" "$output/estimate" --json "$output/eval.json" \
  --report "$output/report"
