"""The C hot paths (rigid/_native.c) against the Python functions they replace:
`a + b`, `a @ b` (a pose or a (3,) array), `-a`, `se3.log` and `se3.exp` give
the same bits, raise the same errors, hand every other operand to Python,
keep no reference and leak nothing."""
import gc
import inspect
import math
import pickle
import sys
import tracemalloc

import numpy as np
import pytest

import rigid
from rigid import _native, se3
from rigid._ffi import ffi

from conftest import random_poses

SEED = 20261225


def record(p):
    return bytes(ffi.buffer(ffi.addressof(p._c)))


def edge_poses():
    """Identity, θ near 0 and π, pitch at ±90°, big and tiny translations."""
    out = [rigid.Pose3D(), rigid.Pose3D(0, 0, 0, 1e-300, 0, 0), rigid.Pose3D(1, 2, 3, math.pi, 0, 0),
           rigid.Pose3D(0, 0, 0, math.pi - 1e-9, 1e-9, 0), rigid.Pose3D(1e150, -1e150, 1e-300, 0.5, 0.2, 0.1)]
    out += [rigid.Pose3D(1, 2, 3, 0.3, s * math.pi / 2, 0.2) for s in (1, -1)]
    out += [rigid.Pose3D.from_matrix(np.diag([1.0, -1.0, -1.0, 1.0]))]
    return out


def cases():
    return edge_poses() + random_poses(np.random.default_rng(SEED), 1500)


def test_the_hot_paths_are_the_c_functions():
    for f in (rigid.Pose3D.__add__, rigid.Pose3D.__matmul__, rigid.Pose3D.__neg__):
        assert type(f).__name__ == "method_descriptor", f
    assert type(se3.log).__name__ == type(se3.exp).__name__ == "builtin_function_or_method"


def test_compose_is_the_python_path_bit_for_bit():
    ps = cases()
    rng = np.random.default_rng(SEED + 1)
    for k, a in enumerate(ps):
        b = ps[(7 * k + 3) % len(ps)]
        want = record(a.compose(b))  # the Python path
        assert record(a + b) == want and record(a @ b) == want
        assert type(a + b) is rigid.Pose3D
        p = rng.uniform(-100, 100, 3)
        got = a + p
        assert type(got) is np.ndarray and got.dtype == np.float64 and got.shape == (3,)
        assert np.array_equal(got, a.compose_point(p.tolist())) and np.array_equal(a @ p, got)


def test_inverse_log_and_exp_are_the_python_paths_bit_for_bit():
    rng = np.random.default_rng(SEED + 2)
    for a in cases():
        assert record(-a) == record(a.inverse())
        assert np.array_equal(se3.log(a), se3._python_log(a))
        xi = np.concatenate([rng.uniform(-10, 10, 3), rng.uniform(-4, 4, 3)])
        assert record(se3.exp(xi)) == record(se3._python_exp(xi))
    for xi in (np.zeros(6), np.array([0, 0, 0, math.pi, 0, 0.0]), np.array([1, 2, 3, 1e-300, 0, 0])):
        assert record(se3.exp(xi)) == record(se3._python_exp(xi))


def test_a_failed_call_raises_the_python_paths_error():
    big, one = rigid.Pose3D(1e308, 1e308, 1e308, 0.3, 0.2, 0.1), rigid.Pose3D()
    nan_point, big_point = np.array([np.nan, 0, 0]), np.array([1e308, 1e308, 1e308])
    nan_xi, big_xi = np.array([np.nan, 0, 0, 0, 0, 0]), np.array([1e308, 1e308, 0, 3, 0, 0])
    pairs = [(lambda: big + big, lambda: big.compose(big)),
             (lambda: big @ big, lambda: big.compose(big)),
             (lambda: one + nan_point, lambda: one.compose_point(nan_point.tolist())),
             (lambda: big + big_point, lambda: big.compose_point(big_point.tolist())),
             (lambda: se3.exp(nan_xi), lambda: se3._python_exp(nan_xi)),
             (lambda: se3.exp(big_xi), lambda: se3._python_exp(big_xi))]
    for native, python in pairs:
        with pytest.raises(rigid.RigidError) as e:
            native()
        with pytest.raises(rigid.RigidError) as f:
            python()
        assert type(e.value) is type(f.value) and e.value.status == f.value.status > 0
        assert str(e.value) == str(f.value)


