"""Speed of the Python package beside sophuspy, scipy, numpy and pytransform3d,
same inputs, one run; writes the table of docs/python.md ("Speed").

    bash scripts/python_bench.sh        # makes the venv with the peers, runs this

Per call: the best of 15 rounds of a timeit loop, rigid and its peers
round-robin in each round; batches: the best of 7 runs.
Ratios are rigid's time over the peer's (below 1: rigid is faster).
"""
import argparse
import math
import sys
import timeit

import numpy as np

import rigid

from _doc import write_section


def per_call(f, number=100_000, repeat=7):
    return min(timeit.repeat(f, number=number, repeat=repeat)) / number


def race(fs, number, repeat=15):
    """Per-call times of the callables `fs`, measured round-robin (the best of
    `repeat` rounds each), so that every one sees the same machine."""
    best = [math.inf] * len(fs)
    for _ in range(repeat):
        for i, f in enumerate(fs):
            best[i] = min(best[i], timeit.timeit(f, number=number) / number)
    return best


def per_batch(f, repeat=7):
    return min(timeit.repeat(f, number=1, repeat=repeat))


def fmt_time(t):
    return f"{t * 1e9:.0f} ns" if t < 1e-5 else f"{t * 1e3:.2f} ms"


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--write", action="store_true", help="rewrite the table in docs/python.md")
    ap.add_argument("--quick", action="store_true", help="fewer repeats (a smoke run)")
    args = ap.parse_args()
    number = 10_000 if args.quick else 100_000
    import sophuspy as sp
    from scipy.spatial.transform import Rotation
    import pytransform3d.trajectories as ptr

    rng = np.random.default_rng(1)
    a = rigid.Pose3D(1.0, -2.0, 0.5, 0.4, -0.3, 1.2)
    b = rigid.Pose3D(-0.3, 0.8, 2.0, -1.1, 0.2, 0.7)
    sa, sb = sp.SE3(a.as_matrix()), sp.SE3(b.as_matrix())
    ra, rb = Rotation.from_matrix(a.rotation_matrix), Rotation.from_matrix(b.rotation_matrix)
    p = np.array([0.3, -1.2, 2.5])
    ta = a.translation
    rows = []

    def row(what, ours, peers):
        best = min(peers, key=lambda kv: kv[1])
        cells = " · ".join(f"{name} {fmt_time(t)}" for name, t in peers)
        rows.append(f"| {what} | {fmt_time(ours)} | {cells} | {ours / best[1]:.2f} ({best[0]}) |")

    # per call, round-robin against the peers
    assert np.allclose((a + b).as_matrix(), (sa * sb).matrix(), atol=1e-12)
    assert np.allclose(a + p, sa * p, atol=1e-12)
    assert np.allclose((-a).as_matrix(), sa.inverse().matrix(), atol=1e-12)
    xi = np.array([0.3, -0.2, 0.5, 0.1, 0.4, -0.3])
    cases = [
        ("pose ⊕ pose: `a + b`", lambda: a + b,
         [("sophuspy `SE3 * SE3`", lambda: sa * sb), ("scipy `Rotation * Rotation`", lambda: ra * rb)]),
        ("pose ⊕ point: `a + p`", lambda: a + p,
         [("sophuspy `SE3 * p`", lambda: sa * p), ("scipy `r.apply(p) + t`", lambda: ra.apply(p) + ta)]),
        ("inverse: `-a`", lambda: -a,
         [("sophuspy `inverse()`", lambda: sa.inverse()), ("scipy `r.inv()`", lambda: ra.inv())]),
        ("se(3) exp: `se3.exp(ξ)`", lambda: rigid.se3.exp(xi),
         [("sophuspy `SE3.exp`", lambda: sp.SE3.exp(xi))]),
        ("pose ⊕ pose: `a @ b`", lambda: a @ b, [("sophuspy `SE3 * SE3`", lambda: sa * sb)]),
        ("se(3) log: `se3.log(a)`", lambda: rigid.se3.log(a), [("sophuspy `log()`", lambda: sa.log())]),
    ]
    assert np.allclose(rigid.se3.log(a), sa.log(), atol=1e-12)
    for what, ours, peers in cases:
        times = race([ours] + [f for _, f in peers], number)
        row(what, times[0], [(name, t) for (name, _), t in zip(peers, times[1:])])

    # small batches: per call, round-robin against numpy
    r, t = a.rotation_matrix, a.translation
    for n in (10, 100, 1_000, 10_000):
        pts = rng.uniform(-10, 10, (n, 3))
        assert np.allclose(a + pts, pts @ r.T + t, atol=1e-12)
        times = race([lambda: a + pts, lambda: pts @ r.T + t], max(100, number // n))
        row(f"{n:,} points, `a + P`", times[0], [("numpy `P @ R.T + t`", times[1])])

    # batches
    n = 1_000_000
    pts = rng.uniform(-10, 10, (n, 3))
    out = np.empty_like(pts)
    r, t = a.rotation_matrix, a.translation
    assert np.allclose(a.compose_points(pts), pts @ r.T + t, atol=1e-12)
    numpy_t = per_batch(lambda: pts @ r.T + t)
    scipy_t = per_batch(lambda: ra.apply(pts) + t)
    row(f"{n:,} points, `a.compose_points(P, out=out)`", per_batch(lambda: a.compose_points(pts, out=out)),
        [("numpy `P @ R.T + t`", numpy_t), ("scipy `r.apply(P) + t`", scipy_t)])
    row(f"{n:,} points, `a + P` (allocates)", per_batch(lambda: a + pts),
        [("numpy `P @ R.T + t`", numpy_t), ("scipy `r.apply(P) + t`", scipy_t)])
    m = 100_000
    xis = np.concatenate([rng.uniform(-3, 3, (m, 3)), rng.uniform(-1, 1, (m, 3)) * 2.0], axis=1)
    pt_xi = np.ascontiguousarray(np.r_["1", xis[:, 3:], xis[:, :3]])
    poses = rigid.se3.exp_n(xis)
    mats = rigid.poses_to_matrices(poses)
    assert np.allclose(mats, ptr.transforms_from_exponential_coordinates(pt_xi), atol=1e-12)
    row(f"{m:,} tangents, `se3.exp_n`", per_batch(lambda: rigid.se3.exp_n(xis, out=poses)),
        [("pytransform3d `transforms_from_exponential_coordinates`",
          per_batch(lambda: ptr.transforms_from_exponential_coordinates(pt_xi))),
         ("sophuspy `SE3.exp` loop", per_batch(lambda: [sp.SE3.exp(v) for v in xis], repeat=1 if args.quick else 3))])
    logs = np.empty((m, 6))
    row(f"{m:,} poses, `se3.log_n`", per_batch(lambda: rigid.se3.log_n(poses, out=logs)),
        [("pytransform3d `exponential_coordinates_from_transforms`",
          per_batch(lambda: ptr.exponential_coordinates_from_transforms(mats)))])

    body = "\n".join([
        "| operation | rigid | peers | ratio (rigid / fastest peer) |",
        "|---|---:|---|---:|",
        *rows,
    ])
    print(body)
    if args.write:
        write_section("speed", "bash scripts/python_bench.sh", body)


if __name__ == "__main__":
    sys.exit(main())
