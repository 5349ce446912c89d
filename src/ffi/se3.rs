//! Exports for SE(3) (tutorial §9–10; MRPT `Lie::SE<3>`). Poses are
//! `rigid_pose3d`; tangent vectors ξ = (t, ω) are 6 doubles, translation first.

use super::guard::{
    FfiResult, away_from_2pi_k, exact_matrix_out, finite_out, guard, input, matrix_out, output, pass, read_finite,
    read_matrix, required, rotation_vector, write, write_block_diagonal,
};
use super::status::rigid_status;
use super::types::{read_point, read_pose3d, rigid_point3d, rigid_pose3d};
use crate::Pose3D;
use crate::geometry::fixed;
use crate::jacobians as jac;
use crate::se3::{self, Vec6};

unsafe fn xi_in(xi: *const f64) -> FfiResult<Vec6> {
    let xi = input!(read_finite::<6>(xi)?);
    rotation_vector(&xi[3..])?;
    Ok(Vec6::from(xi))
}

/// Writes the pose of an exponential: R = e^[ω]× of a checked ω has entries
/// in [−1, 1], so its translation is the only check (NOT_REPRESENTABLE).
unsafe fn pose_out(out: *mut rigid_pose3d, f: impl FnOnce() -> FfiResult<Pose3D>) -> rigid_status {
    guard(|| {
        required(out)?;
        let p = rigid_pose3d::from_core(&f()?);
        finite_out(&[p.x, p.y, p.z])?;
        output!(write(out, p));
        Ok(())
    })
}

/// `out` (4x4) = ξ^ = [[ω]× t; 0 0] (tutorial eq. 9.21). Statuses: OK,
/// NULL_ARGUMENT, NON_FINITE.
///
/// \ingroup lie
#[must_use]
#[unsafe(no_mangle)]
pub unsafe extern "C" fn rigid_se3_hat(xi: *const f64, out: *mut f64) -> rigid_status {
    exact_matrix_out(out, || Ok(se3::hat(&Vec6::from(input!(read_finite::<6>(xi)?)))))
}

/// `out` (6) = (m₀₃, m₁₃, m₂₃, [½(W − Wᵀ)]∇) of the row-major 4x4 `m`, W its
/// top-left 3x3. Statuses: OK, NULL_ARGUMENT, NON_FINITE, NOT_REPRESENTABLE.
///
/// \ingroup lie
#[must_use]
#[unsafe(no_mangle)]
pub unsafe extern "C" fn rigid_se3_vee(m: *const f64, out: *mut f64) -> rigid_status {
    matrix_out(out, || {
        let mut m = input!(read_matrix::<4, 4>(m)?);
        let w = fixed::block::<3, 3>(&m, 0, 0);
        m.fixed_view_mut::<3, 3>(0, 0).copy_from(&((w - w.transpose()) * 0.5));
        Ok(se3::vee(&m))
    })
}

/// `out` = e^ξ = [e^[ω]×, V(ω)·t; 0 1], the true exponential of SE(3)
/// (tutorial eq. 9.23–9.24). Statuses: OK, NULL_ARGUMENT, NON_FINITE, INVALID_ARGUMENT,
/// NOT_REPRESENTABLE.
///
/// \ingroup lie
#[must_use]
#[unsafe(no_mangle)]
pub unsafe extern "C" fn rigid_se3_exp(xi: *const f64, out: *mut rigid_pose3d) -> rigid_status {
    output!(pose_out(out, || Ok(se3::exp(&xi_in(xi)?))))
}

/// `out` (6) = log(p) = (V⁻¹(ω)·t, ω) with ω = log R (tutorial eq. 9.25–9.27,
/// robust at θ → 0 and θ → π). Statuses: OK, NULL_ARGUMENT, NON_FINITE, NOT_A_ROTATION,
/// INVALID_ARGUMENT, NOT_REPRESENTABLE.
///
/// \ingroup lie
#[must_use]
#[unsafe(no_mangle)]
pub unsafe extern "C" fn rigid_se3_log(p: *const rigid_pose3d, out: *mut f64) -> rigid_status {
    matrix_out(out, || Ok(se3::log(&input!(read_pose3d(p)?))))
}

