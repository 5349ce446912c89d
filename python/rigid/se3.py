"""SE(3): the exponential map, its logarithm, adjoint and Jacobians (tutorial §9.4, §10).

Tangent vectors ξ = (t, ω) are length-6 arrays in rigid's order (translation
part first, as MRPT's `Lie::SE<3>`); poses are `rigid.Pose3D`. The `*_n`
batches take (N, 6) arrays and POSE3D_DTYPE arrays.
"""
from __future__ import annotations

from typing import Any, Optional, Union

import numpy as np
from numpy.typing import ArrayLike, NDArray

from . import _native
from ._core import POSE3D_DTYPE, Pose3D
from ._ffi import ffi, lib
from ._util import F64, T_DOUBLES, check, f64, out_array, ptr, real, struct_array

__all__ = [
    "exp", "log", "pseudo_exp", "pseudo_log", "hat", "vee", "adjoint",
    "left_jacobian", "right_jacobian", "left_jacobian_inverse", "right_jacobian_inverse",
    "jacob_dexpe_de", "jacob_dlogv_dv", "jacob_dab_da", "jacob_dab_db", "generators", "exp_n", "log_n",
]

_new = ffi.new
_addr = ffi.addressof
_log_record = lib.rigidpy_se3_log
_empty = np.empty
_from_buffer = ffi.from_buffer
_Array = NDArray[np.float64]
#: A pose: a Pose3D or a 4x4 homogeneous matrix.
_PoseLike = Union[Pose3D, ArrayLike]


def _tangent(xi: ArrayLike) -> _Array:
    return f64(xi, (6,), "xi")


def _python_exp(xi: ArrayLike, _exp: Any = lib.rigidpy_se3_exp, _obj: Any = object.__new__) -> Pose3D:
    """The true exponential e^ξ = [e^[ω]×, V(ω)·t; 0 1] (tutorial eq. 9.23–9.24)."""
    x: Any = xi
    try:
        v = x.tolist() if type(x) is np.ndarray else list(x)
        c = _exp(*v) if len(v) == 6 else None
    except TypeError:
        c = None
    if c is None:  # the error of a wrong shape or dtype
        v = _tangent(xi)
        c = _exp(*v.tolist())
    if c.reserved:
        check("rigid_se3_exp", c.reserved)
    r: Pose3D = _obj(Pose3D)
    r._c = c
    return r


def _pose(pose: _PoseLike) -> Pose3D:
    """A Pose3D, or the pose of a 4x4 homogeneous matrix."""
    if isinstance(pose, Pose3D):
        return pose
    if np.shape(pose) == (4, 4):
        return Pose3D.from_matrix(pose)
    raise TypeError("pose: expected a Pose3D or a 4x4 homogeneous matrix")


def _python_log(pose: _PoseLike) -> _Array:
    """The true logarithm (V⁻¹(ω)·t, ω), robust at θ → 0 and θ → π (eq. 9.25–9.27),
    of a Pose3D or a 4x4 homogeneous matrix."""
    c = pose._c if pose.__class__ is Pose3D else _pose(pose)._c
    out = _empty(6)
    status = _log_record(c, _from_buffer(T_DOUBLES, out))
    if status:
        check("rigid_se3_log", status)
    return out


# The C functions over the two above (_native.c: the same result, faster).
exp = _native.accelerate("se3.exp", _python_exp, f"exp(xi, /)\n--\n\n{_python_exp.__doc__}")
log = _native.accelerate("se3.log", _python_log, f"log(pose, /)\n--\n\n{_python_log.__doc__}")


def pseudo_exp(xi: ArrayLike) -> Pose3D:
    """MRPT `Lie::SE<3>::exp`: (e^[ω]×, t), the translation passed through."""
    v = _tangent(xi)
    out = _new("rigid_pose3d *")
    check("rigid_se3_pseudo_exp", lib.rigid_se3_pseudo_exp(ptr(v), out))
    return Pose3D._wrap(out)


def pseudo_log(pose: _PoseLike) -> _Array:
    """MRPT `Lie::SE<3>::log`: (t, log R), of a Pose3D or a 4x4 homogeneous matrix."""
    p = _pose(pose)
    out = np.empty(6)
    check("rigid_se3_pseudo_log", lib.rigid_se3_pseudo_log(_addr(p._c), ptr(out)))
    return out


def hat(xi: ArrayLike) -> _Array:
    """ξ^ = [[ω]× t; 0 0] (tutorial eq. 9.21)."""
    v = _tangent(xi)
    out = np.empty((4, 4))
    check("rigid_se3_hat", lib.rigid_se3_hat(ptr(v), ptr(out)))
    return out


def vee(m: ArrayLike) -> _Array:
    """ξ of a 4x4 [[ω]× t; 0 0]."""
    a = f64(m, (4, 4), "m")
    out = np.empty(6)
    check("rigid_se3_vee", lib.rigid_se3_vee(ptr(a), ptr(out)))
    return out


