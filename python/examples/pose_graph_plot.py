"""Optimizes a 3D pose graph with rigid's defaults and plots its positions
before and after, as GTSAM's Pose3SLAMExample does: SE-Sync's
sphere2500.g2o (information on the rotation's log), or any g2o file.

    python pose_graph_plot.py GRAPH.g2o [OUT.png]

Prints the χ² before and after and the solve's time; writes the picture
(docs/img/sphere2500.png is this script's, on SE-Sync's sphere2500)."""
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

import rigid  # noqa: E402


def positions(problem: rigid.Problem) -> np.ndarray:
    """The (N, 3) positions of the problem's poses."""
    poses = [problem.pose(k) for k in range(problem.num_variables)]
    return np.array([(x.x, x.y, x.z) for x in poses])


def main() -> None:
    if len(sys.argv) not in (2, 3):
        sys.exit(__doc__)
    graph, out = sys.argv[1], sys.argv[2] if len(sys.argv) == 3 else "pose_graph.png"
    problem = rigid.read_g2o(graph)
    before = positions(problem)
    summary = problem.optimize()
    after = positions(problem)
    print(f"{graph}: {problem.num_variables} poses, {problem.num_factors} edges; "
          f"chi2 {2 * summary.initial_cost:.6g} -> {2 * summary.final_cost:.6g} "
          f"in {summary.iterations} iterations, {summary.time_total:.3f} s ({summary.stop_reason})")
    fig = plt.figure(figsize=(10, 5))
    for k, (xyz, title) in enumerate([(before, "the file's start"), (after, "optimized (rigid's defaults)")]):
        ax = fig.add_subplot(1, 2, k + 1, projection="3d")
        ax.plot(xyz[:, 0], xyz[:, 1], xyz[:, 2], linewidth=0.4)
        ax.set_title(title)
        ax.set_box_aspect(np.ptp(after, axis=0))
    fig.suptitle(f"{graph.rsplit('/', 1)[-1]}: χ² {2 * summary.initial_cost:.4g} → {2 * summary.final_cost:.6g}")
    fig.tight_layout()
    fig.savefig(out, dpi=80)
    print("wrote", out)


if __name__ == "__main__":
    main()
