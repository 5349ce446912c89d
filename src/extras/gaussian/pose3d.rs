//! `Pose3DGaussian` (MRPT `CPose3DPDFGaussian`) and its information form
//! `Pose3DGaussianInf` (MRPT `CPose3DPDFGaussianInf`): a `Pose3D` mean and a
//! 6x6 matrix over `x y z yaw pitch roll`.

use super::conversion::pose3d_vector;
use super::{
    BlockJacobian, CovarianceError, Mat6, Mat12, cholesky_psd, composition_covariance, sandwich, spd_inverse,
    spd_quadratic_form,
};
use crate::quaternion::Quaternion;
use crate::so3::hat;
use crate::ypr::{euler_rate_inverse, euler_rate_matrix};
use crate::{Mat3, Mat4x3, Pose3D};
use nalgebra::{SMatrix, SVector};

/// A Gaussian 3D pose: mean and covariance over `x y z yaw pitch roll`.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Pose3DGaussian {
    pub mean: Pose3D,
    pub cov: Mat6,
}

/// A Gaussian 3D pose in information form: mean and `cov⁻¹`.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Pose3DGaussianInf {
    pub mean: Pose3D,
    pub info: Mat6,
}

/// `∂ypr/∂q` of `q/‖q‖` (3x4) at the composed quaternion.
#[inline]
fn composed_angle_jacobian(q: &Quaternion) -> crate::Mat3x4 {
    super::conversion::ypr_of_quaternion_jacobian(q).map(|(_, j)| j).unwrap_or_else(crate::Mat3x4::zeros)
}

/// The angle rows of the composition Jacobians through quaternions, as MRPT:
/// `∂ypr/∂q(q_x⊗q_u)·Q_R(q_u)·∂q_x/∂ypr` and `…·Q_L(q_x)·∂q_u/∂ypr`. Used where
/// the composed pitch is within the lock zone; its limit at the exact lock is
/// finite (errata 2.13).
fn angle_rows_by_quaternions(ax: &[f64; 3], au: &[f64; 3]) -> (Mat3, Mat3) {
    let (mut dqx, mut dqu) = (Mat4x3::zeros(), Mat4x3::zeros());
    let qx = Quaternion::from_ypr(ax[0], ax[1], ax[2], Some(&mut dqx));
    let qu = Quaternion::from_ypr(au[0], au[1], au[2], Some(&mut dqu));
    let (d_dqx, d_dqu) = Quaternion::hamilton_jacobians(&qx, &qu);
    let a = composed_angle_jacobian(&Quaternion::hamilton(&qx, &qu));
    (a * d_dqx * dqx, a * d_dqu * dqu)
}

/// MRPT `CPose3DPDF::jacobiansPoseComposition(x, u)`: the Jacobians of
/// `[t; ypr](x ⊕ u)` with respect to `[t; ypr]` of `x` and of `u` (tutorial
/// eq. 5.2–5.4): `df_dx = [I, −[R_x t_u]× E_x; 0, E_c⁻¹ E_x]`,
/// `df_du = [R_x, 0; 0, E_c⁻¹ R_x E_u]`, E the Euler-rate matrix
/// ([`crate::ypr::euler_rate_matrix`]) of `x`, `u` and `c = x ⊕ u`. Within the
/// lock zone of `c` the angle rows go through quaternions as MRPT's; at the
/// exact lock they are that route's finite limit.
#[inline(always)]
pub fn composition_jacobians(x: &Pose3D, u: &Pose3D) -> (BlockJacobian<3>, BlockJacobian<3>) {
    let ex = euler_rate_matrix(x.yaw_sin_cos(), &x.rot);
    let a = -hat(&(x.rot * u.t)) * ex;
    let (b, d) = match euler_rate_inverse(&(x.rot * u.rot)) {
        Some(ec_inv) => (ec_inv * ex, ec_inv * x.rot * euler_rate_matrix(u.yaw_sin_cos(), &u.rot)),
        None => angle_rows_by_quaternions(&x.yaw_pitch_roll(), &u.yaw_pitch_roll()),
    };
    (BlockJacobian { t: None, a: Some(a), b }, BlockJacobian { t: Some(x.rot), a: None, b: d })
}

