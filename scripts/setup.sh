#!/usr/bin/env bash
# Installs, idempotently, every Debian 12 package the build, tests, benchmarks
# and synthesis flow need. Safe to run again: packages already present are
# skipped and apt-get update runs only when something is missing.
set -euo pipefail

PACKAGES=(
  # build
  cmake ninja-build ccache pkg-config g++ clang-16 libclang-16-dev llvm-16-dev
  libclang-rt-16-dev clang-format-16 clang-tidy-16
  # hardware flow
  verilator yosys iverilog qflow-tech-osu018 opensta
  # libraries
  libeigen3-dev libopencv-dev libgtest-dev libgmock-dev libbenchmark-dev libgmp-dev
  libyaml-cpp-dev nlohmann-json3-dev libcli11-dev libfmt-dev libsuitesparse-dev
  # plots
  python3-matplotlib
  # job arrays (navion sweep --slurm; its test starts slurmctld and slurmd on localhost)
  slurm-wlm
)

missing=()
for p in "${PACKAGES[@]}"; do
  if ! dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed"; then
    missing+=("$p")
  fi
done

if [ ${#missing[@]} -eq 0 ]; then
  echo "setup: all ${#PACKAGES[@]} packages present"
  exit 0
fi

SUDO=""
if [ "$(id -u)" -ne 0 ]; then SUDO="sudo"; fi
echo "setup: installing ${missing[*]}"
export DEBIAN_FRONTEND=noninteractive
$SUDO apt-get update -qq
$SUDO apt-get install -y -qq --no-install-recommends "${missing[@]}"
echo "setup: done"
