//! Exports for `rigid_pose3d_quat` (MRPT `CPose3DQuat`).
//!
//! Every function takes the stored quaternion as the rotation of `q/‖q‖`.

use super::guard::{
    FfiResult, cold, finite, finite_out, finite_requested, finite_through, guard, input, kernel, levers_bounded,
    output, pass, read, required, with_kernel, write, write_matrix, write_optional,
};
use super::status::rigid_status;
use super::status::rigid_status::*;
use super::types::*;
#[cfg(target_arch = "x86_64")]
use crate::simd;
use crate::tolerance::nan_probe;
use crate::{Mat3, Mat3x7, Pose3DQuat, PoseOrPoint, Vec3};

/// Writes a pose whose translation is finite (its quaternion is, from checked
/// inputs), else NOT_REPRESENTABLE (nothing written).
#[inline(always)]
unsafe fn write_pose(out: *mut rigid_pose3d_quat, p: &Pose3DQuat) -> FfiResult<()> {
    finite_out(p.t.as_slice())?;
    output!(write(out, rigid_pose3d_quat::from_core(p)));
    Ok(())
}

/// `out` = the identity, as `RIGID_POSE3D_QUAT_IDENTITY` (MRPT `CPose3DQuat()`):
/// t = 0, q = (1, 0, 0, 0). Statuses: OK, NULL_ARGUMENT.
///
/// \ingroup pose3d_quat
#[must_use]
#[unsafe(no_mangle)]
pub unsafe extern "C" fn rigid_pose3d_quat_identity(out: *mut rigid_pose3d_quat) -> rigid_status {
    guard(|| {
        required(out)?;
        output!(write(out, rigid_pose3d_quat::from_core(&Pose3DQuat::identity())));
        Ok(())
    })
}

/// Quaternion pose from a YPR pose (MRPT `CPose3DQuat(const CPose3D&)`): q by
/// tutorial eq. 2.3–2.6 from the pose's yaw, pitch, roll; qr may be negative, as
/// in MRPT. Statuses: OK, NULL_ARGUMENT, NON_FINITE, NOT_A_ROTATION, INVALID_ARGUMENT.
///
/// \ingroup pose3d_quat
#[must_use]
#[unsafe(no_mangle)]
pub unsafe extern "C" fn rigid_pose3d_quat_from_pose3d(
    p: *const rigid_pose3d,
    out: *mut rigid_pose3d_quat,
) -> rigid_status {
    guard(|| {
        required(out)?;
        let p = input!(read_pose3d(p)?);
        output!(write_pose(out, &Pose3DQuat::from_pose3d(&p))?);
        Ok(())
    })
}

/// Quaternion pose from a row-major 4x4 homogeneous matrix `m` (16 doubles)
/// (MRPT `CPose3DQuat(const CMatrixDouble44&)`). Deviation: MRPT goes matrix →
/// YPR → q; rigid uses Shepperd's method, accurate at gimbal lock, with qr ≥ 0.
/// Statuses: OK, NULL_ARGUMENT, NON_FINITE, NOT_A_ROTATION, INVALID_ARGUMENT
/// (last row not (0,0,0,1)).
///
/// \ingroup pose3d_quat
#[must_use]
#[unsafe(no_mangle)]
pub unsafe extern "C" fn rigid_pose3d_quat_from_homogeneous_matrix(
    m: *const f64,
    out: *mut rigid_pose3d_quat,
) -> rigid_status {
    guard(|| {
        required(out)?;
        let (rot, t) = input!(read_homogeneous(m)?);
        output!(write_pose(out, &Pose3DQuat::from_rotation_translation(&rot, t))?);
        Ok(())
    })
}

/// Quaternion pose from translation and quaternion `q` of any non-zero norm
/// (MRPT `CPose3DQuat(x, y, z, q)`): q is normalized with qr ≥ 0. Statuses: OK,
/// NULL_ARGUMENT, NON_FINITE, ZERO_QUATERNION.
///
/// \ingroup pose3d_quat
#[must_use]
#[unsafe(no_mangle)]
pub unsafe extern "C" fn rigid_pose3d_quat_from_xyz_quaternion(
    x: f64,
    y: f64,
    z: f64,
    q: *const rigid_quaternion,
    out: *mut rigid_pose3d_quat,
) -> rigid_status {
    // SAFETY: `q` is NULL (not taken) or valid for reads (ffi contract 1).
    if let Some(v) = unsafe { unit_band_quaternion(q) }
        && nan_probe(x) + nan_probe(y) + nan_probe(z) == 0.0
        && !out.is_null()
        && let Some(p) = Pose3DQuat::from_xyz_quaternion(Vec3::new(x, y, z), &v)
    {
        output!(write(out, rigid_pose3d_quat::from_core(&p)));
        return RIGID_STATUS_OK;
    }
    pass!(pose3d_quat_from_xyz_quaternion_checked(x, y, z, q, out))
}

