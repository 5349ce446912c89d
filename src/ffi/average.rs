//! Exports for the weighted averages of rotations and poses (MRPT
//! `SO_average<3>`, `SE_average<3>`).

use super::guard::{
    FfiResult, array_bytes, finite, finite_out, guard, input, output, pass, read, read_finite, required, write,
};
use super::status::rigid_status;
use super::status::rigid_status::*;
use super::types::*;
use crate::average::{Sums, Undetermined};
use crate::geometry::fixed;
use crate::{Mat3, Pose3D, Vec3};

/// The running sums of an average (MRPT `SO_average<3>` / `SE_average<3>`):
/// `count` = Σw, `sum_t` = Σw·t, `sum_rot` = Σw·R (row-major). A
/// zero-initialized record is the empty average.
///
/// \ingroup average
#[repr(C)]
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct rigid_pose3d_average {
    /// Sum of the weights.
    pub count: f64,
    /// Weighted sum of the translations.
    pub sum_t: [f64; 3],
    /// Weighted sum of the rotation matrices, row-major 3x3.
    pub sum_rot: [f64; 9],
}

impl rigid_pose3d_average {
    fn to_core(self) -> FfiResult<Sums> {
        finite(&[self.count])?;
        finite(&self.sum_t)?;
        finite(&self.sum_rot)?;
        Ok(Sums { count: self.count, t: Vec3::from(self.sum_t), rot: fixed::from_rows::<3, 3>(&self.sum_rot) })
    }
    fn checked_from_core(s: &Sums) -> FfiResult<Self> {
        let mut rot = [0.0; 9];
        for (k, v) in rot.iter_mut().enumerate() {
            *v = s.rot[(k / 3, k % 3)];
        }
        let r = rigid_pose3d_average { count: s.count, sum_t: [s.t.x, s.t.y, s.t.z], sum_rot: rot };
        finite_out(&[r.count])?;
        finite_out(&r.sum_t)?;
        finite_out(&r.sum_rot)?;
        Ok(r)
    }
}

fn undetermined(e: Undetermined) -> rigid_status {
    match e {
        Undetermined::NoWeight => RIGID_STATUS_INVALID_ARGUMENT,
        Undetermined::Rank => RIGID_STATUS_SINGULAR,
    }
}

unsafe fn append(acc: *mut rigid_pose3d_average, rot: &Mat3, t: &Vec3, weight: f64) -> FfiResult<()> {
    required(acc)?;
    finite(&[weight])?;
    let sums = input!(read(acc.cast_const())?).to_core()?;
    let r = rigid_pose3d_average::checked_from_core(&sums.append(rot, t, weight))?;
    // SAFETY: `acc` is valid for writes (ffi contract 1); every input was read before (2).
    unsafe { write(acc, r) };
    Ok(())
}

/// MRPT `SE_average<3>::append(p, weight)`: adds `weight`, `weight·t` and
/// `weight·R` of `p` to `*acc` (in place; `weight` any finite value, as
/// MRPT). Statuses: OK, NULL_ARGUMENT, NON_FINITE, NOT_A_ROTATION,
/// INVALID_ARGUMENT (record), NOT_REPRESENTABLE (a sum overflows).
///
/// \ingroup average
#[must_use]
#[unsafe(no_mangle)]
pub unsafe extern "C" fn rigid_pose3d_average_append(
    acc: *mut rigid_pose3d_average,
    p: *const rigid_pose3d,
    weight: f64,
) -> rigid_status {
    guard(|| {
        let p = input!(read(p)?).to_core()?;
        pass!(append(acc, &p.rot, &p.t, weight))
    })
}

/// MRPT `SO_average<3>::append(R, weight)`: adds `weight` and `weight·R`
/// (row-major 3x3 rotation `rot`) to `*acc`. Statuses: OK, NULL_ARGUMENT,
/// NON_FINITE, NOT_A_ROTATION (tolerance 1e-9), NOT_REPRESENTABLE.
///
/// \ingroup average
#[must_use]
#[unsafe(no_mangle)]
pub unsafe extern "C" fn rigid_so3_average_append(
    acc: *mut rigid_pose3d_average,
    rot: *const f64,
    weight: f64,
) -> rigid_status {
    guard(|| {
        let r = input!(read_rotation(rot)?);
        pass!(append(acc, &r, &Vec3::zeros(), weight))
    })
}

