"""Gaussian poses and points (tutorial §5, MRPT `CPose3DPDFGaussian`,
`CPose3DQuatPDFGaussian`, `CPoint3DPDFGaussian`), immutable values.

The 6D and 7D pose classes are one template (`_PoseGaussian`) over the C
functions `rigid_pose3d_pdf_gaussian_*` and `rigid_pose3d_quat_pdf_gaussian_*`.
`a + b` composes independent Gaussians, `a + pose` composes with an exact
pose, `a - b` is a ⊖ b, `-a` the inverse, `a + point` an uncertain point.
"""
from __future__ import annotations

from typing import Any, ClassVar, Generic, List, Optional, Type, TypeVar, Union, overload

import numpy as np
from numpy.typing import ArrayLike, NDArray

from ._core import Pose3D, Pose3DQuat
from ._ffi import ffi, lib
from ._errors import NonFiniteError
from ._util import F64, check, f64, ptr, real, scalar_out

__all__ = ["Pose3DPDFGaussian", "Pose3DQuatPDFGaussian", "Pose3DPDFGaussianInf", "Pose3DQuatPDFGaussianInf",
           "Point3DPDFGaussian"]

_new = ffi.new
_Array = NDArray[np.float64]
#: The mean's class: Pose3D (6D) or Pose3DQuat (7D).
_P = TypeVar("_P", Pose3D, Pose3DQuat)
_G = TypeVar("_G", bound="_GaussianBase[Any]")
#: The record type of each mean class, for `ffi.new`.
_POSE_CTYPE = {Pose3D: "rigid_pose3d", Pose3DQuat: "rigid_pose3d_quat"}
_METHODS = {"linear": lib.RIGID_CONVERSION_LINEAR, "unscented": lib.RIGID_CONVERSION_UNSCENTED}


def _pointer(pose: Union[Pose3D, Pose3DQuat]) -> Any:
    """A pointer to the record of a Pose3D (by value) or a Pose3DQuat (a pointer)."""
    return ffi.addressof(pose._c) if isinstance(pose, Pose3D) else pose._c


def _record(pose: Union[Pose3D, Pose3DQuat]) -> Any:
    """The record of a pose, to assign into a struct field."""
    return pose._c if isinstance(pose, Pose3D) else pose._c[0]


def _fill(c: Any, field: str, arr: _Array) -> None:
    ffi.memmove(getattr(c, field), ffi.from_buffer(arr), arr.nbytes)


def _read(c: Any, field: str, n: int) -> _Array:
    return np.frombuffer(ffi.buffer(getattr(c, field)), dtype=F64).reshape(n, n).copy()


class Point3DPDFGaussian:
    """A Gaussian point: mean (3,) and covariance 3x3 (MRPT `CPoint3DPDFGaussian`)."""

    __slots__ = ("_c",)
    _c: Any
    # numpy defers to the class (its operators, not the array it converts to).
    __array_ufunc__ = None

    def __init__(self, mean: ArrayLike, cov: ArrayLike) -> None:
        """`mean` (3,) and `cov` 3x3, finite; NonFiniteError otherwise."""
        m, c = f64(mean, (3,), "mean"), f64(cov, (3, 3), "cov")
        if not (np.all(np.isfinite(m)) and np.all(np.isfinite(c))):
            raise NonFiniteError("Point3DPDFGaussian", lib.RIGID_STATUS_NON_FINITE)
        self._c = _new("rigid_point3d_pdf_gaussian *")
        self._c.mean.x, self._c.mean.y, self._c.mean.z = (float(v) for v in m)
        _fill(self._c, "cov", c)

    @classmethod
    def _wrap(cls, c: Any) -> Point3DPDFGaussian:
        g = object.__new__(cls)
        g._c = c
        return g

    @property
    def mean(self) -> _Array:
        """The mean (3,), a new array."""
        m = self._c.mean
        return np.array((m.x, m.y, m.z))

    @property
    def cov(self) -> _Array:
        """The 3x3 covariance, a new array."""
        return _read(self._c, "cov", 3)

    def __repr__(self) -> str:
        return f"Point3DPDFGaussian(mean={self.mean.tolist()}, cov={self.cov.tolist()})"

    def __reduce__(self) -> Any:
        return (Point3DPDFGaussian, (self.mean, self.cov))


