#!/usr/bin/env bash
# handoff_calibrate.sh — rtl_gen's delay model against OpenSTA on osu018.
#
#   handoff_calibrate.sh [--build DIR] [--out DIR] [--reuse] [kernel...]
#
# Runs scripts/handoff.sh (ASIC timing only: --skip power --skip fpga) on each
# kernel (default: every rtl_gen output folder under <build>/hls/*/*_rtl) into
# <out>/<kernel> (default out/handoff), then writes <out>/calibration.md with
# scripts/handoff/calibrate.py: estimate vs OpenSTA per kernel, the fitted
# scale. --reuse keeps a kernel's existing <out>/<kernel>/summary.json.
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
root=$(cd "$here/.." && pwd)
build=$root/build/clang
out=$root/out/handoff
reuse=0
kernels=()
while (($#)); do
  case $1 in
    --build) build=$2; shift 2 ;;
    --out) out=$2; shift 2 ;;
    --reuse) reuse=1; shift ;;
    -h|--help) sed -n '2,11p' "$0"; exit 0 ;;
    -*) echo "handoff_calibrate.sh: unknown option $1" >&2; exit 2 ;;
    *) kernels+=("$1"); shift ;;
  esac
done
if ((${#kernels[@]} == 0)); then
  for d in "$build"/hls/*/*_rtl; do [[ -f $d/$(basename "$d" _rtl).qor.json ]] && kernels+=("$(basename "$d" _rtl)"); done
fi
((${#kernels[@]})) || { echo "handoff_calibrate.sh: no rtl_gen output under $build/hls/*/*_rtl" >&2; exit 2; }
mkdir -p "$out"
sums=()
for k in "${kernels[@]}"; do
  if ((reuse)) && [[ -f $out/$k/summary.json ]]; then
    sums+=("$out/$k/summary.json"); continue
  fi
  if bash "$here/handoff.sh" --build "$build" --skip power --skip fpga "$k" "$out/$k"; then
    sums+=("$out/$k/summary.json")
  else
    echo "handoff_calibrate.sh: $k: hand-off failed, left out of the table" >&2
  fi
done
python3 "$here/handoff/calibrate.py" "${sums[@]}" > "$out/calibration.md.tmp"
mv "$out/calibration.md.tmp" "$out/calibration.md"
cat "$out/calibration.md"
