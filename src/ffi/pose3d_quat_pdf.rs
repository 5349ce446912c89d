//! Exports for `rigid_pose3d_quat_pdf_gaussian` (MRPT `CPose3DQuatPDFGaussian`)
//! and its information form. Inputs are checked as in `pose3d_pdf`; the mean's
//! quaternion is the rotation of `q/‖q‖`.

use super::guard::{FfiResult, finite_out, guard, input, output, read, read_finite, required, write};
use super::pdf_types::read_pdf6 as in6;
use super::pdf_types::*;
use super::pose3d_pdf::{conversion_in, rigid_sut_parameters};
use super::status::rigid_status;
use super::status::rigid_status::*;
use super::types::*;
use crate::gaussian::{Pose3DQuatGaussian, Pose3DQuatGaussianInf, pose3d_quat};

use super::pdf_types::{read_pdf7 as in7, read_pdf7_inf as in7i, read_pdf7_inf_pair, read_pdf7_pair};

#[inline(always)]
unsafe fn out7(out: *mut rigid_pose3d_quat_pdf_gaussian, g: Option<Pose3DQuatGaussian>) -> FfiResult<()> {
    output!(write_pdf7(out, &g.ok_or(RIGID_STATUS_ZERO_QUATERNION)?))
}

#[inline(always)]
unsafe fn out7i(out: *mut rigid_pose3d_quat_pdf_gaussian_inf, g: Option<Pose3DQuatGaussianInf>) -> FfiResult<()> {
    output!(write_pdf7_inf(out, &g.ok_or(RIGID_STATUS_ZERO_QUATERNION)?))
}

/// `out = a ⊕ b`, independent (MRPT `operator+` / `+=`; tutorial eq. 5.8–5.10):
/// `C = J_a C_a J_aᵀ + J_b C_b J_bᵀ` with the Jacobians of
/// `rigid_pose3d_quat_pdf_jacobians_pose_composition`; the mean's qr ≥ 0.
/// Statuses: OK, NULL_ARGUMENT, NON_FINITE, ZERO_QUATERNION, NOT_SYMMETRIC_PSD,
/// NOT_REPRESENTABLE.
///
/// \ingroup gaussian
#[must_use]
#[unsafe(no_mangle)]
pub unsafe extern "C" fn rigid_pose3d_quat_pdf_gaussian_compose(
    a: *const rigid_pose3d_quat_pdf_gaussian,
    b: *const rigid_pose3d_quat_pdf_gaussian,
    out: *mut rigid_pose3d_quat_pdf_gaussian,
) -> rigid_status {
    guard(|| {
        required(out)?;
        let (a, b) = input!(read_pdf7_pair(a, b)?);
        output!(out7(out, a.compose(&b)))
    })
}

/// `out = a ⊕ u`, `u` fixed (MRPT `operator+=(const CPose3DQuat&)`). Statuses:
/// as `rigid_pose3d_quat_pdf_gaussian_compose`.
///
/// \ingroup gaussian
#[must_use]
#[unsafe(no_mangle)]
pub unsafe extern "C" fn rigid_pose3d_quat_pdf_gaussian_compose_pose(
    a: *const rigid_pose3d_quat_pdf_gaussian,
    u: *const rigid_pose3d_quat,
    out: *mut rigid_pose3d_quat_pdf_gaussian,
) -> rigid_status {
    guard(|| {
        required(out)?;
        let (a, u) = input!((in7(a)?, read_pose3d_quat(u)?));
        output!(out7(out, a.compose_pose(&u)))
    })
}

/// `out = a ⊖ b = b⁻¹ ⊕ a`, independent (MRPT `operator-` / `-=`). Statuses: as
/// `rigid_pose3d_quat_pdf_gaussian_compose`.
///
/// \ingroup gaussian
#[must_use]
#[unsafe(no_mangle)]
pub unsafe extern "C" fn rigid_pose3d_quat_pdf_gaussian_inverse_compose(
    a: *const rigid_pose3d_quat_pdf_gaussian,
    b: *const rigid_pose3d_quat_pdf_gaussian,
    out: *mut rigid_pose3d_quat_pdf_gaussian,
) -> rigid_status {
    guard(|| {
        required(out)?;
        let (a, b) = input!(read_pdf7_pair(a, b)?);
        output!(out7(out, a.inverse_compose(&b)))
    })
}

