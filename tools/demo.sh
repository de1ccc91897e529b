#!/usr/bin/env bash
# The main job (README): installs what is missing, builds, simulates a paper scenario and
# prints its summary. Usage: tools/demo.sh [SCENARIO] [OUTPUT]
# (default: paper sequence III, the L-shaped corridor with one box walking ahead of the robot).
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
scenario=${1:-$root/scenarios/paper/seq3_l_shaped_one_box.yaml}
output=${2:-$root/out/$(basename "$scenario" .yaml)}
bash "$root/tools/setup.sh"
bash "$root/tools/build.sh" mmvo
mkdir -p "$(dirname "$output")"
"$root/build/tools/mmvo/mmvo" simulate "$scenario" -o "$output"
echo "dataset: $output (images image_0/ image_1/, ground truth gt/, see docs/formats.md)"
