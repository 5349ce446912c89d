//! The `#[repr(C)]` Gaussian types (MRPT `CPose3DPDFGaussian`,
//! `CPose3DQuatPDFGaussian`, their `Inf` twins, `CPoint3DPDFGaussian`) and their
//! one conversion each to the core. Matrices are row-major.

use super::guard::{FfiResult, finite, finite_out, input, pass, read, read_matrix_any, write, write_matrix};
use super::status::rigid_status::{self, *};
use super::types::{rigid_point3d, rigid_pose3d, rigid_pose3d_quat};
use crate::gaussian::{
    CovarianceError, Point3DGaussian, Pose3DGaussian, Pose3DGaussianInf, Pose3DQuatGaussian, Pose3DQuatGaussianInf,
    check_covariance, check_covariance_pair,
};
use crate::geometry::fixed;
use crate::{Pose3D, Pose3DQuat};
use nalgebra::SMatrix;
use std::ptr::{addr_of, addr_of_mut};

/// A Gaussian 3D pose (MRPT `CPose3DPDFGaussian`): `mean` and the row-major 6x6
/// covariance `cov` over `x y z yaw pitch roll` (m², m·rad, rad²).
///
/// \ingroup gaussian
#[repr(C)]
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct rigid_pose3d_pdf_gaussian {
    /// Mean pose.
    pub mean: rigid_pose3d,
    /// Covariance, row-major 6x6 over `x y z yaw pitch roll`.
    pub cov: [f64; 36],
}

/// A Gaussian 3D pose in information form (MRPT `CPose3DPDFGaussianInf`):
/// `mean` and the row-major 6x6 information matrix `cov_inv` (the inverse
/// covariance over `x y z yaw pitch roll`).
///
/// \ingroup gaussian
#[repr(C)]
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct rigid_pose3d_pdf_gaussian_inf {
    /// Mean pose.
    pub mean: rigid_pose3d,
    /// Information matrix, row-major 6x6 over `x y z yaw pitch roll`.
    pub cov_inv: [f64; 36],
}

/// A Gaussian quaternion pose (MRPT `CPose3DQuatPDFGaussian`): `mean` and the
/// row-major 7x7 covariance over `x y z qr qx qy qz`.
///
/// \ingroup gaussian
#[repr(C)]
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct rigid_pose3d_quat_pdf_gaussian {
    /// Mean pose.
    pub mean: rigid_pose3d_quat,
    /// Covariance, row-major 7x7 over `x y z qr qx qy qz`.
    pub cov: [f64; 49],
}

/// A Gaussian quaternion pose in information form (MRPT
/// `CPose3DQuatPDFGaussianInf`): `mean` and the row-major 7x7 `cov_inv`.
///
/// \ingroup gaussian
#[repr(C)]
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct rigid_pose3d_quat_pdf_gaussian_inf {
    /// Mean pose.
    pub mean: rigid_pose3d_quat,
    /// Information matrix, row-major 7x7 over `x y z qr qx qy qz`.
    pub cov_inv: [f64; 49],
}

/// A Gaussian 3D point (MRPT `CPoint3DPDFGaussian`): `mean` and the row-major
/// 3x3 covariance.
///
/// \ingroup gaussian
#[repr(C)]
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct rigid_point3d_pdf_gaussian {
    /// Mean point.
    pub mean: rigid_point3d,
    /// Covariance, row-major 3x3.
    pub cov: [f64; 9],
}

const _: () = {
    use std::mem::{align_of, size_of};
    assert!(size_of::<rigid_pose3d_pdf_gaussian>() == 416 && align_of::<rigid_pose3d_pdf_gaussian>() == 8);
    assert!(size_of::<rigid_pose3d_pdf_gaussian_inf>() == 416);
    assert!(size_of::<rigid_pose3d_quat_pdf_gaussian>() == 448 && align_of::<rigid_pose3d_quat_pdf_gaussian>() == 8);
    assert!(size_of::<rigid_pose3d_quat_pdf_gaussian_inf>() == 448);
    assert!(size_of::<rigid_point3d_pdf_gaussian>() == 96 && align_of::<rigid_point3d_pdf_gaussian>() == 8);
};

