"""Each wrapper against a direct call of its C function, every status as its
exception, and the shapes, dtypes and layouts the wrappers accept or refuse."""
import math
import pickle

import numpy as np
import pytest

import rigid
from rigid import ffi, lib

from conftest import random_cov, random_poses

RNG_SEED = 20261219


def c_pose(x, y, z, yaw, pitch, roll):
    out = ffi.new("rigid_pose3d *")
    assert lib.rigid_pose3d_from_xyz_yaw_pitch_roll(x, y, z, yaw, pitch, roll, out) == 0
    return out


def c_matrix(p, n=4):
    out = ffi.new("double[]", n * n)
    assert lib.rigid_pose3d_get_homogeneous_matrix(ptr_of(p), out) == 0
    return np.array(list(out)).reshape(n, n)


def ptr_of(c):
    """A pointer to a record: Pose3D keeps its record by value, the others by pointer."""
    return ffi.addressof(c) if ffi.typeof(c).kind == "struct" else c


def struct_bytes(c):
    return bytes(ffi.buffer(ptr_of(c)))


@pytest.fixture(scope="module")
def cases():
    rng = np.random.default_rng(RNG_SEED)
    args = [tuple(rng.uniform(-5, 5, 3)) + (rng.uniform(-3, 3), rng.uniform(-1.5, 1.5), rng.uniform(-3, 3))
            for _ in range(200)]
    # the edge list: identity, gimbal lock, θ = π
    args += [(0, 0, 0, 0, 0, 0), (1, 2, 3, 0.3, math.pi / 2, 0.1), (1, 2, 3, 0.3, -math.pi / 2, 0.1),
             (0, 0, 0, math.pi, 0, 0), (0, 0, 0, 0, 0, math.pi)]
    return args


def test_construction_matches_c(cases):
    for a in cases:
        assert struct_bytes(rigid.Pose3D(*a)._c) == struct_bytes(c_pose(*a))


def test_compose_inverse_match_c(cases):
    for a, b in zip(cases, cases[1:] + cases[:1]):
        pa, pb = c_pose(*a), c_pose(*b)
        out = ffi.new("rigid_pose3d *")
        assert lib.rigid_pose3d_compose_from(pa, pb, out) == 0
        assert struct_bytes((rigid.Pose3D(*a) + rigid.Pose3D(*b))._c) == struct_bytes(out)
        assert lib.rigid_pose3d_inverse_compose_from(pa, pb, out) == 0
        assert struct_bytes((rigid.Pose3D(*a) - rigid.Pose3D(*b))._c) == struct_bytes(out)
        assert lib.rigid_pose3d_inverse(pa, out) == 0
        assert struct_bytes((-rigid.Pose3D(*a))._c) == struct_bytes(out)


def test_points_match_c(cases):
    rng = np.random.default_rng(RNG_SEED + 1)
    for a in cases:
        p = rigid.Pose3D(*a)
        q = rng.uniform(-10, 10, 3)
        out = ffi.new("rigid_point3d *")
        dfp, dfx, dfe = ffi.new("double[9]"), ffi.new("double[18]"), ffi.new("double[18]")
        assert lib.rigid_pose3d_compose_point(ffi.addressof(p._c), ffi.new("rigid_point3d *", tuple(q)), out, dfp, dfx, dfe, 0) == 0
        g, jp, jx, je = p.compose_point(q, jacobians=True, se3_jacobian=True)
        assert g.tolist() == [out.x, out.y, out.z]
        assert (p + q).tolist() == g.tolist() and (p + tuple(q)).tolist() == g.tolist()
        assert jp.ravel().tolist() == list(dfp) and jx.ravel().tolist() == list(dfx)
        assert je.ravel().tolist() == list(dfe)
        assert lib.rigid_pose3d_inverse_compose_point(ffi.addressof(p._c), ffi.new("rigid_point3d *", tuple(q)), out,
                                                      dfp, dfx, dfe) == 0
        l, jp, jx, je = p.inverse_compose_point(q, jacobians=True)
        assert l.tolist() == [out.x, out.y, out.z] and je.ravel().tolist() == list(dfe)


def test_components_and_conversions_match_c(cases):
    for a in cases:
        p = rigid.Pose3D(*a)
        y, pi, r = ffi.new("double *"), ffi.new("double *"), ffi.new("double *")
        assert lib.rigid_pose3d_get_yaw_pitch_roll(ffi.addressof(p._c), y, pi, r) == 0
        assert p.ypr() == (y[0], pi[0], r[0]) == (p.yaw, p.pitch, p.roll)
        assert np.array_equal(np.asarray(p), c_matrix(p._c)) and np.array_equal(p.as_matrix(), c_matrix(p._c))
        assert np.array_equal(p.rotation_matrix, c_matrix(p._c)[:3, :3])
        assert p.as_vector().tolist() == [p.x, p.y, p.z, y[0], pi[0], r[0]]
        assert rigid.Pose3D.from_matrix(p.as_matrix()).allclose(p, 1e-15, 1e-15)
        assert rigid.Pose3D.from_12_vector(p.as_12_vector()).allclose(p, 0, 5e-324)
        q = ffi.new("rigid_pose3d_quat *")
        assert lib.rigid_pose3d_quat_from_pose3d(ffi.addressof(p._c), q) == 0
        assert struct_bytes(p.to_quat()._c) == struct_bytes(q)
        back = ffi.new("rigid_pose3d *")
        assert lib.rigid_pose3d_from_pose3d_quat(q, back) == 0
        assert struct_bytes(p.to_quat().to_pose3d()._c) == struct_bytes(back)
        assert pickle.loads(pickle.dumps(p)).allclose(p, 0, 5e-324)


