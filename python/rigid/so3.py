"""SO(3): the exponential map, its logarithm and Jacobians (tutorial §9.3, §10.3).

Rotation vectors ω are length-3 arrays, rotations 3x3 matrices.
"""
import numpy as np

from ._ffi import lib
from ._util import check, f64, ptr

__all__ = [
    "exp", "log", "hat", "vee", "vee_RmRt", "left_jacobian", "right_jacobian",
    "left_jacobian_inverse", "right_jacobian_inverse", "jacob_dexpe_de", "jacob_dlogv_dv", "generators",
]


def _vec_to(fn, name, w, shape):
    v = f64(w, (3,), "w")
    out = np.empty(shape)
    check(name, fn(ptr(v), ptr(out)))
    return out


def _mat_to(fn, name, m, shape):
    a = f64(m, (3, 3), "rot")
    out = np.empty(shape)
    check(name, fn(ptr(a), ptr(out)))
    return out


def exp(w) -> np.ndarray:
    """MRPT `Lie::SO<3>::exp`: e^[ω]× by Rodrigues (tutorial eq. 9.18)."""
    return _vec_to(lib.rigid_so3_exp, "rigid_so3_exp", w, (3, 3))


def log(rot) -> np.ndarray:
    """MRPT `Lie::SO<3>::log`: ω of R, robust at θ → 0 and θ → π (tutorial eq. 9.19–9.20)."""
    return _mat_to(lib.rigid_so3_log, "rigid_so3_log", rot, (3,))


def hat(w) -> np.ndarray:
    """MRPT `Lie::SO<3>::hat`: [ω]× (tutorial eq. 9.17)."""
    return _vec_to(lib.rigid_so3_hat, "rigid_so3_hat", w, (3, 3))


def vee(m) -> np.ndarray:
    """MRPT `Lie::SO<3>::vee`: ω of a skew-symmetric [ω]×."""
    return _mat_to(lib.rigid_so3_vee, "rigid_so3_vee", m, (3,))


def vee_RmRt(m) -> np.ndarray:
    """MRPT `Lie::SO<3>::vee_RmRt`: vee(M − Mᵀ) (twice `vee` of the skew part)."""
    return _mat_to(lib.rigid_so3_vee_rmrt, "rigid_so3_vee_rmrt", m, (3,))


def left_jacobian(w) -> np.ndarray:
    """The left Jacobian J_l(ω) of SO(3) (tutorial §9.3)."""
    return _vec_to(lib.rigid_so3_left_jacobian, "rigid_so3_left_jacobian", w, (3, 3))


def right_jacobian(w) -> np.ndarray:
    """The right Jacobian J_r(ω) = J_l(−ω)."""
    return _vec_to(lib.rigid_so3_right_jacobian, "rigid_so3_right_jacobian", w, (3, 3))


def left_jacobian_inverse(w) -> np.ndarray:
    """J_l(ω)⁻¹, exact (not the small-angle series)."""
    return _vec_to(lib.rigid_so3_left_jacobian_inverse, "rigid_so3_left_jacobian_inverse", w, (3, 3))


def right_jacobian_inverse(w) -> np.ndarray:
    """J_r(ω)⁻¹."""
    return _vec_to(lib.rigid_so3_right_jacobian_inverse, "rigid_so3_right_jacobian_inverse", w, (3, 3))


def jacob_dexpe_de(w) -> np.ndarray:
    """MRPT `Lie::SO<3>::jacob_dexpe_de`: 9x3 ∂vec(e^[ω]×)/∂ω (tutorial eq. 10.3)."""
    return _vec_to(lib.rigid_so3_jacob_dexpe_de, "rigid_so3_jacob_dexpe_de", w, (9, 3))


def jacob_dlogv_dv(rot) -> np.ndarray:
    """MRPT `Lie::SO<3>::jacob_dlogv_dv`: 3x9 ∂log(R)/∂vec(R) (tutorial eq. 10.11)."""
    return _mat_to(lib.rigid_so3_jacob_dlogv_dv, "rigid_so3_jacob_dlogv_dv", rot, (3, 9))


def generators() -> np.ndarray:
    """The three generators G₁..G₃ of so(3), a (3, 3, 3) array (tutorial eq. 9.17)."""
    out = np.empty((3, 3, 3))
    check("rigid_so3_generators", lib.rigid_so3_generators(ptr(out)))
    return out
