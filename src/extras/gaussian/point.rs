//! `Point3DGaussian` (MRPT `CPoint3DPDFGaussian`) and the propagation of pose
//! and point uncertainty through `p ⊕ l` and `g ⊖ p` (tutorial eq. 3.1–3.4,
//! 4.1–4.2; beyond MRPT, whose point PDFs take a fixed pose).

use super::{Pose3DGaussian, Pose3DQuatGaussian, sandwich};
use crate::{Mat3, Mat3x6, Mat3x7, Vec3};

/// A Gaussian 3D point.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Point3DGaussian {
    pub mean: Vec3,
    pub cov: Mat3,
}

impl Point3DGaussian {
    /// `p ⊕ l` for independent `p` and `l`: `C = J_p C_p J_pᵀ + R C_l Rᵀ`
    /// (eq. 3.1–3.3, J_p = eq. 3.2 at the pose's angles).
    pub fn compose_from(p: &Pose3DGaussian, l: &Point3DGaussian) -> Point3DGaussian {
        let (mut jl, mut jp) = (Mat3::zeros(), Mat3x6::zeros());
        let g = p.mean.compose_point(&l.mean, Some(&mut jl), Some(&mut jp), None, false);
        Point3DGaussian { mean: g, cov: sandwich(&jp, &p.cov) + sandwich(&jl, &l.cov) }
    }

    /// `g ⊖ p = Rᵀ(g − t)` for independent `g` and `p` (eq. 4.1–4.2).
    pub fn inverse_compose_from(g: &Point3DGaussian, p: &Pose3DGaussian) -> Point3DGaussian {
        let (mut jg, mut jp) = (Mat3::zeros(), Mat3x6::zeros());
        let l = p.mean.inverse_compose_point(&g.mean, Some(&mut jg), Some(&mut jp), None);
        Point3DGaussian { mean: l, cov: sandwich(&jp, &p.cov) + sandwich(&jg, &g.cov) }
    }

    /// `p ⊕ l` for a Gaussian quaternion pose: `C = J_p C_p J_pᵀ + R C_l Rᵀ`,
    /// J_p the 3x7 of `CPose3DQuat::composePoint` (eq. 3.8–3.9 with J_norm).
    /// `None` for a zero quaternion.
    pub fn compose_from_quat(p: &Pose3DQuatGaussian, l: &Point3DGaussian) -> Option<Point3DGaussian> {
        let (mut jl, mut jp) = (Mat3::zeros(), Mat3x7::zeros());
        let g = p.mean.compose_point(&l.mean, Some(&mut jl), Some(&mut jp))?;
        Some(Point3DGaussian { mean: g, cov: sandwich(&jp, &p.cov) + sandwich(&jl, &l.cov) })
    }

    /// `g ⊖ p` for a Gaussian quaternion pose (eq. 4.3–4.5 with J_norm).
    pub fn inverse_compose_from_quat(g: &Point3DGaussian, p: &Pose3DQuatGaussian) -> Option<Point3DGaussian> {
        let (mut jg, mut jp) = (Mat3::zeros(), Mat3x7::zeros());
        let l = p.mean.inverse_compose_point(&g.mean, Some(&mut jg), Some(&mut jp))?;
        Some(Point3DGaussian { mean: l, cov: sandwich(&jp, &p.cov) + sandwich(&jg, &g.cov) })
    }
}