def test_every_other_operand_goes_to_python():
    a, b = rigid.Pose3D(1, 2, 3, 0.1, 0.2, 0.3), rigid.Pose3D(0, 0, 1, 0.3, 0.2, 0.1)

    class Sub(rigid.Pose3D):
        __slots__ = ()

    s = Sub(0, 0, 1, 0.3, 0.2, 0.1)
    assert record(a + s) == record(a + b) and record(s + a) == record(b + a)
    assert isinstance(a + a.to_quat(), rigid.Pose3DQuat)
    p = np.array([1.0, 2.0, 3.0])
    want = a + p
    for other in ([1.0, 2.0, 3.0], (1, 2, 3), np.array([1, 2, 3]), np.array([1, 2, 3], dtype=np.float32),
                  np.array([[1.0, 0.0], [2.0, 0.0], [3.0, 0.0]])[:, 0], p.astype(">f8")):
        assert np.array_equal(a + other, want), other
    assert np.array_equal(a + np.array([p, p]), np.array([want, want]))
    assert record(-s) == record(-b)
    assert np.array_equal(se3.log(np.asarray(a)), se3.log(a))
    assert np.array_equal(se3.log(s), se3.log(b))
    xi = se3.log(a)
    assert record(se3.exp(xi.tolist())) == record(se3.exp(tuple(xi))) == record(se3.exp(xi))
    assert record(se3.exp(np.array([xi, xi])[:, 0:6][0])) == record(se3.exp(xi))
    for bad in (1.0, np.float64(1), "abc", None, [1.0, 2.0], np.ones(4)):
        with pytest.raises((TypeError, ValueError)):
            a + bad
        with pytest.raises((TypeError, ValueError)):
            a @ bad
    for bad in (np.ones(5), np.ones((2, 6)), "abcdef", None):
        with pytest.raises((TypeError, ValueError)):
            se3.exp(bad)
    with pytest.raises(TypeError):
        rigid.Pose3D.__add__(a)
    with pytest.raises(TypeError):
        rigid.Pose3D.__add__(a, b, b)


def test_names_docs_and_pickling_are_the_python_functions():
    assert rigid.Pose3D.__add__.__doc__.startswith("MRPT `operator+`: this ⊕ a pose")
    assert rigid.Pose3D.__matmul__.__doc__ == rigid.Pose3D.__add__.__doc__
    assert rigid.Pose3D.__neg__.__doc__ == rigid.Pose3D.inverse.__doc__
    assert se3.log.__doc__ == se3._python_log.__doc__ and se3.exp.__doc__ == se3._python_exp.__doc__
    assert str(inspect.signature(se3.log)) == "(pose, /)"
    assert str(inspect.signature(rigid.Pose3D.__matmul__)) == "(self, other, /)"
    assert se3.log.__module__ == "rigid.se3" and se3.log.__name__ == "log"
    assert pickle.loads(pickle.dumps(se3.log)) is se3.log and pickle.loads(pickle.dumps(se3.exp)) is se3.exp


def test_setup_happens_once():
    with pytest.raises(RuntimeError):
        _native.setup(None, rigid.Pose3D, np.ndarray, np.empty, 0, 0, 0, 0, 0, 0)
    with pytest.raises(RuntimeError):
        _native.accelerate("se3.log", se3._python_log, "log(pose, /)\n--\n\n")
    with pytest.raises(ValueError):
        _native.accelerate("Pose3D.__sub__", rigid.Pose3D.__sub__, "")


def test_no_reference_is_kept_and_nothing_leaks():
    a, b = rigid.Pose3D(1, 2, 3, 0.1, 0.2, 0.3), rigid.Pose3D(0, 0, 1, 0.3, 0.2, 0.1)
    p, xi = np.array([1.0, 2.0, 3.0]), np.array([0.1, 0.2, 0.3, 0.4, 0.5, 0.6])
    ops = (lambda: a + b, lambda: a @ p, lambda: -a, lambda: se3.log(a), lambda: se3.exp(xi),
           lambda: a + [1.0, 2.0, 3.0])
    for op in ops:
        op()
    gc.collect()
    counts = [sys.getrefcount(x) for x in (a, b, p, xi, rigid.Pose3D)]
    tracemalloc.start()
    for _ in range(3):
        for op in ops:
            for _ in range(2000):
                op()
    gc.collect()
    before = tracemalloc.get_traced_memory()[0]
    for op in ops:
        for _ in range(20000):
            op()
    gc.collect()
    after = tracemalloc.get_traced_memory()[0]
    tracemalloc.stop()
    assert [sys.getrefcount(x) for x in (a, b, p, xi, rigid.Pose3D)] == counts
    assert after - before < 4096, after - before


def test_rows_are_the_python_paths_bit_for_bit():
    rng = np.random.default_rng(SEED + 3)
    for a in cases()[::50]:
        for n in (1, 2, 100, 5000):
            pts = rng.uniform(-100, 100, (n, 3))
            got = a + pts
            assert type(got) is np.ndarray and got.shape == (n, 3) and got.flags.c_contiguous
            assert np.array_equal(got, a.compose_points(pts)) and np.array_equal(a @ pts, got)
    a = cases()[20]
    pts = rng.uniform(-1, 1, (10, 3))
    pts[3, 1] = np.nan  # a batch passes NaN points through, as compose_points
    assert np.array_equal(a + pts, a.compose_points(pts), equal_nan=True)
    for other in (pts[:, ::-1].copy()[:, ::-1], pts.astype(np.float32), np.zeros((0, 3)),
                  np.asfortranarray(pts)):
        assert np.array_equal(a + other, a.compose_points(other), equal_nan=True), other.shape
    # Points beyond 1e150 pass through as computed (docs/abi.md), here to inf.
    big = rigid.Pose3D(1e308, 1e308, 1e308, 0.3, 0.2, 0.1)
    got = big + np.full((4, 3), 1e308)
    assert np.isinf(got).any() and np.array_equal(got, big.compose_points(np.full((4, 3), 1e308)))
