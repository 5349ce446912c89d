#!/usr/bin/env bash
# Runs every test of rigid on a Debian machine, installing what it needs.
# Two lanes run side by side (each step of one lane is sequential; many are
# single-threaded for long stretches: the one-unit LTO build, libFuzzer, pip,
# Doxygen):
#   rust lane:
#     1. the lint gate: cargo fmt --check, cargo clippy --all-targets -D
#        warnings, cargo doc with warnings as errors;
#     2. cargo test: Rust tests (finite differences, round trips, errata) and
#        the header freshness test;
#     3. a bounded coverage-guided fuzz run of the whole ABI (scripts/fuzz.sh);
#     4. the Python package (scripts/python.sh): pip wheel, pip install
#        ./python in a fresh venv, pytest + hypothesis beside scipy and
#        pytransform3d.
#   c lane:
#     5. CMake + ctest, Release: the C API tests (C99 against both libraries,
#        C11, the header as C++17), the ABI contract test of every export
#        (abi_contract) and the C++ programs that compare rigid with MRPT
#        2.5.8, each but abi_contract also under valgrind --error-exitcode=1;
#     6. CMake + ctest with gcc's AddressSanitizer + UndefinedBehaviorSanitizer;
#     7. the consumer projects and packages (scripts/consumers.sh): the
#        installed files and their exports (nm), find_package and pkg-config
#        after an install with libdir lib/x86_64-linux-gnu and from the .deb
#        packages, add_subdirectory, FetchContent, each shared and static;
#     8. the code blocks of README.md and docs/ marked as programs, compiled
#        and run as written against that install (scripts/doc_blocks.py);
#     9. the docs build (scripts/docs.sh): the pictures redrawn, every
#        reference checked, Doxygen with warnings as errors (its sweep in a
#        tree of its own, away from build/release).
# The c lane is the longer: the Python package runs in the rust lane and
# the docs build in the c lane, which keeps the two about even.
# The lanes' output goes to build/ci/rust.log and build/ci/c.log and is
# shown here as it comes, each line prefixed with its lane; a failing lane's
# end is printed again last. Prints the time of each step at the end.
#
#   scripts/test.sh              both lanes
#   scripts/test.sh --lane rust  one lane (rust or c)
set -euo pipefail
cd "$(dirname "$0")/.."
# Fresh builds: no incremental caches to write.
export CARGO_INCREMENTAL=0
jobs="$(nproc)"
target="$PWD/target"
ci=build/ci

# Each step timed; a lane's times are written to $ci/LANE.times.
step() {
  local name="$1" t0=$SECONDS
  shift
  echo "== $name =="
  "$@"
  printf '%-28s %4d s\n' "$name" $((SECONDS - t0)) >> "$ci/$lane.times"
}

lint() {
  cargo fmt --check
  cargo clippy --locked --all-targets -- -D warnings
  # tools/header, the header generator (a crate of its own).
  cargo fmt --check --manifest-path tools/header/Cargo.toml
  cargo clippy --locked --manifest-path tools/header/Cargo.toml --target-dir target/header -- -D warnings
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

rust_lane() {
  step "lint (fmt, clippy)" lint
  step "cargo test" cargo test --locked
  step "fuzz (30 s)" bash scripts/fuzz.sh 30
  step "Python package" bash scripts/python.sh
}

c_lane() {
  step "ctest (Release, valgrind)" ctest_release
  step "ctest (ASan + UBSan)" ctest_sanitize
  step "consumers" bash scripts/consumers.sh
  step "the docs' code blocks" doc_blocks
  step "docs build" bash scripts/docs.sh
}

# `scripts/test.sh --lane rust|c` runs one lane (the parent starts both).
if [ "${1:-}" = "--lane" ]; then
  lane="$2"
  "${lane}_lane"
  exit 0
fi

source scripts/lib/packages.sh
# Every step's packages at once (the lanes must not run apt-get side by side).
ensure_packages cmake g++ gcc pkg-config git binutils dpkg-dev python3 python3-venv python3-dev \
  libmrpt-poses-dev libeigen3-dev valgrind doxygen clang-19 libclang-rt-19-dev libfuzzer-19-dev

rm -rf "$ci"
mkdir -p "$ci"

# Cargo locks a profile's directory (target/debug, target/release), not the
# whole target directory: the lanes' builds do not wait for each other.
lane_job() {
  bash scripts/test.sh --lane "$1" > "$ci/$1.log" 2>&1 && echo 0 > "$ci/$1.rc" || echo $? > "$ci/$1.rc"
}
pids=()
for lane in rust c; do
  : > "$ci/$lane.log"
  lane_job "$lane" &
  pid=$!
  pids+=("$pid")
  # Each lane's output as it comes, its lines prefixed with its name.
  tail --pid="$pid" -n +1 -f "$ci/$lane.log" | sed -u "s/^/[$lane] /" &
done
trap 'kill "${pids[@]}" 2>/dev/null || true' EXIT
wait
trap - EXIT

failed=0
for lane in rust c; do
  rc="$(cat "$ci/$lane.rc" 2>/dev/null || echo 1)"
  if [ "$rc" -ne 0 ]; then
    echo "== the $lane lane failed (exit $rc); the end of $ci/$lane.log =="
    tail -n 60 "$ci/$lane.log"
    failed=1
  fi
done
echo "== time per step =="
for lane in rust c; do
  echo "$lane lane:"
  cat "$ci/$lane.times" 2>/dev/null || true
done
echo "total $SECONDS s"
exit "$failed"
