//! `Pose3DQuatGaussian` (MRPT `CPose3DQuatPDFGaussian`): a `Pose3DQuat` mean and
//! a 7x7 covariance over `x y z qr qx qy qz`.

use super::conversion::pose3d_quat_vector;
use super::{
    BlockJacobian, CovarianceError, Mat7, cholesky_psd, composition_covariance, quat_pose_pseudo_inverse,
    spd_quadratic_form,
};
use crate::{Pose3DQuat, Quaternion, Vec3};
use nalgebra::{SVector, Vector4};

/// A Gaussian quaternion pose.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Pose3DQuatGaussian {
    pub mean: Pose3DQuat,
    pub cov: Mat7,
}

/// MRPT `CPose3DQuatPDF::jacobiansPoseComposition(x, u)`: `x ⊕ u` and the 7x7
/// Jacobians of it with respect to `x` and `u` (tutorial eq. 5.8–5.10):
/// `df_dx = [I₃, ∂(R(q_x)t_u)/∂q_x; 0, s·J_norm(q_x⊗q_u)·Q_R(q_u)]`,
/// `df_du = [R(q_x), 0; 0, s·J_norm(q_x⊗q_u)·Q_L(q_x)]`, where `s = −1` when the
/// product's `qr < 0` is flipped to make the output's `qr ≥ 0` (MRPT omits `s`).
/// `None` if a quaternion is zero.
#[inline(always)]
pub fn composition_jacobians(
    x: &Pose3DQuat,
    u: &Pose3DQuat,
) -> Option<(BlockJacobian<4>, BlockJacobian<4>, Pose3DQuat)> {
    let raw = Quaternion::hamilton(&x.q, &u.q);
    let n2 = raw.norm_sqr();
    let n = n2.sqrt();
    if !(n > 0.0 && n.is_finite()) {
        return None;
    }
    let s = if raw.r < 0.0 { -1.0 } else { 1.0 };
    let rt = x.q.rotate_point(&u.t);
    // As `Pose3DQuat::compose` (`normalize`, `Quaternion::inv_norm`), bit for
    // bit, with the unit band as a select on the n at hand (no branch).
    let e = 1.0 - n2;
    let newton = 1.0 + e * (0.5 + 0.375 * e);
    let k = if e.abs() < crate::tolerance::NEWTON_UNIT_BAND { newton } else { 1.0 / n };
    let out = Pose3DQuat { t: rt + x.t, q: raw.normalized_by(k) };
    let (d_dqx, d_dqu) = Quaternion::hamilton_jacobians(&x.q, &u.q);
    // J_norm(q)·Q_R(q_u) = (‖q‖² Q_R − ‖q_u‖² q q_xᵀ)/‖q‖³ since Q_R(q_u)ᵀ q = ‖q_u‖² q_x
    // (and the same for Q_L with the roles swapped): no 4x4 product.
    let k = s / (n2 * n);
    let q = Vector4::from(raw.to_array());
    let b_x = (d_dqx * n2 - q * Vector4::from(x.q.to_array()).transpose() * u.q.norm_sqr()) * k;
    let b_u = (d_dqu * n2 - q * Vector4::from(u.q.to_array()).transpose() * x.q.norm_sqr()) * k;
    let df_dx = BlockJacobian { t: None, a: Some(x.q.rotate_point_jacobian_at(&u.t, &rt)?), b: b_x };
    let df_du = BlockJacobian { t: Some(x.q.rotation_matrix()), a: None, b: b_u };
    Some((df_dx, df_du, out))
}

/// MRPT `CPose3DQuatPDFGaussian::inverseJacobian`: the Jacobian of
/// `p⁻¹ = (−R(q)ᵀt, q*)`: `[−R(q)ᵀ, ∂(R(q)ᵀ(0 − t))/∂q; 0, diag(1,−1,−1,−1)·J_norm(q)]`.
pub fn inverse_jacobian(p: &Pose3DQuat) -> Option<BlockJacobian<4>> {
    let mut jq = p.q.normalization_jacobian();
    for r in 1..4 {
        jq.row_mut(r).neg_mut();
    }
    let a = p.q.inverse_rotate_point_jacobian(&(-p.t))?;
    Some(BlockJacobian { t: Some(-p.q.rotation_matrix().transpose()), a: Some(a), b: jq })
}

