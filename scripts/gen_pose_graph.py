#!/usr/bin/env python3
"""Synthetic SE(3) pose graphs with known ground truth, for the §10 solver's
tests and benchmarks (standard library only, fixed seeds: the same command
writes the same bytes).

  sphere: rings of poses on a sphere (50 x 50 for 2,500 poses), odometry
          along each ring and from ring to ring, a loop closure from each
          pose to the pose below it in the previous ring (~2 edges a pose).
  grid:   a snake path over a square grid on a wavy surface (100 x 100 for
          10,000 poses), odometry along the path, a loop closure from each
          pose to its neighbour in the previous row (~2 edges a pose).

Each measurement is the true relative pose Z = Ti^-1 Tj perturbed on the
right, Z·exp(n), n ~ N(0, diag(st², st², st², sr², sr², sr²)) in rigid's
(t, ω) order, so the information of rigid's residual log(Z^-1 Xi^-1 Xj) is
diag(st^-2, sr^-2) exactly. The initial estimate composes the noisy
odometry from the first pose (the drift is the large initial error).

g2o output: VERTEX_SE3:QUAT (initial estimate), EDGE_SE3:QUAT with g2o's
information, whose rotation block is for q_v ≈ ω/2 (4x rigid's), FIX 0.
TORO output: VERTEX3 x y z roll pitch yaw, EDGE3 with the 21 entries in
translation-first order (MRPT's reading). --no-vertices leaves the vertices
out (the reader composes the odometry). --truth writes the ground truth in
the same format.

Usage: gen_pose_graph.py sphere|grid [--poses N] [--seed S] [--sigma-t ST]
       [--sigma-r SR] [--format g2o|toro] [--no-vertices] [--truth FILE] -o FILE
"""
import argparse
import math
import random


def matmul(a, b):
    return [[sum(a[i][k] * b[k][j] for k in range(3)) for j in range(3)] for i in range(3)]


def matvec(a, v):
    return [sum(a[i][k] * v[k] for k in range(3)) for i in range(3)]


def transpose(a):
    return [[a[j][i] for j in range(3)] for i in range(3)]


def hat(w):
    return [[0.0, -w[2], w[1]], [w[2], 0.0, -w[0]], [-w[1], w[0], 0.0]]


def so3_exp(w):
    """Rodrigues; returns (R, V) with V the SE(3) exp's left Jacobian."""
    th = math.sqrt(sum(c * c for c in w))
    k = hat(w)
    k2 = matmul(k, k)
    if th < 1e-8:
        a, b, c = 1.0, 0.5, 1.0 / 6.0
    else:
        a, b, c = math.sin(th) / th, (1 - math.cos(th)) / th**2, (th - math.sin(th)) / th**3
    eye = [[1.0 if i == j else 0.0 for j in range(3)] for i in range(3)]
    r = [[eye[i][j] + a * k[i][j] + b * k2[i][j] for j in range(3)] for i in range(3)]
    v = [[eye[i][j] + b * k[i][j] + c * k2[i][j] for j in range(3)] for i in range(3)]
    return r, v


def compose(p, q):
    (ra, ta), (rb, tb) = p, q
    return matmul(ra, rb), [x + y for x, y in zip(matvec(ra, tb), ta)]


def inverse(p):
    r, t = p
    rt = transpose(r)
    return rt, [-x for x in matvec(rt, t)]


def se3_exp(xi):
    r, v = so3_exp(xi[3:])
    return r, matvec(v, xi[:3])


def ypr_pose(x, y, z, yaw, pitch, roll):
    cy, sy, cp, sp, cr, sr = (math.cos(yaw), math.sin(yaw), math.cos(pitch),
                              math.sin(pitch), math.cos(roll), math.sin(roll))
    r = [[cy * cp, cy * sp * sr - sy * cr, cy * sp * cr + sy * sr],
         [sy * cp, sy * sp * sr + cy * cr, sy * sp * cr - cy * sr],
         [-sp, cp * sr, cp * cr]]
    return r, [x, y, z]


def quaternion(r):
    """(qx, qy, qz, qw) with qw >= 0 (Shepperd's method)."""
    tr = r[0][0] + r[1][1] + r[2][2]
    if tr > 0:
        s = math.sqrt(tr + 1.0) * 2
        q = [(r[2][1] - r[1][2]) / s, (r[0][2] - r[2][0]) / s, (r[1][0] - r[0][1]) / s, 0.25 * s]
    elif r[0][0] > r[1][1] and r[0][0] > r[2][2]:
        s = math.sqrt(1.0 + r[0][0] - r[1][1] - r[2][2]) * 2
        q = [0.25 * s, (r[0][1] + r[1][0]) / s, (r[0][2] + r[2][0]) / s, (r[2][1] - r[1][2]) / s]
    elif r[1][1] > r[2][2]:
        s = math.sqrt(1.0 + r[1][1] - r[0][0] - r[2][2]) * 2
        q = [(r[0][1] + r[1][0]) / s, 0.25 * s, (r[1][2] + r[2][1]) / s, (r[0][2] - r[2][0]) / s]
    else:
        s = math.sqrt(1.0 + r[2][2] - r[0][0] - r[1][1]) * 2
        q = [(r[0][2] + r[2][0]) / s, (r[1][2] + r[2][1]) / s, 0.25 * s, (r[1][0] - r[0][1]) / s]
    n = math.sqrt(sum(c * c for c in q))
    q = [c / n for c in q]
    return [-c for c in q] if q[3] < 0 else q


