#!/usr/bin/env bash
# Accuracy over seeds: generates synthetic sequences (navion synth) for every
# preset x seed, runs `navion run` on each in stereo and mono, and writes a
# markdown table of the normalized errors with per-preset means
# (scripts/vio_seeds_table.py). Sequences are kept in --data for reuse
# (about 0.5 GB per 60 s sequence) unless --delete is given.
#
#   scripts/vio_seeds.sh [--build DIR] [--data DIR] [--out DIR]
#                        [--presets "easy medium difficult"] [--seeds "1 2 3 4 5"]
#                        [--duration 60] [--modes "stereo mono"] [--delete]
#                        [-- extra navion run options, e.g. --vfe csim]
set -euo pipefail
here="$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)"
root="$(dirname "$here")"
build="$root/build/clang"
data="$root/out/seeds/data"
out="$root/out/seeds"
presets="easy medium difficult"
seeds="1 2 3 4 5"
duration=60
modes="stereo mono"
delete=0
extra=()
while [[ $# -gt 0 ]]; do
  case "$1" in
    --build) build="$2"; shift 2 ;;
    --data) data="$2"; shift 2 ;;
    --out) out="$2"; shift 2 ;;
    --presets) presets="$2"; shift 2 ;;
    --seeds) seeds="$2"; shift 2 ;;
    --duration) duration="$2"; shift 2 ;;
    --modes) modes="$2"; shift 2 ;;
    --delete) delete=1; shift ;;
    --) shift; extra=("$@"); break ;;
    *) echo "vio_seeds.sh: unknown option '$1'" >&2; exit 2 ;;
  esac
done
navion="$build/testbench/navion"
if [[ ! -x "$navion" ]]; then
  echo "vio_seeds.sh: $navion not found; build it with: cmake --build $build --target navion" >&2
  exit 2
fi
mkdir -p "$data" "$out/runs"
for p in $presets; do
  for s in $seeds; do
    d="$data/$p-${duration}s-seed$s"
    if [[ ! -f "$d/.complete" ]]; then
      rm -rf "$d"
      echo "== synth $p seed $s (${duration} s) -> $d"
      "$navion" synth --preset "$p" --duration "$duration" --seed "$s" --out "$d" >/dev/null
      touch "$d/.complete"
    fi
    for mode in $modes; do
      o="$out/runs/$p-${duration}s-seed$s-$mode"
      if [[ -f "$o/metrics.json" ]]; then continue; fi
      flag=()
      [[ "$mode" == mono ]] && flag=(--mono)
      echo "== run $p seed $s $mode"
      "$navion" run --dataset "$d" --out "$o" "${flag[@]}" "${extra[@]}" 2>"$o.log" | tail -2 || {
        echo "vio_seeds.sh: navion run failed on $d ($mode), log $o.log" >&2; exit 1; }
    done
    if [[ "$delete" == 1 ]]; then rm -rf "$d"; fi
  done
done
python3 "$here/vio_seeds_table.py" "$out/runs" | tee "$out/table.md"
