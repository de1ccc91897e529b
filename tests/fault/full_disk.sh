#!/usr/bin/env bash
# Fault test (ctest label fault): writers on a full disk (a small tmpfs, mounted here; needs
# root and a tmpfs mount, else skipped with status 77) exit 1 naming the file that failed, leave nothing under
# the final name and no partial folder, and keep the previous output intact.
# Usage: full_disk.sh MMVO SCENARIO WORK
set -euo pipefail
mmvo=$1 scenario=$2 work=$3
if [ "$(id -u)" -ne 0 ]; then
  echo "full_disk: skipped (mounting a tmpfs needs root)"
  exit 77
fi
fail() { echo "FAIL: $*" >&2; exit 1; }
rm -rf "$work"
mkdir -p "$work/full"
if ! mount -t tmpfs -o size=1m tmpfs "$work/full"; then
  echo "full_disk: skipped (this machine does not let root mount a tmpfs)"
  exit 77
fi
trap 'umount "$work/full"' EXIT
faults=0

# 1. A dataset larger than the disk.
status=0
"$mmvo" simulate "$scenario" --frames 30 -o "$work/full/data" > "$work/simulate.log" 2>&1 ||
  status=$?
faults=$((faults + 1))
[ "$status" -eq 1 ] || fail "simulate on a full disk: exit $status, expected 1"
grep -q "error: $work/full/.data.partial-[0-9]*/.*" "$work/simulate.log" ||
  fail "simulate on a full disk: no message naming the file: $(tail -n1 "$work/simulate.log")"
[ ! -e "$work/full/data" ] || fail "simulate on a full disk left $work/full/data"

# 2. An estimate replacing a complete one, on a disk that fills up meanwhile.
"$mmvo" simulate "$scenario" --frames 12 -o "$work/data" > /dev/null 2>&1
"$mmvo" run "$work/data" --frames 12 -o "$work/full/est" > /dev/null 2>&1
before=$(cd "$work/full/est" && find . -type f -exec md5sum {} + | sort | md5sum)
free_kb=$(df -k --output=avail "$work/full" | tail -n1)
dd if=/dev/zero of="$work/full/filler" bs=1k count=$((free_kb - 8)) 2> /dev/null || true
status=0
"$mmvo" run "$work/data" --frames 12 -o "$work/full/est" > "$work/run.log" 2>&1 || status=$?
faults=$((faults + 1))
[ "$status" -eq 1 ] || fail "run on a full disk: exit $status, expected 1"
grep -q "error: $work/full/.est.partial-[0-9]*/" "$work/run.log" ||
  fail "run on a full disk: no message naming the file: $(tail -n1 "$work/run.log")"
after=$(cd "$work/full/est" && find . -type f -exec md5sum {} + | sort | md5sum)
[ "$before" = "$after" ] || fail "run on a full disk changed the previous estimate"
partial=$(find "$work/full" -maxdepth 1 -name '.*.partial-*' | wc -l)
[ "$partial" -eq 0 ] || fail "$partial partial folder(s) left on the full disk"
echo "full_disk: $faults writers on a full disk, each exit 1 naming the file; nothing under" \
     "the final name, no partial folder, the previous estimate intact"
