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
# shellcheck source=benches/frame_time_common.sh
. benches/frame_time_common.sh
echo "| scene | scale 1 (ms) | scale $scale (ms) | ratio | floor, 16 × 9 (ms) |"
echo "| --- | --- | --- | --- | --- |"
for scene in solar crane snow texture winter exercise; do
  full=()
  scaled=()
  for _ in $(seq 1 "$rounds"); do
    full+=("$(median_ms --scene "$scene" --width "$width" --height "$height")")
    scaled+=("$(median_ms --scene "$scene" --width "$width" --height "$height" --render-scale "$scale")")
  done
  floor=$(median_ms --scene "$scene" --width 16 --height 9)
  f=$(printf '%s\n' "${full[@]}" | median)
  s=$(printf '%s\n' "${scaled[@]}" | median)
  echo "| $scene | $(printf %.1f "$f") | $(printf %.1f "$s") | $(ratio "$f" "$s") | $(printf %.1f "$floor") |"
done
