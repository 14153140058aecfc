#!/usr/bin/env bash
# What recording a play costs (F8 in the window; `phong-lab bench --record`): the crane scene as
# the window draws it, median frame time recording — with a key going down or up every frame
# for the recorder to write, more input than any person gives — against not recording,
# alternating in one run, ROUNDS benches of FRAMES frames each at WIDTH × HEIGHT; then the
# memory a recording of MINUTES minutes (60 frames a second) takes, drawn at 16 × 9.
#
#     benches/record_cost.sh          (640 × 360, ROUNDS=5 FRAMES=120 MINUTES=10)
set -euo pipefail
cd "$(dirname "$0")/.."
rounds="${ROUNDS:-5}"
frames="${FRAMES:-120}"
width="${WIDTH:-640}"
height="${HEIGHT:-360}"
minutes="${MINUTES:-10}"
# shellcheck source=benches/frame_time_common.sh
. benches/frame_time_common.sh
size=(--width "$width" --height "$height")
off=()
on=()
for _ in $(seq 1 "$rounds"); do
  off+=("$(median_ms --scene crane "${size[@]}")")
  on+=("$(median_ms --scene crane "${size[@]}" --record)")
done
o=$(printf '%s\n' "${off[@]}" | median)
r=$(printf '%s\n' "${on[@]}" | median)
echo "| crane, $width × $height | not recording (ms) | recording (ms) | ÷ not recording |"
echo "| --- | --- | --- | --- |"
echo "| median of $rounds × $frames frames | $(printf %.2f "$o") | $(printf %.2f "$r") | $(ratio "$o" "$r") |"
echo
long=$((minutes * 3600))
growth() { sed 's/.*"rss_growth_kib":\(-\{0,1\}[0-9]*\).*/\1/'; }
line=$("$bin" bench --scene crane --width 16 --height 9 --record --frames "$long")
steps=$(echo "$line" | sed 's/.*"steps":\([0-9]*\).*/\1/')
recording=$(echo "$line" | growth)
plain=$("$bin" bench --scene crane --width 16 --height 9 --frames "$long" | growth)
echo "$minutes minutes ($long frames) at 16 × 9: resident memory grew by $plain KiB not recording," \
  "by $recording KiB recording ($steps steps written)."
