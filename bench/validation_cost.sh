#!/usr/bin/env bash
# What --validation costs: `phongc check SCENES` with and without the Khronos
# validation layer, interleaved (without, with, without, ...) so a slow
# stretch of a shared machine hits both alike; prints each run's wall time
# and the medians.
#   bench/validation_cost.sh [RUNS] [PHONGC] [SCENE...]   (defaults: 5, build/generator/cli/phongc, examples/*.json)
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
runs=${1:-5}
phongc=${2:-$root/build/generator/cli/phongc}
shift $(( $# > 2 ? 2 : $# ))
scenes=("$@")
[ ${#scenes[@]} -gt 0 ] || scenes=("$root"/examples/*.json)

seconds() {  # seconds COMMAND...: the wall time of one run, which must pass
  local start end
  start=$(date +%s.%N)
  "$@" >/dev/null 2>&1 || { echo "validation_cost: '$*' failed" >&2; exit 1; }
  end=$(date +%s.%N)
  awk -v a="$end" -v b="$start" 'BEGIN { print a - b }'
}
median() { printf '%s\n' "$@" | sort -g | awk '{a[NR]=$1} END {print (NR % 2) ? a[(NR+1)/2] : (a[NR/2] + a[NR/2+1]) / 2}'; }

without=() with=()
for ((i = 1; i <= runs; ++i)); do
  without+=("$(seconds env -u PHONGC_VALIDATION "$phongc" check "${scenes[@]}")")
  with+=("$(seconds "$phongc" check --validation "${scenes[@]}")")
  printf 'run %d: without %.2f s, with %.2f s\n' "$i" "${without[-1]}" "${with[-1]}"
done
w=$(median "${without[@]}")
v=$(median "${with[@]}")
printf 'phongc check over %d scenes, median of %d: without validation %.2f s, with %.2f s (%.2fx)\n' \
  "${#scenes[@]}" "$runs" "$w" "$v" "$(awk -v a="$v" -v b="$w" 'BEGIN { print a / b }')"
