#!/usr/bin/env bash
# Two builds of phong-lab side by side on the lab scenes at the window's size: BEFORE and AFTER
# are two `phong-lab` binaries (say a copy of the last commit's and this tree's), alternating in
# one run, ROUNDS benches of FRAMES frames each per cell; the median of the medians, at render
# scale 1 and at the automatic scale (SCALES="1 auto"; a build before `bench --render-scale auto`
# takes SCALES="1 0.375"). Prints a Markdown table.
#
#     benches/compare_builds.sh /tmp/phong-lab-before target/release/phong-lab
set -euo pipefail
before="$1"
after="$2"
rounds="${ROUNDS:-3}"
frames="${FRAMES:-30}"
size=(--width "${WIDTH:-1280}" --height "${HEIGHT:-720}")
median() { sort -n | awk '{a[NR]=$1} END {print a[int((NR+1)/2)]}'; }
median_ms() { "$@" | sed 's/.*"median_frame_ms":\([0-9.]*\).*/\1/'; }
echo "| scene | scale | before (ms) | after (ms) | after ÷ before |"
echo "| --- | --- | --- | --- | --- |"
for scene in solar crane snow texture winter exercise; do
  for scale in ${SCALES:-1 auto}; do
    a=()
    b=()
    for _ in $(seq 1 "$rounds"); do
      args=(bench --frames "$frames" --scene "$scene" "${size[@]}" --render-scale "$scale")
      a+=("$(median_ms "$before" "${args[@]}")")
      b+=("$(median_ms "$after" "${args[@]}")")
    done
    x=$(printf '%s\n' "${a[@]}" | median)
    y=$(printf '%s\n' "${b[@]}" | median)
    echo "| $scene | $scale | $(printf %.1f "$x") | $(printf %.1f "$y") | $(awk "BEGIN {printf \"%.2f\", $y / $x}") |"
  done
done
