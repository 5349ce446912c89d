//! ⊞ / ⊟ on the quaternion pose `x = [t; q]` (7 numbers) with tangent
//! δ = (t, ω) (6), in the shape of Ceres' `Manifold` (Plus, PlusJacobian,
//! Minus, MinusJacobian), so a Ceres or g2o adapter is a few lines. The
//! increment is on the left, as tutorial eq. 10.6: x ⊞ δ = e^δ · x (true SE(3)
//! exponential); y ⊟ x = log(y · x⁻¹).
#![forbid(unsafe_code)]

use crate::geometry::fixed;
use crate::quaternion::Quaternion;
use crate::so3::hat;
use crate::{Mat3, Pose3D, Pose3DQuat, Vec3, se3};

pub type Mat7x6 = nalgebra::SMatrix<f64, 7, 6>;
pub type Mat6x7 = nalgebra::SMatrix<f64, 6, 7>;

fn pose(x: &[f64; 7]) -> Pose3DQuat {
    Pose3DQuat { t: Vec3::new(x[0], x[1], x[2]), q: Quaternion::new(x[3], x[4], x[5], x[6]) }
}

/// Rows 1..3 (or columns 1..3) of the right-multiplication matrix Q_R(q),
/// p ⊗ q = Q_R(q)·p.
fn q_right(q: &Quaternion) -> nalgebra::SMatrix<f64, 4, 4> {
    nalgebra::SMatrix::<f64, 4, 4>::new(
        q.r, -q.x, -q.y, -q.z, //
        q.x, q.r, q.z, -q.y, //
        q.y, -q.z, q.r, q.x, //
        q.z, q.y, -q.x, q.r,
    )
}

/// x ⊞ δ = e^δ·x: t' = R(ω)t + V(ω)t_δ, q' = q(ω) ⊗ q (norm of q kept, so
/// x ⊞ 0 = x exactly). `None` for a zero quaternion.
pub fn plus(x: &[f64; 7], delta: &[f64; 6]) -> Option<[f64; 7]> {
    let p = pose(x);
    p.q.unit()?;
    let e = se3::exp(&fixed::from_cols::<6, 1>(delta));
    let t = e.rot * p.t + e.t;
    let dq = Quaternion::exp(&Vec3::new(delta[3], delta[4], delta[5]));
    let q = Quaternion::hamilton(&dq, &p.q);
    Some([t.x, t.y, t.z, q.r, q.x, q.y, q.z])
}

/// ∂(x ⊞ δ)/∂δ at δ = 0 (7x6): [[I, −\[t\]×], [0, ½·Q_R(q)[:, 1..4]]].
pub fn plus_jacobian(x: &[f64; 7]) -> Mat7x6 {
    let p = pose(x);
    let mut j = Mat7x6::zeros();
    j.fixed_view_mut::<3, 3>(0, 0).copy_from(&Mat3::identity());
    j.fixed_view_mut::<3, 3>(0, 3).copy_from(&(-hat(&p.t)));
    j.fixed_view_mut::<4, 3>(3, 3).copy_from(&(q_right(&p.q).fixed_view::<4, 3>(0, 1) * 0.5));
    j
}

/// y ⊟ x = log(y·x⁻¹) (6), rotations of q/‖q‖; x ⊞ (y ⊟ x) = y.
pub fn minus(y: &[f64; 7], x: &[f64; 7]) -> Option<[f64; 6]> {
    let (mut py, mut px) = (pose(y), pose(x));
    (py.q, px.q) = (py.q.in_range()?, px.q.in_range()?);
    let d = Pose3D::from_pose3d_quat(&py).compose(&Pose3D::from_pose3d_quat(&px).inverse());
    let v = se3::log(&d);
    Some([v[0], v[1], v[2], v[3], v[4], v[5]])
}

/// ∂(y ⊟ x)/∂y at y = x (6x7): [[I, \[t\]×Φ], [0, Φ]] with Φ = 2·Q_R(n*)[1..4, :]/‖q‖,
/// n = q/‖q‖. For a unit q, MinusJacobian · PlusJacobian = I₆.
pub fn minus_jacobian(x: &[f64; 7]) -> Option<Mat6x7> {
    let p = pose(x);
    let n = p.q.unit()?;
    let phi: nalgebra::SMatrix<f64, 3, 4> = q_right(&n.conj()).fixed_view::<3, 4>(1, 0) * (2.0 / p.q.norm());
    let mut j = Mat6x7::zeros();
    j.fixed_view_mut::<3, 3>(0, 0).copy_from(&Mat3::identity());
    j.fixed_view_mut::<3, 4>(0, 3).copy_from(&(hat(&p.t) * phi));
    j.fixed_view_mut::<3, 4>(3, 3).copy_from(&phi);
    Some(j)
}
