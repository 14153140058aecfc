#!/usr/bin/env bash
# What animating a play costs: a 10-second play of the crane (600 frames) at WIDTH × HEIGHT,
# rendered to its last frame alone (`render --out`) against the same play written as an APNG
# and as a GIF at 15 frames a second (`--animation`, 150 frames read back and encoded),
# alternating in one run, ROUNDS times each; the medians of the wall-clock times.
#
#     benches/animation_time.sh          (640 × 360, ROUNDS=3)
set -euo pipefail
cd "$(dirname "$0")/.."
rounds="${ROUNDS:-3}"
width="${WIDTH:-640}"
height="${HEIGHT:-360}"
export CARGO_TARGET_DIR="${CARGO_TARGET_DIR:-target}"
cargo build --release --quiet --bin phong-lab
bin="$CARGO_TARGET_DIR/release/phong-lab"
out=$(mktemp -d)
printf 'scene=crane\nb n t wait=120 hold=x:60 wait=417\n' > "$out/play.keys"
seconds() { local start end; start=$(date +%s.%N); "$@" > /dev/null; end=$(date +%s.%N); awk "BEGIN {print $end - $start}"; }
median() { sort -n | awk '{a[NR]=$1} END {print a[int((NR+1)/2)]}'; }
size=(--width "$width" --height "$height" --keys "@$out/play.keys")
still=(); apng=(); gif=()
for _ in $(seq 1 "$rounds"); do
  still+=("$(seconds "$bin" render "${size[@]}" --out "$out/last.png")")
  apng+=("$(seconds "$bin" render "${size[@]}" --animation "$out/play.png")")
  gif+=("$(seconds "$bin" render "${size[@]}" --animation "$out/play.gif")")
done
s=$(printf '%s\n' "${still[@]}" | median)
a=$(printf '%s\n' "${apng[@]}" | median)
g=$(printf '%s\n' "${gif[@]}" | median)
ratio() { awk "BEGIN {printf \"%.2f\", $2 / $1}"; }
echo "| 600 frames, $width × $height | frames alone (s) | APNG, 150 frames (s) | ÷ alone | GIF, 150 frames (s) | ÷ alone |"
echo "| --- | --- | --- | --- | --- | --- |"
echo "| median of $rounds | $(printf %.2f "$s") | $(printf %.2f "$a") | $(ratio "$s" "$a") | $(printf %.2f "$g") | $(ratio "$s" "$g") |"
echo "APNG $(stat -c %s "$out/play.png") bytes, GIF $(stat -c %s "$out/play.gif") bytes"
rm -r "$out"
