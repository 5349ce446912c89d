"""Quaternion, Pose3D, Pose3DQuat and Pinhole: immutable values over rigid's C structs.

Each method is one call of the C function it names; a status other than OK
raises the matching RigidError subclass and nothing is returned. Angles are
radians, matrices row-major numpy arrays, points anything of 3 numbers (one
point) or an (N, 3) array (a batch).
"""
import math

import numpy as np

from ._errors import InvalidArgumentError, NonFiniteError, RigidError, raise_status
from ._ffi import ffi, lib
from ._util import F64, check, f64, out_array, point3d, points_in, points_out, ptr, struct_array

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
_T_DOUBLES = ffi.typeof("double[]")


def _packed(points):
    """The rows of a C-contiguous float64 (N, 3) array, N ≥ 1; None for any
    other input (the general path then checks it, copies or refuses it)."""
    if type(points) is _ndarray and points.dtype is F64:
        shape = points.shape
        if len(shape) == 2 and shape[1] == 3 and shape[0] and points.flags.c_contiguous:
            return shape[0]
    return None


def _rows(kernel, function, c, points, n):
    """`kernel` (a packed-rows helper) of the pose record `c` over n packed
    rows, into a fresh (n, 3) array: the small-batch path, no view records."""
    dst = _empty((n, 3))
    status = kernel(c, _from_buffer(_T_DOUBLES, points), _from_buffer(_T_DOUBLES, dst), n)
    if status:
        check(function, status)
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


def _mat(n, m=None):
    return np.empty((n, n if m is None else m), dtype=F64)


def _is_batch(p):
    return isinstance(p, np.ndarray) and p.ndim == 2


def _point_in(p):
    """A `rigid_point3d *` over a float64 (3,) array (no copy), or from 3 numbers."""
    if type(p) is _ndarray and p.dtype == F64 and p.shape == (3,) and p.flags.c_contiguous:
        return _from_buffer(_T_POINT, p)
    return point3d(p)


def _xyz(p):
    """Three floats of a point: a (3,) array, or any 3 numbers."""
    try:
        x, y, z = p.tolist() if type(p) is _ndarray else p
        return float(x), float(y), float(z)
    except (TypeError, ValueError):
        raise ValueError("point: expected 3 numbers") from None


def _point_out(c):
    """The (3,) float64 array over a `rigid_point3d` result (no copy)."""
    return _frombuffer(_buffer(c), F64)


def _text(fn, c, exact):
    buf = _new("char[]", lib.RIGID_TEXT_CAPACITY)
    n = _new("size_t *")
    check(fn.__name__, fn(c, lib.RIGID_TEXT_EXACT if exact else lib.RIGID_TEXT_MRPT, buf,
                          lib.RIGID_TEXT_CAPACITY, n))
    return ffi.string(buf, n[0]).decode()


def _parse(fn, ctype, text):
    data = text.encode() if isinstance(text, str) else bytes(text)
    out = _new(ctype)
    check(fn.__name__, fn(data, len(data), out))
    return out


