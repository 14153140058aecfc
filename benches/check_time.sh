#!/bin/bash
# The grader's speed, beside what no check could beat here: a cold process that renders one
# probe image (GPU set-up, one pipeline, one frame). Usage: benches/check_time.sh [RUNS]
# Prints one line a measurement: what, seconds (the median of RUNS).
set -eu
BIN=${BIN:-${CARGO_TARGET_DIR:-target}/release/phong-lab}
RUNS=${1:-3}
tmp=$(mktemp -d)
median() { sort -n | awk '{a[NR]=$1} END {print a[int((NR+1)/2)]}'; }
time_of() { local s e; s=$(date +%s.%N); "$@" >/dev/null 2>&1 || true; e=$(date +%s.%N); echo "$e - $s" | bc; }
run() { local name=$1; shift; for _ in $(seq "$RUNS"); do time_of "$@"; done | median | sed "s/^/$name\t/"; }
run "render one 128x128 probe (cold process, the floor)" "$BIN" render --scene probe --width 128 --height 128 --out "$tmp/p.png"
run "check one file, exercise 4 (11 cases, 6 views each, the probes)" "$BIN" check tests/exercises/04-distance.wgsl
run "check one file, exercise 1 (11 cases, 6 views each, the probes)" "$BIN" check tests/exercises/01-ambient.wgsl
run "check the folder of seven" "$BIN" check tests/exercises
run "check a class of 74 files (heldout-2)" "$BIN" check tests/exercises/heldout-2
rm -rf "$tmp"
