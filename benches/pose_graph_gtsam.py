"""One pose-graph solve by GTSAM (the pip wheel), for scripts/pose_graph_bench.sh.

    python pose_graph_gtsam.py FILE.g2o lm|gn|lm-init SOLUTION.g2o

FILE is read by gtsam.readG2o (its information on the rotation's log, as
GTSAM reads every g2o file), the first vertex held by a constrained prior
(GTSAM's examples anchor the gauge so), then solved with GTSAM's default
LevenbergMarquardtParams or GaussNewtonParams, one thread, at most 1000
iterations; lm-init first replaces the start by InitializePose3 (the
chordal relaxation, then a Gauss-Newton step on the translations). Writes
the solution's vertices to SOLUTION for pose_graph_peers to score
under rigid's cost, and prints `gtsam-MODE ITERATIONS SECONDS PEAK_KIB`
(seconds of the solve, the initialization included; file reading excluded).
"""

import os
import resource
import sys
import time

os.environ.setdefault("OMP_NUM_THREADS", "1")
import gtsam  # noqa: E402


def write_vertices(values, path: str) -> None:
    """The poses of `values` as g2o vertices, every number to 17 digits
    (gtsam.writeG2o rounds them to 6)."""
    with open(path, "w") as f:
        for key in sorted(values.keys()):
            x = values.atPose3(key)
            t, q = x.translation(), x.rotation().toQuaternion()
            fields = [t[0], t[1], t[2], q.x(), q.y(), q.z(), q.w()]
            f.write(f"VERTEX_SE3:QUAT {key} " + " ".join(f"{v:.17g}" for v in fields) + "\n")


def main() -> int:
    path, mode, out = sys.argv[1:4]
    graph, initial = gtsam.readG2o(path, True)
    first = min(initial.keys())
    graph.add(gtsam.PriorFactorPose3(first, initial.atPose3(first), gtsam.noiseModel.Constrained.All(6)))
    t0 = time.perf_counter()
    if mode == "lm-init":
        initial = gtsam.InitializePose3.initialize(graph, initial, False)
    if mode.startswith("lm"):
        params = gtsam.LevenbergMarquardtParams()
        params.setMaxIterations(1000)
        optimizer = gtsam.LevenbergMarquardtOptimizer(graph, initial, params)
    else:
        params = gtsam.GaussNewtonParams()
        params.setMaxIterations(1000)
        optimizer = gtsam.GaussNewtonOptimizer(graph, initial, params)
    result = optimizer.optimize()
    seconds = time.perf_counter() - t0
    write_vertices(result, out)
    kib = resource.getrusage(resource.RUSAGE_SELF).ru_maxrss
    print(f"gtsam-{mode} {optimizer.iterations()} {seconds:.6f} {kib}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
