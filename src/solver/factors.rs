//! Factors of on-manifold least squares (tutorial §10): residuals of SE(3)
//! poses and R³ points with their exact Jacobians with respect to the ⊞
//! increments of the variables (the groundwork of the §10 solver).
//!
//! A pose is incremented on the left, `x ← e^ε·x` (tutorial eq. 10.6), or on
//! the right, `x ← x·e^ε` (eq. 10.7); ε = (t, ω), rigid's se(3) order. A
//! point is incremented in R³, `p ← p + δ`. The SE(3) residuals are the true
//! logarithm, and their Jacobians use the exact inverses of the SE(3) left
//! and right Jacobians (`se3::left_jacobian_inverse`), not the small-angle
//! value I that g2o's and Ceres's SE(3) examples linearize with.
#![forbid(unsafe_code)]

use crate::camera::{Bundler, Mat2x3, Mat2x6, Pinhole, Vec2};
use crate::se3::{self, Mat6, Vec6};
use crate::so3;
use crate::{Mat3, Pose3D, Vec3};

/// Which side of a pose its increment multiplies.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Increment {
    /// `x ← e^ε·x` (tutorial eq. 10.6).
    Left,
    /// `x ← x·e^ε` (tutorial eq. 10.7).
    Right,
}

/// The 3x6 matrix `[A | B]`.
type Mat3x6 = nalgebra::SMatrix<f64, 3, 6>;

/// The SE(3) relative-pose (between) factor: `r = log(Z⁻¹·Xᵢ⁻¹·Xⱼ)` for the
/// measurement `Z` of `Xᵢ⁻¹·Xⱼ`, and `∂r/∂εᵢ`, `∂r/∂εⱼ` (6x6 each).
///
/// With `E = Z⁻¹·Xᵢ⁻¹·Xⱼ` and `r = log E`:
/// - left: `Xⱼ ← e^ε·Xⱼ` gives `E ← e^(A ε)·E` with `A = Ad(Z⁻¹·Xᵢ⁻¹)`, so
///   `∂r/∂εⱼ = J_l⁻¹(r)·A` and `∂r/∂εᵢ = −J_l⁻¹(r)·A`;
/// - right: `Xⱼ ← Xⱼ·e^ε` gives `E ← E·e^ε`, so `∂r/∂εⱼ = J_r⁻¹(r)`, and
///   `Xᵢ ← Xᵢ·e^ε` gives `E ← e^(−Ad(Z⁻¹) ε)·E`, so `∂r/∂εᵢ = −J_l⁻¹(r)·Ad(Z⁻¹)`.
///
/// `J_r⁻¹(r)` is computed as `J_l⁻¹(r)·Ad(E)` (from `J_l(ξ) = Ad(e^ξ)·J_r(ξ)`,
/// E = e^r), so that both blocks are products `J_l⁻¹(r)·Ad(T)`, formed by
/// 3x3 blocks from one J_l⁻¹ ([`se3::left_jacobian_inverse_adjoints`]).
pub fn between(xi: &Pose3D, xj: &Pose3D, z: &Pose3D, increment: Increment) -> (Vec6, Mat6, Mat6) {
    let zinv = z.inverse();
    let e = between_error(xi, xj, &zinv);
    let r = se3::log(&e);
    match increment {
        Increment::Left => {
            let [dj] = se3::left_jacobian_inverse_adjoints(&r, [&zinv.compose(&xi.inverse())]);
            (r, -dj, dj)
        }
        Increment::Right => {
            let [di, dj] = se3::left_jacobian_inverse_adjoints(&r, [&zinv, &e]);
            (r, -di, dj)
        }
    }
}

/// `E = Z⁻¹·Xᵢ⁻¹·Xⱼ` from `Z⁻¹`.
fn between_error(xi: &Pose3D, xj: &Pose3D, zinv: &Pose3D) -> Pose3D {
    // Xᵢ⁻¹·Xⱼ is `xj ⊖ xi`.
    zinv.compose(&xj.inverse_compose(xi))
}

/// The residual of [`between`] alone, `log(Z⁻¹·Xᵢ⁻¹·Xⱼ)`.
pub fn between_residual(xi: &Pose3D, xj: &Pose3D, z: &Pose3D) -> Vec6 {
    se3::log(&between_error(xi, xj, &z.inverse()))
}

/// A pose prior: `r = log(Z⁻¹·X)` and `∂r/∂ε` (6x6): left, `J_l⁻¹(r)·Ad(Z⁻¹)`;
/// right, `J_r⁻¹(r)`.
pub fn prior(x: &Pose3D, z: &Pose3D, increment: Increment) -> (Vec6, Mat6) {
    let zinv = z.inverse();
    let r = se3::log(&zinv.compose(x));
    let j = match increment {
        Increment::Left => se3::left_jacobian_inverse(&r) * se3::adjoint(&zinv),
        Increment::Right => se3::right_jacobian_inverse(&r),
    };
    (r, j)
}

