#!/usr/bin/env bash
# The project's test command (README.md, .ci/run):
#   1. clang-16 Release build of everything; tests labelled unit, cosim, e2e;
#   2. g++ build of the fixed-point type library alone; its unit tests;
#   3. clang-16 build under AddressSanitizer + UndefinedBehaviorSanitizer
#      (-O1, line tables); the unit tests (binaries with none are not built,
#      nor the fuzzers, sanitized in build 1, nor the emulated type tests,
#      run in builds 1 and 2).
# Each fuzz test runs 8 s here (scripts/fuzz.sh runs them longer).
# Every build compiles with -Werror (NAVION_WERROR, cmake/NavionWarnings.cmake),
# and the tree must follow .clang-format (scripts/format.sh --check).
# Benchmarks (label bench) are built but not run here: ctest -L bench.
# Exits non-zero if any build or test fails; ends with one summary line.
set -uo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
cd "$root"
jobs=${NAVION_JOBS:-$(nproc)}
status=0
total_pass=0
total_fail=0
summary=()

run_suite() {  # name build-dir label-regex cmake-args...
  local name=$1 dir=$2 labels=$3
  shift 3
  echo "=== [$name] configure"
  if ! cmake -S . -B "$dir" -G Ninja "$@" >"$dir.configure.log" 2>&1; then
    cat "$dir.configure.log"; echo "[$name] configure FAILED"; status=1; summary+=("$name: configure failed"); return
  fi
  echo "=== [$name] build"
  if ! cmake --build "$dir" -j "$jobs"; then
    echo "[$name] build FAILED"; status=1; summary+=("$name: build failed"); return
  fi
  echo "=== [$name] test (-L '$labels')"
  local log="$dir.ctest.log"
  ctest --test-dir "$dir" -L "$labels" --output-on-failure -j "$jobs" 2>&1 | tee "$log"
  local rc=${PIPESTATUS[0]}
  local line
  line=$(grep -E 'tests passed, [0-9]+ tests? failed out of [0-9]+' "$log" | tail -1)
  if [ -n "$line" ]; then
    local failed all
    failed=$(sed -E 's/.*tests passed, ([0-9]+) tests? failed out of ([0-9]+).*/\1/' <<<"$line")
    all=$(sed -E 's/.*tests passed, ([0-9]+) tests? failed out of ([0-9]+).*/\2/' <<<"$line")
    total_pass=$((total_pass + all - failed))
    total_fail=$((total_fail + failed))
    summary+=("$name: $line")
  else
    summary+=("$name: no tests ran")
    status=1
  fi
  [ "$rc" -eq 0 ] || status=1
}

mkdir -p build
run_suite "clang-16" build/clang 'unit|cosim|e2e' \
  -DCMAKE_C_COMPILER=clang-16 -DCMAKE_CXX_COMPILER=clang++-16 -DNAVION_FUZZ_SECONDS=8
run_suite "g++ types" build/gcc 'unit' \
  -DCMAKE_C_COMPILER=gcc -DCMAKE_CXX_COMPILER=g++ -DNAVION_TYPES_ONLY=ON -DNAVION_BUILD_BENCH=OFF
run_suite "asan+ubsan" build/asan 'unit' \
  -DCMAKE_C_COMPILER=clang-16 -DCMAKE_CXX_COMPILER=clang++-16 -DNAVION_SANITIZE=ON \
  -DNAVION_BUILD_BENCH=OFF -DCMAKE_BUILD_TYPE=RelWithDebInfo -DNAVION_FUZZ_SECONDS=8

echo
echo "=== house style: scripts/format.sh --check"
if bash scripts/format.sh --check >build/format.log 2>&1; then
  summary+=("format: $(tail -1 build/format.log)")
else
  status=1
  grep '^needs formatting' build/format.log | head -20
  summary+=("format: $(grep -c '^needs formatting' build/format.log) files differ from .clang-format (scripts/format.sh rewrites them)")
fi

echo
echo "=== summary"
for s in "${summary[@]}"; do echo "  $s"; done
echo "all suites: $total_pass passed, $total_fail failed"
exit $status
