#!/usr/bin/env bash
# Runs the fuzz targets longer than CI does: scripts/fuzz.sh [SECONDS] [SEED]
# (default 600 s each, a new random seed). Each prints its seed; a failing
# input is kept in build/clang/testbench/fuzz/work_<kind>/crash-*; rtl_gen's
# command-line fuzzer prints each failing command line and keeps its sources.
set -euo pipefail
cd "$(dirname "$0")/.."
seconds=${1:-600}
build=${BUILD:-build/clang}
ninja -C "$build" -j2 navion_fuzz_csv navion_fuzz_yaml navion_fuzz_config navion_fuzz_eval \
  rtl_gen rtl_gen_cli_fuzz
if [ -n "${2:-}" ]; then export NAVION_FUZZ_SEED=$2; fi
NAVION_FUZZ_SECONDS=$seconds ctest --test-dir "$build" -R '^(navion_fuzz_|rtl_gen_cli_fuzz$)' --output-on-failure \
  --timeout $((seconds + 120))