def test_text_matches_c_and_mrpt_form():
    p = rigid.Pose3D(1, 2, 3, math.radians(10), math.radians(20), math.radians(30))
    assert repr(p) == "[1.000000 2.000000 3.000000 10.000000 20.000000 30.000000]"
    assert rigid.Pose3D.from_string(repr(p)).allclose(p, 1e-12, 1e-12)
    exact = p.to_string(exact=True)
    assert rigid.Pose3D.from_string(exact).x == 1.0
    q = rigid.Pose3DQuat(1, 2, 3, 1, 0, 0, 0)
    assert repr(q) == "[1.000000 2.000000 3.000000 1.000000 0.000000 0.000000 0.000000]"
    assert rigid.Pose3DQuat.from_string(q.to_string(exact=True)) == q
    n = ffi.new("size_t *")
    assert lib.rigid_pose3d_as_string(ffi.addressof(p._c), lib.RIGID_TEXT_MRPT, ffi.NULL, 0, n) == 0
    assert n[0] == len(repr(p))


def test_distances_match_c(cases):
    for a, b in zip(cases, cases[1:] + cases[:1]):
        pa, pb = rigid.Pose3D(*a), rigid.Pose3D(*b)
        out = ffi.new("double *")
        for name in ("distance_to", "sqr_distance_to", "distance_euclidean_6d"):
            assert getattr(lib, "rigid_pose3d_" + name)(ffi.addressof(pa._c), ffi.addressof(pb._c), out) == 0
            assert getattr(pa, name)(pb) == out[0]
        assert lib.rigid_pose3d_distance3d_to(ffi.addressof(pa._c), 1.0, 2.0, 3.0, out) == 0
        assert pa.distance_3d_to((1, 2, 3)) == out[0]
        assert lib.rigid_pose3d_norm(ffi.addressof(pa._c), out) == 0 and pa.norm() == out[0]


def test_quaternion_matches_c():
    rng = np.random.default_rng(RNG_SEED + 2)
    for _ in range(200):
        v = rng.standard_normal(4)
        q = rigid.Quaternion(*v)
        c = ffi.new("rigid_quaternion *", tuple(v))
        out = ffi.new("rigid_quaternion *")
        assert lib.rigid_quaternion_normalize(c, out) == 0
        assert tuple(q.normalized()) == (out.qr, out.qx, out.qy, out.qz)
        m = ffi.new("double[9]")
        assert lib.rigid_quaternion_rotation_matrix(c, m) == 0
        assert q.rotation_matrix().ravel().tolist() == list(m)
        assert lib.rigid_quaternion_cross_product(c, c, out) == 0
        assert tuple(q * q) == (out.qr, out.qx, out.qy, out.qz)
        assert np.array_equal(np.asarray(q), v)
        u = q.normalized()
        assert np.allclose(u.rotate([1, 2, 3]), u.rotation_matrix() @ [1, 2, 3], atol=1e-14)
        assert np.allclose(u.inverse_rotate(u.rotate([1, 2, 3])), [1, 2, 3], atol=1e-13)


def test_lie_match_c():
    rng = np.random.default_rng(RNG_SEED + 3)
    for _ in range(200):
        xi = np.concatenate([rng.uniform(-3, 3, 3), rng.uniform(-1, 1, 3) * 3.0])
        out = ffi.new("rigid_pose3d *")
        assert lib.rigid_se3_exp(ffi.from_buffer("double[]", xi), out) == 0
        assert struct_bytes(rigid.se3.exp(xi)._c) == struct_bytes(out)
        back = ffi.new("double[6]")
        assert lib.rigid_se3_log(out, back) == 0
        assert rigid.se3.log(rigid.se3.exp(xi)).tolist() == list(back)
        r = ffi.new("double[9]")
        assert lib.rigid_so3_exp(ffi.from_buffer("double[]", xi[3:].copy()), r) == 0
        assert rigid.so3.exp(xi[3:]).ravel().tolist() == list(r)
        for name in ("left_jacobian", "right_jacobian", "left_jacobian_inverse", "right_jacobian_inverse"):
            j = ffi.new("double[36]")
            assert getattr(lib, "rigid_se3_" + name)(ffi.from_buffer("double[]", xi), j) == 0
            assert getattr(rigid.se3, name)(xi).ravel().tolist() == list(j)
        ad = ffi.new("double[36]")
        assert lib.rigid_se3_adjoint(out, ad) == 0
        assert rigid.se3.adjoint(rigid.se3.exp(xi)).ravel().tolist() == list(ad)
    assert rigid.so3.generators().shape == (3, 3, 3) and rigid.se3.generators().shape == (6, 4, 4)
    assert np.array_equal(rigid.so3.vee(rigid.so3.hat([1, 2, 3])), [1, 2, 3])
    assert np.array_equal(rigid.se3.vee(rigid.se3.hat([1, 2, 3, 4, 5, 6])), [1, 2, 3, 4, 5, 6])
    m = np.arange(9.0).reshape(3, 3)
    assert np.array_equal(rigid.so3.vee_RmRt(m), [m[2, 1] - m[1, 2], m[0, 2] - m[2, 0], m[1, 0] - m[0, 1]])


