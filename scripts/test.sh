#!/usr/bin/env bash
# Runs every test of rigid on a Debian machine, installing what it needs:
#   0. the lint gate: cargo fmt --check, cargo clippy --all-targets -D warnings,
#      cargo doc with warnings as errors;
#   1. cargo test: Rust tests (finite differences, round trips, errata) and the
#      header freshness test;
#   2. CMake + ctest, Release: the C API tests (C99 against both libraries,
#      C11, the header as C++17), the ABI contract test of every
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
#   8. a bounded coverage-guided fuzz run of the whole ABI (scripts/fuzz.sh, 30 s).
# Prints the time of each step at the end.
set -euo pipefail
cd "$(dirname "$0")/.."

source scripts/lib/packages.sh
ensure_packages cmake g++ pkg-config python3 libmrpt-poses-dev libeigen3-dev valgrind

jobs="$(nproc)"
target="$PWD/target"

# Each step timed; the times are printed at the end.
times=()
step() {
  local name="$1" t0=$SECONDS
  shift
  echo "== $name =="
  "$@"
  times+=("$(printf '%-28s %4d s' "$name" $((SECONDS - t0)))")
}

lint() {
  cargo fmt --check
  cargo clippy --locked --all-targets -- -D warnings
  RUSTDOCFLAGS="-D warnings" cargo doc --locked --no-deps
}

ctest_release() {
  cmake -S . -B build/release -DCMAKE_BUILD_TYPE=Release -DRIGID_VALGRIND=ON -DRIGID_CARGO_TARGET_DIR="$target"
  cmake --build build/release -j "$jobs"
  ctest --test-dir build/release --output-on-failure -j "$jobs"
}

ctest_sanitize() {
  cmake -S . -B build/sanitize -DCMAKE_BUILD_TYPE=Debug -DRIGID_SANITIZE=ON -DRIGID_CARGO_TARGET_DIR="$target"
  cmake --build build/sanitize -j "$jobs"
  ASAN_OPTIONS=detect_leaks=1:abort_on_error=1 UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1 \
    ctest --test-dir build/sanitize --output-on-failure -j "$jobs"
}

doc_blocks() {
  rm -rf build/doc_blocks
  python3 scripts/doc_blocks.py build/consumers/dest/usr lib/x86_64-linux-gnu build/doc_blocks
}

step "lint (fmt, clippy)" lint
step "cargo test" cargo test --locked
step "ctest (Release, valgrind)" ctest_release
step "ctest (ASan + UBSan)" ctest_sanitize
step "consumers" bash scripts/consumers.sh
step "the docs' code blocks" doc_blocks
step "docs build" bash scripts/docs.sh
step "Python package" bash scripts/python.sh
step "fuzz (30 s)" bash scripts/fuzz.sh 30

echo "== time per step =="
printf '%s\n' "${times[@]}"
echo "total $SECONDS s"
