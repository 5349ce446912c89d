//! SE(3): hat/vee, generators, the true exponential and logarithm (tutorial
//! eq. 9.20–9.27), MRPT's pseudo-exponential, the adjoint, and the left and
//! right Jacobians with their inverses. Tangent vectors are ξ = (t, ω),
//! translation first (tutorial eq. 9.20, MRPT).
#![forbid(unsafe_code)]

use crate::so3;
use crate::so3::horner;
use crate::tolerance::LONG_SERIES_BELOW;
use crate::{Mat3, Mat4, Pose3D, Vec3};

pub type Vec6 = nalgebra::SVector<f64, 6>;
pub type Mat6 = nalgebra::SMatrix<f64, 6, 6>;

#[inline]
fn split(xi: &Vec6) -> (Vec3, Vec3) {
    (Vec3::new(xi[0], xi[1], xi[2]), Vec3::new(xi[3], xi[4], xi[5]))
}

#[inline]
fn join(t: &Vec3, w: &Vec3) -> Vec6 {
    Vec6::new(t.x, t.y, t.z, w.x, w.y, w.z)
}

/// `ξ^ = [[ω]× t; 0 0]` (4x4, tutorial eq. 9.21).
pub fn hat(xi: &Vec6) -> Mat4 {
    let (t, w) = split(xi);
    let mut m = Mat4::zeros();
    m.fixed_view_mut::<3, 3>(0, 0).copy_from(&so3::hat(&w));
    m.fixed_view_mut::<3, 1>(0, 3).copy_from(&t);
    m
}

/// The inverse of [`hat`]: (m₀₃, m₁₃, m₂₃, m₂₁, m₀₂, m₁₀).
pub fn vee(m: &Mat4) -> Vec6 {
    Vec6::new(m[(0, 3)], m[(1, 3)], m[(2, 3)], m[(2, 1)], m[(0, 2)], m[(1, 0)])
}

/// The generators `G_i = (e_i)^` of se(3), i = 0..6 (tutorial eq. 9.22).
pub fn generators() -> [Mat4; 6] {
    std::array::from_fn(|i| hat(&Vec6::from_fn(|r, _| if r == i { 1.0 } else { 0.0 })))
}

/// The true exponential `e^ξ = [e^[ω]×, V(ω)·t; 0 1]` (tutorial eq. 9.23–9.24).
#[inline(always)]
pub fn exp(xi: &Vec6) -> Pose3D {
    let (t, w) = split(xi);
    let (a, b, c) = so3::coefficients_abc(w.norm());
    // V t = t + B ω×t + C ω×(ω×t), V = J_l(ω) = I + B[ω]× + C[ω]×².
    let wt = w.cross(&t);
    Pose3D::from_rotation_translation(so3::rodrigues(&w, a, b), t + wt * b + w.cross(&wt) * c)
}

/// The true logarithm: ω = log R, t = V⁻¹(ω)·t' (tutorial eq. 9.25–9.27, with
/// the robust SO(3) log and V⁻¹ of errata N1, N2).
#[inline(always)]
pub fn log(p: &Pose3D) -> Vec6 {
    let w = so3::log(&p.rot);
    join(&(so3::left_jacobian_inverse(&w) * p.t), &w)
}

/// MRPT's `Lie::SE<3>::exp`: `(e^[ω]×, t)`, the translation passed through
/// unchanged (not the exponential of SE(3); equal to it to first order at 0).
#[inline(always)]
pub fn pseudo_exp(xi: &Vec6) -> Pose3D {
    let (t, w) = split(xi);
    Pose3D::from_rotation_translation(so3::exp(&w), t)
}

/// MRPT's `Lie::SE<3>::log`: `(t, log R)`.
#[inline(always)]
pub fn pseudo_log(p: &Pose3D) -> Vec6 {
    join(&p.t, &so3::log(&p.rot))
}

/// The adjoint `Ad_T = [[R, [t]×R], [0, R]]`: `T·e^ξ·T⁻¹ = e^(Ad_T ξ)`.
pub fn adjoint(p: &Pose3D) -> Mat6 {
    let mut m = Mat6::zeros();
    m.fixed_view_mut::<3, 3>(0, 0).copy_from(&p.rot);
    m.fixed_view_mut::<3, 3>(3, 3).copy_from(&p.rot);
    m.fixed_view_mut::<3, 3>(0, 3).copy_from(&(so3::hat(&p.t) * p.rot));
    m
}

/// c₂ = Σₖ≥₂ (−1)^k θ^(2k−4)/(2k)!
const C2_SERIES: [f64; 10] = [
    1.0 / 24.0,
    -1.0 / 720.0,
    1.0 / 40320.0,
    -1.0 / 3628800.0,
    1.0 / 479001600.0,
    -1.0 / 87178291200.0,
    1.0 / 20922789888000.0,
    -1.0 / 6402373705728000.0,
    1.0 / 2432902008176640000.0,
    -1.0 / 1124000727777607680000.0,
];
/// c₃ = Σₖ≥₂ (−1)^k (k−1) θ^(2k−4)/(2k+1)!
const C3_SERIES: [f64; 10] = [
    1.0 / 120.0,
    -2.0 / 5040.0,
    3.0 / 362880.0,
    -4.0 / 39916800.0,
    5.0 / 6227020800.0,
    -6.0 / 1307674368000.0,
    7.0 / 355687428096000.0,
    -8.0 / 121645100408832000.0,
    9.0 / 51090942171709440000.0,
    -10.0 / 25852016738884976640000.0,
];