def test_gaussian_matches_c():
    rng = np.random.default_rng(RNG_SEED + 4)
    ps = random_poses(rng, 40)
    for a, b in zip(ps, ps[1:]):
        ga, gb = rigid.Pose3DPDFGaussian(a, random_cov(rng, 6)), rigid.Pose3DPDFGaussian(b, random_cov(rng, 6))
        out = ffi.new("rigid_pose3d_pdf_gaussian *")
        assert lib.rigid_pose3d_pdf_gaussian_compose(ga._c, gb._c, out) == 0
        assert struct_bytes((ga + gb)._c) == struct_bytes(out)
        assert lib.rigid_pose3d_pdf_gaussian_compose_pose(ga._c, ffi.addressof(b._c), out) == 0
        assert struct_bytes((ga + b)._c) == struct_bytes(out)
        assert lib.rigid_pose3d_pdf_gaussian_inverse(ga._c, out) == 0
        assert struct_bytes((-ga)._c) == struct_bytes(out)
        assert lib.rigid_pose3d_pdf_gaussian_inverse_compose(ga._c, gb._c, out) == 0
        assert struct_bytes((ga - gb)._c) == struct_bytes(out)
        q = ffi.new("rigid_pose3d_quat_pdf_gaussian *")
        assert lib.rigid_pose3d_quat_pdf_gaussian_from_pose3d_pdf_gaussian(ga._c, 0, ffi.NULL, q) == 0
        assert struct_bytes(ga.to_quat()._c) == struct_bytes(q)
        d = ffi.new("double *")
        assert lib.rigid_pose3d_pdf_gaussian_mahalanobis_distance_to(ga._c, gb._c, d) == 0
        assert ga.mahalanobis_distance_to(gb) == d[0]
        assert lib.rigid_pose3d_pdf_gaussian_evaluate_pdf(ga._c, ffi.addressof(b._c), 1, d) == 0
        assert ga.evaluate_pdf(b, normalized=True) == d[0]
        assert lib.rigid_pose3d_pdf_gaussian_get_covariance_entropy(ga._c, d) == 0
        assert ga.entropy() == d[0]
        z = rng.standard_normal((5, 6))
        many = ga.samples(z)
        for k in range(5):
            assert struct_bytes(ga.sample(z[k])._c) == struct_bytes(many[k]._c)
        pt = rigid.Point3DPDFGaussian(rng.uniform(-3, 3, 3), random_cov(rng, 3))
        o = ffi.new("rigid_point3d_pdf_gaussian *")
        assert lib.rigid_pose3d_pdf_gaussian_compose_point(ga._c, pt._c, o) == 0
        assert struct_bytes((ga + pt)._c) == struct_bytes(o)
        assert np.array_equal(ga.cov, ga.cov.T) and ga.mean.allclose(a, 0, 5e-324)


def test_batches_match_single_calls():
    rng = np.random.default_rng(RNG_SEED + 5)
    p = random_poses(rng, 1)[0]
    pts = rng.uniform(-10, 10, (1000, 3))
    out = p.compose_points(pts)
    single = np.array([p.compose_point(q) for q in pts])
    assert np.array_equal(out, single)
    assert np.array_equal(p + pts, single)
    assert np.allclose(p.inverse_compose_points(out), pts, atol=1e-12)
    a = rigid.pose_array(random_poses(rng, 100))
    b = rigid.pose_array(random_poses(rng, 100))
    ab = rigid.compose_n(a, b)
    for k in range(100):
        assert (rigid.pose_at(a, k) + rigid.pose_at(b, k)).allclose(rigid.pose_at(ab, k), 1e-12, 1e-12)
    xi = np.concatenate([rng.uniform(-3, 3, (100, 3)), rng.uniform(-1, 1, (100, 3))], axis=1)
    poses = rigid.se3.exp_n(xi)
    assert np.allclose(rigid.se3.log_n(poses), xi, atol=1e-12)
    for k in range(0, 100, 7):
        assert struct_bytes(rigid.se3.exp(xi[k])._c) == poses[k].tobytes()
    m = rigid.poses_to_matrices(a)
    assert np.array_equal(m[3], rigid.pose_at(a, 3).as_matrix())
    assert rigid.pose_at(rigid.poses_from_matrices(m), 3).allclose(rigid.pose_at(a, 3), 0, 5e-324)
    m[5, 0, 0] += 1e-6
    with pytest.raises(rigid.NotARotationError):
        rigid.poses_from_matrices(m)
    m[5, 0, 0] -= 1e-6
    m[6, 3, 1] = 1.0
    with pytest.raises(rigid.InvalidArgumentError):
        rigid.poses_from_matrices(m)
    m[6, 3, 1], m[7, 2, 2] = 0.0, np.nan
    with pytest.raises(rigid.NonFiniteError):
        rigid.poses_from_matrices(m)
    cam = rigid.Pinhole(500, 510, 320, 240)
    pts[:, 2] = np.abs(pts[:, 2]) + 1
    pts[0, 2] = -1.0
    px, behind = cam.project_n(pts)
    assert behind == 1 and np.isnan(px[0]).all()
    assert np.array_equal(px[1], cam.project(pts[1]))


def test_strided_views_do_not_copy():
    rng = np.random.default_rng(RNG_SEED + 6)
    p = random_poses(rng, 1)[0]
    big = rng.uniform(-1, 1, (200, 5))
    view = big[::2, 1:4]  # strided rows and a column offset
    out_big = np.zeros((100, 7))
    out_view = out_big[:, 2:5]
    res = p.compose_points(view, out=out_view)
    assert res is out_view and np.shares_memory(res, out_big)
    assert np.array_equal(out_view, np.array([p.compose_point(q) for q in view]))
    assert np.all(out_big[:, :2] == 0) and np.all(out_big[:, 5:] == 0)
    fortran = np.asfortranarray(rng.uniform(-1, 1, (50, 3)))
    out = np.empty((50, 3))
    assert p.compose_points(fortran, out=out) is out
    assert np.array_equal(out, p.compose_points(np.ascontiguousarray(fortran)))
    poses = rigid.pose_array(random_poses(rng, 10))
    dst = np.empty_like(poses)
    assert rigid.compose_n(poses, poses, out=dst) is dst
    xi = np.zeros((4, 6))
    o6 = np.empty((4, 6))
    assert rigid.se3.log_n(rigid.se3.exp_n(xi), out=o6) is o6


