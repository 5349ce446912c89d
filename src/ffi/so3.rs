//! Exports for SO(3) (tutorial §8–10; MRPT `Lie::SO<3>`). Rotations are
//! row-major 3x3 arrays, rotation vectors ω are 3 doubles.

use super::guard::{
    FfiResult, away_from_2pi_k, away_from_pi, exact_matrix_out, finite_out, guard, input, matrix_out, output, pass,
    read_finite, required, rotation_vector,
};
use super::status::rigid_status::{self, RIGID_STATUS_OK};
use super::types::read_rotation;
use crate::geometry::fixed;
use crate::tolerance::nan_probe;
use crate::{Vec3, so3};
use nalgebra::SMatrix;

/// ω for the exact maps (hat), without the range of [`w_in`].
unsafe fn any_w_in(w: *const f64) -> FfiResult<Vec3> {
    Ok(Vec3::from(input!(read_finite::<3>(w)?)))
}

/// ω within the documented range (‖ω‖ ≤ 1e150, else INVALID_ARGUMENT).
unsafe fn w_in(w: *const f64) -> FfiResult<Vec3> {
    let w = input!(read_finite::<3>(w)?);
    rotation_vector(&w)?;
    Ok(Vec3::from(w))
}

fn col(v: Vec3) -> SMatrix<f64, 3, 1> {
    v
}

/// `out` (3x3) = [w]×, the skew matrix with [w]× v = w × v (tutorial eq. 9.7).
/// Statuses: OK, NULL_ARGUMENT, NON_FINITE.
///
/// \ingroup lie
#[must_use]
#[unsafe(no_mangle)]
pub unsafe extern "C" fn rigid_so3_hat(w: *const f64, out: *mut f64) -> rigid_status {
    exact_matrix_out(out, || Ok(so3::hat(&pass!(any_w_in(w)?))))
}

/// `out` (3) = [M]∇ of the skew part ½(M − Mᵀ) of the row-major 3x3 `m`
/// (tutorial §9); finite for every finite `m`. MRPT's `SO<3>::vee_RmRt` is
/// twice it (`rigid_so3_vee_rmrt`). Statuses: OK, NULL_ARGUMENT, NON_FINITE.
///
/// \ingroup lie
#[must_use]
#[unsafe(no_mangle)]
pub unsafe extern "C" fn rigid_so3_vee(m: *const f64, out: *mut f64) -> rigid_status {
    exact_matrix_out(out, || {
        let m = input!(super::guard::read_matrix::<3, 3>(m)?);
        Ok(col(so3::vee_skew_part(&m)))
    })
}

/// `out` (3) = [M − Mᵀ]∇ = (m₂₁ − m₁₂, m₀₂ − m₂₀, m₁₀ − m₀₁) of the row-major
/// 3x3 `m` (MRPT `SO<3>::vee_RmRt`): twice `rigid_so3_vee`, ≈ 2ω for a small
/// rotation. Statuses: OK, NULL_ARGUMENT, NON_FINITE, NOT_REPRESENTABLE.
///
/// \ingroup lie
#[must_use]
#[unsafe(no_mangle)]
pub unsafe extern "C" fn rigid_so3_vee_rmrt(m: *const f64, out: *mut f64) -> rigid_status {
    if !m.is_null() && !out.is_null() {
        let a = input!(m.cast::<[f64; 9]>().read_unaligned());
        let v = so3::vee_r_minus_rt(&fixed::from_rows::<3, 3>(&a));
        // The inputs' probes and the outputs' ORed: zero exactly when all are finite.
        let probe = a.iter().chain(v.iter()).fold(0u64, |b, x| b | nan_probe(*x).to_bits());
        if probe == 0 {
            output!(out.cast::<[f64; 3]>().write_unaligned([v.x, v.y, v.z]));
            return RIGID_STATUS_OK;
        }
    }
    pass!(so3_vee_rmrt_checked(m, out))
}

/// [`rigid_so3_vee_rmrt`] off the fast path: the status of what failed.
#[cold]
#[inline(never)]
unsafe extern "C" fn so3_vee_rmrt_checked(m: *const f64, out: *mut f64) -> rigid_status {
    matrix_out(out, || {
        let m = input!(super::guard::read_matrix::<3, 3>(m)?);
        Ok(col(so3::vee_r_minus_rt(&m)))
    })
}

