#!/usr/bin/env bash
# rigid beside GTSAM 4.3 (the pip wheel) and Ceres 2.1 (Debian) on the
# public 3D pose-graph benchmarks: SE-Sync's sphere2500, torus3D,
# parking-garage, sphere_bignoise_vertex3, smallGrid3D, tinyGrid3D, cubicle,
# and the GTSAM wheel's sphere2500.txt, pose3example.txt and
# pose3example-grid.txt, all read with the information on the rotation's
# log (how GTSAM, SE-Sync and Ceres's example read them). Each solver runs
# in its own process, one thread, RUNS times (default 3; the median time
# and peak RSS); every solution is scored by one evaluator, rigid's
# χ² of the file (benches/pose_graph_peers.cpp `eval`). Rewrites the table
# of docs/solver.md. About 10 minutes on 2 cores.
#
# Usage: scripts/pose_graph_bench.sh [RUNS] [DATA_DIR]
#   DATA_DIR: the benchmark files (default ../shared/data/pose-graphs; the
#   GTSAM files default to the wheel's own Data/ folder when missing there).
set -euo pipefail
cd "$(dirname "$0")/.."
source scripts/lib/packages.sh
source scripts/lib/ceres_blas.sh
ensure_packages cmake g++ pkg-config python3 python3-venv libmrpt-poses-dev libmrpt-graphslam-dev libceres-dev \
  libeigen3-dev
runs=${1:-3}
data=${2:-../shared/data/pose-graphs}
b=build/pose-graph-bench
cmake -S . -B "$b" -DCMAKE_BUILD_TYPE=Release -DRIGID_CARGO_TARGET_DIR="$PWD/target" > /dev/null
cmake --build "$b" --target pose_graph_peers rigid-optimize -j "$(nproc)" > /dev/null
venv="$b/venv"
[ -x "$venv/bin/python" ] || python3 -m venv "$venv"
"$venv/bin/python" -c "import gtsam" 2> /dev/null || "$venv/bin/pip" install -q "gtsam==4.3.0" numpy
gtsam_data=$("$venv/bin/python" -c "import gtsam, os; print(os.path.join(os.path.dirname(gtsam.__file__), 'Data'))")
mkdir -p "$b/graphs" "$b/solutions"
peers="$b/pose_graph_peers"
out="$b/results.txt"
: > "$out"

# Every file as a g2o file with vertices, on the log: the SE-Sync files as
# they are; the wheel's TORO sphere2500.txt (rotation-first, no vertices:
# posed by composing its edges) rewritten by rigid-optimize.
files=()
for g in sphere2500 torus3D parking-garage sphere_bignoise_vertex3 smallGrid3D tinyGrid3D cubicle; do
  cp "$data/$g.g2o" "$b/graphs/$g.g2o"
  files+=("$g")
done
src="$data/sphere2500-gtsam.txt"
[ -f "$src" ] || src="$gtsam_data/sphere2500.txt"
"$b/rigid-optimize" "$src" --format toro-rotation-first --init none -n 0 --accept-max-iterations -q \
  --output-format g2o -o "$b/graphs/sphere2500-gtsam.g2o" > /dev/null
files+=(sphere2500-gtsam)
for g in pose3example pose3example-grid; do
  src="$data/$g.txt"
  [ -f "$src" ] || src="$gtsam_data/$g.txt"
  cp "$src" "$b/graphs/$g.g2o"
  files+=("$g")
done

# The BLAS that Ceres's CHOLMOD binds dgemm to.
# (smallGrid3D: large enough for CHOLMOD's supernodal path, which calls it.)
ceres_blas "$peers" "$b/graphs/smallGrid3D.g2o" ceres | tee -a "$out"

