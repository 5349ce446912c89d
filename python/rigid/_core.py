"""Quaternion, Pose3D, Pose3DQuat and Pinhole: immutable values over rigid's C structs.

Each method is one call of the C function it names; a status other than OK
raises the matching RigidError subclass and nothing is returned. Angles are
radians, matrices row-major numpy arrays, points anything of 3 numbers (one
point) or an (N, 3) array (a batch).
"""
from __future__ import annotations

import math
from typing import Any, Iterator, Literal, Optional, Sequence, Tuple, Union, overload

import numpy as np
from numpy.typing import ArrayLike, NDArray

from . import _native
from ._errors import InvalidArgumentError, NonFiniteError, RigidError, raise_status
from ._ffi import ffi, lib
from ._util import (F64, T_DOUBLES, check, f64, optional_ptr, out_array, point3d, points_in, points_out, ptr, real,
                    scalar_out, struct_array)

_new = ffi.new
_obj = object.__new__
_buffer = ffi.buffer
_from_buffer = ffi.from_buffer
_frombuffer = np.frombuffer
_ndarray = np.ndarray
_array = np.array
_T_POSE = ffi.typeof("rigid_pose3d *")
_T_POSEQ = ffi.typeof("rigid_pose3d_quat *")
_T_POINT = ffi.typeof("rigid_point3d *")
_T_QUAT = ffi.typeof("rigid_quaternion *")
_addr = ffi.addressof
_typeof = ffi.typeof
_value = lib.rigidpy_pose3d_value
_compose = lib.rigidpy_pose3d_compose
_inverse_compose = lib.rigidpy_pose3d_inverse_compose
_inverse = lib.rigidpy_pose3d_inverse
_compose_xyz = lib.rigidpy_pose3d_compose_point
_inverse_compose_xyz = lib.rigidpy_pose3d_inverse_compose_point
_compose_packed = lib.rigidpy_pose3d_compose_packed
_inverse_compose_packed = lib.rigidpy_pose3d_inverse_compose_packed
_empty = np.empty

_Array = NDArray[np.float64]
#: One point: 3 numbers or a (3,) array.
_Point = Union[Sequence[float], NDArray[Any]]


def _rows(kernel: Any, function: str, c: Any, points: _Array, shape: Tuple[int, ...]) -> Optional[_Array]:
    """`kernel` (a packed-rows helper) of the pose record `c` over the rows of
    `points`, an ndarray of shape `shape`, when it is a C-contiguous float64
    (N, 3), N ≥ 1, into a fresh (N, 3) array: the small-batch path, no view
    records. None for any other array (the general path then checks it,
    copies or refuses it)."""
    if len(shape) == 2 and shape[1] == 3 and shape[0] and points.dtype is F64:
        try:
            src = _from_buffer(T_DOUBLES, points)
        except ValueError:  # not C-contiguous
            return None
        dst = _empty(shape)
        status = kernel(c, src, _from_buffer(T_DOUBLES, dst), shape[0])
        if status:
            check(function, status)
        return dst
    return None


def _points(function: Any, name: str, c: Any, points: ArrayLike, out: Optional[_Array]) -> _Array:
    """`function` (`rigid_pose3d_compose_points` or its inverse) of the pose
    record `c` over any (N, 3) array-like, through view records (any
    whole-double strides, no copy); into `out` when given."""
    src, view = points_in(points)
    dst, oview = points_out(out, src.shape[0])
    check(name, function(_addr(c), src.shape[0], view, oview, ffi.NULL, ffi.NULL))
    return dst


#: The numpy dtype of `struct rigid_pose3d` (batches of poses: `compose_n`, `se3.exp_n`).
POSE3D_DTYPE = np.dtype([
    ("x", F64), ("y", F64), ("z", F64), ("rot", F64, (3, 3)),
    ("yaw", F64), ("pitch", F64), ("roll", F64), ("ypr_cached", np.uint32), ("reserved", np.uint32),
])
#: The numpy dtype of `struct rigid_stamped_pose` (`t x y z yaw pitch roll`).
STAMPED_POSE_DTYPE = np.dtype([(k, F64) for k in ("t", "x", "y", "z", "yaw", "pitch", "roll")])
assert POSE3D_DTYPE.itemsize == ffi.sizeof("rigid_pose3d")
assert STAMPED_POSE_DTYPE.itemsize == ffi.sizeof("rigid_stamped_pose")

#: Interpolation methods of `PoseInterpolator`, MRPT `TInterpolatorMethod` names.
INTERPOLATION_METHODS = {
    "spline": lib.RIGID_INTERP_SPLINE,
    "linear2neig": lib.RIGID_INTERP_LINEAR_2_NEIG,
    "linear4neig": lib.RIGID_INTERP_LINEAR_4_NEIG,
    "ssLLLL": lib.RIGID_INTERP_SSLLLL,
    "ssLSLL": lib.RIGID_INTERP_SSLSLL,
    "linearSlerp": lib.RIGID_INTERP_LINEAR_SLERP,
    "splineSlerp": lib.RIGID_INTERP_SPLINE_SLERP,
}


def _mat(n: int, m: Optional[int] = None) -> _Array:
    return np.empty((n, n if m is None else m), dtype=F64)


def _is_batch(p: Any) -> bool:
    return isinstance(p, np.ndarray) and p.ndim == 2


def _point_in(p: Any) -> Any:
    """A `rigid_point3d *` over a float64 (3,) array (no copy), or from 3 numbers."""
    if type(p) is _ndarray and p.dtype == F64 and p.shape == (3,) and p.flags.c_contiguous:
        return _from_buffer(_T_POINT, p)
    return point3d(p)


def _xyz(p: Any) -> Tuple[float, float, float]:
    """Three floats of a point: a (3,) array, or any 3 numbers."""
    try:
        x, y, z = p.tolist() if type(p) is _ndarray else p
        return float(x), float(y), float(z)
    except (TypeError, ValueError):
        raise ValueError("point: expected 3 numbers") from None


def _point_out(c: Any) -> _Array:
    """The (3,) float64 array over a `rigid_point3d` result (no copy)."""
    return _frombuffer(_buffer(c), F64)


def _text(fn: Any, c: Any, exact: bool) -> str:
    buf = _new("char[]", lib.RIGID_TEXT_CAPACITY)
    n = _new("size_t *")
    check(fn.__name__, fn(c, lib.RIGID_TEXT_EXACT if exact else lib.RIGID_TEXT_MRPT, buf,
                          lib.RIGID_TEXT_CAPACITY, n))
    return str(ffi.string(buf, n[0]).decode())


def _parse(fn: Any, ctype: str, text: Union[str, bytes]) -> Any:
    data = text.encode() if isinstance(text, str) else bytes(text)
    out = _new(ctype)
    check(fn.__name__, fn(data, len(data), out))
    return out