class _GaussianBase(Generic[_P]):
    """What the four Gaussian pose classes share: a mean and a matrix (the
    covariance, or its inverse for the `Inf` forms), and the compositions."""

    __slots__ = ("_c",)
    _c: Any
    # numpy defers to the class (its operators, not the array it converts to).
    __array_ufunc__ = None
    _prefix: ClassVar[str] = ""
    _ctype: ClassVar[str] = ""
    _pose: Type[_P]
    _dim: ClassVar[int] = 0
    _field: ClassVar[str] = "cov"

    # The C function that reads (and so checks) a record of the class, or None.
    _check: ClassVar[Optional[str]] = None

    def __init__(self, mean: _P, matrix: ArrayLike) -> None:
        if not isinstance(mean, self._pose):
            raise TypeError(f"mean: expected a {self._pose.__name__}")
        c = f64(matrix, (self._dim, self._dim), self._field)
        if not np.all(np.isfinite(c)):
            raise NonFiniteError(type(self).__name__, lib.RIGID_STATUS_NON_FINITE)
        self._c = _new(self._ctype + " *")
        self._c.mean = _record(mean)
        _fill(self._c, self._field, c)
        if self._check is not None:  # a covariance: symmetric PSD, checked now rather than at first use
            check(self._check, getattr(lib, self._check)(self._c, _new("double *")))

    def __reduce__(self) -> Any:
        return (type(self), (self.mean, _read(self._c, self._field, self._dim)))

    @classmethod
    def _wrap(cls: Type[_G], c: Any) -> _G:
        g = object.__new__(cls)
        g._c = c
        return g

    def _call(self: _G, name: str, *args: Any) -> _G:
        out = _new(self._ctype + " *")
        fn = self._prefix + name
        check(fn, getattr(lib, fn)(self._c, *args, out))
        return self._wrap(out)

    @property
    def mean(self) -> _P:
        """The mean pose (a copy)."""
        c = _new(_POSE_CTYPE[self._pose] + " *")
        c[0] = self._c.mean
        p: _P = self._pose._wrap(c)
        return p

    def compose(self: _G, other: Any) -> _G:
        """MRPT `operator+`: self ⊕ other, for an independent Gaussian or an exact pose."""
        if isinstance(other, type(self)):
            return self._call("_compose", other._c)
        if isinstance(other, self._pose):
            return self._call("_compose_pose", _pointer(other))
        raise TypeError(f"cannot compose {type(self).__name__} with {type(other).__name__}")

    def inverse_compose(self: _G, other: _G) -> _G:
        """MRPT `operator-`: self ⊖ other for independent Gaussians."""
        return self._call("_inverse_compose", other._c)

    def inverse(self: _G) -> _G:
        """MRPT `inverse`: the Gaussian of the inverse pose."""
        return self._call("_inverse")

    def change_coordinates_reference(self: _G, base: Union[Pose3D, Pose3DQuat]) -> _G:
        """MRPT `changeCoordinatesReference(base)`: base ⊕ self, base exact."""
        return self._call("_change_coordinates_reference", _pointer(base))

    @overload
    def __add__(self: _G, other: Union[_G, Pose3D, Pose3DQuat]) -> _G: ...
    @overload
    def __add__(self, other: Point3DPDFGaussian) -> Point3DPDFGaussian: ...

    def __add__(self, other: Any) -> Any:
        """self ⊕ an independent Gaussian of the class, an exact pose, or (the
        covariance forms) a `Point3DPDFGaussian`."""
        if isinstance(other, Point3DPDFGaussian) and isinstance(self, _PoseGaussian):
            return self.compose_point(other)
        try:
            return self.compose(other)
        except TypeError:
            return NotImplemented

    def __sub__(self: _G, other: _G) -> _G:
        """self ⊖ other for independent Gaussians of the class."""
        if isinstance(other, type(self)):
            return self.inverse_compose(other)
        return NotImplemented

    def __neg__(self: _G) -> _G:
        """The Gaussian of the inverse pose."""
        return self.inverse()

    def __repr__(self) -> str:
        m = _read(self._c, self._field, self._dim)
        return f"{type(self).__name__}(mean={self.mean!r}, {self._field}={m.tolist()})"


