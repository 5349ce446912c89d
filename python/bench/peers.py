"""Accuracy of rigid, scipy's Rotation and pytransform3d against mpmath (80
digits, the textbook formula from the exact double inputs); writes the table
of docs/python.md ("Beside scipy and pytransform3d").

    bash scripts/python_bench.sh        # makes the venv with the peers, runs this

Each cell is the worst error over the family, in ulp of the largest
magnitude of the exact output. The singular families (θ → π, θ → 0, the
gimbal lock) read the committed tests/data/singularity_reference.txt.
"""
import argparse
import math
import warnings
from pathlib import Path

import mpmath as mp
import numpy as np
import pytransform3d.rotations as pr
import pytransform3d.transformations as pt
from scipy.spatial.transform import Rotation

import rigid

from _doc import write_section

mp.mp.dps = 80
EPS = np.finfo(float).eps
REFERENCE = Path(__file__).resolve().parents[2] / "tests" / "data" / "singularity_reference.txt"


def ulp(got, exact):
    got, exact = np.asarray(got, dtype=float), np.asarray(exact, dtype=float)
    if not np.isfinite(got).all():
        return math.inf
    return float(np.abs(got - exact).max() / (EPS * max(np.abs(exact).max(), 1e-300)))


def m_rot_ypr(y, p, r):
    y, p, r = mp.mpf(y), mp.mpf(p), mp.mpf(r)
    cy, sy, cp, sp, cr, sr = mp.cos(y), mp.sin(y), mp.cos(p), mp.sin(p), mp.cos(r), mp.sin(r)
    return [[cy * cp, cy * sp * sr - sy * cr, cy * sp * cr + sy * sr],
            [sy * cp, sy * sp * sr + cy * cr, sy * sp * cr - cy * sr],
            [-sp, cp * sr, cp * cr]]


def m_rot_quat(q):
    q = [mp.mpf(v) for v in q]
    n = mp.sqrt(sum(v * v for v in q))
    w, x, y, z = [v / n for v in q]
    return [[1 - 2 * (y * y + z * z), 2 * (x * y - w * z), 2 * (x * z + w * y)],
            [2 * (x * y + w * z), 1 - 2 * (x * x + z * z), 2 * (y * z - w * x)],
            [2 * (x * z - w * y), 2 * (y * z + w * x), 1 - 2 * (x * x + y * y)]]


def m_ypr_of(m):
    r = [[mp.mpf(v) for v in row] for row in m]
    return [mp.atan2(r[1][0], r[0][0]), mp.atan2(-r[2][0], mp.sqrt(r[0][0] ** 2 + r[1][0] ** 2)),
            mp.atan2(r[2][1], r[2][2])]


def m_se3_exp(xi):
    t = mp.matrix([mp.mpf(v) for v in xi[:3]])
    w = mp.matrix([mp.mpf(v) for v in xi[3:]])
    th = mp.sqrt(sum(v * v for v in w))
    k = mp.matrix([[0, -w[2], w[1]], [w[2], 0, -w[0]], [-w[1], w[0], 0]])
    rot = mp.eye(3) + mp.sin(th) / th * k + (1 - mp.cos(th)) / th ** 2 * k * k
    v = mp.eye(3) + (1 - mp.cos(th)) / th ** 2 * k + (th - mp.sin(th)) / th ** 3 * k * k
    tt = v * t
    return [[rot[i, j] for j in range(3)] + [tt[i]] for i in range(3)]