class Quaternion:
    """A quaternion (qr, qx, qy, qz), MRPT `CQuaternionDouble`: not normalized on
    construction (as MRPT); `normalized()` gives the unit one with qr ≥ 0."""

    __slots__ = ("_c",)
    # numpy defers to the class: `np.float64(2) * p` raises instead of acting on the matrix.
    __array_ufunc__ = None

    def __init__(self, qr: float = 1.0, qx: float = 0.0, qy: float = 0.0, qz: float = 0.0):
        """(qr, qx, qy, qz), finite; NonFiniteError otherwise."""
        v = (float(qr), float(qx), float(qy), float(qz))
        if not all(map(math.isfinite, v)):
            raise NonFiniteError("Quaternion", lib.RIGID_STATUS_NON_FINITE)
        self._c = _new("rigid_quaternion *", v)

    def __reduce__(self):
        return (Quaternion, (self.qr, self.qx, self.qy, self.qz))

    @classmethod
    def _wrap(cls, c):
        q = object.__new__(cls)
        q._c = c
        return q

    qr = property(lambda s: s._c.qr, doc="The scalar part (MRPT `r()`).")
    qx = property(lambda s: s._c.qx, doc="The x of the vector part (MRPT `x()`).")
    qy = property(lambda s: s._c.qy, doc="The y of the vector part (MRPT `y()`).")
    qz = property(lambda s: s._c.qz, doc="The z of the vector part (MRPT `z()`).")
    w, x, y, z = qr, qx, qy, qz

    @classmethod
    def from_rotation_matrix(cls, rot) -> "Quaternion":
        """MRPT `CPose3D::getAsQuaternion` of a rotation matrix (tutorial eq. 2.13)."""
        r = f64(rot, (3, 3), "rot")
        out = _new("rigid_quaternion *")
        check("rigid_quaternion_from_rotation_matrix", lib.rigid_quaternion_from_rotation_matrix(ptr(r), out))
        return cls._wrap(out)

    @classmethod
    def exp(cls, w) -> "Quaternion":
        """MRPT `CQuaternion::exp`: the unit quaternion of the rotation vector `w`."""
        v = f64(w, (3,), "w")
        out = _new("rigid_quaternion *")
        check("rigid_quaternion_exp", lib.rigid_quaternion_exp(ptr(v), out))
        return cls._wrap(out)

    def ln(self) -> np.ndarray:
        """MRPT `CQuaternion::ln`: the rotation vector of this (normalized) quaternion."""
        out = np.empty(3)
        check("rigid_quaternion_ln", lib.rigid_quaternion_ln(self._c, ptr(out)))
        return out

    def normalized(self) -> "Quaternion":
        """MRPT `CQuaternion::normalize`: q/‖q‖ with qr ≥ 0 (tutorial eq. 1.6)."""
        out = _new("rigid_quaternion *")
        check("rigid_quaternion_normalize", lib.rigid_quaternion_normalize(self._c, out))
        return self._wrap(out)

    def normalization_jacobian(self) -> np.ndarray:
        """MRPT `CQuaternion::normalizationJacobian`: 4x4 ∂(q/‖q‖)/∂q (tutorial eq. 1.7)."""
        out = _mat(4)
        check("rigid_quaternion_normalization_jacobian",
              lib.rigid_quaternion_normalization_jacobian(self._c, ptr(out)))
        return out

    def conj(self) -> "Quaternion":
        """MRPT `CQuaternion::conj`: (qr, −qx, −qy, −qz)."""
        out = _new("rigid_quaternion *")
        check("rigid_quaternion_conj", lib.rigid_quaternion_conj(self._c, out))
        return self._wrap(out)

    def __mul__(self, other: "Quaternion") -> "Quaternion":
        """MRPT `CQuaternion::crossProduct`: the Hamilton product (tutorial eq. 1.4)."""
        if not isinstance(other, Quaternion):
            return NotImplemented
        out = _new("rigid_quaternion *")
        check("rigid_quaternion_cross_product", lib.rigid_quaternion_cross_product(self._c, other._c, out))
        return self._wrap(out)

    def rotate(self, point) -> np.ndarray:
        """MRPT `CQuaternion::rotatePoint`: q·p·q* (tutorial eq. 1.8)."""
        out = _new("rigid_point3d *")
        check("rigid_quaternion_rotate_point", lib.rigid_quaternion_rotate_point(self._c, _point_in(point), out))
        return _point_out(out)

    def inverse_rotate(self, point) -> np.ndarray:
        """MRPT `CQuaternion::inverseRotatePoint`: q*·p·q."""
        out = _new("rigid_point3d *")
        check("rigid_quaternion_inverse_rotate_point",
              lib.rigid_quaternion_inverse_rotate_point(self._c, _point_in(point), out))
        return _point_out(out)

    @classmethod
    def from_scipy(cls, rotation) -> "Quaternion":
        """The quaternion of a `scipy.spatial.transform.Rotation` (one rotation).
        scipy orders (x, y, z, w), scalar last; rigid (qr, qx, qy, qz), scalar first."""
        x, y, z, w = np.asarray(rotation.as_quat(), dtype=np.float64).reshape(4)
        return cls(w, x, y, z)

    def to_scipy(self):
        """This rotation as a `scipy.spatial.transform.Rotation` (q/‖q‖; scipy's
        (x, y, z, w) order)."""
        from scipy.spatial.transform import Rotation

        return Rotation.from_quat([self.qx, self.qy, self.qz, self.qr])

    def rotation_matrix(self) -> np.ndarray:
        """MRPT `CQuaternion::rotationMatrix` (tutorial eq. 2.9)."""
        out = _mat(3)
        check("rigid_quaternion_rotation_matrix", lib.rigid_quaternion_rotation_matrix(self._c, ptr(out)))
        return out

    def rpy(self, jacobians: bool = False):
        """MRPT `CQuaternion::rpy_and_jacobian`: (roll, pitch, yaw), and with
        `jacobians` the 3x4 ∂(roll, pitch, yaw)/∂q (tutorial eq. 2.15)."""
        r, p, y = _new("double *"), _new("double *"), _new("double *")
        jac = _mat(3, 4) if jacobians else None
        check("rigid_quaternion_rpy_and_jacobian", lib.rigid_quaternion_rpy_and_jacobian(
            self._c, r, p, y, ptr(jac) if jacobians else ffi.NULL))
        rpy = (r[0], p[0], y[0])
        return (rpy, jac) if jacobians else rpy

    def slerp(self, other: "Quaternion", t: float) -> "Quaternion":
        """MRPT `mrpt::math::slerp(q0, q1, t, q)`: the shorter arc, exact at every angle."""
        out = _new("rigid_quaternion *")
        check("rigid_quaternion_slerp", lib.rigid_quaternion_slerp(self._c, other._c, t, out))
        return self._wrap(out)

    def __array__(self, dtype=None, copy=None):
        return np.array((self._c.qr, self._c.qx, self._c.qy, self._c.qz), dtype=dtype)

    def __iter__(self):
        """qr, qx, qy, qz in turn."""
        c = self._c
        return iter((c.qr, c.qx, c.qy, c.qz))

    def __eq__(self, other):
        """Equal entries (not the same rotation: q and −q differ)."""
        if not isinstance(other, Quaternion):
            return NotImplemented
        return tuple(self) == tuple(other)

    __hash__ = None

    def __repr__(self):
        c = self._c
        return f"Quaternion({c.qr!r}, {c.qx!r}, {c.qy!r}, {c.qz!r})"


