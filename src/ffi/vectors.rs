//! Exports for the vector forms and the equality of the pose types (MRPT
//! `asVectorVal`, `getAs12Vector`, `setFrom12Vector`, `operator==`).

use super::guard::{guard, input, output, read, read_finite, required, write};
use super::status::rigid_status;
use super::types::*;
use crate::geometry::fixed;
use crate::{Pose3D, Vec3};

/// `out` (6) = `[x y z yaw pitch roll]` (MRPT `CPose3D::asVectorVal` /
/// `asVector`; the angles of `rigid_pose3d_get_yaw_pitch_roll`). Statuses:
/// OK, NULL_ARGUMENT, NON_FINITE, NOT_A_ROTATION, INVALID_ARGUMENT.
///
/// \ingroup matrix
#[must_use]
#[unsafe(no_mangle)]
pub unsafe extern "C" fn rigid_pose3d_as_vector(p: *const rigid_pose3d, out: *mut f64) -> rigid_status {
    guard(|| {
        required(out)?;
        let (p, [y, pi, r]) = input!(read_pose3d_and_angles(p)?);
        output!(write(out.cast::<[f64; 6]>(), [p.t.x, p.t.y, p.t.z, y, pi, r]));
        Ok(())
    })
}

/// `out` (12) = `[r11 r21 r31 r12 r22 r32 r13 r23 r33 tx ty tz]`, R by
/// columns, then t (MRPT `CPose3D::getAs12Vector`). Statuses: OK,
/// NULL_ARGUMENT, NON_FINITE, NOT_A_ROTATION, INVALID_ARGUMENT.
///
/// \ingroup matrix
#[must_use]
#[unsafe(no_mangle)]
pub unsafe extern "C" fn rigid_pose3d_get_as_12_vector(p: *const rigid_pose3d, out: *mut f64) -> rigid_status {
    guard(|| {
        required(out)?;
        let p = input!(read(p)?).to_core()?;
        let mut v = [0.0; 12];
        v[..9].copy_from_slice(p.rot.as_slice()); // nalgebra stores by columns
        v[9..].copy_from_slice(p.t.as_slice());
        output!(write(out.cast::<[f64; 12]>(), v));
        Ok(())
    })
}

/// The pose of a 12-vector in `rigid_pose3d_get_as_12_vector`'s order (MRPT
/// `CPose3D::setFrom12Vector`, `CPose3D(CVectorFixedDouble<12>)`); R stored
/// as given. Statuses: OK, NULL_ARGUMENT, NON_FINITE, NOT_A_ROTATION (R
/// beyond the 1e-9 tolerance; MRPT does not check).
///
/// \ingroup matrix
#[must_use]
#[unsafe(no_mangle)]
pub unsafe extern "C" fn rigid_pose3d_from_12_vector(v: *const f64, out: *mut rigid_pose3d) -> rigid_status {
    guard(|| {
        required(out)?;
        let v = input!(read_finite::<12>(v)?);
        let rot = fixed::from_cols::<3, 3>(&v[..9]);
        if !crate::so3::is_rotation(&rot) {
            return Err(rigid_status::RIGID_STATUS_NOT_A_ROTATION);
        }
        let p = Pose3D::from_rotation_translation(rot, Vec3::new(v[9], v[10], v[11]));
        output!(write(out, rigid_pose3d::from_core(&p)));
        Ok(())
    })
}

/// `*out` = 1 when `a` and `b` are equal: every entry of t within `tol_t`
/// (≥ 0) and every entry of R less than `tol_rot` (> 0) apart, else 0.
/// MRPT's `operator==` is `tol_t` = 0, `tol_rot` = 1e-6. Statuses: OK,
/// NULL_ARGUMENT, NON_FINITE, NOT_A_ROTATION, INVALID_ARGUMENT (a tolerance
/// out of range, record).
///
/// \ingroup matrix
#[must_use]
#[unsafe(no_mangle)]
pub unsafe extern "C" fn rigid_pose3d_equal(
    a: *const rigid_pose3d,
    b: *const rigid_pose3d,
    tol_t: f64,
    tol_rot: f64,
    out: *mut i32,
) -> rigid_status {
    guard(|| {
        required(out)?;
        let (a, b) = input!((read(a)?, read(b)?));
        // The statuses of an invalid record, as every reader gives them.
        a.to_core()?;
        b.to_core()?;
        super::guard::finite(&[tol_t, tol_rot])?;
        if tol_t < 0.0 || tol_rot <= 0.0 {
            return Err(rigid_status::RIGID_STATUS_INVALID_ARGUMENT);
        }
        // The largest differences, without a branch per entry (finite
        // records: a difference is finite or ±∞, never NaN).
        let largest = |d: &[f64]| d.iter().fold(0.0f64, |m, v| m.max(v.abs()));
        let t_eq = largest(&[a.x - b.x, a.y - b.y, a.z - b.z]) <= tol_t;
        let r_eq = largest(&core::array::from_fn::<f64, 9, _>(|k| a.rot[k] - b.rot[k])) < tol_rot;
        output!(write(out, i32::from(t_eq && r_eq)));
        Ok(())
    })
}

/// `*out` = 1 when `a` and `b` are equal: tolerance 0, the 7 numbers
/// exactly (MRPT `operator==`); tolerance > 0, t within it and the
/// quaternions within it up to sign (the same rotation). Statuses: OK,
/// NULL_ARGUMENT, NON_FINITE, ZERO_QUATERNION, INVALID_ARGUMENT (tolerance < 0).
///
/// \ingroup matrix
#[must_use]
#[unsafe(no_mangle)]
pub unsafe extern "C" fn rigid_pose3d_quat_equal(
    a: *const rigid_pose3d_quat,
    b: *const rigid_pose3d_quat,
    tolerance: f64,
    out: *mut i32,
) -> rigid_status {
    guard(|| {
        required(out)?;
        let (ra, rb) = input!((read(a)?, read(b)?));
        ra.to_core()?;
        rb.to_core()?;
        super::guard::finite(&[tolerance])?;
        if tolerance < 0.0 {
            return Err(rigid_status::RIGID_STATUS_INVALID_ARGUMENT);
        }
        let (x, y) = ([ra.x, ra.y, ra.z, ra.qr, ra.qx, ra.qy, ra.qz], [rb.x, rb.y, rb.z, rb.qr, rb.qx, rb.qy, rb.qz]);
        let eq = if tolerance == 0.0 {
            x == y
        } else {
            let near = |s: f64| (0..7).all(|k| (x[k] - if k < 3 { y[k] } else { s * y[k] }).abs() <= tolerance);
            near(1.0) || near(-1.0)
        };
        output!(write(out, i32::from(eq)));
        Ok(())
    })
}