/// `out = a⁻¹ = (−R(q)ᵀt, q*)`, `C = J C Jᵀ` with
/// `rigid_pose3d_quat_pdf_inverse_jacobian` (MRPT `inverse()` / unary
/// `operator-`). Statuses: as `rigid_pose3d_quat_pdf_gaussian_compose`.
///
/// \ingroup gaussian
#[must_use]
#[unsafe(no_mangle)]
pub unsafe extern "C" fn rigid_pose3d_quat_pdf_gaussian_inverse(
    a: *const rigid_pose3d_quat_pdf_gaussian,
    out: *mut rigid_pose3d_quat_pdf_gaussian,
) -> rigid_status {
    guard(|| {
        required(out)?;
        let a = input!(in7(a)?);
        output!(out7(out, a.inverse()))
    })
}

/// `out = base ⊕ a` (MRPT `changeCoordinatesReference(const CPose3DQuat&)`).
/// Statuses: as `rigid_pose3d_quat_pdf_gaussian_compose`.
///
/// \ingroup gaussian
#[must_use]
#[unsafe(no_mangle)]
pub unsafe extern "C" fn rigid_pose3d_quat_pdf_gaussian_change_coordinates_reference(
    a: *const rigid_pose3d_quat_pdf_gaussian,
    base: *const rigid_pose3d_quat,
    out: *mut rigid_pose3d_quat_pdf_gaussian,
) -> rigid_status {
    guard(|| {
        required(out)?;
        let (a, base) = input!((in7(a)?, read_pose3d_quat(base)?));
        output!(out7(out, a.change_coordinates_reference(&base)))
    })
}

/// The displacement `d = a⁻¹ ⊕ pose_to` when `pose_to = a ⊕ d` is correlated
/// with `a` through that composition (MRPT
/// `inverseCompositionCrossCorrelation`, PR #1243). Statuses: as
/// `rigid_pose3d_quat_pdf_gaussian_compose`.
///
/// \ingroup gaussian
#[must_use]
#[unsafe(no_mangle)]
pub unsafe extern "C" fn rigid_pose3d_quat_pdf_gaussian_inverse_composition_cross_correlation(
    a: *const rigid_pose3d_quat_pdf_gaussian,
    pose_to: *const rigid_pose3d_quat_pdf_gaussian,
    out: *mut rigid_pose3d_quat_pdf_gaussian,
) -> rigid_status {
    guard(|| {
        required(out)?;
        let (a, to) = input!(read_pdf7_pair(a, pose_to)?);
        output!(out7(out, a.inverse_composition_cross_correlation(&to)))
    })
}

/// Mahalanobis distance `√(Δᵀ (C_a + C_b)⁻¹ Δ)` over the raw 7-vectors into
/// `out` (MRPT `mahalanobisDistanceTo`). Deviation: a rank-deficient `C_a + C_b`
/// (every covariance converted from 6D has rank ≤ 6) is SINGULAR, where MRPT
/// returns a meaningless number. Statuses: OK, NULL_ARGUMENT, NON_FINITE, ZERO_QUATERNION,
/// NOT_SYMMETRIC_PSD, SINGULAR.
///
/// \ingroup gaussian
#[must_use]
#[unsafe(no_mangle)]
pub unsafe extern "C" fn rigid_pose3d_quat_pdf_gaussian_mahalanobis_distance_to(
    a: *const rigid_pose3d_quat_pdf_gaussian,
    b: *const rigid_pose3d_quat_pdf_gaussian,
    out: *mut f64,
) -> rigid_status {
    guard(|| {
        required(out)?;
        let (a, b) = input!(read_pdf7_pair(a, b)?);
        let d = a.mahalanobis_distance_to(&b)?;
        output!(write(out, d));
        Ok(())
    })
}