class Quaternion:
    """A quaternion (qr, qx, qy, qz), MRPT `CQuaternionDouble`: not normalized on
    construction (as MRPT); `normalized()` gives the unit one with qr ≥ 0."""

    __slots__ = ("_c",)
    _c: Any
    # numpy defers to the class: `np.float64(2) * p` raises instead of acting on the matrix.
    __array_ufunc__ = None

    def __init__(self, qr: float = 1.0, qx: float = 0.0, qy: float = 0.0, qz: float = 0.0) -> None:
        """(qr, qx, qy, qz), finite; NonFiniteError otherwise."""
        v = (float(qr), float(qx), float(qy), float(qz))
        if not all(map(math.isfinite, v)):
            raise NonFiniteError("Quaternion", lib.RIGID_STATUS_NON_FINITE)
        self._c = _new("rigid_quaternion *", v)

    def __reduce__(self) -> Tuple[Any, ...]:
        return (Quaternion, (self.qr, self.qx, self.qy, self.qz))

    @classmethod
    def _wrap(cls, c: Any) -> Quaternion:
        q = object.__new__(cls)
        q._c = c
        return q

    @property
    def qr(self) -> float:
        """The scalar part (MRPT `r()`)."""
        v: float = self._c.qr
        return v

    @property
    def qx(self) -> float:
        """The x of the vector part (MRPT `x()`)."""
        v: float = self._c.qx
        return v

    @property
    def qy(self) -> float:
        """The y of the vector part (MRPT `y()`)."""
        v: float = self._c.qy
        return v

    @property
    def qz(self) -> float:
        """The z of the vector part (MRPT `z()`)."""
        v: float = self._c.qz
        return v

    w, x, y, z = qr, qx, qy, qz

    @classmethod
    def from_rotation_matrix(cls, rot: ArrayLike) -> Quaternion:
        """MRPT `CPose3D::getAsQuaternion` of a rotation matrix (tutorial eq. 2.13)."""
        r = f64(rot, (3, 3), "rot")
        out = _new("rigid_quaternion *")
        check("rigid_quaternion_from_rotation_matrix", lib.rigid_quaternion_from_rotation_matrix(ptr(r), out))
        return cls._wrap(out)

    @classmethod
    def exp(cls, w: ArrayLike) -> Quaternion:
        """MRPT `CQuaternion::exp`: the unit quaternion of the rotation vector `w`."""
        v = f64(w, (3,), "w")
        out = _new("rigid_quaternion *")
        check("rigid_quaternion_exp", lib.rigid_quaternion_exp(ptr(v), out))
        return cls._wrap(out)

    def ln(self) -> _Array:
        """MRPT `CQuaternion::ln`: the rotation vector of this (normalized) quaternion."""
        out = np.empty(3)
        check("rigid_quaternion_ln", lib.rigid_quaternion_ln(self._c, ptr(out)))
        return out

    def normalized(self) -> Quaternion:
        """MRPT `CQuaternion::normalize`: q/‖q‖ with qr ≥ 0 (tutorial eq. 1.6)."""
        out = _new("rigid_quaternion *")
        check("rigid_quaternion_normalize", lib.rigid_quaternion_normalize(self._c, out))
        return self._wrap(out)

    def normalization_jacobian(self) -> _Array:
        """MRPT `CQuaternion::normalizationJacobian`: 4x4 ∂(q/‖q‖)/∂q (tutorial eq. 1.7)."""
        out = _mat(4)
        check("rigid_quaternion_normalization_jacobian",
              lib.rigid_quaternion_normalization_jacobian(self._c, ptr(out)))
        return out

    def conj(self) -> Quaternion:
        """MRPT `CQuaternion::conj`: (qr, −qx, −qy, −qz)."""
        out = _new("rigid_quaternion *")
        check("rigid_quaternion_conj", lib.rigid_quaternion_conj(self._c, out))
        return self._wrap(out)

    def __mul__(self, other: Quaternion) -> Quaternion:
        """MRPT `CQuaternion::crossProduct`: the Hamilton product (tutorial eq. 1.4)."""
        if not isinstance(other, Quaternion):
            return NotImplemented
        out = _new("rigid_quaternion *")
        check("rigid_quaternion_cross_product", lib.rigid_quaternion_cross_product(self._c, other._c, out))
        return self._wrap(out)

    def rotate(self, point: _Point) -> _Array:
        """MRPT `CQuaternion::rotatePoint`: q·p·q* (tutorial eq. 1.8)."""
        out = _new("rigid_point3d *")
        check("rigid_quaternion_rotate_point", lib.rigid_quaternion_rotate_point(self._c, _point_in(point), out))
        return _point_out(out)

    def inverse_rotate(self, point: _Point) -> _Array:
        """MRPT `CQuaternion::inverseRotatePoint`: q*·p·q."""
        out = _new("rigid_point3d *")
        check("rigid_quaternion_inverse_rotate_point",
              lib.rigid_quaternion_inverse_rotate_point(self._c, _point_in(point), out))
        return _point_out(out)

    @classmethod
    def from_scipy(cls, rotation: Any) -> Quaternion:
        """The quaternion of a `scipy.spatial.transform.Rotation` (one rotation).
        scipy orders (x, y, z, w), scalar last; rigid (qr, qx, qy, qz), scalar first."""
        x, y, z, w = np.asarray(rotation.as_quat(), dtype=np.float64).reshape(4)
        return cls(w, x, y, z)

    def to_scipy(self) -> Any:
        """This rotation as a `scipy.spatial.transform.Rotation` (q/‖q‖; scipy's
        (x, y, z, w) order)."""
        from scipy.spatial.transform import Rotation

        return Rotation.from_quat([self.qx, self.qy, self.qz, self.qr])

    def rotation_matrix(self) -> _Array:
        """MRPT `CQuaternion::rotationMatrix` (tutorial eq. 2.9)."""
        out = _mat(3)
        check("rigid_quaternion_rotation_matrix", lib.rigid_quaternion_rotation_matrix(self._c, ptr(out)))
        return out

    @overload
    def rpy(self, jacobians: Literal[False] = ...) -> Tuple[float, float, float]: ...
    @overload
    def rpy(self, jacobians: Literal[True]) -> Tuple[Tuple[float, float, float], _Array]: ...
    @overload
    def rpy(self, jacobians: bool) -> Union[Tuple[float, float, float], Tuple[Tuple[float, float, float], _Array]]: ...

    def rpy(self, jacobians: bool = False) -> Union[Tuple[float, float, float], Tuple[Tuple[float, float, float], _Array]]:
        """MRPT `CQuaternion::rpy_and_jacobian`: (roll, pitch, yaw), and with
        `jacobians` the 3x4 ∂(roll, pitch, yaw)/∂q (tutorial eq. 2.15)."""
        r, p, y = _new("double *"), _new("double *"), _new("double *")
        jac = _mat(3, 4) if jacobians else None
        check("rigid_quaternion_rpy_and_jacobian", lib.rigid_quaternion_rpy_and_jacobian(
            self._c, r, p, y, optional_ptr(jac)))
        rpy = (float(r[0]), float(p[0]), float(y[0]))
        return (rpy, jac) if jac is not None else rpy

    def slerp(self, other: Quaternion, t: float) -> Quaternion:
        """MRPT `mrpt::math::slerp(q0, q1, t, q)`: the shorter arc, exact at every angle."""
        out = _new("rigid_quaternion *")
        check("rigid_quaternion_slerp", lib.rigid_quaternion_slerp(self._c, other._c, t, out))
        return self._wrap(out)

    def __array__(self, dtype: Any = None, copy: Any = None) -> NDArray[Any]:
        return np.array((self._c.qr, self._c.qx, self._c.qy, self._c.qz), dtype=dtype)

    def __iter__(self) -> Iterator[float]:
        """qr, qx, qy, qz in turn."""
        c = self._c
        return iter((c.qr, c.qx, c.qy, c.qz))

    def __eq__(self, other: object) -> bool:
        """Equal entries (not the same rotation: q and −q differ)."""
        if not isinstance(other, Quaternion):
            return NotImplemented
        return tuple(self) == tuple(other)

    __hash__ = None  # type: ignore[assignment]

    def __repr__(self) -> str:
        c = self._c
        return f"Quaternion({c.qr!r}, {c.qx!r}, {c.qy!r}, {c.qz!r})"


class _Translated:
    """The translation of a pose record `_c` (its fields x, y, z), as Pose3D
    and Pose3DQuat read it."""

    __slots__ = ()
    _c: Any

    @property
    def x(self) -> float:
        """The translation's x (MRPT `x()`)."""
        v: float = self._c.x
        return v

    @property
    def y(self) -> float:
        """The translation's y (MRPT `y()`)."""
        v: float = self._c.y
        return v

    @property
    def z(self) -> float:
        """The translation's z (MRPT `z()`)."""
        v: float = self._c.z
        return v

    @property
    def translation(self) -> _Array:
        """The translation (x, y, z), a new array."""
        return np.array((self._c.x, self._c.y, self._c.z))


