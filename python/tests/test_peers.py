"""rigid beside scipy's Rotation and pytransform3d: equal on random inputs,
and at the singularities each judged against the committed mpmath reference
(tests/data/singularity_reference.txt), with rigid's conventions named where
they differ (docs/python.md, "Beside scipy and pytransform3d")."""
import math
import warnings
from pathlib import Path

import numpy as np
import pytest
import pytransform3d.rotations as pr
import pytransform3d.transformations as pt
from scipy.spatial.transform import Rotation

import rigid

REFERENCE = Path(__file__).resolve().parents[2] / "tests" / "data" / "singularity_reference.txt"
EPS = np.finfo(float).eps


def reference(family):
    rows = []
    for line in REFERENCE.read_text().splitlines():
        if line.startswith(family + " "):
            lhs, rhs = line.split("|")
            f = lhs.split()
            rows.append((float(f[1]), np.array(f[2:], dtype=float), np.array(rhs.split(), dtype=float)))
    assert rows, family
    return rows


@pytest.fixture(scope="module")
def bulk():
    rng = np.random.default_rng(42)
    n = 2000
    ypr = np.column_stack([rng.uniform(-math.pi, math.pi, n), rng.uniform(-1.5, 1.5, n),
                           rng.uniform(-math.pi, math.pi, n)])
    q = rng.standard_normal((n, 4))
    return ypr, q


def test_euler_zyx_is_yaw_pitch_roll(bulk):
    ypr, _ = bulk
    for y, p, r in ypr:
        m = rigid.Pose3D(0, 0, 0, y, p, r).rotation_matrix
        assert np.allclose(m, Rotation.from_euler("ZYX", [y, p, r]).as_matrix(), atol=4 * EPS, rtol=0)
        assert np.allclose(m, pr.matrix_from_euler([y, p, r], 2, 1, 0, extrinsic=False), atol=4 * EPS, rtol=0)
        back = rigid.Pose3D.from_rotation_translation(m, [0, 0, 0]).ypr()
        assert np.allclose(back, Rotation.from_matrix(m).as_euler("ZYX"), atol=1e-12, rtol=0)
        assert np.allclose(back, pr.euler_from_matrix(m, 2, 1, 0, extrinsic=False), atol=1e-12, rtol=0)


def test_quaternions_any_norm_and_sign(bulk):
    """scipy and pytransform3d normalize; rigid's `rotation_matrix` and
    `Pose3DQuat` do too, and −q is the same rotation in all three."""
    _, qs = bulk
    for q in np.vstack([qs, qs * 1e-120, qs * 1e120, -qs[:10]]):
        m = rigid.Quaternion(*q).rotation_matrix()
        sc = Rotation.from_quat(q, scalar_first=True).as_matrix()
        assert np.allclose(m, sc, atol=8 * EPS, rtol=0)
        if 1e-100 < np.linalg.norm(q) < 1e100:  # pytransform3d squares the norm
            assert np.allclose(m, pr.matrix_from_quaternion(q), atol=8 * EPS, rtol=0)
        assert np.allclose(rigid.Pose3DQuat(0, 0, 0, *q).as_matrix()[:3, :3], sc, atol=8 * EPS, rtol=0)
        back = rigid.Quaternion.from_rotation_matrix(sc)
        u = Rotation.from_matrix(sc).as_quat(scalar_first=True)
        assert np.allclose(np.asarray(back), u * np.sign(u[0] * back.qr), atol=8 * EPS, rtol=0)


def test_rotation_vectors(bulk):
    ypr, _ = bulk
    for y, p, r in ypr:
        m = rigid.Pose3D(0, 0, 0, y, p, r).rotation_matrix
        w = rigid.so3.log(m)
        if np.linalg.norm(w) < math.pi - 1e-6:
            assert np.allclose(w, Rotation.from_matrix(m).as_rotvec(), atol=1e-12, rtol=0)
            assert np.allclose(w, pr.compact_axis_angle_from_matrix(m), atol=1e-9, rtol=0)
        assert np.allclose(rigid.so3.exp(w), Rotation.from_rotvec(w).as_matrix(), atol=8 * EPS, rtol=0)


