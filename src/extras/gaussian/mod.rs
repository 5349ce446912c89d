//! Gaussian poses and points (tutorial §2–6, the uncertainty parts; MRPT
//! `CPose3DPDFGaussian`, `CPose3DQuatPDFGaussian`, their `Inf` twins and
//! `CPoint3DPDFGaussian`). Linearized propagation `C' = J C Jᵀ` with the
//! Jacobians of each operation, and the scaled unscented transform for the
//! 6D ↔ 7D conversions.
#![forbid(unsafe_code)]
#![allow(
    clippy::neg_cmp_op_on_partial_ord,
    reason = "the covariance and pivot tests are written `!(x > t)` so that NaN fails them"
)]

mod compose_unrolled;
pub mod conversion;
mod ldlt_unrolled;
pub mod point;
pub mod pose3d;
pub mod pose3d_quat;

pub use conversion::{Conversion, SutParameters, pose3d_to_quat, quat_to_pose3d};
pub use point::Point3DGaussian;
pub use pose3d::{Pose3DGaussian, Pose3DGaussianInf};
pub use pose3d_quat::{Pose3DQuatGaussian, Pose3DQuatGaussianInf};

use crate::Mat3;
use crate::geometry::fixed;
use crate::tolerance::{COVARIANCE_TOLERANCE, INFORMATION_TOLERANCE, SINGULAR_PIVOT_RATIO};
use nalgebra::SMatrix;

/// 6x6 matrix (covariance over `x y z yaw pitch roll`).
pub type Mat6 = SMatrix<f64, 6, 6>;
/// 7x7 matrix (covariance over `x y z qr qx qy qz`).
pub type Mat7 = SMatrix<f64, 7, 7>;
/// 12x12 joint covariance of two 6D poses.
pub type Mat12 = SMatrix<f64, 12, 12>;

/// Why a matrix was refused.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum CovarianceError {
    /// `|C − Cᵀ|` or a negative eigenvalue beyond the tolerance.
    NotSymmetricPsd,
    /// An inverse was needed and the matrix is singular.
    Singular,
}

/// A Jacobian with the block structure of every pose-PDF propagation,
/// `[[T, A], [0, B]]` over (translation, rotation) coordinates: `T` 3x3
/// (`None`: identity), `A` 3xM (`None`: zero), `B` MxM; M = 3 (yaw pitch roll)
/// or 4 (quaternion).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct BlockJacobian<const M: usize> {
    pub t: Option<Mat3>,
    pub a: Option<SMatrix<f64, 3, M>>,
    pub b: SMatrix<f64, M, M>,
}

/// `a·b` for small fixed sizes, as loops the compiler unrolls in place
/// (nalgebra's generic product stayed an out-of-line call here).
#[inline(always)]
fn mul<const R: usize, const K: usize, const C: usize>(
    a: &SMatrix<f64, R, K>,
    b: &SMatrix<f64, K, C>,
) -> SMatrix<f64, R, C> {
    let mut o = SMatrix::<f64, R, C>::zeros();
    for c in 0..C {
        for k in 0..K {
            let bkc = b[(k, c)];
            for r in 0..R {
                o[(r, c)] += a[(r, k)] * bkc;
            }
        }
    }
    o
}

/// `a·bᵀ`, as [`mul`].
#[inline(always)]
fn mul_t<const R: usize, const K: usize, const C: usize>(
    a: &SMatrix<f64, R, K>,
    b: &SMatrix<f64, C, K>,
) -> SMatrix<f64, R, C> {
    let mut o = SMatrix::<f64, R, C>::zeros();
    for c in 0..C {
        for k in 0..K {
            let bck = b[(c, k)];
            for r in 0..R {
                o[(r, c)] += a[(r, k)] * bck;
            }
        }
    }
    o
}

/// `a·bᵀ` where the result is known to be symmetric: the lower triangle,
/// mirrored (exactly symmetric output, 40 % fewer products at 4x4).
#[inline(always)]
fn mul_t_sym<const R: usize, const K: usize>(a: &SMatrix<f64, R, K>, b: &SMatrix<f64, R, K>) -> SMatrix<f64, R, R> {
    let mut o = SMatrix::<f64, R, R>::zeros();
    for c in 0..R {
        for r in c..R {
            let mut v = 0.0;
            for k in 0..K {
                v += a[(r, k)] * b[(c, k)];
            }
            o[(r, c)] = v;
            o[(c, r)] = v;
        }
    }
    o
}

impl<const M: usize> BlockJacobian<M> {
    /// The full (3+M)x(3+M) matrix; `D` must be 3 + M.
    pub fn to_matrix<const D: usize>(&self) -> SMatrix<f64, D, D> {
        assert_eq!(D, 3 + M);
        let mut j = SMatrix::<f64, D, D>::zeros();
        j.fixed_view_mut::<3, 3>(0, 0).copy_from(&self.t.unwrap_or_else(Mat3::identity));
        if let Some(a) = &self.a {
            j.fixed_view_mut::<3, M>(0, 3).copy_from(a);
        }
        j.fixed_view_mut::<M, M>(3, 3).copy_from(&self.b);
        j
    }

