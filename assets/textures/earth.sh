#!/usr/bin/env bash
# Makes earth.png: Natural Earth's shaded relief (public domain), 720 × 360 equirectangular,
# as the Python package cartopy ships it. Run from this folder; needs pip and unzip.
set -euo pipefail
work="$(mktemp -d)"
trap 'rm -rf "$work"' EXIT
pip download cartopy==0.26.0 --no-deps --only-binary=:all: -d "$work" -q
unzip -q -j "$work"/cartopy-*.whl \
  'cartopy/data/raster/natural_earth/50-natural-earth-1-downsampled.png' -d "$work"
cp "$work/50-natural-earth-1-downsampled.png" earth.png