class _PoseGaussian(_GaussianBase[_P]):
    """The template of the 6D and 7D Gaussian poses in covariance form."""

    __slots__ = ()

    @property
    def cov(self) -> _Array:
        """The covariance, a new array."""
        return _read(self._c, "cov", self._dim)

    def compose_point(self, point: Point3DPDFGaussian) -> Point3DPDFGaussian:
        """The Gaussian of pose ⊕ point (tutorial §5.4; MRPT `CPoint3DPDFGaussian`
        composition)."""
        out = _new("rigid_point3d_pdf_gaussian *")
        fn = self._prefix + "_compose_point"
        check(fn, getattr(lib, fn)(self._c, point._c, out))
        return Point3DPDFGaussian._wrap(out)

    def inverse_compose_point(self, point: Point3DPDFGaussian) -> Point3DPDFGaussian:
        """The Gaussian of point ⊖ pose."""
        out = _new("rigid_point3d_pdf_gaussian *")
        fn = self._prefix + "_inverse_compose_point"
        check(fn, getattr(lib, fn)(self._c, point._c, out))
        return Point3DPDFGaussian._wrap(out)

    def mahalanobis_distance_to(self: _G, other: _G) -> float:
        """MRPT `mahalanobisDistanceTo`: over the sum of both covariances."""
        return scalar_out(getattr(lib, self._prefix + "_mahalanobis_distance_to"), self._c, other._c)

    def evaluate_pdf(self, x: _P, normalized: bool = False) -> float:
        """MRPT `evaluatePDF` / `evaluateNormalizedPDF` at the pose `x`."""
        return scalar_out(getattr(lib, self._prefix + "_evaluate_pdf"), self._c, _pointer(x), 1 if normalized else 0)

    def entropy(self) -> float:
        """MRPT `getCovarianceEntropy`: ½·log((2πe)ⁿ det C)."""
        return scalar_out(getattr(lib, self._prefix + "_get_covariance_entropy"), self._c)

    def sample(self, z: ArrayLike) -> _P:
        """MRPT `drawSingleSample` from standard-normal draws `z` (6 or 7,): μ + L·z."""
        v = f64(z, (self._dim,), "z")
        out = _new(_POSE_CTYPE[self._pose] + " *")
        fn = self._prefix + "_draw_single_sample"
        check(fn, getattr(lib, fn)(self._c, ptr(v), out))
        p: _P = self._pose._wrap(out)
        return p

    def samples(self, z: ArrayLike) -> List[_P]:
        """MRPT `drawManySamples` from an (N, 6 or 7) array of standard-normal draws."""
        v = real(z, "z")
        if v.ndim != 2 or v.shape[1] != self._dim:
            raise ValueError(f"z: expected shape (N, {self._dim}), got {v.shape}")
        n = v.shape[0]
        ctype = _POSE_CTYPE[self._pose]
        out = _new(ctype + "[]", max(n, 1))
        fn = self._prefix + "_draw_many_samples"
        check(fn, getattr(lib, fn)(self._c, ptr(v) if n else ffi.NULL, n, out))
        res: List[_P] = []
        for k in range(n):
            c = _new(ctype + " *")
            c[0] = out[k]
            res.append(self._pose._wrap(c))
        return res

    @overload
    def draw(self, rng: np.random.Generator, n: None = None) -> _P: ...
    @overload
    def draw(self, rng: np.random.Generator, n: int) -> List[_P]: ...

    def draw(self, rng: np.random.Generator, n: Optional[int] = None) -> Union[_P, List[_P]]:
        """Samples with numpy's generator: one pose, or a list of `n`."""
        if n is None:
            return self.sample(rng.standard_normal(self._dim))
        return self.samples(rng.standard_normal((n, self._dim)))


class Pose3DPDFGaussian(_PoseGaussian[Pose3D]):
    """MRPT `CPose3DPDFGaussian`: a `Pose3D` mean and a 6x6 covariance over
    (x, y, z, yaw, pitch, roll)."""

    __slots__ = ()
    _prefix = "rigid_pose3d_pdf_gaussian"
    _ctype = "rigid_pose3d_pdf_gaussian"
    _pose = Pose3D
    _check = "rigid_pose3d_pdf_gaussian_get_covariance_entropy"
    _dim = 6

    def to_quat(self, method: str = "linear") -> Pose3DQuatPDFGaussian:
        """MRPT `CPose3DQuatPDFGaussian(CPose3DPDFGaussian)`: `method` "linear"
        (first order) or "unscented" (MRPT's SUT parameters)."""
        out = _new("rigid_pose3d_quat_pdf_gaussian *")
        check("rigid_pose3d_quat_pdf_gaussian_from_pose3d_pdf_gaussian",
              lib.rigid_pose3d_quat_pdf_gaussian_from_pose3d_pdf_gaussian(self._c, _METHODS[method], ffi.NULL, out))
        return Pose3DQuatPDFGaussian._wrap(out)

    def compose_correlated(self, other: Union[Pose3DPDFGaussian, Pose3D], joint_cov: ArrayLike) -> Pose3DPDFGaussian:
        """self ⊕ other for poses correlated by the 12x12 `joint_cov` over [self; other]
        (beyond MRPT, which assumes independence)."""
        j = f64(joint_cov, (12, 12), "joint_cov")
        out = _new("rigid_pose3d_pdf_gaussian *")
        a = _new("rigid_pose3d *")
        a[0] = self._c.mean
        b = _pointer(other.mean if isinstance(other, _PoseGaussian) else other)
        check("rigid_pose3d_pdf_gaussian_compose_correlated",
              lib.rigid_pose3d_pdf_gaussian_compose_correlated(a, b, ptr(j), out))
        return self._wrap(out)


