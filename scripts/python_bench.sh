#!/usr/bin/env bash
# Measures the Python package beside its peers and rewrites the two tables of
# docs/python.md: speed against sophuspy, scipy, numpy and pytransform3d
# (python/bench/bench.py), accuracy against mpmath beside scipy and
# pytransform3d (python/bench/peers.py). Not part of the test command.
#
#   scripts/python_bench.sh [--quick]
set -euo pipefail
cd "$(dirname "$0")/.."
source scripts/lib/packages.sh
ensure_packages python3 python3-venv python3-dev
export RIGID_CARGO_TARGET_DIR="${RIGID_CARGO_TARGET_DIR:-$PWD/target}"
venv=build/python-bench-venv
rm -rf "$venv"
python3 -m venv "$venv"
"$venv/bin/pip" install -q --disable-pip-version-check ./python -r python/requirements-bench.txt
cd python/bench
../../"$venv"/bin/python peers.py --write
../../"$venv"/bin/python bench.py --write "$@"
