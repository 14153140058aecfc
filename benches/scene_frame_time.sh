#!/usr/bin/env bash
# The lab scenes at the window's size, as the window draws them (`phong-lab bench --scene`):
# median frame time at render scale 1 against the scale the window picks on a software
# renderer (SCALE, default 0.375), alternating in one run, ROUNDS benches of FRAMES frames each;
# and the floor, the same scene 16 × 9 (what no render scale goes below: the frame's work that
# is not per pixel). Prints a Markdown table.
#
#     benches/scene_frame_time.sh                    (1280 × 720, ROUNDS=3 FRAMES=30)
set -euo pipefail
cd "$(dirname "$0")/.."
rounds="${ROUNDS:-3}"
frames="${FRAMES:-30}"
scale="${SCALE:-0.375}"
width="${WIDTH:-1280}"
height="${HEIGHT:-720}"
export CARGO_TARGET_DIR="${CARGO_TARGET_DIR:-target}"
cargo build --release --quiet --bin phong-lab
bin="$CARGO_TARGET_DIR/release/phong-lab"
median() { sort -n | awk '{a[NR]=$1} END {print a[int((NR+1)/2)]}'; }
bench() { "$bin" bench --frames "$frames" "$@" | sed 's/.*"median_frame_ms":\([0-9.]*\).*/\1/'; }
echo "| scene | scale 1 (ms) | scale $scale (ms) | ratio | floor, 16 × 9 (ms) |"
echo "| --- | --- | --- | --- | --- |"
for scene in solar crane snow texture winter exercise; do
  full=()
  scaled=()
  for _ in $(seq 1 "$rounds"); do
    full+=("$(bench --scene "$scene" --width "$width" --height "$height")")
    scaled+=("$(bench --scene "$scene" --width "$width" --height "$height" --render-scale "$scale")")
  done
  floor=$(bench --scene "$scene" --width 16 --height 9)
  f=$(printf '%s\n' "${full[@]}" | median)
  s=$(printf '%s\n' "${scaled[@]}" | median)
  echo "| $scene | $(printf %.1f "$f") | $(printf %.1f "$s") | $(awk "BEGIN {printf \"%.2f\", $s / $f}") | $(printf %.1f "$floor") |"
done