/// A point seen from a pose: `r = (p ⊖ X) − z = Rᵀ(p − t) − z` (tutorial
/// eq. 10.25 / 10.32), `∂r/∂ε` (3x6) and `∂r/∂p` = Rᵀ (3x3). With `l = Rᵀ(p − t)`:
/// left, `∂r/∂ε = Rᵀ·[−I | [p]×]` (eq. 10.25); right, `[−I | [l]×]`.
pub fn point_observation(x: &Pose3D, p: &Vec3, z: &Vec3, increment: Increment) -> (Vec3, Mat3x6, Mat3) {
    let rt = x.rot.transpose();
    let l = rt * (p - x.t);
    let mut j = Mat3x6::zeros();
    match increment {
        Increment::Left => {
            j.fixed_view_mut::<3, 3>(0, 0).copy_from(&-rt);
            j.fixed_view_mut::<3, 3>(0, 3).copy_from(&(rt * so3::hat(p)));
        }
        Increment::Right => {
            j.fixed_view_mut::<3, 3>(0, 0).copy_from(&-Mat3::identity());
            j.fixed_view_mut::<3, 3>(0, 3).copy_from(&so3::hat(&l));
        }
    }
    (l - z, j, rt)
}

/// A pixel `z` of a point seen by a pinhole camera at pose X (the camera's
/// pose in the world; tutorial §11.2–11.3): `r = h(p ⊖ X) − z`, `∂r/∂ε` (2x6)
/// and `∂r/∂p` (2x3), by the chain rule through [`point_observation`] and
/// ∂h/∂l (eq. A.3). None when p ⊖ X is not in front of the camera (z ≤ 0).
pub fn projection(
    x: &Pose3D,
    p: &Vec3,
    camera: &Pinhole,
    z: &Vec2,
    increment: Increment,
) -> Option<(Vec2, Mat2x6, Mat2x3)> {
    let (l, jx, jp) = point_observation(x, p, &Vec3::zeros(), increment);
    let jh = camera.jacobian(&l)?;
    Some((camera.project(&l)? - z, jh * jx, jh * jp))
}

/// A pixel `z` of a point anchored in a camera (relative bundle
/// adjustment, Sibley, Mei, Reid, Newman 2009): the point `q` in the frame
/// of the anchor pose A, seen by a pinhole camera at pose C (both the
/// camera's pose in the world): `r = h(C⁻¹ ⊕ (A ⊕ q)) − z`, and `∂r/∂ε_A`,
/// `∂r/∂ε_C` (2x6) and `∂r/∂q` (2x3). With w = A ⊕ q, ∂l/∂w = R_Cᵀ (eq.
/// 10.25's R block) and ∂w/∂ε_A = `[R_A | −R_A·hat(q)]` for the right
/// increment (A·e^ε), `[I | −hat(w)]` for the left (eq. 10.27's block,
/// e^ε·A); C's block is [`point_observation`]'s. None unless C⁻¹ ⊕ w is in front (z > 0).
pub fn anchored_projection(
    a: &Pose3D,
    c: &Pose3D,
    q: &Vec3,
    camera: &Pinhole,
    z: &Vec2,
    increment: Increment,
) -> Option<(Vec2, Mat2x6, Mat2x6, Mat2x3)> {
    let w = a.rot * q + a.t;
    let (l, jc, dl_dw) = point_observation(c, &w, &Vec3::zeros(), increment);
    let mut dw_da = Mat3x6::zeros();
    match increment {
        Increment::Left => {
            dw_da.fixed_view_mut::<3, 3>(0, 0).copy_from(&Mat3::identity());
            dw_da.fixed_view_mut::<3, 3>(0, 3).copy_from(&-so3::hat(&w));
        }
        Increment::Right => {
            dw_da.fixed_view_mut::<3, 3>(0, 0).copy_from(&a.rot);
            dw_da.fixed_view_mut::<3, 3>(0, 3).copy_from(&(-a.rot * so3::hat(q)));
        }
    }
    let jh = camera.jacobian(&l)?;
    let jw = jh * dl_dw;
    Some((camera.project(&l)? - z, jw * dw_da, jh * jc, jw * a.rot))
}

/// A pixel `z` of a point seen by a Bundler camera ([`Bundler`], BAL's
/// model) at pose X (the camera's pose in the world) with intrinsics
/// `camera`: `r = u(p ⊖ X) − z`, and `∂r/∂ε` (2x6), `∂r/∂p` (2x3) and
/// `∂r/∂(f, k1, k2)` (2x3), by the chain rule through
/// [`point_observation`]. None unless p ⊖ X is in front (z < 0).
pub fn bundler_projection(
    x: &Pose3D,
    p: &Vec3,
    camera: &Bundler,
    z: &Vec2,
    increment: Increment,
) -> Option<(Vec2, Mat2x6, Mat2x3, Mat2x3)> {
    let (l, jx, jp) = point_observation(x, p, &Vec3::zeros(), increment);
    let (ju, jk) = camera.jacobians(&l)?;
    Some((camera.project(&l)? - z, ju * jx, ju * jp, jk))
}
