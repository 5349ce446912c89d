//! 3D pose as rotation matrix + translation with a yaw/pitch/roll cache
//! (tutorial §2.2, §3.1, §4.1, §5.1, §6.1; MRPT `CPose3D`).
#![forbid(unsafe_code)]

use crate::quaternion::Quaternion;
use crate::scale::euclidean_norm;
use crate::so3::hat;
use crate::ypr::{rotation_from_ypr, rotation_ypr_derivatives, wrap_to_pi, ypr_from_rotation};
use crate::{Mat3, Mat3x6, Mat4, Mat4x3, Vec3};

/// `[R | t]` plus, as in MRPT, the yaw/pitch/roll the pose was built from, so
/// that they read back exactly as given (MRPT's `m_yaw/m_pitch/m_roll` cache).
/// The rotation and translation are the truth; `ypr` is `None` when the pose was
/// built from a matrix or by an operation, and is then derived from `rot`.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Pose3D {
    pub rot: Mat3,
    pub t: Vec3,
    pub ypr: Option<[f64; 3]>,
}

impl Pose3D {
    #[inline]
    pub fn identity() -> Self {
        Pose3D { rot: Mat3::identity(), t: Vec3::zeros(), ypr: Some([0.0; 3]) }
    }

    /// MRPT `CPose3D(x, y, z, yaw, pitch, roll)` / `setFromValues`: angles wrapped
    /// by [`wrap_to_pi`] and cached; `R` by eq. 2.18. Pitch is not folded into
    /// [−π/2, π/2], as in MRPT.
    #[inline]
    pub fn from_xyz_ypr(x: f64, y: f64, z: f64, yaw: f64, pitch: f64, roll: f64) -> Self {
        let ypr = [wrap_to_pi(yaw), wrap_to_pi(pitch), wrap_to_pi(roll)];
        Pose3D { rot: rotation_from_ypr(ypr[0], ypr[1], ypr[2]), t: Vec3::new(x, y, z), ypr: Some(ypr) }
    }

    /// MRPT `CPose3D(rot, xyz)` / `FromRotationAndTranslation` / the 4x4 ctor.
    #[inline]
    pub fn from_rotation_translation(rot: Mat3, t: Vec3) -> Self {
        Pose3D { rot, t, ypr: None }
    }

    /// MRPT `CPose3D(q, x, y, z)` / `FromQuaternionAndTranslation`. MRPT goes
    /// q → `rpy()` → R and so loses up to 6e-3 rad within 0.37° of gimbal lock
    /// (docs/deviations.md); here R comes from q directly and the cached angles from
    /// the accurate [`Quaternion::rpy`].
    #[inline]
    pub fn from_quaternion_translation(q: &Quaternion, t: Vec3) -> Self {
        Pose3D { rot: q.rotation_matrix(), t, ypr: Some(q.rpy()) }
    }

    /// MRPT `yaw()`, `pitch()`, `roll()`: the cached angles, else derived from R
    /// with [`ypr_from_rotation`] (accurate at gimbal lock, errata N3/N4).
    #[inline]
    pub fn yaw_pitch_roll(&self) -> [f64; 3] {
        self.ypr.unwrap_or_else(|| ypr_from_rotation(&self.rot))
    }

    /// `(sin, cos)` of [`Self::yaw_pitch_roll`]'s yaw without trigonometry while
    /// cos(pitch) is not small: R's first column is `cos p·(cos y, sin y, ·)`,
    /// the sign of cos p read off the angles (a cached pitch beyond ±π/2 is
    /// kept, as MRPT keeps it).
    #[inline]
    pub fn yaw_sin_cos(&self) -> (f64, f64) {
        let (c0, c1) = (self.rot[(0, 0)], self.rot[(1, 0)]);
        let cp2 = c0 * c0 + c1 * c1;
        if cp2 > 0.01 {
            let inv = 1.0 / cp2.sqrt();
            let k = match self.ypr {
                Some([_, p, _]) if p.abs() > std::f64::consts::FRAC_PI_2 => -inv,
                _ => inv,
            };
            (c1 * k, c0 * k)
        } else {
            crate::trig::sin_cos(self.yaw_pitch_roll()[0])
        }
    }

