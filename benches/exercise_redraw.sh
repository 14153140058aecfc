#!/bin/bash
# How long after a save the exercise window draws the new version (the window prints
# "drawn: N ms after the save"): exercise 4 at 1280 × 720 under Xvfb, the file saved RUNS
# times, alternating a wrong version and the right one. Usage: benches/exercise_redraw.sh [RUNS]
set -eu
BIN=${BIN:-${CARGO_TARGET_DIR:-target}/release/phong-lab}
RUNS=${1:-6}
dir=$(mktemp -d)
export XDG_RUNTIME_DIR=${XDG_RUNTIME_DIR:-$dir}
Xvfb :93 -screen 0 1280x720x24 -nolisten tcp >/dev/null 2>&1 &
xvfb=$!
sleep 1
cp tests/exercises/mistakes/04-light-reversed.wgsl "$dir/04-distance.wgsl"
DISPLAY=:93 "$BIN" exercise 4 "$dir/04-distance.wgsl" --lang en >"$dir/out.txt" 2>/dev/null &
app=$!
sleep 20
for i in $(seq "$RUNS"); do
    if [ $((i % 2)) = 1 ]; then src=tests/exercises/04-distance.wgsl; else src=tests/exercises/mistakes/04-no-ks.wgsl; fi
    cp "$src" "$dir/04-distance.wgsl"
    sleep 8
done
kill $app $xvfb 2>/dev/null || true
grep '^drawn:' "$dir/out.txt" | tail -n "$RUNS"
rm -rf "$dir"
