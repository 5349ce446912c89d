#!/usr/bin/env bash
# The three sub-millisecond files of docs/solver.md (tinyGrid3D,
# pose3example, pose3example-grid): rigid's defaults and Ceres 2.1's
# pose_graph_3d alternated RUNS times (default 21), each solve the first in
# its own process (benches/pose_graph_peers.cpp): the ratio of the median
# times, and the median of the ratios of each run's pair (the two solves
# next to each other in time, under the same load). On a noisy machine this
# is steadier than the table of scripts/pose_graph_bench.sh, which runs
# each solver 3 times in a row.
# Prints; writes nothing. Not part of the test command.
#
#   scripts/pose_graph_tiny.sh [RUNS] [DATA_DIR]
set -euo pipefail
cd "$(dirname "$0")/.."
source scripts/lib/packages.sh
ensure_packages cmake g++ pkg-config python3 libmrpt-poses-dev libmrpt-graphslam-dev libceres-dev libeigen3-dev
runs=${1:-21}
data=${2:-../shared/data/pose-graphs}
b=build/pose-graph-bench
cmake -S . -B "$b" -DCMAKE_BUILD_TYPE=Release -DRIGID_CARGO_TARGET_DIR="$PWD/target" > /dev/null
cmake --build "$b" --target pose_graph_peers -j "$(nproc)" > /dev/null
times="$(mktemp)"
trap 'rm -f "$times"' EXIT
for g in tinyGrid3D pose3example pose3example-grid; do
  f="$data/$g.g2o"
  [ -f "$f" ] || f="$data/$g.txt"
  for _ in $(seq "$runs"); do
    for s in rigid ceres; do
      echo "$g $s $("$b/pose_graph_peers" "$f" "$s" 2> /dev/null | cut -d' ' -f4)" >> "$times"
    done
  done
done
python3 - "$times" "$runs" <<'PY'
import statistics, sys
t = {}
for line in open(sys.argv[1]):
    g, s, secs = line.split()
    t.setdefault((g, s), []).append(float(secs))
print(f"median of {sys.argv[2]} alternated single-solve processes")
for g in ("tinyGrid3D", "pose3example", "pose3example-grid"):
    rs, cs = t[(g, "rigid")], t[(g, "ceres")]
    r, c = statistics.median(rs), statistics.median(cs)
    paired = statistics.median(a / b for a, b in zip(rs, cs))
    print(f"{g:18s} rigid {r * 1e6:8.1f} us  ceres {c * 1e6:8.1f} us  rigid / ceres {r / c:.3f}  paired {paired:.3f}")
PY
