#!/usr/bin/env bash
# Does a headless render grow frame by frame? Peak RSS of `phong-lab render` for SHORT and LONG
# frames (default 100 and 400) with the given render arguments, and the growth per frame.
#
#     benches/render_memory.sh --scene probe --width 64 --height 48 --shading gouraud
#     SHORT=300 LONG=1500 KEYS=r benches/render_memory.sh --scene snow --width 66 --height 48 --compare
#
# The bisection in docs/lavapipe-memory.md is this command on edited shaders.
set -euo pipefail
cd "$(dirname "$0")/.."
export CARGO_TARGET_DIR="${CARGO_TARGET_DIR:-target}"
cargo build --release --quiet --bin phong-lab
bin="${BIN:-$CARGO_TARGET_DIR/release/phong-lab}"
short="${SHORT:-100}"
long="${LONG:-400}"
out=$(mktemp -d)
trap 'rm -rf "$out"' EXIT
peak() {
  /usr/bin/time -f "%M" "$bin" render "$@" --out "$out/x.png" 2>&1 >/dev/null | tail -1
}
a=$(peak "$@" --keys "${KEYS:-} wait=$short")
b=$(peak "$@" --keys "${KEYS:-} wait=$long")
echo "$*: $a KB after $short frames, $b KB after $long, $(((b - a) / (long - short))) KB a frame"