class Pose3D(_Translated):
    """An SE(3) pose (x, y, z, yaw, pitch, roll), MRPT `CPose3D` (tutorial §2.1):
    a rotation matrix with its yaw/pitch/roll cached when given.

    `a + b` composes (a ⊕ b), `a - b` is a ⊖ b = b⁻¹ ⊕ a, `-a` the inverse,
    `pose + point` transforms one point or an (N, 3) array of points.
    `np.asarray(pose)` is the 4x4 homogeneous matrix; `repr` the MRPT text."""

    __slots__ = ("_c",)
    _c: Any
    # numpy defers to the class: `np.float64(2) * p` raises instead of acting on the matrix.
    __array_ufunc__ = None

    def __init__(self, x: float = 0.0, y: float = 0.0, z: float = 0.0,
                 yaw: float = 0.0, pitch: float = 0.0, roll: float = 0.0) -> None:
        """MRPT `CPose3D(x, y, z, yaw, pitch, roll)`, angles in radians."""
        out = _new(_T_POSE)
        check("rigid_pose3d_from_xyz_yaw_pitch_roll",
              lib.rigid_pose3d_from_xyz_yaw_pitch_roll(x, y, z, yaw, pitch, roll, out))
        self._c = _value(out)

    @classmethod
    def _wrap(cls, c: Any) -> Pose3D:
        """A Pose3D over a `rigid_pose3d *` result (copied) or a by-value record."""
        p = _obj(cls)
        p._c = _value(c) if _typeof(c) is _T_POSE else c
        return p

    # -- construction ----------------------------------------------------------
    @classmethod
    def identity(cls) -> Pose3D:
        """The identity pose."""
        return cls()

    @classmethod
    def from_matrix(cls, m: ArrayLike) -> Pose3D:
        """MRPT `CPose3D(CMatrixDouble44)`: from a homogeneous matrix (its rotation checked)."""
        a = f64(m, (4, 4), "m")
        out = _new("rigid_pose3d *")
        check("rigid_pose3d_from_homogeneous_matrix", lib.rigid_pose3d_from_homogeneous_matrix(ptr(a), out))
        return cls._wrap(out)

    @classmethod
    def from_rotation_translation(cls, rot: ArrayLike, t: ArrayLike) -> Pose3D:
        """MRPT `CPose3D(rot, t)`."""
        r, v = f64(rot, (3, 3), "rot"), f64(t, (3,), "t")
        out = _new("rigid_pose3d *")
        check("rigid_pose3d_from_rotation_and_translation",
              lib.rigid_pose3d_from_rotation_and_translation(ptr(r), ptr(v), out))
        return cls._wrap(out)

    @classmethod
    def from_scipy(cls, rotation: Any, t: ArrayLike = (0.0, 0.0, 0.0)) -> Pose3D:
        """The pose of a `scipy.spatial.transform.Rotation` and a translation, R
        taken from scipy's matrix (`rigid_pose3d_from_rotation_and_translation`)."""
        return cls.from_rotation_translation(np.asarray(rotation.as_matrix(), dtype=np.float64).reshape(3, 3), t)

    def to_scipy(self) -> Any:
        """The rotation as a `scipy.spatial.transform.Rotation` (from R)."""
        from scipy.spatial.transform import Rotation

        return Rotation.from_matrix(self.rotation_matrix)

    @classmethod
    def from_quaternion(cls, q: Quaternion, t: _Point = (0.0, 0.0, 0.0)) -> Pose3D:
        """MRPT `CPose3D(CQuaternionDouble, x, y, z)`."""
        x, y, z = (float(v) for v in t)
        out = _new("rigid_pose3d *")
        check("rigid_pose3d_from_quaternion_and_translation",
              lib.rigid_pose3d_from_quaternion_and_translation(q._c, x, y, z, out))
        return cls._wrap(out)

    @classmethod
    def from_string(cls, text: str) -> Pose3D:
        """MRPT `CPose3D::FromString`: "[x y z yaw pitch roll]", angles in degrees."""
        return cls._wrap(_parse(lib.rigid_pose3d_from_string, "rigid_pose3d *", text))

    @classmethod
    def from_12_vector(cls, v: ArrayLike) -> Pose3D:
        """MRPT `CPose3D::setFrom12Vector`: the rotation's columns, then t."""
        a = f64(v, (12,), "v")
        out = _new("rigid_pose3d *")
        check("rigid_pose3d_from_12_vector", lib.rigid_pose3d_from_12_vector(ptr(a), out))
        return cls._wrap(out)

    # -- components ------------------------------------------------------------
    def ypr(self) -> Tuple[float, float, float]:
        """MRPT `getYawPitchRoll`: (yaw, pitch, roll), pitch in [−π/2, π/2] (tutorial eq. 2.21)."""
        y, p, r = _new("double *"), _new("double *"), _new("double *")
        check("rigid_pose3d_get_yaw_pitch_roll", lib.rigid_pose3d_get_yaw_pitch_roll(_addr(self._c), y, p, r))
        return float(y[0]), float(p[0]), float(r[0])

    @property
    def yaw(self) -> float:
        """MRPT `yaw()`: the rotation about z (rad)."""
        return self.ypr()[0]

    @property
    def pitch(self) -> float:
        """MRPT `pitch()`: the rotation about y (rad)."""
        return self.ypr()[1]

    @property
    def roll(self) -> float:
        """MRPT `roll()`: the rotation about x (rad)."""
        return self.ypr()[2]

    @property
    def rotation_matrix(self) -> _Array:
        """MRPT `getRotationMatrix`."""
        return np.frombuffer(ffi.buffer(self._c.rot), dtype=F64).reshape(3, 3).copy()

    def as_matrix(self) -> _Array:
        """MRPT `getHomogeneousMatrix`: the 4x4 [R t; 0 1]."""
        out = _mat(4)
        check("rigid_pose3d_get_homogeneous_matrix", lib.rigid_pose3d_get_homogeneous_matrix(_addr(self._c), ptr(out)))
        return out

    def inverse_matrix(self) -> _Array:
        """MRPT `getInverseHomogeneousMatrix`: [Rᵀ −Rᵀt; 0 1]."""
        out = _mat(4)
        check("rigid_pose3d_get_inverse_homogeneous_matrix",
              lib.rigid_pose3d_get_inverse_homogeneous_matrix(_addr(self._c), ptr(out)))
        return out

    def as_vector(self) -> _Array:
        """MRPT `asVectorVal`: [x y z yaw pitch roll]."""
        out = np.empty(6)
        check("rigid_pose3d_as_vector", lib.rigid_pose3d_as_vector(_addr(self._c), ptr(out)))
        return out

    def as_12_vector(self) -> _Array:
        """MRPT `getAs12Vector`: the rotation's columns, then t."""
        out = np.empty(12)
        check("rigid_pose3d_get_as_12_vector", lib.rigid_pose3d_get_as_12_vector(_addr(self._c), ptr(out)))
        return out

    @overload
    def as_quaternion(self, jacobians: Literal[False] = ...) -> Quaternion: ...
    @overload
    def as_quaternion(self, jacobians: Literal[True]) -> Tuple[Quaternion, _Array]: ...
    @overload
    def as_quaternion(self, jacobians: bool) -> Union[Quaternion, Tuple[Quaternion, _Array]]: ...

    def as_quaternion(self, jacobians: bool = False) -> Union[Quaternion, Tuple[Quaternion, _Array]]:
        """MRPT `getAsQuaternion` (tutorial eq. 2.3–2.6); with `jacobians`, also the
        4x3 ∂q/∂(yaw, pitch, roll) (eq. 2.8)."""
        out = _new("rigid_quaternion *")
        jac = _mat(4, 3) if jacobians else None
        check("rigid_pose3d_get_as_quaternion", lib.rigid_pose3d_get_as_quaternion(
            _addr(self._c), out, optional_ptr(jac)))
        q = Quaternion._wrap(out)
        return (q, jac) if jac is not None else q

    def to_quat(self) -> Pose3DQuat:
        """MRPT `CPose3DQuat(CPose3D)`."""
        out = _new("rigid_pose3d_quat *")
        check("rigid_pose3d_quat_from_pose3d", lib.rigid_pose3d_quat_from_pose3d(_addr(self._c), out))
        return Pose3DQuat._wrap(out)

    # -- algebra ---------------------------------------------------------------
    @overload
    def compose(self, other: Pose3D, jacobians: Literal[False] = ...) -> Pose3D: ...
    @overload
    def compose(self, other: Pose3D, jacobians: Literal[True]) -> Tuple[Pose3D, _Array, _Array]: ...
    @overload
    def compose(self, other: Pose3D, jacobians: bool) -> Union[Pose3D, Tuple[Pose3D, _Array, _Array]]: ...

    def compose(self, other: Pose3D, jacobians: bool = False) -> Union[Pose3D, Tuple[Pose3D, _Array, _Array]]:
        """MRPT `composeFrom` / `operator+`: self ⊕ other (tutorial eq. 5.1). With
        `jacobians`, also the 6x6 ∂(x ⊕ u)/∂x and ∂(x ⊕ u)/∂u over [t; ypr]
        (MRPT `CPose3DPDF::jacobiansPoseComposition`, eq. 5.3–5.4)."""
        if not jacobians:
            c = _compose(self._c, other._c)
            if c.reserved:
                check("rigid_pose3d_compose_from", c.reserved)
            r: Pose3D = _obj(Pose3D)
            r._c = c
            return r
        out = _new(_T_POSE)
        check("rigid_pose3d_compose_from", lib.rigid_pose3d_compose_from(_addr(self._c), _addr(other._c), out))
        ja, jb = _mat(6), _mat(6)
        check("rigid_pose3d_pdf_jacobians_pose_composition",
              lib.rigid_pose3d_pdf_jacobians_pose_composition(_addr(self._c), _addr(other._c), ptr(ja), ptr(jb)))
        return self._wrap(out), ja, jb

    def inverse_compose(self, other: Pose3D) -> Pose3D:
        """MRPT `inverseComposeFrom` / `operator-`: self ⊖ other = other⁻¹ ⊕ self."""
        c = _inverse_compose(self._c, other._c)
        if c.reserved:
            check("rigid_pose3d_inverse_compose_from", c.reserved)
        r: Pose3D = _obj(Pose3D)
        r._c = c
        return r

    def inverse(self) -> Pose3D:
        """MRPT `inverse` / unary `operator-`: [Rᵀ | −Rᵀt]."""
        c = _inverse(self._c)
        if c.reserved:
            check("rigid_pose3d_inverse", c.reserved)
        r: Pose3D = _obj(Pose3D)
        r._c = c
        return r

    @overload
    def compose_point(self, point: _Point, jacobians: Literal[False] = ..., se3_jacobian: Literal[False] = ...) -> _Array: ...
    @overload
    def compose_point(self, point: _Point, jacobians: Literal[True], se3_jacobian: Literal[False] = ...) -> Tuple[_Array, _Array, _Array]: ...
    @overload
    def compose_point(self, point: _Point, jacobians: bool = ..., se3_jacobian: bool = ...) -> Union[_Array, Tuple[_Array, ...]]: ...

    def compose_point(self, point: _Point, jacobians: bool = False, se3_jacobian: bool = False) -> Union[_Array, Tuple[_Array, ...]]:
        """MRPT `composePoint`: R·p + t (tutorial eq. 3.1). With `jacobians`, also
        ∂/∂point (3x3, eq. 3.3) and ∂/∂pose over [t; ypr] (3x6, eq. 3.2); with
        `se3_jacobian`, ∂/∂ε of e^ε ⊕ pose ⊕ p (3x6, eq. 10.23) last."""
        if not (jacobians or se3_jacobian):
            x, y, z = _xyz(point)
            c = _compose_xyz(self._c, x, y, z)
            if c.status:
                check("rigid_pose3d_compose_point", c.status)
            return _array((c.x, c.y, c.z))
        out = _new(_T_POINT)
        jp = _mat(3) if jacobians else None
        jx = _mat(3, 6) if jacobians else None
        je = _mat(3, 6) if se3_jacobian else None
        check("rigid_pose3d_compose_point", lib.rigid_pose3d_compose_point(
            _addr(self._c), _point_in(point), out, optional_ptr(jp),
            optional_ptr(jx), optional_ptr(je), 0))
        g = _point_out(out)
        res: Tuple[_Array, ...] = (g,) + ((jp, jx) if jp is not None and jx is not None else ()) + (
            (je,) if je is not None else ())
        return res if len(res) > 1 else g

    @overload
    def inverse_compose_point(self, point: _Point, jacobians: Literal[False] = ...) -> _Array: ...
    @overload
    def inverse_compose_point(self, point: _Point, jacobians: Literal[True]) -> Tuple[_Array, _Array, _Array, _Array]: ...
    @overload
    def inverse_compose_point(self, point: _Point, jacobians: bool) -> Union[_Array, Tuple[_Array, _Array, _Array, _Array]]: ...

    def inverse_compose_point(self, point: _Point, jacobians: bool = False) -> Union[_Array, Tuple[_Array, _Array, _Array, _Array]]:
        """MRPT `inverseComposePoint`: Rᵀ(p − t) (tutorial eq. 4.1); with `jacobians`,
        ∂/∂point (3x3), ∂/∂pose (3x6) and ∂/∂ε of (pose ⊕ e^ε)⁻¹ ⊕ p (3x6, MRPT's
        right increment, not the left one of eq. 10.25)."""
        if not jacobians:
            x, y, z = _xyz(point)
            c = _inverse_compose_xyz(self._c, x, y, z)
            if c.status:
                check("rigid_pose3d_inverse_compose_point", c.status)
            return _array((c.x, c.y, c.z))
        out = _new(_T_POINT)
        jp, jx, je = _mat(3), _mat(3, 6), _mat(3, 6)
        check("rigid_pose3d_inverse_compose_point", lib.rigid_pose3d_inverse_compose_point(
            _addr(self._c), _point_in(point), out, ptr(jp), ptr(jx), ptr(je)))
        return _point_out(out), jp, jx, je

    def compose_points(self, points: ArrayLike, out: Optional[_Array] = None) -> _Array:
        """MRPT `composePoint` over an (N, 3) array (any whole-double strides, no
        copy); into `out` (N, 3) float64 when given."""
        if out is None and type(points) is _ndarray:
            rows = _rows(_compose_packed, "rigid_pose3d_compose_points", self._c, points, points.shape)
            if rows is not None:
                return rows
        return _points(lib.rigid_pose3d_compose_points, "rigid_pose3d_compose_points", self._c, points, out)

    def inverse_compose_points(self, points: ArrayLike, out: Optional[_Array] = None) -> _Array:
        """MRPT `inverseComposePoint` over an (N, 3) array, as `compose_points`."""
        if out is None and type(points) is _ndarray:
            rows = _rows(_inverse_compose_packed, "rigid_pose3d_inverse_compose_points", self._c, points, points.shape)
            if rows is not None:
                return rows
        return _points(lib.rigid_pose3d_inverse_compose_points, "rigid_pose3d_inverse_compose_points",
                       self._c, points, out)

    def rotate_vector(self, v: _Point) -> _Array:
        """MRPT `rotateVector`: R·v."""
        out = _new("rigid_point3d *")
        check("rigid_pose3d_rotate_vector", lib.rigid_pose3d_rotate_vector(_addr(self._c), point3d(v), out))
        return np.array((out.x, out.y, out.z))

    def inverse_rotate_vector(self, v: _Point) -> _Array:
        """MRPT `inverseRotateVector`: Rᵀ·v."""
        out = _new("rigid_point3d *")
        check("rigid_pose3d_inverse_rotate_vector", lib.rigid_pose3d_inverse_rotate_vector(_addr(self._c), point3d(v), out))
        return np.array((out.x, out.y, out.z))

    @overload
    def __add__(self, other: Pose3D) -> Pose3D: ...
    @overload
    def __add__(self, other: Pose3DQuat) -> Pose3DQuat: ...
    @overload
    def __add__(self, other: _Point) -> _Array: ...

    def __add__(self, other: Any) -> Any:
        """MRPT `operator+`: this ⊕ a pose (`Pose3D`), or a point (3,) or points (N, 3) composed."""
        # The per-call hot path (module globals: cached by the interpreter).
        if other.__class__ is Pose3D:
            c = _compose(self._c, other._c)
            if c.reserved:
                check("rigid_pose3d_compose_from", c.reserved)
            r = _obj(Pose3D)
            r._c = c
            return r
        if type(other) is _ndarray:
            shape = other.shape
            if len(shape) == 2:
                # compose_points's small-batch path without its frame.
                rows = _rows(_compose_packed, "rigid_pose3d_compose_points", self._c, other, shape)
                if rows is None:
                    return _points(lib.rigid_pose3d_compose_points, "rigid_pose3d_compose_points", self._c, other, None)
                return rows
            if shape == (3,):
                x, y, z = _xyz(other)
                c = _compose_xyz(self._c, x, y, z)
                if c.status:
                    check("rigid_pose3d_compose_point", c.status)
                return _array((c.x, c.y, c.z))
        if isinstance(other, Pose3D):  # a subclass
            return self.compose(other)
        if isinstance(other, Pose3DQuat):
            return self.to_quat() + other
        if _is_batch(other):
            return self.compose_points(other)
        try:
            return self.compose_point(other)
        except RigidError:
            raise  # a point with a bad value (NaN, …): its status, not "unsupported operand"
        except ValueError:
            return NotImplemented

    def __sub__(self, other: Pose3D) -> Pose3D:
        """MRPT `operator-`: this ⊖ a pose, `other⁻¹ ⊕ this`."""
        if isinstance(other, Pose3D):
            return self.inverse_compose(other)
        return NotImplemented

    __neg__ = inverse
    # `a @ b` is `a + b`: composition, as for the 4x4 matrices (a point too: `a @ p`).
    __matmul__ = __add__

    # -- distances, predicates, text --------------------------------------------
    def distance_to(self, other: Pose3D) -> float:
        """MRPT `distanceTo`: ‖t_a − t_b‖."""
        return scalar_out(lib.rigid_pose3d_distance_to, _addr(self._c), _addr(other._c))

    def sqr_distance_to(self, other: Pose3D) -> float:
        """MRPT `sqrDistanceTo`: ‖t_a − t_b‖²."""
        return scalar_out(lib.rigid_pose3d_sqr_distance_to, _addr(self._c), _addr(other._c))

    def distance_3d_to(self, point: _Point) -> float:
        """MRPT `distance3DTo(x, y, z)`."""
        x, y, z = (float(v) for v in point)
        return scalar_out(lib.rigid_pose3d_distance3d_to, _addr(self._c), x, y, z)

    def distance_euclidean_6d(self, other: Pose3D) -> float:
        """MRPT `distanceEuclidean6D`: over (x, y, z, yaw, pitch, roll)."""
        return scalar_out(lib.rigid_pose3d_distance_euclidean_6d, _addr(self._c), _addr(other._c))

    def norm(self) -> float:
        """MRPT `norm`: ‖t‖."""
        return scalar_out(lib.rigid_pose3d_norm, _addr(self._c))

    def is_horizontal(self, tolerance: float = 0.0) -> bool:
        """MRPT `isHorizontal(tolerance)`."""
        out = _new("int32_t *")
        check("rigid_pose3d_is_horizontal", lib.rigid_pose3d_is_horizontal(_addr(self._c), tolerance, out))
        return bool(out[0])

    def spherical_coordinates(self, point: _Point) -> Tuple[float, float, float]:
        """MRPT `sphericalCoordinates`: (range, yaw, pitch) of `point` seen from the pose."""
        r, y, p = _new("double *"), _new("double *"), _new("double *")
        check("rigid_pose3d_spherical_coordinates",
              lib.rigid_pose3d_spherical_coordinates(_addr(self._c), point3d(point), r, y, p))
        return float(r[0]), float(y[0]), float(p[0])

    def allclose(self, other: Pose3D, tol_t: float = 1e-9, tol_rot: float = 1e-9) -> bool:
        """Translation entries within `tol_t` (≥ 0) and rotation entries less than
        `tol_rot` (> 0) apart (`rigid_pose3d_equal`)."""
        out = _new("int32_t *")
        check("rigid_pose3d_equal", lib.rigid_pose3d_equal(_addr(self._c), _addr(other._c), tol_t, tol_rot, out))
        return bool(out[0])

    def __eq__(self, other: object) -> bool:
        """MRPT `operator==`: equal translations, rotation entries within 1e-6."""
        if not isinstance(other, Pose3D):
            return NotImplemented
        return self.allclose(other, 0.0, 1e-6)

    __hash__ = None  # type: ignore[assignment]

    def slerp(self, other: Pose3D, t: float) -> Pose3D:
        """MRPT `mrpt::math::slerp(p0, p1, t)`: linear t, quaternion slerp of R."""
        out = _new("rigid_pose3d *")
        check("rigid_pose3d_slerp", lib.rigid_pose3d_slerp(_addr(self._c), _addr(other._c), t, out))
        return self._wrap(out)

    def geodesic(self, other: Pose3D, t: float) -> Pose3D:
        """The SE(3) geodesic a·exp(t·log(a⁻¹b)) (tutorial §9.4)."""
        out = _new("rigid_pose3d *")
        check("rigid_pose3d_geodesic", lib.rigid_pose3d_geodesic(_addr(self._c), _addr(other._c), t, out))
        return self._wrap(out)

    def to_string(self, exact: bool = False) -> str:
        """MRPT `asString`: "[x y z yaw pitch roll]", degrees, %f; `exact`: %.17g."""
        return _text(lib.rigid_pose3d_as_string, _addr(self._c), exact)

    def __repr__(self) -> str:
        return self.to_string()

    def __array__(self, dtype: Any = None, copy: Any = None) -> NDArray[Any]:
        m = self.as_matrix()
        return m if dtype is None else m.astype(dtype)

    def __reduce__(self) -> Tuple[Any, ...]:
        # The record as it is: the cached angles too (at the gimbal lock R alone
        # gives other angles).
        return (_pose3d_record, (bytes(ffi.buffer(_addr(self._c))),))


