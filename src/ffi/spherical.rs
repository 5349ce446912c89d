//! Exports for spherical coordinates of a point seen from a pose and
//! `isHorizontal` (MRPT `CPose3D` / `CPose3DQuat` members).

use super::guard::{FfiResult, finite, finite_out, guard, input, output, read, required, write, write_optional};
use super::status::rigid_status;
use super::status::rigid_status::*;
use super::types::*;
use crate::spherical::{is_horizontal_angles, range_yaw_pitch, range_yaw_pitch_jacobian};
use crate::{Mat3, Mat3x7, Vec3};

/// Writes (range, yaw, pitch), each output required.
unsafe fn write_ryp(v: [f64; 3], out_range: *mut f64, out_yaw: *mut f64, out_pitch: *mut f64) {
    // SAFETY: the outputs are not NULL (checked by the caller) and valid for writes (ffi contract 1).
    unsafe {
        write(out_range, v[0]);
        write(out_yaw, v[1]);
        write(out_pitch, v[2]);
    }
}

fn point_of(p: &rigid_point3d) -> FfiResult<Vec3> {
    finite(&[p.x, p.y, p.z])?;
    Ok(Vec3::new(p.x, p.y, p.z))
}

/// MRPT `CPose3D::sphericalCoordinates(point, range, yaw, pitch)`: of
/// `l = point ⊖ p` (`rigid_pose3d_inverse_compose_point`), range ‖l‖, yaw
/// atan2(ly, lx) (0 on the z axis), pitch −atan2(lz, √(lx²+ly²)) (0 at the
/// origin; MRPT's −asin(lz/range) loses digits within 1e-4 rad of ±90°).
/// Statuses: OK, NULL_ARGUMENT, NON_FINITE, NOT_A_ROTATION, INVALID_ARGUMENT
/// (record), NOT_REPRESENTABLE.
///
/// \ingroup spherical
#[must_use]
#[unsafe(no_mangle)]
pub unsafe extern "C" fn rigid_pose3d_spherical_coordinates(
    p: *const rigid_pose3d,
    point: *const rigid_point3d,
    out_range: *mut f64,
    out_yaw: *mut f64,
    out_pitch: *mut f64,
) -> rigid_status {
    guard(|| {
        required(out_range)?;
        required(out_yaw)?;
        required(out_pitch)?;
        let (p, g) = input!((read(p)?.to_core()?, read(point)?));
        let l = p.inverse_compose_point(&point_of(&g)?, None, None, None);
        finite_out(l.as_slice())?;
        let v = range_yaw_pitch(&l);
        finite_out(&v)?;
        // SAFETY: the outputs are not NULL (checked); every input was read before (ffi contract 2).
        unsafe { write_ryp(v, out_range, out_yaw, out_pitch) };
        Ok(())
    })
}

/// MRPT `CPose3DQuat::sphericalCoordinates(point, range, yaw, pitch,
/// out_jacob_dryp_dpoint, out_jacob_dryp_dpose)`: as
/// `rigid_pose3d_spherical_coordinates` for `l = point ⊖ p`, with the
/// optional row-major Jacobians `out_dryp_dpoint` 3x3 and `out_dryp_dpose`
/// 3x7 (over x y z qr qx qy qz): ∂(range, yaw, pitch)/∂l times
/// `rigid_pose3d_quat_inverse_compose_point`'s. Statuses: OK, NULL_ARGUMENT,
/// NON_FINITE, ZERO_QUATERNION, INVALID_ARGUMENT (a Jacobian requested for a
/// point on the pose's z axis, where yaw has none; MRPT throws at range 0
/// and divides by zero on the axis), NOT_REPRESENTABLE.
///
/// \ingroup spherical
#[must_use]
#[unsafe(no_mangle)]
pub unsafe extern "C" fn rigid_pose3d_quat_spherical_coordinates(
    p: *const rigid_pose3d_quat,
    point: *const rigid_point3d,
    out_range: *mut f64,
    out_yaw: *mut f64,
    out_pitch: *mut f64,
    out_dryp_dpoint: *mut f64,
    out_dryp_dpose: *mut f64,
) -> rigid_status {
    guard(|| {
        required(out_range)?;
        required(out_yaw)?;
        required(out_pitch)?;
        let ((p, e), g) = input!((read(p)?.to_core_exponent()?, read(point)?));
        let g = point_of(&g)?;
        let jacobians = !out_dryp_dpoint.is_null() || !out_dryp_dpose.is_null();
        let (mut dl_dpoint, mut dl_dpose) = (Mat3::zeros(), Mat3x7::zeros());
        let l = if jacobians {
            p.inverse_compose_point(&g, Some(&mut dl_dpoint), Some(&mut dl_dpose))
        } else {
            p.inverse_compose_point(&g, None, None)
        }
        .ok_or(RIGID_STATUS_ZERO_QUATERNION)?;
        finite_out(l.as_slice())?;
        let v = range_yaw_pitch(&l);
        finite_out(&v)?;
        let (mut a, mut b) = (Mat3::zeros(), Mat3x7::zeros());
        if jacobians {
            let j = range_yaw_pitch_jacobian(&l).ok_or(RIGID_STATUS_INVALID_ARGUMENT)?;
            (a, b) = (j * dl_dpoint, j * dl_dpose);
            raw_q_columns(&mut b, e);
            finite_out(a.as_slice())?;
            finite_out(b.as_slice())?;
        }
        output!({
            write_ryp(v, out_range, out_yaw, out_pitch);
            write_optional(out_dryp_dpoint, &a);
            write_optional(out_dryp_dpose, &b);
        });
        Ok(())
    })
}

/// MRPT `CPose3D::isHorizontal(tolerance)`: `*out` = 1 when pitch is within
/// `tolerance` (rad) of 0 or ±π and roll within it of 0 or ±π (the angles of
/// `rigid_pose3d_get_yaw_pitch_roll`), else 0. Statuses: OK, NULL_ARGUMENT,
/// NON_FINITE, NOT_A_ROTATION, INVALID_ARGUMENT (record).
///
/// \ingroup spherical
#[must_use]
#[unsafe(no_mangle)]
pub unsafe extern "C" fn rigid_pose3d_is_horizontal(
    p: *const rigid_pose3d,
    tolerance: f64,
    out: *mut i32,
) -> rigid_status {
    guard(|| {
        required(out)?;
        let (_, angles) = input!(read_pose3d_and_angles(p)?);
        finite(&[tolerance])?;
        output!(write(out, i32::from(is_horizontal_angles(&angles, tolerance))));
        Ok(())
    })
}
