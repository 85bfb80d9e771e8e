#!/usr/bin/env bash
# The adapted table: `navion adapt` on each sequence (default: the three
# presets), then scripts/adapt_table.py into docs/results.md. A real sequence
# is added with --datasets "synth:easy:4:1 ... /path/to/MH_01_easy".
#   scripts/adapt_table.sh [--build DIR] [--out DIR] [--duration 4] [--seeds 2]
#                          [--target 0.35] [--jobs 2] [--datasets "..."] [--doc FILE]
set -euo pipefail
here="$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)"
root="$(dirname "$here")"
build="$root/build/clang"
out="$root/out/adapt"
duration=4
seeds=2
target=0.35
jobs=2
datasets=""
doc="$root/docs/results.md"
while [[ $# -gt 0 ]]; do
  case "$1" in
    --build) build="$2"; shift 2 ;;
    --out) out="$2"; shift 2 ;;
    --duration) duration="$2"; shift 2 ;;
    --seeds) seeds="$2"; shift 2 ;;
    --target) target="$2"; shift 2 ;;
    --jobs) jobs="$2"; shift 2 ;;
    --datasets) datasets="$2"; shift 2 ;;
    --doc) doc="$2"; shift 2 ;;
    *) echo "adapt_table.sh: unknown option '$1'" >&2; exit 2 ;;
  esac
done
navion="$build/testbench/navion"
[[ -x "$navion" ]] || { echo "adapt_table.sh: build $navion first" >&2; exit 2; }
[[ -n "$datasets" ]] || datasets="synth:easy:$duration:1 synth:medium:$duration:1 synth:difficult:$duration:1"
results=()
for d in $datasets; do
  name=$(basename "${d//:/-}")
  echo "== adapt $d -> $out/$name"
  # Exit 1 when the maximum misses the target: a row of the table all the same.
  "$navion" adapt --dataset "$d" --target-error "$target" --seeds "$seeds" --jobs "$jobs" \
    --out "$out/$name" 2>"$out-$name.log" || [[ $? -eq 1 ]]
  results+=("$out/$name/adapt.json")
done
python3 "$here/adapt_table.py" "${results[@]}" --doc "$doc"