def _symbol(name: str) -> int:
    """The address of the C function `name` in the cffi module."""
    return int(ffi.cast("uintptr_t", ffi.addressof(lib, name)))


def _accelerate() -> None:
    """`a + b`, `a @ b` (a pose, a (3,) or (N, 3) float64 array) and `-a` of Pose3D by C
    functions (_native.c), over the methods above, which stay their fallback."""
    _native.setup(_typeof("rigid_pose3d"), Pose3D, _ndarray, _empty,
                  _symbol("rigid_pose3d_compose_from"), _symbol("rigid_pose3d_inverse"),
                  _symbol("rigid_pose3d_compose_point"), _symbol("rigid_pose3d_compose_points"),
                  _symbol("rigid_se3_log"), _symbol("rigid_se3_exp"))
    for name, signature in (("__add__", "($self, other, /)"), ("__matmul__", "($self, other, /)"),
                            ("__neg__", "($self, /)")):
        python = getattr(Pose3D, name)
        doc = f"{name}{signature}\n--\n\n{python.__doc__}"
        setattr(Pose3D, name, _native.accelerate(f"Pose3D.{name}", python, doc))


_accelerate()


class Pose3DQuat(_Translated):
    """An SE(3) pose (x, y, z, qr, qx, qy, qz), MRPT `CPose3DQuat`: the constructor
    normalizes the quaternion with qr ≥ 0; `Pose3D.to_quat` keeps MRPT's sign
    (qr may be negative). Operators as `Pose3D`."""

    __slots__ = ("_c",)
    _c: Any
    # numpy defers to the class: `np.float64(2) * p` raises instead of acting on the matrix.
    __array_ufunc__ = None

    def __init__(self, x: float = 0.0, y: float = 0.0, z: float = 0.0,
                 qr: float = 1.0, qx: float = 0.0, qy: float = 0.0, qz: float = 0.0) -> None:
        """MRPT `CPose3DQuat(x, y, z, CQuaternionDouble(qr, qx, qy, qz))`."""
        self._c = _new("rigid_pose3d_quat *")
        q = _new("rigid_quaternion *", (qr, qx, qy, qz))
        check("rigid_pose3d_quat_from_xyz_quaternion", lib.rigid_pose3d_quat_from_xyz_quaternion(x, y, z, q, self._c))

    @classmethod
    def _wrap(cls, c: Any) -> Pose3DQuat:
        p = object.__new__(cls)
        p._c = c
        return p

    @classmethod
    def from_matrix(cls, m: ArrayLike) -> Pose3DQuat:
        """The pose of a 4x4 homogeneous matrix [R t; 0 1] (R a rotation)."""
        a = f64(m, (4, 4), "m")
        out = _new("rigid_pose3d_quat *")
        check("rigid_pose3d_quat_from_homogeneous_matrix", lib.rigid_pose3d_quat_from_homogeneous_matrix(ptr(a), out))
        return cls._wrap(out)

    @classmethod
    def from_string(cls, text: str) -> Pose3DQuat:
        """MRPT `CPose3DQuat::FromString`: "[x y z qr qx qy qz]"."""
        return cls._wrap(_parse(lib.rigid_pose3d_quat_from_string, "rigid_pose3d_quat *", text))

    @property
    def quat(self) -> Quaternion:
        """The unit quaternion (qr ≥ 0 not enforced: as stored)."""
        c = self._c
        return Quaternion(c.qr, c.qx, c.qy, c.qz)

    def as_vector(self) -> _Array:
        """MRPT `asVectorVal`: [x y z qr qx qy qz]."""
        c = self._c
        return np.array((c.x, c.y, c.z, c.qr, c.qx, c.qy, c.qz))

    def as_matrix(self) -> _Array:
        """MRPT `getHomogeneousMatrix`: the 4x4 [R t; 0 1]."""
        out = _mat(4)
        check("rigid_pose3d_quat_get_homogeneous_matrix",
              lib.rigid_pose3d_quat_get_homogeneous_matrix(self._c, ptr(out)))
        return out

    def to_pose3d(self) -> Pose3D:
        """MRPT `CPose3D(CPose3DQuat)`."""
        out = _new("rigid_pose3d *")
        check("rigid_pose3d_from_pose3d_quat", lib.rigid_pose3d_from_pose3d_quat(self._c, out))
        return Pose3D._wrap(out)

    @overload
    def compose(self, other: Pose3DQuat, jacobians: Literal[False] = ...) -> Pose3DQuat: ...
    @overload
    def compose(self, other: Pose3DQuat, jacobians: Literal[True]) -> Tuple[Pose3DQuat, _Array, _Array]: ...
    @overload
    def compose(self, other: Pose3DQuat, jacobians: bool) -> Union[Pose3DQuat, Tuple[Pose3DQuat, _Array, _Array]]: ...

    def compose(self, other: Pose3DQuat, jacobians: bool = False) -> Union[Pose3DQuat, Tuple[Pose3DQuat, _Array, _Array]]:
        """MRPT `composeFrom`; with `jacobians`, the 7x7 ∂/∂x, ∂/∂u of
        `CPose3DQuatPDF::jacobiansPoseComposition` (tutorial eq. 5.7–5.8)."""
        out = _new(_T_POSEQ)
        if not jacobians:
            st = lib.rigid_pose3d_quat_compose_from(self._c, other._c, out)
            if st:
                check("rigid_pose3d_quat_compose_from", st)
            r: Pose3DQuat = _obj(Pose3DQuat)
            r._c = out
            return r
        ja, jb = _mat(7), _mat(7)
        check("rigid_pose3d_quat_pdf_jacobians_pose_composition",
              lib.rigid_pose3d_quat_pdf_jacobians_pose_composition(self._c, other._c, ptr(ja), ptr(jb), out))
        return self._wrap(out), ja, jb

    def inverse_compose(self, other: Pose3DQuat) -> Pose3DQuat:
        """MRPT `inverseComposeFrom`: `other⁻¹ ⊕ this`."""
        out = _new("rigid_pose3d_quat *")
        check("rigid_pose3d_quat_inverse_compose_from",
              lib.rigid_pose3d_quat_inverse_compose_from(self._c, other._c, out))
        return self._wrap(out)

    def inverse(self) -> Pose3DQuat:
        """MRPT `inverse`: the inverse pose."""
        out = _new("rigid_pose3d_quat *")
        check("rigid_pose3d_quat_inverse", lib.rigid_pose3d_quat_inverse(self._c, out))
        return self._wrap(out)

    @overload
    def compose_point(self, point: _Point, jacobians: Literal[False] = ...) -> _Array: ...
    @overload
    def compose_point(self, point: _Point, jacobians: Literal[True]) -> Tuple[_Array, _Array, _Array]: ...
    @overload
    def compose_point(self, point: _Point, jacobians: bool) -> Union[_Array, Tuple[_Array, _Array, _Array]]: ...

    def compose_point(self, point: _Point, jacobians: bool = False) -> Union[_Array, Tuple[_Array, _Array, _Array]]:
        """MRPT `composePoint`; with `jacobians`, ∂/∂point (3x3) and ∂/∂pose (3x7, eq. 3.8)."""
        return self._point_op(lib.rigid_pose3d_quat_compose_point, point, jacobians)

    @overload
    def inverse_compose_point(self, point: _Point, jacobians: Literal[False] = ...) -> _Array: ...
    @overload
    def inverse_compose_point(self, point: _Point, jacobians: Literal[True]) -> Tuple[_Array, _Array, _Array]: ...
    @overload
    def inverse_compose_point(self, point: _Point, jacobians: bool) -> Union[_Array, Tuple[_Array, _Array, _Array]]: ...

    def inverse_compose_point(self, point: _Point, jacobians: bool = False) -> Union[_Array, Tuple[_Array, _Array, _Array]]:
        """MRPT `inverseComposePoint`; with `jacobians`, ∂/∂point (3x3) and ∂/∂pose (3x7)."""
        return self._point_op(lib.rigid_pose3d_quat_inverse_compose_point, point, jacobians)

    def _point_op(self, fn: Any, point: _Point, jacobians: bool) -> Union[_Array, Tuple[_Array, _Array, _Array]]:
        """`fn` (`rigid_pose3d_quat_[inverse_]compose_point`) of one point, and
        with `jacobians` its ∂/∂point (3x3) and ∂/∂pose (3x7)."""
        out = _new(_T_POINT)
        if not jacobians:
            check(fn.__name__, fn(self._c, _point_in(point), out, ffi.NULL, ffi.NULL))
            return _point_out(out)
        jp, jx = _mat(3), _mat(3, 7)
        check(fn.__name__, fn(self._c, _point_in(point), out, ptr(jp), ptr(jx)))
        return _point_out(out), jp, jx

    def compose_points(self, points: ArrayLike, out: Optional[_Array] = None) -> _Array:
        """MRPT `composePoint` over an (N, 3) array; into `out` (N, 3) float64 when given."""
        src, view = points_in(points)
        dst, oview = points_out(out, src.shape[0])
        check("rigid_pose3d_quat_compose_points", lib.rigid_pose3d_quat_compose_points(
            self._c, src.shape[0], view, oview, ffi.NULL, ffi.NULL))
        return dst

    @overload
    def __add__(self, other: Union[Pose3DQuat, Pose3D]) -> Pose3DQuat: ...
    @overload
    def __add__(self, other: _Point) -> _Array: ...

    def __add__(self, other: Any) -> Any:
        """MRPT `operator+`: this ⊕ a pose, or a point (3,) or points (N, 3) composed."""
        if isinstance(other, Pose3DQuat):
            return self.compose(other)
        if isinstance(other, Pose3D):
            return self.compose(other.to_quat())
        if _is_batch(other):
            return self.compose_points(other)
        try:
            return self.compose_point(other)
        except RigidError:
            raise  # a point with a bad value (NaN, …): its status, not "unsupported operand"
        except ValueError:
            return NotImplemented

    def __sub__(self, other: Pose3DQuat) -> Pose3DQuat:
        """MRPT `operator-`: this ⊖ a pose, `other⁻¹ ⊕ this`."""
        if isinstance(other, Pose3DQuat):
            return self.inverse_compose(other)
        return NotImplemented

    def __neg__(self) -> Pose3DQuat:
        """The inverse pose."""
        return self.inverse()

    # `a @ b` is `a + b`: composition, as for the 4x4 matrices.
    __matmul__ = __add__

    def distance_to(self, other: Pose3DQuat) -> float:
        """MRPT `distanceTo`: the Euclidean distance between the translations."""
        return scalar_out(lib.rigid_pose3d_quat_distance_to, self._c, other._c)

    def norm(self) -> float:
        """MRPT `norm`: the translation's length."""
        return scalar_out(lib.rigid_pose3d_quat_norm, self._c)

    def allclose(self, other: Pose3DQuat, tol: float = 1e-9) -> bool:
        """Whether the two poses agree within `tol` entrywise (translation and quaternion)."""
        out = _new("int32_t *")
        check("rigid_pose3d_quat_equal", lib.rigid_pose3d_quat_equal(self._c, other._c, tol, out))
        return bool(out[0])

    def __eq__(self, other: object) -> bool:
        """MRPT `operator==`: all seven components equal."""
        if not isinstance(other, Pose3DQuat):
            return NotImplemented
        return self.allclose(other, 0.0)

    __hash__ = None  # type: ignore[assignment]

    def to_string(self, exact: bool = False) -> str:
        """MRPT `asString`: "[x y z qr qx qy qz]"; `exact`: %.17g."""
        return _text(lib.rigid_pose3d_quat_as_string, self._c, exact)

    def __repr__(self) -> str:
        return self.to_string()

    def __array__(self, dtype: Any = None, copy: Any = None) -> NDArray[Any]:
        m = self.as_matrix()
        return m if dtype is None else m.astype(dtype)

    def __reduce__(self) -> Tuple[Any, ...]:
        return (_pose3d_quat_record, tuple(self.as_vector().tolist()))