/// One sample into `out` from 7 caller-supplied standard-normal draws `z`
/// (MRPT `drawSingleSample`): the 7-vector `μ + L z`, `L Lᵀ = C`; the quaternion
/// is not renormalized (as MRPT). Statuses: OK, NULL_ARGUMENT, NON_FINITE, ZERO_QUATERNION,
/// NOT_SYMMETRIC_PSD, NOT_REPRESENTABLE.
///
/// \ingroup gaussian
#[must_use]
#[unsafe(no_mangle)]
pub unsafe extern "C" fn rigid_pose3d_quat_pdf_gaussian_draw_single_sample(
    a: *const rigid_pose3d_quat_pdf_gaussian,
    z: *const f64,
    out: *mut rigid_pose3d_quat,
) -> rigid_status {
    guard(|| {
        required(out)?;
        let a = input!(in7(a)?);
        let z = input!(read_finite::<7>(z)?);
        let s = a.sample(&z);
        super::guard::finite_out(&[s.t.x, s.t.y, s.t.z, s.q.r, s.q.x, s.q.y, s.q.z])?;
        output!(write(out, rigid_pose3d_quat::from_core(&s)));
        Ok(())
    })
}

/// 6D → 7D (MRPT `CPose3DQuatPDFGaussian(const CPose3DPDFGaussian&)` /
/// `copyFrom`): `method` `RIGID_CONVERSION_LINEAR` (q from the angles, qr may
/// be negative as in MRPT, `C = J C Jᵀ`, J = diag(I, ∂q/∂ypr), rank ≤ 6) or
/// `RIGID_CONVERSION_UNSCENTED` with `sut` (NULL: MRPT's parameters; checked whenever not NULL), chosen per
/// call where MRPT reads the global `USE_SUT_EULER2QUAT_CONVERSION`. Statuses: OK,
/// NULL_ARGUMENT, NON_FINITE, NOT_A_ROTATION, NOT_SYMMETRIC_PSD, INVALID_ARGUMENT,
/// NOT_REPRESENTABLE (a covariance near the end of the double range).
///
/// \ingroup gaussian
#[must_use]
#[unsafe(no_mangle)]
pub unsafe extern "C" fn rigid_pose3d_quat_pdf_gaussian_from_pose3d_pdf_gaussian(
    g: *const rigid_pose3d_pdf_gaussian,
    method: i32,
    sut: *const rigid_sut_parameters,
    out: *mut rigid_pose3d_quat_pdf_gaussian,
) -> rigid_status {
    guard(|| {
        required(out)?;
        let m = input!(conversion_in(method, sut, 6.0)?);
        let g = input!(in6(g)?);
        output!(out7(out, Some(crate::gaussian::pose3d_to_quat(&g, m))))
    })
}

/// `x ⊕ u` and the row-major 7x7 Jacobians of it with respect to `x` (`out_df_dx`)
/// and `u` (`out_df_du`) (MRPT `CPose3DQuatPDF::jacobiansPoseComposition`; tutorial
/// eq. 5.8–5.10). `out_x_oplus_u` may be NULL. Deviation: when the product's qr
/// is negative and flipped to make the output's qr ≥ 0, the quaternion rows
/// carry that sign (MRPT omits it, so its cross-covariance of t and q has the
/// wrong sign there). Statuses: OK, NULL_ARGUMENT, NON_FINITE, ZERO_QUATERNION,
/// NOT_REPRESENTABLE.
///
/// \ingroup gaussian
#[must_use]
#[unsafe(no_mangle)]
pub unsafe extern "C" fn rigid_pose3d_quat_pdf_jacobians_pose_composition(
    x: *const rigid_pose3d_quat,
    u: *const rigid_pose3d_quat,
    out_df_dx: *mut f64,
    out_df_du: *mut f64,
    out_x_oplus_u: *mut rigid_pose3d_quat,
) -> rigid_status {
    guard(|| {
        required(out_df_dx)?;
        required(out_df_du)?;
        let ((x, ex), (u, eu)) = input!((read(x)?.to_core_exponent()?, read(u)?.to_core_exponent()?));
        let (jx, ju, c) = pose3d_quat::composition_jacobians(&x, &u).ok_or(RIGID_STATUS_ZERO_QUATERNION)?;
        let (mut jx, mut ju) = (jx.to_matrix(), ju.to_matrix());
        raw_q_columns(&mut jx, ex);
        raw_q_columns(&mut ju, eu);
        let (mut ax, mut au) = ([0.0; 49], [0.0; 49]);
        matrix_rows::<7>(&jx, &mut ax)?;
        matrix_rows::<7>(&ju, &mut au)?;
        // x ⊕ u overflows where the Jacobians need not (a translation near
        // the end of the double range): checked when it is asked for.
        let c = rigid_pose3d_quat::from_core(&c);
        if !out_x_oplus_u.is_null() {
            finite_out(&[c.x, c.y, c.z, c.qr, c.qx, c.qy, c.qz])?;
        }
        output!({
            write(out_df_dx.cast::<[f64; 49]>(), ax);
            write(out_df_du.cast::<[f64; 49]>(), au);
            if !out_x_oplus_u.is_null() {
                write(out_x_oplus_u, c);
            }
        });
        Ok(())
    })
}