/// The Jacobian of `[t; ypr](p⁻¹)` with respect to `[t; ypr](p)` (MRPT's
/// `inverse()` goes `0 ⊖ p` through 7D; same derivative): `[−Rᵀ, [t']× Rᵀ E;
/// 0, −E'⁻¹ Rᵀ E]`, `t' = −Rᵀt`, E' at the angles of Rᵀ (quaternion route in
/// its lock zone).
pub fn inverse_jacobian(p: &Pose3D) -> BlockJacobian<3> {
    let e = euler_rate_matrix(p.yaw_sin_cos(), &p.rot);
    let rt = p.rot.transpose();
    let t_inv = -(rt * p.t);
    let b = match euler_rate_inverse(&rt) {
        Some(ei) => -(ei * rt * e),
        None => {
            let a = p.yaw_pitch_roll();
            let mut dq = Mat4x3::zeros();
            let q = Quaternion::from_ypr(a[0], a[1], a[2], Some(&mut dq));
            let mut conj_dq = q.normalization_jacobian() * dq;
            for r in 1..4 {
                conj_dq.row_mut(r).neg_mut();
            }
            composed_angle_jacobian(&q.conj()) * conj_dq
        }
    };
    BlockJacobian { t: Some(-rt), a: Some(hat(&t_inv) * rt * e), b }
}

impl Pose3DGaussian {
    /// MRPT `operator+` / `+=` with a Gaussian: `x ⊕ u` for independent `x`, `u`,
    /// `C = J_x C_x J_xᵀ + J_u C_u J_uᵀ` (tutorial eq. 5.2). MRPT goes
    /// 6D → 7D → 6D; rigid composes in 6D with the same Jacobians.
    pub fn compose(&self, u: &Pose3DGaussian) -> Pose3DGaussian {
        let (jx, ju) = composition_jacobians(&self.mean, &u.mean);
        Pose3DGaussian { mean: self.mean.compose(&u.mean), cov: composition_covariance(&jx, &self.cov, &ju, &u.cov) }
    }

    /// MRPT `operator+=(const CPose3D&)`: `x ⊕ u` for a fixed `u`, `C = J_x C J_xᵀ`.
    pub fn compose_pose(&self, u: &Pose3D) -> Pose3DGaussian {
        let (jx, _) = composition_jacobians(&self.mean, u);
        Pose3DGaussian { mean: self.mean.compose(u), cov: jx.sandwich(&self.cov) }
    }

    /// MRPT `changeCoordinatesReference(base)`: `base ⊕ x`, `C = J_u C J_uᵀ`.
    pub fn change_coordinates_reference(&self, base: &Pose3D) -> Pose3DGaussian {
        let (_, ju) = composition_jacobians(base, &self.mean);
        Pose3DGaussian { mean: base.compose(&self.mean), cov: ju.sandwich(&self.cov) }
    }

    /// MRPT `inverse()` / unary `operator-`: `x⁻¹`, `C = J C Jᵀ` (eq. 6.5).
    pub fn inverse(&self) -> Pose3DGaussian {
        Pose3DGaussian { mean: self.mean.inverse(), cov: inverse_jacobian(&self.mean).sandwich(&self.cov) }
    }

    /// MRPT `operator-` / `-=`: `self ⊖ b = b⁻¹ ⊕ self`, independent.
    pub fn inverse_compose(&self, b: &Pose3DGaussian) -> Pose3DGaussian {
        b.inverse().compose(self)
    }

    /// `x ⊕ u` for two correlated poses from their joint 12x12 covariance over
    /// `[x; u]`: `C = [J_x J_u] Σ [J_x J_u]ᵀ` (beyond MRPT, which assumes
    /// independence).
    pub fn compose_correlated(x: &Pose3D, u: &Pose3D, joint: &Mat12) -> Pose3DGaussian {
        let (jx, ju) = composition_jacobians(x, u);
        let mut j = SMatrix::<f64, 6, 12>::zeros();
        j.fixed_view_mut::<6, 6>(0, 0).copy_from(&jx.to_matrix::<6>());
        j.fixed_view_mut::<6, 6>(0, 6).copy_from(&ju.to_matrix::<6>());
        Pose3DGaussian { mean: x.compose(u), cov: sandwich(&j, joint) }
    }

    /// MRPT `mahalanobisDistanceTo`: `√(Δᵀ (C₁ + C₂)⁻¹ Δ)`, Δ the raw difference
    /// of the 6-vectors (angles not wrapped, as MRPT). A dimension of zero
    /// variance counts only if Δ is non-zero there (then +∞).
    pub fn mahalanobis_distance_to(&self, other: &Pose3DGaussian) -> Result<f64, CovarianceError> {
        let mut c = self.cov + other.cov;
        let d = pose3d_vector(&other.mean) - pose3d_vector(&self.mean);
        for i in 0..6 {
            if c[(i, i)] == 0.0 {
                if d[i] != 0.0 {
                    return Ok(f64::INFINITY);
                }
                c[(i, i)] = 1.0;
            }
        }
        Ok(spd_quadratic_form(&c, &d)?.sqrt())
    }