/// `out` = (e^[ω]×, t): MRPT's `Lie::SE<3>::exp`, the translation passed through
/// (not the exponential of SE(3)). Statuses: OK, NULL_ARGUMENT, NON_FINITE, INVALID_ARGUMENT.
///
/// \ingroup lie
#[must_use]
#[unsafe(no_mangle)]
pub unsafe extern "C" fn rigid_se3_pseudo_exp(xi: *const f64, out: *mut rigid_pose3d) -> rigid_status {
    output!(pose_out(out, || Ok(se3::pseudo_exp(&xi_in(xi)?))))
}

/// `out` (6) = (t, log R): MRPT's `Lie::SE<3>::log`. Statuses: OK, NULL_ARGUMENT, NON_FINITE,
/// NOT_A_ROTATION, INVALID_ARGUMENT, NOT_REPRESENTABLE.
///
/// \ingroup lie
#[must_use]
#[unsafe(no_mangle)]
pub unsafe extern "C" fn rigid_se3_pseudo_log(p: *const rigid_pose3d, out: *mut f64) -> rigid_status {
    matrix_out(out, || Ok(se3::pseudo_log(&input!(read_pose3d(p)?))))
}

/// `out` (6x6) = Ad_p = [[R, [t]×R], [0, R]]: p·e^ξ·p⁻¹ = e^(Ad_p ξ). Statuses: OK,
/// NULL_ARGUMENT, NON_FINITE, NOT_A_ROTATION, INVALID_ARGUMENT, NOT_REPRESENTABLE.
///
/// \ingroup lie
#[must_use]
#[unsafe(no_mangle)]
pub unsafe extern "C" fn rigid_se3_adjoint(p: *const rigid_pose3d, out: *mut f64) -> rigid_status {
    matrix_out(out, || Ok(se3::adjoint(&input!(read_pose3d(p)?))))
}

/// `out` (6x6) = J_l(ξ) = [[J_l(ω), Q(t, ω)], [0, J_l(ω)]]: e^(ξ+δ) ≈ e^(J_l δ)·e^ξ.
/// Statuses: OK, NULL_ARGUMENT, NON_FINITE, INVALID_ARGUMENT, NOT_REPRESENTABLE.
///
/// \ingroup lie
#[must_use]
#[unsafe(no_mangle)]
pub unsafe extern "C" fn rigid_se3_left_jacobian(xi: *const f64, out: *mut f64) -> rigid_status {
    matrix_out(out, || Ok(se3::left_jacobian(&pass!(xi_in(xi)?))))
}

/// `out` (6x6) = J_r(ξ) = J_l(−ξ): e^(ξ+δ) ≈ e^ξ·e^(J_r δ). Statuses: as
/// `rigid_se3_left_jacobian`.
///
/// \ingroup lie
#[must_use]
#[unsafe(no_mangle)]
pub unsafe extern "C" fn rigid_se3_right_jacobian(xi: *const f64, out: *mut f64) -> rigid_status {
    matrix_out(out, || Ok(se3::right_jacobian(&pass!(xi_in(xi)?))))
}

/// `out` (6x6) = J_l⁻¹(ξ). Singular at ‖ω‖ = 2πk, k ≥ 1: INVALID_ARGUMENT
/// within a relative 1e-8 of one, as `rigid_so3_left_jacobian_inverse`.
/// Statuses: OK, NULL_ARGUMENT, NON_FINITE, INVALID_ARGUMENT, NOT_REPRESENTABLE.
///
/// \ingroup lie
#[must_use]
#[unsafe(no_mangle)]
pub unsafe extern "C" fn rigid_se3_left_jacobian_inverse(xi: *const f64, out: *mut f64) -> rigid_status {
    matrix_out(out, || {
        let xi = input!(xi_in(xi)?);
        away_from_2pi_k(xi.fixed_rows::<3>(3).norm())?;
        Ok(se3::left_jacobian_inverse(&xi))
    })
}

