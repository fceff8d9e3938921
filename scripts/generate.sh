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
rm -f "$out"/*.frag "$out"/*.comp "$out"/*.spv "$out"/*.h "$out"/*.json
for scene in "$root"/examples/*.json; do
  name=$(basename "$scene" .json)
  "$phongc" build "$scene" --stage frag -o "$out/$name.frag.spv" --glsl "$out/$name.frag"
  "$phongc" build "$scene" --stage comp -o "$out/$name.comp.spv" --glsl "$out/$name.comp"
  # Scenes with run-time values also get their block's C++ header and reflection.
  if "$phongc" explain --json "$scene" | grep -q '"run_time_values": true'; then
    "$phongc" build "$scene" -o "$out/$name.frag.spv" --header "$out/$name.values.h" --reflection "$out/$name.values.json"
  fi
done
# The baseline uber-shader (README "Generate only what a scene calls for").
"$phongc" build "$root/examples/studio.json" --uber --stage frag -o "$out/uber.frag.spv" --glsl "$out/uber.frag" \
  --header "$out/uber.values.h" --reflection "$out/uber.values.json"
"$phongc" build "$root/examples/studio.json" --uber --stage comp -o "$out/uber.comp.spv" --glsl "$out/uber.comp"
# README's diagnostics table (checked by the readme_diagnostics test), only
# when generating into the tree itself (the golden test generates elsewhere).
if [ "$out" = "$root/generated" ]; then
  cmake -DPHONGC="$phongc" -DREADME="$root/README.md" -DMODE=update -P "$root/tests/integration/readme_diagnostics.cmake"
fi
