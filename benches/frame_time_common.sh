# Sourced by benches/formula_frame_time.sh and benches/scene_frame_time.sh (from the repository's
# root, with `frames` set): builds phong-lab and gives
#   median_ms ARGS…   the median frame time (ms) of one `phong-lab bench --frames $frames ARGS…`
#   median            the median of the numbers on stdin, one a line
#   ratio A B         B ÷ A, two decimals
export CARGO_TARGET_DIR="${CARGO_TARGET_DIR:-target}"
cargo build --release --quiet --bin phong-lab
bin="$CARGO_TARGET_DIR/release/phong-lab"
median() { sort -n | awk '{a[NR]=$1} END {print a[int((NR+1)/2)]}'; }
median_ms() { "$bin" bench --frames "$frames" "$@" | sed 's/.*"median_frame_ms":\([0-9.]*\).*/\1/'; }
ratio() { awk "BEGIN {printf \"%.2f\", $2 / $1}"; }
