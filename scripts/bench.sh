#!/usr/bin/env bash
# Times rigid against MRPT 2.5.8 side by side on the same fixed-seed inputs:
#   1. bench_vs_mrpt (C++: both libraries called directly in one program, 21
#      alternating rounds per side, best round), the reference, ending with
#      `operation | MRPT ns | rigid ns | ratio`, batches of 1e6 points and
#      memcpy included (RIGID_BENCH_ONLY=<substring> runs the matching rows);
#   2. cargo bench --bench core: criterion over the safe Rust core, for
#      Rust-side regressions.
# `--mrpt-only` stops after 1. Installs its Debian packages.
set -euo pipefail
cd "$(dirname "$0")/.."
source scripts/lib/packages.sh
ensure_packages cmake g++ libmrpt-poses-dev libeigen3-dev
cmake -S . -B build/bench -DCMAKE_BUILD_TYPE=Release -DRIGID_CARGO_TARGET_DIR="$PWD/target"
cmake --build build/bench --target bench_vs_mrpt -j "$(nproc)"
./build/bench/bench_vs_mrpt
if [ "${1:-}" != "--mrpt-only" ]; then
  cargo bench --bench core
fi