    /// `J C Jᵀ` block by block: with `C = [[P, Q], [Qᵀ, S]]`, `U = T Q + A S`,
    /// the blocks are `T P Tᵀ + A Qᵀ Tᵀ + U Aᵀ`, `U Bᵀ` and `B S Bᵀ` (162
    /// multiplications for 6D where the full product takes 432).
    pub fn sandwich<const D: usize>(&self, c: &SMatrix<f64, D, D>) -> SMatrix<f64, D, D> {
        assert_eq!(D, 3 + M);
        let p: Mat3 = fixed::block::<3, 3>(c, 0, 0);
        let q: SMatrix<f64, 3, M> = fixed::block::<3, M>(c, 0, 3);
        let s: SMatrix<f64, M, M> = fixed::block::<M, M>(c, 3, 3);
        let (tp, tq) = match &self.t {
            Some(t) => (mul(t, &p), mul(t, &q)),
            None => (p, q),
        };
        let (u, v) = match &self.a {
            Some(a) => (tq + mul(a, &s), tp + mul_t(a, &q)),
            None => (tq, tp),
        };
        // T P Tᵀ alone (A = 0) is symmetric; with A only the whole sum is.
        let mut tl = match (&self.t, &self.a) {
            (Some(t), None) => mul_t_sym(&v, t),
            (Some(t), Some(_)) => mul_t(&v, t),
            (None, _) => v,
        };
        if let Some(a) = &self.a {
            tl += mul_t(&u, a);
        }
        let tr = mul_t(&u, &self.b);
        let br = mul_t_sym(&mul(&self.b, &s), &self.b);
        let mut out = SMatrix::<f64, D, D>::zeros();
        out.fixed_view_mut::<3, 3>(0, 0).copy_from(&tl);
        out.fixed_view_mut::<3, M>(0, 3).copy_from(&tr);
        out.fixed_view_mut::<M, 3>(3, 0).copy_from(&tr.transpose());
        out.fixed_view_mut::<M, M>(3, 3).copy_from(&br);
        out
    }
}

/// `J_x C_x J_xᵀ + J_u C_u J_uᵀ` for a composition's Jacobian pair (shapes
/// `[[I, A], [0, B_x]]` and `[[R, 0], [0, B_u]]`) as generated straight-line
/// code (scripts/gen_compose_cov.py: every index constant, no loop overhead);
/// other shapes by blocks.
#[inline(always)]
pub fn composition_covariance<const M: usize, const D: usize>(
    jx: &BlockJacobian<M>,
    cx: &SMatrix<f64, D, D>,
    ju: &BlockJacobian<M>,
    cu: &SMatrix<f64, D, D>,
) -> SMatrix<f64, D, D> {
    if let (None, Some(a), Some(r), None) = (&jx.t, &jx.a, &ju.t, &ju.a) {
        let (a, bx, cx, r, bu, cu) =
            (a.as_slice(), jx.b.as_slice(), cx.as_slice(), r.as_slice(), ju.b.as_slice(), cu.as_slice());
        match M {
            3 => return fixed::from_cols::<D, D>(&compose_unrolled::compose_cov_6(a, bx, cx, r, bu, cu)),
            4 => return fixed::from_cols::<D, D>(&compose_unrolled::compose_cov_7(a, bx, cx, r, bu, cu)),
            _ => {}
        }
    }
    jx.sandwich(cx) + ju.sandwich(cu)
}

/// `J C Jᵀ` for `J = diag(I₃, H)` (the 6D ↔ 7D conversions, H = ∂q/∂ypr or
/// ∂ypr/∂q): `[[P, Q Hᵀ], [H Qᵀ, H S Hᵀ]]` for `C = [[P, Q], [Qᵀ, S]]`
/// (102 multiplications from 6D to 7D where the dense 7x6 product takes 546).
/// `DI` must be 3 + K and `DO` 3 + M.
#[inline(always)]
pub(crate) fn diag_sandwich<const K: usize, const M: usize, const DI: usize, const DO: usize>(
    c: &SMatrix<f64, DI, DI>,
    h: &SMatrix<f64, M, K>,
) -> SMatrix<f64, DO, DO> {
    assert!(DI == 3 + K && DO == 3 + M);
    let q: SMatrix<f64, 3, K> = fixed::block::<3, K>(c, 0, 3);
    let s: SMatrix<f64, K, K> = fixed::block::<K, K>(c, 3, 3);
    let tr = mul_t(&q, h);
    let br = mul_t_sym(&mul(h, &s), h);
    let mut out = SMatrix::<f64, DO, DO>::zeros();
    out.fixed_view_mut::<3, 3>(0, 0).copy_from(&c.fixed_view::<3, 3>(0, 0));
    out.fixed_view_mut::<3, M>(0, 3).copy_from(&tr);
    out.fixed_view_mut::<M, 3>(3, 0).copy_from(&tr.transpose());
    out.fixed_view_mut::<M, M>(3, 3).copy_from(&br);
    out
}

