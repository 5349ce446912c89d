//! The `#[repr(C)]` Gaussian types (MRPT `CPose3DPDFGaussian`,
//! `CPose3DQuatPDFGaussian`, their `Inf` twins, `CPoint3DPDFGaussian`) and their
//! one conversion each to the core. Matrices are row-major.

use super::guard::{FfiResult, finite};
use super::status::rigid_status::{self, *};
use super::types::{rigid_point3d, rigid_pose3d, rigid_pose3d_quat};
use crate::gaussian::{
    CovarianceError, Point3DGaussian, Pose3DGaussian, Pose3DGaussianInf, Pose3DQuatGaussian,
    Pose3DQuatGaussianInf, check_covariance,
};
use crate::{Pose3D, Pose3DQuat};
use nalgebra::SMatrix;

/// A Gaussian 3D pose (MRPT `CPose3DPDFGaussian`): `mean` and the row-major 6x6
/// covariance `cov` over `x y z yaw pitch roll` (m², m·rad, rad²).
#[repr(C)]
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct rigid_pose3d_pdf_gaussian {
    pub mean: rigid_pose3d,
    pub cov: [f64; 36],
}

/// A Gaussian 3D pose in information form (MRPT `CPose3DPDFGaussianInf`):
/// `mean` and the row-major 6x6 information matrix `cov_inv` (the inverse
/// covariance over `x y z yaw pitch roll`).
#[repr(C)]
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct rigid_pose3d_pdf_gaussian_inf {
    pub mean: rigid_pose3d,
    pub cov_inv: [f64; 36],
}

/// A Gaussian quaternion pose (MRPT `CPose3DQuatPDFGaussian`): `mean` and the
/// row-major 7x7 covariance over `x y z qr qx qy qz`.
#[repr(C)]
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct rigid_pose3d_quat_pdf_gaussian {
    pub mean: rigid_pose3d_quat,
    pub cov: [f64; 49],
}

/// A Gaussian quaternion pose in information form (MRPT
/// `CPose3DQuatPDFGaussianInf`): `mean` and the row-major 7x7 `cov_inv`.
#[repr(C)]
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct rigid_pose3d_quat_pdf_gaussian_inf {
    pub mean: rigid_pose3d_quat,
    pub cov_inv: [f64; 49],
}

/// A Gaussian 3D point (MRPT `CPoint3DPDFGaussian`): `mean` and the row-major
/// 3x3 covariance.
#[repr(C)]
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct rigid_point3d_pdf_gaussian {
    pub mean: rigid_point3d,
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
    let m = SMatrix::<f64, N, N>::from_row_slice(rows);
    check_covariance(&m)?;
    Ok(m)
}

/// `m` row-major into `out`; a non-finite entry (overflow) is `INVALID_ARGUMENT`.
#[inline(always)]
pub(crate) fn matrix_rows<const N: usize>(m: &SMatrix<f64, N, N>, out: &mut [f64]) -> FfiResult<()> {
    finite(m.as_slice()).map_err(|_| RIGID_STATUS_INVALID_ARGUMENT)?;
    for r in 0..N {
        for c in 0..N {
            out[r * N + c] = m[(r, c)];
        }
    }
    Ok(())
}

#[inline(always)]
fn pose3d_out(p: &Pose3D) -> FfiResult<rigid_pose3d> {
    let o = rigid_pose3d::from_core(p);
    finite(&[o.x, o.y, o.z]).map_err(|_| RIGID_STATUS_INVALID_ARGUMENT)?;
    Ok(o)
}

#[inline(always)]
fn pose3d_quat_out(p: &Pose3DQuat) -> FfiResult<rigid_pose3d_quat> {
    let o = rigid_pose3d_quat::from_core(p);
    finite(&[o.x, o.y, o.z, o.qr, o.qx, o.qy, o.qz]).map_err(|_| RIGID_STATUS_INVALID_ARGUMENT)?;
    Ok(o)
}

impl rigid_pose3d_pdf_gaussian {
    pub fn to_core(&self) -> FfiResult<Pose3DGaussian> {
        Ok(Pose3DGaussian { mean: self.mean.to_core()?, cov: covariance_in::<6>(&self.cov)? })
    }
    pub fn from_core(g: &Pose3DGaussian) -> FfiResult<Self> {
        let mut o = rigid_pose3d_pdf_gaussian { mean: pose3d_out(&g.mean)?, cov: [0.0; 36] };
        matrix_rows::<6>(&g.cov, &mut o.cov)?;
        Ok(o)
    }
}

impl rigid_pose3d_pdf_gaussian_inf {
    pub fn to_core(&self) -> FfiResult<Pose3DGaussianInf> {
        Ok(Pose3DGaussianInf { mean: self.mean.to_core()?, info: covariance_in::<6>(&self.cov_inv)? })
    }
    pub fn from_core(g: &Pose3DGaussianInf) -> FfiResult<Self> {
        let mut o = rigid_pose3d_pdf_gaussian_inf { mean: pose3d_out(&g.mean)?, cov_inv: [0.0; 36] };
        matrix_rows::<6>(&g.info, &mut o.cov_inv)?;
        Ok(o)
    }
}

impl rigid_pose3d_quat_pdf_gaussian {
    pub fn to_core(&self) -> FfiResult<Pose3DQuatGaussian> {
        Ok(Pose3DQuatGaussian { mean: self.mean.to_core()?, cov: covariance_in::<7>(&self.cov)? })
    }
    pub fn from_core(g: &Pose3DQuatGaussian) -> FfiResult<Self> {
        let mut o = rigid_pose3d_quat_pdf_gaussian { mean: pose3d_quat_out(&g.mean)?, cov: [0.0; 49] };
        matrix_rows::<7>(&g.cov, &mut o.cov)?;
        Ok(o)
    }
}

impl rigid_pose3d_quat_pdf_gaussian_inf {
    pub fn to_core(&self) -> FfiResult<Pose3DQuatGaussianInf> {
        Ok(Pose3DQuatGaussianInf { mean: self.mean.to_core()?, info: covariance_in::<7>(&self.cov_inv)? })
    }
    pub fn from_core(g: &Pose3DQuatGaussianInf) -> FfiResult<Self> {
        let mut o = rigid_pose3d_quat_pdf_gaussian_inf { mean: pose3d_quat_out(&g.mean)?, cov_inv: [0.0; 49] };
        matrix_rows::<7>(&g.info, &mut o.cov_inv)?;
        Ok(o)
    }
}

impl rigid_point3d_pdf_gaussian {
    pub fn to_core(&self) -> FfiResult<Point3DGaussian> {
        let m = self.mean;
        finite(&[m.x, m.y, m.z])?;
        Ok(Point3DGaussian { mean: m.to_vec(), cov: covariance_in::<3>(&self.cov)? })
    }
    pub fn from_core(g: &Point3DGaussian) -> FfiResult<Self> {
        let mean = rigid_point3d::from_vec(&g.mean);
        finite(&[mean.x, mean.y, mean.z]).map_err(|_| RIGID_STATUS_INVALID_ARGUMENT)?;
        let mut o = rigid_point3d_pdf_gaussian { mean, cov: [0.0; 9] };
        matrix_rows::<3>(&g.cov, &mut o.cov)?;
        Ok(o)
    }
}

