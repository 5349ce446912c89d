//! Exports for `rigid_quaternion` (MRPT `mrpt::math::CQuaternion`).
//!
//! Functions that use a quaternion as a rotation take the rotation of `q/‖q‖`
//! and return ZERO_QUATERNION for (0, 0, 0, 0).

use super::guard::{
    FfiResult, finite, finite_out, guard, input, kernel, matrix_out, output, pass, read, read_finite, required,
    rotation_vector, with_kernel, write, write_matrix, write_optional,
};
use super::status::rigid_status;
use super::status::rigid_status::*;
use super::types::*;
#[cfg(target_arch = "x86_64")]
use crate::simd;
use crate::{Quaternion, Vec3};

#[inline(always)]
unsafe fn write_quat(out: *mut rigid_quaternion, q: &Quaternion) {
    output!(write(out, rigid_quaternion::from_core(q)))
}

/// `out` = (1, 0, 0, 0), as `RIGID_QUATERNION_IDENTITY` (MRPT `CQuaternion()`).
/// Statuses: OK, NULL_ARGUMENT.
///
/// \ingroup quaternion
#[must_use]
#[unsafe(no_mangle)]
pub unsafe extern "C" fn rigid_quaternion_identity(out: *mut rigid_quaternion) -> rigid_status {
    guard(|| {
        required(out)?;
        output!(write_quat(out, &Quaternion::IDENTITY));
        Ok(())
    })
}

/// `out = q/‖q‖` with qr ≥ 0 (MRPT `CQuaternion::normalize`; tutorial eq. 1.6).
/// `out` may alias `q`. Statuses: OK, NULL_ARGUMENT, NON_FINITE, ZERO_QUATERNION.
///
/// \ingroup quaternion
#[must_use]
#[unsafe(no_mangle)]
pub unsafe extern "C" fn rigid_quaternion_normalize(
    q: *const rigid_quaternion,
    out: *mut rigid_quaternion,
) -> rigid_status {
    // SAFETY: `q` is NULL (not taken) or valid for reads (ffi contract 1).
    if let Some(v) = unsafe { unit_band_quaternion(q) }
        && let Some(n) = v.normalize()
        && !out.is_null()
    {
        output!(write_quat(out, &n));
        return RIGID_STATUS_OK;
    }
    pass!(normalize_checked(q, out))
}

/// [`rigid_quaternion_normalize`] off the fast path.
#[cold]
#[inline(never)]
unsafe extern "C" fn normalize_checked(q: *const rigid_quaternion, out: *mut rigid_quaternion) -> rigid_status {
    guard(|| {
        required(out)?;
        let q = input!(read_rotation_quaternion(q)?);
        let n = q.normalize().ok_or(RIGID_STATUS_ZERO_QUATERNION)?;
        output!(write_quat(out, &n));
        Ok(())
    })
}

/// The row-major 4x4 Jacobian ∂(q/‖q‖)/∂q = (‖q‖²I − qqᵀ)/‖q‖³ into `out` (16
/// doubles) (MRPT `CQuaternion::normalizationJacobian`; tutorial eq. 1.7). At
/// ‖q‖ = 1 it is I − qqᵀ, not I. Statuses: OK, NULL_ARGUMENT, NON_FINITE,
/// ZERO_QUATERNION, NOT_REPRESENTABLE (‖q‖ below ~1e-308: entries beyond the
/// double range).
///
/// \ingroup quaternion
#[must_use]
#[unsafe(no_mangle)]
pub unsafe extern "C" fn rigid_quaternion_normalization_jacobian(
    q: *const rigid_quaternion,
    out: *mut f64,
) -> rigid_status {
    if !q.is_null()
        && !out.is_null()
        && let Some(j) = input!(q.read_unaligned()).to_core().normalization_jacobian_direct()
    {
        output!(write_matrix(out, &j));
        return RIGID_STATUS_OK;
    }
    pass!(normalization_jacobian_checked(q, out))
}

