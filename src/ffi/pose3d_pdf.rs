//! Exports for `rigid_pose3d_pdf_gaussian` (MRPT `CPose3DPDFGaussian`), its
//! information form and `rigid_point3d_pdf_gaussian` through a Gaussian pose.
//!
//! Every Gaussian input is checked: a finite mean as for `rigid_pose3d`, a
//! finite covariance (or information) matrix that is symmetric and positive
//! semi-definite within 1e-9 of its largest diagonal entry, else
//! `RIGID_STATUS_NOT_SYMMETRIC_PSD`. Outputs may alias inputs.

use super::guard::{FfiResult, guard, input, output, pass, read, read_finite, required, write};
use super::pdf_types::*;
use super::pdf_types::{read_pdf6 as in6, read_pdf6_inf as in6i, write_pdf6 as out6, write_pdf6_inf as out6i};
use super::status::rigid_status;
use super::status::rigid_status::*;
use super::types::*;
use crate::gaussian::{Conversion, Pose3DGaussian, Pose3DGaussianInf, SutParameters, pose3d};

/// `method` of the 6D ↔ 7D conversions: first-order, `C' = J C Jᵀ`.
///
/// \ingroup gaussian
pub const RIGID_CONVERSION_LINEAR: i32 = 0;
/// `method` of the 6D ↔ 7D conversions: the scaled unscented transform.
///
/// \ingroup gaussian
pub const RIGID_CONVERSION_UNSCENTED: i32 = 1;

/// Parameters of the scaled unscented transform (MRPT
/// `transform_gaussian_unscented`): `alpha > 0`, `kappa > −n` (n = input
/// dimension), `beta`. A NULL pointer means MRPT's 1e-3, 0, 2.
///
/// \ingroup gaussian
#[repr(C)]
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct rigid_sut_parameters {
    /// Spread of the sigma points, `> 0`.
    pub alpha: f64,
    /// Secondary scaling, `> −n`.
    pub kappa: f64,
    /// Prior knowledge of the distribution (2 for a Gaussian).
    pub beta: f64,
}

/// The conversion selected by `method` and `sut` (input dimension `n`). A
/// non-NULL `sut` is checked whatever the method (NON_FINITE, or
/// INVALID_ARGUMENT for alpha ≤ 0 or kappa ≤ −n), though only the unscented
/// method reads its values: no NaN is accepted anywhere.
pub(crate) unsafe fn conversion_in(method: i32, sut: *const rigid_sut_parameters, n: f64) -> FfiResult<Conversion> {
    let params = if sut.is_null() {
        SutParameters::default()
    } else {
        let s = input!(read(sut)?);
        super::guard::finite(&[s.alpha, s.kappa, s.beta])?;
        if !(s.alpha > 0.0 && s.kappa > -n) {
            return Err(RIGID_STATUS_INVALID_ARGUMENT);
        }
        SutParameters { alpha: s.alpha, kappa: s.kappa, beta: s.beta }
    };
    match method {
        RIGID_CONVERSION_LINEAR => Ok(Conversion::Linear),
        RIGID_CONVERSION_UNSCENTED => Ok(Conversion::Unscented(params)),
        _ => Err(RIGID_STATUS_INVALID_ARGUMENT),
    }
}

/// `out = a ⊕ b` for independent Gaussians (MRPT `operator+` / `+=`; tutorial
/// eq. 5.2): `C = J_a C_a J_aᵀ + J_b C_b J_bᵀ` with the Jacobians of
/// `rigid_pose3d_pdf_jacobians_pose_composition`. MRPT converts to 7D, composes
/// and converts back; rigid composes in 6D (equal to ≤ 1e-10 relative outside
/// MRPT's q→YPR band, exact in it). Statuses: OK, NULL_ARGUMENT, NON_FINITE, NOT_A_ROTATION,
/// NOT_SYMMETRIC_PSD, INVALID_ARGUMENT, NOT_REPRESENTABLE.
///
/// \ingroup gaussian
#[must_use]
#[unsafe(no_mangle)]
pub unsafe extern "C" fn rigid_pose3d_pdf_gaussian_compose(
    a: *const rigid_pose3d_pdf_gaussian,
    b: *const rigid_pose3d_pdf_gaussian,
    out: *mut rigid_pose3d_pdf_gaussian,
) -> rigid_status {
    guard(|| {
        required(out)?;
        let (a, b) = input!(read_pdf6_pair(a, b)?);
        output!(out6(out, &a.compose(&b)))
    })
}