/// `out` (6x6) = J_r⁻¹(ξ) = J_l⁻¹(−ξ). Statuses: as `rigid_se3_left_jacobian_inverse`.
///
/// \ingroup lie
#[must_use]
#[unsafe(no_mangle)]
pub unsafe extern "C" fn rigid_se3_right_jacobian_inverse(xi: *const f64, out: *mut f64) -> rigid_status {
    matrix_out(out, || {
        let xi = input!(xi_in(xi)?);
        away_from_2pi_k(xi.fixed_rows::<3>(3).norm())?;
        Ok(se3::right_jacobian_inverse(&xi))
    })
}

/// `out` (12x6) = ∂vec(e^ε)/∂ε at ε = 0 (tutorial eq. 10.10; MRPT
/// `SE<3>::jacob_dexpe_de` at 0). Rows: vec([R | t]) column-major. Statuses: OK,
/// NULL_ARGUMENT.
///
/// \ingroup lie
#[must_use]
#[unsafe(no_mangle)]
pub unsafe extern "C" fn rigid_se3_jacob_dexpe_de(out: *mut f64) -> rigid_status {
    exact_matrix_out(out, || Ok(jac::jacob_dexpe_de()))
}

/// `out` (12x6) = ∂vec(e^ε·D)/∂ε at 0, left increment (tutorial eq. 10.15; MRPT
/// `jacob_dexpeD_de`). Statuses: OK, NULL_ARGUMENT, NON_FINITE, NOT_A_ROTATION,
/// INVALID_ARGUMENT.
///
/// \ingroup lie
#[must_use]
#[unsafe(no_mangle)]
pub unsafe extern "C" fn rigid_se3_jacob_dexped_de(d: *const rigid_pose3d, out: *mut f64) -> rigid_status {
    exact_matrix_out(out, || Ok(jac::jacob_dexped_de(&input!(read_pose3d(d)?))))
}

/// `out` (12x6) = ∂vec(D·e^ε)/∂ε at 0, right increment (tutorial eq. 10.18–10.19
/// as corrected; MRPT `jacob_dDexpe_de`). Statuses: as `rigid_se3_jacob_dexped_de`.
///
/// \ingroup lie
#[must_use]
#[unsafe(no_mangle)]
pub unsafe extern "C" fn rigid_se3_jacob_ddexpe_de(d: *const rigid_pose3d, out: *mut f64) -> rigid_status {
    exact_matrix_out(out, || Ok(jac::jacob_ddexpe_de(&input!(read_pose3d(d)?))))
}

/// `out` (12x6) = ∂vec(A·e^ε·D)/∂ε at 0 (tutorial eq. 10.26–10.28; MRPT
/// `jacob_dAexpeD_de`). Statuses: OK, NULL_ARGUMENT, NON_FINITE, NOT_A_ROTATION,
/// INVALID_ARGUMENT, NOT_REPRESENTABLE.
///
/// \ingroup lie
#[must_use]
#[unsafe(no_mangle)]
pub unsafe extern "C" fn rigid_se3_jacob_daexped_de(
    a: *const rigid_pose3d,
    d: *const rigid_pose3d,
    out: *mut f64,
) -> rigid_status {
    matrix_out(out, || input!(Ok(jac::jacob_daexped_de(&read_pose3d(a)?, &read_pose3d(d)?))))
}