def test_bad_shapes_and_dtypes_raise():
    p = rigid.Pose3D()
    with pytest.raises(ValueError):
        p.compose_points(np.zeros((4, 2)))
    with pytest.raises(ValueError):
        p.compose_points(np.zeros(3 * 4))
    with pytest.raises(TypeError):
        p.compose_points(np.array([["a", "b", "c"]]))
    with pytest.raises(TypeError):
        p.compose_points(np.zeros((4, 3)), out=np.zeros((4, 3), dtype=np.float32))
    with pytest.raises(ValueError):
        p.compose_points(np.zeros((4, 3)), out=np.zeros((5, 3)))
    ro = np.zeros((4, 3))
    ro.flags.writeable = False
    with pytest.raises(ValueError):
        p.compose_points(np.zeros((4, 3)), out=ro)
    with pytest.raises(ValueError):
        p.compose_points(np.zeros((4, 3)), out=np.zeros((4, 3))[::-1])
    with pytest.raises(TypeError):
        p + [1, 2]
    with pytest.raises(ValueError):
        rigid.Pose3D.from_matrix(np.eye(3))
    with pytest.raises(ValueError):
        rigid.se3.exp([1, 2, 3])
    with pytest.raises(TypeError):
        rigid.compose_n(np.zeros((3, 7)), np.zeros((3, 7)))
    with pytest.raises(TypeError):
        rigid.Pose3D("a")
    # int and float32 inputs are converted, reversed views copied
    assert np.array_equal(p.compose_points(np.ones((2, 3), dtype=np.int32)), np.ones((2, 3)))
    assert np.array_equal(p.compose_points(np.ones((2, 3), dtype=np.float32)[::-1]), np.ones((2, 3)))
    # broadcast rows (stride 0) are copied; one point has no stride to check
    assert np.array_equal(p.compose_points(np.broadcast_to(np.arange(3.0), (4, 3))), np.tile(np.arange(3.0), (4, 1)))
    assert np.array_equal(p.compose_points(np.arange(3.0)[None, :]), np.arange(3.0)[None, :])
    # in place is allowed; a partial overlap is not
    pts = np.arange(12.0).reshape(4, 3)
    assert p.compose_points(pts, out=pts) is pts
    with pytest.raises(rigid.InvalidArgumentError):
        p.compose_points(pts[:3], out=pts[1:])
    with pytest.raises(AttributeError):
        p.x = 3.0


def test_every_status_raises_its_class():
    nan = float("nan")
    with pytest.raises(rigid.NullArgumentError):
        rigid._util.check("rigid_pose3d_inverse", lib.rigid_pose3d_inverse(ffi.NULL, ffi.new("rigid_pose3d *")))
    with pytest.raises(rigid.NonFiniteError):
        rigid.Pose3D(nan, 0, 0)
    with pytest.raises(rigid.NonFiniteError):
        rigid.Pose3D(0, 0, 0, 0, float("inf"), 0).compose_points(np.zeros((1, 3)))
    # points themselves pass through by design (NaN marks a missing point)
    assert np.isnan(rigid.Pose3D().compose_points(np.array([[0, nan, 0]]))[0, 1])
    with pytest.raises(rigid.ZeroQuaternionError):
        rigid.Quaternion(0, 0, 0, 0).normalized()
    with pytest.raises(rigid.ZeroQuaternionError):
        rigid.Pose3DQuat(0, 0, 0, 0, 0, 0, 0)
    with pytest.raises(rigid.NotARotationError):
        rigid.Pose3D.from_rotation_translation(np.ones((3, 3)), [0, 0, 0])
    with pytest.raises(rigid.NotSymmetricPSDError):
        g = rigid.Pose3DPDFGaussian(rigid.Pose3D(), -np.eye(6))
        g + g
    with pytest.raises(rigid.InvalidArgumentError):
        m = np.eye(4)
        m[3, 0] = 1
        rigid.Pose3D.from_matrix(m)
    with pytest.raises(rigid.BehindCameraError):
        rigid.Pinhole(500, 500, 320, 240).project([0, 0, -1])
    with pytest.raises(rigid.SingularError):
        rigid.average([rigid.Pose3D(), rigid.Pose3D(0, 0, 0, math.pi, 0, 0)])
    with pytest.raises(rigid.NotRepresentableError):
        rigid.Pose3D(1e308, 0, 0) + rigid.Pose3D(1e308, 0, 0)
    with pytest.raises(rigid.ParseError):
        rigid.Pose3D.from_string("[1 2 3]")
    buf = ffi.new("char[4]")
    with pytest.raises(rigid.BufferTooSmallError):
        rigid._util.check("rigid_pose3d_as_string",
                          lib.rigid_pose3d_as_string(ffi.addressof(rigid.Pose3D()._c), 0, buf, 4, ffi.new("size_t *")))
    with pytest.raises(rigid.PanicError) as e:
        rigid._errors.raise_status("rigid_x", lib.RIGID_STATUS_PANIC)
    assert "panic" in str(e.value).lower()
    for status, cls in rigid._errors.ERRORS.items():
        assert issubclass(cls, rigid.RigidError) and issubclass(cls, ValueError)
        try:
            rigid._errors.raise_status("f", status)
        except cls as err:
            assert err.status == status and err.function == "f"
            assert err.message == ffi.string(lib.rigid_status_str(status)).decode()
    # nothing written on error: the caller's out= keeps its contents
    out = np.full((2, 6), 7.0)
    poses = rigid.pose_array([rigid.Pose3D(), rigid.Pose3D()])
    poses["rot"][1, 0, :], poses["ypr_cached"][1] = 0.0, 0  # a zero first row: not a rotation
    with pytest.raises(rigid.NotARotationError):
        rigid.se3.log_n(poses, out=out)
    assert np.all(out == 7.0)


