//! Matrix calculus of tutorial §7 and the on-manifold Jacobians of §10 (MRPT
//! `Lie::SE<3>::jacob_*`). A pose is the 12-vector vec([R | t]) (column-major:
//! r11 r21 r31 r12 … r33 t1 t2 t3); ε = (t, ω) is a tangent vector.
#![forbid(unsafe_code)]

use crate::geometry::fixed;
use crate::so3::{self, hat};
use crate::{Mat3, Mat3x6, Pose3D, Vec3};

pub type Vec12 = nalgebra::SVector<f64, 12>;
pub type Mat12 = nalgebra::SMatrix<f64, 12, 12>;
pub type Mat12x6 = nalgebra::SMatrix<f64, 12, 6>;
pub type Mat3x12 = nalgebra::SMatrix<f64, 3, 12>;
pub type Mat6x12 = nalgebra::SMatrix<f64, 6, 12>;
pub type Mat6 = crate::se3::Mat6;

/// vec([R | t]) (tutorial §7.1; MRPT `getAs12Vector` / `asManifoldVector`).
pub fn vec12(p: &Pose3D) -> Vec12 {
    Vec12::from_fn(|i, _| if i < 9 { p.rot[(i % 3, i / 3)] } else { p.t[i - 9] })
}

/// The pose of a 12-vector (MRPT `setFrom12Vector`); not checked for orthonormality.
pub fn from_vec12(v: &Vec12) -> Pose3D {
    Pose3D::from_rotation_translation(Mat3::from_fn(|r, c| v[3 * c + r]), Vec3::new(v[9], v[10], v[11]))
}

/// vec(M) of a row-major `rows`×`cols` matrix `m` into `out` (column-major
/// stacking, tutorial eq. 7.1). `out.len()` must be `rows·cols`.
pub fn vec(m: &[f64], rows: usize, cols: usize, out: &mut [f64]) {
    for c in 0..cols {
        for r in 0..rows {
            out[c * rows + r] = m[r * cols + c];
        }
    }
}

/// Kronecker product A ⊗ B of row-major matrices (tutorial eq. 7.2) into the
/// row-major (ra·rb)×(ca·cb) `out`.
pub fn kronecker(a: &[f64], ra: usize, ca: usize, b: &[f64], rb: usize, cb: usize, out: &mut [f64]) {
    let cols = ca * cb;
    for i in 0..ra {
        for j in 0..ca {
            for k in 0..rb {
                for l in 0..cb {
                    out[(i * rb + k) * cols + j * cb + l] = a[i * ca + j] * b[k * cb + l];
                }
            }
        }
    }
}

/// The transposition permutation T(m,n), `vec(Aᵀ) = T(m,n)·vec(A)` for an m×n
/// A (tutorial eq. 7.3), row-major (mn)×(mn) into `out`.
pub fn transposition_permutation(m: usize, n: usize, out: &mut [f64]) {
    let k = m * n;
    out[..k * k].iter_mut().for_each(|v| *v = 0.0);
    // vec(A)[c·m + r] = A[r][c] = Aᵀ[c][r] = vec(Aᵀ)[r·n + c].
    for r in 0..m {
        for c in 0..n {
            out[(r * n + c) * k + c * m + r] = 1.0;
        }
    }
}

fn homogeneous_col(p: &Pose3D, c: usize) -> [f64; 4] {
    if c < 3 { [p.rot[(0, c)], p.rot[(1, c)], p.rot[(2, c)], 0.0] } else { [p.t.x, p.t.y, p.t.z, 1.0] }
}

/// ∂vec(A·B)/∂vec(A) = T_Bᵀ ⊗ I₃ (12x12, tutorial eq. 7.11; MRPT `jacob_dAB_dA`).
#[inline]
pub fn jacob_dab_da(_a: &Pose3D, b: &Pose3D) -> Mat12 {
    let mut j = Mat12::zeros();
    for r in 0..4 {
        let bc = homogeneous_col(b, r);
        for (c, bcr) in bc.iter().enumerate() {
            for q in 0..3 {
                j[(3 * r + q, 3 * c + q)] = *bcr;
            }
        }
    }
    j
}

/// ∂vec(A·B)/∂vec(B) = I₄ ⊗ R_A (12x12, tutorial eq. 7.12; MRPT `jacob_dAB_dB`).
#[inline]
pub fn jacob_dab_db(a: &Pose3D, _b: &Pose3D) -> Mat12 {
    let mut j = Mat12::zeros();
    for k in 0..4 {
        j.fixed_view_mut::<3, 3>(3 * k, 3 * k).copy_from(&a.rot);
    }
    j
}

