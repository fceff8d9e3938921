#!/usr/bin/env bash
# Renders the pictures of README and docs/ into docs/images/: each scene drawn on the
# default sphere (256x256) with its error heatmap, every pixel checked.
#   scripts/pictures.sh [PHONGC]   (default build/generator/cli/phongc)
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
phongc=${1:-$root/build/generator/cli/phongc}
out=$root/docs/images
mkdir -p "$out"
for scene in "$root/examples/studio.json" "$root/examples/textured.json" "$root/docs/scenes/sharp_highlight.json"; do
  name=$(basename "$scene" .json)
  "$phongc" render "$scene" -o "$out/$name.png" --diff "$out/$name-diff.png" --validation
done