/// `J C Jᵀ` (MRPT `multiply_HCHt`).
#[inline]
pub fn sandwich<const R: usize, const C: usize>(j: &SMatrix<f64, R, C>, c: &SMatrix<f64, C, C>) -> SMatrix<f64, R, R> {
    j * c * j.transpose()
}

/// A covariance: symmetric within `COVARIANCE_TOLERANCE · max Cᵢᵢ` and positive
/// semi-definite within the same tolerance (every eigenvalue ≥ −tol·max Cᵢᵢ,
/// checked as: `C + tol·max Cᵢᵢ·I` has positive LDLᵀ pivots). The zero matrix
/// passes; a NaN or infinite entry fails.
#[inline]
pub fn check_covariance<const N: usize>(c: &SMatrix<f64, N, N>) -> Result<(), CovarianceError> {
    check_symmetric_psd(c, COVARIANCE_TOLERANCE)
}

/// An information matrix of a least-squares factor: [`check_covariance`]
/// with the tighter relative tolerance `INFORMATION_TOLERANCE`.
pub fn check_information<const N: usize>(c: &SMatrix<f64, N, N>) -> Result<(), CovarianceError> {
    check_symmetric_psd(c, INFORMATION_TOLERANCE)
}

/// Symmetric within `tolerance · max Cᵢᵢ` and `C + tolerance·max Cᵢᵢ·I`
/// positive definite (or C = 0).
#[inline(always)]
fn check_symmetric_psd<const N: usize>(c: &SMatrix<f64, N, N>, tolerance: f64) -> Result<(), CovarianceError> {
    if let Some(s) = rescaled_if_extreme(c) {
        return check_symmetric_psd(&s, tolerance);
    }
    let mut a = [[0.0f64; N]; N];
    if prepare(c, &mut a, tolerance)? && !ldlt_pivots_positive(&mut a) {
        return Err(CovarianceError::NotSymmetricPsd);
    }
    Ok(())
}

/// [`check_covariance`] of two matrices: both prepared, then factored; the two
/// factorizations are independent, so the processor overlaps them.
pub fn check_covariance_pair<const N: usize>(
    c1: &SMatrix<f64, N, N>,
    c2: &SMatrix<f64, N, N>,
) -> Result<(), CovarianceError> {
    if rescaled_if_extreme(c1).is_some() || rescaled_if_extreme(c2).is_some() {
        return check_covariance(c1).and(check_covariance(c2));
    }
    let (mut a, mut b) = ([[0.0f64; N]; N], [[0.0f64; N]; N]);
    let (la, lb) = (prepare(c1, &mut a, COVARIANCE_TOLERANCE)?, prepare(c2, &mut b, COVARIANCE_TOLERANCE)?);
    let (oa, ob) = (!la || ldlt_pivots_positive(&mut a), !lb || ldlt_pivots_positive(&mut b));
    if oa && ob { Ok(()) } else { Err(CovarianceError::NotSymmetricPsd) }
}

/// `c` scaled by the power of two that brings its largest diagonal entry to
/// [1, 2) when that entry is outside [1e-100, 1e100] (the scale-invariant
/// check: the products of the LDLᵀ would underflow or overflow), else `None`.
/// The scaling is exact (a subnormal entry scales up exactly); an entry that
/// is more than 2¹⁰⁷⁴ below the largest may round, far inside the tolerance.
#[inline(always)]
fn rescaled_if_extreme<const N: usize>(c: &SMatrix<f64, N, N>) -> Option<SMatrix<f64, N, N>> {
    let m = (0..N).fold(0.0f64, |m, i| m.max(c[(i, i)]));
    if !(m > 0.0 && m.is_finite()) || (1e-100..=1e100).contains(&m) {
        return None;
    }
    Some(scaled_to_unit(c, m))
}

#[cold]
#[inline(never)]
fn scaled_to_unit<const N: usize>(c: &SMatrix<f64, N, N>, m: f64) -> SMatrix<f64, N, N> {
    let e = crate::scale::exponent(m);
    c.map(|v| crate::scale::times_pow2(v, -e))
}

