#!/usr/bin/env bash
# Builds librigid with CMake (which drives cargo) and runs the example C program.
set -euo pipefail
cd "$(dirname "$0")/.."
if ! command -v cmake >/dev/null || ! command -v cc >/dev/null; then
  sudo=""
  [ "$(id -u)" -eq 0 ] || sudo="sudo"
  $sudo apt-get update -qq
  DEBIAN_FRONTEND=noninteractive $sudo apt-get install -y -qq --no-install-recommends cmake gcc
fi
cmake -S . -B build/example -DCMAKE_BUILD_TYPE=Release -DRIGID_BUILD_TESTS=OFF -DRIGID_CARGO_TARGET_DIR="$PWD/target"
cmake --build build/example --target rigid_example -j "$(nproc)"
./build/example/rigid_example