/// `out` (12x12) = ∂vec(A·B)/∂vec(A) = T_Bᵀ ⊗ I₃ (tutorial eq. 7.11; MRPT
/// `jacob_dAB_dA`). Statuses: as `rigid_se3_jacob_dexped_de`.
///
/// \ingroup lie
#[must_use]
#[unsafe(no_mangle)]
pub unsafe extern "C" fn rigid_se3_jacob_dab_da(
    a: *const rigid_pose3d,
    b: *const rigid_pose3d,
    out: *mut f64,
) -> rigid_status {
    exact_matrix_out(out, || input!(Ok(jac::jacob_dab_da(&read_pose3d(a)?, &read_pose3d(b)?))))
}

/// `out` (12x12) = ∂vec(A·B)/∂vec(B) = I₄ ⊗ R_A (tutorial eq. 7.12; MRPT
/// `jacob_dAB_dB`). Statuses: as `rigid_se3_jacob_dexped_de`.
///
/// \ingroup lie
#[must_use]
#[unsafe(no_mangle)]
pub unsafe extern "C" fn rigid_se3_jacob_dab_db(
    a: *const rigid_pose3d,
    b: *const rigid_pose3d,
    out: *mut f64,
) -> rigid_status {
    guard(|| {
        required(out)?;
        let j = input!(jac::jacob_dab_db(&read_pose3d(a)?, &read_pose3d(b)?));
        // SAFETY: the output is not NULL (checked) and valid for writes (ffi contract 1); every input was read before (2).
        unsafe { write_block_diagonal::<12, 3>(out, &j) };
        Ok(())
    })
}

/// `out` (12x12) = ∂vec(A⁻¹)/∂vec(A) (tutorial eq. 7.15 as corrected). Statuses:
/// as `rigid_se3_jacob_dexped_de`.
///
/// \ingroup lie
#[must_use]
#[unsafe(no_mangle)]
pub unsafe extern "C" fn rigid_se3_jacob_dinv_da(a: *const rigid_pose3d, out: *mut f64) -> rigid_status {
    exact_matrix_out(out, || Ok(jac::jacob_dinv_da(&input!(read_pose3d(a)?))))
}

/// `out` (3x12) = ∂(A ⊕ p)/∂vec(A) = (pᵀ 1) ⊗ I₃ (tutorial eq. 7.14). Statuses:
/// OK, NULL_ARGUMENT, NON_FINITE.
///
/// \ingroup lie
#[must_use]
#[unsafe(no_mangle)]
pub unsafe extern "C" fn rigid_se3_jacob_dap_da(p: *const rigid_point3d, out: *mut f64) -> rigid_status {
    exact_matrix_out(out, || Ok(jac::jacob_dap_da(&input!(read_point(p)?))))
}

/// `out` (3x12) = ∂(p ⊖ A)/∂vec(A) = [I₃ ⊗ (p − t_A)ᵀ | −R_Aᵀ] (tutorial eq.
/// 7.16–7.18). Statuses: as `rigid_se3_jacob_dexped_de`.
///
/// \ingroup lie
#[must_use]
#[unsafe(no_mangle)]
pub unsafe extern "C" fn rigid_se3_jacob_dpa_da(
    a: *const rigid_pose3d,
    p: *const rigid_point3d,
    out: *mut f64,
) -> rigid_status {
    matrix_out(out, || input!(Ok(jac::jacob_dpa_da(&read_pose3d(a)?, &read_point(p)?))))
}

/// `out` (3x6) = ∂(e^ε ⊕ D ⊕ p)/∂ε at 0 = [I₃ | −[D ⊕ p]×] (tutorial eq.
/// 10.20–10.23). Statuses: OK, NULL_ARGUMENT, NON_FINITE, NOT_A_ROTATION, INVALID_ARGUMENT,
/// NOT_REPRESENTABLE.
///
/// \ingroup lie
#[must_use]
#[unsafe(no_mangle)]
pub unsafe extern "C" fn rigid_se3_jacob_dexpedp_de(
    d: *const rigid_pose3d,
    p: *const rigid_point3d,
    out: *mut f64,
) -> rigid_status {
    matrix_out(out, || input!(Ok(jac::jacob_dexpedp_de(&read_pose3d(d)?, &read_point(p)?))))
}