class Pose3D:
    """An SE(3) pose (x, y, z, yaw, pitch, roll), MRPT `CPose3D` (tutorial §2.1):
    a rotation matrix with its yaw/pitch/roll cached when given.

    `a + b` composes (a ⊕ b), `a - b` is a ⊖ b = b⁻¹ ⊕ a, `-a` the inverse,
    `pose + point` transforms one point or an (N, 3) array of points.
    `np.asarray(pose)` is the 4x4 homogeneous matrix; `repr` the MRPT text."""

    __slots__ = ("_c",)
    # numpy defers to the class: `np.float64(2) * p` raises instead of acting on the matrix.
    __array_ufunc__ = None

    def __init__(self, x: float = 0.0, y: float = 0.0, z: float = 0.0,
                 yaw: float = 0.0, pitch: float = 0.0, roll: float = 0.0):
        """MRPT `CPose3D(x, y, z, yaw, pitch, roll)`, angles in radians."""
        out = _new(_T_POSE)
        check("rigid_pose3d_from_xyz_yaw_pitch_roll",
              lib.rigid_pose3d_from_xyz_yaw_pitch_roll(x, y, z, yaw, pitch, roll, out))
        self._c = _value(out)

    @classmethod
    def _wrap(cls, c):
        """A Pose3D over a `rigid_pose3d *` result (copied) or a by-value record."""
        p = _obj(cls)
        p._c = _value(c) if _typeof(c) is _T_POSE else c
        return p

    # -- construction ----------------------------------------------------------
    @classmethod
    def identity(cls) -> "Pose3D":
        """The identity pose."""
        return cls()

    @classmethod
    def from_matrix(cls, m) -> "Pose3D":
        """MRPT `CPose3D(CMatrixDouble44)`: from a homogeneous matrix (its rotation checked)."""
        a = f64(m, (4, 4), "m")
        out = _new("rigid_pose3d *")
        check("rigid_pose3d_from_homogeneous_matrix", lib.rigid_pose3d_from_homogeneous_matrix(ptr(a), out))
        return cls._wrap(out)

    @classmethod
    def from_rotation_translation(cls, rot, t) -> "Pose3D":
        """MRPT `CPose3D(rot, t)`."""
        r, v = f64(rot, (3, 3), "rot"), f64(t, (3,), "t")
        out = _new("rigid_pose3d *")
        check("rigid_pose3d_from_rotation_and_translation",
              lib.rigid_pose3d_from_rotation_and_translation(ptr(r), ptr(v), out))
        return cls._wrap(out)

    @classmethod
    def from_scipy(cls, rotation, t=(0.0, 0.0, 0.0)) -> "Pose3D":
        """The pose of a `scipy.spatial.transform.Rotation` and a translation, R
        taken from scipy's matrix (`rigid_pose3d_from_rotation_and_translation`)."""
        return cls.from_rotation_translation(np.asarray(rotation.as_matrix(), dtype=np.float64).reshape(3, 3), t)

    def to_scipy(self):
        """The rotation as a `scipy.spatial.transform.Rotation` (from R)."""
        from scipy.spatial.transform import Rotation

        return Rotation.from_matrix(self.rotation_matrix)

    @classmethod
    def from_quaternion(cls, q: Quaternion, t=(0.0, 0.0, 0.0)) -> "Pose3D":
        """MRPT `CPose3D(CQuaternionDouble, x, y, z)`."""
        x, y, z = (float(v) for v in t)
        out = _new("rigid_pose3d *")
        check("rigid_pose3d_from_quaternion_and_translation",
              lib.rigid_pose3d_from_quaternion_and_translation(q._c, x, y, z, out))
        return cls._wrap(out)

    @classmethod
    def from_string(cls, text: str) -> "Pose3D":
        """MRPT `CPose3D::FromString`: "[x y z yaw pitch roll]", angles in degrees."""
        return cls._wrap(_parse(lib.rigid_pose3d_from_string, "rigid_pose3d *", text))

    @classmethod
    def from_12_vector(cls, v) -> "Pose3D":
        """MRPT `CPose3D::setFrom12Vector`: the rotation's columns, then t."""
        a = f64(v, (12,), "v")
        out = _new("rigid_pose3d *")
        check("rigid_pose3d_from_12_vector", lib.rigid_pose3d_from_12_vector(ptr(a), out))
        return cls._wrap(out)

    # -- components ------------------------------------------------------------
    x = property(lambda s: s._c.x, doc="The translation's x (MRPT `x()`).")
    y = property(lambda s: s._c.y, doc="The translation's y (MRPT `y()`).")
    z = property(lambda s: s._c.z, doc="The translation's z (MRPT `z()`).")

    def ypr(self):
        """MRPT `getYawPitchRoll`: (yaw, pitch, roll), pitch in [−π/2, π/2] (tutorial eq. 2.21)."""
        y, p, r = _new("double *"), _new("double *"), _new("double *")
        check("rigid_pose3d_get_yaw_pitch_roll", lib.rigid_pose3d_get_yaw_pitch_roll(_addr(self._c), y, p, r))
        return y[0], p[0], r[0]

    yaw = property(lambda s: s.ypr()[0], doc="MRPT `yaw()`: the rotation about z (rad).")
    pitch = property(lambda s: s.ypr()[1], doc="MRPT `pitch()`: the rotation about y (rad).")
    roll = property(lambda s: s.ypr()[2], doc="MRPT `roll()`: the rotation about x (rad).")

    @property
    def translation(self) -> np.ndarray:
        """The translation (x, y, z), a new array."""
        return np.array((self._c.x, self._c.y, self._c.z))

    @property
    def rotation_matrix(self) -> np.ndarray:
        """MRPT `getRotationMatrix`."""
        return np.frombuffer(ffi.buffer(self._c.rot), dtype=F64).reshape(3, 3).copy()

    def as_matrix(self) -> np.ndarray:
        """MRPT `getHomogeneousMatrix`: the 4x4 [R t; 0 1]."""
        out = _mat(4)
        check("rigid_pose3d_get_homogeneous_matrix", lib.rigid_pose3d_get_homogeneous_matrix(_addr(self._c), ptr(out)))
        return out

    def inverse_matrix(self) -> np.ndarray:
        """MRPT `getInverseHomogeneousMatrix`: [Rᵀ −Rᵀt; 0 1]."""
        out = _mat(4)
        check("rigid_pose3d_get_inverse_homogeneous_matrix",
              lib.rigid_pose3d_get_inverse_homogeneous_matrix(_addr(self._c), ptr(out)))
        return out

    def as_vector(self) -> np.ndarray:
        """MRPT `asVectorVal`: [x y z yaw pitch roll]."""
        out = np.empty(6)
        check("rigid_pose3d_as_vector", lib.rigid_pose3d_as_vector(_addr(self._c), ptr(out)))
        return out

    def as_12_vector(self) -> np.ndarray:
        """MRPT `getAs12Vector`: the rotation's columns, then t."""
        out = np.empty(12)
        check("rigid_pose3d_get_as_12_vector", lib.rigid_pose3d_get_as_12_vector(_addr(self._c), ptr(out)))
        return out

    def as_quaternion(self, jacobians: bool = False):
        """MRPT `getAsQuaternion` (tutorial eq. 2.3–2.6); with `jacobians`, also the
        4x3 ∂q/∂(yaw, pitch, roll) (eq. 2.8)."""
        out = _new("rigid_quaternion *")
        jac = _mat(4, 3) if jacobians else None
        check("rigid_pose3d_get_as_quaternion", lib.rigid_pose3d_get_as_quaternion(
            _addr(self._c), out, ptr(jac) if jacobians else ffi.NULL))
        q = Quaternion._wrap(out)
        return (q, jac) if jacobians else q

    def to_quat(self) -> "Pose3DQuat":
        """MRPT `CPose3DQuat(CPose3D)`."""
        out = _new("rigid_pose3d_quat *")
        check("rigid_pose3d_quat_from_pose3d", lib.rigid_pose3d_quat_from_pose3d(_addr(self._c), out))
        return Pose3DQuat._wrap(out)

    # -- algebra ---------------------------------------------------------------
    def compose(self, other: "Pose3D", jacobians: bool = False):
        """MRPT `composeFrom` / `operator+`: self ⊕ other (tutorial eq. 5.1). With
        `jacobians`, also the 6x6 ∂(x ⊕ u)/∂x and ∂(x ⊕ u)/∂u over [t; ypr]
        (MRPT `CPose3DPDF::jacobiansPoseComposition`, eq. 5.3–5.4)."""
        if not jacobians:
            c = _compose(self._c, other._c)
            if c.reserved:
                check("rigid_pose3d_compose_from", c.reserved)
            r = _obj(Pose3D)
            r._c = c
            return r
        out = _new(_T_POSE)
        check("rigid_pose3d_compose_from", lib.rigid_pose3d_compose_from(_addr(self._c), _addr(other._c), out))
        ja, jb = _mat(6), _mat(6)
        check("rigid_pose3d_pdf_jacobians_pose_composition",
              lib.rigid_pose3d_pdf_jacobians_pose_composition(_addr(self._c), _addr(other._c), ptr(ja), ptr(jb)))
        return self._wrap(out), ja, jb

    def inverse_compose(self, other: "Pose3D") -> "Pose3D":
        """MRPT `inverseComposeFrom` / `operator-`: self ⊖ other = other⁻¹ ⊕ self."""
        c = _inverse_compose(self._c, other._c)
        if c.reserved:
            check("rigid_pose3d_inverse_compose_from", c.reserved)
        r = _obj(Pose3D)
        r._c = c
        return r

    def inverse(self) -> "Pose3D":
        """MRPT `inverse` / unary `operator-`: [Rᵀ | −Rᵀt]."""
        c = _inverse(self._c)
        if c.reserved:
            check("rigid_pose3d_inverse", c.reserved)
        r = _obj(Pose3D)
        r._c = c
        return r

    def compose_point(self, point, jacobians: bool = False, se3_jacobian: bool = False):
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
        null = ffi.NULL
        jp = _mat(3) if jacobians else None
        jx = _mat(3, 6) if jacobians else None
        je = _mat(3, 6) if se3_jacobian else None
        check("rigid_pose3d_compose_point", lib.rigid_pose3d_compose_point(
            _addr(self._c), _point_in(point), out, ptr(jp) if jacobians else null,
            ptr(jx) if jacobians else null, ptr(je) if se3_jacobian else null, 0))
        g = _point_out(out)
        res = (g,) + ((jp, jx) if jacobians else ()) + ((je,) if se3_jacobian else ())
        return res if len(res) > 1 else g

    def inverse_compose_point(self, point, jacobians: bool = False):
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
        jac = [_mat(3), _mat(3, 6), _mat(3, 6)] if jacobians else None
        null = ffi.NULL
        check("rigid_pose3d_inverse_compose_point", lib.rigid_pose3d_inverse_compose_point(
            _addr(self._c), _point_in(point), out, *((ptr(j) for j in jac) if jacobians else (null, null, null))))
        g = _point_out(out)
        return (g, *jac) if jacobians else g

    def compose_points(self, points, out=None) -> np.ndarray:
        """MRPT `composePoint` over an (N, 3) array (any whole-double strides, no
        copy); into `out` (N, 3) float64 when given."""
        n = _packed(points) if out is None else None
        if n:
            return _rows(_compose_packed, "rigid_pose3d_compose_points", self._c, points, n)
        src, view = points_in(points)
        dst, oview = points_out(out, src.shape[0])
        check("rigid_pose3d_compose_points", lib.rigid_pose3d_compose_points(
            _addr(self._c), src.shape[0], view, oview, ffi.NULL, ffi.NULL))
        return dst

    def inverse_compose_points(self, points, out=None) -> np.ndarray:
        """MRPT `inverseComposePoint` over an (N, 3) array, as `compose_points`."""
        n = _packed(points) if out is None else None
        if n:
            return _rows(_inverse_compose_packed, "rigid_pose3d_inverse_compose_points", self._c, points, n)
        src, view = points_in(points)
        dst, oview = points_out(out, src.shape[0])
        check("rigid_pose3d_inverse_compose_points", lib.rigid_pose3d_inverse_compose_points(
            _addr(self._c), src.shape[0], view, oview, ffi.NULL, ffi.NULL))
        return dst

    def rotate_vector(self, v) -> np.ndarray:
        """MRPT `rotateVector`: R·v."""
        out = _new("rigid_point3d *")
        check("rigid_pose3d_rotate_vector", lib.rigid_pose3d_rotate_vector(_addr(self._c), point3d(v), out))
        return np.array((out.x, out.y, out.z))

    def inverse_rotate_vector(self, v) -> np.ndarray:
        """MRPT `inverseRotateVector`: Rᵀ·v."""
        out = _new("rigid_point3d *")
        check("rigid_pose3d_inverse_rotate_vector", lib.rigid_pose3d_inverse_rotate_vector(_addr(self._c), point3d(v), out))
        return np.array((out.x, out.y, out.z))

    def __add__(self, other):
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
            if shape == (3,):
                x, y, z = _xyz(other)
                c = _compose_xyz(self._c, x, y, z)
                if c.status:
                    check("rigid_pose3d_compose_point", c.status)
                return _array((c.x, c.y, c.z))
            if len(shape) == 2:
                return self.compose_points(other)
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

    def __sub__(self, other):
        """MRPT `operator-`: this ⊖ a pose, `other⁻¹ ⊕ this`."""
        if isinstance(other, Pose3D):
            return self.inverse_compose(other)
        return NotImplemented

    __neg__ = inverse
    # `a @ b` is `a + b`: composition, as for the 4x4 matrices (a point too: `a @ p`).
    __matmul__ = __add__

    # -- distances, predicates, text --------------------------------------------
    def distance_to(self, other: "Pose3D") -> float:
        """MRPT `distanceTo`: ‖t_a − t_b‖."""
        out = _new("double *")
        check("rigid_pose3d_distance_to", lib.rigid_pose3d_distance_to(_addr(self._c), _addr(other._c), out))
        return out[0]

    def sqr_distance_to(self, other: "Pose3D") -> float:
        """MRPT `sqrDistanceTo`: ‖t_a − t_b‖²."""
        out = _new("double *")
        check("rigid_pose3d_sqr_distance_to", lib.rigid_pose3d_sqr_distance_to(_addr(self._c), _addr(other._c), out))
        return out[0]

    def distance_3d_to(self, point) -> float:
        """MRPT `distance3DTo(x, y, z)`."""
        x, y, z = (float(v) for v in point)
        out = _new("double *")
        check("rigid_pose3d_distance3d_to", lib.rigid_pose3d_distance3d_to(_addr(self._c), x, y, z, out))
        return out[0]

    def distance_euclidean_6d(self, other: "Pose3D") -> float:
        """MRPT `distanceEuclidean6D`: over (x, y, z, yaw, pitch, roll)."""
        out = _new("double *")
        check("rigid_pose3d_distance_euclidean_6d", lib.rigid_pose3d_distance_euclidean_6d(_addr(self._c), _addr(other._c), out))
        return out[0]

    def norm(self) -> float:
        """MRPT `norm`: ‖t‖."""
        out = _new("double *")
        check("rigid_pose3d_norm", lib.rigid_pose3d_norm(_addr(self._c), out))
        return out[0]

    def is_horizontal(self, tolerance: float = 0.0) -> bool:
        """MRPT `isHorizontal(tolerance)`."""
        out = _new("int32_t *")
        check("rigid_pose3d_is_horizontal", lib.rigid_pose3d_is_horizontal(_addr(self._c), tolerance, out))
        return bool(out[0])

    def spherical_coordinates(self, point):
        """MRPT `sphericalCoordinates`: (range, yaw, pitch) of `point` seen from the pose."""
        r, y, p = _new("double *"), _new("double *"), _new("double *")
        check("rigid_pose3d_spherical_coordinates",
              lib.rigid_pose3d_spherical_coordinates(_addr(self._c), point3d(point), r, y, p))
        return r[0], y[0], p[0]

    def allclose(self, other: "Pose3D", tol_t: float = 1e-9, tol_rot: float = 1e-9) -> bool:
        """Translation entries within `tol_t` (≥ 0) and rotation entries less than
        `tol_rot` (> 0) apart (`rigid_pose3d_equal`)."""
        out = _new("int32_t *")
        check("rigid_pose3d_equal", lib.rigid_pose3d_equal(_addr(self._c), _addr(other._c), tol_t, tol_rot, out))
        return bool(out[0])

    def __eq__(self, other):
        """MRPT `operator==`: equal translations, rotation entries within 1e-6."""
        if not isinstance(other, Pose3D):
            return NotImplemented
        return self.allclose(other, 0.0, 1e-6)

    __hash__ = None

    def slerp(self, other: "Pose3D", t: float) -> "Pose3D":
        """MRPT `mrpt::math::slerp(p0, p1, t)`: linear t, quaternion slerp of R."""
        out = _new("rigid_pose3d *")
        check("rigid_pose3d_slerp", lib.rigid_pose3d_slerp(_addr(self._c), _addr(other._c), t, out))
        return self._wrap(out)

    def geodesic(self, other: "Pose3D", t: float) -> "Pose3D":
        """The SE(3) geodesic a·exp(t·log(a⁻¹b)) (tutorial §9.4)."""
        out = _new("rigid_pose3d *")
        check("rigid_pose3d_geodesic", lib.rigid_pose3d_geodesic(_addr(self._c), _addr(other._c), t, out))
        return self._wrap(out)

    def to_string(self, exact: bool = False) -> str:
        """MRPT `asString`: "[x y z yaw pitch roll]", degrees, %f; `exact`: %.17g."""
        return _text(lib.rigid_pose3d_as_string, _addr(self._c), exact)

    def __repr__(self):
        return self.to_string()

    def __array__(self, dtype=None, copy=None):
        m = self.as_matrix()
        return m if dtype is None else m.astype(dtype)

    def __reduce__(self):
        # The record as it is: the cached angles too (at the gimbal lock R alone
        # gives other angles).
        return (_pose3d_record, (bytes(ffi.buffer(_addr(self._c))),))


