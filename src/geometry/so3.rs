//! SO(3): hat/vee, generators, exp/log and their Jacobians (tutorial §8–10;
//! MRPT `Lie::SO<3>`), accurate at θ → 0 and θ → π (errata N1, N2, N5).
//!
//! With θ = ‖ω‖ and W = \[ω\]×, every map here is written with four
//! coefficient functions, evaluated by series below [`SERIES_BELOW`]:
//! R = I + A·W + B·W², J_l = V = I + B·W + C·W², J_l⁻¹ = V⁻¹ = I − ½W + D·W².
#![forbid(unsafe_code)]

use crate::geometry::fixed;
use crate::tolerance::{DLOGV_SERIES_BELOW, LOG_SERIES_BELOW, LONG_SERIES_BELOW, SERIES_BELOW};
use crate::{Mat3, Vec3};

/// 9x3 matrix (d vec(R)/dω, vec column-major).
pub type Mat9x3 = nalgebra::SMatrix<f64, 9, 3>;
/// 3x9 matrix (dω/d vec(R)).
pub type Mat3x9 = nalgebra::SMatrix<f64, 3, 9>;

/// Skew-symmetric matrix `[v]×` with `[v]× w = v × w` (tutorial eq. 9.7;
/// MRPT `mrpt::math::skew_symmetric3`).
#[inline]
pub fn hat(v: &Vec3) -> Mat3 {
    Mat3::new(0.0, -v.z, v.y, v.z, 0.0, -v.x, -v.y, v.x, 0.0)
}

/// `[M]∇`, the vector of a skew-symmetric matrix: (M₃₂, M₁₃, M₂₁) (tutorial §9).
#[inline]
pub fn vee(m: &Mat3) -> Vec3 {
    Vec3::new(m[(2, 1)], m[(0, 2)], m[(1, 0)])
}

/// `[R − Rᵀ]∇` (MRPT `SO<3>::vee_RmRt`), ≈ 2ω for small rotations.
#[inline(always)]
pub fn vee_r_minus_rt(r: &Mat3) -> Vec3 {
    Vec3::new(r[(2, 1)] - r[(1, 2)], r[(0, 2)] - r[(2, 0)], r[(1, 0)] - r[(0, 1)])
}

/// `[½(M − Mᵀ)]∇`, the vee of the skew part of any 3x3 `m`: half of
/// [`vee_r_minus_rt`], exact wherever the difference overflows and its half
/// does not.
pub fn vee_skew_part(m: &Mat3) -> Vec3 {
    let half = |a: f64, b: f64| {
        let d = a - b;
        if d.is_finite() { 0.5 * d } else { 0.5 * a - 0.5 * b }
    };
    Vec3::new(half(m[(2, 1)], m[(1, 2)]), half(m[(0, 2)], m[(2, 0)]), half(m[(1, 0)], m[(0, 1)]))
}

/// The generators `G_i = [e_i]×` of so(3) (tutorial eq. 9.6).
pub fn generators() -> [Mat3; 3] {
    [hat(&Vec3::x()), hat(&Vec3::y()), hat(&Vec3::z())]
}

/// Whether `m` is a proper rotation within [`crate::tolerance::ROTATION_TOLERANCE`]:
/// finite, `RᵀR ≈ I` entry-wise and `det R ≈ 1`.
/// `RᵀR` is symmetric entry for entry (the same products summed in the same
/// order), so its upper triangle is checked. A NaN or ±∞ entry makes a
/// diagonal entry of `RᵀR` NaN or ∞, which fails its comparison: no separate
/// finiteness pass, and no branch per entry.
#[inline]
pub fn is_rotation(m: &Mat3) -> bool {
    let tol = crate::tolerance::ROTATION_TOLERANCE;
    let d = |i: usize, j: usize| m[(0, i)] * m[(0, j)] + m[(1, i)] * m[(1, j)] + m[(2, i)] * m[(2, j)];
    let e = [d(0, 0) - 1.0, d(1, 1) - 1.0, d(2, 2) - 1.0, d(0, 1), d(0, 2), d(1, 2), m.determinant() - 1.0];
    e.iter().fold(true, |ok, v| ok & (v.abs() <= tol))
}