/// The row-major 7x7 Jacobian of `p⁻¹ = (−R(q/‖q‖)ᵀt, (q/‖q‖)*)` (MRPT
/// `CPose3DQuatPDFGaussian::inverseJacobian`, which reads only the mean).
/// Statuses: OK, NULL_ARGUMENT, NON_FINITE, ZERO_QUATERNION, NOT_REPRESENTABLE.
///
/// \ingroup gaussian
#[must_use]
#[unsafe(no_mangle)]
pub unsafe extern "C" fn rigid_pose3d_quat_pdf_inverse_jacobian(
    p: *const rigid_pose3d_quat,
    out: *mut f64,
) -> rigid_status {
    super::guard::matrix_out(out, || {
        let (p, e) = input!(read(p)?).to_core_exponent()?;
        let mut j =
            pose3d_quat::inverse_jacobian(&p).map(|j| j.to_matrix::<7>()).ok_or(RIGID_STATUS_ZERO_QUATERNION)?;
        raw_q_columns(&mut j, e);
        Ok(j)
    })
}

/// Information form of `g`: `cov_inv = cov⁺`, the pseudo-inverse (MRPT
/// `CPose3DQuatPDFGaussianInf::copyFrom` inverts: a rank-6 covariance gives
/// entries of 1e8 or NaN). Statuses: OK, NULL_ARGUMENT, NON_FINITE, ZERO_QUATERNION,
/// NOT_SYMMETRIC_PSD, NOT_REPRESENTABLE.
///
/// \ingroup gaussian
#[must_use]
#[unsafe(no_mangle)]
pub unsafe extern "C" fn rigid_pose3d_quat_pdf_gaussian_inf_from_pose3d_quat_pdf_gaussian(
    g: *const rigid_pose3d_quat_pdf_gaussian,
    out: *mut rigid_pose3d_quat_pdf_gaussian_inf,
) -> rigid_status {
    guard(|| {
        required(out)?;
        let g = input!(in7(g)?);
        output!(out7i(out, Some(Pose3DQuatGaussianInf::from_gaussian(&g))))
    })
}

/// Covariance form of `g`: `cov = cov_inv⁺`. Statuses: as
/// `rigid_pose3d_quat_pdf_gaussian_compose`.
///
/// \ingroup gaussian
#[must_use]
#[unsafe(no_mangle)]
pub unsafe extern "C" fn rigid_pose3d_quat_pdf_gaussian_inf_to_pose3d_quat_pdf_gaussian(
    g: *const rigid_pose3d_quat_pdf_gaussian_inf,
    out: *mut rigid_pose3d_quat_pdf_gaussian,
) -> rigid_status {
    guard(|| {
        required(out)?;
        let g = input!(in7i(g)?);
        output!(out7(out, Some(g.to_gaussian())))
    })
}