/// `out = a ⊕ u` for a fixed pose `u` (MRPT `operator+=(const CPose3D&)`):
/// `C = J_a C_a J_aᵀ`. Statuses: as `rigid_pose3d_pdf_gaussian_compose`.
///
/// \ingroup gaussian
#[must_use]
#[unsafe(no_mangle)]
pub unsafe extern "C" fn rigid_pose3d_pdf_gaussian_compose_pose(
    a: *const rigid_pose3d_pdf_gaussian,
    u: *const rigid_pose3d,
    out: *mut rigid_pose3d_pdf_gaussian,
) -> rigid_status {
    guard(|| {
        required(out)?;
        let (a, u) = input!((in6(a)?, read_pose3d(u)?));
        output!(out6(out, &a.compose_pose(&u)))
    })
}

/// `out = a ⊖ b = b⁻¹ ⊕ a` for independent Gaussians (MRPT `operator-` / `-=`).
/// Statuses: as `rigid_pose3d_pdf_gaussian_compose`.
///
/// \ingroup gaussian
#[must_use]
#[unsafe(no_mangle)]
pub unsafe extern "C" fn rigid_pose3d_pdf_gaussian_inverse_compose(
    a: *const rigid_pose3d_pdf_gaussian,
    b: *const rigid_pose3d_pdf_gaussian,
    out: *mut rigid_pose3d_pdf_gaussian,
) -> rigid_status {
    guard(|| {
        required(out)?;
        let (a, b) = input!(read_pdf6_pair(a, b)?);
        output!(out6(out, &a.inverse_compose(&b)))
    })
}

/// `out = a⁻¹`, `C = J C Jᵀ` with `rigid_pose3d_pdf_inverse_jacobian` (MRPT
/// `inverse()` / unary `operator-`; tutorial eq. 6.5). Statuses: as
/// `rigid_pose3d_pdf_gaussian_compose`.
///
/// \ingroup gaussian
#[must_use]
#[unsafe(no_mangle)]
pub unsafe extern "C" fn rigid_pose3d_pdf_gaussian_inverse(
    a: *const rigid_pose3d_pdf_gaussian,
    out: *mut rigid_pose3d_pdf_gaussian,
) -> rigid_status {
    guard(|| {
        required(out)?;
        let a = input!(in6(a)?);
        output!(out6(out, &a.inverse()))
    })
}

/// `out = base ⊕ a`, `C = J_u C Jᵤᵀ` (MRPT `changeCoordinatesReference`).
/// Statuses: as `rigid_pose3d_pdf_gaussian_compose`.
///
/// \ingroup gaussian
#[must_use]
#[unsafe(no_mangle)]
pub unsafe extern "C" fn rigid_pose3d_pdf_gaussian_change_coordinates_reference(
    a: *const rigid_pose3d_pdf_gaussian,
    base: *const rigid_pose3d,
    out: *mut rigid_pose3d_pdf_gaussian,
) -> rigid_status {
    guard(|| {
        required(out)?;
        let (a, base) = input!((in6(a)?, read_pose3d(base)?));
        output!(out6(out, &a.change_coordinates_reference(&base)))
    })
}

