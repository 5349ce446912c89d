//! Pinhole projection and its Jacobians (tutorial §11 / appendix A), and
//! the radial camera of Snavely's Bundler that the BAL problems use.
#![forbid(unsafe_code)]

use crate::jacobians::{jacob_dexpedp_de, jacob_dp_inv_expd_de};
use crate::{Mat3, Pose3D, Vec3};

pub type Mat2x3 = nalgebra::SMatrix<f64, 2, 3>;
pub type Mat2x4 = nalgebra::SMatrix<f64, 2, 4>;
pub type Mat2x6 = nalgebra::SMatrix<f64, 2, 6>;
pub type Vec2 = nalgebra::Vector2<f64>;

/// Pinhole intrinsics in pixels.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Pinhole {
    pub fx: f64,
    pub fy: f64,
    pub cx: f64,
    pub cy: f64,
}

/// The camera model of Bundler (Snavely, Seitz, Szeliski 2006) and of the
/// BAL problems (Agarwal et al., "Bundle Adjustment in the Large", 2010):
/// the camera looks down −z; a point l in the camera's frame projects to
/// `f·ρ(q)·q`, `q = −(l_x, l_y)/l_z`, `ρ = 1 + k1‖q‖² + k2‖q‖⁴`, in pixels
/// from the image centre. Undefined unless the point is in front, l_z < 0.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Bundler {
    pub f: f64,
    pub k1: f64,
    pub k2: f64,
}

impl Bundler {
    /// The camera of the intrinsics `[f, k1, k2]`.
    pub fn from_slice(k: &[f64]) -> Bundler {
        Bundler { f: k[0], k1: k[1], k2: k[2] }
    }

    /// q and ‖q‖²; None unless l_z < 0.
    fn normalized(l: &Vec3) -> Option<(Vec2, f64)> {
        (l.z < 0.0).then(|| {
            let q = Vec2::new(-l.x / l.z, -l.y / l.z);
            (q, q.norm_squared())
        })
    }

    /// The pixel `f·ρ(q)·q` of l (camera frame); None unless l_z < 0.
    pub fn project(&self, l: &Vec3) -> Option<Vec2> {
        let (q, s) = Self::normalized(l)?;
        Some(q * (self.f * (1.0 + s * (self.k1 + self.k2 * s))))
    }

    /// ∂pixel/∂l (2x3) and ∂pixel/∂(f, k1, k2) (2x3): with u = f·ρ·q,
    /// ∂u/∂q = f·(ρI + (2k1 + 4k2‖q‖²)·q qᵀ), ∂q/∂l = −[I | q]/l_z
    /// (q = −l_xy/l_z), and ∂u/∂(f, k1, k2) = [ρq | f‖q‖²q | f‖q‖⁴q].
    pub fn jacobians(&self, l: &Vec3) -> Option<(Mat2x3, Mat2x3)> {
        let (q, s) = Self::normalized(l)?;
        let rho = 1.0 + s * (self.k1 + self.k2 * s);
        let du_dq =
            (nalgebra::Matrix2::identity() * rho + q * q.transpose() * (2.0 * self.k1 + 4.0 * self.k2 * s)) * self.f;
        let iz = 1.0 / l.z;
        let dq_dl = Mat2x3::new(-iz, 0.0, -q.x * iz, 0.0, -iz, -q.y * iz);
        let fq = q * self.f;
        let dk = Mat2x3::from_columns(&[q * rho, fq * s, fq * (s * s)]);
        Some((du_dq * dq_dl, dk))
    }
}

/// A projection with its Jacobians; `None` from the functions when the point
/// is not in front of the camera (z ≤ 0).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Projection {
    pub pixel: Vec2,
    /// ∂pixel/∂point (2x3).
    pub d_point: Mat2x3,
    /// ∂pixel/∂ε (2x6), ε = (t, ω) the left increment of the pose.
    pub d_se3: Mat2x6,
    /// ∂pixel/∂(fx, fy, cx, cy) (2x4).
    pub d_intrinsics: Mat2x4,
}

impl Pinhole {
    /// h(p) = (fx·x/z + cx, fy·y/z + cy) (tutorial eq. A.2); `None` for z ≤ 0.
    pub fn project(&self, p: &Vec3) -> Option<Vec2> {
        (p.z > 0.0).then(|| self.project_any(p))
    }

    /// ∂h/∂p (2x3, tutorial eq. A.3).
    pub fn jacobian(&self, p: &Vec3) -> Option<Mat2x3> {
        (p.z > 0.0).then(|| self.jacobian_any(p))
    }

    /// h(p) as computed, wherever p is (NaN in, NaN out).
    pub(crate) fn project_any(&self, p: &Vec3) -> Vec2 {
        Vec2::new(self.fx * p.x / p.z + self.cx, self.fy * p.y / p.z + self.cy)
    }

    /// ∂h/∂p as computed, wherever p is.
    pub(crate) fn jacobian_any(&self, p: &Vec3) -> Mat2x3 {
        let iz = 1.0 / p.z;
        Mat2x3::new(self.fx * iz, 0.0, -self.fx * p.x * iz * iz, 0.0, self.fy * iz, -self.fy * p.y * iz * iz)
    }

    /// ∂h/∂(fx, fy, cx, cy) (2x4).
    pub fn intrinsics_jacobian(&self, p: &Vec3) -> Option<Mat2x4> {
        (p.z > 0.0).then(|| Mat2x4::new(p.x / p.z, 0.0, 1.0, 0.0, 0.0, p.y / p.z, 0.0, 1.0))
    }

    fn with(
        &self,
        c: &Vec3,
        d_point: impl Fn(&Mat2x3) -> Mat2x3,
        d_pose: impl Fn(&Mat2x3) -> Mat2x6,
    ) -> Option<Projection> {
        let jh = self.jacobian(c)?;
        Some(Projection {
            pixel: self.project(c)?,
            d_point: d_point(&jh),
            d_se3: d_pose(&jh),
            d_intrinsics: self.intrinsics_jacobian(c)?,
        })
    }

    /// h(e^ε ⊕ A ⊕ p) at ε = 0, A the world-to-camera transform: the Jacobians
    /// Jh(g)·R_A w.r.t. p (2x3, eq. A.6) and Jh(g)·[I | −\[g\]×] w.r.t. ε (2x6,
    /// eq. A.8), g = A ⊕ p.
    pub fn project_composed(&self, a: &Pose3D, p: &Vec3) -> Option<Projection> {
        let g = a.compose_point(p, None, None, None, false);
        let rot: Mat3 = a.rot;
        self.with(&g, |jh| jh * rot, |jh| jh * jacob_dexpedp_de(&Pose3D::identity(), &g))
    }

    /// h(p ⊖ (e^ε ⊕ A)) at ε = 0, A the camera pose in the world: the Jacobians
    /// Jh(l)·R_Aᵀ w.r.t. p (2x3, eq. A.11, evaluated at l = p ⊖ A) and
    /// Jh(l)·[−R_Aᵀ | R_Aᵀ\[p\]×] w.r.t. ε (2x6, eq. A.13 = Jh · eq. 10.25).
    pub fn project_inverse_composed(&self, a: &Pose3D, p: &Vec3) -> Option<Projection> {
        let l = a.inverse_compose_point(p, None, None, None);
        let rt: Mat3 = a.rot.transpose();
        self.with(&l, |jh| jh * rt, |jh| jh * jacob_dp_inv_expd_de(a, p))
    }
}