/// The checks of [`check_covariance`] short of the LDLᵀ; true when the LDLᵀ of
/// the shifted symmetric part, left in `a`, must settle it.
fn prepare<const N: usize>(
    c: &SMatrix<f64, N, N>,
    a: &mut [[f64; N]; N],
    tolerance: f64,
) -> Result<bool, CovarianceError> {
    let mut scale = 0.0f64;
    let mut bad = false;
    for i in 0..N {
        scale = scale.max(c[(i, i)]);
        a[i][i] = c[(i, i)];
    }
    let tol = tolerance * scale;
    // One pass over the strict lower triangle: symmetry, the symmetric part and
    // the Gershgorin row sums.
    let mut off = [0.0f64; N];
    // Written so that NaN and ±∞ entries fail too (a NaN fails every `<=`; an
    // infinite diagonal makes `scale` infinite).
    bad |= !(scale < f64::INFINITY);
    for j in 0..N {
        bad |= !(c[(j, j)] >= -tol);
        for i in j + 1..N {
            let (x, y) = (c[(i, j)], c[(j, i)]);
            bad |= !((x - y).abs() <= tol);
            let v = 0.5 * (x + y);
            a[i][j] = v;
            a[j][i] = v;
            off[i] += v.abs();
            off[j] += v.abs();
        }
    }
    if bad {
        return Err(CovarianceError::NotSymmetricPsd);
    }
    if scale == 0.0 {
        // All diagonal entries ≤ 0 and none below −0: PSD only if C = 0.
        return if c.iter().all(|v| *v == 0.0) { Ok(false) } else { Err(CovarianceError::NotSymmetricPsd) };
    }
    // Gershgorin: every eigenvalue of the shifted matrix is ≥ min over rows of
    // (aᵢᵢ + tol − Σⱼ≠ᵢ |aᵢⱼ|). That bound settles the common near-diagonal
    // covariance without the LDLᵀ, whose column-by-column divisions form a chain.
    let mut margin = f64::INFINITY;
    for i in 0..N {
        a[i][i] += tol;
        margin = margin.min(a[i][i] - off[i]);
    }
    Ok(margin <= 0.0)
}

/// LDLᵀ without pivoting of a symmetric matrix (right-looking: each pivot
/// updates the trailing lower triangle at once, so the next pivot is one
/// multiply-subtract after the division); true if every pivot is > 0
/// (Sylvester: positive definite).
fn ldlt_pivots_positive<const N: usize>(a: &mut [[f64; N]; N]) -> bool {
    ldlt_pivots(a).is_some()
}

/// The pivots of that LDLᵀ, or `None` at the first that is not > 0.
fn ldlt_pivots<const N: usize>(a: &mut [[f64; N]; N]) -> Option<[f64; N]> {
    // N = 6 and 7 (the pose covariances) as straight-line code with every
    // index constant (scripts/gen_ldlt.py), the same arithmetic: the loops
    // below, which the compiler keeps scalar with index arithmetic, serve
    // the other sizes.
    match N {
        6 => ldlt_unrolled::ldlt_pivots_6(a.as_flattened()).map(|p| core::array::from_fn(|i| p[i])),
        7 => ldlt_unrolled::ldlt_pivots_7(a.as_flattened()).map(|p| core::array::from_fn(|i| p[i])),
        _ => ldlt_pivots_loops(a),
    }
}

fn ldlt_pivots_loops<const N: usize>(a: &mut [[f64; N]; N]) -> Option<[f64; N]> {
    for j in 0..N {
        let d = a[j][j];
        // `!(d > 0)` also catches NaN.
        if !(d > 0.0) {
            return None;
        }
        let inv = 1.0 / d;
        let mut col = [0.0f64; N];
        for i in j + 1..N {
            col[i] = a[i][j];
        }
        for i in j + 1..N {
            let l = col[i] * inv;
            for k in j + 1..=i {
                a[i][k] -= l * col[k];
            }
        }
    }
    Some(core::array::from_fn(|j| a[j][j]))
}

/// A lower-triangular `L` with `L Lᵀ = C` for a covariance that passed
/// [`check_covariance`]: Cholesky, with a column whose pivot is within the
/// tolerance of zero set to zero (the semi-definite case).
pub fn cholesky_psd<const N: usize>(c: &SMatrix<f64, N, N>) -> SMatrix<f64, N, N> {
    let scale = (0..N).fold(0.0f64, |m, i| m.max(c[(i, i)]));
    let tol = COVARIANCE_TOLERANCE * scale;
    let mut l = SMatrix::<f64, N, N>::zeros();
    for j in 0..N {
        let mut djj = c[(j, j)];
        for k in 0..j {
            djj -= l[(j, k)] * l[(j, k)];
        }
        if djj <= tol {
            continue;
        }
        let ljj = djj.sqrt();
        l[(j, j)] = ljj;
        for i in j + 1..N {
            let mut v = c[(i, j)];
            for k in 0..j {
                v -= l[(i, k)] * l[(j, k)];
            }
            l[(i, j)] = v / ljj;
        }
    }
    l
}

