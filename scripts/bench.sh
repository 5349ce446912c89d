#!/usr/bin/env bash
# Times rigid against MRPT 2.5.8 side by side on the same fixed-seed inputs:
#   1. bench_vs_mrpt (C++: both libraries called directly, best of 7 rounds);
#   2. cargo bench --bench vs_mrpt (criterion: rigid's C symbols against a C shim
#      over MRPT, one foreign call each), ending with `operation | MRPT ns |
#      rigid ns | ratio`, batches of 1e6 points and memcpy included;
#   3. cargo bench --bench core (every function, Rust core and C symbol).
# `--mrpt-only` stops after 1. Installs its Debian packages.
set -euo pipefail
cd "$(dirname "$0")/.."
source scripts/lib/packages.sh
ensure_packages cmake g++ libmrpt-poses-dev libeigen3-dev
cmake -S . -B build/bench -DCMAKE_BUILD_TYPE=Release -DRIGID_CARGO_TARGET_DIR="$PWD/target"
cmake --build build/bench --target bench_vs_mrpt rigid_mrpt_shim -j "$(nproc)"
./build/bench/bench_vs_mrpt
if [ "${1:-}" != "--mrpt-only" ]; then
  RIGID_MRPT_SHIM="$PWD/build/bench/librigid_mrpt_shim.so" cargo bench --bench vs_mrpt
  cargo bench --bench core
fi
