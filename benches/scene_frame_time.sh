#!/usr/bin/env bash
# The lab scenes at the window's size, as the window draws them (`phong-lab bench --scene`):
# median frame time at render scale 1 against the automatic scale (the one the window picks for
# this size on this adapter, `--render-scale auto`) and against the smallest step, 0.25 (the
# most any render scale saves), alternating in one run, ROUNDS benches of FRAMES frames each;
# and the floor, the same scene 16 × 9 (the frame's work that is not per pixel). Prints a
# Markdown table.
#
#     benches/scene_frame_time.sh                    (1280 × 720, ROUNDS=3 FRAMES=30)
set -euo pipefail
cd "$(dirname "$0")/.."
rounds="${ROUNDS:-3}"
frames="${FRAMES:-30}"
width="${WIDTH:-1280}"
height="${HEIGHT:-720}"
# shellcheck source=benches/frame_time_common.sh
. benches/frame_time_common.sh
size=(--width "$width" --height "$height")
auto=$("$bin" bench --frames 1 --scene solar "${size[@]}" --render-scale auto \
  | sed 's/.*"render_scale":\([0-9.]*\).*/\1/')
echo "| scene | scale 1 (ms) | auto, $auto (ms) | ÷ scale 1 | 0.25 (ms) | ÷ scale 1 | floor, 16 × 9 (ms) |"
echo "| --- | --- | --- | --- | --- | --- | --- |"
for scene in solar crane snow texture winter exercise; do
  full=()
  scaled=()
  smallest=()
  for _ in $(seq 1 "$rounds"); do
    full+=("$(median_ms --scene "$scene" "${size[@]}")")
    scaled+=("$(median_ms --scene "$scene" "${size[@]}" --render-scale auto)")
    smallest+=("$(median_ms --scene "$scene" "${size[@]}" --render-scale 0.25)")
  done
  floor=$(median_ms --scene "$scene" --width 16 --height 9)
  f=$(printf '%s\n' "${full[@]}" | median)
  s=$(printf '%s\n' "${scaled[@]}" | median)
  q=$(printf '%s\n' "${smallest[@]}" | median)
  echo "| $scene | $(printf %.1f "$f") | $(printf %.1f "$s") | $(ratio "$f" "$s") | $(printf %.1f "$q") | $(ratio "$f" "$q") | $(printf %.1f "$floor") |"
done
