"""SO(3): the exponential map, its logarithm and Jacobians (tutorial §9.3, §10.3).

Rotation vectors ω are length-3 arrays, rotations 3x3 matrices.
"""
from __future__ import annotations

from typing import Any, Callable, Tuple

import numpy as np
from numpy.typing import ArrayLike, NDArray

from ._ffi import lib
from ._util import check, f64, ptr

_Kernel = Callable[[Any, Any], int]

__all__ = [
    "exp", "log", "hat", "vee", "vee_RmRt", "left_jacobian", "right_jacobian",
    "left_jacobian_inverse", "right_jacobian_inverse", "jacob_dexpe_de", "jacob_dlogv_dv", "generators",
]


def _vec_to(fn: _Kernel, name: str, w: ArrayLike, shape: Tuple[int, ...]) -> NDArray[np.float64]:
    v = f64(w, (3,), "w")
    out = np.empty(shape)
    check(name, fn(ptr(v), ptr(out)))
    return out


def _mat_to(fn: _Kernel, name: str, m: ArrayLike, shape: Tuple[int, ...]) -> NDArray[np.float64]:
    a = f64(m, (3, 3), "rot")
    out = np.empty(shape)
    check(name, fn(ptr(a), ptr(out)))
    return out


def exp(w: ArrayLike) -> NDArray[np.float64]:
    """MRPT `Lie::SO<3>::exp`: e^[ω]× by Rodrigues (tutorial eq. 9.18)."""
    return _vec_to(lib.rigid_so3_exp, "rigid_so3_exp", w, (3, 3))


def log(rot: ArrayLike) -> NDArray[np.float64]:
    """MRPT `Lie::SO<3>::log`: ω of R, robust at θ → 0 and θ → π (tutorial eq. 9.19–9.20)."""
    return _mat_to(lib.rigid_so3_log, "rigid_so3_log", rot, (3,))


def hat(w: ArrayLike) -> NDArray[np.float64]:
    """MRPT `Lie::SO<3>::hat`: [ω]× (tutorial eq. 9.17)."""
    return _vec_to(lib.rigid_so3_hat, "rigid_so3_hat", w, (3, 3))


def vee(m: ArrayLike) -> NDArray[np.float64]:
    """MRPT `Lie::SO<3>::vee`: ω of a skew-symmetric [ω]×."""
    return _mat_to(lib.rigid_so3_vee, "rigid_so3_vee", m, (3,))


def vee_RmRt(m: ArrayLike) -> NDArray[np.float64]:
    """MRPT `Lie::SO<3>::vee_RmRt`: vee(M − Mᵀ) (twice `vee` of the skew part)."""
    return _mat_to(lib.rigid_so3_vee_rmrt, "rigid_so3_vee_rmrt", m, (3,))


def left_jacobian(w: ArrayLike) -> NDArray[np.float64]:
    """The left Jacobian J_l(ω) of SO(3) (tutorial §9.3)."""
    return _vec_to(lib.rigid_so3_left_jacobian, "rigid_so3_left_jacobian", w, (3, 3))


def right_jacobian(w: ArrayLike) -> NDArray[np.float64]:
    """The right Jacobian J_r(ω) = J_l(−ω)."""
    return _vec_to(lib.rigid_so3_right_jacobian, "rigid_so3_right_jacobian", w, (3, 3))


def left_jacobian_inverse(w: ArrayLike) -> NDArray[np.float64]:
    """J_l(ω)⁻¹, exact (not the small-angle series)."""
    return _vec_to(lib.rigid_so3_left_jacobian_inverse, "rigid_so3_left_jacobian_inverse", w, (3, 3))


def right_jacobian_inverse(w: ArrayLike) -> NDArray[np.float64]:
    """J_r(ω)⁻¹."""
    return _vec_to(lib.rigid_so3_right_jacobian_inverse, "rigid_so3_right_jacobian_inverse", w, (3, 3))


def jacob_dexpe_de(w: ArrayLike) -> NDArray[np.float64]:
    """MRPT `Lie::SO<3>::jacob_dexpe_de`: 9x3 ∂vec(e^[ω]×)/∂ω (tutorial eq. 10.3)."""
    return _vec_to(lib.rigid_so3_jacob_dexpe_de, "rigid_so3_jacob_dexpe_de", w, (9, 3))


def jacob_dlogv_dv(rot: ArrayLike) -> NDArray[np.float64]:
    """MRPT `Lie::SO<3>::jacob_dlogv_dv`: 3x9 ∂log(R)/∂vec(R) (tutorial eq. 10.11)."""
    return _mat_to(lib.rigid_so3_jacob_dlogv_dv, "rigid_so3_jacob_dlogv_dv", rot, (3, 9))


def generators() -> NDArray[np.float64]:
    """The three generators G₁..G₃ of so(3), a (3, 3, 3) array (tutorial eq. 9.17)."""
    out = np.empty((3, 3, 3))
    check("rigid_so3_generators", lib.rigid_so3_generators(ptr(out)))
    return out
