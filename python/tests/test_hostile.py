"""Hostile input from Python never crashes the interpreter: every public
entry point, fed wrong types, shapes, dtypes, layouts, NaN, infinities and
the ends of the double range, returns or raises a Python exception."""
import math

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

import rigid

BAD_SCALARS = [float("nan"), float("inf"), -float("inf"), 1e308, -1e308, 5e-324, 0.0, -0.0]
BAD_OBJECTS = [None, "abc", b"\x00", [], [1.0], [1.0, 2.0], {}, object(), np.zeros((2, 2)),
               np.zeros(3, dtype=np.complex128), np.array(["a", "b", "c"]), np.zeros((0, 3)),
               np.full((5, 3), np.nan), np.zeros((3, 3))[:, ::2], np.ones((4, 3), dtype=np.int8),
               np.broadcast_to(np.ones(3), (3, 3))]


def _pose():
    return rigid.Pose3D(1, 2, 3, 0.1, 0.2, 0.3)


def entry_points():
    p, q = _pose(), _pose().to_quat()
    g = rigid.Pose3DPDFGaussian(p, np.eye(6) * 1e-2)
    cam = rigid.Pinhole(500, 500, 320, 240)
    it = rigid.PoseInterpolator(np.arange(4.0), np.zeros((4, 6)))
    return [
        rigid.Pose3D, rigid.Pose3D.from_matrix, rigid.Pose3D.from_string, rigid.Pose3D.from_12_vector,
        rigid.Pose3D.from_rotation_translation, rigid.Pose3DQuat, rigid.Pose3DQuat.from_string,
        rigid.Quaternion, rigid.Quaternion.from_rotation_matrix, rigid.Quaternion.exp,
        p.compose, p.__add__, p.__sub__, p.compose_point, p.inverse_compose_point, p.compose_points,
        p.inverse_compose_points, p.distance_to, p.distance_3d_to, p.spherical_coordinates,
        p.is_horizontal, p.slerp, p.geodesic, p.allclose, q.compose, q.__add__, q.compose_point,
        q.compose_points, rigid.so3.exp, rigid.so3.log, rigid.so3.hat, rigid.so3.vee_RmRt,
        rigid.so3.left_jacobian, rigid.so3.jacob_dlogv_dv, rigid.se3.exp, rigid.se3.log,
        rigid.se3.hat, rigid.se3.vee, rigid.se3.adjoint, rigid.se3.left_jacobian_inverse,
        rigid.se3.exp_n, rigid.se3.log_n, rigid.compose_n, rigid.poses_from_matrices,
        rigid.poses_from_xyzq, rigid.poses_to_matrices, rigid.average, g.compose, g.__add__,
        g.sample, g.samples, g.evaluate_pdf, g.mahalanobis_distance_to, cam.project,
        cam.project_n, it.interpolate, rigid.Pose3DPDFGaussian, rigid.Point3DPDFGaussian,
    ]


ENTRY = entry_points()
values = st.one_of(st.sampled_from(BAD_SCALARS), st.sampled_from(BAD_OBJECTS),
                   st.floats(allow_nan=True, allow_infinity=True),
                   st.lists(st.floats(allow_nan=True, allow_infinity=True), min_size=0, max_size=8))


@settings(max_examples=600, deadline=None, derandomize=True, database=None)
@given(st.sampled_from(range(len(ENTRY))), st.lists(values, min_size=0, max_size=3))
def test_hostile_arguments_raise_python_exceptions(k, args):
    f = ENTRY[k]
    args = [np.array(a) if isinstance(a, list) and len(a) in (3, 6, 9, 16) else a for a in args]
    try:
        f(*args)
    except (TypeError, ValueError, AttributeError, OverflowError, KeyError, IndexError):
        pass


@pytest.mark.parametrize("v", BAD_SCALARS)
def test_scalar_ends_of_the_range(v):
    """Each result is finite, or the call raises: never OK with NaN or inf."""
    for args in [(v, 0, 0, 0, 0, 0), (0, 0, 0, v, 0, 0), (0, 0, 0, 0, v, 0)]:
        try:
            p = rigid.Pose3D(*args)
        except rigid.NonFiniteError:
            assert not math.isfinite(v)
            continue
        assert np.isfinite(p.as_matrix()).all()
        for op in (lambda: p + p, lambda: -p, lambda: p - p, lambda: rigid.se3.log(p)):
            try:
                r = op()
            except rigid.NotRepresentableError:
                assert abs(v) >= 1e300
                continue
            assert np.isfinite(np.asarray(r)).all()


def test_distances_at_the_end_of_the_range():
    assert rigid.Pose3D(1e300, 0, 0).distance_to(rigid.Pose3D(-1e300, 0, 0)) == 2e300
    with pytest.raises(rigid.NotRepresentableError):
        rigid.Pose3D(1e308, 0, 0).distance_to(rigid.Pose3D(-1e308, 0, 0))


def test_numpy_operands_do_not_act_on_the_matrix():
    # numpy treated a pose as its 4x4 matrix: `p + np.float64(1)` was a 4x4 array.
    p = _pose()
    for pose in (p, p.to_quat()):
        for bad in (np.float64(1), np.ones(4), np.int32(2)):
            with pytest.raises(TypeError):
                pose + bad
            with pytest.raises(TypeError):
                bad + pose
        with pytest.raises(TypeError):
            np.float64(2) * pose
    g = rigid.Pose3DPDFGaussian(p, np.eye(6) * 1e-2)
    with pytest.raises(TypeError):
        np.float64(1) + g


