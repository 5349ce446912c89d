#!/usr/bin/env bash
# Runs every test of rigid on a Debian machine, installing what it needs:
#   0. the lint gate: cargo fmt --check, cargo clippy --all-targets -D warnings;
#   1. cargo test: Rust tests (finite differences, round trips, errata), the
#      header freshness test and the strict-C99 API tests built with `cc`;
#   2. CMake + ctest, Release: the C API tests, the ABI contract test of every
#      export (abi_contract) and the C++ programs that compare rigid with MRPT
#      2.5.8, each but abi_contract also under valgrind --error-exitcode=1;
#   3. CMake + ctest with gcc's AddressSanitizer + UndefinedBehaviorSanitizer;
#   4. the consumer projects and packages (scripts/consumers.sh): the
#      installed files and their exports (nm), find_package and pkg-config
#      after an install with libdir lib/x86_64-linux-gnu and from the .deb
#      packages, add_subdirectory, FetchContent, each shared and static;
#   5. the code blocks of README.md and docs/ marked as programs, compiled and
#      run as written against that install (scripts/doc_blocks.py);
#   6. the docs build (scripts/docs.sh): the pictures redrawn, every reference
#      checked, Doxygen with warnings as errors;
#   7. the Python package (scripts/python.sh): pip wheel, pip install ./python
#      in a fresh venv, pytest + hypothesis beside scipy and pytransform3d;
#   8. a bounded coverage-guided fuzz run of the whole ABI (scripts/fuzz.sh, 120 s).
set -euo pipefail
cd "$(dirname "$0")/.."

source scripts/lib/packages.sh
ensure_packages cmake g++ pkg-config python3 libmrpt-poses-dev libeigen3-dev valgrind

jobs="$(nproc)"
target="$PWD/target"

echo "== lint: cargo fmt --check, cargo clippy -D warnings =="
cargo fmt --check
cargo clippy --locked --all-targets -- -D warnings

echo "== cargo test =="
cargo test --locked

echo "== ctest (Release, and under valgrind) =="
cmake -S . -B build/release -DCMAKE_BUILD_TYPE=Release -DRIGID_VALGRIND=ON -DRIGID_CARGO_TARGET_DIR="$target"
cmake --build build/release -j "$jobs"
ctest --test-dir build/release --output-on-failure -j "$jobs"

echo "== ctest (ASan + UBSan) =="
cmake -S . -B build/sanitize -DCMAKE_BUILD_TYPE=Debug -DRIGID_SANITIZE=ON -DRIGID_CARGO_TARGET_DIR="$target"
cmake --build build/sanitize -j "$jobs"
ASAN_OPTIONS=detect_leaks=1:abort_on_error=1 UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1 \
  ctest --test-dir build/sanitize --output-on-failure -j "$jobs"

echo "== consumers =="
bash scripts/consumers.sh

echo "== the code blocks of the docs =="
rm -rf build/doc_blocks
python3 scripts/doc_blocks.py build/consumers/dest/usr lib/x86_64-linux-gnu build/doc_blocks

echo "== docs build =="
bash scripts/docs.sh

echo "== Python package =="
bash scripts/python.sh

echo "== fuzz (120 s) =="
bash scripts/fuzz.sh 120