/// [`rigid_pose3d_quat_from_xyz_quaternion`] off the fast path.
#[cold]
#[inline(never)]
unsafe extern "C" fn pose3d_quat_from_xyz_quaternion_checked(
    x: f64,
    y: f64,
    z: f64,
    q: *const rigid_quaternion,
    out: *mut rigid_pose3d_quat,
) -> rigid_status {
    guard(|| {
        required(out)?;
        finite(&[x, y, z])?;
        let q = input!(read_rotation_quaternion(q)?);
        let p = Pose3DQuat::from_xyz_quaternion(Vec3::new(x, y, z), &q).ok_or(RIGID_STATUS_ZERO_QUATERNION)?;
        output!(write_pose(out, &p)?);
        Ok(())
    })
}

/// The row-major 4x4 homogeneous matrix into `out` (16 doubles) (MRPT
/// `getHomogeneousMatrix`). Statuses: OK, NULL_ARGUMENT, NON_FINITE,
/// ZERO_QUATERNION.
///
/// \ingroup pose3d_quat
#[must_use]
#[unsafe(no_mangle)]
pub unsafe extern "C" fn rigid_pose3d_quat_get_homogeneous_matrix(
    p: *const rigid_pose3d_quat,
    out: *mut f64,
) -> rigid_status {
    // SAFETY: `p` is NULL (not taken) or valid for reads (ffi contract 1).
    if let Some(v) = unsafe { unit_band_pose3d_quat(p) }
        && !out.is_null()
    {
        output!(write_matrix(out, &v.homogeneous_matrix()));
        return RIGID_STATUS_OK;
    }
    pass!(pose3d_quat_get_homogeneous_matrix_checked(p, out))
}

/// [`rigid_pose3d_quat_get_homogeneous_matrix`] off the fast path.
#[cold]
#[inline(never)]
unsafe extern "C" fn pose3d_quat_get_homogeneous_matrix_checked(
    p: *const rigid_pose3d_quat,
    out: *mut f64,
) -> rigid_status {
    guard(|| {
        required(out)?;
        let m = input!(read_pose3d_quat(p)?).homogeneous_matrix();
        output!(write_matrix(out, &m));
        Ok(())
    })
}

/// The point alone (no Jacobians): no Jacobian code or zeroed scratch in this
/// frame; t and the point reach the result through sums and products.
#[inline(always)]
unsafe fn point_body(
    p: *const rigid_pose3d_quat,
    input: *const rigid_point3d,
    out: *mut rigid_point3d,
    op: impl Fn(&Pose3DQuat, &Vec3, Option<&mut Mat3>, Option<&mut Mat3x7>) -> Option<Vec3>,
    cold_op: PointOp,
) -> FfiResult<()> {
    // SAFETY: the pointers as the caller guarantees (ffi contract 1, 2).
    match unsafe { point_plain(p, input, out, op) } {
        // SAFETY: as above.
        Err(RIGID_STATUS_NOT_REPRESENTABLE) => unsafe { point_rescaled(p, input, out, cold_op) },
        done => done,
    }
}

/// [`point_body`] on the inputs as they are (a function, not a closure:
/// LLVM left the closure out of line).
#[inline(always)]
unsafe fn point_plain(
    p: *const rigid_pose3d_quat,
    input: *const rigid_point3d,
    out: *mut rigid_point3d,
    op: impl Fn(&Pose3DQuat, &Vec3, Option<&mut Mat3>, Option<&mut Mat3x7>) -> Option<Vec3>,
) -> FfiResult<()> {
    required(out)?;
    let pose = input!(read_pose3d_quat_deferred(p)?);
    let v = input!(read(input)?);
    let r = op(&pose, &v.to_vec(), None, None).ok_or(RIGID_STATUS_ZERO_QUATERNION)?;
    finite_through(r.as_slice(), || input!(read_pose3d_quat(p).and(read_point(input)).map(drop)))?;
    output!(write(out, rigid_point3d::from_vec(&r)));
    Ok(())
}