impl From<CovarianceError> for rigid_status {
    fn from(e: CovarianceError) -> Self {
        match e {
            CovarianceError::NotSymmetricPsd => RIGID_STATUS_NOT_SYMMETRIC_PSD,
            CovarianceError::Singular => RIGID_STATUS_SINGULAR,
        }
    }
}

/// A finite, symmetric PSD row-major N×N matrix.
#[inline(always)]
pub(crate) fn covariance_in<const N: usize>(rows: &[f64]) -> FfiResult<SMatrix<f64, N, N>> {
    finite(rows)?;
    let m = fixed::from_rows::<N, N>(rows);
    check_covariance(&m)?;
    Ok(m)
}

/// `m` row-major into `out`; a non-finite entry (overflow) is `NOT_REPRESENTABLE`.
#[inline(always)]
pub(crate) fn matrix_rows<const N: usize>(m: &SMatrix<f64, N, N>, out: &mut [f64]) -> FfiResult<()> {
    finite_out(m.as_slice())?;
    for r in 0..N {
        for c in 0..N {
            out[r * N + c] = m[(r, c)];
        }
    }
    Ok(())
}

#[inline(always)]
fn pose3d_out(p: &Pose3D) -> FfiResult<rigid_pose3d> {
    rigid_pose3d::checked_from_core(p)
}

#[inline(always)]
fn pose3d_quat_out(p: &Pose3DQuat) -> FfiResult<rigid_pose3d_quat> {
    let o = rigid_pose3d_quat::from_core(p);
    finite_out(&[o.x, o.y, o.z, o.qr, o.qx, o.qy, o.qz])?;
    Ok(o)
}

impl rigid_point3d_pdf_gaussian {
    pub fn to_core(&self) -> FfiResult<Point3DGaussian> {
        let m = self.mean;
        finite(&[m.x, m.y, m.z])?;
        Ok(Point3DGaussian { mean: m.to_vec(), cov: covariance_in::<3>(&self.cov)? })
    }
    pub fn from_core(g: &Point3DGaussian) -> FfiResult<Self> {
        let mean = rigid_point3d::from_vec(&g.mean);
        finite_out(&[mean.x, mean.y, mean.z])?;
        let mut o = rigid_point3d_pdf_gaussian { mean, cov: [0.0; 9] };
        matrix_rows::<3>(&g.cov, &mut o.cov)?;
        Ok(o)
    }
}

/// The mean (unconverted) and finite matrix of a Gaussian, read field by field.
#[inline(always)]
pub(crate) unsafe fn unchecked<T: HasMean, const N: usize>(
    p: *const T,
    matrix: impl FnOnce(*const T) -> *const f64,
) -> FfiResult<(T::Mean, SMatrix<f64, N, N>)> {
    if p.is_null() {
        return Err(RIGID_STATUS_NULL_ARGUMENT);
    }
    let mean = input!(read(T::mean_ptr(p))?);
    let m = input!(read_matrix_any::<N, N>(matrix(p))?);
    Ok((mean, m))
}

/// The status of a failed covariance check: NON_FINITE if a matrix has a NaN
/// or ∞ (the check fails on those too, so finiteness is only scanned here, on
/// the error path), else NOT_SYMMETRIC_PSD.
#[cold]
pub(crate) fn covariance_status<const N: usize>(e: CovarianceError, ms: &[&SMatrix<f64, N, N>]) -> rigid_status {
    if ms.iter().any(|m| finite(m.as_slice()).is_err()) { RIGID_STATUS_NON_FINITE } else { e.into() }
}

/// The `mean` field of the Gaussian types.
pub(crate) trait HasMean {
    type Mean: Copy;
    unsafe fn mean_ptr(p: *const Self) -> *const Self::Mean;
}