/// [`rigid_quaternion_normalization_jacobian`] off the fast path.
#[cold]
#[inline(never)]
unsafe extern "C" fn normalization_jacobian_checked(q: *const rigid_quaternion, out: *mut f64) -> rigid_status {
    matrix_out(out, || {
        let q = input!(read(q)?).to_core();
        finite(&q.to_array())?;
        q.normalization_jacobian_any().ok_or(RIGID_STATUS_ZERO_QUATERNION)
    })
}

/// `out = normalize(a ⊗ b)` (Hamilton product), qr ≥ 0 (MRPT
/// `CQuaternion::crossProduct`). `out` may alias `a` or `b`. Statuses: OK,
/// NULL_ARGUMENT, NON_FINITE, ZERO_QUATERNION.
///
/// \ingroup quaternion
#[must_use]
#[unsafe(no_mangle)]
pub unsafe extern "C" fn rigid_quaternion_cross_product(
    a: *const rigid_quaternion,
    b: *const rigid_quaternion,
    out: *mut rigid_quaternion,
) -> rigid_status {
    with_kernel(
        // SAFETY: `simd::took` runs the kernel only where the CPU has AVX2; the pointers are the export's (ffi contract 1, 2).
        kernel!(unsafe { simd::quaternion_cross_product(a.cast(), b.cast(), out.cast()) }),
        || pass!(cross_product_portable(a, b, out)),
    )
}

/// [`rigid_quaternion_cross_product`] without the SIMD kernel: what other CPUs run.
#[doc(hidden)]
pub unsafe fn cross_product_portable(
    a: *const rigid_quaternion,
    b: *const rigid_quaternion,
    out: *mut rigid_quaternion,
) -> rigid_status {
    guard(|| pass!(cross_product(a, b, out)))
}

#[inline(always)]
unsafe fn cross_product(
    a: *const rigid_quaternion,
    b: *const rigid_quaternion,
    out: *mut rigid_quaternion,
) -> FfiResult<()> {
    required(out)?;
    let (a, b) = input!((read_rotation_quaternion(a)?, read_rotation_quaternion(b)?));
    let r = Quaternion::cross_product(&a, &b).ok_or(RIGID_STATUS_ZERO_QUATERNION)?;
    output!(write_quat(out, &r));
    Ok(())
}

/// A point rotation: on the fast path (q in the unit band) the inputs are
/// checked through the result, which a NaN or ∞ in `p` makes non-finite.
#[inline(always)]
unsafe fn point_op<F: Fn(&Quaternion, &Vec3) -> Vec3>(
    q: *const rigid_quaternion,
    p: *const rigid_point3d,
    out: *mut rigid_point3d,
    op: F,
) -> rigid_status {
    // SAFETY: `q` is NULL (not taken) or valid for reads (ffi contract 1).
    if let Some(v) = unsafe { unit_band_quaternion(q) }
        && !p.is_null()
        && !out.is_null()
    {
        let r = op(&v, &input!(p.read_unaligned()).to_vec());
        if crate::tolerance::nan_probe(r.x + r.y + r.z) == 0.0 {
            output!(write(out, rigid_point3d::from_vec(&r)));
            return RIGID_STATUS_OK;
        }
    }
    pass!(point_op_checked(q, p, out, op))
}

/// [`point_op`] off the fast path.
#[cold]
#[inline(never)]
unsafe extern "C" fn point_op_checked<F: Fn(&Quaternion, &Vec3) -> Vec3>(
    q: *const rigid_quaternion,
    p: *const rigid_point3d,
    out: *mut rigid_point3d,
    op: F,
) -> rigid_status {
    guard(|| {
        required(out)?;
        let q = input!(read_rotation_quaternion(q)?);
        let p = input!(read_point(p)?);
        let r = op(&q, &p);
        // Overflowed midway on valid inputs: again on rescaled ones (`Rescaled`).
        let r = if finite_out(r.as_slice()).is_ok() {
            r
        } else {
            let s = Rescaled::of(&[&p]);
            s.back(&op(&q.rescaled().unwrap_or(q), &s.vector(&p)))?
        };
        output!(write(out, rigid_point3d::from_vec(&r)));
        Ok(())
    })
}