/// `out = x ⊕ u` for correlated poses: means `x`, `u` and their joint row-major
/// 12x12 covariance `joint_cov` over `[x; u]` (each `x y z yaw pitch roll`):
/// `C = [J_x J_u] Σ [J_x J_u]ᵀ`. Beyond MRPT, which assumes independence.
/// Statuses: as `rigid_pose3d_pdf_gaussian_compose`.
///
/// \ingroup gaussian
#[must_use]
#[unsafe(no_mangle)]
pub unsafe extern "C" fn rigid_pose3d_pdf_gaussian_compose_correlated(
    x: *const rigid_pose3d,
    u: *const rigid_pose3d,
    joint_cov: *const f64,
    out: *mut rigid_pose3d_pdf_gaussian,
) -> rigid_status {
    guard(|| {
        required(out)?;
        let (x, u) = input!((read_pose3d(x)?, read_pose3d(u)?));
        let joint = covariance_in::<12>(&input!(read_finite::<144>(joint_cov)?))?;
        output!(out6(out, &Pose3DGaussian::compose_correlated(&x, &u, &joint)))
    })
}

/// Mahalanobis distance `√(Δᵀ (C_a + C_b)⁻¹ Δ)` into `out`, Δ the raw difference
/// of the 6-vectors, angles not wrapped (MRPT `mahalanobisDistanceTo`). A
/// dimension where `C_a + C_b` has zero variance counts only if Δ is non-zero
/// there, and then the distance is +∞. Statuses: OK, NULL_ARGUMENT, NON_FINITE, NOT_A_ROTATION,
/// NOT_SYMMETRIC_PSD, INVALID_ARGUMENT, SINGULAR.
///
/// \ingroup gaussian
#[must_use]
#[unsafe(no_mangle)]
pub unsafe extern "C" fn rigid_pose3d_pdf_gaussian_mahalanobis_distance_to(
    a: *const rigid_pose3d_pdf_gaussian,
    b: *const rigid_pose3d_pdf_gaussian,
    out: *mut f64,
) -> rigid_status {
    guard(|| {
        required(out)?;
        let (a, b) = input!(read_pdf6_pair(a, b)?);
        let d = a.mahalanobis_distance_to(&b)?;
        output!(write(out, d));
        Ok(())
    })
}

/// One sample into `out` from 6 caller-supplied standard-normal draws `z`
/// (MRPT `drawSingleSample`, with no generator inside): `[t; ypr] = μ + L z`,
/// `L Lᵀ = C` (Cholesky; a zero-variance direction gets no noise), angles
/// wrapped as `rigid_pose3d_from_xyz_yaw_pitch_roll`. Statuses: OK, NULL_ARGUMENT, NON_FINITE,
/// NOT_A_ROTATION, NOT_SYMMETRIC_PSD, INVALID_ARGUMENT, NOT_REPRESENTABLE.
///
/// \ingroup gaussian
#[must_use]
#[unsafe(no_mangle)]
pub unsafe extern "C" fn rigid_pose3d_pdf_gaussian_draw_single_sample(
    a: *const rigid_pose3d_pdf_gaussian,
    z: *const f64,
    out: *mut rigid_pose3d,
) -> rigid_status {
    guard(|| {
        required(out)?;
        let a = input!(in6(a)?);
        let z = input!(read_finite::<6>(z)?);
        let s = rigid_pose3d::from_core(&a.sample(&z));
        if !s.is_valid() {
            return Err(RIGID_STATUS_NOT_REPRESENTABLE);
        }
        output!(write(out, s));
        Ok(())
    })
}