/// The inverse of a symmetric positive-definite matrix (covariance ↔
/// information), symmetrized; `Singular` if it is not positive definite.
/// A Cholesky pivot below `SINGULAR_PIVOT_RATIO · Cᵢᵢ` (twelve digits lost) makes
/// the matrix singular: a rank-deficient covariance rounds to tiny positive
/// pivots, whose inverse would be finite garbage.
pub fn spd_inverse<const N: usize>(c: &SMatrix<f64, N, N>) -> Result<SMatrix<f64, N, N>, CovarianceError> {
    // Cholesky L Lᵀ = S, then M = L⁻¹ (lower triangular), then S⁻¹ = Mᵀ M from
    // its lower triangle: fixed-size loops (nalgebra's solve-based inverse took
    // 2x as long at 6x6).
    let l = cholesky_spd(&c.symmetric_part())?;
    let mut m = [[0.0f64; N]; N];
    for j in 0..N {
        m[j][j] = 1.0 / l[j][j];
        for i in j + 1..N {
            let mut v = 0.0;
            for k in j..i {
                v -= l[i][k] * m[k][j];
            }
            m[i][j] = v / l[i][i];
        }
    }
    let mut inv = SMatrix::<f64, N, N>::zeros();
    for j in 0..N {
        for i in j..N {
            let mut v = 0.0;
            for row in &m[i..] {
                v += row[i] * row[j];
            }
            inv[(i, j)] = v;
            inv[(j, i)] = v;
        }
    }
    if inv.iter().all(|v| v.is_finite()) { Ok(inv) } else { Err(CovarianceError::Singular) }
}

/// `dᵀ C⁻¹ d` for a symmetric positive-definite `C` (Mahalanobis), by a
/// Cholesky factorization and one forward substitution instead of the inverse;
/// `Singular` under the same pivot test as [`spd_inverse`].
pub fn spd_quadratic_form<const N: usize>(
    c: &SMatrix<f64, N, N>,
    d: &nalgebra::SVector<f64, N>,
) -> Result<f64, CovarianceError> {
    let l = cholesky_spd(&c.symmetric_part())?;
    let q: f64 = forward_substitute(&l, |j| d[j]).iter().map(|v| v * v).sum();
    if q.is_finite() { Ok(q) } else { Err(CovarianceError::Singular) }
}

/// y with L·y = d for a lower-triangular `l` (Cholesky's), d(j) the j-th entry.
#[inline(always)]
fn forward_substitute<const N: usize>(l: &[[f64; N]; N], d: impl Fn(usize) -> f64) -> [f64; N] {
    let mut y = [0.0f64; N];
    for j in 0..N {
        let mut v = d(j);
        for (lk, yk) in l[j][..j].iter().zip(&y[..j]) {
            v -= lk * yk;
        }
        y[j] = v / l[j][j];
    }
    y
}

/// Whether λ_min(S) > `ratio`·λ_max(S) is certain for a symmetric `S`
/// without its eigenvalues: `S` positive definite (Cholesky) and
/// 1/tr(S⁻¹) > ratio·tr(S), as λ_min ≥ 1/tr(S⁻¹) and λ_max ≤ tr(S). False
/// says nothing (the eigenvalues then decide).
pub fn eigenvalue_ratio_above<const N: usize>(s: &SMatrix<f64, N, N>, ratio: f64) -> bool {
    cholesky_spd(s).is_ok_and(|l| factor_ratio_above(&l, s, ratio))
}

/// [`eigenvalue_ratio_above`] from `S`'s Cholesky factor `l`.
fn factor_ratio_above<const N: usize>(l: &[[f64; N]; N], s: &SMatrix<f64, N, N>, ratio: f64) -> bool {
    // tr(S⁻¹) = ‖L⁻¹‖²_F: the columns of L⁻¹ by forward substitution.
    let mut tr_inv = 0.0;
    for k in 0..N {
        tr_inv += forward_substitute(l, |j| if j == k { 1.0 } else { 0.0 }).iter().map(|v| v * v).sum::<f64>();
    }
    let tr = (0..N).map(|i| s[(i, i)]).sum::<f64>();
    tr_inv.is_finite() && tr.is_finite() && 1.0 / tr_inv > ratio * tr
}

/// MRPT `normalPDF(d, C, scaled)`: `exp(−½ dᵀC⁻¹d)`, divided by
/// `√((2π)ᴺ det C)` unless `scaled` (MRPT's `evaluateNormalizedPDF`, at most
/// 1); `Singular` when `C` is not positive definite.
pub fn normal_pdf<const N: usize>(
    c: &SMatrix<f64, N, N>,
    d: &nalgebra::SVector<f64, N>,
    scaled: bool,
) -> Result<f64, CovarianceError> {
    normal_pdf_of_factor(&cholesky_spd(&c.symmetric_part())?, d, scaled)
}