def _pose3d_record(data: bytes) -> Pose3D:
    """The Pose3D of a record's bytes (unpickling); its fields are checked by
    every call that reads it, as any record's."""
    c = _new("rigid_pose3d *")
    if len(data) != ffi.sizeof("rigid_pose3d"):
        raise ValueError("a rigid_pose3d record has %d bytes" % ffi.sizeof("rigid_pose3d"))
    ffi.memmove(c, data, len(data))
    check("rigid_pose3d_get_yaw_pitch_roll", lib.rigid_pose3d_get_yaw_pitch_roll(c, _new("double *"), _new("double *"), _new("double *")))
    return Pose3D._wrap(c)


def _pose3d_quat_record(*v: float) -> Pose3DQuat:
    """The Pose3DQuat of the 7 numbers of a record, as they are (unpickling)."""
    return Pose3DQuat._wrap(_new(_T_POSEQ, v))


class Pinhole:
    """A pinhole camera (fx, fy, cx, cy) without distortion (tutorial §11)."""

    __slots__ = ("_c",)
    _c: Any
    # numpy defers to the class: `np.float64(2) * p` raises instead of acting on the matrix.
    __array_ufunc__ = None

    def __init__(self, fx: float, fy: float, cx: float, cy: float) -> None:
        """fx, fy, cx, cy in pixels, finite, fx and fy positive; an error otherwise."""
        v = (float(fx), float(fy), float(cx), float(cy))
        if not all(map(math.isfinite, v)):
            raise NonFiniteError("Pinhole", lib.RIGID_STATUS_NON_FINITE)
        if not (v[0] > 0 and v[1] > 0):
            raise InvalidArgumentError("Pinhole (fx, fy must be > 0)", lib.RIGID_STATUS_INVALID_ARGUMENT)
        self._c = _new("rigid_pinhole *", v)

    def __reduce__(self) -> Tuple[Any, ...]:
        c = self._c
        return (Pinhole, (c.fx, c.fy, c.cx, c.cy))

    @overload
    def project(self, point: _Point, jacobians: Literal[False] = ...) -> _Array: ...
    @overload
    def project(self, point: _Point, jacobians: Literal[True]) -> Tuple[_Array, _Array, _Array]: ...
    @overload
    def project(self, point: _Point, jacobians: bool) -> Union[_Array, Tuple[_Array, _Array, _Array]]: ...

    def project(self, point: _Point, jacobians: bool = False) -> Union[_Array, Tuple[_Array, _Array, _Array]]:
        """The pixel (u, v) of a camera-frame point (tutorial eq. 11.1); with
        `jacobians`, ∂/∂point (2x3, eq. 11.2) and ∂/∂(fx, fy, cx, cy) (2x4)."""
        px = np.empty(2)
        jp, ji = (_mat(2, 3), _mat(2, 4)) if jacobians else (None, None)
        check("rigid_pinhole_project", lib.rigid_pinhole_project(
            self._c, point3d(point), ptr(px), optional_ptr(jp), optional_ptr(ji)))
        return (px, jp, ji) if jp is not None and ji is not None else px

    @overload
    def project_composed(self, pose: Pose3D, point: _Point, jacobians: Literal[False] = ...) -> _Array: ...
    @overload
    def project_composed(self, pose: Pose3D, point: _Point, jacobians: Literal[True]) -> Tuple[_Array, _Array, _Array, _Array]: ...
    @overload
    def project_composed(self, pose: Pose3D, point: _Point, jacobians: bool) -> Union[_Array, Tuple[_Array, _Array, _Array, _Array]]: ...

    def project_composed(self, pose: Pose3D, point: _Point, jacobians: bool = False) -> Union[_Array, Tuple[_Array, _Array, _Array, _Array]]:
        """The pixel of `pose ⊕ point`; with `jacobians`, ∂/∂point (2x3), ∂/∂ε of
        the left increment (2x6, eq. 11.3) and ∂/∂intrinsics (2x4)."""
        px = np.empty(2)
        if not jacobians:
            check("rigid_pinhole_project_composed", lib.rigid_pinhole_project_composed(
                self._c, _addr(pose._c), point3d(point), ptr(px), ffi.NULL, ffi.NULL, ffi.NULL))
            return px
        jp, je, ji = _mat(2, 3), _mat(2, 6), _mat(2, 4)
        check("rigid_pinhole_project_composed", lib.rigid_pinhole_project_composed(
            self._c, _addr(pose._c), point3d(point), ptr(px), ptr(jp), ptr(je), ptr(ji)))
        return px, jp, je, ji

    def project_n(self, points: ArrayLike, out: Optional[_Array] = None) -> Tuple[_Array, int]:
        """Pixels of an (N, 3) array of camera-frame points, (N, 2); points with
        z ≤ 0 are NaN, and a missing point (NaN, as PCL marks it) passes through
        as every point batch's does. Returns (pixels, number behind the camera)."""
        src, view = points_in(points)
        n = src.shape[0]
        dst = out_array(out, (n, 2))
        if not dst.flags.c_contiguous:
            raise ValueError("out: must be C-contiguous")
        dst.fill(np.nan)
        behind = _new("size_t *")
        check("rigid_pinhole_project_n", lib.rigid_pinhole_project_n(
            self._c, n, view, ptr(dst), ffi.NULL, behind))
        return dst, int(behind[0])

    def __repr__(self) -> str:
        c = self._c
        return f"Pinhole(fx={c.fx!r}, fy={c.fy!r}, cx={c.cx!r}, cy={c.cy!r})"