/// `out` (3x6) = ∂(p ⊖ (e^ε ⊕ D))/∂ε at 0 = [−R_Dᵀ | R_Dᵀ[p]×] (tutorial eq.
/// 10.24–10.25, left increment; `rigid_pose3d_inverse_compose_point`'s df_dse3 is
/// MRPT's right one). Statuses: OK, NULL_ARGUMENT, NON_FINITE, NOT_A_ROTATION,
/// INVALID_ARGUMENT, NOT_REPRESENTABLE.
///
/// \ingroup lie
#[must_use]
#[unsafe(no_mangle)]
pub unsafe extern "C" fn rigid_se3_jacob_dp_inv_expd_de(
    d: *const rigid_pose3d,
    p: *const rigid_point3d,
    out: *mut f64,
) -> rigid_status {
    matrix_out(out, || input!(Ok(jac::jacob_dp_inv_expd_de(&read_pose3d(d)?, &read_point(p)?))))
}

/// `out` (3x6) = ∂(A ⊕ e^ε ⊕ D ⊕ p)/∂ε at 0 = R_A·[I₃ | −[D ⊕ p]×] (tutorial eq.
/// 10.29–10.30). Statuses: OK, NULL_ARGUMENT, NON_FINITE, NOT_A_ROTATION, INVALID_ARGUMENT,
/// NOT_REPRESENTABLE.
///
/// \ingroup lie
#[must_use]
#[unsafe(no_mangle)]
pub unsafe extern "C" fn rigid_se3_jacob_daexpedp_de(
    a: *const rigid_pose3d,
    d: *const rigid_pose3d,
    p: *const rigid_point3d,
    out: *mut f64,
) -> rigid_status {
    matrix_out(out, || input!(Ok(jac::jacob_daexpedp_de(&read_pose3d(a)?, &read_pose3d(d)?, &read_point(p)?))))
}

/// `out` (3x6) = ∂(p ⊖ (A ⊕ e^ε ⊕ D))/∂ε at 0 = [−R_Dᵀ | R_Dᵀ[p ⊖ A]×]
/// (tutorial eq. 10.31–10.32 as corrected). Statuses: OK, NULL_ARGUMENT, NON_FINITE,
/// NOT_A_ROTATION, INVALID_ARGUMENT, NOT_REPRESENTABLE.
///
/// \ingroup lie
#[must_use]
#[unsafe(no_mangle)]
pub unsafe extern "C" fn rigid_se3_jacob_dp_inv_aexpd_de(
    a: *const rigid_pose3d,
    d: *const rigid_pose3d,
    p: *const rigid_point3d,
    out: *mut f64,
) -> rigid_status {
    matrix_out(out, || input!(Ok(jac::jacob_dp_inv_aexpd_de(&read_pose3d(a)?, &read_pose3d(d)?, &read_point(p)?))))
}

/// `out` (6x12) = ∂ pseudo-log(p)/∂vec(p) (MRPT `SE<3>::jacob_dlogv_dv`): rows t =
/// [0 | I₃], rows ω = [eq. 10.11 | 0]; INVALID_ARGUMENT within a relative 1e-8
/// below θ = π, as `rigid_so3_jacob_dlogv_dv`. Statuses: OK, NULL_ARGUMENT, NON_FINITE,
/// NOT_A_ROTATION, INVALID_ARGUMENT (θ, `ypr_cached`), NOT_REPRESENTABLE.
///
/// \ingroup lie
#[must_use]
#[unsafe(no_mangle)]
pub unsafe extern "C" fn rigid_se3_jacob_dlogv_dv(p: *const rigid_pose3d, out: *mut f64) -> rigid_status {
    guard(|| {
        required(out)?;
        let p = input!(read_pose3d(p)?);
        let (a, b) = super::so3::dlogv_dv_in(&p.rot)?;
        // jac::jacob_dlogv_dv: rows t = [0₃ₓ₉ I₃], rows ω = [so3 3x9 | 0].
        output!({
            super::so3::write_dlogv_dv::<6, 12>(out, 3, &a, b);
            for r in 0..3 {
                out.add(12 * r + 9 + r).write_unaligned(1.0);
            }
        });
        Ok(())
    })
}