/// 7D → 6D (MRPT `CPose3DPDFGaussian(const CPose3DQuatPDFGaussian&)` /
/// `copyFrom`): `method` `RIGID_CONVERSION_LINEAR` (angles of q/‖q‖,
/// `C = J C Jᵀ`, J = diag(I, ∂ypr/∂q)) or `RIGID_CONVERSION_UNSCENTED` with
/// `sut` (NULL: MRPT's parameters; checked whenever not NULL), chosen per call where MRPT reads the global
/// `USE_SUT_QUAT2EULER_CONVERSION`. Statuses: OK, NULL_ARGUMENT, NON_FINITE, ZERO_QUATERNION,
/// NOT_SYMMETRIC_PSD, INVALID_ARGUMENT (method, sut), NOT_REPRESENTABLE.
///
/// \ingroup gaussian
#[must_use]
#[unsafe(no_mangle)]
pub unsafe extern "C" fn rigid_pose3d_pdf_gaussian_from_pose3d_quat_pdf_gaussian(
    g: *const rigid_pose3d_quat_pdf_gaussian,
    method: i32,
    sut: *const rigid_sut_parameters,
    out: *mut rigid_pose3d_pdf_gaussian,
) -> rigid_status {
    guard(|| {
        required(out)?;
        let m = input!(conversion_in(method, sut, 7.0)?);
        let g = input!(read_pdf7(g)?);
        let r = crate::gaussian::quat_to_pose3d(&g, m).ok_or(RIGID_STATUS_ZERO_QUATERNION)?;
        output!(out6(out, &r))
    })
}

/// The 6x6 Jacobians of `[t; ypr](x ⊕ u)` with respect to `[t; ypr]` of `x`
/// (`out_df_dx`) and of `u` (`out_df_du`), row-major, both required (MRPT
/// `CPose3DPDF::jacobiansPoseComposition`; tutorial eq. 5.3–5.4). Statuses: OK, NULL_ARGUMENT,
/// NON_FINITE, NOT_A_ROTATION, INVALID_ARGUMENT, NOT_REPRESENTABLE.
///
/// \ingroup gaussian
#[must_use]
#[unsafe(no_mangle)]
pub unsafe extern "C" fn rigid_pose3d_pdf_jacobians_pose_composition(
    x: *const rigid_pose3d,
    u: *const rigid_pose3d,
    out_df_dx: *mut f64,
    out_df_du: *mut f64,
) -> rigid_status {
    guard(|| {
        required(out_df_dx)?;
        required(out_df_du)?;
        let (x, u) = input!((read_pose3d(x)?, read_pose3d(u)?));
        let (jx, ju) = pose3d::composition_jacobians(&x, &u);
        let (mut ax, mut au) = ([0.0; 36], [0.0; 36]);
        matrix_rows::<6>(&jx.to_matrix(), &mut ax)?;
        matrix_rows::<6>(&ju.to_matrix(), &mut au)?;
        pass!({
            write(out_df_dx.cast::<[f64; 36]>(), ax);
            write(out_df_du.cast::<[f64; 36]>(), au);
        });
        Ok(())
    })
}

/// The row-major 6x6 Jacobian of `[t; ypr](p⁻¹)` with respect to `[t; ypr](p)`
/// (the propagation of `rigid_pose3d_pdf_gaussian_inverse`). Statuses: OK, NULL_ARGUMENT,
/// NON_FINITE, NOT_A_ROTATION, INVALID_ARGUMENT, NOT_REPRESENTABLE.
///
/// \ingroup gaussian
#[must_use]
#[unsafe(no_mangle)]
pub unsafe extern "C" fn rigid_pose3d_pdf_inverse_jacobian(p: *const rigid_pose3d, out: *mut f64) -> rigid_status {
    super::guard::matrix_out(out, || Ok(pose3d::inverse_jacobian(&input!(read_pose3d(p)?)).to_matrix::<6>()))
}