def roll_pitch_yaw(r):
    pitch = math.atan2(-r[2][0], math.hypot(r[0][0], r[1][0]))
    return math.atan2(r[2][1], r[2][2]), pitch, math.atan2(r[1][0], r[0][0])


def sphere(n):
    rings = max(2, round(math.sqrt(n)))
    per = n // rings
    radius = per / (2 * math.pi)
    poses, edges = [], []
    for ring in range(rings):
        pitch = -math.pi / 2 + math.pi * (ring + 0.5) / rings
        for i in range(per):
            yaw = 2 * math.pi * i / per
            c = radius * math.cos(pitch)
            poses.append(ypr_pose(c * math.cos(yaw), c * math.sin(yaw), radius * math.sin(pitch),
                                  yaw + math.pi / 2, 0.0, pitch))
    for k in range(len(poses) - 1):
        edges.append((k, k + 1))
    for ring in range(1, rings):
        for i in range(per):
            edges.append((ring * per + i, (ring - 1) * per + i))
    return poses, edges


def grid(n):
    side = max(2, round(math.sqrt(n)))
    poses, order = [], {}
    for row in range(side):
        cols = range(side) if row % 2 == 0 else range(side - 1, -1, -1)
        for col in cols:
            z = 0.5 * math.sin(col / 7.0) * math.cos(row / 9.0)
            yaw = 0.0 if row % 2 == 0 else math.pi
            order[(row, col)] = len(poses)
            poses.append(ypr_pose(float(col), float(row), z, yaw, 0.05 * math.sin(row / 5.0),
                                  0.05 * math.cos(col / 5.0)))
    edges = [(k, k + 1) for k in range(len(poses) - 1)]
    for row in range(1, side):
        for col in range(side):
            edges.append((order[(row, col)], order[(row - 1, col)]))
    return poses, edges


def fmt(v):
    return repr(float(v))


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("shape", choices=["sphere", "grid"])
    ap.add_argument("--poses", type=int, default=2500)
    ap.add_argument("--seed", type=int, default=1)
    ap.add_argument("--sigma-t", type=float, default=0.05)
    ap.add_argument("--sigma-r", type=float, default=0.01)
    ap.add_argument("--format", choices=["g2o", "toro"], default="g2o")
    ap.add_argument("--no-vertices", action="store_true")
    ap.add_argument("--truth")
    ap.add_argument("-o", "--output", required=True)
    a = ap.parse_args()
    rng = random.Random(a.seed)
    truth, pairs = (sphere if a.shape == "sphere" else grid)(a.poses)
    st, sr = a.sigma_t, a.sigma_r
    meas = []
    for i, j in pairs:
        z = compose(inverse(truth[i]), truth[j])
        n = [rng.gauss(0, st) for _ in range(3)] + [rng.gauss(0, sr) for _ in range(3)]
        meas.append((i, j, compose(z, se3_exp(n))))
    # The initial estimate: the odometry (edges k -> k+1) composed.
    init = [truth[0]]
    for i, j, z in meas[: len(truth) - 1]:
        init.append(compose(init[-1], z))
    it, ir = st ** -2, sr ** -2

    def write(path, poses, vertices):
        with open(path, "w") as f:
            if a.format == "g2o":
                if vertices:
                    for k, (r, t) in enumerate(poses):
                        f.write(f"VERTEX_SE3:QUAT {k} " + " ".join(map(fmt, t + quaternion(r))) + "\n")
                # g2o's rotation information is for q_v ≈ ω/2.
                diag = [it, it, it, 4 * ir, 4 * ir, 4 * ir]
            else:
                if vertices:
                    for k, (r, t) in enumerate(poses):
                        f.write(f"VERTEX3 {k} " + " ".join(map(fmt, t + list(roll_pitch_yaw(r)))) + "\n")
                diag = [it, it, it, ir, ir, ir]
            upper = [diag[r] if r == c else 0.0 for r in range(6) for c in range(r, 6)]
            for i, j, (r, t) in meas:
                tag = "EDGE_SE3:QUAT" if a.format == "g2o" else "EDGE3"
                rot = quaternion(r) if a.format == "g2o" else list(roll_pitch_yaw(r))
                f.write(f"{tag} {i} {j} " + " ".join(map(fmt, t + rot + upper)) + "\n")
            if a.format == "g2o":
                f.write("FIX 0\n")

    write(a.output, init, not a.no_vertices)
    if a.truth:
        write(a.truth, truth, True)


if __name__ == "__main__":
    main()