class Pose3DQuat:
    """An SE(3) pose (x, y, z, qr, qx, qy, qz), MRPT `CPose3DQuat`: the constructor
    normalizes the quaternion with qr ≥ 0; `Pose3D.to_quat` keeps MRPT's sign
    (qr may be negative). Operators as `Pose3D`."""

    __slots__ = ("_c",)
    # numpy defers to the class: `np.float64(2) * p` raises instead of acting on the matrix.
    __array_ufunc__ = None

    def __init__(self, x: float = 0.0, y: float = 0.0, z: float = 0.0,
                 qr: float = 1.0, qx: float = 0.0, qy: float = 0.0, qz: float = 0.0):
        """MRPT `CPose3DQuat(x, y, z, CQuaternionDouble(qr, qx, qy, qz))`."""
        self._c = _new("rigid_pose3d_quat *")
        q = _new("rigid_quaternion *", (qr, qx, qy, qz))
        check("rigid_pose3d_quat_from_xyz_quaternion", lib.rigid_pose3d_quat_from_xyz_quaternion(x, y, z, q, self._c))

    @classmethod
    def _wrap(cls, c):
        p = object.__new__(cls)
        p._c = c
        return p

    @classmethod
    def from_matrix(cls, m) -> "Pose3DQuat":
        """The pose of a 4x4 homogeneous matrix [R t; 0 1] (R a rotation)."""
        a = f64(m, (4, 4), "m")
        out = _new("rigid_pose3d_quat *")
        check("rigid_pose3d_quat_from_homogeneous_matrix", lib.rigid_pose3d_quat_from_homogeneous_matrix(ptr(a), out))
        return cls._wrap(out)

    @classmethod
    def from_string(cls, text: str) -> "Pose3DQuat":
        """MRPT `CPose3DQuat::FromString`: "[x y z qr qx qy qz]"."""
        return cls._wrap(_parse(lib.rigid_pose3d_quat_from_string, "rigid_pose3d_quat *", text))

    x = property(lambda s: s._c.x, doc="The translation's x (MRPT `x()`).")
    y = property(lambda s: s._c.y, doc="The translation's y (MRPT `y()`).")
    z = property(lambda s: s._c.z, doc="The translation's z (MRPT `z()`).")

    @property
    def quat(self) -> Quaternion:
        """The unit quaternion (qr ≥ 0 not enforced: as stored)."""
        c = self._c
        return Quaternion(c.qr, c.qx, c.qy, c.qz)

    @property
    def translation(self) -> np.ndarray:
        """The translation (x, y, z), a new array."""
        return np.array((self._c.x, self._c.y, self._c.z))

    def as_vector(self) -> np.ndarray:
        """MRPT `asVectorVal`: [x y z qr qx qy qz]."""
        c = self._c
        return np.array((c.x, c.y, c.z, c.qr, c.qx, c.qy, c.qz))

    def as_matrix(self) -> np.ndarray:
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

    def compose(self, other: "Pose3DQuat", jacobians: bool = False):
        """MRPT `composeFrom`; with `jacobians`, the 7x7 ∂/∂x, ∂/∂u of
        `CPose3DQuatPDF::jacobiansPoseComposition` (tutorial eq. 5.7–5.8)."""
        out = _new(_T_POSEQ)
        if not jacobians:
            st = lib.rigid_pose3d_quat_compose_from(self._c, other._c, out)
            if st:
                check("rigid_pose3d_quat_compose_from", st)
            r = _obj(Pose3DQuat)
            r._c = out
            return r
        ja, jb = _mat(7), _mat(7)
        check("rigid_pose3d_quat_pdf_jacobians_pose_composition",
              lib.rigid_pose3d_quat_pdf_jacobians_pose_composition(self._c, other._c, ptr(ja), ptr(jb), out))
        return self._wrap(out), ja, jb

    def inverse_compose(self, other: "Pose3DQuat") -> "Pose3DQuat":
        """MRPT `inverseComposeFrom`: `other⁻¹ ⊕ this`."""
        out = _new("rigid_pose3d_quat *")
        check("rigid_pose3d_quat_inverse_compose_from",
              lib.rigid_pose3d_quat_inverse_compose_from(self._c, other._c, out))
        return self._wrap(out)

    def inverse(self) -> "Pose3DQuat":
        """MRPT `inverse`: the inverse pose."""
        out = _new("rigid_pose3d_quat *")
        check("rigid_pose3d_quat_inverse", lib.rigid_pose3d_quat_inverse(self._c, out))
        return self._wrap(out)

    def compose_point(self, point, jacobians: bool = False):
        """MRPT `composePoint`; with `jacobians`, ∂/∂point (3x3) and ∂/∂pose (3x7, eq. 3.8)."""
        out = _new(_T_POINT)
        jp, jx = (_mat(3), _mat(3, 7)) if jacobians else (None, None)
        check("rigid_pose3d_quat_compose_point", lib.rigid_pose3d_quat_compose_point(
            self._c, _point_in(point), out, ptr(jp) if jacobians else ffi.NULL, ptr(jx) if jacobians else ffi.NULL))
        g = _point_out(out)
        return (g, jp, jx) if jacobians else g

    def inverse_compose_point(self, point, jacobians: bool = False):
        """MRPT `inverseComposePoint`; with `jacobians`, ∂/∂point (3x3) and ∂/∂pose (3x7)."""
        out = _new(_T_POINT)
        jp, jx = (_mat(3), _mat(3, 7)) if jacobians else (None, None)
        check("rigid_pose3d_quat_inverse_compose_point", lib.rigid_pose3d_quat_inverse_compose_point(
            self._c, _point_in(point), out, ptr(jp) if jacobians else ffi.NULL, ptr(jx) if jacobians else ffi.NULL))
        g = _point_out(out)
        return (g, jp, jx) if jacobians else g

    def compose_points(self, points, out=None) -> np.ndarray:
        """MRPT `composePoint` over an (N, 3) array; into `out` (N, 3) float64 when given."""
        src, view = points_in(points)
        dst, oview = points_out(out, src.shape[0])
        check("rigid_pose3d_quat_compose_points", lib.rigid_pose3d_quat_compose_points(
            self._c, src.shape[0], view, oview, ffi.NULL, ffi.NULL))
        return dst

    def __add__(self, other):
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

    def __sub__(self, other):
        """MRPT `operator-`: this ⊖ a pose, `other⁻¹ ⊕ this`."""
        if isinstance(other, Pose3DQuat):
            return self.inverse_compose(other)
        return NotImplemented

    def __neg__(self):
        """The inverse pose."""
        return self.inverse()

    # `a @ b` is `a + b`: composition, as for the 4x4 matrices.
    __matmul__ = __add__

    def distance_to(self, other: "Pose3DQuat") -> float:
        """MRPT `distanceTo`: the Euclidean distance between the translations."""
        out = _new("double *")
        check("rigid_pose3d_quat_distance_to", lib.rigid_pose3d_quat_distance_to(self._c, other._c, out))
        return out[0]

    def norm(self) -> float:
        """MRPT `norm`: the translation's length."""
        out = _new("double *")
        check("rigid_pose3d_quat_norm", lib.rigid_pose3d_quat_norm(self._c, out))
        return out[0]

    def allclose(self, other: "Pose3DQuat", tol: float = 1e-9) -> bool:
        """Whether the two poses agree within `tol` entrywise (translation and quaternion)."""
        out = _new("int32_t *")
        check("rigid_pose3d_quat_equal", lib.rigid_pose3d_quat_equal(self._c, other._c, tol, out))
        return bool(out[0])

    def __eq__(self, other):
        """MRPT `operator==`: all seven components equal."""
        if not isinstance(other, Pose3DQuat):
            return NotImplemented
        return self.allclose(other, 0.0)

    __hash__ = None

    def to_string(self, exact: bool = False) -> str:
        """MRPT `asString`: "[x y z qr qx qy qz]"; `exact`: %.17g."""
        return _text(lib.rigid_pose3d_quat_as_string, self._c, exact)

    def __repr__(self):
        return self.to_string()

    def __array__(self, dtype=None, copy=None):
        m = self.as_matrix()
        return m if dtype is None else m.astype(dtype)

    def __reduce__(self):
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


