#!/usr/bin/env bash
# Times rigid against MRPT 2.5.8 side by side in one run (C++, both called the
# same way on the same fixed-seed inputs), then the criterion benches of every
# function (Rust core and exported C symbol). Installs its Debian packages.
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