impl Pose3DQuatGaussian {
    /// MRPT `operator+` / `+=`: `x ⊕ u`, independent, `C = J_x C_x J_xᵀ + J_u C_u J_uᵀ`.
    pub fn compose(&self, u: &Pose3DQuatGaussian) -> Option<Pose3DQuatGaussian> {
        let (jx, ju, mean) = composition_jacobians(&self.mean, &u.mean)?;
        Some(Pose3DQuatGaussian { mean, cov: composition_covariance(&jx, &self.cov, &ju, &u.cov) })
    }

    /// MRPT `operator+=(const CPose3DQuat&)`: `x ⊕ u` for a fixed `u`.
    pub fn compose_pose(&self, u: &Pose3DQuat) -> Option<Pose3DQuatGaussian> {
        let (jx, _, mean) = composition_jacobians(&self.mean, u)?;
        Some(Pose3DQuatGaussian { mean, cov: jx.sandwich(&self.cov) })
    }

    /// MRPT `changeCoordinatesReference(base)`: `base ⊕ x`, `C = J_u C J_uᵀ`.
    pub fn change_coordinates_reference(&self, base: &Pose3DQuat) -> Option<Pose3DQuatGaussian> {
        let (_, ju, mean) = composition_jacobians(base, &self.mean)?;
        Some(Pose3DQuatGaussian { mean, cov: ju.sandwich(&self.cov) })
    }

    /// MRPT `inverse()` / unary `operator-`: `(−R(q)ᵀt, q*)`, the sign of qr kept.
    pub fn inverse(&self) -> Option<Pose3DQuatGaussian> {
        Some(Pose3DQuatGaussian { mean: self.mean.inverse(), cov: inverse_jacobian(&self.mean)?.sandwich(&self.cov) })
    }

    /// MRPT `operator-` / `-=`: `self ⊖ b = b⁻¹ ⊕ self`, independent.
    pub fn inverse_compose(&self, b: &Pose3DQuatGaussian) -> Option<Pose3DQuatGaussian> {
        b.inverse()?.compose(self)
    }

    /// MRPT `inverseCompositionCrossCorrelation(pose_to)`: the displacement
    /// `d = self⁻¹ ⊕ pose_to` when `pose_to = self ⊕ d` is correlated with `self`
    /// through that composition (MRPT PR #1243): the independent `⊖` plus the
    /// cross terms `H₂ (H₁ᵢ C) J_invᵀ H₁ᵀ` and their transpose.
    pub fn inverse_composition_cross_correlation(&self, pose_to: &Pose3DQuatGaussian) -> Option<Pose3DQuatGaussian> {
        let inv = self.inverse()?;
        let jinv = inverse_jacobian(&self.mean)?.to_matrix::<7>();
        // MRPT right-multiplies each quaternion block by J_norm of the input.
        let (mut hc1, mut hc2, _) = composition_jacobians(&inv.mean, &pose_to.mean)?;
        hc1.b *= inv.mean.q.normalization_jacobian();
        hc2.b *= pose_to.mean.q.normalization_jacobian();
        let mut d = inv.compose(pose_to)?;
        let mut hc1i = composition_jacobians(&self.mean, &d.mean)?.0;
        hc1i.b *= self.mean.q.normalization_jacobian();
        let (hc1, hc2, hc1i) = (hc1.to_matrix::<7>(), hc2.to_matrix::<7>(), hc1i.to_matrix::<7>());
        let cross = hc2 * (hc1i * self.cov) * jinv.transpose() * hc1.transpose();
        d.cov += cross + cross.transpose();
        Some(d)
    }

    /// MRPT `mahalanobisDistanceTo`: `√(Δᵀ (C₁ + C₂)⁻¹ Δ)` over the raw
    /// 7-vectors. A 7x7 converted from 6D has rank ≤ 6: then `Singular` (MRPT
    /// inverts it anyway and returns a meaningless number).
    pub fn mahalanobis_distance_to(&self, other: &Pose3DQuatGaussian) -> Result<f64, CovarianceError> {
        let d = pose3d_quat_vector(&self.mean) - pose3d_quat_vector(&other.mean);
        Ok(spd_quadratic_form(&(self.cov + other.cov), &d)?.sqrt())
    }

    /// One sample from caller-supplied standard-normal draws (MRPT
    /// `drawSingleSample`): the 7-vector `μ + L z`, `L Lᵀ = C`; its quaternion
    /// is not renormalized (as MRPT), rigid reads it as the rotation of `q/‖q‖`.
    pub fn sample(&self, z: &[f64; 7]) -> Pose3DQuat {
        self.sample_with(&cholesky_psd(&self.cov), z)
    }

