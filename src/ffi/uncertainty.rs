//! Exports for the remaining members of MRPT's Gaussian pose PDFs: the
//! density (`evaluatePDF`, `evaluateNormalizedPDF`), the entropy
//! (`getCovarianceEntropy`), many samples (`drawManySamples`), the uncertain
//! point through a Gaussian quaternion pose, and the conversion Jacobians.

use super::batch::array_overlap;
use super::guard::{
    FfiResult, finite_out, guard, input, output, pass, read, read_finite, required, write, write_matrix,
};
use super::pdf_types::*;
use super::pdf_types::{read_pdf6 as in6, read_pdf7 as in7};
use super::status::rigid_status;
use super::status::rigid_status::*;
use super::types::*;
use crate::gaussian::{Point3DGaussian, checked_covariance_entropy, cholesky_psd, conversion};

fn scaled_flag(normalized: i32) -> FfiResult<bool> {
    super::guard::flag(normalized)
}

/// The density of `g` at `x` into `out`: the normal density of the 6-vector
/// `x − μ` (angle differences wrapped to [−π, π)), or with `normalized` 1 its
/// exponential alone, `exp(−½ dᵀC⁻¹d)` ≤ 1 (MRPT `evaluatePDF` /
/// `evaluateNormalizedPDF`, which are stubs for `CPose3DPDFGaussian` in MRPT
/// 2.5.8). Statuses: OK, NULL_ARGUMENT, NON_FINITE, NOT_A_ROTATION,
/// NOT_SYMMETRIC_PSD, INVALID_ARGUMENT (normalized, record), SINGULAR (C not
/// positive definite), NOT_REPRESENTABLE (a density beyond the double range).
///
/// \ingroup gaussian
#[must_use]
#[unsafe(no_mangle)]
pub unsafe extern "C" fn rigid_pose3d_pdf_gaussian_evaluate_pdf(
    g: *const rigid_pose3d_pdf_gaussian,
    x: *const rigid_pose3d,
    normalized: i32,
    out: *mut f64,
) -> rigid_status {
    guard(|| {
        required(out)?;
        let (g, x) = input!((in6(g)?, read(x)?.to_core()?));
        let v = g.evaluate_pdf(&x, scaled_flag(normalized)?)?;
        finite_out(&[v])?;
        output!(write(out, v));
        Ok(())
    })
}

/// The density of `g` at `x` over the raw 7-vector `x − μ` (MRPT
/// `CPose3DQuatPDFGaussian::evaluatePDF`, `evaluateNormalizedPDF` with
/// `normalized` 1). SINGULAR where the smallest eigenvalue of C is within
/// 1e-9 of the largest: every covariance converted from 6D has rank 6
/// (MRPT returns garbage there, 8e13 at the mean). Statuses: OK, NULL_ARGUMENT,
/// NON_FINITE, ZERO_QUATERNION, NOT_SYMMETRIC_PSD, INVALID_ARGUMENT
/// (normalized), SINGULAR, NOT_REPRESENTABLE.
///
/// \ingroup gaussian
#[must_use]
#[unsafe(no_mangle)]
pub unsafe extern "C" fn rigid_pose3d_quat_pdf_gaussian_evaluate_pdf(
    g: *const rigid_pose3d_quat_pdf_gaussian,
    x: *const rigid_pose3d_quat,
    normalized: i32,
    out: *mut f64,
) -> rigid_status {
    guard(|| {
        required(out)?;
        let (g, xr) = input!((in7(g)?, read(x)?));
        xr.to_core()?;
        let x = crate::Pose3DQuat {
            t: crate::Vec3::new(xr.x, xr.y, xr.z),
            q: crate::Quaternion::new(xr.qr, xr.qx, xr.qy, xr.qz),
        };
        let v = g.evaluate_pdf(&x, scaled_flag(normalized)?)?;
        finite_out(&[v])?;
        output!(write(out, v));
        Ok(())
    })
}

/// `½(6 + 6·ln 2π + ln max(det C, ε))` into `out` (MRPT
/// `getCovarianceEntropy`, ε the double epsilon as MRPT's floor). Statuses:
/// OK, NULL_ARGUMENT, NON_FINITE, NOT_A_ROTATION, NOT_SYMMETRIC_PSD,
/// INVALID_ARGUMENT (record).
///
/// \ingroup gaussian
#[must_use]
#[unsafe(no_mangle)]
pub unsafe extern "C" fn rigid_pose3d_pdf_gaussian_get_covariance_entropy(
    g: *const rigid_pose3d_pdf_gaussian,
    out: *mut f64,
) -> rigid_status {
    guard(|| {
        required(out)?;
        // The covariance checked with the entropy, from one factorization.
        // SAFETY: `g` is checked for NULL by `unchecked` before the field's address is taken (`addr_of!`, no read).
        let (mean, cov) = unsafe { unchecked::<_, 6>(g, |p| core::ptr::addr_of!((*p).cov).cast::<f64>())? };
        mean.to_core()?;
        let e = checked_covariance_entropy(&cov).map_err(|e| covariance_status(e, &[&cov]))?;
        output!(write(out, e));
        Ok(())
    })
}