# -- batches of poses -----------------------------------------------------------
def poses_from_matrices(m: ArrayLike) -> NDArray[Any]:
    """An (N, 4, 4) array of homogeneous matrices as POSE3D_DTYPE records (yaw,
    pitch, roll not cached), checked as `rigid_pose3d_from_homogeneous_matrix`
    checks one: finite, last row (0, 0, 0, 1), RᵀR − I and det R − 1 within 1e-9
    (the C batches trust a record's rotation)."""
    a = real(m, "m", contiguous=False)
    if a.ndim != 3 or a.shape[1:] != (4, 4):
        raise ValueError(f"expected shape (N, 4, 4), got {a.shape}")
    fn = "poses_from_matrices"
    if not np.isfinite(a).all():
        raise_status(fn, lib.RIGID_STATUS_NON_FINITE)
    if a.shape[0] and (a[:, 3, :] != (0.0, 0.0, 0.0, 1.0)).any():
        raise_status(fn, lib.RIGID_STATUS_INVALID_ARGUMENT)
    r = a[:, :3, :3]
    if a.shape[0] and (np.abs(np.swapaxes(r, 1, 2) @ r - np.eye(3)).max() > 1e-9
                       or np.abs(np.linalg.det(r) - 1.0).max() > 1e-9):
        raise_status(fn, lib.RIGID_STATUS_NOT_A_ROTATION)
    out = np.zeros(a.shape[0], dtype=POSE3D_DTYPE)
    out["x"], out["y"], out["z"] = a[:, 0, 3], a[:, 1, 3], a[:, 2, 3]
    out["rot"] = a[:, :3, :3]
    return out


