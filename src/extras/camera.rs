//! Pinhole projection and its Jacobians (tutorial §11 / appendix A).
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
        (p.z > 0.0).then(|| Vec2::new(self.fx * p.x / p.z + self.cx, self.fy * p.y / p.z + self.cy))
    }

    /// ∂h/∂p (2x3, tutorial eq. A.3).
    pub fn jacobian(&self, p: &Vec3) -> Option<Mat2x3> {
        (p.z > 0.0).then(|| {
            let iz = 1.0 / p.z;
            Mat2x3::new(self.fx * iz, 0.0, -self.fx * p.x * iz * iz, 0.0, self.fy * iz, -self.fy * p.y * iz * iz)
        })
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