def _pose3d_quat_record(*v) -> Pose3DQuat:
    """The Pose3DQuat of the 7 numbers of a record, as they are (unpickling)."""
    return Pose3DQuat._wrap(_new(_T_POSEQ, v))


class Pinhole:
    """A pinhole camera (fx, fy, cx, cy) without distortion (tutorial §11)."""

    __slots__ = ("_c",)
    # numpy defers to the class: `np.float64(2) * p` raises instead of acting on the matrix.
    __array_ufunc__ = None

    def __init__(self, fx: float, fy: float, cx: float, cy: float):
        """fx, fy, cx, cy in pixels, finite, fx and fy positive; an error otherwise."""
        v = (float(fx), float(fy), float(cx), float(cy))
        if not all(map(math.isfinite, v)):
            raise NonFiniteError("Pinhole", lib.RIGID_STATUS_NON_FINITE)
        if not (v[0] > 0 and v[1] > 0):
            raise InvalidArgumentError("Pinhole (fx, fy must be > 0)", lib.RIGID_STATUS_INVALID_ARGUMENT)
        self._c = _new("rigid_pinhole *", v)

    def __reduce__(self):
        c = self._c
        return (Pinhole, (c.fx, c.fy, c.cx, c.cy))

    def project(self, point, jacobians: bool = False):
        """The pixel (u, v) of a camera-frame point (tutorial eq. 11.1); with
        `jacobians`, ∂/∂point (2x3, eq. 11.2) and ∂/∂(fx, fy, cx, cy) (2x4)."""
        px = np.empty(2)
        jp, ji = (_mat(2, 3), _mat(2, 4)) if jacobians else (None, None)
        check("rigid_pinhole_project", lib.rigid_pinhole_project(
            self._c, point3d(point), ptr(px), ptr(jp) if jacobians else ffi.NULL, ptr(ji) if jacobians else ffi.NULL))
        return (px, jp, ji) if jacobians else px

    def project_composed(self, pose: Pose3D, point, jacobians: bool = False):
        """The pixel of `pose ⊕ point`; with `jacobians`, ∂/∂point (2x3), ∂/∂ε of
        the left increment (2x6, eq. 11.3) and ∂/∂intrinsics (2x4)."""
        px = np.empty(2)
        jac = (_mat(2, 3), _mat(2, 6), _mat(2, 4)) if jacobians else None
        args = (ptr(j) for j in jac) if jacobians else (ffi.NULL,) * 3
        check("rigid_pinhole_project_composed", lib.rigid_pinhole_project_composed(
            self._c, _addr(pose._c), point3d(point), ptr(px), *args))
        return (px, *jac) if jacobians else px

    def project_n(self, points, out=None):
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

    def __repr__(self):
        c = self._c
        return f"Pinhole(fx={c.fx!r}, fy={c.fy!r}, cx={c.cx!r}, cy={c.cy!r})"