/// `out = a ⊕ b` in information form, through the covariance forms with
/// pseudo-inverses. Deviation: MRPT inverts the rank-6 result (NaN at identity
/// rotation, garbage elsewhere). Statuses: as
/// `rigid_pose3d_quat_pdf_gaussian_compose`.
///
/// \ingroup gaussian
#[must_use]
#[unsafe(no_mangle)]
pub unsafe extern "C" fn rigid_pose3d_quat_pdf_gaussian_inf_compose(
    a: *const rigid_pose3d_quat_pdf_gaussian_inf,
    b: *const rigid_pose3d_quat_pdf_gaussian_inf,
    out: *mut rigid_pose3d_quat_pdf_gaussian_inf,
) -> rigid_status {
    guard(|| {
        required(out)?;
        let (a, b) = input!(read_pdf7_inf_pair(a, b)?);
        output!(out7i(out, a.compose(&b)))
    })
}

/// `out = a ⊖ b` in information form. Statuses: as
/// `rigid_pose3d_quat_pdf_gaussian_inf_compose`.
///
/// \ingroup gaussian
#[must_use]
#[unsafe(no_mangle)]
pub unsafe extern "C" fn rigid_pose3d_quat_pdf_gaussian_inf_inverse_compose(
    a: *const rigid_pose3d_quat_pdf_gaussian_inf,
    b: *const rigid_pose3d_quat_pdf_gaussian_inf,
    out: *mut rigid_pose3d_quat_pdf_gaussian_inf,
) -> rigid_status {
    guard(|| {
        required(out)?;
        let (a, b) = input!(read_pdf7_inf_pair(a, b)?);
        output!(out7i(out, a.inverse_compose(&b)))
    })
}

/// `out = a ⊕ u`, `u` fixed, in information form. Statuses: as
/// `rigid_pose3d_quat_pdf_gaussian_inf_compose`.
///
/// \ingroup gaussian
#[must_use]
#[unsafe(no_mangle)]
pub unsafe extern "C" fn rigid_pose3d_quat_pdf_gaussian_inf_compose_pose(
    a: *const rigid_pose3d_quat_pdf_gaussian_inf,
    u: *const rigid_pose3d_quat,
    out: *mut rigid_pose3d_quat_pdf_gaussian_inf,
) -> rigid_status {
    guard(|| {
        required(out)?;
        let (a, u) = input!((in7i(a)?, read_pose3d_quat(u)?));
        output!(out7i(out, a.compose_pose(&u)))
    })
}

/// `out = a⁻¹` in information form, with the `J_norm` factor MRPT's
/// `CPose3DQuatPDFGaussianInf::inverse()` omits. Statuses: as
/// `rigid_pose3d_quat_pdf_gaussian_inf_compose`.
///
/// \ingroup gaussian
#[must_use]
#[unsafe(no_mangle)]
pub unsafe extern "C" fn rigid_pose3d_quat_pdf_gaussian_inf_inverse(
    a: *const rigid_pose3d_quat_pdf_gaussian_inf,
    out: *mut rigid_pose3d_quat_pdf_gaussian_inf,
) -> rigid_status {
    guard(|| {
        required(out)?;
        let a = input!(in7i(a)?);
        output!(out7i(out, a.inverse()))
    })
}

/// `out = base ⊕ a` in information form. Statuses: as
/// `rigid_pose3d_quat_pdf_gaussian_inf_compose`.
///
/// \ingroup gaussian
#[must_use]
#[unsafe(no_mangle)]
pub unsafe extern "C" fn rigid_pose3d_quat_pdf_gaussian_inf_change_coordinates_reference(
    a: *const rigid_pose3d_quat_pdf_gaussian_inf,
    base: *const rigid_pose3d_quat,
    out: *mut rigid_pose3d_quat_pdf_gaussian_inf,
) -> rigid_status {
    guard(|| {
        required(out)?;
        let (a, base) = input!((in7i(a)?, read_pose3d_quat(base)?));
        output!(out7i(out, a.change_coordinates_reference(&base)))
    })
}
