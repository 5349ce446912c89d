#!/usr/bin/env bash
# MRPT 2.5.8's own SE(3) unit tests against Debian's MRPT and against
# rigid.hpp; writes the counts into docs/coverage.md. MRPT_SRC is a checkout
# of tag 2.5.8 of the public repository MRPT/mrpt (its test files stay there).
# Needs libmrpt-poses-dev, libgtest-dev and libeigen3-dev.
# Usage: scripts/mrpt_unittests.sh MRPT_SRC [--sanitize] [--no-write] [--only NAME]
set -euo pipefail
cd "$(dirname "$0")/.."
[ $# -ge 1 ] || { sed -n 2,6p "$0"; exit 2; }
cargo build --release --locked --lib
exec python3 scripts/mrpt_unittests.py "$@"