/// c₁ = Σₖ≥₁ (−1)^(k+1) θ^(2k−2)/(2k+1)!
const C1_SERIES: [f64; 10] = [
    1.0 / 6.0,
    -1.0 / 120.0,
    1.0 / 5040.0,
    -1.0 / 362880.0,
    1.0 / 39916800.0,
    -1.0 / 6227020800.0,
    1.0 / 1307674368000.0,
    -1.0 / 355687428096000.0,
    1.0 / 121645100408832000.0,
    -1.0 / 51090942171709440000.0,
];
/// D = Σₙ≥₁ |B₂ₙ|/(2n)!·θ^(2n−2) (B₂ₙ the Bernoulli numbers).
const D_SERIES: [f64; 10] = [
    1.0 / 12.0,
    1.0 / 720.0,
    1.0 / 30240.0,
    1.0 / 1209600.0,
    1.0 / 47900160.0,
    691.0 / 1307674368000.0,
    1.0 / 74724249600.0,
    3617.0 / 10670622842880000.0,
    43867.0 / 5109094217170944000.0,
    174611.0 / 802857662698291200000.0,
];

/// Σ coeffs[i]·x^i by Horner.
pub(crate) fn horner(coeffs: &[f64], x: f64) -> f64 {
    coeffs.iter().rev().fold(0.0, |acc, c| acc * x + c)
}

/// k_a(θ) = (θ cos θ − sin θ)/(4 sin³θ) of eq. 10.11 = Σ cₙ θ^(2n) (exact
/// rational coefficients; radius π, truncation < 2e-18 relative at θ = 0.5).
const KA_SERIES: [f64; 11] = [
    -1.0 / 12.0,
    -1.0 / 30.0,
    -1.0 / 126.0,
    -1.0 / 675.0,
    -1.0 / 4158.0,
    -691.0 / 19348875.0,
    -1.0 / 200475.0,
    -7234.0 / 10854718875.0,
    -43867.0 / 509533274250.0,
    -174611.0 / 16119257529375.0,
    -77683.0 / 58215830911875.0,
];

/// The coefficient functions of θ (errata N2):
/// A = sin θ/θ, B = (1 − cos θ)/θ² = 2 sin²(θ/2)/θ², C = (θ − sin θ)/θ³,
/// D = (1 − (θ/2)·cot(θ/2))/θ² (finite up to θ = π, where D = 1/π²).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Coefficients {
    pub a: f64,
    pub b: f64,
    pub c: f64,
    pub d: f64,
}

impl Coefficients {
    /// A and B by their series below [`SERIES_BELOW`]; C and D, whose closed
    /// forms cancel, by 10-term series below [`LONG_SERIES_BELOW`].
    #[inline]
    pub fn of(theta: f64) -> Self {
        let (a, b) = coefficients_ab(theta);
        Coefficients { a, b, c: coefficient_c(theta), d: coefficient_d(theta) }
    }
}

/// (A, B) of [`Coefficients`].
#[inline(always)]
pub fn coefficients_ab(theta: f64) -> (f64, f64) {
    let t2 = theta * theta;
    if theta < SERIES_BELOW {
        // Truncation below 1e-18 relative at the switch.
        (
            1.0 - t2 / 6.0 * (1.0 - t2 / 20.0 * (1.0 - t2 / 42.0)),
            0.5 - t2 / 24.0 * (1.0 - t2 / 30.0 * (1.0 - t2 / 56.0)),
        )
    } else {
        let (s, c) = crate::trig::sin_cos(theta);
        // 1 − cos θ without cancellation from one sin_cos: sin²θ/(1 + cos θ) while
        // cos θ > 0, else 1 − cos θ directly (errata N2: never 1 − cos θ near 0).
        let one_minus_cos = if c > 0.0 { s * s / (1.0 + c) } else { 1.0 - c };
        (s / theta, one_minus_cos / t2)
    }
}