    /// [`Self::sample`] with `L = cholesky_psd(cov)` given (`drawManySamples`).
    pub fn sample_with(&self, l: &Mat7, z: &[f64; 7]) -> Pose3DQuat {
        let v = pose3d_quat_vector(&self.mean) + l * SVector::<f64, 7>::from(*z);
        Pose3DQuat { t: Vec3::new(v[0], v[1], v[2]), q: Quaternion::new(v[3], v[4], v[5], v[6]) }
    }

    /// MRPT `evaluatePDF` / `evaluateNormalizedPDF` (`scaled`): the normal
    /// density of the raw 7-vector `x − μ`. `Singular` for a rank-deficient
    /// covariance (every one converted from 6D), where MRPT returns garbage.
    pub fn evaluate_pdf(&self, x: &Pose3DQuat, scaled: bool) -> Result<f64, CovarianceError> {
        // Rank-deficient within the covariance tolerance (a converted 7x7 has
        // rank 6 up to rounding, which a Cholesky pivot test can miss): the
        // eigenvalues decide, unless the trace bound already rules it out.
        // One Cholesky factor serves the bound and the density.
        let tol = crate::tolerance::COVARIANCE_TOLERANCE;
        let s = self.cov.symmetric_part();
        let factor = super::cholesky_spd(&s);
        if !factor.as_ref().is_ok_and(|l| super::factor_ratio_above(l, &s, 2.0 * tol)) {
            let e = nalgebra::SymmetricEigen::new(s).eigenvalues;
            let (lo, hi) = e.iter().fold((f64::INFINITY, 0.0f64), |(a, b), v| (a.min(*v), b.max(*v)));
            if lo <= tol * hi {
                return Err(CovarianceError::Singular);
            }
        }
        let d = pose3d_quat_vector(x) - pose3d_quat_vector(&self.mean);
        super::normal_pdf_of_factor(&factor?, &d, scaled)
    }
}

/// A Gaussian quaternion pose in information form (MRPT
/// `CPose3DQuatPDFGaussianInf`). Conversions use the pseudo-inverse: a 7x7
/// covariance propagated with `J_norm` has rank 6, and MRPT's plain inverse of
/// it gives NaN or entries of 1e19 (docs/deviations.md).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Pose3DQuatGaussianInf {
    pub mean: Pose3DQuat,
    pub info: Mat7,
}

impl Pose3DQuatGaussianInf {
    /// MRPT `copyFrom(const CPose3DQuatPDF&)`: `info = cov⁺`.
    pub fn from_gaussian(g: &Pose3DQuatGaussian) -> Self {
        Pose3DQuatGaussianInf { mean: g.mean, info: quat_pose_pseudo_inverse(&g.cov, &g.mean.q) }
    }

    /// MRPT `getCovarianceAndMean`: `cov = info⁺`.
    pub fn to_gaussian(&self) -> Pose3DQuatGaussian {
        Pose3DQuatGaussian { mean: self.mean, cov: quat_pose_pseudo_inverse(&self.info, &self.mean.q) }
    }

    fn through(&self, op: impl FnOnce(&Pose3DQuatGaussian) -> Option<Pose3DQuatGaussian>) -> Option<Self> {
        Some(Self::from_gaussian(&op(&self.to_gaussian())?))
    }

    /// MRPT `operator+=(const CPose3DQuatPDFGaussianInf&)`, through covariances.
    pub fn compose(&self, u: &Pose3DQuatGaussianInf) -> Option<Self> {
        self.through(|g| g.compose(&u.to_gaussian()))
    }

    /// MRPT `operator+=(const CPose3DQuat&)`.
    pub fn compose_pose(&self, u: &Pose3DQuat) -> Option<Self> {
        self.through(|g| g.compose_pose(u))
    }

    /// MRPT `operator-=`: `self ⊖ b`.
    pub fn inverse_compose(&self, b: &Pose3DQuatGaussianInf) -> Option<Self> {
        self.through(|g| g.inverse_compose(&b.to_gaussian()))
    }

    /// MRPT `inverse()`, with the `J_norm` factor MRPT's Inf version omits.
    pub fn inverse(&self) -> Option<Self> {
        self.through(|g| g.inverse())
    }

    /// MRPT `changeCoordinatesReference(base)`.
    pub fn change_coordinates_reference(&self, base: &Pose3DQuat) -> Option<Self> {
        self.through(|g| g.change_coordinates_reference(base))
    }
}
