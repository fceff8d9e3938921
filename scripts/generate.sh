#!/usr/bin/env bash
# Writes the GLSL and SPIR-V of every example scene into a folder.
#   scripts/generate.sh [OUT_DIR] [PHONGC]   (defaults: generated/, build/generator/cli/phongc)
# `generated/` is checked in; the golden test runs this into a temporary folder
# and fails on any byte of difference. Run it with no arguments after changing
# the generator, and review the diff.
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
out=${1:-$root/generated}
phongc=${2:-$root/build/generator/cli/phongc}
mkdir -p "$out"
rm -f "$out"/*.frag "$out"/*.comp "$out"/*.spv
for scene in "$root"/examples/*.json; do
  name=$(basename "$scene" .json)
  "$phongc" build "$scene" --stage frag -o "$out/$name.frag.spv" --glsl "$out/$name.frag"
  "$phongc" build "$scene" --stage comp -o "$out/$name.comp.spv" --glsl "$out/$name.comp"
done
