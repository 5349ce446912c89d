#!/usr/bin/env bash
# Times rigid against MRPT 2.5.8 side by side in one run (C++, both called the
# same way on the same fixed-seed inputs), then the criterion benches of every
# function (Rust core and exported C symbol). Installs its Debian packages.
set -euo pipefail
cd "$(dirname "$0")/.."
missing=()
for p in cmake g++ libmrpt-poses-dev libeigen3-dev; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if [ "${#missing[@]}" -gt 0 ]; then
  sudo=""
  [ "$(id -u)" -eq 0 ] || sudo="sudo"
  $sudo apt-get update -qq
  DEBIAN_FRONTEND=noninteractive $sudo apt-get install -y -qq --no-install-recommends "${missing[@]}"
fi
cmake -S . -B build/bench -DCMAKE_BUILD_TYPE=Release -DRIGID_CARGO_TARGET_DIR="$PWD/target"
cmake --build build/bench --target bench_vs_mrpt -j "$(nproc)"
./build/bench/bench_vs_mrpt
if [ "${1:-}" != "--mrpt-only" ]; then
  cargo bench --bench core
fi