/// `out = q p q*`, the rotation of `p` by `q/‖q‖` (MRPT `CQuaternion::rotatePoint`).
/// `out` may alias `p`. Statuses: OK, NULL_ARGUMENT, NON_FINITE, ZERO_QUATERNION,
/// NOT_REPRESENTABLE.
///
/// \ingroup quaternion
#[must_use]
#[unsafe(no_mangle)]
pub unsafe extern "C" fn rigid_quaternion_rotate_point(
    q: *const rigid_quaternion,
    p: *const rigid_point3d,
    out: *mut rigid_point3d,
) -> rigid_status {
    pass!(point_op(q, p, out, Quaternion::rotate_point))
}

/// `out = q* p q`, the inverse rotation (MRPT `CQuaternion::inverseRotatePoint`).
/// `out` may alias `p`. Statuses: as `rigid_quaternion_rotate_point`.
///
/// \ingroup quaternion
#[must_use]
#[unsafe(no_mangle)]
pub unsafe extern "C" fn rigid_quaternion_inverse_rotate_point(
    q: *const rigid_quaternion,
    p: *const rigid_point3d,
    out: *mut rigid_point3d,
) -> rigid_status {
    pass!(point_op(q, p, out, Quaternion::inverse_rotate_point))
}

/// The row-major 3x3 rotation matrix of `q/‖q‖` into `out` (9 doubles) (MRPT
/// `CQuaternion::rotationMatrix`; tutorial eq. 2.19 with entry (1,1) corrected to
/// qr²+qx²−qy²−qz²). Statuses: OK, NULL_ARGUMENT, NON_FINITE, ZERO_QUATERNION.
///
/// \ingroup quaternion
#[must_use]
#[unsafe(no_mangle)]
pub unsafe extern "C" fn rigid_quaternion_rotation_matrix(q: *const rigid_quaternion, out: *mut f64) -> rigid_status {
    // SAFETY: `q` is NULL (not taken) or valid for reads (ffi contract 1).
    if let Some(v) = unsafe { unit_band_quaternion(q) }
        && !out.is_null()
    {
        output!(write_matrix(out, &v.rotation_matrix()));
        return RIGID_STATUS_OK;
    }
    pass!(rotation_matrix_checked(q, out))
}

/// [`rigid_quaternion_rotation_matrix`] off the fast path.
#[cold]
#[inline(never)]
unsafe extern "C" fn rotation_matrix_checked(q: *const rigid_quaternion, out: *mut f64) -> rigid_status {
    guard(|| {
        required(out)?;
        let q = input!(read_rotation_quaternion(q)?);
        output!(write_matrix(out, &q.rotation_matrix()));
        Ok(())
    })
}

/// The unit quaternion (qr ≥ 0) of a row-major 3x3 rotation `rot` (9 doubles),
/// by Shepperd's method: accurate at θ = π and at gimbal lock, where the
/// trace-only formula and the tutorial's §2.6 YPR route lose digits (errata N4).
/// Statuses: OK, NULL_ARGUMENT, NON_FINITE, NOT_A_ROTATION (tolerance 1e-9).
///
/// \ingroup quaternion
#[must_use]
#[unsafe(no_mangle)]
pub unsafe extern "C" fn rigid_quaternion_from_rotation_matrix(
    rot: *const f64,
    out: *mut rigid_quaternion,
) -> rigid_status {
    guard(|| {
        required(out)?;
        let m = input!(read_rotation(rot)?);
        output!(write_quat(out, &Quaternion::from_rotation_matrix(&m)));
        Ok(())
    })
}

