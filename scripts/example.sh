#!/usr/bin/env bash
# Builds librigid with CMake (which drives cargo) and runs the example C program.
set -euo pipefail
cd "$(dirname "$0")/.."
source scripts/lib/packages.sh
ensure_packages cmake gcc
cmake -S . -B build/example -DCMAKE_BUILD_TYPE=Release -DRIGID_BUILD_TESTS=OFF -DRIGID_CARGO_TARGET_DIR="$PWD/target"
cmake --build build/example --target rigid_example -j "$(nproc)"
./build/example/rigid_example