/// The coupling block Q(t, ω) of the SE(3) left Jacobian (Barfoot's closed form,
/// 10-term series below [`LONG_SERIES_BELOW`]):
/// Q = ½T + c₁(WT + TW + WTW) + c₂(W²T + TW² − 3WTW) + c₃(WTW² + W²TW),
/// T = [t]×, W = [ω]×, c₁ = (θ − sin θ)/θ³, c₂ = (θ² + 2cos θ − 2)/(2θ⁴),
/// c₃ = (2θ − 3 sin θ + θ cos θ)/(2θ⁵).
fn q_block(t: &Vec3, w: &Vec3) -> Mat3 {
    let theta = w.norm();
    let t2 = theta * theta;
    let c1 = so3::coefficient_c(theta);
    let (c2, c3) = if theta < LONG_SERIES_BELOW {
        (horner(&C2_SERIES, t2), horner(&C3_SERIES, t2))
    } else {
        let ([s, sh], [c, _]) = crate::trig::sin_cos_n([theta, 0.5 * theta]);
        ((t2 - 4.0 * sh * sh) / (2.0 * t2 * t2), (2.0 * theta - 3.0 * s + theta * c) / (2.0 * t2 * t2 * theta))
    };
    let tm = so3::hat(t);
    let wm = so3::hat(w);
    let wt = wm * tm;
    let tw = tm * wm;
    let wtw = wt * wm;
    tm * 0.5 + (wt + tw + wtw) * c1 + (wm * wt + tw * wm - wtw * 3.0) * c2 + (wtw * wm + wm * wtw) * c3
}

/// The SE(3) left Jacobian `J_l(ξ) = [[J_l(ω), Q], [0, J_l(ω)]]`:
/// `e^(ξ + δ) ≈ e^(J_l δ)·e^ξ`.
pub fn left_jacobian(xi: &Vec6) -> Mat6 {
    let (t, w) = split(xi);
    let j = so3::left_jacobian(&w);
    let mut m = Mat6::zeros();
    m.fixed_view_mut::<3, 3>(0, 0).copy_from(&j);
    m.fixed_view_mut::<3, 3>(3, 3).copy_from(&j);
    m.fixed_view_mut::<3, 3>(0, 3).copy_from(&q_block(&t, &w));
    m
}

/// `J_r(ξ) = J_l(−ξ)`: `e^(ξ + δ) ≈ e^ξ·e^(J_r δ)`.
pub fn right_jacobian(xi: &Vec6) -> Mat6 {
    left_jacobian(&-xi)
}

/// `J_l⁻¹(ξ) = [[J⁻¹, −J⁻¹ Q J⁻¹], [0, J⁻¹]]` with J = J_l(ω).
pub fn left_jacobian_inverse(xi: &Vec6) -> Mat6 {
    let (t, w) = split(xi);
    let ji = so3::left_jacobian_inverse(&w);
    let mut m = Mat6::zeros();
    m.fixed_view_mut::<3, 3>(0, 0).copy_from(&ji);
    m.fixed_view_mut::<3, 3>(3, 3).copy_from(&ji);
    m.fixed_view_mut::<3, 3>(0, 3).copy_from(&(-ji * q_block(&t, &w) * ji));
    m
}

/// `J_l⁻¹(ξ)·Ad(Tₖ)` for each pose Tₖ, by 3x3 blocks: with A = J_l⁻¹(ω)
/// and P = A·R, `[[P, A·([t]×R − Q·P)], [0, P]]` (the SE(3) J_l⁻¹ is
/// `[[A, −AQA], [0, A]]`, Ad(T) is `[[R, [t]×R], [0, R]]`), A and Q formed
/// once. The relative-pose Jacobians (tutorial §10.3.7) are such products.
pub fn left_jacobian_inverse_adjoints<const N: usize>(xi: &Vec6, poses: [&Pose3D; N]) -> [Mat6; N] {
    let (t, w) = split(xi);
    let a = so3::left_jacobian_inverse(&w);
    let q = q_block(&t, &w);
    let mut out = [Mat6::zeros(); N];
    for (m, x) in out.iter_mut().zip(poses) {
        let p = a * x.rot;
        let s = a * (so3::hat(&x.t) * x.rot - q * p);
        for c in 0..3 {
            for r in 0..3 {
                m[(r, c)] = p[(r, c)];
                m[(r + 3, c + 3)] = p[(r, c)];
                m[(r, c + 3)] = s[(r, c)];
            }
        }
    }
    out
}

/// `J_r⁻¹(ξ) = J_l⁻¹(−ξ)`.
pub fn right_jacobian_inverse(xi: &Vec6) -> Mat6 {
    left_jacobian_inverse(&-xi)
}