/// [`normal_pdf`] from the Cholesky factor `l` of C's symmetric part.
fn normal_pdf_of_factor<const N: usize>(
    l: &[[f64; N]; N],
    d: &nalgebra::SVector<f64, N>,
    scaled: bool,
) -> Result<f64, CovarianceError> {
    let log_det = 2.0 * ln_product((0..N).map(|j| l[j][j]));
    let q: f64 = forward_substitute(l, |j| d[j]).iter().map(|v| v * v).sum();
    let e = -0.5 * q;
    if scaled {
        return Ok(e.exp());
    }
    Ok((e - 0.5 * (N as f64 * (2.0 * core::f64::consts::PI).ln() + log_det)).exp())
}

/// MRPT `getCovarianceEntropy`: `½(N + N·ln 2π + ln max(det C, ε))`, ε the
/// double epsilon (MRPT's floor for a singular covariance); ln det C from the
/// pivots, so that a determinant beyond the double range stays finite.
pub fn covariance_entropy<const N: usize>(c: &SMatrix<f64, N, N>) -> f64 {
    entropy_of_log_det::<N>(log_determinant(c))
}

fn entropy_of_log_det<const N: usize>(log_det: Option<f64>) -> f64 {
    let n = N as f64;
    let floor = f64::EPSILON.ln();
    let log_det = log_det.map_or(floor, |l| l.max(floor));
    0.5 * (n + n * (2.0 * core::f64::consts::PI).ln() + log_det)
}

/// The smallest pivot, relative to the largest diagonal entry, for which
/// [`checked_covariance_entropy`] takes ln det C from the LDLᵀ.
const WELL_CONDITIONED: f64 = 1e-3;

/// [`check_covariance`], then [`covariance_entropy`], from one factorization
/// where C is exactly symmetric and well conditioned: its LDLᵀ without a
/// shift then has every pivot above `WELL_CONDITIONED` of C's largest
/// diagonal entry (far above the check's tolerance, so C + tolerance·I passes
/// the check too), and ln det C is the logarithm of the pivots' product, equal
/// to the pivoted LU's to rounding. Any other C takes the two steps.
pub fn checked_covariance_entropy<const N: usize>(c: &SMatrix<f64, N, N>) -> Result<f64, CovarianceError> {
    if rescaled_if_extreme(c).is_none() {
        let mut a = [[0.0f64; N]; N];
        if prepare(c, &mut a, COVARIANCE_TOLERANCE).is_ok() {
            let scale = (0..N).fold(0.0f64, |m, i| m.max(c[(i, i)]));
            let mut exact = true;
            for i in 0..N {
                a[i][i] = c[(i, i)];
                for k in 0..i {
                    exact &= c[(i, k)] == c[(k, i)];
                }
            }
            // Pivots within WELL_CONDITIONED of the largest diagonal entry:
            // then LDLᵀ's and the pivoted LU's ln det agree to rounding.
            let floor = WELL_CONDITIONED * scale;
            if exact
                && scale > 0.0
                && let Some(d) = ldlt_pivots(&mut a).filter(|d| d.iter().all(|v| *v > floor))
            {
                return Ok(entropy_of_log_det::<N>(Some(ln_product(d))));
            }
        }
    }
    check_covariance(c)?;
    Ok(covariance_entropy(c))
}

/// ln det C by Gaussian elimination with partial pivoting (as Eigen's LU),
/// the logarithm of the pivots' product ([`ln_product`]); `None` when
/// det C ≤ 0.
fn log_determinant<const N: usize>(c: &SMatrix<f64, N, N>) -> Option<f64> {
    // Scaled by the power of two 2^e of its largest entry (exact), so that no
    // step overflows: ln det C = ln det(C/2^e) + N·e·ln 2. (A NaN entry
    // makes `top` NaN.)
    let top = c.iter().fold(0.0f64, |m, v| if v.abs() > m || v.is_nan() { v.abs() } else { m });
    if top == 0.0 || !top.is_finite() {
        return None;
    }
    let e = crate::scale::exponent(top);
    // Rows of C/2^e: a row swap moves one array element.
    let mut a: [[f64; N]; N] =
        core::array::from_fn(|i| core::array::from_fn(|k| crate::scale::times_pow2(c[(i, k)], -e)));
    let mut negative = false;
    let mut pivots = [0.0f64; N];
    for j in 0..N {
        let p = (j..N).fold(j, |m, i| if a[i][j].abs() > a[m][j].abs() { i } else { m });
        let pivot = a[p][j];
        if pivot == 0.0 {
            return None;
        }
        if p != j {
            a.swap(p, j);
            negative = !negative;
        }
        negative ^= pivot < 0.0;
        pivots[j] = pivot;
        let row = a[j];
        for r in a.iter_mut().skip(j + 1) {
            let f = r[j] / pivot;
            for k in j + 1..N {
                r[k] -= f * row[k];
            }
        }
    }
    if negative { None } else { Some(N as f64 * e as f64 * core::f64::consts::LN_2 + ln_product(pivots)) }
}