def test_interpolator_and_average():
    times = np.arange(10.0)
    vec = np.column_stack([times, times * 2, np.zeros(10), np.zeros(10), np.zeros(10), np.zeros(10)])
    it = rigid.PoseInterpolator(times, vec, method="linear2neig")
    p, valid = it.interpolate(2.5)
    assert valid and p.allclose(rigid.Pose3D(2.5, 5.0, 0), 1e-12, 1e-12)
    p, valid = it.interpolate(-1.0)
    assert not valid
    ps, valid = it.interpolate(np.array([0.5, 4.25, 20.0]))
    assert valid.tolist() == [True, True, False]
    assert rigid.pose_at(ps, 1).allclose(rigid.Pose3D(4.25, 8.5, 0), 1e-12, 1e-12)
    for method in rigid.INTERPOLATION_METHODS:
        assert it.interpolate(4.5, method=method)[1]
    with pytest.raises(ValueError):
        rigid.PoseInterpolator(times, vec, method="cubic")
    m = rigid.average([rigid.Pose3D(1, 0, 0, 0.1), rigid.Pose3D(3, 0, 0, 0.3)])
    assert m.allclose(rigid.Pose3D(2, 0, 0, 0.2), 1e-12, 1e-12)
    a, b = rigid.Pose3D(0, 0, 0, 0.2), rigid.Pose3D(2, 0, 0, 0.6)
    assert a.slerp(b, 0.5).allclose(rigid.Pose3D(1, 0, 0, 0.4), 1e-12, 1e-12)
    assert a.geodesic(b, 0.0).allclose(a, 1e-15, 1e-15) and a.geodesic(b, 1.0).allclose(b, 1e-12, 1e-12)


def test_quaternion_pose_matches_c(cases):
    rng = np.random.default_rng(RNG_SEED + 7)
    for a, b in zip(cases, cases[1:] + cases[:1]):
        qa, qb = rigid.Pose3D(*a).to_quat(), rigid.Pose3D(*b).to_quat()
        out = ffi.new("rigid_pose3d_quat *")
        assert lib.rigid_pose3d_quat_compose_from(qa._c, qb._c, out) == 0
        assert struct_bytes((qa + qb)._c) == struct_bytes(out)
        assert lib.rigid_pose3d_quat_inverse_compose_from(qa._c, qb._c, out) == 0
        assert struct_bytes((qa - qb)._c) == struct_bytes(out)
        assert lib.rigid_pose3d_quat_inverse(qa._c, out) == 0
        assert struct_bytes((-qa)._c) == struct_bytes(out)
        ja, jb = ffi.new("double[49]"), ffi.new("double[49]")
        assert lib.rigid_pose3d_quat_pdf_jacobians_pose_composition(qa._c, qb._c, ja, jb, out) == 0
        _, pja, pjb = qa.compose(qb, jacobians=True)
        assert pja.ravel().tolist() == list(ja) and pjb.ravel().tolist() == list(jb)
        q = rng.uniform(-5, 5, 3)
        g = ffi.new("rigid_point3d *")
        dp, dx = ffi.new("double[9]"), ffi.new("double[21]")
        assert lib.rigid_pose3d_quat_compose_point(qa._c, ffi.new("rigid_point3d *", tuple(q)), g, dp, dx) == 0
        pg, pdp, pdx = qa.compose_point(q, jacobians=True)
        assert pg.tolist() == [g.x, g.y, g.z] and pdx.ravel().tolist() == list(dx)
        assert (qa + q).tolist() == pg.tolist()
        assert np.array_equal(qa.compose_points(q[None, :])[0], pg)
        assert lib.rigid_pose3d_quat_inverse_compose_point(qa._c, ffi.new("rigid_point3d *", tuple(q)), g, dp, dx) == 0
        assert qa.inverse_compose_point(q).tolist() == [g.x, g.y, g.z]
        d = ffi.new("double *")
        assert lib.rigid_pose3d_quat_distance_to(qa._c, qb._c, d) == 0 and qa.distance_to(qb) == d[0]
        m = ffi.new("double[16]")
        assert lib.rigid_pose3d_quat_get_homogeneous_matrix(qa._c, m) == 0
        assert np.asarray(qa).ravel().tolist() == list(m)
        assert rigid.Pose3DQuat.from_matrix(np.asarray(qa)).allclose(qa, 1e-15)
        assert pickle.loads(pickle.dumps(qa)) == qa
        assert (qa + rigid.Pose3D(*b)).allclose(qa + qb, 0)


def test_quaternion_operations_match_c():
    rng = np.random.default_rng(RNG_SEED + 8)
    for _ in range(100):
        v = rng.standard_normal(4)
        q, c = rigid.Quaternion(*v).normalized(), None
        c = q._c
        w = ffi.new("double[3]")
        assert lib.rigid_quaternion_ln(c, w) == 0
        assert q.ln().tolist() == list(w)
        e = ffi.new("rigid_quaternion *")
        assert lib.rigid_quaternion_exp(w, e) == 0
        assert tuple(rigid.Quaternion.exp(q.ln())) == (e.qr, e.qx, e.qy, e.qz)
        r, p, y, j = ffi.new("double *"), ffi.new("double *"), ffi.new("double *"), ffi.new("double[12]")
        assert lib.rigid_quaternion_rpy_and_jacobian(c, r, p, y, j) == 0
        (pr_, pp, py), pj = q.rpy(jacobians=True)
        assert (pr_, pp, py) == (r[0], p[0], y[0]) and pj.ravel().tolist() == list(j)
        other = rigid.Quaternion(*rng.standard_normal(4)).normalized()
        assert lib.rigid_quaternion_slerp(c, other._c, 0.3, e) == 0
        assert tuple(q.slerp(other, 0.3)) == (e.qr, e.qx, e.qy, e.qz)
        assert lib.rigid_quaternion_conj(c, e) == 0 and tuple(q.conj()) == (e.qr, e.qx, e.qy, e.qz)
        m = q.rotation_matrix()
        assert lib.rigid_quaternion_from_rotation_matrix(ffi.from_buffer("double[]", m), e) == 0
        assert tuple(rigid.Quaternion.from_rotation_matrix(m)) == (e.qr, e.qx, e.qy, e.qz)
        nj = ffi.new("double[16]")
        assert lib.rigid_quaternion_normalization_jacobian(rigid.Quaternion(*v)._c, nj) == 0
        assert rigid.Quaternion(*v).normalization_jacobian().ravel().tolist() == list(nj)