def adjoint(pose: Pose3D) -> _Array:
    """Ad(T) (6x6), T·e^ξ = e^{Ad(T)ξ}·T, in the (t, ω) order (tutorial §9.4)."""
    out = np.empty((6, 6))
    check("rigid_se3_adjoint", lib.rigid_se3_adjoint(_addr(pose._c), ptr(out)))
    return out


def _jac(fn: Any, name: str, xi: ArrayLike) -> _Array:
    v = _tangent(xi)
    out = np.empty((6, 6))
    check(name, fn(ptr(v), ptr(out)))
    return out


def left_jacobian(xi: ArrayLike) -> _Array:
    """The left Jacobian J_l(ξ) of SE(3)."""
    return _jac(lib.rigid_se3_left_jacobian, "rigid_se3_left_jacobian", xi)


def right_jacobian(xi: ArrayLike) -> _Array:
    """The right Jacobian J_r(ξ) = J_l(−ξ)."""
    return _jac(lib.rigid_se3_right_jacobian, "rigid_se3_right_jacobian", xi)


def left_jacobian_inverse(xi: ArrayLike) -> _Array:
    """J_l(ξ)⁻¹, exact."""
    return _jac(lib.rigid_se3_left_jacobian_inverse, "rigid_se3_left_jacobian_inverse", xi)


def right_jacobian_inverse(xi: ArrayLike) -> _Array:
    """J_r(ξ)⁻¹, exact."""
    return _jac(lib.rigid_se3_right_jacobian_inverse, "rigid_se3_right_jacobian_inverse", xi)


def jacob_dexpe_de() -> _Array:
    """MRPT `SE<3>::jacob_dexpe_de` at 0: 12x6 ∂vec(e^ε)/∂ε (tutorial eq. 10.10)."""
    out = np.empty((12, 6))
    check("rigid_se3_jacob_dexpe_de", lib.rigid_se3_jacob_dexpe_de(ptr(out)))
    return out


def jacob_dlogv_dv(pose: Pose3D) -> _Array:
    """MRPT `SE<3>::jacob_dlogv_dv`: 6x12 ∂ pseudo-log(p)/∂vec(p)."""
    out = np.empty((6, 12))
    check("rigid_se3_jacob_dlogv_dv", lib.rigid_se3_jacob_dlogv_dv(_addr(pose._c), ptr(out)))
    return out


def jacob_dab_da(a: Pose3D, b: Pose3D) -> _Array:
    """MRPT `SE<3>::jacob_dAB_dA`: 12x12 ∂vec(A·B)/∂vec(A) (tutorial eq. 7.11)."""
    out = np.empty((12, 12))
    check("rigid_se3_jacob_dab_da", lib.rigid_se3_jacob_dab_da(_addr(a._c), _addr(b._c), ptr(out)))
    return out


def jacob_dab_db(a: Pose3D, b: Pose3D) -> _Array:
    """MRPT `SE<3>::jacob_dAB_dB`: 12x12 ∂vec(A·B)/∂vec(B) (tutorial eq. 7.13)."""
    out = np.empty((12, 12))
    check("rigid_se3_jacob_dab_db", lib.rigid_se3_jacob_dab_db(_addr(a._c), _addr(b._c), ptr(out)))
    return out


def generators() -> _Array:
    """The six generators of se(3), a (6, 4, 4) array, i over (t, ω) (tutorial eq. 9.22)."""
    out = np.empty((6, 4, 4))
    check("rigid_se3_generators", lib.rigid_se3_generators(ptr(out)))
    return out


def exp_n(xi: ArrayLike, out: Optional[NDArray[Any]] = None) -> NDArray[Any]:
    """`exp` of each row of an (N, 6) array, into a POSE3D_DTYPE array."""
    v = real(xi, "xi")
    if v.ndim != 2 or v.shape[1] != 6:
        raise ValueError(f"xi: expected shape (N, 6), got {v.shape}")
    n = v.shape[0]
    if out is None:
        out = np.empty(n, dtype=POSE3D_DTYPE)
    elif not (isinstance(out, np.ndarray) and out.dtype == POSE3D_DTYPE and out.shape == (n,)
              and out.flags.c_contiguous and out.flags.writeable):
        raise ValueError("out: expected a writable C-contiguous POSE3D_DTYPE array of length N")
    po = ffi.cast("rigid_pose3d *", ffi.from_buffer(out, require_writable=True))
    check("rigid_se3_exp_n", lib.rigid_se3_exp_n(ptr(v) if n else ffi.NULL, po if n else ffi.NULL, n))
    return out


def log_n(poses: ArrayLike, out: Optional[_Array] = None) -> _Array:
    """`log` of each element of a POSE3D_DTYPE array, into an (N, 6) array."""
    p, pp = struct_array(poses, POSE3D_DTYPE, "rigid_pose3d", "poses")
    n = p.shape[0]
    dst = out_array(out, (n, 6))
    if not dst.flags.c_contiguous:
        raise ValueError("out: must be C-contiguous")
    check("rigid_se3_log_n", lib.rigid_se3_log_n(pp, ptr(dst), n))
    return dst
