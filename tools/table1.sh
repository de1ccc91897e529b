#!/usr/bin/env bash
# The paper's Table I on our five sequences (docs/table1.md): installs what is missing, builds,
# simulates the five paper scenarios (a dataset already written under OUTPUT is reused), runs
# mode multi on all five and mode classic on I-IV (the paper's "traditional" rows), evaluates
# every run and prints the table with the paper's figures beside ours.
# Usage: tools/table1.sh [OUTPUT]   (default: out/table1)
# Writes OUTPUT/<seq>/{dataset,multi,classic,multi.json,classic.json}, OUTPUT/table1.md and
# OUTPUT/table1.json.
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
output=${1:-$root/out/table1}
mmvo="$root/build/tools/mmvo/mmvo"
bash "$root/tools/setup.sh"
bash "$root/tools/build.sh" mmvo
mkdir -p "$output"
evals=()
for seq in seq1_l_shaped_static seq2_s_shaped_static seq3_l_shaped_one_box \
           seq4_s_shaped_one_box seq5_forward_back_two_boxes; do
  dir="$output/$seq"
  mkdir -p "$dir"  # mmvo simulate writes into an existing folder only
  if [ ! -f "$dir/dataset/meta.json" ]; then
    "$mmvo" simulate "$root/scenarios/paper/$seq.yaml" -o "$dir/dataset"
  fi
  modes="classic multi"
  [ "$seq" = seq5_forward_back_two_boxes ] && modes="multi"  # the paper has no classic row
  for mode in $modes; do
    "$mmvo" run "$dir/dataset" -o "$dir/$mode" --mode "$mode"
    "$mmvo" eval "$dir/dataset" "$dir/$mode" --json "$dir/$mode.json" > /dev/null
    evals+=("$dir/$mode.json")
  done
done
echo
"$mmvo" eval --paper "${evals[@]}" --markdown "$output/table1.md" --json "$output/table1.json"
echo "ours (paper's figure); wrote $output/table1.md and $output/table1.json"