/// `out = p ⊕ l`, pose and point independent Gaussians: `C = J_p C_p J_pᵀ +
/// R C_l Rᵀ` (tutorial eq. 3.1–3.3). Beyond MRPT, whose point PDFs take a
/// fixed pose. Statuses: as `rigid_pose3d_pdf_gaussian_compose`.
///
/// \ingroup gaussian
#[must_use]
#[unsafe(no_mangle)]
pub unsafe extern "C" fn rigid_pose3d_pdf_gaussian_compose_point(
    p: *const rigid_pose3d_pdf_gaussian,
    l: *const rigid_point3d_pdf_gaussian,
    out: *mut rigid_point3d_pdf_gaussian,
) -> rigid_status {
    guard(|| {
        required(out)?;
        let (p, l) = input!((in6(p)?, read(l)?.to_core()?));
        let o = rigid_point3d_pdf_gaussian::from_core(&crate::gaussian::Point3DGaussian::compose_from(&p, &l))?;
        output!(write(out, o));
        Ok(())
    })
}

/// `out = g ⊖ p = Rᵀ(g − t)`, independent Gaussians (tutorial eq. 4.1–4.2).
/// Statuses: as `rigid_pose3d_pdf_gaussian_compose`.
///
/// \ingroup gaussian
#[must_use]
#[unsafe(no_mangle)]
pub unsafe extern "C" fn rigid_pose3d_pdf_gaussian_inverse_compose_point(
    p: *const rigid_pose3d_pdf_gaussian,
    g: *const rigid_point3d_pdf_gaussian,
    out: *mut rigid_point3d_pdf_gaussian,
) -> rigid_status {
    guard(|| {
        required(out)?;
        let (p, g) = input!((in6(p)?, read(g)?.to_core()?));
        let o = rigid_point3d_pdf_gaussian::from_core(&crate::gaussian::Point3DGaussian::inverse_compose_from(&g, &p))?;
        output!(write(out, o));
        Ok(())
    })
}

/// Information form of `g` (MRPT `CPose3DPDFGaussianInf::copyFrom`):
/// `cov_inv = cov⁻¹`. Statuses: OK, NULL_ARGUMENT, NON_FINITE, NOT_A_ROTATION,
/// NOT_SYMMETRIC_PSD, INVALID_ARGUMENT, SINGULAR (cov not positive definite).
///
/// \ingroup gaussian
#[must_use]
#[unsafe(no_mangle)]
pub unsafe extern "C" fn rigid_pose3d_pdf_gaussian_inf_from_pose3d_pdf_gaussian(
    g: *const rigid_pose3d_pdf_gaussian,
    out: *mut rigid_pose3d_pdf_gaussian_inf,
) -> rigid_status {
    guard(|| {
        required(out)?;
        let g = input!(in6(g)?);
        output!(out6i(out, &Pose3DGaussianInf::from_gaussian(&g)?))
    })
}

/// Covariance form of `g` (MRPT `CPose3DPDFGaussianInf::getCovarianceAndMean`).
/// Statuses: as `rigid_pose3d_pdf_gaussian_inf_from_pose3d_pdf_gaussian`.
///
/// \ingroup gaussian
#[must_use]
#[unsafe(no_mangle)]
pub unsafe extern "C" fn rigid_pose3d_pdf_gaussian_inf_to_pose3d_pdf_gaussian(
    g: *const rigid_pose3d_pdf_gaussian_inf,
    out: *mut rigid_pose3d_pdf_gaussian,
) -> rigid_status {
    guard(|| {
        required(out)?;
        let g = input!(in6i(g)?);
        output!(out6(out, &g.to_gaussian()?))
    })
}

/// `out = a ⊕ b` in information form (MRPT `CPose3DPDFGaussianInf::operator+=`,
/// through the covariance forms). Statuses: OK, NULL_ARGUMENT, NON_FINITE, NOT_A_ROTATION,
/// NOT_SYMMETRIC_PSD, INVALID_ARGUMENT, SINGULAR, NOT_REPRESENTABLE.
///
/// \ingroup gaussian
#[must_use]
#[unsafe(no_mangle)]
pub unsafe extern "C" fn rigid_pose3d_pdf_gaussian_inf_compose(
    a: *const rigid_pose3d_pdf_gaussian_inf,
    b: *const rigid_pose3d_pdf_gaussian_inf,
    out: *mut rigid_pose3d_pdf_gaussian_inf,
) -> rigid_status {
    guard(|| {
        required(out)?;
        let (a, b) = input!(read_pdf6_inf_pair(a, b)?);
        output!(out6i(out, &a.compose(&b)?))
    })
}