/// ∂(A ⊕ p)/∂vec(A) = (pᵀ 1) ⊗ I₃ (3x12, tutorial eq. 7.14); ∂/∂p is R_A (7.13).
#[inline]
pub fn jacob_dap_da(p: &Vec3) -> Mat3x12 {
    let ph = [p.x, p.y, p.z, 1.0];
    let mut j = Mat3x12::zeros();
    for (c, v) in ph.iter().enumerate() {
        j.fixed_view_mut::<3, 3>(0, 3 * c).copy_from(&(Mat3::identity() * *v));
    }
    j
}

/// ∂vec(A⁻¹)/∂vec(A) = [[T₃,₃, 0₉ₓ₃], [I₃ ⊗ (−t_Aᵀ), −R_Aᵀ]] (12x12, tutorial
/// eq. 7.15 as corrected).
#[inline]
pub fn jacob_dinv_da(a: &Pose3D) -> Mat12 {
    let mut j = Mat12::zeros();
    for r in 0..3 {
        for c in 0..3 {
            j[(3 * r + c, 3 * c + r)] = 1.0;
        }
    }
    for i in 0..3 {
        for k in 0..3 {
            j[(9 + i, 3 * i + k)] = -a.t[k];
        }
    }
    j.fixed_view_mut::<3, 3>(9, 9).copy_from(&(-a.rot.transpose()));
    j
}

/// ∂(p ⊖ A)/∂vec(A) = [I₃ ⊗ (p − t_A)ᵀ | −R_Aᵀ] (3x12, tutorial eq. 7.18);
/// ∂/∂p is R_Aᵀ (7.16).
#[inline]
pub fn jacob_dpa_da(a: &Pose3D, p: &Vec3) -> Mat3x12 {
    let d = p - a.t;
    let mut j = Mat3x12::zeros();
    for i in 0..3 {
        for k in 0..3 {
            j[(i, 3 * i + k)] = d[k];
        }
    }
    j.fixed_view_mut::<3, 3>(0, 9).copy_from(&(-a.rot.transpose()));
    j
}

/// ∂vec(e^ε)/∂ε at ε = 0 (12x6, tutorial eq. 10.10; MRPT `jacob_dexpe_de(0)`).
#[inline]
pub fn jacob_dexpe_de() -> Mat12x6 {
    jacob_dexped_de(&Pose3D::identity())
}

/// ∂vec(e^ε·D)/∂ε at 0, left increment (12x6, tutorial eq. 10.15; MRPT
/// `jacob_dexpeD_de`): blocks [0 | −\[d_ci\]×] and [I₃ | −\[t_D\]×].
#[inline]
pub fn jacob_dexped_de(d: &Pose3D) -> Mat12x6 {
    let mut j = Mat12x6::zeros();
    for i in 0..3 {
        let col: Vec3 = fixed::column(&d.rot, i);
        j.fixed_view_mut::<3, 3>(3 * i, 3).copy_from(&(-hat(&col)));
    }
    j.fixed_view_mut::<3, 3>(9, 0).copy_from(&Mat3::identity());
    j.fixed_view_mut::<3, 3>(9, 3).copy_from(&(-hat(&d.t)));
    j
}

/// ∂vec(D·e^ε)/∂ε at 0, right increment (12x6, tutorial eq. 10.18–10.19 as
/// corrected; MRPT `jacob_dDexpe_de`): blocks [0 | −R_D\[e_i\]×] and [R_D | 0].
#[inline]
pub fn jacob_ddexpe_de(d: &Pose3D) -> Mat12x6 {
    // −R_D[e_i]× column by column: [e_i]× e_j = e_i × e_j, so its columns are
    // R_D's columns, negated or zero (no products).
    let c = |k: usize| -> Vec3 { fixed::column(&d.rot, k) };
    let blocks = [[None, Some(-c(2)), Some(c(1))], [Some(c(2)), None, Some(-c(0))], [Some(-c(1)), Some(c(0)), None]];
    let mut j = Mat12x6::zeros();
    for (i, cols) in blocks.iter().enumerate() {
        for (k, col) in cols.iter().enumerate() {
            if let Some(v) = col {
                j.fixed_view_mut::<3, 1>(3 * i, 3 + k).copy_from(v);
            }
        }
    }
    j.fixed_view_mut::<3, 3>(9, 0).copy_from(&d.rot);
    j
}