/// ln ∏|vᵢ| of nonzero finite values with one logarithm: the product kept
/// as a mantissa in [1, 2) and a power of two, so that it neither overflows
/// nor underflows (each step rounds once, as a sum of logarithms would).
fn ln_product(values: impl IntoIterator<Item = f64>) -> f64 {
    use crate::scale::{exponent, times_pow2};
    let (mut m, mut e) = (1.0f64, 0i32);
    for v in values {
        let a = v.abs();
        let k = exponent(a);
        m *= times_pow2(a, -k);
        let j = exponent(m);
        m = times_pow2(m, -j);
        e += k + j;
    }
    m.ln() + f64::from(e) * core::f64::consts::LN_2
}

/// The Cholesky factor `L` (`L Lᵀ = S`, row-indexed `l[i][j]`, i ≥ j) of a
/// symmetric `S`; `Singular` when a pivot is not above `SINGULAR_PIVOT_RATIO · Sⱼⱼ`.
fn cholesky_spd<const N: usize>(s: &SMatrix<f64, N, N>) -> Result<[[f64; N]; N], CovarianceError> {
    let mut l = [[0.0f64; N]; N];
    for j in 0..N {
        let mut djj = s[(j, j)];
        for v in &l[j][..j] {
            djj -= v * v;
        }
        if !(djj > SINGULAR_PIVOT_RATIO * s[(j, j)]) {
            return Err(CovarianceError::Singular);
        }
        let ljj = djj.sqrt();
        l[j][j] = ljj;
        for i in j + 1..N {
            let mut v = s[(i, j)];
            for (lik, ljk) in l[i][..j].iter().zip(&l[j][..j]) {
                v -= lik * ljk;
            }
            l[i][j] = v / ljj;
        }
    }
    Ok(l)
}

/// [`psd_pseudo_inverse`] of a 7D quaternion-pose covariance or information
/// `c` whose mean has the quaternion `q`, by one Cholesky factorization where
/// that gives the same matrix:
/// - `c·n` rounding noise for `n = [0; q/‖q‖]` (every 7D matrix propagated
///   with `J_norm`, and their pseudo-inverses): `P (c + s·nnᵀ)⁻¹ P`,
///   `P = I − nnᵀ`, `s = tr c / 6` (for `c·n = 0`, `(c + s·nnᵀ)⁻¹ = c⁺ + nnᵀ/s`);
/// - otherwise `c⁻¹` (MRPT's inverse) when `c` is positive definite.
///
/// Each only when `M` (`c + s·nnᵀ` or `c`) is conditioned so that the
/// eigenvalue threshold of [`psd_pseudo_inverse`] keeps every eigenvalue off
/// `n`: `1/‖M⁻¹‖_F > COVARIANCE_TOLERANCE · tr c` (`1/‖M⁻¹‖_F ≤ λ_min(M)`,
/// `tr c ≥ λ_max(c)`), and, on the first path, `c·n` too small to move the
/// result (`2‖c·n‖·‖M⁻¹‖_F ≤ 10⁻¹⁰`, Wedin's bound); else the eigendecomposition.
pub fn quat_pose_pseudo_inverse(c: &Mat7, q: &crate::Quaternion) -> Mat7 {
    by_cholesky(&c.symmetric_part(), q).unwrap_or_else(|| psd_pseudo_inverse(c))
}

/// [`quat_pose_pseudo_inverse`]'s Cholesky paths; `None` sends `c` to the
/// eigendecomposition.
fn by_cholesky(c: &Mat7, q: &crate::Quaternion) -> Option<Mat7> {
    let tr = c.trace();
    let nq = q.norm();
    if !((1e-100..=1e100).contains(&tr) && nq > 0.0 && nq.is_finite()) {
        return None;
    }
    let n = [0.0, 0.0, 0.0, q.r / nq, q.x / nq, q.y / nq, q.z / nq];
    let cn: [f64; 7] = std::array::from_fn(|i| (3..7).map(|k| c[(i, k)] * n[k]).sum());
    let cn_norm = cn.iter().map(|v| v * v).sum::<f64>().sqrt();
    let null = cn_norm <= 1e-12 * tr;
    let m = if null { c + Mat7::from_fn(|i, j| (tr / 6.0) * n[i] * n[j]) } else { *c };
    let inv = spd_inverse(&m).ok()?;
    let inv_norm = inv.norm();
    let conditioned = COVARIANCE_TOLERANCE * tr * inv_norm < 1.0;
    let unmoved = !null || 2.0 * cn_norm * inv_norm <= 1e-10;
    (conditioned && unmoved).then(|| if null { project_out(&inv, &n) } else { inv })
}

/// `P X P`, `P = I − nnᵀ` (`n` unit), for a symmetric `X`:
/// `X − n yᵀ − y nᵀ + (nᵀy) nnᵀ` with `y = X n`.
fn project_out(x: &Mat7, n: &[f64; 7]) -> Mat7 {
    let y: [f64; 7] = std::array::from_fn(|i| (0..7).map(|k| x[(i, k)] * n[k]).sum());
    let a: f64 = (0..7).map(|k| n[k] * y[k]).sum();
    Mat7::from_fn(|i, j| x[(i, j)] - n[i] * y[j] - y[i] * n[j] + a * n[i] * n[j]).symmetric_part()
}

