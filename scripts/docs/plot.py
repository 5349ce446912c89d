#!/usr/bin/env python3
"""The pictures of the docs, from committed data (scripts/docs.sh runs it):
  docs/img/singularities.svg  error against the exact value near each
      singularity, rigid beside MRPT 2.5.8 and Eigen (CSV written by
      c_tests/mrpt/singularity_sweep.cpp from tests/data/singularity_reference.txt);
  docs/img/bench_ratios.svg   rigid / MRPT time per row of
      docs/data/bench_vs_mrpt.csv (written by scripts/bench.sh).
Usage: plot.py SWEEP_CSV BENCH_CSV OUT_DIR
"""
import csv
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

plt.rcParams["svg.hashsalt"] = "rigid"
FLOOR = 1e-17  # an error of exactly 0 is drawn here
PANELS = [
    ("ln0", "θ → 0: ln q", "relative error ‖Δω‖/‖ω‖", "θ"),
    ("lnneg", "θ → 0 with qr < 0: ln q", "rotation error of exp(ln q), max |ΔR|", "θ"),
    ("logpi", "θ → π: log R", "error ‖Δω‖ (rad)", "π − θ"),
    ("pitch", "pitch → ±90°: q → yaw, pitch, roll", "rotation error of R(ypr), max |ΔR|", "90° − |pitch| (rad)"),
]
STYLE = {"rigid": ("o-", "tab:blue"), "mrpt": ("s--", "tab:red"), "eigen": ("^:", "tab:green")}
LABEL = {"rigid": "rigid", "mrpt": "MRPT 2.5.8", "eigen": "Eigen 3.4"}


def save(fig, path):
    fig.savefig(path, format="svg", metadata={"Date": None, "Creator": None})
    plt.close(fig)


def singularities(path, out):
    rows = list(csv.DictReader(open(path)))
    fig, axes = plt.subplots(2, 2, figsize=(11, 8), constrained_layout=True)
    for ax, (family, title, ylabel, xlabel) in zip(axes.flat, PANELS):
        ks = sorted({float(r["k"]) for r in rows if r["family"] == family})
        dist = [10**-k for k in ks]
        for lib, (style, color) in STYLE.items():
            # The worst of the cases at each distance (pitch: +90° and −90°).
            worst = [max(float(r[lib]) for r in rows if r["family"] == family and float(r["k"]) == k) for k in ks]
            ax.loglog(dist, [max(e, FLOOR) for e in worst], style, color=color, label=LABEL[lib], ms=4)
        ax.axhline(2.22e-16, color="gray", lw=0.8)
        ax.text(0.98, 2.22e-16 * 1.6, "2.2e-16 (1 ulp of 1)", color="gray", fontsize=8, ha="right",
                transform=ax.get_yaxis_transform())
        ax.invert_xaxis()
        ax.set_title(title)
        ax.set_xlabel(xlabel + " (distance to the singularity)")
        ax.set_ylabel(ylabel)
        ax.set_ylim(FLOOR / 2, 10)
        ax.grid(True, which="major", alpha=0.3)
        ax.legend(loc="upper left", fontsize=8)
    fig.suptitle("Error against the exact value (mpmath, 80 digits) as the input approaches a singularity"
                 "\n(an error of exactly 0 is drawn at 1e-17)")
    save(fig, f"{out}/singularities.svg")


def bench(path, out):
    rows = list(csv.DictReader(open(path)))
    names = [r["operation"] for r in rows]
    ratios = [float(r["ratio"]) for r in rows]
    fig, ax = plt.subplots(figsize=(10, 0.22 * len(rows) + 1.5), constrained_layout=True)
    colors = ["tab:blue" if v < 1 else "tab:red" for v in ratios]
    ax.barh(range(len(rows)), ratios, color=colors)
    ax.set_xscale("log")
    ax.axvline(1.0, color="black", lw=0.8)
    ax.set_yticks(range(len(rows)), names, fontsize=6)
    ax.set_ylim(len(rows) - 0.5, -0.5)
    ax.set_xlabel("time rigid / time MRPT 2.5.8 (log; below 1: rigid faster)")
    ax.set_title("rigid beside MRPT, one run of scripts/bench.sh")
    ax.grid(True, axis="x", which="both", alpha=0.3)
    save(fig, f"{out}/bench_ratios.svg")


if __name__ == "__main__":
    if len(sys.argv) != 4:
        sys.exit(__doc__)
    singularities(sys.argv[1], sys.argv[3])
    bench(sys.argv[2], sys.argv[3])