/// [`point_body`]'s map again without Jacobians, as a pointer (as
/// [`BinaryOp`]; a pointer to the map itself, Jacobians and all, cost it its
/// inlining on the hot path).
type PointOp = fn(&Pose3DQuat, &Vec3) -> Option<Vec3>;

/// [`point_body`] where the point is not representable on valid inputs: the
/// map again on rescaled inputs ([`Rescaled`]), which nothing has written.
///
/// # Safety
/// As [`point_body`]'s.
#[cold]
#[inline(never)]
unsafe fn point_rescaled(
    p: *const rigid_pose3d_quat,
    input: *const rigid_point3d,
    out: *mut rigid_point3d,
    op: PointOp,
) -> FfiResult<()> {
    let (pose, v) = input!((read_pose3d_quat(p)?, read_point(input)?));
    let s = Rescaled::of(&[&pose.t, &v]);
    let r = s.back(&op(&s.pose(&pose), &s.vector(&v)).ok_or(RIGID_STATUS_ZERO_QUATERNION)?)?;
    output!(write(out, rigid_point3d::from_vec(&r)));
    Ok(())
}

/// `op` (the point map, or with `INVERSE` its inverse) of the point exports:
/// without Jacobians, the AVX2 kernel or [`point_body`].
#[inline(always)]
unsafe fn point_op<const INVERSE: bool>(
    p: *const rigid_pose3d_quat,
    input: *const rigid_point3d,
    out: *mut rigid_point3d,
    out_df_dpoint: *mut f64,
    out_df_dpose: *mut f64,
    op: impl Fn(&Pose3DQuat, &Vec3, Option<&mut Mat3>, Option<&mut Mat3x7>) -> Option<Vec3>,
) -> rigid_status {
    if out_df_dpoint.is_null() && out_df_dpose.is_null() {
        return with_kernel(
            // SAFETY: `simd::took` runs the kernel only where the CPU has AVX2; the pointers are the export's (ffi contract 1, 2).
            kernel!(unsafe { simd::pose3d_quat_point::<INVERSE>(p.cast(), input.cast(), out.cast()) }),
            || {
                let cold_op: PointOp = if INVERSE {
                    |p, g| p.inverse_compose_point(g, None, None)
                } else {
                    |p, l| p.compose_point(l, None, None)
                };
                guard(|| pass!(point_body(p, input, out, op, cold_op)))
            },
        );
    }
    pass!(point_op_jacobians(p, input, out, out_df_dpoint, out_df_dpose, op))
}

#[inline(never)]
unsafe fn point_op_jacobians(
    p: *const rigid_pose3d_quat,
    input: *const rigid_point3d,
    out: *mut rigid_point3d,
    out_df_dpoint: *mut f64,
    out_df_dpose: *mut f64,
    op: impl Fn(&Pose3DQuat, &Vec3, Option<&mut Mat3>, Option<&mut Mat3x7>) -> Option<Vec3>,
) -> rigid_status {
    guard(|| {
        required(out)?;
        let (p, e) = input!(read(p)?).to_core_exponent()?;
        let v = input!(read_point(input)?);
        let outs = (out, out_df_dpoint, out_df_dpose);
        // A unit-band q and bounded levers keep the point and the Jacobians
        // finite: no check between computing and writing them (as in the
        // YPR pose's `compose_point_jacobians`); the rest is checked off the
        // hot path, where q may have been rescaled (q stored is unit-band).
        if !(crate::quaternion::in_unit_band(p.q.norm_sqr()) & levers_bounded(&[&v, &p.t])) {
            return cold(|| pass!(point_jacobians_out::<true>(&p, &v, outs, &op, e)));
        }
        pass!(point_jacobians_out::<false>(&p, &v, outs, &op, 0))
    })
}

/// The point and the requested Jacobians of [`point_op_jacobians`], checked
/// first where `CHECK`; `e` the exponent of q's rescaling (0 on the fast
/// path: see [`raw_q_columns`]).
#[inline(always)]
unsafe fn point_jacobians_out<const CHECK: bool>(
    p: &Pose3DQuat,
    v: &Vec3,
    (out, d1, d2): (*mut rigid_point3d, *mut f64, *mut f64),
    op: &impl Fn(&Pose3DQuat, &Vec3, Option<&mut Mat3>, Option<&mut Mat3x7>) -> Option<Vec3>,
    e: i32,
) -> FfiResult<()> {
    let (mut j1, mut j2) = (Mat3::zeros(), Mat3x7::zeros());
    let r = op(p, v, (!d1.is_null()).then_some(&mut j1), (!d2.is_null()).then_some(&mut j2))
        .ok_or(RIGID_STATUS_ZERO_QUATERNION)?;
    raw_q_columns(&mut j2, e);
    if CHECK {
        finite_out(r.as_slice())?;
        finite_requested(&[(j1.as_slice(), !d1.is_null()), (j2.as_slice(), !d2.is_null())])?;
    }
    pass!({
        write(out, rigid_point3d::from_vec(&r));
        write_optional(d1, &j1);
        write_optional(d2, &j2);
    });
    Ok(())
}