    /// One sample from caller-supplied standard-normal draws `z` (MRPT
    /// `drawSingleSample`): `[t; ypr] = μ + L z`, `L Lᵀ = C`, angles wrapped.
    pub fn sample(&self, z: &[f64; 6]) -> Pose3D {
        self.sample_with(&cholesky_psd(&self.cov), z)
    }

    /// [`Self::sample`] with `L = cholesky_psd(cov)` given (MRPT
    /// `drawManySamples`: one factorization for every sample).
    pub fn sample_with(&self, l: &crate::gaussian::Mat6, z: &[f64; 6]) -> Pose3D {
        let v = pose3d_vector(&self.mean) + l * SVector::<f64, 6>::from(*z);
        Pose3D::from_xyz_ypr(v[0], v[1], v[2], v[3], v[4], v[5])
    }

    /// The density at `x` (MRPT `evaluatePDF`, a stub in MRPT 2.5.8): the
    /// normal density of the 6-vector `x − μ`, angle differences wrapped to
    /// [−π, π); `scaled`: the exponential alone (`evaluateNormalizedPDF`).
    pub fn evaluate_pdf(&self, x: &Pose3D, scaled: bool) -> Result<f64, CovarianceError> {
        let mut d = pose3d_vector(x) - pose3d_vector(&self.mean);
        for i in 3..6 {
            d[i] = crate::ypr::wrap_to_pi(d[i]);
        }
        crate::gaussian::normal_pdf(&self.cov, &d, scaled)
    }
}

impl Pose3DGaussianInf {
    /// The information form of `g` (`cov⁻¹`); `Singular` if `cov` is not
    /// positive definite (MRPT `copyFrom` inverts without checking).
    pub fn from_gaussian(g: &Pose3DGaussian) -> Result<Self, CovarianceError> {
        Ok(Pose3DGaussianInf { mean: g.mean, info: spd_inverse(&g.cov)? })
    }

    /// The covariance form (`info⁻¹`, MRPT `getCovarianceAndMean`).
    pub fn to_gaussian(&self) -> Result<Pose3DGaussian, CovarianceError> {
        Ok(Pose3DGaussian { mean: self.mean, cov: spd_inverse(&self.info)? })
    }

    /// `Λ' = J⁻ᵀ Λ J⁻¹` for a map with invertible Jacobian `J`.
    fn pull(info: &Mat6, j: &Mat6) -> Result<Mat6, CovarianceError> {
        let ji = j.try_inverse().ok_or(CovarianceError::Singular)?;
        let r = ji.transpose() * info * ji;
        if r.iter().all(|v| v.is_finite()) { Ok(r.symmetric_part()) } else { Err(CovarianceError::Singular) }
    }

    /// MRPT `operator+=(const CPose3D&)`, corrected: MRPT applies the covariance
    /// formula `J Λ Jᵀ` to the information matrix; the right one is `J⁻ᵀ Λ J⁻¹`.
    pub fn compose_pose(&self, u: &Pose3D) -> Result<Self, CovarianceError> {
        let (jx, _) = composition_jacobians(&self.mean, u);
        Ok(Pose3DGaussianInf { mean: self.mean.compose(u), info: Self::pull(&self.info, &jx.to_matrix())? })
    }

    /// MRPT `inverse()`, corrected: MRPT inverts a zero matrix and returns NaN;
    /// rigid gives `J⁻ᵀ Λ J⁻¹` with the inverse's Jacobian.
    pub fn inverse(&self) -> Result<Self, CovarianceError> {
        let j = inverse_jacobian(&self.mean);
        Ok(Pose3DGaussianInf { mean: self.mean.inverse(), info: Self::pull(&self.info, &j.to_matrix())? })
    }

    /// MRPT `changeCoordinatesReference(base)` (through the covariance form in
    /// MRPT; here `J_u⁻ᵀ Λ J_u⁻¹` directly).
    pub fn change_coordinates_reference(&self, base: &Pose3D) -> Result<Self, CovarianceError> {
        let (_, ju) = composition_jacobians(base, &self.mean);
        Ok(Pose3DGaussianInf { mean: base.compose(&self.mean), info: Self::pull(&self.info, &ju.to_matrix())? })
    }

    /// MRPT `operator+=(const CPose3DPDFGaussianInf&)`: through the covariance
    /// forms of both.
    pub fn compose(&self, u: &Pose3DGaussianInf) -> Result<Self, CovarianceError> {
        Self::from_gaussian(&self.to_gaussian()?.compose(&u.to_gaussian()?))
    }

    /// MRPT `operator-=`: `self ⊖ b` through the covariance forms.
    pub fn inverse_compose(&self, b: &Pose3DGaussianInf) -> Result<Self, CovarianceError> {
        Self::from_gaussian(&self.to_gaussian()?.inverse_compose(&b.to_gaussian()?))
    }
}