/// `out` (3x3) = e^[w]× by Rodrigues (tutorial eq. 9.16; MRPT `SO<3>::exp`),
/// accurate to 1 ulp-level at every θ, exact at 0. Statuses: OK, NULL_ARGUMENT, NON_FINITE,
/// INVALID_ARGUMENT.
///
/// \ingroup lie
#[must_use]
#[unsafe(no_mangle)]
pub unsafe extern "C" fn rigid_so3_exp(w: *const f64, out: *mut f64) -> rigid_status {
    matrix_out(out, || Ok(so3::exp(&pass!(w_in(w)?))))
}

/// `out` (3) = the rotation vector of `rot`, ‖ω‖ ∈ [0, π] (tutorial eq. 9.19
/// made robust, errata N1: atan2 angle, axis from the symmetric part near π;
/// either sign at exactly π). Deviation: MRPT `SO<3>::log` goes through YPR and
/// snaps to π within 2e-7 rad. Statuses: OK, NULL_ARGUMENT, NON_FINITE,
/// NOT_A_ROTATION.
///
/// \ingroup lie
#[must_use]
#[unsafe(no_mangle)]
pub unsafe extern "C" fn rigid_so3_log(rot: *const f64, out: *mut f64) -> rigid_status {
    matrix_out(out, || Ok(col(so3::log(&input!(read_rotation(rot)?)))))
}

/// `out` (3x3) = J_l(w) = V(w) = I + B[w]× + C[w]×² (tutorial eq. 9.24): e^(w+δ) ≈
/// e^(J_l δ)·e^w. Statuses: OK, NULL_ARGUMENT, NON_FINITE, INVALID_ARGUMENT.
///
/// \ingroup lie
#[must_use]
#[unsafe(no_mangle)]
pub unsafe extern "C" fn rigid_so3_left_jacobian(w: *const f64, out: *mut f64) -> rigid_status {
    matrix_out(out, || Ok(so3::left_jacobian(&pass!(w_in(w)?))))
}

/// `out` (3x3) = J_r(w) = J_l(−w): e^(w+δ) ≈ e^w·e^(J_r δ). Statuses: as
/// `rigid_so3_left_jacobian`.
///
/// \ingroup lie
#[must_use]
#[unsafe(no_mangle)]
pub unsafe extern "C" fn rigid_so3_right_jacobian(w: *const f64, out: *mut f64) -> rigid_status {
    matrix_out(out, || Ok(so3::right_jacobian(&pass!(w_in(w)?))))
}

/// `out` (3x3) = J_l⁻¹(w) = V⁻¹(w) = I − ½[w]× + D[w]×² (tutorial eq. 9.27; the
/// on-manifold replacement of eq. 10.11, errata N5). Singular at ‖w‖ = 2πk,
/// k ≥ 1: INVALID_ARGUMENT within a relative 1e-8 of one (entries beyond ~1e8,
/// condition number beyond 1e8; so for every ‖w‖ above ~3e8) and for
/// ‖w‖ > 1e150. Statuses: OK, NULL_ARGUMENT, NON_FINITE, INVALID_ARGUMENT.
///
/// \ingroup lie
#[must_use]
#[unsafe(no_mangle)]
pub unsafe extern "C" fn rigid_so3_left_jacobian_inverse(w: *const f64, out: *mut f64) -> rigid_status {
    matrix_out(out, || {
        let w = input!(w_in(w)?);
        away_from_2pi_k(w.norm())?;
        Ok(so3::left_jacobian_inverse(&w))
    })
}

/// `out` (3x3) = J_r⁻¹(w) = J_l⁻¹(−w). Statuses: as `rigid_so3_left_jacobian_inverse`.
///
/// \ingroup lie
#[must_use]
#[unsafe(no_mangle)]
pub unsafe extern "C" fn rigid_so3_right_jacobian_inverse(w: *const f64, out: *mut f64) -> rigid_status {
    matrix_out(out, || {
        let w = input!(w_in(w)?);
        away_from_2pi_k(w.norm())?;
        Ok(so3::right_jacobian_inverse(&w))
    })
}