def test_se3_exp_log_against_pytransform3d():
    """pytransform3d's exponential coordinates are (ω, v); rigid's ξ is (t, ω)."""
    rng = np.random.default_rng(43)
    for _ in range(500):
        xi = np.concatenate([rng.uniform(-5, 5, 3), rng.uniform(-1, 1, 3) * 2.5])
        m = rigid.se3.exp(xi).as_matrix()
        assert np.allclose(m, pt.transform_from_exponential_coordinates(np.r_[xi[3:], xi[:3]]), atol=1e-13, rtol=0)
        s = pt.exponential_coordinates_from_transform(m)
        assert np.allclose(rigid.se3.log(rigid.se3.exp(xi)), np.r_[s[3:], s[:3]], atol=1e-9, rtol=0)


def test_log_near_pi_against_reference():
    """θ → π: every one within a few ulp of π of the mpmath ω (rigid's contract:
    2e-15 absolute, as c_tests/mrpt/singularity_sweep.cpp)."""
    for k, rot, exact in reference("logpi"):
        m = rot.reshape(3, 3)
        assert np.abs(rigid.so3.log(m) - exact).max() <= 2e-15, k
        assert np.abs(Rotation.from_matrix(m).as_rotvec() - exact).max() <= 1e-8, k


def test_quaternion_ln_near_zero_against_reference():
    """θ → 0: rigid's relative error stays within 4 ulp down to 1e-16 rad."""
    for k, q, exact in reference("ln0"):
        w = rigid.Quaternion(*q).ln()
        scale = np.linalg.norm(exact)
        assert np.linalg.norm(w - exact) <= 4 * EPS * scale, k
        sc = Rotation.from_quat(q, scalar_first=True).as_rotvec()
        assert np.linalg.norm(sc - exact) <= 1e-6 * scale + 1e-300, k


def test_gimbal_lock_conventions():
    """At pitch = ±90° only yaw − roll (or yaw + roll) is defined. scipy and
    pytransform3d set the third angle to 0 (with a warning from scipy);
    rigid splits it as MRPT does. Each set of angles rebuilds the matrix."""
    for k, q, exact in reference("pitch"):
        r_exact = exact.reshape(3, 3)
        ang = rigid.Quaternion(*q).rpy()
        y, p, r = ang[2], ang[1], ang[0]
        m = rigid.Pose3D(0, 0, 0, y, p, r).rotation_matrix
        assert np.abs(m - r_exact).max() <= 2e-15, k
        with warnings.catch_warnings():
            warnings.simplefilter("ignore")
            e = Rotation.from_quat(q, scalar_first=True).as_euler("ZYX")
        assert np.abs(Rotation.from_euler("ZYX", e).as_matrix() - r_exact).max() <= 1e-7, k
    q = rigid.Pose3D(0, 0, 0, 0.3, math.pi / 2, 0.1)
    with pytest.warns(UserWarning):
        e = Rotation.from_matrix(q.rotation_matrix).as_euler("ZYX")
    assert e[2] == 0.0 and abs(e[0] - 0.2) < 1e-12
    y, p, r = rigid.Pose3D.from_rotation_translation(q.rotation_matrix, [0, 0, 0]).ypr()
    assert abs((y - r) - 0.2) < 1e-12 and p == pytest.approx(math.pi / 2)


def test_scipy_rotation_in_and_out():
    from scipy.spatial.transform import Rotation

    r = Rotation.from_euler("zyx", [0.3, -0.2, 0.1])
    q = rigid.Quaternion.from_scipy(r)
    x, y, z, w = r.as_quat()  # scipy: scalar last
    assert (q.qr, q.qx, q.qy, q.qz) == (w, x, y, z)
    assert np.allclose(q.to_scipy().as_matrix(), r.as_matrix(), atol=1e-15)
    p = rigid.Pose3D.from_scipy(r, [1.0, 2.0, 3.0])
    assert np.allclose(p.rotation_matrix, r.as_matrix(), atol=1e-15) and p.x == 1.0
    assert np.allclose(p.to_scipy().as_quat(), r.as_quat(), atol=1e-15) or np.allclose(
        p.to_scipy().as_quat(), -r.as_quat(), atol=1e-15)