def family(name):
    for line in REFERENCE.read_text().splitlines():
        if line.startswith(name + " "):
            lhs, rhs = line.split("|")
            yield np.array(lhs.split()[2:], dtype=float), np.array(rhs.split(), dtype=float)


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--write", action="store_true")
    ap.add_argument("-n", type=int, default=2000)
    args = ap.parse_args()
    rng = np.random.default_rng(3)
    worst = {}

    def record(row, who, e):
        worst.setdefault(row, {}).setdefault(who, 0.0)
        worst[row][who] = max(worst[row][who], e)

    warnings.simplefilter("ignore")
    ypr = np.column_stack([rng.uniform(-math.pi, math.pi, args.n), rng.uniform(-1.5, 1.5, args.n),
                           rng.uniform(-math.pi, math.pi, args.n)])
    for y, p, r in ypr:
        exact = np.array(m_rot_ypr(y, p, r), dtype=float)
        row = "yaw, pitch, roll → R"
        record(row, "rigid", ulp(rigid.Pose3D(0, 0, 0, y, p, r).rotation_matrix, exact))
        record(row, "scipy", ulp(Rotation.from_euler("ZYX", [y, p, r]).as_matrix(), exact))
        record(row, "pytransform3d", ulp(pr.matrix_from_euler([y, p, r], 2, 1, 0, extrinsic=False), exact))
        m = exact
        ex = np.array(m_ypr_of(m), dtype=float)
        row = "R → yaw, pitch, roll (pitch within ±1.5)"
        record(row, "rigid", ulp(rigid.Pose3D.from_rotation_translation(m, [0, 0, 0]).ypr(), ex))
        record(row, "scipy", ulp(Rotation.from_matrix(m).as_euler("ZYX"), ex))
        record(row, "pytransform3d", ulp(pr.euler_from_matrix(m, 2, 1, 0, extrinsic=False), ex))
    for q in np.vstack([rng.standard_normal((args.n, 4)), rng.standard_normal((50, 4)) * 1e-150,
                        rng.standard_normal((50, 4)) * 1e150, -np.abs(rng.standard_normal((50, 4)))]):
        exact = np.array(m_rot_quat(q), dtype=float)
        row = "q → R (any norm, either sign)"
        record(row, "rigid", ulp(rigid.Quaternion(*q).rotation_matrix(), exact))
        record(row, "scipy", ulp(Rotation.from_quat(q, scalar_first=True).as_matrix(), exact))
        with np.errstate(all="ignore"):
            record(row, "pytransform3d", ulp(pr.matrix_from_quaternion(q), exact))
    for m, exact in family("logpi"):
        m = m.reshape(3, 3)
        row = "R → ω at θ → π (π − 10⁻ᵏ)"
        record(row, "rigid", ulp(rigid.so3.log(m), exact))
        record(row, "scipy", ulp(Rotation.from_matrix(m).as_rotvec(), exact))
        record(row, "pytransform3d", ulp(pr.compact_axis_angle_from_matrix(m), exact))
    for q, exact in family("ln0"):
        row = "q → ω at θ → 0 (10⁻ᵏ rad)"
        record(row, "rigid", ulp(rigid.Quaternion(*q).ln(), exact))
        record(row, "scipy", ulp(Rotation.from_quat(q, scalar_first=True).as_rotvec(), exact))
        record(row, "pytransform3d", ulp(pr.compact_axis_angle_from_quaternion(q), exact))
    for q, exact in family("pitch"):
        r_exact = exact.reshape(3, 3)
        row = "q → yaw, pitch, roll at pitch → ±90°, as R"
        roll, pitch, yaw = rigid.Quaternion(*q).rpy()
        record(row, "rigid", ulp(rigid.Pose3D(0, 0, 0, yaw, pitch, roll).rotation_matrix, r_exact))
        e = Rotation.from_quat(q, scalar_first=True).as_euler("ZYX")
        record(row, "scipy", ulp(Rotation.from_euler("ZYX", e).as_matrix(), r_exact))
        e = pr.euler_from_quaternion(q, 2, 1, 0, extrinsic=False)
        record(row, "pytransform3d", ulp(pr.matrix_from_euler(e, 2, 1, 0, extrinsic=False), r_exact))
    for k in range(args.n // 4):
        scale = 10.0 ** rng.uniform(-8, 0.5)
        xi = np.concatenate([rng.uniform(-5, 5, 3), rng.standard_normal(3) * scale])
        exact = np.array(m_se3_exp(xi), dtype=float)
        row = "se(3) exp, θ from 1e-8 to 3"
        record(row, "rigid", ulp(rigid.se3.exp(xi).as_matrix()[:3], exact))
        record(row, "pytransform3d", ulp(pt.transform_from_exponential_coordinates(np.r_[xi[3:], xi[:3]])[:3], exact))

    def cell(v):
        return "—" if v is None else ("inf" if math.isinf(v) else (f"{v:.3g}" if v < 1e6 else f"{v:.2e}"))

    lines = ["| conversion | rigid | scipy `Rotation` | pytransform3d |", "|---|---:|---:|---:|"]
    for row, d in worst.items():
        lines.append(f"| {row} | {cell(d.get('rigid'))} | {cell(d.get('scipy'))} | {cell(d.get('pytransform3d'))} |")
    body = "\n".join(lines)
    print(body)
    if args.write:
        write_section("peers", "bash scripts/python_bench.sh", body)


if __name__ == "__main__":
    main()