def test_a_point_with_nan_raises_its_status():
    # The NaN error was swallowed by `__add__`'s fallback ("unsupported operand").
    for pose in (_pose(), _pose().to_quat()):
        for point in ([float("nan"), 0.0, 0.0], (0.0, float("inf"), 0.0), np.array([0.0, 0.0, np.nan])):
            with pytest.raises(rigid.NonFiniteError):
                pose + point


def test_interpolator_times_must_increase():
    # Unsorted times gave a wrong pose flagged valid.
    for t in ([2.0, 1.0, 3.0], [0.0, 0.0, 1.0], [0.0, float("nan"), 1.0], [0.0, 1.0, float("inf")]):
        with pytest.raises(ValueError):
            rigid.PoseInterpolator(t, np.zeros((3, 6)))
    it = rigid.PoseInterpolator([0.0, 1.0, 2.0], np.zeros((3, 6)))
    assert it.interpolate(0.5)[1]


def test_bad_values_are_refused_at_construction():
    # They were accepted until first use.
    with pytest.raises(rigid.NonFiniteError):
        rigid.Quaternion(float("nan"), 0, 0, 0)
    with pytest.raises(rigid.InvalidArgumentError):
        rigid.Pinhole(0, 0, 0, 0)
    with pytest.raises(rigid.NonFiniteError):
        rigid.Pinhole(500, 500, float("inf"), 240)
    bad_cov = np.eye(6)
    bad_cov[0, 0] = -1
    with pytest.raises(rigid.NotSymmetricPSDError):
        rigid.Pose3DPDFGaussian(_pose(), bad_cov)
    with pytest.raises(rigid.NonFiniteError):
        rigid.Pose3DPDFGaussian(_pose(), np.full((6, 6), np.nan))
    asym = np.eye(7)
    asym[0, 1] = 1
    with pytest.raises(rigid.NotSymmetricPSDError):
        rigid.Pose3DQuatPDFGaussian(_pose().to_quat(), asym)


def test_everything_pickles_as_it_was():
    import pickle
    lock = rigid.Pose3D(1, 2, 3, 0.7, math.pi / 2, -0.4)  # R alone gives other angles at the lock
    back = pickle.loads(pickle.dumps(lock))
    assert back.as_vector().tolist() == lock.as_vector().tolist()
    objs = [rigid.Quaternion(0.5, 0.5, -0.5, 0.5), rigid.Pinhole(500, 510, 320, 240),
            rigid.Pose3DPDFGaussian(_pose(), np.eye(6) * 1e-2),
            rigid.Pose3DQuatPDFGaussian(_pose().to_quat(), np.eye(7) * 1e-2),
            rigid.PoseInterpolator([0.0, 1.0, 2.0], np.arange(18.0).reshape(3, 6) / 10, method="linear2neig")]
    for o in objs[:-1]:
        b = pickle.loads(pickle.dumps(o))
        assert type(b) is type(o) and repr(b) == repr(o)
    it = pickle.loads(pickle.dumps(objs[-1]))
    assert it.method == objs[-1].method and np.array_equal(it.path, objs[-1].path)
    assert it.interpolate(0.5)[0].as_vector().tolist() == objs[-1].interpolate(0.5)[0].as_vector().tolist()
    with pytest.raises(ValueError):
        rigid._core._pose3d_record(b"short")


def test_subclasses_compose_and_log_takes_a_matrix():
    class Mine(rigid.Pose3D):
        pass

    a, b = Mine(1, 2, 3, 0.1, 0.2, 0.3), Mine(0, 0, 1)
    assert (a + b).as_vector().tolist() == (rigid.Pose3D(1, 2, 3, 0.1, 0.2, 0.3) + rigid.Pose3D(0, 0, 1)).as_vector().tolist()
    p = _pose()
    assert np.array_equal(rigid.se3.log(p.as_matrix()), rigid.se3.log(p))
    assert np.array_equal(rigid.se3.pseudo_log(p.as_matrix()), rigid.se3.pseudo_log(p))
    with pytest.raises(TypeError):
        rigid.se3.log(np.eye(3))


def test_complex_arrays_are_refused_not_cast():
    # numpy's cast to float64 drops the imaginary parts with a warning: rigid
    # raises instead, whatever the entry point (and 0j parts too: a dtype rule).
    p = _pose()
    g = rigid.Pose3DPDFGaussian(p, np.eye(6) * 1e-2)
    calls = [
        lambda z: p.compose_points(np.ones((4, 3), dtype=z)),
        lambda z: rigid.Pose3D.from_matrix(np.eye(4, dtype=z)),
        lambda z: rigid.poses_from_xyzq(np.array([[0, 0, 0, 1, 0, 0, 0]], dtype=z)),
        lambda z: rigid.poses_from_matrices(np.eye(4, dtype=z)[None]),
        lambda z: rigid.PoseArray.from_xyzq(np.array([[0, 0, 0, 1, 0, 0, 0]], dtype=z)),
        lambda z: rigid.se3.exp_n(np.zeros((2, 6), dtype=z)),
        lambda z: rigid.se3.log(np.eye(4, dtype=z)),
        lambda z: g.samples(np.zeros((2, 6), dtype=z)),
        lambda z: rigid.PoseInterpolator(np.arange(4.0, dtype=z), np.zeros((4, 6))),
        lambda z: rigid.information_from_covariance(np.eye(6, dtype=z)),
        lambda z: rigid.information_from_sigmas(np.ones(6, dtype=z)),
    ]
    for call in calls:
        call(np.float64)
        with pytest.raises(TypeError, match="complex"):
            call(np.complex128)
    for z in ([1 + 1j, 2, 3], np.array([1, 2, 3], dtype=np.complex64)):
        with pytest.raises(TypeError):
            p.compose_points(np.array([z]))
        with pytest.raises(ValueError, match="3 numbers"):
            p + np.array(z)