    /// MRPT `getHomogeneousMatrix`.
    #[inline]
    pub fn homogeneous_matrix(&self) -> Mat4 {
        let mut m = Mat4::identity();
        m.fixed_view_mut::<3, 3>(0, 0).copy_from(&self.rot);
        m.fixed_view_mut::<3, 1>(0, 3).copy_from(&self.t);
        m
    }

    /// MRPT `getInverseHomogeneousMatrix`: `[Rᵀ | −Rᵀt]` (tutorial eq. 6.5).
    #[inline]
    pub fn inverse_homogeneous_matrix(&self) -> Mat4 {
        self.inverse().homogeneous_matrix()
    }

    /// MRPT `getAsQuaternion`: q from the (cached or derived) yaw/pitch/roll by
    /// eq. 2.3–2.6, `qr` not made positive; optionally `∂q/∂(yaw,pitch,roll)`
    /// (4x3, eq. 2.8).
    #[inline]
    pub fn as_quaternion(&self, dq_dypr: Option<&mut Mat4x3>) -> Quaternion {
        let [y, p, r] = self.yaw_pitch_roll();
        Quaternion::from_ypr(y, p, r, dq_dypr)
    }

    /// MRPT `composePoint`: `g = R l + t` (tutorial eq. 3.1). Optional Jacobians:
    /// `df_dpoint = R` (3x3, eq. 3.3); `df_dpose` (3x6, columns x y z yaw pitch
    /// roll, eq. 3.2 at the cached angles, or eq. 3.4's value at yaw = pitch =
    /// roll = 0 when `small_rot`); `df_dse3 = [I | −[g]×]` (3x6, left increment
    /// `e^ε ⊕ P ⊕ l`, ε = (t, ω), eq. 10.23).
    #[inline(always)]
    pub fn compose_point(
        &self,
        l: &Vec3,
        df_dpoint: Option<&mut Mat3>,
        df_dpose: Option<&mut Mat3x6>,
        df_dse3: Option<&mut Mat3x6>,
        small_rot: bool,
    ) -> Vec3 {
        let g = self.rot * l + self.t;
        if let Some(j) = df_dpoint {
            *j = self.rot;
        }
        if let Some(j) = df_dpose {
            j.fixed_view_mut::<3, 3>(0, 0).copy_from(&Mat3::identity());
            if small_rot {
                j.fixed_view_mut::<3, 3>(0, 3).copy_from(&Mat3::new(
                    -l.y, l.z, 0.0, //
                    l.x, 0.0, -l.z, //
                    0.0, -l.x, l.y,
                ));
            } else {
                let [y, p, r] = self.yaw_pitch_roll();
                let d = rotation_ypr_derivatives(y, p, r);
                for (c, dr) in d.iter().enumerate() {
                    j.fixed_view_mut::<3, 1>(0, 3 + c).copy_from(&(dr * l));
                }
            }
        }
        if let Some(j) = df_dse3 {
            j.fixed_view_mut::<3, 3>(0, 0).copy_from(&Mat3::identity());
            j.fixed_view_mut::<3, 3>(0, 3).copy_from(&(-hat(&g)));
        }
        g
    }

