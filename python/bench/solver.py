"""The solver from Python beside rigid-optimize and GTSAM's Python LM, for
scripts/python_solver_bench.sh (not part of the test command).

    python solver.py RIGID_OPTIMIZE GRAPH.g2o RUNS [--write]

Each run starts a fresh process per solver, in turn: `rigid.read_g2o(GRAPH)`
then `optimize()` with the defaults (the time of `optimize`, the file read
apart), `rigid-optimize GRAPH` (the solve time it prints), and
benches/pose_graph_gtsam.py's GTSAM 4.3 LM with its defaults (the solve
time it prints). The medians over RUNS; `--write` puts the table into
docs/python.md between its `python-solver` markers.
"""
from __future__ import annotations

import datetime
import os
import platform
import re
import statistics
import subprocess
import sys
from pathlib import Path
from typing import Dict, List, Tuple

ROOT = Path(__file__).resolve().parents[2]
PY_RIGID = """
import sys, time, rigid
t0 = time.perf_counter(); p = rigid.read_g2o(sys.argv[1]); t1 = time.perf_counter()
s = p.optimize(); t2 = time.perf_counter()
print(t1 - t0, t2 - t1, s.final_cost, s.iterations, s.stop_reason)
"""


def run(cmd: List[str]) -> str:
    env = dict(os.environ, OMP_NUM_THREADS="1")
    return subprocess.run(cmd, check=True, capture_output=True, text=True, env=env).stdout


def one_round(cli: str, graph: str) -> Dict[str, Tuple[float, str]]:
    out: Dict[str, Tuple[float, str]] = {}
    read, solve, cost, its, stop = run([sys.executable, "-c", PY_RIGID, graph]).split()
    out["python"] = (float(solve), f"χ² {2 * float(cost):.6f}, {its} iterations ({stop}); read_g2o {float(read):.3f} s")
    text = run([cli, graph])
    m = re.search(r"final chi2 ([0-9.e+]+) after (\d+) iterations.*?, ([0-9.]+) s;", text)
    if not m:
        raise SystemExit(f"rigid-optimize: no final line in\n{text}")
    out["cli"] = (float(m.group(3)), f"χ² {float(m.group(1)):.6f}, {m.group(2)} iterations")
    sol = str(ROOT / "build" / "python-solver-bench" / "gtsam-solution.g2o")
    name, its, secs, _kib = run([sys.executable, str(ROOT / "benches" / "pose_graph_gtsam.py"), graph, "lm", sol]).split()
    out["gtsam"] = (float(secs), f"{its} iterations")
    return out


def main() -> int:
    cli, graph, runs = sys.argv[1], sys.argv[2], int(sys.argv[3])
    (ROOT / "build" / "python-solver-bench").mkdir(parents=True, exist_ok=True)
    times: Dict[str, List[float]] = {"python": [], "cli": [], "gtsam": []}
    notes: Dict[str, str] = {}
    for _ in range(runs):
        for k, (t, note) in one_round(cli, graph).items():
            times[k].append(t)
            notes[k] = note
    med = {k: statistics.median(v) for k, v in times.items()}
    rows = [
        ("rigid `read_g2o(...).optimize()`", med["python"], notes["python"]),
        ("rigid-optimize (the C tool)", med["cli"], notes["cli"]),
        ("GTSAM 4.3 Python `LevenbergMarquardtOptimizer`", med["gtsam"], notes["gtsam"]),
    ]
    lines = [
        f"Written by `bash scripts/python_solver_bench.sh` on {datetime.date.today().isoformat()}, "
        f"commit `{run(['git', '-C', str(ROOT), 'rev-parse', '--short', 'HEAD']).strip()}`, "
        f"{platform.machine()} ({os.cpu_count()} cores), Python {platform.python_version()}: "
        f"`{Path(graph).name}`, each solver in its own process, one thread, median of {runs} runs.",
        "",
        "| solver | solve s | / Python | result |",
        "|---|---:|---:|---|",
    ]
    for name, t, note in rows:
        lines.append(f"| {name} | {t:.4f} | {t / med['python']:.2f} | {note} |")
    lines += ["", f"Python / rigid-optimize {med['python'] / med['cli']:.2f}; "
              f"Python / GTSAM {med['python'] / med['gtsam']:.2f}."]
    table = "\n".join(lines)
    print(table)
    if "--write" in sys.argv:
        doc = ROOT / "docs" / "python.md"
        text = doc.read_text()
        begin, end = "<!-- python-solver: begin -->", "<!-- python-solver: end -->"
        if begin not in text:
            raise SystemExit(f"docs/python.md: no {begin}")
        head, rest = text.split(begin, 1)
        tail = rest.split(end, 1)[1]
        doc.write_text(head + begin + "\n" + table + "\n" + end + tail)
        print("wrote docs/python.md")
    return 0


if __name__ == "__main__":
    sys.exit(main())
