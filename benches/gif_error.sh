#!/usr/bin/env bash
# The GIF's error against the APNG of the same play, for the README's five plays
# (docs/plays/*.keys, 320 × 200, 10 frames a second). Prints a Markdown table.
#
#     benches/gif_error.sh
set -euo pipefail
cd "$(dirname "$0")/.."
export CARGO_TARGET_DIR="${CARGO_TARGET_DIR:-target}"
cargo build --release --quiet --bin phong-lab
bin="$CARGO_TARGET_DIR/release/phong-lab"
out=$(mktemp -d)
pairs=()
for scene in solar crane snow texture winter; do
  for ext in png gif; do
    "$bin" render --keys "@docs/plays/$scene.keys" --width 320 --height 200 --fps 10 \
      --animation "$out/$scene.$ext"
  done
  pairs+=("$out/$scene.png" "$out/$scene.gif")
done
cargo bench --quiet --bench gif_error -- "${pairs[@]}"
rm -r "$out"