for g in "${files[@]}"; do
  f="$b/graphs/$g.g2o"
  # A file rigid refuses (cubicle: information not positive semi-definite).
  if ! "$b/rigid-optimize" "$f" -q -n 0 --accept-max-iterations > "$b/refused.txt" 2>&1; then
    echo "$g refused $(tail -1 "$b/refused.txt")" | tee -a "$out"
    continue
  fi
  # The reference minimum: rigid from the chordal start, far tighter tolerances.
  echo "$g $("$peers" "$f" rigid-tight 2> /dev/null)" | tee -a "$out"
  for s in rigid rigid-file rigid-chordal rigid-lm ceres; do
    for _ in $(seq "$runs"); do
      echo "$g $("$peers" "$f" "$s" 2> /dev/null)" | tee -a "$out"
    done
  done
  for m in lm gn lm-init; do
    for _ in $(seq "$runs"); do
      line=$("$venv/bin/python" benches/pose_graph_gtsam.py "$f" "$m" "$b/solutions/$g-$m.g2o")
      read -r name its secs kib <<< "$line"
      chi2=$("$peers" "$f" eval "$b/solutions/$g-$m.g2o" | cut -d' ' -f2)
      echo "$g $name $chi2 $its $secs $kib" | tee -a "$out"
    done
  done
done
# SE-Sync's sphere2500, the whole rigid-optimize process (reading, the
# initialization, the solve, the output), the median of 5.
for _ in 1 2 3 4 5; do
  t0=$(date +%s.%N)
  "$b/rigid-optimize" "$b/graphs/sphere2500.g2o" -q -o "$b/solutions/sphere2500-rigid.g2o" > /dev/null
  t1=$(date +%s.%N)
  echo "process sphere2500 $(python3 -c "print($t1 - $t0)")" | tee -a "$out"
done

python3 - "$out" "bash scripts/pose_graph_bench.sh $runs" <<'PY'
import statistics, sys
from pathlib import Path

sys.path.insert(0, "scripts/lib")
from bench_doc import blas_name, replace_section, stamp

results, command = sys.argv[1], sys.argv[2]
doc = Path("docs/solver.md")
rows, refused, process, blas, order = {}, {}, [], "unknown", []
for line in Path(results).read_text().splitlines():
    f = line.split()
    if f[0] == "blas":
        blas = blas_name(f)
    elif f[0] == "process":
        process.append(float(f[2]))
    elif f[1] == "refused":
        refused[f[0]] = " ".join(f[2:])
        order.append(f[0])
    elif len(f) == 6:
        if f[0] not in order:
            order.append(f[0])
        rows.setdefault((f[0], f[1]), []).append((float(f[2]), int(f[3]), float(f[4]), int(f[5])))
names = {
    "rigid": "rigid (defaults: auto start, dogleg)",
    "rigid-file": "rigid, dogleg from the file's start",
    "rigid-chordal": "rigid, dogleg from the chordal start",
    "rigid-lm": "rigid LM (Marquardt damping), auto start",
    "gtsam-lm": "GTSAM 4.3 LM (defaults)",
    "gtsam-gn": "GTSAM 4.3 GN (defaults)",
    "gtsam-lm-init": "GTSAM 4.3 InitializePose3 + LM",
    "ceres": "Ceres 2.1 pose_graph_3d",
}
table = ["| problem | solver | final χ² | above the minimum | iterations | time (s) | peak RSS (MiB) | time / rigid |",
         "|---|---|---:|---:|---:|---:|---:|---:|"]
for g in order:
    if g in refused:
        table.append(f"| {g} | rigid | refused: {refused[g]} | | | | | |")
        continue
    best = min(r[0] for (h, s), rs in rows.items() if h == g for r in rs)
    base = statistics.median(r[2] for r in rows[(g, "rigid")])
    for s, label in names.items():
        rs = rows.get((g, s))
        if not rs:
            continue
        chi2, its = rs[0][0], rs[0][1]
        t = statistics.median(r[2] for r in rs)
        mem = statistics.median(r[3] for r in rs) / 1024
        above = (chi2 - best) / best
        ts = f"{t:.3f}" if t >= 0.1 else f"{t:.6f}"
        table.append(f"| {g} | {label} | {chi2:.10g} | {above:.1e} | {its} | {ts} | {mem:.1f} | {t / base:.2f} |")
body = "\n".join([stamp(command, blas), "", *table, "",
                  f"`rigid-optimize sphere2500.g2o -o OUT` (SE-Sync's file), the whole process: "
                  f"{statistics.median(process):.3f} s (median of {len(process)})."])
replace_section(doc, "pose-graph-bench", body)
PY