/// C = (θ − sin θ)/θ³ of [`Coefficients`].
#[inline(always)]
pub fn coefficient_c(theta: f64) -> f64 {
    let t2 = theta * theta;
    if theta < LONG_SERIES_BELOW {
        horner(&C1_SERIES, t2)
    } else {
        (theta - crate::trig::sin_cos(theta).0) / (t2 * theta)
    }
}

/// D = (1 − (θ/2)·cot(θ/2))/θ² of [`Coefficients`].
#[inline(always)]
pub fn coefficient_d(theta: f64) -> f64 {
    let t2 = theta * theta;
    if theta < LONG_SERIES_BELOW {
        horner(&D_SERIES, t2)
    } else {
        let (sh, ch) = crate::trig::sin_cos(0.5 * theta);
        (1.0 - 0.5 * theta * ch / sh) / t2
    }
}

/// `e^[ω]×` by Rodrigues (tutorial eq. 9.16; MRPT `SO<3>::exp`), exact at ω = 0.
#[inline(always)]
pub fn exp(w: &Vec3) -> Mat3 {
    let (a, b) = coefficients_ab(w.norm());
    rodrigues(w, a, b)
}

/// `I + A·[ω]× + B·[ω]×²` entry by entry, with `[ω]×² = ωωᵀ − θ²I` (the same
/// sums and products as the matrix expression, so the same rounding).
#[inline(always)]
pub(crate) fn rodrigues(w: &Vec3, a: f64, b: f64) -> Mat3 {
    let (x, y, z) = (w.x, w.y, w.z);
    let (xy, xz, yz) = (b * (y * x), b * (z * x), b * (z * y));
    let (ax, ay, az) = (a * x, a * y, a * z);
    Mat3::new(
        1.0 - b * (z * z + y * y),
        xy - az,
        xz + ay, //
        xy + az,
        1.0 - b * (z * z + x * x),
        yz - ax, //
        xz - ay,
        yz + ax,
        1.0 - b * (y * y + x * x),
    )
}

/// (A, B, C) of [`Coefficients`] from one `sin_cos`, each as its own function
/// computes it.
#[inline(always)]
pub(crate) fn coefficients_abc(theta: f64) -> (f64, f64, f64) {
    if theta < LONG_SERIES_BELOW {
        let (a, b) = coefficients_ab(theta);
        return (a, b, horner(&C1_SERIES, theta * theta));
    }
    let t2 = theta * theta;
    let (s, c) = crate::trig::sin_cos(theta);
    let one_minus_cos = if c > 0.0 { s * s / (1.0 + c) } else { 1.0 - c };
    (s / theta, one_minus_cos / t2, (theta - s) / (t2 * theta))
}

/// The rotation vector ω of R with ‖ω‖ = θ ∈ [0, π] (tutorial eq. 9.19, made
/// robust as errata N1: θ = atan2(½‖[R−Rᵀ]∇‖, ½(tr R − 1)), the axis from the
/// symmetric part when cos θ < 0). At exactly θ = π the sign is arbitrary.
/// MRPT `SO<3>::log` goes R → YPR → q and snaps to π within 2e-7.
#[inline(always)]
pub fn log(r: &Mat3) -> Vec3 {
    let v = vee_r_minus_rt(r);
    let s = 0.5 * v.norm();
    let c = 0.5 * (r.trace() - 1.0);
    let theta = crate::trig::atan2(s, c);
    if c >= 0.0 {
        let k = if theta < LOG_SERIES_BELOW {
            let t2 = theta * theta;
            0.5 + t2 / 12.0 + 7.0 * t2 * t2 / 720.0
        } else {
            theta / (2.0 * s)
        };
        return v * k;
    }
    // B = ½(R + Rᵀ) − cI = (1 − c) n nᵀ.
    let b = 0.5 * (r + r.transpose()) - Mat3::identity() * c;
    let i = (0..3).max_by(|&x, &y| b[(x, x)].total_cmp(&b[(y, y)])).unwrap_or(0);
    let mut n: Vec3 = fixed::column(&b, i);
    let nn = n.norm();
    if nn > 0.0 {
        n /= nn;
    }
    if n.dot(&v) < 0.0 {
        n = -n;
    }
    n * theta
}