/// `global = p ⊕ local = q·local·q* + t` (MRPT `CPose3DQuat::composePoint`;
/// tutorial eq. 3.6 as corrected). Optional row-major Jacobians, skipped when
/// NULL: `out_df_dpoint` 3x3 = R(q) (eq. 3.10); `out_df_dpose` 3x7 over
/// (x, y, z, qr, qx, qy, qz) = [I | ∂(R l)/∂q · J_norm(q)] (eq. 3.8–3.9), the
/// derivative with respect to the raw, unnormalized 7 numbers. `out_global` may
/// alias `local`. Statuses: OK, NULL_ARGUMENT, NON_FINITE, ZERO_QUATERNION, NOT_REPRESENTABLE.
///
/// \ingroup pose3d_quat
#[must_use]
#[unsafe(no_mangle)]
pub unsafe extern "C" fn rigid_pose3d_quat_compose_point(
    p: *const rigid_pose3d_quat,
    local: *const rigid_point3d,
    out_global: *mut rigid_point3d,
    out_df_dpoint: *mut f64,
    out_df_dpose: *mut f64,
) -> rigid_status {
    pass!(point_op::<false>(p, local, out_global, out_df_dpoint, out_df_dpose, Pose3DQuat::compose_point))
}

/// `local = global ⊖ p = R(q)ᵀ(global − t)` (MRPT
/// `CPose3DQuat::inverseComposePoint`; tutorial eq. 4.1 as corrected: the seed
/// prints R(q) instead of R(q)ᵀ). Optional row-major Jacobians, skipped when
/// NULL: `out_df_dpoint` 3x3 = R(q)ᵀ (eq. 4.3); `out_df_dpose` 3x7 =
/// [−R(q)ᵀ | ∂(Rᵀd)/∂q · J_norm(q)] (eq. 4.4–4.5 as corrected). `out_local` may
/// alias `global`. Statuses: as `rigid_pose3d_quat_compose_point`.
///
/// \ingroup pose3d_quat
#[must_use]
#[unsafe(no_mangle)]
pub unsafe extern "C" fn rigid_pose3d_quat_inverse_compose_point(
    p: *const rigid_pose3d_quat,
    global: *const rigid_point3d,
    out_local: *mut rigid_point3d,
    out_df_dpoint: *mut f64,
    out_df_dpose: *mut f64,
) -> rigid_status {
    pass!(point_op::<true>(p, global, out_local, out_df_dpoint, out_df_dpose, Pose3DQuat::inverse_compose_point))
}

/// [`rigid_pose3d_quat_compose_point`] / [`rigid_pose3d_quat_inverse_compose_point`]
/// without Jacobians and without the SIMD kernel: what other CPUs run.
#[doc(hidden)]
pub unsafe fn quat_point_portable(
    p: *const rigid_pose3d_quat,
    l: *const rigid_point3d,
    out: *mut rigid_point3d,
    inverse: bool,
) -> rigid_status {
    guard(|| {
        pass!({
            if inverse {
                point_body(p, l, out, Pose3DQuat::inverse_compose_point, |p, g| p.inverse_compose_point(g, None, None))
            } else {
                point_body(p, l, out, Pose3DQuat::compose_point, |p, l| p.compose_point(l, None, None))
            }
        })
    })
}

#[inline(always)]
unsafe fn binary(
    a: *const rigid_pose3d_quat,
    b: *const rigid_pose3d_quat,
    out: *mut rigid_pose3d_quat,
    op: impl Fn(&Pose3DQuat, &Pose3DQuat) -> Option<Pose3DQuat>,
    cold_op: BinaryOp,
) -> FfiResult<()> {
    // SAFETY: the pointers as the caller guarantees (ffi contract 1, 2).
    match unsafe { binary_plain(a, b, out, op) } {
        // SAFETY: as above.
        Err(RIGID_STATUS_NOT_REPRESENTABLE) => unsafe { binary_rescaled(a, b, out, cold_op) },
        done => done,
    }
}