/// MRPT `SE<3>::jacob_dDinvP1invP2_de1e2(Dinv, P1, P2, df_de1, df_de2)`: the 6x6
/// derivatives of pseudo-log(Dinv·(P1·e^ε₁)⁻¹·(P2·e^ε₂)) w.r.t. ε₁ and ε₂ at 0
/// (right increments; the first argument is D⁻¹). Either output may be NULL.
/// Statuses: OK, NULL_ARGUMENT, NON_FINITE, NOT_A_ROTATION, INVALID_ARGUMENT.
///
/// \ingroup lie
#[must_use]
#[unsafe(no_mangle)]
pub unsafe extern "C" fn rigid_se3_jacob_ddinvp1invp2_de1e2(
    dinv: *const rigid_pose3d,
    p1: *const rigid_pose3d,
    p2: *const rigid_pose3d,
    out_df_de1: *mut f64,
    out_df_de2: *mut f64,
) -> rigid_status {
    guard(|| {
        let (d, a, b) = input!((read_pose3d(dinv)?, read_pose3d(p1)?, read_pose3d(p2)?));
        let (j1, j2) = jac::jacob_ddinvp1invp2_de1e2(&d, &a, &b);
        super::guard::finite(j1.as_slice())
            .and(super::guard::finite(j2.as_slice()))
            .map_err(|_| rigid_status::RIGID_STATUS_INVALID_ARGUMENT)?;
        pass!({
            super::guard::write_optional(out_df_de1, &j1);
            super::guard::write_optional(out_df_de2, &j2);
        });
        Ok(())
    })
}

/// `out` (6 row-major 4x4 matrices, 96 doubles) = the generators G_i = (e_i)^ of
/// se(3), i over (t, ω) (tutorial eq. 9.22). Statuses: OK, NULL_ARGUMENT.
///
/// \ingroup lie
#[must_use]
#[unsafe(no_mangle)]
pub unsafe extern "C" fn rigid_se3_generators(out: *mut f64) -> rigid_status {
    guard(|| {
        required(out)?;
        for (i, g) in se3::generators().iter().enumerate() {
            output!(super::guard::write_matrix(out.add(16 * i), g));
        }
        Ok(())
    })
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::ffi::rigid_status::RIGID_STATUS_OK;

    /// The export writes the core's matrix entry for entry over whatever the
    /// buffer held (in a debug build `write_block_diagonal` also asserts the
    /// off-block zeros).
    #[test]
    fn jacob_dab_db_writes_the_cores_matrix() {
        for k in 0..64 {
            let f = k as f64;
            let a = Pose3D::from_xyz_ypr(f, -2.0, 0.5 * f, 0.1 * f - 3.0, 0.02 * f - 0.6, 1.0 - 0.05 * f);
            let b = Pose3D::from_xyz_ypr(1.0, f, -f, 0.3, -0.2, 0.05 * f);
            let (ra, rb) = (rigid_pose3d::from_core(&a), rigid_pose3d::from_core(&b));
            let mut out = [f64::NAN; 144];
            // SAFETY: the records are live locals and `out` holds the 144 doubles the function writes.
            assert_eq!(unsafe { rigid_se3_jacob_dab_db(&ra, &rb, out.as_mut_ptr()) }, RIGID_STATUS_OK);
            let j = jac::jacob_dab_db(&a, &b);
            for r in 0..12 {
                for c in 0..12 {
                    assert_eq!(out[r * 12 + c].to_bits(), j[(r, c)].to_bits(), "{k}: ({r}, {c})");
                }
            }
        }
    }
}