/// The rotation angle θ ∈ [0, π] of R, as [`log`] computes it.
#[inline]
pub fn angle(r: &Mat3) -> f64 {
    crate::trig::atan2(0.5 * vee_r_minus_rt(r).norm(), 0.5 * (r.trace() - 1.0))
}

/// Left Jacobian `J_l(ω) = V(ω) = I + B·W + C·W²` (tutorial eq. 9.24):
/// `exp(ω + δ) ≈ exp(J_l δ)·exp(ω)`.
#[inline]
pub fn left_jacobian(w: &Vec3) -> Mat3 {
    let theta = w.norm();
    let m = hat(w);
    Mat3::identity() + m * coefficients_ab(theta).1 + m * m * coefficient_c(theta)
}

/// Right Jacobian `J_r(ω) = J_l(−ω)`: `exp(ω + δ) ≈ exp(ω)·exp(J_r δ)`.
#[inline]
pub fn right_jacobian(w: &Vec3) -> Mat3 {
    left_jacobian(&-w)
}

/// `J_l⁻¹(ω) = V⁻¹(ω) = I − ½W + D·W²` (tutorial eq. 9.27, closed form of
/// errata 9.27; robust cot form of N2/N5).
#[inline(always)]
pub fn left_jacobian_inverse(w: &Vec3) -> Mat3 {
    let m = hat(w);
    Mat3::identity() - m * 0.5 + m * m * coefficient_d(w.norm())
}

/// `J_r⁻¹(ω) = J_l⁻¹(−ω)`.
#[inline]
pub fn right_jacobian_inverse(w: &Vec3) -> Mat3 {
    left_jacobian_inverse(&-w)
}

/// `∂ vec(e^[ω]×)/∂ω` (9x3, vec column-major) at any ω: blocks `−[r_i]×·J_l(ω)`
/// for the columns r_i of R. At ω = 0 it is the generator stack of tutorial
/// eq. 10.10 (MRPT `SO<3>::jacob_dexpe_de`, which returns that value for every ω).
pub fn jacob_dexp_dw(w: &Vec3) -> Mat9x3 {
    let mut out = Mat9x3::zeros();
    if *w == Vec3::zeros() {
        // R = J_l = I: the blocks are −[e_i]× (eq. 10.10), no trigonometry.
        for i in 0..3 {
            out.fixed_view_mut::<3, 3>(3 * i, 0).copy_from(&-hat(&Vec3::ith(i, 1.0)));
        }
        return out;
    }
    let r = exp(w);
    let jl = left_jacobian(w);
    for i in 0..3 {
        let col: Vec3 = fixed::column(&r, i);
        out.fixed_view_mut::<3, 3>(3 * i, 0).copy_from(&(-hat(&col) * jl));
    }
    out
}

/// Tutorial eq. 10.11 as corrected (row 1 = (a1 0 0 | 0 a1 b | 0 −b a1)): the
/// 3x9 formal derivative of ω = θ/(2 sin θ)·[R−Rᵀ]∇ with respect to vec(R)
/// (column-major) (MRPT `SO<3>::jacob_dlogv_dv`). θ = atan2 as in [`log`];
/// the series of errata N5 (extended) below [`DLOGV_SERIES_BELOW`]. Near θ = π it grows as
/// 1/(π−θ)² and is infinite at π; use [`left_jacobian_inverse`] on the manifold.
pub fn jacob_dlogv_dv(r: &Mat3) -> Mat3x9 {
    let (a, b, _) = dlogv_dv_coefficients(r);
    let mut j = Mat3x9::zeros();
    for (row, col, value) in dlogv_dv_entries(&a, b) {
        j[(row, col)] = value;
    }
    j
}

