//! 3D pose as translation + unit quaternion `[x y z qr qx qy qz]`
//! (tutorial §2.1, §3.2, §4.2, §5.2, §6.2; MRPT `CPose3DQuat`).
#![forbid(unsafe_code)]

use crate::pose3d::Pose3D;
use crate::quaternion::Quaternion;
use crate::{Mat3, Mat3x7, Mat4, Vec3};

/// The conversions between the two pose types live here, so that this module
/// depends on [`crate::pose3d`] and not the other way round.
impl Pose3D {
    /// MRPT `CPose3D(const CPose3DQuat&)`: R from q directly.
    #[inline]
    pub fn from_pose3d_quat(p: &Pose3DQuat) -> Self {
        Pose3D { rot: p.q.rotation_matrix(), t: p.t, ypr: None }
    }
}

/// Translation `t` and rotation `q` (applied as `q/‖q‖`).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Pose3DQuat {
    pub t: Vec3,
    pub q: Quaternion,
}

impl Pose3DQuat {
    #[inline]
    pub fn identity() -> Self {
        Pose3DQuat { t: Vec3::zeros(), q: Quaternion::IDENTITY }
    }

    /// MRPT `CPose3DQuat(x, y, z, q)`: q normalized with `qr ≥ 0`; `None` for a
    /// zero quaternion.
    #[inline]
    pub fn from_xyz_quaternion(t: Vec3, q: &Quaternion) -> Option<Self> {
        Some(Pose3DQuat { t, q: q.normalize()? })
    }

    /// MRPT `CPose3DQuat(const CPose3D&)`: q = `p.getAsQuaternion()` (eq. 2.3–2.6),
    /// `qr` may be negative, as in MRPT.
    #[inline]
    pub fn from_pose3d(p: &Pose3D) -> Self {
        Pose3DQuat { t: p.t, q: p.as_quaternion(None) }
    }

    /// MRPT `CPose3DQuat(const CMatrixDouble44&)`. MRPT goes matrix → YPR → q;
    /// here Shepperd's method (errata N4), `qr ≥ 0`.
    #[inline]
    pub fn from_rotation_translation(rot: &Mat3, t: Vec3) -> Self {
        Pose3DQuat { t, q: Quaternion::from_rotation_matrix(rot) }
    }

    /// MRPT `getHomogeneousMatrix`.
    #[inline]
    pub fn homogeneous_matrix(&self) -> Mat4 {
        Pose3D::from_pose3d_quat(self).homogeneous_matrix()
    }

    /// MRPT `composePoint`: `g = q l q* + t` (tutorial eq. 3.6 as corrected).
    /// Optional Jacobians: `df_dpoint = R(q)` (3x3, eq. 3.10) and `df_dpose`
    /// (3x7 over `[x y z qr qx qy qz]`) `= [I | ∂(R l)/∂q · J_norm]` (eq. 3.8–3.9).
    #[inline]
    pub fn compose_point(&self, l: &Vec3, df_dpoint: Option<&mut Mat3>, df_dpose: Option<&mut Mat3x7>) -> Option<Vec3> {
        if let Some(j) = df_dpose {
            j.fixed_view_mut::<3, 3>(0, 0).copy_from(&Mat3::identity());
            j.fixed_view_mut::<3, 4>(0, 3).copy_from(&self.q.rotate_point_jacobian(l)?);
        }
        if let Some(j) = df_dpoint {
            *j = self.q.rotation_matrix();
        }
        Some(self.q.rotate_point(l) + self.t)
    }

    /// MRPT `inverseComposePoint`: `l = q* (g − t) q` (tutorial eq. 4.1 as
    /// corrected: `R(q)ᵀ (g − t)`). Optional Jacobians: `df_dpoint = R(q)ᵀ` (3x3,
    /// eq. 4.3) and `df_dpose = [−Rᵀ | ∂(Rᵀ d)/∂q · J_norm]` (3x7, eq. 4.4–4.5 as
    /// corrected).
    #[inline]
    pub fn inverse_compose_point(
        &self,
        g: &Vec3,
        df_dpoint: Option<&mut Mat3>,
        df_dpose: Option<&mut Mat3x7>,
    ) -> Option<Vec3> {
        let d = g - self.t;
        if df_dpose.is_some() || df_dpoint.is_some() {
            let rt = self.q.rotation_matrix().transpose();
            if let Some(j) = df_dpose {
                j.fixed_view_mut::<3, 3>(0, 0).copy_from(&(-rt));
                j.fixed_view_mut::<3, 4>(0, 3).copy_from(&self.q.inverse_rotate_point_jacobian(&d)?);
            }
            if let Some(j) = df_dpoint {
                *j = rt;
            }
        }
        Some(self.q.inverse_rotate_point(&d))
    }

    /// MRPT `composeFrom` / `operator+`: `[t_a + R(q_a) t_b ; normalize(q_a ⊗ q_b)]`
    /// (tutorial eq. 5.5), `qr ≥ 0`.
    #[inline(always)]
    pub fn compose(&self, b: &Pose3DQuat) -> Option<Pose3DQuat> {
        Some(Pose3DQuat { t: self.q.rotate_point(&b.t) + self.t, q: Quaternion::cross_product(&self.q, &b.q)? })
    }

    /// MRPT `inverseComposeFrom` / `operator-`: `self ⊖ b = b⁻¹ ⊕ self`
    /// = `[R(q_b)ᵀ (t_a − t_b) ; normalize(q_b* ⊗ q_a)]`.
    #[inline(always)]
    pub fn inverse_compose(&self, b: &Pose3DQuat) -> Option<Pose3DQuat> {
        Some(Pose3DQuat {
            t: b.q.inverse_rotate_point(&(self.t - b.t)),
            q: Quaternion::cross_product(&b.q.conj(), &self.q)?,
        })
    }

    /// MRPT `inverse()`: `[−R(q)ᵀ t ; q*]` (tutorial eq. 6.1 as corrected); the
    /// sign of `qr` is kept, as in MRPT.
    #[inline]
    pub fn inverse(&self) -> Pose3DQuat {
        Pose3DQuat { t: -self.q.inverse_rotate_point(&self.t), q: self.q.conj() }
    }
}
