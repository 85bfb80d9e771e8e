#!/usr/bin/env bash
# Calibrates the VFE cycle model (config/cycle_model.json): RTL runs
# (`navion run --vfe rtl`) of 2 s (40 frames) of each preset at the maximum
# configuration (seed 1) and at fewer features and FT iterations (seed 3:
# easy 80 / 15, medium 200 / 5, difficult 120 / 10), then `navion cycles
# --fit` over their workload.csv. About 3 minutes on 1 core.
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
runs=()
run() {  # name preset seed max_features max_iterations
  printf 'keyframe:\n  max_features: %s\nft:\n  max_iterations: %s\n' "$4" "$5" >"$out/$1.yaml"
  "$navion" run --preset "$2" --duration 2 --seed "$3" --cache "$out/cache" --config "$out/$1.yaml" \
    --vfe rtl --out "$out/$1" >"$out/$1.log" 2>&1
  runs+=("$out/$1")
}
run cal-easy easy 1 200 30
run cal-medium medium 1 200 30
run cal-difficult difficult 1 200 30
run cal-easy-f80-i15 easy 3 80 15
run cal-medium-f200-i5 medium 3 200 5
run cal-difficult-f120-i10 difficult 3 120 10
"$navion" cycles --runs "${runs[@]}" --fit "$model"
