#!/bin/bash
# The grader's time with the repair search (labs.md §13) beside the grader before it, in one run:
# BEFORE and AFTER are two `phong-lab` binaries (build the earlier commit and copy its binary).
# Usage: benches/repair_time.sh BEFORE AFTER
# Prints one line a measurement: what, seconds before, seconds after, after ÷ before.
set -eu
BEFORE=$1
AFTER=$2
time_of() { local s e; s=$(date +%s.%N); "$@" >/dev/null 2>&1 || true; e=$(date +%s.%N); echo "$e - $s" | bc; }
row() {
  local name=$1; shift
  local before after
  before=$(time_of "$BEFORE" "$@")
  after=$(time_of "$AFTER" "$@")
  printf '%s\t%.1f\t%.1f\t%.2f\n' "$name" "$before" "$after" "$(echo "$after / $before" | bc -l)"
}
row "render one 128x128 probe (the floor)" render --scene probe --width 128 --height 128 --out /tmp/repair-time-probe.png
row "check one wrong file (04-no-ks, a verified repair)" check tests/exercises/mistakes/04-no-ks.wgsl
row "check the seven reference solutions (all pass)" check tests/exercises
row "check 28 usual mistakes (all fail)" check tests/exercises/mistakes
row "check a class of 74 files (heldout-2: 54 fail)" check tests/exercises/heldout-2
