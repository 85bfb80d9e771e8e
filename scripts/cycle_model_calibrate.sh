#!/usr/bin/env bash
# Calibrates the VFE cycle model (config/cycle_model.json): RTL runs
# (`navion run --vfe rtl`) of 2 s (40 frames) of each preset at the maximum
# configuration, and one of easy with 80 features and 15 FT iterations, then
# `navion cycles --fit` over their workload.csv. About 2 minutes on 1 core.
#   scripts/cycle_model_calibrate.sh [--build DIR] [--out DIR] [--model FILE]
set -euo pipefail
here="$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)"
root="$(dirname "$here")"
build="$root/build/clang"
out="$root/out/cycle_model"
model="$root/config/cycle_model.json"
while [[ $# -gt 0 ]]; do
  case "$1" in
    --build) build="$2"; shift 2 ;;
    --out) out="$2"; shift 2 ;;
    --model) model="$2"; shift 2 ;;
    *) echo "cycle_model_calibrate.sh: unknown option '$1'" >&2; exit 2 ;;
  esac
done
navion="$build/testbench/navion"
[[ -x "$navion" ]] || { echo "cycle_model_calibrate.sh: build $navion first" >&2; exit 2; }
mkdir -p "$out"
printf 'keyframe:\n  max_features: 80\nft:\n  max_iterations: 15\n' >"$out/small.yaml"
runs=()
for p in easy medium difficult; do
  "$navion" run --preset "$p" --duration 2 --seed 1 --cache "$out/cache" --vfe rtl \
    --out "$out/cal-$p" >"$out/cal-$p.log" 2>&1
  runs+=("$out/cal-$p")
done
"$navion" run --preset easy --duration 2 --seed 3 --cache "$out/cache" --config "$out/small.yaml" \
  --vfe rtl --out "$out/cal-easy-small" >"$out/cal-easy-small.log" 2>&1
runs+=("$out/cal-easy-small")
"$navion" cycles --runs "${runs[@]}" --fit "$model"