/// The Moore–Penrose pseudo-inverse of a symmetric PSD matrix: eigenvalues
/// below `COVARIANCE_TOLERANCE · λ_max` count as zero. For a 7D quaternion-pose
/// covariance of rank 6 (every one propagated with `J_norm`) it is the
/// information on the unit-quaternion tangent, with none along `q`.
pub fn psd_pseudo_inverse(c: &Mat7) -> Mat7 {
    let e = nalgebra::SymmetricEigen::new(c.symmetric_part());
    let top = e.eigenvalues.iter().fold(0.0f64, |m, v| m.max(*v));
    let inv = e.eigenvalues.map(|v| if v > COVARIANCE_TOLERANCE * top { 1.0 / v } else { 0.0 });
    let m = e.eigenvectors * Mat7::from_diagonal(&inv) * e.eigenvectors.transpose();
    m.symmetric_part()
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::Pose3D;

    /// A fixed-seed uniform draw in [-1, 1).
    fn uniform(s: &mut u64) -> f64 {
        *s = s.wrapping_mul(6364136223846793005).wrapping_add(1442695040888963407);
        (*s >> 11) as f64 * (2.0 / 9007199254740992.0) - 1.0
    }

    /// A random SPD 6x6 with standard deviations `sd` and random correlations.
    fn cov6(s: &mut u64, sd: f64) -> Mat6 {
        let a = Mat6::from_fn(|_, _| uniform(s));
        (a * a.transpose() + Mat6::identity() * 0.5) * (sd * sd)
    }

    /// `quat_pose_pseudo_inverse` is `psd_pseudo_inverse` to rounding, by
    /// Cholesky on the 7D matrices propagated from 6D ones (rank 6, null
    /// along the quaternion), their pseudo-inverses and full-rank ones; the
    /// eigendecomposition on the rest (rank 5 at gimbal lock, indefinite,
    /// condition above 1e9, zero).
    #[test]
    fn quat_pose_pseudo_inverse_is_the_eigendecomposition_s() {
        let mut s = 341u64;
        let (mut by_factor, mut by_eigen, mut worst) = (0, 0, 0.0f64);
        for i in 0..600 {
            let w: [f64; 6] = std::array::from_fn(|_| uniform(&mut s) * 3.0);
            let mean = Pose3D::from_xyz_ypr(
                w[0],
                w[1],
                w[2],
                w[3],
                if i % 10 == 0 { std::f64::consts::FRAC_PI_2 } else { w[4] / 2.0 },
                w[5],
            );
            let sd = [1.0, 1e-3, 1e3, 1e-40][i % 4];
            let g = pose3d_to_quat(&Pose3DGaussian { mean, cov: cov6(&mut s, sd) }, Conversion::Linear);
            let (c, q) = (g.cov, g.mean.q);
            let c_pinv = psd_pseudo_inverse(&c);
            let v: [f64; 7] = std::array::from_fn(|_| uniform(&mut s));
            let vv = Mat7::from_fn(|a, b| v[a] * v[b]);
            let cases = [
                // At pitch ±90° the 6D → 7D Jacobian has rank 2 on the angles: rank 5.
                (c, i % 10 != 0),
                (c_pinv, true),
                (c + Mat7::identity() * (0.1 * c.trace()), true),
                (c - vv * (1.0 / (vv * c_pinv).trace()), false), // indefinite (v ∉ range c)
                (c + vv * (1e-11 * c.trace()), false),           // cond > 1e9
                (Mat7::zeros(), false),
            ];
            for (k, (m, factored)) in cases.into_iter().enumerate() {
                let fast = by_cholesky(&m.symmetric_part(), &q);
                let exact = psd_pseudo_inverse(&m);
                let got = quat_pose_pseudo_inverse(&m, &q);
                // The eigendecomposition's pseudo-inverse (k = 1) is null along q
                // only to its own rounding, and c + 1e-11·vvᵀ (k = 4) nearly so
                // where v ⊥ q: either path.
                if k != 1 && k != 4 {
                    assert_eq!(fast.is_some(), factored, "case {i}/{k}");
                }
                if fast.is_some() {
                    by_factor += 1;
                } else {
                    by_eigen += 1;
                }
                let scale = exact.amax().max(f64::MIN_POSITIVE);
                let e = (got - exact).amax() / scale;
                worst = worst.max(e);
                assert!(e <= 1e-9, "case {i}/{k}: {e:e}");
            }
        }
        assert!(by_factor >= 1500 && by_eigen >= 1500, "{by_factor} {by_eigen}");
        eprintln!("worst relative difference {worst:e}");
    }
}