/// `½(7 + 7·ln 2π + ln max(det C, ε))` into `out` (MRPT
/// `CPose3DQuatPDFGaussian::getCovarianceEntropy`). Statuses: OK,
/// NULL_ARGUMENT, NON_FINITE, ZERO_QUATERNION, NOT_SYMMETRIC_PSD.
///
/// \ingroup gaussian
#[must_use]
#[unsafe(no_mangle)]
pub unsafe extern "C" fn rigid_pose3d_quat_pdf_gaussian_get_covariance_entropy(
    g: *const rigid_pose3d_quat_pdf_gaussian,
    out: *mut f64,
) -> rigid_status {
    guard(|| {
        required(out)?;
        // SAFETY: `g` is checked for NULL by `unchecked` before the field's address is taken (`addr_of!`, no read).
        let (mean, cov) = unsafe { unchecked::<_, 7>(g, |p| core::ptr::addr_of!((*p).cov).cast::<f64>())? };
        mean.to_core()?;
        let e = checked_covariance_entropy(&cov).map_err(|e| covariance_status(e, &[&cov]))?;
        output!(write(out, e));
        Ok(())
    })
}

/// The samples `sample(zₖ)` of the `n` rows of D draws at `z` into
/// `out[k]`: `z` and `out` must not overlap (INVALID_ARGUMENT); every
/// sample is made and checked before any is written (MRPT `drawManySamples`).
unsafe fn draw_many<const D: usize, R>(
    z: *const f64,
    n: usize,
    out: *mut R,
    sample: impl Fn(&[f64; D]) -> FfiResult<R>,
) -> FfiResult<()> {
    if n == 0 {
        return Ok(());
    }
    required(out)?;
    if z.is_null() {
        return Err(RIGID_STATUS_NULL_ARGUMENT);
    }
    if array_overlap(z.cast::<[f64; D]>(), n, out, n)? {
        return Err(RIGID_STATUS_INVALID_ARGUMENT);
    }
    // SAFETY: k < n rows of D doubles behind `z` (ffi contract 1, 3).
    let draw = |k: usize| unsafe { read_finite::<D>(z.add(D * k)) };
    for k in 0..n {
        sample(&draw(k)?)?;
    }
    for k in 0..n {
        let s = sample(&draw(k)?)?;
        // SAFETY: k < n records behind `out`, which overlaps no input (checked) (ffi contract 1, 3).
        unsafe { write(out.add(k), s) };
    }
    Ok(())
}

/// `n` samples into `out[k]` from the caller's standard-normal draws `z`
/// (n×6, row k for sample k): `rigid_pose3d_pdf_gaussian_draw_single_sample`
/// of each with one factorization (MRPT `drawManySamples`). `z` and `out`
/// must not overlap. Every sample is checked before any is written.
/// Statuses: OK, NULL_ARGUMENT, NON_FINITE, NOT_A_ROTATION,
/// NOT_SYMMETRIC_PSD, INVALID_ARGUMENT (n, overlap, record), NOT_REPRESENTABLE.
///
/// \ingroup gaussian
#[must_use]
#[unsafe(no_mangle)]
pub unsafe extern "C" fn rigid_pose3d_pdf_gaussian_draw_many_samples(
    g: *const rigid_pose3d_pdf_gaussian,
    z: *const f64,
    n: usize,
    out: *mut rigid_pose3d,
) -> rigid_status {
    guard(|| {
        let g = input!(in6(g)?);
        let l = cholesky_psd(&g.cov);
        let sample = |z: &[f64; 6]| {
            let s = rigid_pose3d::from_core(&g.sample_with(&l, z));
            if s.is_valid() { Ok(s) } else { Err(RIGID_STATUS_NOT_REPRESENTABLE) }
        };
        pass!(draw_many(z, n, out, sample))
    })
}

/// `n` samples of the 7-vector `μ + L zₖ` into `out[k]` from `z` (n×7)
/// (MRPT `CPose3DQuatPDFGaussian::drawManySamples`; quaternions not
/// renormalized, as MRPT). `z` and `out` must not overlap. Statuses: OK,
/// NULL_ARGUMENT, NON_FINITE, ZERO_QUATERNION, NOT_SYMMETRIC_PSD,
/// INVALID_ARGUMENT (n, overlap), NOT_REPRESENTABLE.
///
/// \ingroup gaussian
#[must_use]
#[unsafe(no_mangle)]
pub unsafe extern "C" fn rigid_pose3d_quat_pdf_gaussian_draw_many_samples(
    g: *const rigid_pose3d_quat_pdf_gaussian,
    z: *const f64,
    n: usize,
    out: *mut rigid_pose3d_quat,
) -> rigid_status {
    guard(|| {
        let g = input!(in7(g)?);
        let l = cholesky_psd(&g.cov);
        let sample = |z: &[f64; 7]| {
            let s = g.sample_with(&l, z);
            finite_out(&[s.t.x, s.t.y, s.t.z, s.q.r, s.q.x, s.q.y, s.q.z])?;
            Ok(rigid_pose3d_quat::from_core(&s))
        };
        pass!(draw_many(z, n, out, sample))
    })
}

