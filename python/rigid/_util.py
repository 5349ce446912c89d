"""Array plumbing between numpy and the C ABI."""
from __future__ import annotations

from typing import Any, Optional, Tuple

import numpy as np
from numpy.typing import ArrayLike, NDArray

from ._errors import raise_status
from ._ffi import ffi, lib

F64 = np.dtype(np.float64)


def check(function: str, status: int) -> None:
    if status:
        raise_status(function, status)


def real(a: ArrayLike, name: str, contiguous: bool = True) -> NDArray[np.float64]:
    """`a` as a float64 array, C-contiguous unless `contiguous` is False (a copy
    only if needed). Complex input is a TypeError: numpy's cast would drop the
    imaginary parts with a warning."""
    arr = a if isinstance(a, np.ndarray) else np.asarray(a)
    if arr.dtype.kind == "c":
        raise TypeError(f"{name}: expected real numbers, got {arr.dtype}")
    return np.ascontiguousarray(arr, dtype=F64) if contiguous else np.asarray(arr, dtype=F64)


def f64(a: ArrayLike, shape: Tuple[int, ...], name: str) -> NDArray[np.float64]:
    """`a` as a C-contiguous float64 array of exactly `shape` (a copy only if needed)."""
    try:
        arr = real(a, name)
    except (TypeError, ValueError) as e:
        raise TypeError(f"{name}: expected an array of float64 of shape {shape}: {e}") from None
    if arr.shape != shape:
        raise ValueError(f"{name}: expected shape {shape}, got {arr.shape}")
    return arr


#: cffi's `double[]`, for `ffi.from_buffer` (the type, not its name, on the hot paths).
T_DOUBLES = ffi.typeof("double[]")


def ptr(arr: NDArray[np.float64]) -> Any:
    """A `double *` into a C-contiguous float64 array (the array must stay alive)."""
    return ffi.from_buffer(T_DOUBLES, arr)


def optional_ptr(arr: Optional[NDArray[np.float64]]) -> Any:
    """`ptr(arr)`, or NULL for an output not asked for (None)."""
    return ffi.NULL if arr is None else ptr(arr)


def scalar_out(fn: Any, *args: Any) -> float:
    """The double a C function writes through its last argument, `fn(*args, &out)`."""
    out = ffi.new("double *")
    check(fn.__name__, fn(*args, out))
    d: float = out[0]
    return d


def out_array(out: Optional[NDArray[np.float64]], shape: Tuple[int, ...], name: str = "out") -> NDArray[np.float64]:
    """A fresh float64 array of `shape`, or the caller's `out` after checking it."""
    if out is None:
        return np.empty(shape, dtype=F64)
    if not isinstance(out, np.ndarray) or out.dtype != F64:
        raise TypeError(f"{name}: expected a float64 numpy array")
    if out.shape != shape:
        raise ValueError(f"{name}: expected shape {shape}, got {out.shape}")
    if not out.flags.writeable:
        raise ValueError(f"{name}: array is read-only")
    return out


def _view(arr: NDArray[np.float64], ctype: str) -> Any:
    """A `ctype` (rigid_points or rigid_points_mut) over an (N, 3) float64 array
    whose row stride is a positive whole number of doubles; None otherwise. A
    C-contiguous array's pointers come from its buffer (no `__array_interface__`
    dict per call: the fixed cost of a small batch)."""
    if arr.flags.c_contiguous and arr.size:
        p = ffi.cast("double *", ffi.from_buffer(arr))
        return ffi.new(ctype, (p, p + 1, p + 2, 3))
    layout = _point_layout(arr)
    if layout is None:
        return None
    x, y, z, stride = layout
    return ffi.new(ctype, (ffi.cast("double *", x), ffi.cast("double *", y), ffi.cast("double *", z), stride))


def _point_layout(arr: NDArray[np.float64]) -> Optional[Tuple[int, int, int, int]]:
    """(x, y, z addresses, stride in doubles) of an (N, 3) float64 array, or None."""
    s0, s1 = arr.strides
    if arr.shape[0] <= 1:
        s0 = 24  # one point: the stride is never used, and rigid wants it > 0
    if s0 <= 0 or s1 < 0 or s0 % 8 or s1 % 8:
        return None  # reversed or broadcast rows, or strides inside a double
    base = arr.__array_interface__["data"][0]
    return base, base + s1, base + 2 * s1, s0 // 8


def points_in(points: ArrayLike, name: str = "points") -> Tuple[NDArray[np.float64], Any]:
    """An (N, 3) array of points as (array, rigid_points view): no copy for float64
    with a positive row stride and a non-negative column stride, whole doubles
    (else one contiguous copy)."""
    arr = points if isinstance(points, np.ndarray) and points.dtype == F64 else None
    if arr is None:
        try:
            arr = real(points, name, contiguous=False)
        except (TypeError, ValueError) as e:
            raise TypeError(f"{name}: expected an (N, 3) array of float64: {e}") from None
    if arr.ndim != 2 or arr.shape[1] != 3:
        raise ValueError(f"{name}: expected shape (N, 3), got {arr.shape}")
    view = _view(arr, "rigid_points *")
    if view is None:
        arr = np.ascontiguousarray(arr)
        view = _view(arr, "rigid_points *")
    return arr, view


def points_out(out: Optional[NDArray[np.float64]], n: int, name: str = "out") -> Tuple[NDArray[np.float64], Any]:
    """(array, rigid_points_mut view) for n output points: a fresh (n, 3) array, or
    the caller's float64 (n, 3) `out` in place (any non-negative whole-double strides)."""
    arr = out_array(out, (n, 3), name)
    view = _view(arr, "rigid_points_mut *")
    if view is None:
        raise ValueError(f"{name}: row strides must be positive multiples of 8 bytes")
    return arr, view


def point3d(p: Any, name: str = "point") -> Any:
    """A `rigid_point3d *` from 3 numbers."""
    try:
        x, y, z = p
        return ffi.new("rigid_point3d *", (float(x), float(y), float(z)))
    except (TypeError, ValueError):
        raise ValueError(f"{name}: expected 3 numbers") from None


def struct_array(arr: Any, dtype: np.dtype[Any], ctype: str, name: str) -> Tuple[NDArray[Any], Any]:
    """A C-contiguous structured array of `dtype` and a `ctype *` to its first element."""
    if not isinstance(arr, np.ndarray) or arr.dtype != dtype:
        raise TypeError(f"{name}: expected a numpy array of dtype {ctype} (see rigid.POSE3D_DTYPE)")
    if arr.ndim != 1:
        raise ValueError(f"{name}: expected a 1-D array, got shape {arr.shape}")
    arr = np.ascontiguousarray(arr)
    return arr, ffi.cast(ctype + " *", ffi.from_buffer(arr))


__all__ = ["check", "real", "f64", "ptr", "out_array", "points_in", "points_out", "point3d", "struct_array", "lib", "ffi"]