    /// MRPT `inverseComposePoint`: `l = Rᵀ(g − t)` (tutorial eq. 4.1). Optional
    /// Jacobians: `df_dpoint = Rᵀ` (3x3); `df_dpose = [−Rᵀ | ∂Rᵀ/∂(yaw,pitch,roll)
    /// (g − t)]` (3x6); `df_dse3 = [−I | [l]×]` (3x6): MRPT's convention, the
    /// *right* increment `(P ⊕ e^ε)⁻¹ ⊕ g`, not eq. 10.25's left one (errata N6).
    #[inline(always)]
    pub fn inverse_compose_point(
        &self,
        g: &Vec3,
        df_dpoint: Option<&mut Mat3>,
        df_dpose: Option<&mut Mat3x6>,
        df_dse3: Option<&mut Mat3x6>,
    ) -> Vec3 {
        let d = g - self.t;
        let l = self.rot.tr_mul(&d);
        if let Some(j) = df_dpoint {
            *j = self.rot.transpose();
        }
        if let Some(j) = df_dpose {
            j.fixed_view_mut::<3, 3>(0, 0).copy_from(&(-self.rot.transpose()));
            let [y, p, r] = self.yaw_pitch_roll();
            let dr = rotation_ypr_derivatives(y, p, r);
            for (c, m) in dr.iter().enumerate() {
                j.fixed_view_mut::<3, 1>(0, 3 + c).copy_from(&m.tr_mul(&d));
            }
        }
        if let Some(j) = df_dse3 {
            j.fixed_view_mut::<3, 3>(0, 0).copy_from(&(-Mat3::identity()));
            j.fixed_view_mut::<3, 3>(0, 3).copy_from(&hat(&l));
        }
        l
    }

    /// MRPT `composeFrom` / `operator+`: `self ⊕ b = [R_a R_b | R_a t_b + t_a]`
    /// (tutorial eq. 5.1). Not re-orthonormalized, as in MRPT.
    #[inline]
    pub fn compose(&self, b: &Pose3D) -> Pose3D {
        Pose3D { rot: self.rot * b.rot, t: self.rot * b.t + self.t, ypr: None }
    }

    /// MRPT `inverseComposeFrom` / `operator-`: `self ⊖ b = b⁻¹ ⊕ self`
    /// = `[R_bᵀ R_a | R_bᵀ (t_a − t_b)]`.
    #[inline]
    pub fn inverse_compose(&self, b: &Pose3D) -> Pose3D {
        Pose3D { rot: b.rot.tr_mul(&self.rot), t: b.rot.tr_mul(&(self.t - b.t)), ypr: None }
    }

    /// MRPT `inverse()`: `[Rᵀ | −Rᵀt]` (tutorial eq. 6.5).
    #[inline]
    pub fn inverse(&self) -> Pose3D {
        Pose3D { rot: self.rot.transpose(), t: -self.rot.tr_mul(&self.t), ypr: None }
    }

    /// MRPT `rotateVector`: `R v`.
    #[inline]
    pub fn rotate_vector(&self, v: &Vec3) -> Vec3 {
        self.rot * v
    }

    /// MRPT `inverseRotateVector`: `Rᵀ v`.
    #[inline]
    pub fn inverse_rotate_vector(&self, v: &Vec3) -> Vec3 {
        self.rot.tr_mul(v)
    }

    /// MRPT `distanceEuclidean6D`: the 6-vectors' distance, each angle
    /// difference wrapped by [`wrap_to_pi`] (MRPT's arithmetic), the angles the
    /// poses' [`Pose3D::yaw_pitch_roll`].
    pub fn distance_euclidean_6d(&self, o: &Pose3D) -> f64 {
        distance_euclidean_6d(&self.t, &self.yaw_pitch_roll(), &o.t, &o.yaw_pitch_roll())
    }
}

/// [`Pose3D::distance_euclidean_6d`] of the poses (t_a, angles a) and (t_b, b).
#[inline(always)]
pub fn distance_euclidean_6d(ta: &Vec3, a: &[f64; 3], tb: &Vec3, b: &[f64; 3]) -> f64 {
    let d = tb - ta;
    let w = |k: usize| wrap_to_pi(b[k] - a[k]);
    euclidean_norm(&[d.x, d.y, d.z, w(0), w(1), w(2)])
}