/// The two coefficients of [`jacob_dlogv_dv`], `a` = k_a·vee(R−Rᵀ) on the
/// diagonal entries R₀₀, R₁₁, R₂₂ and `b` on the skew ones (±b), and θ.
#[inline]
pub(crate) fn dlogv_dv_coefficients(r: &Mat3) -> (Vec3, f64, f64) {
    let v = vee_r_minus_rt(r);
    let s = 0.5 * v.norm();
    let c = 0.5 * (r.trace() - 1.0);
    let theta = crate::trig::atan2(s, c);
    let t2 = theta * theta;
    // sin θ of θ = atan2(s, c) without the sine: s/h, h = √(s² + c²); one
    // division, 1/s, in parallel with √. s = 0 above the series is θ = π
    // exactly, where the formal derivative is infinite: 1/s = ∞ makes both ∞
    // (sin π rounds to 1.2e-16, which would give a finite but meaningless 1e16).
    let h = (s * s + c * c).sqrt();
    let inv_s = 1.0 / s;
    let ka = if theta < DLOGV_SERIES_BELOW {
        horner(&KA_SERIES, t2)
    } else {
        // (θc − sin θ)/(4 sin³θ)
        let hs = h * inv_s;
        0.25 * (theta * c * h - s) * (hs * hs * inv_s)
    };
    let b = if theta < SERIES_BELOW {
        0.5 + t2 / 12.0 + 7.0 * t2 * t2 / 720.0 + 31.0 * t2 * t2 * t2 / 30240.0
    } else {
        // θ/(2 sin θ)
        0.5 * theta * h * inv_s
    };
    (v * ka, b, theta)
}

/// The 15 entries of [`jacob_dlogv_dv`] that are not structurally zero, as
/// (row, column, value); the column is the vec index 3·c + r of R's entry (r, c).
#[inline(always)]
pub(crate) fn dlogv_dv_entries(a: &Vec3, b: f64) -> [(usize, usize, f64); 15] {
    let idx = |row: usize, col: usize| 3 * col + row;
    let mut e = [(0, 0, 0.0); 15];
    for i in 0..3 {
        for (k, d) in [0, 4, 8].into_iter().enumerate() {
            e[3 * i + k] = (i, d, a[i]);
        }
    }
    e[9] = (0, idx(2, 1), b);
    e[10] = (0, idx(1, 2), -b);
    e[11] = (1, idx(0, 2), b);
    e[12] = (1, idx(2, 0), -b);
    e[13] = (2, idx(1, 0), b);
    e[14] = (2, idx(0, 1), -b);
    e
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn jacob_dexp_dw_at_zero_is_the_general_formula_there() {
        // ω = 0 skips the trigonometry; the general path at 0 and next to it agrees.
        let general = |w: &Vec3| {
            let (r, jl) = (exp(w), left_jacobian(w));
            let mut out = Mat9x3::zeros();
            for i in 0..3 {
                out.fixed_view_mut::<3, 3>(3 * i, 0).copy_from(&(-hat(&fixed::column(&r, i)) * jl));
            }
            out
        };
        for w in [Vec3::zeros(), -Vec3::zeros()] {
            assert_eq!(jacob_dexp_dw(&w), general(&w));
        }
        let tiny = Vec3::new(1e-300, -1e-300, 0.0);
        assert!((jacob_dexp_dw(&tiny) - jacob_dexp_dw(&Vec3::zeros())).abs().max() <= 1e-299);
        // Block i, column j: d(R e_i)/dω_j = G_j e_i.
        let at_zero = jacob_dexp_dw(&Vec3::zeros());
        for i in 0..3 {
            for (j, gj) in generators().iter().enumerate() {
                assert_eq!(at_zero.fixed_view::<3, 1>(3 * i, j).into_owned(), gj.column(i).into_owned());
            }
        }
    }

    #[test]
    fn vee_skew_part_is_half_of_vee_r_minus_rt_and_exact_at_overflow() {
        let m = Mat3::new(0.3, -1.25, 2.5, 4.0, -0.5, 0.75, -3.0, 6.5, 1.0);
        assert_eq!(vee_skew_part(&m) * 2.0, vee_r_minus_rt(&m));
        assert_eq!(vee_skew_part(&m), vee(&((m - m.transpose()) * 0.5)));
        let big = Mat3::new(0.0, -f64::MAX, f64::MAX, f64::MAX, 0.0, -f64::MAX, -f64::MAX, f64::MAX, 0.0);
        assert_eq!(vee_skew_part(&big), Vec3::repeat(f64::MAX));
        assert!(!vee_r_minus_rt(&big).x.is_finite());
    }
}
