//! Gaussian poses and points (tutorial §2–6, the uncertainty parts; MRPT
//! `CPose3DPDFGaussian`, `CPose3DQuatPDFGaussian`, their `Inf` twins and
//! `CPoint3DPDFGaussian`). Linearized propagation `C' = J C Jᵀ` with the
//! Jacobians of each operation, and the scaled unscented transform for the
//! 6D ↔ 7D conversions.
#![forbid(unsafe_code)]

pub mod conversion;
pub mod point;
pub mod pose3d;
pub mod pose3d_quat;

pub use conversion::{Conversion, SutParameters, pose3d_to_quat, quat_to_pose3d};
pub use point::Point3DGaussian;
pub use pose3d::{Pose3DGaussian, Pose3DGaussianInf};
pub use pose3d_quat::{Pose3DQuatGaussian, Pose3DQuatGaussianInf};

use crate::tolerance::{COVARIANCE_TOLERANCE, SINGULAR_PIVOT_RATIO};
use nalgebra::SMatrix;

/// 6x6 matrix (covariance over `x y z yaw pitch roll`).
pub type Mat6 = SMatrix<f64, 6, 6>;
/// 7x7 matrix (covariance over `x y z qr qx qy qz`).
pub type Mat7 = SMatrix<f64, 7, 7>;
/// 12x12 joint covariance of two 6D poses.
pub type Mat12 = SMatrix<f64, 12, 12>;

/// Why a matrix was refused.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum CovarianceError {
    /// `|C − Cᵀ|` or a negative eigenvalue beyond the tolerance.
    NotSymmetricPsd,
    /// An inverse was needed and the matrix is singular.
    Singular,
}

/// `J C Jᵀ` (MRPT `multiply_HCHt`).
#[inline]
pub fn sandwich<const R: usize, const C: usize>(
    j: &SMatrix<f64, R, C>,
    c: &SMatrix<f64, C, C>,
) -> SMatrix<f64, R, R> {
    j * c * j.transpose()
}

/// A covariance: symmetric within `COVARIANCE_TOLERANCE · max Cᵢᵢ` and positive
/// semi-definite within the same tolerance (every eigenvalue ≥ −tol·max Cᵢᵢ,
/// checked as: `C + tol·max Cᵢᵢ·I` has positive LDLᵀ pivots). The zero matrix
/// passes.
pub fn check_covariance<const N: usize>(c: &SMatrix<f64, N, N>) -> Result<(), CovarianceError> {
    let scale = (0..N).fold(0.0f64, |m, i| m.max(c[(i, i)]));
    let tol = COVARIANCE_TOLERANCE * scale;
    for i in 0..N {
        if c[(i, i)] < -tol {
            return Err(CovarianceError::NotSymmetricPsd);
        }
        for j in 0..i {
            if (c[(i, j)] - c[(j, i)]).abs() > tol {
                return Err(CovarianceError::NotSymmetricPsd);
            }
        }
    }
    if scale == 0.0 {
        // All diagonal entries ≤ 0 and none below −0: PSD only if C = 0.
        return if c.iter().all(|v| *v == 0.0) { Ok(()) } else { Err(CovarianceError::NotSymmetricPsd) };
    }
    let mut shifted = c.symmetric_part();
    for i in 0..N {
        shifted[(i, i)] += tol;
    }
    if ldlt_pivots_positive(&shifted) { Ok(()) } else { Err(CovarianceError::NotSymmetricPsd) }
}

/// LDLᵀ without pivoting of a symmetric matrix; true if every pivot is > 0
/// (Sylvester: the matrix is positive definite).
fn ldlt_pivots_positive<const N: usize>(a: &SMatrix<f64, N, N>) -> bool {
    let mut l = SMatrix::<f64, N, N>::zeros();
    let mut d = [0.0f64; N];
    for j in 0..N {
        let mut dj = a[(j, j)];
        for k in 0..j {
            dj -= l[(j, k)] * l[(j, k)] * d[k];
        }
        // `!(dj > 0)` also catches NaN.
        if !(dj > 0.0) {
            return false;
        }
        d[j] = dj;
        for i in j + 1..N {
            let mut v = a[(i, j)];
            for k in 0..j {
                v -= l[(i, k)] * l[(j, k)] * d[k];
            }
            l[(i, j)] = v / dj;
        }
    }
    true
}

/// A lower-triangular `L` with `L Lᵀ = C` for a covariance that passed
/// [`check_covariance`]: Cholesky, with a column whose pivot is within the
/// tolerance of zero set to zero (the semi-definite case).
pub fn cholesky_psd<const N: usize>(c: &SMatrix<f64, N, N>) -> SMatrix<f64, N, N> {
    let scale = (0..N).fold(0.0f64, |m, i| m.max(c[(i, i)]));
    let tol = COVARIANCE_TOLERANCE * scale;
    let mut l = SMatrix::<f64, N, N>::zeros();
    for j in 0..N {
        let mut djj = c[(j, j)];
        for k in 0..j {
            djj -= l[(j, k)] * l[(j, k)];
        }
        if djj <= tol {
            continue;
        }
        let ljj = djj.sqrt();
        l[(j, j)] = ljj;
        for i in j + 1..N {
            let mut v = c[(i, j)];
            for k in 0..j {
                v -= l[(i, k)] * l[(j, k)];
            }
            l[(i, j)] = v / ljj;
        }
    }
    l
}

/// The inverse of a symmetric positive-definite matrix (covariance ↔
/// information), symmetrized; `Singular` if it is not positive definite.
/// A Cholesky pivot below `SINGULAR_PIVOT_RATIO · Cᵢᵢ` (twelve digits lost) makes
/// the matrix singular: a rank-deficient covariance rounds to tiny positive
/// pivots, whose inverse would be finite garbage.
pub fn spd_inverse<const N: usize>(c: &SMatrix<f64, N, N>) -> Result<SMatrix<f64, N, N>, CovarianceError> {
    let s = c.symmetric_part();
    let ch = nalgebra::Cholesky::new(s).ok_or(CovarianceError::Singular)?;
    let l = ch.l_dirty();
    if (0..N).any(|i| !(l[(i, i)] * l[(i, i)] > SINGULAR_PIVOT_RATIO * s[(i, i)])) {
        return Err(CovarianceError::Singular);
    }
    let inv = ch.inverse();
    if inv.iter().all(|v| v.is_finite()) { Ok(inv.symmetric_part()) } else { Err(CovarianceError::Singular) }
}

/// The Moore–Penrose pseudo-inverse of a symmetric PSD matrix: eigenvalues
/// below `COVARIANCE_TOLERANCE · λ_max` count as zero. For a 7D quaternion-pose
/// covariance of rank 6 (every one propagated with `J_norm`) it is the
/// information on the unit-quaternion tangent, with none along `q`.
pub fn psd_pseudo_inverse(c: &Mat7) -> Mat7 {
    let e = nalgebra::SymmetricEigen::new(c.symmetric_part());
    let top = e.eigenvalues.iter().fold(0.0f64, |m, v| m.max(*v));
    let inv = e.eigenvalues.map(|v| if v > COVARIANCE_TOLERANCE * top { 1.0 / v } else { 0.0 });
    let m = e.eigenvectors * Mat7::from_diagonal(&inv) * e.eigenvectors.transpose();
    m.symmetric_part()
}