/// Roll, pitch, yaw of `q/‖q‖` in radians, in MRPT's argument order (MRPT
/// `CQuaternion::rpy_and_jacobian(roll, pitch, yaw, dr_dq)`; tutorial eq.
/// 2.9–2.10 with atan2). Accurate everywhere, no tolerance band: MRPT snaps to
/// pitch = ±π/2 within 0.37° of the lock (error up to 6e-3 rad); rigid uses the
/// half-angle form (errata N3). At the exact lock roll = 0.
/// If `out_dr_dq` is not NULL it receives the row-major 3x4 Jacobian, rows
/// (yaw, pitch, roll), columns (qr, qx, qy, qz), as MRPT defines it for a unit q
/// (multiply by `rigid_quaternion_normalization_jacobian` for a raw q); at the
/// exact lock it is finite: row yaw = (±2qx, ∓2qr, 0, 0)/(qr²+qx²), others 0
/// (MRPT 2.5.8 returns inf there, bug #1289). Statuses: OK, NULL_ARGUMENT,
/// NON_FINITE, ZERO_QUATERNION.
///
/// \ingroup quaternion
#[must_use]
#[unsafe(no_mangle)]
pub unsafe extern "C" fn rigid_quaternion_rpy_and_jacobian(
    q: *const rigid_quaternion,
    roll: *mut f64,
    pitch: *mut f64,
    yaw: *mut f64,
    out_dr_dq: *mut f64,
) -> rigid_status {
    guard(|| {
        required(roll)?;
        required(pitch)?;
        required(yaw)?;
        let q = input!(read_rotation_quaternion(q)?);
        let (ypr, j) = q.rpy_and_jacobian().ok_or(RIGID_STATUS_ZERO_QUATERNION)?;
        pass!({
            write(yaw, ypr[0]);
            write(pitch, ypr[1]);
            write(roll, ypr[2]);
            write_optional(out_dr_dq, &j);
        });
        Ok(())
    })
}

/// `out = (qr, −qx, −qy, −qz)` (MRPT `CQuaternion::conj`). `out` may alias `q`.
/// Statuses: OK, NULL_ARGUMENT, NON_FINITE.
///
/// \ingroup quaternion
#[must_use]
#[unsafe(no_mangle)]
pub unsafe extern "C" fn rigid_quaternion_conj(q: *const rigid_quaternion, out: *mut rigid_quaternion) -> rigid_status {
    guard(|| {
        required(out)?;
        let q = input!(read(q)?).to_core();
        finite(&q.to_array())?;
        output!(write_quat(out, &q.conj()));
        Ok(())
    })
}

/// The rotation vector θ·u of `q/‖q‖` into `out` (3 doubles), θ = 2·atan2(‖q_v‖, qr)
/// in [0, 2π] (MRPT `CQuaternion::ln`, which returns this vector, twice the
/// quaternion logarithm). Deviation: MRPT uses acos (relative error 4e-5 at
/// θ = 1e-6) and returns 2·q_v for ‖q_v‖ < 1e-7 even when qr < 0; rigid is
/// accurate to the last digits everywhere. Statuses: OK, NULL_ARGUMENT,
/// NON_FINITE, ZERO_QUATERNION.
///
/// \ingroup quaternion
#[must_use]
#[unsafe(no_mangle)]
pub unsafe extern "C" fn rigid_quaternion_ln(q: *const rigid_quaternion, out: *mut f64) -> rigid_status {
    guard(|| {
        required(out)?;
        let q = input!(read_rotation_quaternion(q)?);
        let w = q.ln();
        output!(write(out.cast::<[f64; 3]>(), [w.x, w.y, w.z]));
        Ok(())
    })
}

/// The unit quaternion (cos(θ/2), sin(θ/2)·ω/θ) of the rotation vector `w` (3
/// doubles), θ = ‖w‖ (MRPT `CQuaternion::exp` / `fromRodriguesVector`). qr ≥ 0
/// for θ ≤ π. Statuses: OK, NULL_ARGUMENT, NON_FINITE, INVALID_ARGUMENT.
///
/// \ingroup quaternion
#[must_use]
#[unsafe(no_mangle)]
pub unsafe extern "C" fn rigid_quaternion_exp(w: *const f64, out: *mut rigid_quaternion) -> rigid_status {
    guard(|| {
        required(out)?;
        let w = input!(read_finite::<3>(w)?);
        rotation_vector(&w)?;
        output!(write_quat(out, &Quaternion::exp(&Vec3::from(w))));
        Ok(())
    })
}