macro_rules! has_mean {
    ($ty:ty, $mean:ty) => {
        impl HasMean for $ty {
            type Mean = $mean;
            unsafe fn mean_ptr(p: *const Self) -> *const $mean {
                // SAFETY: `p` is not NULL (checked by the caller); `addr_of!` takes the field's address without a read.
                unsafe { addr_of!((*p).mean) }
            }
        }
    };
}
has_mean!(rigid_pose3d_pdf_gaussian, rigid_pose3d);
has_mean!(rigid_pose3d_pdf_gaussian_inf, rigid_pose3d);
has_mean!(rigid_pose3d_quat_pdf_gaussian, rigid_pose3d_quat);
has_mean!(rigid_pose3d_quat_pdf_gaussian_inf, rigid_pose3d_quat);

/// `read_*`: a Gaussian's mean and row-major matrix, field by field (no copy
/// of the whole struct), both checked. `write_*`: the reverse.
macro_rules! pdf_io {
    ($read:ident, $read_pair:ident, $write:ident, $ty:ty, $core:ident, $field:ident, $n:literal, $core_field:ident, $mean_out:ident) => {
        #[inline(always)]
        pub(crate) unsafe fn $read(p: *const $ty) -> FfiResult<$core> {
            // SAFETY: `p` is not NULL (checked by the caller); `addr_of!` takes the field's address without a read.
            let g = unsafe { unchecked::<$ty, $n>(p, |p| addr_of!((*p).$field).cast::<f64>())? };
            let mean = g.0.to_core()?;
            check_covariance(&g.1).map_err(|e| covariance_status(e, &[&g.1]))?;
            Ok($core { mean, $core_field: g.1 })
        }

        /// Two Gaussians, their matrices checked together ([`check_covariance_pair`]).
        #[inline(always)]
        pub(crate) unsafe fn $read_pair(p: *const $ty, q: *const $ty) -> FfiResult<($core, $core)> {
            // SAFETY: `p` is not NULL (checked by the caller); `addr_of!` takes the field's address without a read.
            let a = unsafe { unchecked::<$ty, $n>(p, |p| addr_of!((*p).$field).cast::<f64>())? };
            // SAFETY: `p` is not NULL (checked by the caller); `addr_of!` takes the field's address without a read.
            let b = unsafe { unchecked::<$ty, $n>(q, |p| addr_of!((*p).$field).cast::<f64>())? };
            let (ma, mb) = (a.0.to_core()?, b.0.to_core()?);
            check_covariance_pair(&a.1, &b.1).map_err(|e| covariance_status(e, &[&a.1, &b.1]))?;
            Ok(($core { mean: ma, $core_field: a.1 }, $core { mean: mb, $core_field: b.1 }))
        }

        /// Writes `g` (all checks first, so `out` is untouched on error and may
        /// alias an input that was read before).
        #[inline(always)]
        pub(crate) unsafe fn $write(out: *mut $ty, g: &$core) -> FfiResult<()> {
            let mean = $mean_out(&g.mean)?;
            finite_out(g.$core_field.as_slice())?;
            pass!({
                write(addr_of_mut!((*out).mean), mean);
                write_matrix(addr_of_mut!((*out).$field).cast::<f64>(), &g.$core_field);
            });
            Ok(())
        }
    };
}

pdf_io!(read_pdf6, read_pdf6_pair, write_pdf6, rigid_pose3d_pdf_gaussian, Pose3DGaussian, cov, 6, cov, pose3d_out);
pdf_io!(
    read_pdf6_inf,
    read_pdf6_inf_pair,
    write_pdf6_inf,
    rigid_pose3d_pdf_gaussian_inf,
    Pose3DGaussianInf,
    cov_inv,
    6,
    info,
    pose3d_out
);
pdf_io!(
    read_pdf7,
    read_pdf7_pair,
    write_pdf7,
    rigid_pose3d_quat_pdf_gaussian,
    Pose3DQuatGaussian,
    cov,
    7,
    cov,
    pose3d_quat_out
);
pdf_io!(
    read_pdf7_inf,
    read_pdf7_inf_pair,
    write_pdf7_inf,
    rigid_pose3d_quat_pdf_gaussian_inf,
    Pose3DQuatGaussianInf,
    cov_inv,
    7,
    info,
    pose3d_quat_out
);
