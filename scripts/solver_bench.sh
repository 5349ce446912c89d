#!/usr/bin/env bash
# The §10 solver beside MRPT 2.5.8's graphslam and Ceres 2.1 (Debian), on
# our generated sphere (2,500 poses; not the public sphere2500, which
# scripts/pose_graph_bench.sh runs) and grid (10,000 poses), their
# information in g2o's own convention: final chi² under rigid's cost,
# iterations, wall time of the solve and peak RSS, each solver in its own
# process, the median of RUNS runs (default 3); then PnP of 100 points and
# registration of 10⁴ points beside Ceres. Rewrites the tables of
# docs/solver.md. About 5 minutes on 2 cores.
#
# Usage: scripts/solver_bench.sh [RUNS]
set -euo pipefail
cd "$(dirname "$0")/.."
source scripts/lib/packages.sh
ensure_packages cmake g++ pkg-config python3 libmrpt-poses-dev libmrpt-graphslam-dev libceres-dev libeigen3-dev
runs=${1:-3}
b=build/solver-bench
cmake -S . -B "$b" -DCMAKE_BUILD_TYPE=Release -DRIGID_CARGO_TARGET_DIR="$PWD/target" > /dev/null
cmake --build "$b" --target pose_graph_peers rigid-optimize -j "$(nproc)" > /dev/null
mkdir -p "$b/graphs"
python3 scripts/gen_pose_graph.py sphere --poses 2500 -o "$b/graphs/gen-sphere2500.g2o"
python3 scripts/gen_pose_graph.py grid --poses 10000 -o "$b/graphs/gen-grid10000.g2o"
out="$b/results.txt"
: > "$out"
for g in gen-sphere2500 gen-grid10000; do
  for s in rigid rigid-lm ceres mrpt; do
    for _ in $(seq "$runs"); do
      echo "$g $("$b/pose_graph_peers" "$b/graphs/$g.g2o" "$s" g2o 2> /dev/null)" | tee -a "$out"
    done
  done
  # Where rigid's time goes, from its own report.
  "$b/rigid-optimize" "$b/graphs/$g.g2o" --information g2o --quiet | sed -n "s/^time: /$g time: /p" | tee -a "$out"
done
"$b/pose_graph_peers" pnp 100 500 | tee -a "$out"
"$b/pose_graph_peers" register 10000 20 | tee -a "$out"
python3 - "$out" "bash scripts/solver_bench.sh $runs" <<'PY'
import datetime, platform, re, statistics, subprocess, sys
from pathlib import Path

results, command = sys.argv[1], sys.argv[2]
doc = Path("docs/solver.md")
rows, times, single = {}, {}, []
for line in Path(results).read_text().splitlines():
    f = line.split()
    if len(f) == 6 and f[1] in ("rigid", "rigid-lm", "ceres", "mrpt"):
        rows.setdefault((f[0], f[1]), []).append((float(f[2]), int(f[3]), float(f[4]), int(f[5])))
    elif " time: " in line:
        g, t = line.split(" time: ", 1)
        times[g] = t
    elif line.startswith(("pnp", "register")):
        single.append(line)
names = {"rigid": "rigid (defaults)", "rigid-lm": "rigid LM", "ceres": "Ceres 2.1", "mrpt": "MRPT 2.5.8"}
table = ["| problem | solver | final χ² | iterations | time (s) | peak RSS (MiB) | time / rigid |",
         "|---|---|---:|---:|---:|---:|---:|"]
for g in ("gen-sphere2500", "gen-grid10000"):
    lm = statistics.median(r[2] for r in rows[(g, "rigid")])
    best = min(r[0] for s in names for r in rows[(g, s)])
    for s in names:
        rs = rows[(g, s)]
        chi2, its = rs[0][0], rs[0][1]
        t = statistics.median(r[2] for r in rs)
        mem = max(r[3] for r in rs) / 1024
        table.append(f"| {g} | {names[s]} | {chi2:.6f} ({chi2 / best - 1:+.1e}) | {its} | {t:.3f} | {mem:.1f} | {t / lm:.2f} |")
cpu = next((l.split(":", 1)[1].strip() for l in open("/proc/cpuinfo") if l.startswith("model name")), "?")
rev = subprocess.run(["git", "rev-parse", "--short", "HEAD"], capture_output=True, text=True).stdout.strip()
stamp = (f"Written by `{command}` on {datetime.date.today().isoformat()}, commit `{rev}`, "
         f"{platform.machine()} ({cpu}), {subprocess.run(['nproc'], capture_output=True, text=True).stdout.strip()} cores.")
def per_iteration(g, t):
    its = rows[(g, "rigid")][0][1]
    parts = dict(re.findall(r"(\w+) ([0-9.]+) s", t))
    each = ", ".join(f"{k} {1e3 * float(v) / its:.1f} ms" for k, v in parts.items() if k not in ("symbolic", "initialize"))
    return f"{t}; per iteration ({its}): {each}"
where = "\n".join(f"- {g}: {per_iteration(g, t)}" for g, t in times.items())
body = "\n".join([stamp, "", *table, "", "Where rigid's time goes (its own summary; the initialization and the symbolic analysis, with the AMD ordering, are once per solve):", "", where, "",
                  "Single-pose estimation, per solve:", "", *[f"- {s}" for s in single]])
text = doc.read_text()
head, rest = text.split("<!-- begin solver-bench -->", 1)
_, tail = rest.split("<!-- end solver-bench -->", 1)
doc.write_text(head + "<!-- begin solver-bench -->\n" + body + "\n<!-- end solver-bench -->" + tail)
print(f"wrote {doc}")
PY
