"""Property tests (hypothesis): group axioms, exp/log round trips, every
Jacobian the package returns against central differences, Gaussian
composition against Monte Carlo, PoseArray against its poses, and solved
chains against their exact measurements."""
import math

import numpy as np
from hypothesis import given, settings
from hypothesis import strategies as st

import rigid

from conftest import central_difference, points, poses, random_cov, rotvecs, tangents

settings.register_profile("ci", max_examples=200, deadline=None, derandomize=True, database=None)
settings.load_profile("ci")


def close(a: rigid.Pose3D, b: rigid.Pose3D, tol=1e-9):
    return np.allclose(a.as_matrix(), b.as_matrix(), atol=tol, rtol=0)


@given(poses(), poses(), poses())
def test_composition_is_associative(a, b, c):
    assert close((a + b) + c, a + (b + c))


@given(poses())
def test_identity_and_inverse(a):
    e = rigid.Pose3D()
    assert close(a + e, a, 0) and close(e + a, a, 1e-15)
    assert close(a + (-a), e) and close((-a) + a, e)
    assert close(a - a, e)


@given(poses(), poses(), points())
def test_action_is_compatible_with_composition(a, b, p):
    assert np.allclose((a + b) + p, a + (b + p), atol=1e-9)
    assert np.allclose(a.inverse_compose_point(a + p), p, atol=1e-9)
    assert np.allclose((a - b) + p, (-b) + (a + p), atol=1e-9)


@given(poses())
def test_quaternion_pose_agrees(a):
    q = a.to_quat()
    assert np.allclose(q.as_matrix(), a.as_matrix(), atol=1e-14)
    assert close(q.to_pose3d(), a, 1e-14)
    # MRPT's sign: q from the angles, qr may be negative
    assert abs(np.linalg.norm(np.asarray(q.quat)) - 1) < 1e-15
    assert np.array_equal(np.asarray(q.quat), np.asarray(a.as_quaternion()))


@given(tangents())
def test_se3_exp_log_round_trip(xi):
    assert np.allclose(rigid.se3.log(rigid.se3.exp(xi)), xi, atol=1e-9)


@given(poses())
def test_se3_log_exp_round_trip(a):
    assert close(rigid.se3.exp(rigid.se3.log(a)), a, 1e-9)


@given(rotvecs(max_angle=math.pi))
def test_so3_round_trip_up_to_pi(w):
    r = rigid.so3.exp(w)
    assert np.allclose(rigid.so3.exp(rigid.so3.log(r)), r, atol=1e-12)
    if np.linalg.norm(w) < math.pi - 1e-6:
        assert np.allclose(rigid.so3.log(r), w, atol=1e-9)


@given(tangents())
def test_se3_adjoint_moves_tangents(xi):
    t = rigid.se3.exp(xi * 0.7)
    eps = np.array([0.1, -0.2, 0.3, 0.05, -0.04, 0.02])
    lhs = t + rigid.se3.exp(eps)
    rhs = rigid.se3.exp(rigid.se3.adjoint(t) @ eps) + t
    assert close(lhs, rhs, 1e-9)


@given(tangents())
def test_se3_left_right_jacobians(xi):
    jl, jr = rigid.se3.left_jacobian(xi), rigid.se3.right_jacobian(xi)
    assert np.allclose(jl @ rigid.se3.left_jacobian_inverse(xi), np.eye(6), atol=1e-8)
    assert np.allclose(jr @ rigid.se3.right_jacobian_inverse(xi), np.eye(6), atol=1e-8)
    # exp(ξ + δ) ≈ exp(J_l δ)·exp(ξ) ≈ exp(ξ)·exp(J_r δ)
    x = rigid.se3.exp(xi)
    num = central_difference(lambda d: rigid.se3.log(rigid.se3.exp(xi + d) + (-x)), np.zeros(6))
    assert np.allclose(num, jl, atol=1e-6)
    num = central_difference(lambda d: rigid.se3.log(rigid.se3.exp(xi + d) - x), np.zeros(6))
    assert np.allclose(num, jr, atol=1e-6)


@given(rotvecs())
def test_so3_jacobians(w):
    r = rigid.so3.exp(w)
    num = central_difference(lambda d: rigid.so3.log(rigid.so3.exp(w + d) @ r.T), np.zeros(3))
    assert np.allclose(num, rigid.so3.left_jacobian(w), atol=1e-6)
    num = central_difference(lambda d: rigid.so3.exp(d).T.ravel(), w)  # vec column-major
    assert np.allclose(num, rigid.so3.jacob_dexpe_de(w), atol=1e-6)


@given(poses(), points())
def test_compose_point_jacobians(a, p):
    _, jp, jx, je = a.compose_point(p, jacobians=True, se3_jacobian=True)
    v = a.as_vector()
    assert np.allclose(central_difference(lambda q: a + q, p), jp, atol=1e-7)
    if abs(abs(v[4]) - math.pi / 2) > 1e-3:
        num = central_difference(lambda u: rigid.Pose3D(*u) + p, v)
        assert np.allclose(num, jx, atol=1e-6)
    num = central_difference(lambda e: rigid.se3.exp(e) + (a + p), np.zeros(6))
    assert np.allclose(num, je, atol=1e-6)
    _, jp, jx, je = a.inverse_compose_point(p, jacobians=True)
    assert np.allclose(central_difference(lambda q: a.inverse_compose_point(q), p), jp, atol=1e-7)
    # MRPT's right increment: (pose ⊕ e^ε)⁻¹ ⊕ p
    num = central_difference(lambda e: (a + rigid.se3.exp(e)).inverse_compose_point(p), np.zeros(6))
    assert np.allclose(num, je, atol=1e-6)