/// [`binary`] on the inputs as they are (as [`point_plain`]).
#[inline(always)]
unsafe fn binary_plain(
    a: *const rigid_pose3d_quat,
    b: *const rigid_pose3d_quat,
    out: *mut rigid_pose3d_quat,
    op: impl Fn(&Pose3DQuat, &Pose3DQuat) -> Option<Pose3DQuat>,
) -> FfiResult<()> {
    // Both translations reach the result's through sums and products.
    required(out)?;
    let (pa, pb) = input!((read_pose3d_quat_deferred(a)?, read_pose3d_quat_deferred(b)?));
    let r = op(&pa, &pb).ok_or(RIGID_STATUS_ZERO_QUATERNION)?;
    finite_through(r.t.as_slice(), || input!(read_pose3d_quat(a).and(read_pose3d_quat(b)).map(drop)))?;
    output!(write(out, rigid_pose3d_quat::from_core(&r)));
    Ok(())
}

/// [`binary`]'s map again, as a pointer: a second use of the generic `op`
/// would cost it its inlining on the hot path.
type BinaryOp = fn(&Pose3DQuat, &Pose3DQuat) -> Option<Pose3DQuat>;

/// [`binary`] where the result is not representable on valid inputs: the
/// map again on rescaled inputs ([`Rescaled`]), which nothing has written
/// (outputs are written only on success).
///
/// # Safety
/// As [`binary`]'s.
#[cold]
#[inline(never)]
unsafe fn binary_rescaled(
    a: *const rigid_pose3d_quat,
    b: *const rigid_pose3d_quat,
    out: *mut rigid_pose3d_quat,
    op: BinaryOp,
) -> FfiResult<()> {
    let (a, b) = input!((read_pose3d_quat(a)?, read_pose3d_quat(b)?));
    let s = Rescaled::of(&[&a.t, &b.t]);
    let r = op(&s.pose(&a), &s.pose(&b)).ok_or(RIGID_STATUS_ZERO_QUATERNION)?;
    let r = Pose3DQuat { t: s.back(&r.t)?, q: r.q };
    output!(write(out, rigid_pose3d_quat::from_core(&r)));
    Ok(())
}

/// `out = a ⊕ b = [t_a + R(q_a) t_b ; normalize(q_a ⊗ q_b)]`, qr ≥ 0 (MRPT
/// `CPose3DQuat::composeFrom` / `operator+`; tutorial eq. 5.5). `out` may alias
/// `a` or `b`. Statuses: OK, NULL_ARGUMENT, NON_FINITE, ZERO_QUATERNION, NOT_REPRESENTABLE.
///
/// \ingroup pose3d_quat
#[must_use]
#[unsafe(no_mangle)]
pub unsafe extern "C" fn rigid_pose3d_quat_compose_from(
    a: *const rigid_pose3d_quat,
    b: *const rigid_pose3d_quat,
    out: *mut rigid_pose3d_quat,
) -> rigid_status {
    with_kernel(
        // SAFETY: `simd::took` runs the kernel only where the CPU has AVX2; the pointers are the export's (ffi contract 1, 2).
        kernel!(unsafe { simd::pose3d_quat_compose(a.cast(), b.cast(), out.cast()) }),
        || pass!(quat_compose_from_portable(a, b, out)),
    )
}

/// [`rigid_pose3d_quat_compose_from`] without the SIMD kernel: what other CPUs run.
#[doc(hidden)]
pub unsafe fn quat_compose_from_portable(
    a: *const rigid_pose3d_quat,
    b: *const rigid_pose3d_quat,
    out: *mut rigid_pose3d_quat,
) -> rigid_status {
    guard(|| pass!(binary(a, b, out, Pose3DQuat::compose, Pose3DQuat::compose)))
}

/// `out = a ⊖ b = b⁻¹ ⊕ a = [R(q_b)ᵀ(t_a − t_b) ; normalize(q_b* ⊗ q_a)]`
/// (MRPT `CPose3DQuat::inverseComposeFrom` / `operator-`). `out` may alias `a`
/// or `b`. Statuses: as `rigid_pose3d_quat_compose_from`.
///
/// \ingroup pose3d_quat
#[must_use]
#[unsafe(no_mangle)]
pub unsafe extern "C" fn rigid_pose3d_quat_inverse_compose_from(
    a: *const rigid_pose3d_quat,
    b: *const rigid_pose3d_quat,
    out: *mut rigid_pose3d_quat,
) -> rigid_status {
    guard(|| pass!(binary(a, b, out, Pose3DQuat::inverse_compose, Pose3DQuat::inverse_compose)))
}