# -- batches of poses -----------------------------------------------------------
def poses_from_matrices(m) -> np.ndarray:
    """An (N, 4, 4) array of homogeneous matrices as POSE3D_DTYPE records (yaw,
    pitch, roll not cached), checked as `rigid_pose3d_from_homogeneous_matrix`
    checks one: finite, last row (0, 0, 0, 1), RᵀR − I and det R − 1 within 1e-9
    (the C batches trust a record's rotation)."""
    a = np.asarray(m, dtype=F64)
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


def poses_to_matrices(poses) -> np.ndarray:
    """POSE3D_DTYPE records as an (N, 4, 4) array."""
    p = np.asarray(poses)
    if p.dtype != POSE3D_DTYPE:
        raise TypeError("expected an array of rigid.POSE3D_DTYPE")
    out = np.zeros(p.shape + (4, 4))
    out[..., :3, :3] = p["rot"]
    out[..., 0, 3], out[..., 1, 3], out[..., 2, 3] = p["x"], p["y"], p["z"]
    out[..., 3, 3] = 1.0
    return out


def poses_from_xyzq(v) -> np.ndarray:
    """An (N, 7) array of [x y z qr qx qy qz] as POSE3D_DTYPE records: MRPT
    `CPose3D(CQuaternionDouble, x, y, z)` per row (`rigid_pose3d_from_quaternion_and_translation`;
    any non-zero norm, either sign)."""
    a = np.ascontiguousarray(v, dtype=F64)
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


