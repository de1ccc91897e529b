#!/usr/bin/env bash
# Fault test (ctest label fault): `mmvo run` on a damaged dataset exits 2 with a message naming
# the file (and the line, for text files), and writes nothing under the output name. Damage:
# a truncated PNG, a corrupt PNG, a missing frame, a time going backwards, a repeated time, a
# zero and a negative baseline.
# Usage: bad_datasets.sh MMVO SCENARIO WORK
set -euo pipefail
mmvo=$1 scenario=$2 work=$3
frames=6
fail() { echo "FAIL: $*" >&2; exit 1; }
rm -rf "$work"
mkdir -p "$work"
"$mmvo" simulate "$scenario" --frames "$frames" -o "$work/good" > /dev/null 2>&1

# damaged NAME EXPECTED_MESSAGE_REGEX COMMAND...: a copy of the dataset, damaged by COMMAND
# (run inside it), must make `mmvo run` exit 2 with a message matching the regex.
cases=0
damaged() {
  local name=$1 expected=$2
  shift 2
  rm -rf "$work/$name" "$work/$name.est"
  cp -r "$work/good" "$work/$name"
  (cd "$work/$name" && "$@")
  local status=0
  "$mmvo" run "$work/$name" -o "$work/$name.est" > "$work/$name.log" 2>&1 || status=$?
  [ "$status" -eq 2 ] || fail "$name: exit $status, expected 2: $(tail -n1 "$work/$name.log")"
  grep -Eq "$expected" "$work/$name.log" ||
    fail "$name: the message does not match '$expected': $(tail -n1 "$work/$name.log")"
  [ ! -e "$work/$name.est" ] || fail "$name: an estimate was written"
  cases=$((cases + 1))
}
damaged truncated_png 'image_0/000003.png' truncate -s 500 image_0/000003.png
damaged corrupt_png 'image_1/000002.png' \
  dd if=/dev/urandom of=image_1/000002.png bs=1 seek=200 count=300 conv=notrunc status=none
damaged missing_frame 'image_0/000004.png' rm image_0/000004.png
damaged time_backwards 'times.txt:4: time goes backwards' sed -i '4s/.*/0.0/' times.txt
damaged time_repeated 'times.txt:3: time repeats' sed -i '3s/.*/3.333333e-02/' times.txt
damaged zero_baseline 'calib.txt: P1.*baseline > 0' \
  sed -i 's/^\(P1: \([^ ]* \)\{3\}\)[^ ]*/\10.0/' calib.txt
damaged negative_baseline 'calib.txt: P1.*baseline > 0' \
  sed -i 's/^\(P1: \([^ ]* \)\{3\}\)-/\1/' calib.txt
echo "bad_datasets: $cases damaged datasets, each refused with exit 2 naming the file; no" \
     "estimate written"