/// `out` (9x3, rows vec(R) column-major) = ∂vec(e^[w]×)/∂w at any w: blocks
/// −[r_i]×·J_l(w); at w = 0 the generators of tutorial eq. 10.10. Deviation: MRPT
/// `SO<3>::jacob_dexpe_de(x)` returns the w = 0 value whatever x. Statuses: OK, NULL_ARGUMENT,
/// NON_FINITE, INVALID_ARGUMENT.
///
/// \ingroup lie
#[must_use]
#[unsafe(no_mangle)]
pub unsafe extern "C" fn rigid_so3_jacob_dexpe_de(w: *const f64, out: *mut f64) -> rigid_status {
    match pass!(w_in(w)) {
        // The generators: constants, no output to scan.
        Ok(v) if v == Vec3::zeros() => exact_matrix_out(out, || Ok(so3::jacob_dexp_dw(&v))),
        w => matrix_out(out, || Ok(so3::jacob_dexp_dw(&w?))),
    }
}

/// `out` (3x9, columns vec(R) column-major) = tutorial eq. 10.11 as corrected:
/// the formal derivative of ω = θ/(2 sin θ)·[R − Rᵀ]∇ (MRPT `SO<3>::jacob_dlogv_dv`),
/// series below θ = 1e-2 (MRPT uses a constant for θ < 4.5e-3). Infinite at
/// θ = π: INVALID_ARGUMENT within a relative 1e-8 below π; prefer
/// `rigid_so3_left_jacobian_inverse` on the manifold. Statuses: OK, NULL_ARGUMENT, NON_FINITE, NOT_A_ROTATION,
/// INVALID_ARGUMENT.
///
/// \ingroup lie
#[must_use]
#[unsafe(no_mangle)]
pub unsafe extern "C" fn rigid_so3_jacob_dlogv_dv(rot: *const f64, out: *mut f64) -> rigid_status {
    guard(|| {
        required(out)?;
        let r = input!(read_rotation(rot)?);
        let (a, b) = dlogv_dv_in(&r)?;
        output!(write_dlogv_dv::<3, 9>(out, 0, &a, b));
        Ok(())
    })
}

/// The coefficients of [`so3::jacob_dlogv_dv`] for a rotation away from π
/// ([`away_from_pi`]), finite (else NOT_REPRESENTABLE): the only
/// entries an output scan would see.
pub(super) fn dlogv_dv_in(r: &crate::Mat3) -> FfiResult<(Vec3, f64)> {
    let (a, b, theta) = so3::dlogv_dv_coefficients(r);
    away_from_pi(theta)?;
    finite_out(&[a.x, a.y, a.z, b])?;
    Ok((a, b))
}

/// Writes a row-major R×C matrix that is zero but for the 3x9
/// [`so3::jacob_dlogv_dv`] at rows `row0..row0 + 3`, columns 0..9: one memset
/// and its 15 entries.
///
/// # Safety
/// `out` is not NULL and valid for writes of R·C doubles, aligned or not
/// (ffi contract 1).
#[inline(always)]
pub(super) unsafe fn write_dlogv_dv<const R: usize, const C: usize>(out: *mut f64, row0: usize, a: &Vec3, b: f64) {
    const { assert!(R >= 3 && C >= 9) };
    debug_assert!(row0 + 3 <= R);
    // SAFETY: as the caller guarantees; bytes, so alignment does not matter.
    unsafe { out.cast::<u8>().write_bytes(0, R * C * size_of::<f64>()) };
    for (r, c, v) in so3::dlogv_dv_entries(a, b) {
        // SAFETY: as above, row0 + r below R and c below 9 ≤ C.
        unsafe { out.add((row0 + r) * C + c).write_unaligned(v) };
    }
}

/// `out` (3 row-major 3x3 matrices, 27 doubles) = the generators G_i = [e_i]× of
/// so(3) (tutorial eq. 9.6). Statuses: OK, NULL_ARGUMENT.
///
/// \ingroup lie
#[must_use]
#[unsafe(no_mangle)]
pub unsafe extern "C" fn rigid_so3_generators(out: *mut f64) -> rigid_status {
    super::guard::guard(|| {
        super::guard::required(out)?;
        for (i, g) in so3::generators().iter().enumerate() {
            output!(super::guard::write_matrix(out.add(9 * i), g));
        }
        Ok(())
    })
}
