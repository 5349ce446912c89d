//! SO(3) basics used by the pose types (tutorial §8–9).
#![forbid(unsafe_code)]

use crate::{Mat3, Vec3};

/// Skew-symmetric matrix `[v]×` with `[v]× w = v × w` (tutorial eq. 9.7;
/// MRPT `mrpt::math::skew_symmetric3`).
#[inline]
pub fn hat(v: &Vec3) -> Mat3 {
    Mat3::new(0.0, -v.z, v.y, v.z, 0.0, -v.x, -v.y, v.x, 0.0)
}

/// Whether `m` is a proper rotation within [`crate::tolerance::ROTATION_TOLERANCE`]:
/// finite, `RᵀR ≈ I` entry-wise and `det R ≈ 1`.
#[inline]
pub fn is_rotation(m: &Mat3) -> bool {
    let tol = crate::tolerance::ROTATION_TOLERANCE;
    if !m.iter().all(|v| v.is_finite()) {
        return false;
    }
    let e = m.transpose() * m - Mat3::identity();
    e.iter().all(|v| v.abs() <= tol) && (m.determinant() - 1.0).abs() <= tol
}
