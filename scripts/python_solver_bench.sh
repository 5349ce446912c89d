#!/usr/bin/env bash
# The solver from Python on SE-Sync's sphere2500 beside rigid-optimize and
# GTSAM 4.3's Python LM, each in its own process (python/bench/solver.py);
# rewrites that table of docs/python.md. Not part of the test command.
#
#   scripts/python_solver_bench.sh [RUNS] [GRAPH]
set -euo pipefail
cd "$(dirname "$0")/.."
source scripts/lib/packages.sh
ensure_packages cmake gcc python3 python3-venv python3-dev
runs=${1:-5}
graph=${2:-../shared/data/pose-graphs/sphere2500.g2o}
export RIGID_CARGO_TARGET_DIR="${RIGID_CARGO_TARGET_DIR:-$PWD/target}"
cmake -S . -B build/release -DCMAKE_BUILD_TYPE=Release -DRIGID_CARGO_TARGET_DIR="$RIGID_CARGO_TARGET_DIR" > /dev/null
cmake --build build/release --target rigid-optimize -j "$(nproc)" > /dev/null
venv=build/python-solver-bench-venv
[ -x "$venv/bin/python" ] || python3 -m venv "$venv"
"$venv/bin/pip" install -q --disable-pip-version-check "gtsam==4.3.0" numpy cffi
"$venv/bin/pip" install -q --disable-pip-version-check --force-reinstall --no-deps ./python
"$venv/bin/python" python/bench/solver.py build/release/rigid-optimize "$graph" "$runs" --write