def test_geometry_and_interpolation_match_c(cases):
    rng = np.random.default_rng(RNG_SEED + 9)
    for a, b in zip(cases, cases[1:] + cases[:1]):
        pa, pb = rigid.Pose3D(*a), rigid.Pose3D(*b)
        ca, cb = ffi.addressof(pa._c), ffi.addressof(pb._c)
        out = ffi.new("rigid_pose3d *")
        assert lib.rigid_pose3d_slerp(ca, cb, 0.25, out) == 0
        assert struct_bytes(pa.slerp(pb, 0.25)._c) == struct_bytes(out)
        assert lib.rigid_pose3d_geodesic(ca, cb, 0.25, out) == 0
        assert struct_bytes(pa.geodesic(pb, 0.25)._c) == struct_bytes(out)
        q = rng.uniform(-5, 5, 3)
        r, y, p = ffi.new("double *"), ffi.new("double *"), ffi.new("double *")
        assert lib.rigid_pose3d_spherical_coordinates(ca, ffi.new("rigid_point3d *", tuple(q)), r, y, p) == 0
        assert pa.spherical_coordinates(q) == (r[0], y[0], p[0])
        h = ffi.new("int32_t *")
        assert lib.rigid_pose3d_is_horizontal(ca, 0.1, h) == 0 and pa.is_horizontal(0.1) == bool(h[0])
        v = ffi.new("rigid_point3d *")
        assert lib.rigid_pose3d_rotate_vector(ca, ffi.new("rigid_point3d *", tuple(q)), v) == 0
        assert pa.rotate_vector(q).tolist() == [v.x, v.y, v.z]
        m = ffi.new("double[16]")
        assert lib.rigid_pose3d_get_inverse_homogeneous_matrix(ca, m) == 0
        assert pa.inverse_matrix().ravel().tolist() == list(m)
        qq = ffi.new("rigid_quaternion *")
        dq = ffi.new("double[12]")
        assert lib.rigid_pose3d_get_as_quaternion(ca, qq, dq) == 0
        pq, pdq = pa.as_quaternion(jacobians=True)
        assert tuple(pq) == (qq.qr, qq.qx, qq.qy, qq.qz) and pdq.ravel().tolist() == list(dq)
        assert (pa == pb) == (a == b) and pa == rigid.Pose3D(*a)
    assert rigid.Pose3D(0, 0, 0, 1.0, 0.0, 0.0).is_horizontal() is True


def test_lie_jacobians_match_c():
    rng = np.random.default_rng(RNG_SEED + 10)
    for _ in range(100):
        w = rng.uniform(-1, 1, 3) * 2.5
        cw = ffi.from_buffer("double[]", w)
        for name, shape in (("left_jacobian", 9), ("right_jacobian", 9), ("left_jacobian_inverse", 9),
                            ("right_jacobian_inverse", 9), ("jacob_dexpe_de", 27), ("hat", 9)):
            out = ffi.new("double[]", shape)
            assert getattr(lib, "rigid_so3_" + name)(cw, out) == 0
            assert getattr(rigid.so3, name)(w).ravel().tolist() == list(out)
        r = rigid.so3.exp(w)
        out = ffi.new("double[27]")
        assert lib.rigid_so3_jacob_dlogv_dv(ffi.from_buffer("double[]", r), out) == 0
        assert rigid.so3.jacob_dlogv_dv(r).ravel().tolist() == list(out)
        a, b = rigid.Pose3D(*rng.uniform(-1, 1, 6)), rigid.Pose3D(*rng.uniform(-1, 1, 6))
        big = ffi.new("double[144]")
        assert lib.rigid_se3_jacob_dab_da(ffi.addressof(a._c), ffi.addressof(b._c), big) == 0
        assert rigid.se3.jacob_dab_da(a, b).ravel().tolist() == list(big)
        assert lib.rigid_se3_jacob_dab_db(ffi.addressof(a._c), ffi.addressof(b._c), big) == 0
        assert rigid.se3.jacob_dab_db(a, b).ravel().tolist() == list(big)
        out = ffi.new("double[72]")
        assert lib.rigid_se3_jacob_dlogv_dv(ffi.addressof(a._c), out) == 0
        assert rigid.se3.jacob_dlogv_dv(a).ravel().tolist() == list(out)
        xi = np.concatenate([rng.uniform(-2, 2, 3), w])
        pose = ffi.new("rigid_pose3d *")
        assert lib.rigid_se3_pseudo_exp(ffi.from_buffer("double[]", xi), pose) == 0
        assert struct_bytes(rigid.se3.pseudo_exp(xi)._c) == struct_bytes(pose)
        six = ffi.new("double[6]")
        assert lib.rigid_se3_pseudo_log(pose, six) == 0
        assert rigid.se3.pseudo_log(rigid.se3.pseudo_exp(xi)).tolist() == list(six)
    out = ffi.new("double[72]")
    assert lib.rigid_se3_jacob_dexpe_de(out) == 0 and rigid.se3.jacob_dexpe_de().ravel().tolist() == list(out)