@given(poses(), poses())
def test_compose_jacobians(a, b):
    _, ja, jb = a.compose(b, jacobians=True)
    va, vb = a.as_vector(), b.as_vector()
    ypr = (a + b).as_vector()
    if min(abs(abs(v[4]) - math.pi / 2) for v in (va, vb, ypr)) < 1e-2:
        return  # the gimbal lock, where yaw and roll are not functions of the pose
    if min(abs(abs(v) - math.pi) for v in (ypr[3], ypr[5])) < 1e-3:
        return  # the angle wrap of the result

    def f(u, which):
        x = rigid.Pose3D(*u) + b if which == 0 else a + rigid.Pose3D(*u)
        return x.as_vector()

    assert np.allclose(central_difference(lambda u: f(u, 0), va), ja, atol=1e-5)
    assert np.allclose(central_difference(lambda u: f(u, 1), vb), jb, atol=1e-5)


@given(st.integers(0, 2**31))
def test_quaternion_jacobians(seed):
    rng = np.random.default_rng(seed)
    v = rng.standard_normal(4)
    v[0] = abs(v[0]) + 0.1  # away from the qr = 0 sign flip of normalize
    q = rigid.Quaternion(*v)
    num = central_difference(lambda u: np.asarray(rigid.Quaternion(*u).normalized()), v)
    assert np.allclose(num, q.normalization_jacobian(), atol=1e-6)
    a = rigid.Pose3D(0, 0, 0, *rng.uniform(-1, 1, 3))
    _, jq = a.as_quaternion(jacobians=True)
    num = central_difference(lambda u: np.asarray(rigid.Pose3D(0, 0, 0, *u).as_quaternion()), a.as_vector()[3:])
    assert np.allclose(num, jq, atol=1e-6)


def test_gaussian_composition_against_monte_carlo():
    rng = np.random.default_rng(7)
    a, b = rigid.Pose3D(1, 2, 0.5, 0.3, -0.2, 0.1), rigid.Pose3D(-0.5, 1, 0.2, -0.6, 0.4, 0.2)
    ca, cb = random_cov(rng, 6, 1e-4), random_cov(rng, 6, 1e-4)
    ga, gb = rigid.Pose3DPDFGaussian(a, ca), rigid.Pose3DPDFGaussian(b, cb)
    g = ga + gb
    n = 20000
    sa, sb = ga.draw(rng, n), gb.draw(rng, n)
    v = np.array([(x + y).as_vector() for x, y in zip(sa, sb)])
    mc_cov = np.cov(v.T)
    # first-order propagation against the sample covariance: within 5 % of the scale
    assert np.abs(mc_cov - g.cov).max() < 0.05 * np.abs(g.cov).max()
    assert np.allclose(v.mean(axis=0), g.mean.as_vector(), atol=3e-3)
    # the uncertain point through the Gaussian pose
    pt = rigid.Point3DPDFGaussian([1.0, -2.0, 0.5], random_cov(rng, 3, 1e-4))
    gp = ga + pt
    zs = rng.multivariate_normal(pt.mean, pt.cov, n)
    mc = np.array([x + z for x, z in zip(sa, zs)])
    assert np.abs(np.cov(mc.T) - gp.cov).max() < 0.05 * np.abs(gp.cov).max()
    # 6D → 7D → 6D keeps the Gaussian
    back = g.to_quat().to_pose3d()
    assert np.allclose(back.cov, g.cov, atol=1e-12) and close(back.mean, g.mean, 1e-12)


@given(st.lists(poses(), min_size=1, max_size=12), poses())
def test_pose_array_agrees_with_its_poses(ps, b):
    import pickle

    a = rigid.PoseArray(ps)
    assert all(x.as_vector().tolist() == p.as_vector().tolist() for x, p in zip(a, ps))
    for k, p in enumerate(ps):
        assert close((a @ b)[k], p + b, 1e-12) and close((b @ a)[k], b + p, 1e-12)
        assert close((a @ a.inverse())[k], rigid.Pose3D(), 1e-9)
    assert np.allclose(rigid.PoseArray.from_matrices(a.as_matrices()).as_matrices(), a.as_matrices(), atol=0)
    back = pickle.loads(pickle.dumps(a))
    assert back.records.tobytes() == a.records.tobytes()


@given(st.lists(poses(), min_size=2, max_size=8))
def test_a_solved_chain_matches_its_measurements(ps):
    # A chain whose measurements are the true relative poses, from a perturbed
    # start: the optimum is the truth (the first pose fixed), cost 0.
    p = rigid.Problem()
    info = rigid.information_from_sigmas(0.1, 0.05)
    for k, x in enumerate(ps):
        p.add_pose(x if k == 0 else x + rigid.Pose3D(0.05, -0.03, 0.02, 0.02, -0.01, 0.015), fixed=(k == 0))
    for k in range(len(ps) - 1):
        p.add_between(k, k + 1, ps[k + 1] - ps[k], info)
    s = p.optimize(method="lm", initialization=None, max_iterations=100)
    assert s.final_cost < 1e-14 and s.final_cost <= s.initial_cost
    for k, x in enumerate(ps):
        assert close(p.pose(k), x, 1e-6)
    # The marginals are symmetric positive definite.
    m = p.marginals(range(1, len(ps)))
    for k in range(1, len(ps)):
        assert np.allclose(m[k], m[k].T, atol=1e-12 * np.abs(m[k]).max())
        assert np.all(np.linalg.eigvalsh(m[k]) > 0)