def poses_to_xyzq(poses) -> np.ndarray:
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


def compose_n(a, b, out=None) -> np.ndarray:
    """out[k] = a[k] ⊕ b[k] over POSE3D_DTYPE arrays (`rigid_pose3d_compose_from_n`)."""
    a, pa = struct_array(a, POSE3D_DTYPE, "rigid_pose3d", "a")
    b, pb = struct_array(b, POSE3D_DTYPE, "rigid_pose3d", "b")
    if a.shape != b.shape:
        raise ValueError(f"a and b differ in length: {a.shape[0]} and {b.shape[0]}")
    if out is None:
        out = np.empty_like(a)
    elif not (isinstance(out, np.ndarray) and out.dtype == POSE3D_DTYPE and out.shape == a.shape
              and out.flags.c_contiguous and out.flags.writeable):
        raise ValueError("out: expected a writable C-contiguous POSE3D_DTYPE array of the inputs' length")
    po = ffi.cast("rigid_pose3d *", ffi.from_buffer(out, require_writable=True))
    check("rigid_pose3d_compose_from_n", lib.rigid_pose3d_compose_from_n(pa, pb, po, a.shape[0]))
    return out


def pose_array(poses) -> np.ndarray:
    """A POSE3D_DTYPE array of a sequence of `Pose3D`."""
    out = np.empty(len(poses), dtype=POSE3D_DTYPE)
    buf = ffi.from_buffer(out, require_writable=True)
    size = ffi.sizeof("rigid_pose3d")
    for k, p in enumerate(poses):
        ffi.memmove(buf + k * size, _addr(p._c), size)
    return out