def test_pinhole_matches_c():
    rng = np.random.default_rng(RNG_SEED + 11)
    cam = rigid.Pinhole(500.0, 510.0, 320.0, 240.0)
    for a in random_poses(rng, 50):
        q = rng.uniform(-2, 2, 3) + [0, 0, 5]
        px, dp, dx, di = ffi.new("double[2]"), ffi.new("double[6]"), ffi.new("double[12]"), ffi.new("double[8]")
        assert lib.rigid_pinhole_project(cam._c, ffi.new("rigid_point3d *", tuple(q)), px, dp, di) == 0
        u, jp, ji = cam.project(q, jacobians=True)
        assert u.tolist() == list(px) and jp.ravel().tolist() == list(dp) and ji.ravel().tolist() == list(di)
        st = lib.rigid_pinhole_project_composed(cam._c, ffi.addressof(a._c), ffi.new("rigid_point3d *", tuple(q)),
                                                px, dp, dx, di)
        if st == 0:
            u, jp, jx, ji = cam.project_composed(a, q, jacobians=True)
            assert u.tolist() == list(px) and jx.ravel().tolist() == list(dx)
        else:
            with pytest.raises(rigid.RigidError):
                cam.project_composed(a, q)


def test_quaternion_gaussian_and_xyzq_match_c():
    rng = np.random.default_rng(RNG_SEED + 12)
    ps = random_poses(rng, 20)
    for a, b in zip(ps, ps[1:]):
        ga = rigid.Pose3DPDFGaussian(a, random_cov(rng, 6)).to_quat()
        gb = rigid.Pose3DPDFGaussian(b, random_cov(rng, 6)).to_quat()
        out = ffi.new("rigid_pose3d_quat_pdf_gaussian *")
        assert lib.rigid_pose3d_quat_pdf_gaussian_compose(ga._c, gb._c, out) == 0
        assert struct_bytes((ga + gb)._c) == struct_bytes(out)
        assert lib.rigid_pose3d_quat_pdf_gaussian_inverse(ga._c, out) == 0
        assert struct_bytes((-ga)._c) == struct_bytes(out)
        assert lib.rigid_pose3d_quat_pdf_gaussian_compose_pose(ga._c, b.to_quat()._c, out) == 0
        assert struct_bytes((ga + b.to_quat())._c) == struct_bytes(out)
        assert lib.rigid_pose3d_quat_pdf_gaussian_inverse_composition_cross_correlation(ga._c, gb._c, out) == 0
        assert struct_bytes(ga.inverse_composition_cross_correlation(gb)._c) == struct_bytes(out)
        d = ffi.new("double *")
        assert lib.rigid_pose3d_quat_pdf_gaussian_mahalanobis_distance_to(ga._c, gb._c, d) == 0
        assert ga.mahalanobis_distance_to(gb) == d[0]
        z = rng.standard_normal(7)
        s = ffi.new("rigid_pose3d_quat *")
        assert lib.rigid_pose3d_quat_pdf_gaussian_draw_single_sample(ga._c, ffi.from_buffer("double[]", z), s) == 0
        assert struct_bytes(ga.sample(z)._c) == struct_bytes(s)
        back = ffi.new("rigid_pose3d_pdf_gaussian *")
        assert lib.rigid_pose3d_pdf_gaussian_from_pose3d_quat_pdf_gaussian(ga._c, 0, ffi.NULL, back) == 0
        assert struct_bytes(ga.to_pose3d()._c) == struct_bytes(back)
    arr = rigid.pose_array(ps)
    v = rigid.poses_to_xyzq(arr)
    for k, p in enumerate(ps):
        assert v[k].tolist() == p.to_quat().as_vector().tolist() or np.allclose(v[k], p.to_quat().as_vector())
    again = rigid.poses_from_xyzq(v)
    for k, p in enumerate(ps):
        assert rigid.pose_at(again, k).allclose(p, 1e-14, 1e-14)
    with pytest.raises(rigid.ZeroQuaternionError):
        rigid.poses_from_xyzq(np.zeros((1, 7)))
    with pytest.raises(ValueError):
        rigid.poses_from_xyzq(np.zeros((2, 6)))