/// `out = p⁻¹ = [−R(q)ᵀt ; q*]`, the sign of qr kept (MRPT
/// `CPose3DQuat::inverse()`; tutorial eq. 6.1 with eq. 4.1 corrected). `out`
/// may alias `p`. Statuses: OK, NULL_ARGUMENT, NON_FINITE, ZERO_QUATERNION, NOT_REPRESENTABLE.
///
/// \ingroup pose3d_quat
#[must_use]
#[unsafe(no_mangle)]
pub unsafe extern "C" fn rigid_pose3d_quat_inverse(
    p: *const rigid_pose3d_quat,
    out: *mut rigid_pose3d_quat,
) -> rigid_status {
    // SAFETY: `p` is NULL (not taken) or valid for reads (ffi contract 1).
    if let Some(v) = unsafe { unit_band_pose3d_quat(p) }
        && !out.is_null()
    {
        let inv = v.inverse();
        if nan_probe(inv.t.x + inv.t.y + inv.t.z) == 0.0 {
            output!(write(out, rigid_pose3d_quat::from_core(&inv)));
            return RIGID_STATUS_OK;
        }
    }
    pass!(pose3d_quat_inverse_checked(p, out))
}

/// [`rigid_pose3d_quat_inverse`] off the fast path.
#[cold]
#[inline(never)]
unsafe extern "C" fn pose3d_quat_inverse_checked(
    p: *const rigid_pose3d_quat,
    out: *mut rigid_pose3d_quat,
) -> rigid_status {
    guard(|| {
        required(out)?;
        let p = input!(read_pose3d_quat(p)?);
        output!(write_pose(out, &p.inverse())?);
        Ok(())
    })
}

/// `out` = ‖t_a − t_b‖² (MRPT `CPose3DQuat::sqrDistanceTo`). Statuses: OK,
/// NULL_ARGUMENT, NON_FINITE, ZERO_QUATERNION, NOT_REPRESENTABLE.
///
/// \ingroup pose3d_quat
#[must_use]
#[unsafe(no_mangle)]
pub unsafe extern "C" fn rigid_pose3d_quat_sqr_distance_to(
    a: *const rigid_pose3d_quat,
    b: *const rigid_pose3d_quat,
    out: *mut f64,
) -> rigid_status {
    pass!(scalar_of_pair(a, b, out, read_pose3d_quat, Pose3DQuat::sqr_distance_to))
}

/// `out` = ‖t_a − t_b‖ (MRPT `CPose3DQuat::distanceTo`), finite whenever
/// representable. Statuses: as `rigid_pose3d_quat_sqr_distance_to`.
///
/// \ingroup pose3d_quat
#[must_use]
#[unsafe(no_mangle)]
pub unsafe extern "C" fn rigid_pose3d_quat_distance_to(
    a: *const rigid_pose3d_quat,
    b: *const rigid_pose3d_quat,
    out: *mut f64,
) -> rigid_status {
    pass!(scalar_of_pair(a, b, out, read_pose3d_quat, Pose3DQuat::distance_to))
}

/// `out` = ‖t − (x, y, z)‖ (MRPT `CPose3DQuat::distance3DTo`). Statuses: as
/// `rigid_pose3d_quat_sqr_distance_to`.
///
/// \ingroup pose3d_quat
#[must_use]
#[unsafe(no_mangle)]
pub unsafe extern "C" fn rigid_pose3d_quat_distance3d_to(
    p: *const rigid_pose3d_quat,
    x: f64,
    y: f64,
    z: f64,
    out: *mut f64,
) -> rigid_status {
    pass!({
        scalar_of(p, out, read_pose3d_quat, |p| {
            finite(&[x, y, z])?;
            Ok(p.distance_3d_to(&Vec3::new(x, y, z)))
        })
    })
}

/// `out` = ‖t‖ (MRPT `CPose3DQuat::norm`). Statuses: as
/// `rigid_pose3d_quat_sqr_distance_to`.
///
/// \ingroup pose3d_quat
#[must_use]
#[unsafe(no_mangle)]
pub unsafe extern "C" fn rigid_pose3d_quat_norm(p: *const rigid_pose3d_quat, out: *mut f64) -> rigid_status {
    pass!(scalar_of(p, out, read_pose3d_quat, |p| Ok(p.norm())))
}
