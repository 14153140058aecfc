#!/usr/bin/env bash
# The window's resident memory over a long run, in a virtual X server (Xvfb, 1280 × 800):
# the app opens on SCENE, gets KEYS (xdotool key names) once its window is up, and its RSS is
# read every minute for MINUTES minutes. Prints one line per reading and a last line with the
# growth from minute 1 to the end.
#
#     benches/window_memory.sh winter F5           (side by side, 10 minutes)
#     MINUTES=2 benches/window_memory.sh snow F3 F3   (Gouraud shading: Phong → flat → Gouraud)
#     ARGS="--formula tests/exercises/04-distance.wgsl" benches/window_memory.sh solar space r
#                                   (lit by a student's file, the planets and the light going round)
#
# Needs Xvfb and xdotool (Debian: apt-get install xvfb xdotool) besides a Vulkan driver.
set -euo pipefail
cd "$(dirname "$0")/.."
scene="$1"
shift
minutes="${MINUTES:-10}"
export CARGO_TARGET_DIR="${CARGO_TARGET_DIR:-target}"
cargo build --release --quiet --bin phong-lab
bin="$CARGO_TARGET_DIR/release/phong-lab"
runtime=$(mktemp -d)
export XDG_RUNTIME_DIR="$runtime"
Xvfb -displayfd 3 -screen 0 1280x800x24 3>"$runtime/display" >/dev/null 2>&1 &
server=$!
while [ ! -s "$runtime/display" ]; do sleep 0.1; done
export DISPLAY=":$(cat "$runtime/display")"
# shellcheck disable=SC2086 # ARGS is words for the command line.
"$bin" --scene "$scene" ${ARGS:-} >/dev/null 2>&1 &
app=$!
trap 'kill $app $server 2>/dev/null; rm -rf "$runtime"' EXIT
window=""
until [ -n "$window" ]; do
  sleep 1
  window=$(xdotool search --name '^phong-lab$' 2>/dev/null | head -1 || true)
done
sleep 5
xdotool windowfocus --sync "$window"
for key in "$@"; do
  xdotool key "$key"
  sleep 1
done
rss() { echo $(($(ps -o rss= -p "$app") / 1024)); }
first=""
for minute in $(seq 1 "$minutes"); do
  sleep 60
  now=$(rss)
  [ -n "$first" ] || first=$now
  echo "minute $minute: $now MB"
done
echo "$scene ${ARGS:-} $*: $first MB after 1 minute, $now MB after $minutes minutes ($((now - first)) MB)"