/// MRPT `SO_average<3>::get_average`: into `out` (row-major 3x3) the
/// rotation nearest `sum_rot` (maximizing tr(Rᵀ·Σw·R): `U diag(1, 1,
/// det UVᵀ) Vᵀ` of its SVD, Moakher 2002 eq. 3.7). Statuses: OK,
/// NULL_ARGUMENT, NON_FINITE, INVALID_ARGUMENT (count ≤ 0, where MRPT
/// asserts), SINGULAR (Σw·R of rank below 2: no unique average, where MRPT
/// returns inf or NaN).
///
/// \ingroup average
#[must_use]
#[unsafe(no_mangle)]
pub unsafe extern "C" fn rigid_so3_average_get(acc: *const rigid_pose3d_average, out: *mut f64) -> rigid_status {
    guard(|| {
        required(out)?;
        let sums = input!(read(acc)?).to_core()?;
        let r = sums.rotation().map_err(undetermined)?;
        output!(super::guard::write_matrix(out, &r));
        Ok(())
    })
}

/// MRPT `SE_average<3>::get_average`: `out` = (R of `rigid_so3_average_get`,
/// t = `sum_t / count`). Statuses: OK, NULL_ARGUMENT, NON_FINITE,
/// INVALID_ARGUMENT (count ≤ 0), SINGULAR, NOT_REPRESENTABLE.
///
/// \ingroup average
#[must_use]
#[unsafe(no_mangle)]
pub unsafe extern "C" fn rigid_pose3d_average_get(
    acc: *const rigid_pose3d_average,
    out: *mut rigid_pose3d,
) -> rigid_status {
    guard(|| {
        required(out)?;
        let sums = input!(read(acc)?).to_core()?;
        let (r, t) = sums.pose().map_err(undetermined)?;
        let p = rigid_pose3d::checked_from_core(&Pose3D::from_rotation_translation(r, t))?;
        output!(write(out, p));
        Ok(())
    })
}

/// The average of the `n` poses `poses` with `weights` (n doubles; NULL:
/// all 1): `rigid_pose3d_average_append` of each, then
/// `rigid_pose3d_average_get`. `out` may alias an element. Statuses: OK,
/// NULL_ARGUMENT, NON_FINITE, NOT_A_ROTATION, INVALID_ARGUMENT (n = 0,
/// n too large, Σw ≤ 0, record), SINGULAR, NOT_REPRESENTABLE.
///
/// \ingroup average
#[must_use]
#[unsafe(no_mangle)]
pub unsafe extern "C" fn rigid_pose3d_average_n(
    poses: *const rigid_pose3d,
    weights: *const f64,
    n: usize,
    out: *mut rigid_pose3d,
) -> rigid_status {
    guard(|| {
        required(out)?;
        if n == 0 {
            return Err(RIGID_STATUS_INVALID_ARGUMENT);
        }
        array_bytes::<rigid_pose3d>(n)?;
        if poses.is_null() {
            return Err(RIGID_STATUS_NULL_ARGUMENT);
        }
        let mut sums = Sums::EMPTY;
        for k in 0..n {
            // SAFETY: k < n records behind `poses` (ffi contract 1, 3).
            let p = unsafe { read(poses.add(k))? }.to_core()?;
            // SAFETY: k < n doubles behind a non-NULL `weights` (ffi contract 1, 3).
            let w = if weights.is_null() { 1.0 } else { unsafe { read_finite::<1>(weights.add(k))?[0] } };
            sums = sums.append(&p.rot, &p.t, w);
        }
        rigid_pose3d_average::checked_from_core(&sums)?;
        let (r, t) = sums.pose().map_err(undetermined)?;
        let p = rigid_pose3d::checked_from_core(&Pose3D::from_rotation_translation(r, t))?;
        output!(write(out, p));
        Ok(())
    })
}
