#!/usr/bin/env bash
# Gradescope runs this once, as root, when the autograder's image is built (Ubuntu). It installs
# what README's set-up installs — Mesa's Vulkan drivers, whose lavapipe renders on the CPU (a
# container has no GPU) — and Rust, then builds phong-lab from the source uploaded beside this
# file (the autograder zip: setup.sh, run_autograder, points.txt and phong-lab/, the source) and
# puts the binary on the PATH.
set -euo pipefail
source_dir="${AUTOGRADER_SOURCE:-/autograder/source}"
apt-get update
apt-get install -y --no-install-recommends mesa-vulkan-drivers libvulkan1 curl ca-certificates \
  build-essential pkg-config libudev-dev libasound2-dev libx11-dev libxkbcommon-dev
if ! command -v cargo >/dev/null; then
  curl --proto '=https' --tlsv1.2 -sSf https://sh.rustup.rs | sh -s -- -y --profile minimal --default-toolchain 1.95.0
  # shellcheck source=/dev/null
  . "$HOME/.cargo/env"
fi
cargo install --locked --path "$source_dir/phong-lab" --root /usr/local
phong-lab --version