def test_information_forms_match_c():
    rng = np.random.default_rng(RNG_SEED + 13)
    ps = random_poses(rng, 20)
    for a, b in zip(ps, ps[1:]):
        ga, gb = rigid.Pose3DPDFGaussian(a, random_cov(rng, 6)), rigid.Pose3DPDFGaussian(b, random_cov(rng, 6))
        ia, ib = rigid.Pose3DPDFGaussianInf.from_cov(ga), rigid.Pose3DPDFGaussianInf.from_cov(gb)
        out = ffi.new("rigid_pose3d_pdf_gaussian_inf *")
        assert lib.rigid_pose3d_pdf_gaussian_inf_from_pose3d_pdf_gaussian(ga._c, out) == 0
        assert struct_bytes(ia._c) == struct_bytes(out)
        assert np.allclose(ia.cov_inv @ ga.cov, np.eye(6), atol=1e-8)
        for name, got, args in (("compose", ia + ib, (ib._c,)), ("inverse_compose", ia - ib, (ib._c,)),
                                ("inverse", -ia, ()), ("compose_pose", ia + b, (ffi.addressof(b._c),)),
                                ("change_coordinates_reference", ia.change_coordinates_reference(b),
                                 (ffi.addressof(b._c),))):
            assert getattr(lib, "rigid_pose3d_pdf_gaussian_inf_" + name)(ia._c, *args, out) == 0, name
            assert struct_bytes(got._c) == struct_bytes(out), name
        back = ia.to_cov()
        assert np.allclose(back.cov, ga.cov, rtol=1e-8, atol=1e-12) and back.mean.allclose(a, 0, 5e-324)
        qa, qb = ga.to_quat(), gb.to_quat()
        ja, jb = rigid.Pose3DQuatPDFGaussianInf.from_cov(qa), rigid.Pose3DQuatPDFGaussianInf.from_cov(qb)
        qo = ffi.new("rigid_pose3d_quat_pdf_gaussian_inf *")
        assert lib.rigid_pose3d_quat_pdf_gaussian_inf_compose(ja._c, jb._c, qo) == 0
        assert struct_bytes((ja + jb)._c) == struct_bytes(qo)
        assert lib.rigid_pose3d_quat_pdf_gaussian_inf_compose_pose(ja._c, b.to_quat()._c, qo) == 0
        assert struct_bytes((ja + b.to_quat())._c) == struct_bytes(qo)
        assert lib.rigid_pose3d_quat_pdf_gaussian_inf_inverse(ja._c, qo) == 0
        assert struct_bytes((-ja)._c) == struct_bytes(qo)
        qc = ffi.new("rigid_pose3d_quat_pdf_gaussian *")
        assert lib.rigid_pose3d_quat_pdf_gaussian_inf_to_pose3d_quat_pdf_gaussian(ja._c, qc) == 0
        assert struct_bytes(ja.to_cov()._c) == struct_bytes(qc)
    with pytest.raises(rigid.SingularError):
        rigid.Pose3DPDFGaussianInf.from_cov(rigid.Pose3DPDFGaussian(rigid.Pose3D(), np.zeros((6, 6))))
    with pytest.raises(TypeError):
        rigid.Pose3DPDFGaussianInf(rigid.Pose3D(), np.eye(6)) + rigid.Point3DPDFGaussian([0, 0, 0], np.eye(3))


def test_matmul_is_composition():
    a, b = rigid.Pose3D(1, 2, 3, 0.1, 0.2, 0.3), rigid.Pose3D(-1, 0.5, 2, -0.3, 0.1, 0.2)
    assert np.allclose((a @ b).as_matrix(), a.as_matrix() @ b.as_matrix(), atol=1e-14)
    assert (a @ b).as_vector().tolist() == (a + b).as_vector().tolist()
    assert np.allclose(a @ np.array([1.0, 2.0, 3.0]), a + np.array([1.0, 2.0, 3.0]))
    qa, qb = a.to_quat(), b.to_quat()
    assert np.allclose((qa @ qb).as_matrix(), (a @ b).as_matrix(), atol=1e-14)


def test_pose_array():
    rng = np.random.default_rng(9)
    poses = [rigid.Pose3D(*rng.uniform(-5, 5, 3), *rng.uniform(-1, 1, 3)) for _ in range(50)]
    a = rigid.PoseArray(poses)
    assert len(a) == 50 and repr(a) == "PoseArray(50 poses)"
    assert a[3].as_vector().tolist() == poses[3].as_vector().tolist()  # cached angles kept
    assert a[-1].as_vector().tolist() == poses[-1].as_vector().tolist()
    assert len(a[10:20]) == 10 and len(a[np.array([1, 4, 9])]) == 3
    with pytest.raises(IndexError):
        a[50]
    m = a.as_matrices()
    assert m.shape == (50, 4, 4)
    b = rigid.PoseArray.from_matrices(m)
    assert np.allclose(b.as_matrices(), m, atol=0)
    q = rigid.PoseArray.from_xyzq(a.as_xyzq())
    assert np.allclose(q.as_matrices(), m, atol=1e-14)
    # Composition element by element, and with one pose on either side.
    c = a @ b
    for k in (0, 17, 49):
        assert np.allclose(c[k].as_matrix(), poses[k].as_matrix() @ poses[k].as_matrix(), atol=1e-12)
    p = rigid.Pose3D(1, 0, 0, 0.5, 0, 0)
    assert np.allclose((a @ p)[5].as_matrix(), (poses[5] @ p).as_matrix(), atol=1e-14)
    assert np.allclose((p @ a)[5].as_matrix(), (p @ poses[5]).as_matrix(), atol=1e-14)
    inv = a.inverse()
    assert np.allclose((a @ inv).as_matrices(), np.eye(4), atol=1e-12)
    pts = rng.uniform(-1, 1, (50, 3))
    assert np.allclose(a.transform_points(pts)[7], poses[7].compose_point(pts[7]))
    assert pickle.loads(pickle.dumps(a)).as_matrices().tolist() == m.tolist()
    with pytest.raises(ValueError):
        a @ rigid.PoseArray(poses[:3])
    with pytest.raises(TypeError):
        rigid.PoseArray([1, 2, 3])
    bad = m.copy()
    bad[0, 0, 0] = 2
    with pytest.raises(rigid.NotARotationError):
        rigid.PoseArray(bad)
    with pytest.raises(TypeError):
        np.float64(1) + a


def test_point_batches_pass_missing_points_through():
    """One rule for the point batches (PCL's): a NaN point gives NaN, in
    compose_points as in project_n; the single calls raise."""
    p = rigid.Pose3D(1, 2, 3, 0.1, 0.2, 0.3)
    cam = rigid.Pinhole(500, 500, 320, 240)
    pts = np.array([[np.nan, np.nan, np.nan], [0.1, 0.2, 2.0]])
    assert np.isnan(p.compose_points(pts)[0]).all() and np.isfinite(p.compose_points(pts)[1]).all()
    px, behind = cam.project_n(pts)
    assert np.isnan(px[0]).all() and behind == 0
    assert np.allclose(px[1], cam.project(pts[1]))
    with pytest.raises(rigid.NonFiniteError):
        cam.project(pts[0])
    with pytest.raises(rigid.NonFiniteError):
        p.compose_point(pts[0])
