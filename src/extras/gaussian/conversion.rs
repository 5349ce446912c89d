//! 6D ↔ 7D Gaussian conversions, linearized or by the scaled unscented
//! transform (MRPT `CPose3DQuatPDFGaussian::copyFrom(CPose3DPDFGaussian)` and
//! `CPose3DPDFGaussian::copyFrom(CPose3DQuatPDFGaussian)`; MRPT picks the method
//! by a global flag, rigid per call).

use super::{Pose3DGaussian, Pose3DQuatGaussian, cholesky_psd, diag_sandwich};
use crate::geometry::fixed;
use crate::ypr::wrap_to_pi;
use crate::{Pose3D, Pose3DQuat, Quaternion, Vec3};
use nalgebra::{SMatrix, SVector};

/// Parameters of the scaled unscented transform (MRPT
/// `transform_gaussian_unscented`; defaults α = 1e-3, κ = 0, β = 2 as MRPT).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct SutParameters {
    pub alpha: f64,
    pub kappa: f64,
    pub beta: f64,
}

impl Default for SutParameters {
    fn default() -> Self {
        SutParameters { alpha: 1e-3, kappa: 0.0, beta: 2.0 }
    }
}

/// How a conversion propagates the covariance.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Conversion {
    /// First order: `C' = J C Jᵀ` at the mean.
    Linear,
    /// Scaled unscented transform over the 2N+1 sigma points `μ ± √(N+λ)·Lᵢ`,
    /// `L Lᵀ = C` (Cholesky, MRPT's choice of square root).
    Unscented(SutParameters),
}

/// The scaled unscented transform of `N(mean, cov)` through `f`. Output
/// components flagged in `wrap` are angles: their mean is taken relative to the
/// central sigma point and wrapped, their deviations wrapped to (−π, π].
pub(crate) fn unscented<const N: usize, const M: usize>(
    mean: &SVector<f64, N>,
    cov: &SMatrix<f64, N, N>,
    p: &SutParameters,
    wrap: [bool; M],
    mut f: impl FnMut(&SVector<f64, N>) -> SVector<f64, M>,
) -> (SVector<f64, M>, SMatrix<f64, M, M>) {
    let n = N as f64;
    let lambda = p.alpha * p.alpha * (n + p.kappa) - n;
    let c = n + lambda;
    let wi = 0.5 / c;
    let w0_mean = lambda / c;
    let w0_cov = w0_mean + (1.0 - p.alpha * p.alpha + p.beta);
    let l = cholesky_psd(cov) * c.sqrt();
    let y0 = f(mean);
    let mut ys = [[SVector::<f64, M>::zeros(); 2]; N];
    for (i, pair) in ys.iter_mut().enumerate() {
        let d = fixed::column(&l, i);
        pair[0] = f(&(mean - d));
        pair[1] = f(&(mean + d));
    }
    let dev = |y: &SVector<f64, M>, m: &SVector<f64, M>| {
        let mut d = y - m;
        for k in 0..M {
            if wrap[k] {
                d[k] = wrap_to_pi(d[k]);
            }
        }
        d
    };
    // Mean relative to y0 (exact for the linear components, wrap-safe for angles).
    let mut acc = SVector::<f64, M>::zeros();
    for pair in &ys {
        acc += (dev(&pair[0], &y0) + dev(&pair[1], &y0)) * wi;
    }
    let mut ym = y0 + acc;
    for k in 0..M {
        if wrap[k] {
            ym[k] = wrap_to_pi(ym[k]);
        }
    }
    let d0 = dev(&y0, &ym);
    let mut yc = d0 * d0.transpose() * w0_cov;
    for pair in &ys {
        for y in pair {
            let d = dev(y, &ym);
            yc += d * d.transpose() * wi;
        }
    }
    (ym, yc.symmetric_part())
}

/// `[x y z yaw pitch roll]` of a pose (its cached or derived angles).
#[inline]
pub(crate) fn pose3d_vector(p: &Pose3D) -> SVector<f64, 6> {
    let a = p.yaw_pitch_roll();
    SVector::<f64, 6>::from([p.t.x, p.t.y, p.t.z, a[0], a[1], a[2]])
}

/// `[x y z qr qx qy qz]` of a quaternion pose.
#[inline]
pub(crate) fn pose3d_quat_vector(p: &Pose3DQuat) -> SVector<f64, 7> {
    SVector::<f64, 7>::from([p.t.x, p.t.y, p.t.z, p.q.r, p.q.x, p.q.y, p.q.z])
}