def poses_to_matrices(poses: ArrayLike) -> _Array:
    """POSE3D_DTYPE records as an (N, 4, 4) array."""
    p = np.asarray(poses)
    if p.dtype != POSE3D_DTYPE:
        raise TypeError("expected an array of rigid.POSE3D_DTYPE")
    out = np.zeros(p.shape + (4, 4))
    out[..., :3, :3] = p["rot"]
    out[..., 0, 3], out[..., 1, 3], out[..., 2, 3] = p["x"], p["y"], p["z"]
    out[..., 3, 3] = 1.0
    return out


def poses_from_xyzq(v: ArrayLike) -> NDArray[Any]:
    """An (N, 7) array of [x y z qr qx qy qz] as POSE3D_DTYPE records: MRPT
    `CPose3D(CQuaternionDouble, x, y, z)` per row (`rigid_pose3d_from_quaternion_and_translation`;
    any non-zero norm, either sign)."""
    a = real(v, "v")
    if a.ndim != 2 or a.shape[1] != 7:
        raise ValueError(f"expected shape (N, 7), got {a.shape}")
    out = np.empty(a.shape[0], dtype=POSE3D_DTYPE)
    dst = ffi.cast("rigid_pose3d *", ffi.from_buffer(out, require_writable=True))
    q = _new(_T_QUAT)
    fn = lib.rigid_pose3d_from_quaternion_and_translation
    for k, (x, y, z, qr, qx, qy, qz) in enumerate(a.tolist()):
        q.qr, q.qx, q.qy, q.qz = qr, qx, qy, qz
        st = fn(q, x, y, z, dst + k)
        if st:
            check("rigid_pose3d_from_quaternion_and_translation", st)
    return out


def poses_to_xyzq(poses: ArrayLike) -> _Array:
    """POSE3D_DTYPE records as an (N, 7) array of [x y z qr qx qy qz] (MRPT
    `CPose3DQuat(CPose3D)` per record, qr ≥ 0 not enforced, as MRPT)."""
    p, pp = struct_array(poses, POSE3D_DTYPE, "rigid_pose3d", "poses")
    out = np.empty((p.shape[0], 7))
    dst = ffi.cast("rigid_pose3d_quat *", ffi.from_buffer(out, require_writable=True))
    fn = lib.rigid_pose3d_quat_from_pose3d
    for k in range(p.shape[0]):
        st = fn(pp + k, dst + k)
        if st:
            check("rigid_pose3d_quat_from_pose3d", st)
    return out


def compose_n(a: ArrayLike, b: ArrayLike, out: Optional[NDArray[Any]] = None) -> NDArray[Any]:
    """out[k] = a[k] ⊕ b[k] over POSE3D_DTYPE arrays (`rigid_pose3d_compose_from_n`)."""
    ra, pa = struct_array(a, POSE3D_DTYPE, "rigid_pose3d", "a")
    rb, pb = struct_array(b, POSE3D_DTYPE, "rigid_pose3d", "b")
    if ra.shape != rb.shape:
        raise ValueError(f"a and b differ in length: {ra.shape[0]} and {rb.shape[0]}")
    if out is None:
        out = np.empty_like(ra)
    elif not (isinstance(out, np.ndarray) and out.dtype == POSE3D_DTYPE and out.shape == ra.shape
              and out.flags.c_contiguous and out.flags.writeable):
        raise ValueError("out: expected a writable C-contiguous POSE3D_DTYPE array of the inputs' length")
    po = ffi.cast("rigid_pose3d *", ffi.from_buffer(out, require_writable=True))
    check("rigid_pose3d_compose_from_n", lib.rigid_pose3d_compose_from_n(pa, pb, po, ra.shape[0]))
    return out


def pose_array(poses: Sequence[Pose3D]) -> NDArray[Any]:
    """A POSE3D_DTYPE array of a sequence of `Pose3D`."""
    out = np.empty(len(poses), dtype=POSE3D_DTYPE)
    buf = ffi.from_buffer(out, require_writable=True)
    size = ffi.sizeof("rigid_pose3d")
    for k, p in enumerate(poses):
        ffi.memmove(buf + k * size, _addr(p._c), size)
    return out


def pose_at(poses: ArrayLike, k: int) -> Pose3D:
    """Element k of a POSE3D_DTYPE array as a `Pose3D` (checked)."""
    rec = np.asarray(poses)[k]
    return Pose3D.from_rotation_translation(rec["rot"], (rec["x"], rec["y"], rec["z"]))


def average(poses: Union[NDArray[Any], Sequence[Pose3D]], weights: Optional[ArrayLike] = None) -> Pose3D:
    """MRPT `SE_average<3>`: the weighted mean translation and the rotation nearest
    (Frobenius) to the weighted mean matrix. SINGULAR where that is not unique."""
    arr = poses if isinstance(poses, np.ndarray) else pose_array(list(poses))
    arr, pa = struct_array(arr, POSE3D_DTYPE, "rigid_pose3d", "poses")
    n = arr.shape[0]
    w = ffi.NULL
    if weights is not None:
        wa = f64(weights, (n,), "weights")
        w = ptr(wa)
    out = _new("rigid_pose3d *")
    check("rigid_pose3d_average_n", lib.rigid_pose3d_average_n(pa, w, n, out))
    return Pose3D._wrap(out)