def pose_at(poses, k: int) -> Pose3D:
    """Element k of a POSE3D_DTYPE array as a `Pose3D` (checked)."""
    rec = np.asarray(poses)[k]
    return Pose3D.from_rotation_translation(rec["rot"], (rec["x"], rec["y"], rec["z"]))


def average(poses, weights=None) -> Pose3D:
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
    __array_ufunc__ = None

    def __init__(self, poses=()):
        """A copy of `poses`: a PoseArray, a POSE3D_DTYPE array, (N, 4, 4) matrices,
        (N, 7) x y z qr qx qy qz rows, or a sequence of `Pose3D`."""
        if isinstance(poses, PoseArray):
            a = poses._a.copy()
        elif isinstance(poses, np.ndarray) and poses.dtype == POSE3D_DTYPE:
            a, _ = struct_array(poses.reshape(-1), POSE3D_DTYPE, "rigid_pose3d", "poses")
            a = a.copy()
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
    def from_matrices(cls, m) -> "PoseArray":
        """From an (N, 4, 4) array of homogeneous matrices."""
        return cls(np.asarray(m, dtype=F64).reshape(-1, 4, 4))

    @classmethod
    def from_xyzq(cls, v) -> "PoseArray":
        """From an (N, 7) array of x, y, z, qr, qx, qy, qz."""
        return cls(np.asarray(v, dtype=F64).reshape(-1, 7))

    @property
    def records(self) -> np.ndarray:
        """The POSE3D_DTYPE records (read-only)."""
        return self._a

    def as_matrices(self) -> np.ndarray:
        """The (N, 4, 4) homogeneous matrices."""
        return poses_to_matrices(self._a)

    def as_xyzq(self) -> np.ndarray:
        """The (N, 7) x, y, z, qr, qx, qy, qz (qr ≥ 0)."""
        return poses_to_xyzq(self._a)

    def __len__(self):
        """The number of poses."""
        return self._a.shape[0]

    def __getitem__(self, k):
        """A pose (an integer) or a PoseArray (a slice or an index array)."""
        if isinstance(k, (int, np.integer)):
            return _pose_record(self._a, int(k))
        return PoseArray(self._a[k])

    def __iter__(self):
        """Each pose, as a `Pose3D`."""
        return (_pose_record(self._a, k) for k in range(len(self)))

    def compose(self, other) -> "PoseArray":
        """self[k] ⊕ other[k] (`rigid_pose3d_compose_from_n`); one Pose3D is used for every k."""
        b = other._a if isinstance(other, PoseArray) else np.repeat(pose_array([other]), len(self)) \
            if isinstance(other, Pose3D) else None
        if b is None:
            return NotImplemented
        return PoseArray(compose_n(self._a, b))

    __matmul__ = compose

    def __rmatmul__(self, other):
        if isinstance(other, Pose3D):
            return PoseArray(compose_n(np.repeat(pose_array([other]), len(self)), self._a))
        return NotImplemented

    def inverse(self) -> "PoseArray":
        """Each pose's inverse (`rigid_pose3d_inverse`)."""
        return PoseArray([p.inverse() for p in self])

    def transform_points(self, points) -> np.ndarray:
        """Point k moved by pose k, (N, 3) (`rigid_pose3d_compose_point`)."""
        pts = f64(points, (len(self), 3), "points")
        return np.array([p.compose_point(x) for p, x in zip(self, pts)]).reshape(-1, 3)

    def __repr__(self):
        return f"PoseArray({len(self)} poses)"

    def __reduce__(self):
        return (PoseArray, (self._a.copy(),))


def _pose_record(a: np.ndarray, k: int) -> Pose3D:
    """Record k of a POSE3D_DTYPE array as a Pose3D, as it is (checked readable)."""
    if not -a.shape[0] <= k < a.shape[0]:
        raise IndexError("pose index out of range")
    rec = np.ascontiguousarray(a[k:k + 1] if k >= 0 else a[k:k + 1 or None])
    return _pose3d_record(rec.tobytes())


class PoseInterpolator:
    """MRPT `CPose3DInterpolator` over a time-sorted array of stamped poses:
    `times` (N, s) and `poses` (N Pose3D, or an (N, 6) array of x y z yaw pitch
    roll). Queries never allocate in C; `interpolate` takes one time or an array."""

    def __init__(self, times, poses, method: str = "linear2neig", max_dt: float = 0.0):
        """`times` finite and strictly increasing, `poses` as many; `method` one of
        INTERPOLATION_METHODS (MRPT's), `max_dt` MRPT's maximum gap (0: none)."""
        t = np.asarray(times, dtype=F64)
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

    def __reduce__(self):
        v = np.stack([self._path[k] for k in ("x", "y", "z", "yaw", "pitch", "roll")], axis=1)
        return (PoseInterpolator, (self._path["t"].copy(), v, self.method, self.max_dt))

    @property
    def path(self) -> np.ndarray:
        """The stamped poses, a read-only STAMPED_POSE_DTYPE array."""
        return self._path

    def __len__(self):
        """The number of stored poses."""
        return self._path.shape[0]

    def interpolate(self, t, method: str = None):
        """MRPT `interpolate(t, out, valid)`: (Pose3D, valid) for one time; for an
        array of times, (POSE3D_DTYPE array, bool array)."""
        m = INTERPOLATION_METHODS[method or self.method]
        if np.ndim(t) == 0:
            out, valid = _new("rigid_pose3d *"), _new("int32_t *")
            check("rigid_pose3d_interpolate", lib.rigid_pose3d_interpolate(
                self._p, len(self), float(t), m, self.max_dt, out, valid))
            return Pose3D._wrap(out), bool(valid[0])
        ts = np.ascontiguousarray(t, dtype=F64).ravel()
        out = np.empty(ts.shape[0], dtype=POSE3D_DTYPE)
        valid = np.empty(ts.shape[0], dtype=np.int32)
        check("rigid_pose3d_interpolate_n", lib.rigid_pose3d_interpolate_n(
            self._p, len(self), ptr(ts), ts.shape[0], m, self.max_dt,
            ffi.cast("rigid_pose3d *", ffi.from_buffer(out, require_writable=True)),
            ffi.cast("int32_t *", ffi.from_buffer(valid, require_writable=True))))
        return out, valid.astype(bool)