/// 6D → 7D. Linear: mean quaternion from the angles (`getAsQuaternion`, qr may
/// be negative), `C' = J C Jᵀ`, `J = diag(I₃, ∂q/∂ypr)` (7x6, eq. 2.8), so
/// `C'` has rank ≤ 6. Unscented: sigma points through `(t, q(wrapToPi(ypr)))`.
pub fn pose3d_to_quat(g: &Pose3DGaussian, method: Conversion) -> Pose3DQuatGaussian {
    match method {
        Conversion::Linear => {
            let mut dq = crate::Mat4x3::zeros();
            let q = g.mean.as_quaternion(Some(&mut dq));
            Pose3DQuatGaussian { mean: Pose3DQuat { t: g.mean.t, q }, cov: diag_sandwich(&g.cov, &dq) }
        }
        Conversion::Unscented(p) => {
            let (m, c) = unscented(&pose3d_vector(&g.mean), &g.cov, &p, [false; 7], |x| {
                let q = Quaternion::from_ypr(wrap_to_pi(x[3]), wrap_to_pi(x[4]), wrap_to_pi(x[5]), None);
                SVector::<f64, 7>::from([x[0], x[1], x[2], q.r, q.x, q.y, q.z])
            });
            Pose3DQuatGaussian {
                mean: Pose3DQuat { t: Vec3::new(m[0], m[1], m[2]), q: Quaternion::new(m[3], m[4], m[5], m[6]) },
                cov: c,
            }
        }
    }
}

/// `∂(yaw, pitch, roll)/∂q` of `q/‖q‖` (3x4): MRPT's `rpy_and_jacobian` times
/// `J_norm` (accurate at gimbal lock, where MRPT's is not: errata 2.13).
#[inline]
pub(crate) fn ypr_of_quaternion_jacobian(q: &Quaternion) -> Option<([f64; 3], crate::Mat3x4)> {
    let (a, j) = q.rpy_and_jacobian()?;
    Some((a, j * q.normalization_jacobian()))
}

/// 7D → 6D. Linear: angles of `q/‖q‖`, `C' = J C Jᵀ`, `J = diag(I₃, ∂ypr/∂q)`.
/// Unscented: sigma points through `(t, ypr(q/‖q‖))`, angles averaged wrap-safe.
/// `None` if the mean (or, unscented, a sigma point) has a zero quaternion.
pub fn quat_to_pose3d(g: &Pose3DQuatGaussian, method: Conversion) -> Option<Pose3DGaussian> {
    match method {
        Conversion::Linear => {
            let (a, h) = ypr_of_quaternion_jacobian(&g.mean.q)?;
            // R from q (no trigonometry; as `Pose3D::from_quaternion_translation`),
            // the angles cached.
            let mean = Pose3D { rot: g.mean.q.rotation_matrix(), t: g.mean.t, ypr: Some(a) };
            Some(Pose3DGaussian { mean, cov: diag_sandwich(&g.cov, &h) })
        }
        Conversion::Unscented(p) => {
            let mut zero = false;
            let (m, c) =
                unscented(&pose3d_quat_vector(&g.mean), &g.cov, &p, [false, false, false, true, true, true], |x| {
                    let q = Quaternion::new(x[3], x[4], x[5], x[6]);
                    zero |= q.unit().is_none();
                    let a = q.rpy();
                    SVector::<f64, 6>::from([x[0], x[1], x[2], a[0], a[1], a[2]])
                });
            if zero || !c.iter().all(|v| v.is_finite()) {
                return None;
            }
            Some(Pose3DGaussian { mean: Pose3D::from_xyz_ypr(m[0], m[1], m[2], m[3], m[4], m[5]), cov: c })
        }
    }
}

/// The full 7x6 Jacobian of the 6D → 7D conversion at `p`:
/// `∂[t; q]/∂[t; yaw, pitch, roll] = diag(I₃, ∂q/∂ypr)` (eq. 2.8; MRPT builds
/// it inside `CPose3DQuatPDFGaussian(const CPose3DPDFGaussian&)`).
pub fn pose3d_to_quat_jacobian(p: &Pose3D) -> nalgebra::SMatrix<f64, 7, 6> {
    let mut dq = crate::Mat4x3::zeros();
    p.as_quaternion(Some(&mut dq));
    let mut j = nalgebra::SMatrix::<f64, 7, 6>::zeros();
    j.fixed_view_mut::<3, 3>(0, 0).fill_with_identity();
    j.fixed_view_mut::<4, 3>(3, 3).copy_from(&dq);
    j
}

/// The full 6x7 Jacobian of the 7D → 6D conversion at `p`:
/// `diag(I₃, ∂ypr/∂q · J_norm)` (MRPT's, inside
/// `CPose3DPDFGaussian(const CPose3DQuatPDFGaussian&)`); `None` for a zero q.
pub fn quat_to_pose3d_jacobian(p: &Pose3DQuat) -> Option<nalgebra::SMatrix<f64, 6, 7>> {
    let (_, h) = ypr_of_quaternion_jacobian(&p.q)?;
    let mut j = nalgebra::SMatrix::<f64, 6, 7>::zeros();
    j.fixed_view_mut::<3, 3>(0, 0).fill_with_identity();
    j.fixed_view_mut::<3, 4>(3, 3).copy_from(&h);
    Some(j)
}