/// ∂vec(A·e^ε·D)/∂ε at 0 (12x6, tutorial eq. 10.26–10.28; MRPT `jacob_dAexpeD_de`):
/// blocks [0 | −R_A\[d_ci\]×] and [R_A | −R_A\[t_D\]×].
#[inline]
pub fn jacob_daexped_de(a: &Pose3D, d: &Pose3D) -> Mat12x6 {
    let mut j = jacob_dexped_de(d);
    for k in 0..4 {
        let block = a.rot * j.fixed_view::<3, 6>(3 * k, 0);
        j.fixed_view_mut::<3, 6>(3 * k, 0).copy_from(&block);
    }
    j
}

/// ∂(e^ε ⊕ D ⊕ p)/∂ε at 0 = [I₃ | −[D ⊕ p]×] (3x6, tutorial eq. 10.20–10.23).
#[inline]
pub fn jacob_dexpedp_de(d: &Pose3D, p: &Vec3) -> Mat3x6 {
    let mut j = Mat3x6::zeros();
    d.compose_point(p, None, None, Some(&mut j), false);
    j
}

/// ∂(p ⊖ (e^ε ⊕ D))/∂ε at 0 = [−R_Dᵀ | R_Dᵀ\[p\]×] (3x6, tutorial eq. 10.24–10.25,
/// left increment; MRPT's `inverseComposePoint` `df_dse3` is the right one).
#[inline]
pub fn jacob_dp_inv_expd_de(d: &Pose3D, p: &Vec3) -> Mat3x6 {
    let rt = d.rot.transpose();
    let mut j = Mat3x6::zeros();
    j.fixed_view_mut::<3, 3>(0, 0).copy_from(&(-rt));
    j.fixed_view_mut::<3, 3>(0, 3).copy_from(&(rt * hat(p)));
    j
}

/// ∂(A ⊕ e^ε ⊕ D ⊕ p)/∂ε at 0 = R_A·[I₃ | −[D ⊕ p]×] (3x6, tutorial eq. 10.29–10.30).
#[inline]
pub fn jacob_daexpedp_de(a: &Pose3D, d: &Pose3D, p: &Vec3) -> Mat3x6 {
    a.rot * jacob_dexpedp_de(d, p)
}

/// ∂(p ⊖ (A ⊕ e^ε ⊕ D))/∂ε at 0 = [−R_Dᵀ | R_Dᵀ[p ⊖ A]×] (3x6, tutorial eq.
/// 10.31–10.32 as corrected: t_AD and R(A) in the second factor).
#[inline]
pub fn jacob_dp_inv_aexpd_de(a: &Pose3D, d: &Pose3D, p: &Vec3) -> Mat3x6 {
    jacob_dp_inv_expd_de(d, &a.inverse_compose_point(p, None, None, None))
}

/// ∂ pseudo-log(P)/∂vec(P) (6x12, MRPT `SE<3>::jacob_dlogv_dv`):
/// rows t = [0₃ₓ₉ I₃], rows ω = [eq. 10.11 (3x9) | 0].
#[inline]
pub fn jacob_dlogv_dv(p: &Pose3D) -> Mat6x12 {
    let mut j = Mat6x12::zeros();
    j.fixed_view_mut::<3, 3>(0, 9).copy_from(&Mat3::identity());
    j.fixed_view_mut::<3, 9>(3, 0).copy_from(&so3::jacob_dlogv_dv(&p.rot));
    j
}

/// MRPT `SE<3>::jacob_dDinvP1invP2_de1e2(Dinv, P1, P2)`: the 6x6 derivatives of
/// pseudo-log(D⁻¹·(P1·e^ε₁)⁻¹·(P2·e^ε₂)) with respect to ε₁ and ε₂ at 0 (right
/// increments on P1 and P2; the first argument is D⁻¹). With M = D⁻¹P1⁻¹P2:
/// J₂ = dlog(M)·∂vec(M e^ε)/∂ε and J₁ = −dlog(M)·∂vec(D⁻¹ e^ε P1⁻¹P2)/∂ε.
#[inline]
pub fn jacob_ddinvp1invp2_de1e2(dinv: &Pose3D, p1: &Pose3D, p2: &Pose3D) -> (Mat6, Mat6) {
    let p1ip2 = p2.inverse_compose(p1);
    let m = dinv.compose(&p1ip2);
    let dlog = jacob_dlogv_dv(&m);
    let j2 = dlog * jacob_ddexpe_de(&m);
    let j1 = -(dlog * jacob_daexped_de(dinv, &p1ip2));
    (j1, j2)
}