class PoseArray:
    """N poses as one POSE3D_DTYPE array: made from Pose3Ds, records, (N, 4, 4)
    matrices or (N, 7) [x y z qr qx qy qz] rows (each checked as the single
    constructors check); indexing gives a Pose3D (an int) or a PoseArray (a
    slice or an index array); `a @ b` composes element by element (a PoseArray
    of the same length, or one Pose3D on either side); `inverse()`,
    `transform_points` (pose k moves point k), `as_matrices`, `as_xyzq`."""

    __slots__ = ("_a",)
    _a: NDArray[Any]
    __array_ufunc__ = None

    def __init__(self, poses: Union[PoseArray, NDArray[Any], Sequence[Pose3D]] = ()) -> None:
        """A copy of `poses`: a PoseArray, a POSE3D_DTYPE array, (N, 4, 4) matrices,
        (N, 7) x y z qr qx qy qz rows, or a sequence of `Pose3D`."""
        if isinstance(poses, PoseArray):
            a = poses._a.copy()
        elif isinstance(poses, np.ndarray) and poses.dtype == POSE3D_DTYPE:
            a = struct_array(poses.reshape(-1), POSE3D_DTYPE, "rigid_pose3d", "poses")[0].copy()
            for k in range(a.shape[0]):  # every record readable (finite, valid flags)
                _pose_record(a, k)
        elif isinstance(poses, np.ndarray) and poses.ndim == 3:
            a = poses_from_matrices(poses)
        elif isinstance(poses, np.ndarray) and poses.ndim == 2:
            a = poses_from_xyzq(poses)
        else:
            items = list(poses)
            if not all(isinstance(p, Pose3D) for p in items):
                raise TypeError("poses: Pose3Ds, POSE3D_DTYPE records, (N, 4, 4) or (N, 7)")
            a = pose_array(items)
        a.flags.writeable = False
        self._a = a

    @classmethod
    def from_matrices(cls, m: ArrayLike) -> PoseArray:
        """From an (N, 4, 4) array of homogeneous matrices."""
        return cls(real(m, "m", contiguous=False).reshape(-1, 4, 4))

    @classmethod
    def from_xyzq(cls, v: ArrayLike) -> PoseArray:
        """From an (N, 7) array of x, y, z, qr, qx, qy, qz."""
        return cls(real(v, "v", contiguous=False).reshape(-1, 7))

    @property
    def records(self) -> NDArray[Any]:
        """The POSE3D_DTYPE records (read-only)."""
        return self._a

    def as_matrices(self) -> _Array:
        """The (N, 4, 4) homogeneous matrices."""
        return poses_to_matrices(self._a)

    def as_xyzq(self) -> _Array:
        """The (N, 7) x, y, z, qr, qx, qy, qz (qr ≥ 0)."""
        return poses_to_xyzq(self._a)

    def __len__(self) -> int:
        """The number of poses."""
        return int(self._a.shape[0])

    @overload
    def __getitem__(self, k: Union[int, np.integer[Any]]) -> Pose3D: ...
    @overload
    def __getitem__(self, k: Union[slice, ArrayLike]) -> PoseArray: ...

    def __getitem__(self, k: Any) -> Union[Pose3D, PoseArray]:
        """A pose (an integer) or a PoseArray (a slice or an index array)."""
        if isinstance(k, (int, np.integer)):
            return _pose_record(self._a, int(k))
        return PoseArray(self._a[k])

    def __iter__(self) -> Iterator[Pose3D]:
        """Each pose, as a `Pose3D`."""
        return (_pose_record(self._a, k) for k in range(len(self)))

    def compose(self, other: Union[PoseArray, Pose3D]) -> PoseArray:
        """self[k] ⊕ other[k] (`rigid_pose3d_compose_from_n`); one Pose3D is used for every k."""
        b = other._a if isinstance(other, PoseArray) else np.repeat(pose_array([other]), len(self)) \
            if isinstance(other, Pose3D) else None
        if b is None:
            return NotImplemented
        return PoseArray(compose_n(self._a, b))

    __matmul__ = compose

    def __rmatmul__(self, other: Pose3D) -> PoseArray:
        if isinstance(other, Pose3D):
            return PoseArray(compose_n(np.repeat(pose_array([other]), len(self)), self._a))
        return NotImplemented

    def inverse(self) -> PoseArray:
        """Each pose's inverse (`rigid_pose3d_inverse`)."""
        return PoseArray([p.inverse() for p in self])

    def transform_points(self, points: ArrayLike) -> _Array:
        """Point k moved by pose k, (N, 3) (`rigid_pose3d_compose_point`)."""
        pts = f64(points, (len(self), 3), "points")
        return np.array([p.compose_point(x) for p, x in zip(self, pts)]).reshape(-1, 3)

    def __repr__(self) -> str:
        return f"PoseArray({len(self)} poses)"

    def __reduce__(self) -> Tuple[Any, ...]:
        return (PoseArray, (self._a.copy(),))


def _pose_record(a: NDArray[Any], k: int) -> Pose3D:
    """Record k of a POSE3D_DTYPE array as a Pose3D, as it is (checked readable)."""
    if not -a.shape[0] <= k < a.shape[0]:
        raise IndexError("pose index out of range")
    rec = np.ascontiguousarray(a[k:k + 1] if k >= 0 else a[k:k + 1 or None])
    return _pose3d_record(rec.tobytes())


class PoseInterpolator:
    """MRPT `CPose3DInterpolator` over a time-sorted array of stamped poses:
    `times` (N, s) and `poses` (N Pose3D, or an (N, 6) array of x y z yaw pitch
    roll). Queries never allocate in C; `interpolate` takes one time or an array."""

    def __init__(self, times: ArrayLike, poses: Union[NDArray[Any], Sequence[Pose3D]], method: str = "linear2neig",
                 max_dt: float = 0.0) -> None:
        """`times` finite and strictly increasing, `poses` as many; `method` one of
        INTERPOLATION_METHODS (MRPT's), `max_dt` MRPT's maximum gap (0: none)."""
        t = real(times, "times", contiguous=False)
        if t.ndim != 1:
            raise ValueError("times: expected a 1-D array")
        if not np.all(np.isfinite(t)) or np.any(np.diff(t) <= 0):
            # The C functions read the path as sorted: an unsorted one gives wrong poses flagged valid.
            raise ValueError("times: expected finite, strictly increasing times")
        if isinstance(poses, np.ndarray):
            v = f64(poses, (t.shape[0], 6), "poses")
        else:
            v = np.array([p.as_vector() for p in poses], dtype=F64).reshape(-1, 6)
            if v.shape[0] != t.shape[0]:
                raise ValueError("times and poses differ in length")
        path = np.empty(t.shape[0], dtype=STAMPED_POSE_DTYPE)
        path["t"] = t
        for k, name in enumerate(("x", "y", "z", "yaw", "pitch", "roll")):
            path[name] = v[:, k]
        if method not in INTERPOLATION_METHODS:
            raise ValueError(f"method: one of {sorted(INTERPOLATION_METHODS)}")
        path.flags.writeable = False
        self._path = path
        self.method = method
        self.max_dt = float(max_dt)
        # A pointer into self._path, which nothing replaces: `path` is read-only.
        self._p = ffi.cast("rigid_stamped_pose *", ffi.from_buffer(path))

    def __reduce__(self) -> Tuple[Any, ...]:
        v = np.stack([self._path[k] for k in ("x", "y", "z", "yaw", "pitch", "roll")], axis=1)
        return (PoseInterpolator, (self._path["t"].copy(), v, self.method, self.max_dt))

    @property
    def path(self) -> NDArray[Any]:
        """The stamped poses, a read-only STAMPED_POSE_DTYPE array."""
        return self._path

    def __len__(self) -> int:
        """The number of stored poses."""
        return int(self._path.shape[0])

    @overload
    def interpolate(self, t: float, method: Optional[str] = None) -> Tuple[Pose3D, bool]: ...
    @overload
    def interpolate(self, t: Union[Sequence[float], NDArray[Any]], method: Optional[str] = None) -> Tuple[NDArray[Any], NDArray[np.bool_]]: ...

    def interpolate(self, t: Any, method: Optional[str] = None) -> Union[Tuple[Pose3D, bool], Tuple[NDArray[Any], NDArray[np.bool_]]]:
        """MRPT `interpolate(t, out, valid)`: (Pose3D, valid) for one time; for an
        array of times, (POSE3D_DTYPE array, bool array)."""
        m = INTERPOLATION_METHODS[method or self.method]
        if np.ndim(t) == 0:
            out, valid = _new("rigid_pose3d *"), _new("int32_t *")
            check("rigid_pose3d_interpolate", lib.rigid_pose3d_interpolate(
                self._p, len(self), float(t), m, self.max_dt, out, valid))
            return Pose3D._wrap(out), bool(valid[0])
        ts = real(t, "t").ravel()
        out = np.empty(ts.shape[0], dtype=POSE3D_DTYPE)
        valid = np.empty(ts.shape[0], dtype=np.int32)
        check("rigid_pose3d_interpolate_n", lib.rigid_pose3d_interpolate_n(
            self._p, len(self), ptr(ts), ts.shape[0], m, self.max_dt,
            ffi.cast("rigid_pose3d *", ffi.from_buffer(out, require_writable=True)),
            ffi.cast("int32_t *", ffi.from_buffer(valid, require_writable=True))))
        return out, valid.astype(bool)
