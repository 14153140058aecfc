#!/usr/bin/env bash
# What a student's formula costs beside the course's: the stress scene (`phong-lab bench`)
# drawn with the course's formula and with the reference solution of exercise 4
# (`--formula`), alternating in one run so the machine's noise falls on both alike. Prints a
# Markdown table: median frame time (the median of ROUNDS benches, each FRAMES frames) and the
# ratio student ÷ course.
#
#     benches/formula_frame_time.sh                 (ROUNDS=3 FRAMES=60)
set -euo pipefail
cd "$(dirname "$0")/.."
rounds="${ROUNDS:-3}"
frames="${FRAMES:-60}"
# shellcheck source=benches/frame_time_common.sh
. benches/frame_time_common.sh
formula=tests/exercises/04-distance.wgsl
bench() { median_ms --material phong "$@"; }
echo "| bodies | lights | shading | course's formula (ms) | student's formula (ms) | student ÷ course |"
echo "| --- | --- | --- | --- | --- | --- |"
for setup in "100 1 phong" "100 4 phong" "2500 1 phong" "100 4 gouraud"; do
  read -r bodies lights shading <<<"$setup"
  course=()
  student=()
  for _ in $(seq 1 "$rounds"); do
    course+=("$(bench --bodies "$bodies" --lights "$lights" --shading "$shading")")
    student+=("$(bench --bodies "$bodies" --lights "$lights" --shading "$shading" --formula "$formula")")
  done
  c=$(printf '%s\n' "${course[@]}" | median)
  s=$(printf '%s\n' "${student[@]}" | median)
  echo "| $bodies | $lights | $shading | $(printf %.1f "$c") | $(printf %.1f "$s") | $(ratio "$c" "$s") |"
done