/// `out = p ⊕ l` for independent Gaussians, the pose a quaternion pose:
/// `C = J_p C_p J_pᵀ + R C_l Rᵀ`, J_p the 3x7 of
/// `rigid_pose3d_quat_compose_point` (tutorial eq. 3.8–3.10). Beyond MRPT.
/// Statuses: OK, NULL_ARGUMENT, NON_FINITE, ZERO_QUATERNION,
/// NOT_SYMMETRIC_PSD, NOT_REPRESENTABLE.
///
/// \ingroup gaussian
#[must_use]
#[unsafe(no_mangle)]
pub unsafe extern "C" fn rigid_pose3d_quat_pdf_gaussian_compose_point(
    p: *const rigid_pose3d_quat_pdf_gaussian,
    l: *const rigid_point3d_pdf_gaussian,
    out: *mut rigid_point3d_pdf_gaussian,
) -> rigid_status {
    guard(|| {
        required(out)?;
        let (p, l) = input!((in7(p)?, read(l)?.to_core()?));
        let g = Point3DGaussian::compose_from_quat(&p, &l).ok_or(RIGID_STATUS_ZERO_QUATERNION)?;
        let o = rigid_point3d_pdf_gaussian::from_core(&g)?;
        output!(write(out, o));
        Ok(())
    })
}

/// `out = g ⊖ p = R(q)ᵀ(g − t)` for independent Gaussians (tutorial eq.
/// 4.3–4.5). Beyond MRPT. Statuses: as
/// `rigid_pose3d_quat_pdf_gaussian_compose_point`.
///
/// \ingroup gaussian
#[must_use]
#[unsafe(no_mangle)]
pub unsafe extern "C" fn rigid_pose3d_quat_pdf_gaussian_inverse_compose_point(
    p: *const rigid_pose3d_quat_pdf_gaussian,
    g: *const rigid_point3d_pdf_gaussian,
    out: *mut rigid_point3d_pdf_gaussian,
) -> rigid_status {
    guard(|| {
        required(out)?;
        let (p, g) = input!((in7(p)?, read(g)?.to_core()?));
        let l = Point3DGaussian::inverse_compose_from_quat(&g, &p).ok_or(RIGID_STATUS_ZERO_QUATERNION)?;
        let o = rigid_point3d_pdf_gaussian::from_core(&l)?;
        output!(write(out, o));
        Ok(())
    })
}

/// The 7x6 Jacobian of the 6D → 7D conversion at `p` into `out`
/// (row-major): `∂[t; q]/∂[t; yaw, pitch, roll] = diag(I₃, ∂q/∂ypr)` (eq.
/// 2.8), as MRPT's linear `CPose3DQuatPDFGaussian(const CPose3DPDFGaussian&)`
/// uses. Statuses: OK, NULL_ARGUMENT, NON_FINITE, NOT_A_ROTATION,
/// INVALID_ARGUMENT (record).
///
/// \ingroup gaussian
#[must_use]
#[unsafe(no_mangle)]
pub unsafe extern "C" fn rigid_pose3d_to_quat_jacobian(p: *const rigid_pose3d, out: *mut f64) -> rigid_status {
    guard(|| {
        required(out)?;
        let p = input!(read(p)?).to_core()?;
        output!(write_matrix(out, &conversion::pose3d_to_quat_jacobian(&p)));
        Ok(())
    })
}

/// The 6x7 Jacobian of the 7D → 6D conversion at `p` into `out`
/// (row-major): `diag(I₃, ∂ypr/∂q · J_norm(q))`, as MRPT's linear
/// `CPose3DPDFGaussian(const CPose3DQuatPDFGaussian&)` uses (exact at gimbal
/// lock, where MRPT's is not). Statuses: OK, NULL_ARGUMENT, NON_FINITE,
/// ZERO_QUATERNION, NOT_REPRESENTABLE.
///
/// \ingroup gaussian
#[must_use]
#[unsafe(no_mangle)]
pub unsafe extern "C" fn rigid_pose3d_quat_to_pose3d_jacobian(
    p: *const rigid_pose3d_quat,
    out: *mut f64,
) -> rigid_status {
    guard(|| {
        required(out)?;
        let (p, e) = input!(read(p)?).to_core_exponent()?;
        // A quaternion beyond the normal range was rescaled by an exact power
        // of two (q_s = 2⁻ᵉ·q): the derivative in q is 2⁻ᵉ times that in q_s.
        let mut j = conversion::quat_to_pose3d_jacobian(&p).ok_or(RIGID_STATUS_ZERO_QUATERNION)?;
        raw_q_columns(&mut j, e);
        finite_out(j.as_slice())?;
        output!(write_matrix(out, &j));
        Ok(())
    })
}
