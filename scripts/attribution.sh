#!/usr/bin/env bash
# Error attribution on one synthetic sequence: `navion run` with the golden
# stages and with oracle stages (docs/results.md, "Error attribution"), then
# one markdown row per run from its metrics.json (scripts/attribution_table.py):
# normalized error, rotation RMSE, mean NEES.
#
#   scripts/attribution.sh [--build DIR] [--out DIR] [--cache DIR]
#                          [--preset difficult] [--seed 1] [--duration 20]
#                          [--rows "golden ft sm imu init all imumid allmid"]
#                          [--pixel-sigma 0]
#                          [-- extra navion run options, e.g. --config FILE]
# Rows: golden (every stage golden), ft, sm, imu, init (that stage =oracle),
# all (ft, sm, imu and init =oracle); imumid, allmid: imu and all with
# --oracle-imu-midpoint (the IMU without the preintegration's half-sample lag).
set -euo pipefail
here="$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)"
root="$(dirname "$here")"
build="$root/build/clang"
out="$root/out/attribution"
cache="$root/out/cache"
preset=difficult
seed=1
duration=20
rows="golden ft sm imu init all imumid allmid"
sigma=0
extra=()
while [[ $# -gt 0 ]]; do
  case "$1" in
    --build) build="$2"; shift 2 ;;
    --out) out="$2"; shift 2 ;;
    --cache) cache="$2"; shift 2 ;;
    --preset) preset="$2"; shift 2 ;;
    --seed) seed="$2"; shift 2 ;;
    --duration) duration="$2"; shift 2 ;;
    --rows) rows="$2"; shift 2 ;;
    --pixel-sigma) sigma="$2"; shift 2 ;;
    --) shift; extra=("$@"); break ;;
    *) echo "attribution.sh: unknown option '$1'" >&2; exit 2 ;;
  esac
done
navion="$build/testbench/navion"
if [[ ! -x "$navion" ]]; then
  echo "attribution.sh: $navion not found; build it with: cmake --build $build --target navion" >&2
  exit 2
fi
dirs=()
for row in $rows; do
  case "$row" in
    golden) stages=() ;;
    ft|sm|imu|init) stages=(--stage "$row=oracle") ;;
    all) stages=(--stage ft=oracle --stage sm=oracle --stage imu=oracle --stage init=oracle) ;;
    imumid) stages=(--stage imu=oracle --oracle-imu-midpoint) ;;
    allmid)
      stages=(--stage ft=oracle --stage sm=oracle --stage imu=oracle --stage init=oracle
        --oracle-imu-midpoint) ;;
    *) echo "attribution.sh: unknown row '$row' (golden ft sm imu init all imumid allmid)" >&2
      exit 2 ;;
  esac
  dir="$out/$preset-s$seed-${duration}s/$row"
  echo "attribution.sh: $row -> $dir" >&2
  mkdir -p "$(dirname "$dir")"
  "$navion" run --preset "$preset" --seed "$seed" --duration "$duration" --cache "$cache" \
    --out "$dir" --oracle-pixel-sigma "$sigma" "${stages[@]}" "${extra[@]}" > "$dir.log" 2>&1 ||
    { echo "attribution.sh: $row failed, see $dir.log" >&2; exit 1; }
  dirs+=("$row=$dir")
done
/usr/bin/python3 "$here/attribution_table.py" "${dirs[@]}"
