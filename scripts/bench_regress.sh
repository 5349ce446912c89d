#!/usr/bin/env bash
# Times this tree's rigid against an earlier commit's, row by row, in one
# process: bench_ab (bench_vs_mrpt's rows with the base build in the first
# column) calls both shared libraries through pointers, alternating 420 short
# rounds per side, and is run RUNS times; each side keeps its best round.
#   bash scripts/bench_regress.sh BASE_REV [RUNS] [ROW_SUBSTRING]
# (RUNS = 0 only builds, for scripts/bench_count.sh --ab). Prints `operation | base ns | new ns | new/base`, then the worst row.
set -euo pipefail
cd "$(dirname "$0")/.."
base=${1:?usage: bench_regress.sh BASE_REV [RUNS] [ROW_SUBSTRING]}
runs=${2:-3}
source scripts/lib/packages.sh
ensure_packages cmake g++ libmrpt-poses-dev libeigen3-dev
rev=$(git rev-parse --verify "$base^{commit}")
src=build/regress/src-$rev
if [ ! -d "$src" ]; then
  git worktree add --detach "$src" "$rev"
fi
cargo build --release --locked --manifest-path "$src/Cargo.toml" --target-dir build/regress/target-$rev
cargo build --release --locked
cmake -S . -B build/bench -DCMAKE_BUILD_TYPE=Release -DRIGID_CARGO_TARGET_DIR="$PWD/target"
cmake --build build/bench --target bench_ab -j "$(nproc)"
export RIGID_AB_BASE="$PWD/build/regress/target-$rev/release/librigid.so"
export RIGID_AB_NEW="$PWD/target/release/librigid.so"
[ "$runs" -gt 0 ] || exit 0
[ -n "${3:-}" ] && export RIGID_BENCH_ONLY="$3"
for k in $(seq "$runs"); do ./build/bench/bench_ab; done | python3 -c '
import sys
best = {}
for line in sys.stdin:
    c = [x.strip() for x in line.split("|")]
    if len(c) == 4 and c[1] != "base ns":
        b, n = best.get(c[0], (1e300, 1e300))
        best[c[0]] = (min(b, float(c[1])), min(n, float(c[2])))
print("%-62s | %9s | %9s | new/base" % ("operation", "base ns", "new ns"))
for op, (b, n) in best.items():
    print(f"{op:<62} | {b:9.2f} | {n:9.2f} | {n / b:8.3f}")
op, (b, n) = max(best.items(), key=lambda kv: kv[1][1] / kv[1][0])
print(f"worst: {op} {n / b:.3f}")
'
