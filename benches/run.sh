#!/usr/bin/env bash
# The stress-bench matrix in one run: PhongMaterial against Bevy's StandardMaterial and the
# floor (a material that does no work) at N = 1, 100, 2500, 10000 spheres, textured Phong with
# each filter at N = 100 (lit and unlit), the light kinds at N = 100, the three shading modes at
# N = 100, the three side by side (--compare) at N = 100, and 1, 4, 8 lights at N = 100. Writes target/bench-matrix.jsonl, BENCHMARKS.md and
# docs/bench.png.
#
#     benches/run.sh            (needs python3 with matplotlib for the plot: pip install matplotlib)
set -euo pipefail
cd "$(dirname "$0")/.."
export CARGO_TARGET_DIR="${CARGO_TARGET_DIR:-target}"
cargo build --release --quiet
bin="$CARGO_TARGET_DIR/release/phong-lab"
out="$CARGO_TARGET_DIR/bench-matrix.jsonl"
frames="${FRAMES:-60}"
: > "$out"
run() {
  echo "bench $*" >&2
  "$bin" bench --frames "$frames" "$@" 2>/dev/null >> "$out"
}
for bodies in 1 100 2500 10000; do
  for material in phong standard unlit; do
    run --bodies "$bodies" --material "$material"
  done
done
for filter in nearest linear mipmap; do
  run --bodies 100 --material phong --texture checker --filter "$filter"
done
run --bodies 100 --material phong --no-lighting
for filter in nearest linear mipmap; do
  run --bodies 100 --material phong --no-lighting --texture checker --filter "$filter"
done
for kind in directional spot; do
  for material in phong standard; do
    run --bodies 100 --material "$material" --light-kind "$kind"
  done
done
run --bodies 100 --material phong --compare
for shading in flat gouraud; do
  run --bodies 100 --material phong --shading "$shading"
done
for lights in 4 8; do
  for material in phong standard; do
    run --bodies 100 --material "$material" --lights "$lights"
  done
done
python3 benches/report.py "$out" "FRAMES=$frames benches/run.sh"