/// `out = a ⊖ b` in information form (MRPT `operator-=`). Statuses: as
/// `rigid_pose3d_pdf_gaussian_inf_compose`.
///
/// \ingroup gaussian
#[must_use]
#[unsafe(no_mangle)]
pub unsafe extern "C" fn rigid_pose3d_pdf_gaussian_inf_inverse_compose(
    a: *const rigid_pose3d_pdf_gaussian_inf,
    b: *const rigid_pose3d_pdf_gaussian_inf,
    out: *mut rigid_pose3d_pdf_gaussian_inf,
) -> rigid_status {
    guard(|| {
        required(out)?;
        let (a, b) = input!(read_pdf6_inf_pair(a, b)?);
        output!(out6i(out, &a.inverse_compose(&b)?))
    })
}

/// `out = a ⊕ u`, `u` fixed: `Λ' = J⁻ᵀ Λ J⁻¹`. Deviation: MRPT
/// `CPose3DPDFGaussianInf::operator+=(const CPose3D&)` applies `J Λ Jᵀ`, the
/// covariance formula, to the information matrix. Statuses: OK, NULL_ARGUMENT, NON_FINITE,
/// NOT_A_ROTATION, NOT_SYMMETRIC_PSD, INVALID_ARGUMENT, SINGULAR, NOT_REPRESENTABLE.
///
/// \ingroup gaussian
#[must_use]
#[unsafe(no_mangle)]
pub unsafe extern "C" fn rigid_pose3d_pdf_gaussian_inf_compose_pose(
    a: *const rigid_pose3d_pdf_gaussian_inf,
    u: *const rigid_pose3d,
    out: *mut rigid_pose3d_pdf_gaussian_inf,
) -> rigid_status {
    guard(|| {
        required(out)?;
        let (a, u) = input!((in6i(a)?, read_pose3d(u)?));
        output!(out6i(out, &a.compose_pose(&u)?))
    })
}

/// `out = a⁻¹`: `Λ' = J⁻ᵀ Λ J⁻¹`. Deviation: MRPT
/// `CPose3DPDFGaussianInf::inverse()` inverts a zero matrix and returns NaN.
/// Statuses: as `rigid_pose3d_pdf_gaussian_inf_compose_pose`.
///
/// \ingroup gaussian
#[must_use]
#[unsafe(no_mangle)]
pub unsafe extern "C" fn rigid_pose3d_pdf_gaussian_inf_inverse(
    a: *const rigid_pose3d_pdf_gaussian_inf,
    out: *mut rigid_pose3d_pdf_gaussian_inf,
) -> rigid_status {
    guard(|| {
        required(out)?;
        let a = input!(in6i(a)?);
        output!(out6i(out, &a.inverse()?))
    })
}

/// `out = base ⊕ a`: `Λ' = J_u⁻ᵀ Λ J_u⁻¹` (MRPT `changeCoordinatesReference`).
/// Statuses: as `rigid_pose3d_pdf_gaussian_inf_compose_pose`.
///
/// \ingroup gaussian
#[must_use]
#[unsafe(no_mangle)]
pub unsafe extern "C" fn rigid_pose3d_pdf_gaussian_inf_change_coordinates_reference(
    a: *const rigid_pose3d_pdf_gaussian_inf,
    base: *const rigid_pose3d,
    out: *mut rigid_pose3d_pdf_gaussian_inf,
) -> rigid_status {
    guard(|| {
        required(out)?;
        let (a, base) = input!((in6i(a)?, read_pose3d(base)?));
        output!(out6i(out, &a.change_coordinates_reference(&base)?))
    })
}
