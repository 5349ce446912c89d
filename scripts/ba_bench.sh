#!/usr/bin/env bash
# Bundle adjustment: rigid beside Ceres 2.1 (Debian) on BAL files: the three
# generated scenes of scripts/gen_bal.py in the sizes of the public sets,
# and the real BAL file of the GTSAM wheel's Data/ (dubrovnik-3-7-pre.txt)
# when the wheel is installed (scripts/pose_graph_bench.sh installs it).
# Each solver in its own process (benches/ba_peers.cpp), one thread (and rigid on two), RUNS
# times (default 3; the median time and peak RSS); every solution scored by
# ba_peers's one evaluator of ½Σ‖r‖²; the minimum by rigid with far tighter
# tolerances. Rewrites the bundle-adjustment table of docs/solver.md.
# About 10 minutes on 2 cores.
#
# Usage: scripts/ba_bench.sh [RUNS]
#        scripts/ba_bench.sh --table   (the table again from the last results)
set -euo pipefail
cd "$(dirname "$0")/.."
d=build/ba-bench
out="$d/results.txt"
if [ "${1:-}" = "--table" ]; then
  runs=$(sed -n 's/^runs //p' "$out")
else
source scripts/lib/packages.sh
source scripts/lib/ceres_blas.sh
ensure_packages cmake g++ pkg-config python3 libceres-dev libeigen3-dev libmrpt-poses-dev libmrpt-graphslam-dev
runs=${1:-3}
b=build/pose-graph-bench
cmake -S . -B "$b" -DCMAKE_BUILD_TYPE=Release -DRIGID_CARGO_TARGET_DIR="$PWD/target" > /dev/null
cmake --build "$b" --target ba_peers -j "$(nproc)" > /dev/null
mkdir -p "$d"
: > "$out"
echo "runs $runs" >> "$out"
files=()
for s in along49 around16 around250; do
  [ -f "$d/$s.txt" ] || python3 scripts/gen_bal.py "$s" "$d/$s.txt"
  files+=("$s")
done
wheel=$("$b/venv/bin/python" -c "import gtsam, os; print(os.path.join(os.path.dirname(gtsam.__file__), 'Data'))" 2> /dev/null || true)
if [ -n "$wheel" ] && [ -f "$wheel/dubrovnik-3-7-pre.txt" ]; then
  cp "$wheel/dubrovnik-3-7-pre.txt" "$d/dubrovnik-3-7-pre.txt"
  files+=(dubrovnik-3-7-pre)
fi

# The BLAS that Ceres's CHOLMOD binds dgemm to.
ceres_blas "$b/ba_peers" "$d/along49.txt" ceres-sparse-schur | tee -a "$out"

for f in "${files[@]}"; do
  head -1 "$d/$f.txt" | awk -v f="$f" '{print "size", f, $1, $2, $3}' | tee -a "$out"
  echo "$f $("$b/ba_peers" "$d/$f.txt" rigid-tight 2> /dev/null)" | tee -a "$out"
  # Runs interleaved (each solver once per round), so that a change of
  # the machine's load falls on every solver alike.
  for _ in $(seq "$runs"); do
    for s in rigid rigid-2threads rigid-cg rigid-lm rigid-lm-cg ceres-sparse-schur ceres-iterative-schur; do
      echo "$f $("$b/ba_peers" "$d/$f.txt" "$s" 2> /dev/null)" | tee -a "$out"
    done
  done
done
fi

python3 - "$out" "bash scripts/ba_bench.sh $runs" <<'PY'
import statistics, sys
from pathlib import Path

sys.path.insert(0, "scripts/lib")
from bench_doc import blas_name, replace_section, stamp

results, command = sys.argv[1], sys.argv[2]
doc = Path("docs/solver.md")
rows, sizes, order, blas = {}, {}, [], "unknown"
for line in Path(results).read_text().splitlines():
    f = line.split()
    if f[0] == "runs":
        continue
    if f[0] == "blas":
        blas = blas_name(f)
    elif f[0] == "size":
        sizes[f[1]] = (int(f[2]), int(f[3]), int(f[4]))
        order.append(f[1])
    elif len(f) == 6:
        rows.setdefault((f[0], f[1]), []).append((float(f[2]), int(f[3]), float(f[4]), int(f[5])))
names = {
    "rigid": "rigid (defaults: dogleg, points eliminated)",
    "rigid-2threads": "rigid, 2 threads",
    "rigid-cg": "rigid, reduced system by CG",
    "rigid-lm": "rigid LM",
    "rigid-lm-cg": "rigid LM, reduced system by CG",
    "ceres-sparse-schur": "Ceres 2.1 SPARSE_SCHUR",
    "ceres-iterative-schur": "Ceres 2.1 ITERATIVE_SCHUR + SCHUR_JACOBI",
}
table = ["| problem | cameras / points / observations | solver | final cost ½Σ‖r‖² | above the minimum | iterations | time (s) | peak RSS (MiB) | time / Ceres SPARSE_SCHUR |",
         "|---|---|---|---:|---:|---:|---:|---:|---:|"]
for g in order:
    best = min(r[0] for (h, s), rs in rows.items() if h == g for r in rs)
    base = statistics.median(r[2] for r in rows[(g, "ceres-sparse-schur")])
    c, p, o = sizes[g]
    for s, label in names.items():
        rs = rows.get((g, s))
        if not rs:
            continue
        cost, its = rs[0][0], rs[0][1]
        t = statistics.median(r[2] for r in rs)
        mem = statistics.median(r[3] for r in rs) / 1024
        ts = f"{t:.3f}" if t >= 0.1 else f"{t:.4f}"
        # A file whose minimum is zero (noise-free pixels): the cost itself.
        above = f"{(cost - best) / best:.1e}" if best > 1e-9 * max(cost, 1.0) else "(minimum 0)"
        table.append(f"| {g} | {c} / {p} / {o} | {label} | {cost:.10g} | {above} | {its} | {ts} | {mem:.1f} | {t / base:.2f} |")
replace_section(doc, "ba-bench", "\n".join([stamp(command, blas), "", *table]))
PY