class Pose3DQuatPDFGaussian(_PoseGaussian[Pose3DQuat]):
    """MRPT `CPose3DQuatPDFGaussian`: a `Pose3DQuat` mean and a 7x7 covariance
    over (x, y, z, qr, qx, qy, qz)."""

    __slots__ = ()
    _prefix = "rigid_pose3d_quat_pdf_gaussian"
    _ctype = "rigid_pose3d_quat_pdf_gaussian"
    _pose = Pose3DQuat
    _check = "rigid_pose3d_quat_pdf_gaussian_get_covariance_entropy"
    _dim = 7

    def to_pose3d(self, method: str = "linear") -> Pose3DPDFGaussian:
        """MRPT `CPose3DPDFGaussian(CPose3DQuatPDFGaussian)`."""
        out = _new("rigid_pose3d_pdf_gaussian *")
        check("rigid_pose3d_pdf_gaussian_from_pose3d_quat_pdf_gaussian",
              lib.rigid_pose3d_pdf_gaussian_from_pose3d_quat_pdf_gaussian(self._c, _METHODS[method], ffi.NULL, out))
        return Pose3DPDFGaussian._wrap(out)

    def inverse_composition_cross_correlation(self, pose_to: Pose3DQuatPDFGaussian) -> Pose3DQuatPDFGaussian:
        """MRPT `inverseCompositionCrossCorrelation`: the displacement d with
        pose_to = self ⊕ d, correlated with self through that composition."""
        return self._call("_inverse_composition_cross_correlation", pose_to._c)


class _PoseGaussianInf(_GaussianBase[_P]):
    """The template of the 6D and 7D Gaussian poses in information form;
    `_cov` is the covariance form it converts to and from."""

    __slots__ = ()
    _field: ClassVar[str] = "cov_inv"
    _cov: ClassVar[Any] = None

    @property
    def cov_inv(self) -> _Array:
        """The information matrix (the inverse covariance)."""
        return _read(self._c, "cov_inv", self._dim)

    @classmethod
    def from_cov(cls: Type[_G], g: Any) -> _G:
        """MRPT `CPose3D[Quat]PDFGaussianInf(CPose3D[Quat]PDFGaussian)`: C⁻¹
        (SINGULAR where C is; for 7D the pseudo-inverse of the rank-6 7x7,
        as rigid's C function documents)."""
        out = _new(cls._ctype + " *")
        fn = f"{cls._prefix}_from_{cls._cov._prefix[len('rigid_'):]}"  # type: ignore[attr-defined]
        check(fn, getattr(lib, fn)(g._c, out))
        return cls._wrap(out)

    def to_cov(self) -> Any:
        """MRPT `CPose3D[Quat]PDFGaussian(CPose3D[Quat]PDFGaussianInf)`."""
        out = _new(self._cov._ctype + " *")
        fn = f"{self._prefix}_to_{self._cov._prefix[len('rigid_'):]}"
        check(fn, getattr(lib, fn)(self._c, out))
        return self._cov._wrap(out)


class Pose3DPDFGaussianInf(_PoseGaussianInf[Pose3D]):
    """MRPT `CPose3DPDFGaussianInf`: a `Pose3D` mean and a 6x6 information matrix."""

    __slots__ = ()
    _prefix = "rigid_pose3d_pdf_gaussian_inf"
    _ctype = "rigid_pose3d_pdf_gaussian_inf"
    _pose = Pose3D
    _dim = 6
    _cov = Pose3DPDFGaussian


class Pose3DQuatPDFGaussianInf(_PoseGaussianInf[Pose3DQuat]):
    """MRPT `CPose3DQuatPDFGaussianInf`: a `Pose3DQuat` mean and a 7x7 information matrix."""

    __slots__ = ()
    _prefix = "rigid_pose3d_quat_pdf_gaussian_inf"
    _ctype = "rigid_pose3d_quat_pdf_gaussian_inf"
    _pose = Pose3DQuat
    _dim = 7
    _cov = Pose3DQuatPDFGaussian

