//! Exports for `rigid_pose3d` (MRPT `CPose3D`).

use super::guard::{
    FfiResult, cold, finite, finite_out, finite_requested, finite_through, flag, guard, input, kernel, levers_bounded,
    output, pass, read, read_finite, required, with_kernel, write, write_matrix, write_optional,
};
use super::status::rigid_status;
use super::status::rigid_status::RIGID_STATUS_OK;
use super::types::*;
use crate::{Mat3, Mat3x6, Mat4x3, Pose3D, PoseOrPoint, Vec3};

/// Writes a pose whose rotation and translation are finite, else
/// NOT_REPRESENTABLE (nothing written).
#[inline(always)]
unsafe fn write_pose(out: *mut rigid_pose3d, p: &Pose3D) -> FfiResult<()> {
    let r = rigid_pose3d::checked_from_core(p)?;
    output!(write(out, r));
    Ok(())
}

/// `out` = the identity pose, as `RIGID_POSE3D_IDENTITY` (MRPT `CPose3D()`):
/// R = I, t = 0, the YPR cache (0, 0, 0). Statuses: OK, NULL_ARGUMENT.
///
/// \ingroup pose3d
#[must_use]
#[unsafe(no_mangle)]
pub unsafe extern "C" fn rigid_pose3d_identity(out: *mut rigid_pose3d) -> rigid_status {
    guard(|| {
        required(out)?;
        output!(write(out, rigid_pose3d::from_core(&Pose3D::identity())));
        Ok(())
    })
}

/// Pose from translation and yaw, pitch, roll in radians, R = Rz(yaw)·Ry(pitch)·Rx(roll)
/// (MRPT `CPose3D(x,y,z,yaw,pitch,roll)` / `setFromValues`; tutorial eq. 2.18).
/// The angles are wrapped to [−π, π) exactly as MRPT's `wrapToPi` and read back
/// by `rigid_pose3d_get_yaw_pitch_roll`; pitch is not folded into [−π/2, π/2].
/// Statuses: OK, NULL_ARGUMENT (out), NON_FINITE.
///
/// \ingroup pose3d
#[must_use]
#[unsafe(no_mangle)]
pub unsafe extern "C" fn rigid_pose3d_from_xyz_yaw_pitch_roll(
    x: f64,
    y: f64,
    z: f64,
    yaw: f64,
    pitch: f64,
    roll: f64,
    out: *mut rigid_pose3d,
) -> rigid_status {
    guard(|| {
        required(out)?;
        finite(&[x, y, z, yaw, pitch, roll])?;
        output!(write_pose(out, &Pose3D::from_xyz_ypr(x, y, z, yaw, pitch, roll))?);
        Ok(())
    })
}

/// Pose from a row-major 4x4 homogeneous matrix `m` (16 doubles) (MRPT
/// `CPose3D(const CMatrixDouble44&)` / `FromHomogeneousMatrix`). The rotation is
/// stored as given, not re-orthonormalized. Statuses: OK, NULL_ARGUMENT,
/// NON_FINITE, NOT_A_ROTATION (|RᵀR − I| or |det R − 1| beyond 1e-9),
/// INVALID_ARGUMENT (last row not (0,0,0,1) within 1e-9).
///
/// \ingroup pose3d
#[must_use]
#[unsafe(no_mangle)]
pub unsafe extern "C" fn rigid_pose3d_from_homogeneous_matrix(m: *const f64, out: *mut rigid_pose3d) -> rigid_status {
    guard(|| {
        required(out)?;
        let (rot, t) = input!(read_homogeneous(m)?);
        // A rotation that passed the test and a finite t: a valid record.
        output!(write(out, rigid_pose3d::from_core(&Pose3D::from_rotation_translation(rot, t))));
        Ok(())
    })
}

/// Pose from a row-major 3x3 rotation `rot` (9 doubles) and a translation `t`
/// (3 doubles) (MRPT `CPose3D(rot, xyz)` / `FromRotationAndTranslation`).
/// Statuses: OK, NULL_ARGUMENT, NON_FINITE, NOT_A_ROTATION (tolerance 1e-9).
///
/// \ingroup pose3d
#[must_use]
#[unsafe(no_mangle)]
pub unsafe extern "C" fn rigid_pose3d_from_rotation_and_translation(
    rot: *const f64,
    t: *const f64,
    out: *mut rigid_pose3d,
) -> rigid_status {
    guard(|| {
        required(out)?;
        let r = input!(read_rotation(rot)?);
        let t = input!(read_finite::<3>(t)?);
        // A rotation that passed the test and a finite t: a valid record.
        output!(write(out, rigid_pose3d::from_core(&Pose3D::from_rotation_translation(r, Vec3::from(t)))));
        Ok(())
    })
}

/// Pose from a quaternion pose, R = R(q/‖q‖) directly (MRPT
/// `CPose3D(const CPose3DQuat&)`). Statuses: OK, NULL_ARGUMENT, NON_FINITE,
/// ZERO_QUATERNION.
///
/// \ingroup pose3d
#[must_use]
#[unsafe(no_mangle)]
pub unsafe extern "C" fn rigid_pose3d_from_pose3d_quat(
    p: *const rigid_pose3d_quat,
    out: *mut rigid_pose3d,
) -> rigid_status {
    // SAFETY: `p` is NULL (not taken) or valid for reads (ffi contract 1).
    if let Some(v) = unsafe { unit_band_pose3d_quat(p) }
        && !out.is_null()
    {
        output!(write(out, rigid_pose3d::from_core(&Pose3D::from_pose3d_quat(&v))));
        return RIGID_STATUS_OK;
    }
    pass!(pose3d_from_pose3d_quat_checked(p, out))
}

/// [`rigid_pose3d_from_pose3d_quat`] off the fast path.
#[cold]
#[inline(never)]
unsafe extern "C" fn pose3d_from_pose3d_quat_checked(
    p: *const rigid_pose3d_quat,
    out: *mut rigid_pose3d,
) -> rigid_status {
    guard(|| {
        required(out)?;
        let p = input!(read_pose3d_quat(p)?);
        output!(write_pose(out, &Pose3D::from_pose3d_quat(&p))?);
        Ok(())
    })
}

/// Pose from quaternion `q` (any norm) and translation (MRPT
/// `CPose3D::FromQuaternionAndTranslation(q, x, y, z)`). Deviation: MRPT goes
/// q → YPR → R and is off by up to 6e-3 rad within 0.37° of pitch ±90°; rigid
/// takes R = R(q/‖q‖) and caches the accurate YPR of q. Statuses: OK,
/// NULL_ARGUMENT, NON_FINITE, ZERO_QUATERNION.
///
/// \ingroup pose3d
#[must_use]
#[unsafe(no_mangle)]
pub unsafe extern "C" fn rigid_pose3d_from_quaternion_and_translation(
    q: *const rigid_quaternion,
    x: f64,
    y: f64,
    z: f64,
    out: *mut rigid_pose3d,
) -> rigid_status {
    guard(|| {
        required(out)?;
        let q = input!(read_rotation_quaternion(q)?);
        finite(&[x, y, z])?;
        let p = Pose3D::from_quaternion_translation(&q, Vec3::new(x, y, z));
        output!(write_pose(out, &p)?);
        Ok(())
    })
}

/// Yaw, pitch, roll in radians (MRPT `yaw()`, `pitch()`, `roll()`): the angles
/// the pose was built from when cached, else derived from R: eq. 2.20/2.22 while
/// |pitch| < 81.9°, Shepperd's quaternion and half angles beyond (accurate at
/// gimbal lock; yaw, roll in (−π, π], pitch in [−π/2, π/2]; at the exact lock
/// roll = 0). Statuses: OK, NULL_ARGUMENT, NON_FINITE, NOT_A_ROTATION, INVALID_ARGUMENT
/// (ypr_cached not 0 or 1).
///
/// \ingroup pose3d
#[must_use]
#[unsafe(no_mangle)]
pub unsafe extern "C" fn rigid_pose3d_get_yaw_pitch_roll(
    p: *const rigid_pose3d,
    yaw: *mut f64,
    pitch: *mut f64,
    roll: *mut f64,
) -> rigid_status {
    guard(|| {
        required(yaw)?;
        required(pitch)?;
        required(roll)?;
        let (_, a) = input!(read_pose3d_and_angles(p)?);
        pass!({
            write(yaw, a[0]);
            write(pitch, a[1]);
            write(roll, a[2]);
        });
        Ok(())
    })
}

/// The row-major 4x4 homogeneous matrix `[R t; 0 0 0 1]` into `out` (16
/// doubles) (MRPT `getHomogeneousMatrix`). Statuses: OK, NULL_ARGUMENT, NON_FINITE,
/// NOT_A_ROTATION, INVALID_ARGUMENT.
///
/// \ingroup pose3d
#[must_use]
#[unsafe(no_mangle)]
pub unsafe extern "C" fn rigid_pose3d_get_homogeneous_matrix(p: *const rigid_pose3d, out: *mut f64) -> rigid_status {
    guard(|| {
        required(out)?;
        let m = input!(read_pose3d(p)?).homogeneous_matrix();
        output!(write_matrix(out, &m));
        Ok(())
    })
}

/// The row-major 4x4 inverse `[Rᵀ −Rᵀt; 0 0 0 1]` into `out` (16 doubles)
/// (MRPT `getInverseHomogeneousMatrix`; tutorial eq. 6.5). Statuses: OK, NULL_ARGUMENT,
/// NON_FINITE, NOT_A_ROTATION, INVALID_ARGUMENT, NOT_REPRESENTABLE.
///
/// \ingroup pose3d
#[must_use]
#[unsafe(no_mangle)]
pub unsafe extern "C" fn rigid_pose3d_get_inverse_homogeneous_matrix(
    p: *const rigid_pose3d,
    out: *mut f64,
) -> rigid_status {
    guard(|| {
        required(out)?;
        // As `rigid_pose3d_inverse`: −Rᵀt is the only check.
        let m = input!(read_pose3d_deferred(p)?).inverse_homogeneous_matrix();
        finite_through(&[m[(0, 3)], m[(1, 3)], m[(2, 3)]], || input!(read_pose3d(p)).map(drop))?;
        output!(write_matrix(out, &m));
        Ok(())
    })
}

/// The quaternion of the pose from its yaw, pitch, roll (MRPT `getAsQuaternion`;
/// tutorial eq. 2.3–2.6); qr may be negative, as in MRPT. If `out_dq_dr` is not
/// NULL it receives the row-major 4x3 Jacobian ∂(qr,qx,qy,qz)/∂(yaw,pitch,roll)
/// (eq. 2.8). Statuses: OK, NULL_ARGUMENT, NON_FINITE, NOT_A_ROTATION, INVALID_ARGUMENT.
///
/// \ingroup pose3d
#[must_use]
#[unsafe(no_mangle)]
pub unsafe extern "C" fn rigid_pose3d_get_as_quaternion(
    p: *const rigid_pose3d,
    out: *mut rigid_quaternion,
    out_dq_dr: *mut f64,
) -> rigid_status {
    guard(|| {
        required(out)?;
        let p = input!(read_pose3d(p)?);
        let mut j = Mat4x3::zeros();
        let q = p.as_quaternion((!out_dq_dr.is_null()).then_some(&mut j));
        finite_out(&q.to_array())?;
        pass!({
            write(out, rigid_quaternion::from_core(&q));
            write_optional(out_dq_dr, &j);
        });
        Ok(())
    })
}

/// `global = p ⊕ local = R·local + t` (MRPT `composePoint`; tutorial eq. 3.1).
/// Optional row-major Jacobians, each skipped when NULL:
/// `out_df_dpoint` 3x3 = R (eq. 3.3);
/// `out_df_dpose` 3x6, columns (x, y, z, yaw, pitch, roll), eq. 3.2 at the pose's
/// yaw/pitch/roll, or with `use_small_rot_approx` = 1 its value at yaw = pitch =
/// roll = 0 (eq. 3.4, as MRPT);
/// `out_df_dse3` 3x6 = [I | −[global]×], the left increment e^ε ⊕ p ⊕ local,
/// ε = (t, ω) (eq. 10.23).
/// `out_global` may alias `local`. Statuses: OK, NULL_ARGUMENT, NON_FINITE, NOT_A_ROTATION,
/// INVALID_ARGUMENT (`use_small_rot_approx` not 0 or 1, bad `ypr_cached`), NOT_REPRESENTABLE.
///
/// \ingroup pose3d
#[must_use]
#[unsafe(no_mangle)]
pub unsafe extern "C" fn rigid_pose3d_compose_point(
    p: *const rigid_pose3d,
    local: *const rigid_point3d,
    out_global: *mut rigid_point3d,
    out_df_dpoint: *mut f64,
    out_df_dpose: *mut f64,
    out_df_dse3: *mut f64,
    use_small_rot_approx: i32,
) -> rigid_status {
    if out_df_dpoint.is_null() && out_df_dpose.is_null() && out_df_dse3.is_null() {
        return guard(|| {
            required(out_global)?;
            flag(use_small_rot_approx)?;
            let pose = input!(read_pose3d_deferred(p)?);
            let l = input!(read(local)?);
            let g = pose.compose_point(&l.to_vec(), None, None, None, false);
            finite_through(g.as_slice(), || input!(read_pose3d(p).and(read_point(local)).map(drop)))?;
            output!(write(out_global, rigid_point3d::from_vec(&g)));
            Ok(())
        });
    }
    pass!({
        compose_point_jacobians(p, local, out_global, out_df_dpoint, out_df_dpose, out_df_dse3, use_small_rot_approx)
    })
}

#[inline(never)]
unsafe fn compose_point_jacobians(
    p: *const rigid_pose3d,
    local: *const rigid_point3d,
    out_global: *mut rigid_point3d,
    out_df_dpoint: *mut f64,
    out_df_dpose: *mut f64,
    out_df_dse3: *mut f64,
    use_small_rot_approx: i32,
) -> rigid_status {
    guard(|| {
        required(out_global)?;
        let small = flag(use_small_rot_approx)?;
        let p = input!(read_pose3d(p)?);
        let l = input!(read_point(local)?);
        let outs = (out_global, out_df_dpoint, out_df_dpose, out_df_dse3);
        // The checks before the Jacobians, so that nothing can fail between
        // computing and writing them (an exit there costs a third): the
        // Jacobians are R, sines and cosines times the point, and the
        // cross-product matrix of the checked result, finite for a bounded
        // point.
        if finite((p.rot * l + p.t).as_slice()).is_err() || !levers_bounded(&[&l]) {
            return cold(|| pass!(compose_point_out::<true>(&p, &l, small, outs)));
        }
        pass!(compose_point_out::<false>(&p, &l, small, outs))
    })
}

/// The point and the requested Jacobians of `rigid_pose3d_compose_point`,
/// checked first where `CHECK`.
#[inline(always)]
unsafe fn compose_point_out<const CHECK: bool>(
    p: &Pose3D,
    l: &Vec3,
    small: bool,
    (out, d1, d2, d3): (*mut rigid_point3d, *mut f64, *mut f64, *mut f64),
) -> FfiResult<()> {
    let (mut j1, mut j2, mut j3) = (Mat3::zeros(), Mat3x6::zeros(), Mat3x6::zeros());
    let g = p.compose_point(
        l,
        (!d1.is_null()).then_some(&mut j1),
        (!d2.is_null()).then_some(&mut j2),
        (!d3.is_null()).then_some(&mut j3),
        small,
    );
    pass!(write_point_and_jacobians::<CHECK>(out, &g, (d1, &j1), (d2, &j2), (d3, &j3)))
}

/// Writes a point and its requested Jacobians (df_dpoint 3x3, df_dpose and
/// df_dse3 3x6); where `CHECK`, all checked finite first (else
/// NOT_REPRESENTABLE, nothing written).
#[inline(always)]
unsafe fn write_point_and_jacobians<const CHECK: bool>(
    out: *mut rigid_point3d,
    v: &Vec3,
    (p1, j1): (*mut f64, &Mat3),
    (p2, j2): (*mut f64, &Mat3x6),
    (p3, j3): (*mut f64, &Mat3x6),
) -> FfiResult<()> {
    if CHECK {
        finite_out(v.as_slice())?;
        finite_requested(&[
            (j1.as_slice(), !p1.is_null()),
            (j2.as_slice(), !p2.is_null()),
            (j3.as_slice(), !p3.is_null()),
        ])?;
    }
    output!({
        write(out, rigid_point3d::from_vec(v));
        write_optional(p1, j1);
        write_optional(p2, j2);
        write_optional(p3, j3);
    });
    Ok(())
}

/// `local = global ⊖ p = Rᵀ(global − t)` (MRPT `inverseComposePoint`; tutorial
/// eq. 4.1). Optional row-major Jacobians, each skipped when NULL:
/// `out_df_dpoint` 3x3 = Rᵀ;
/// `out_df_dpose` 3x6 = [−Rᵀ | ∂Rᵀ/∂(yaw,pitch,roll)·(global − t)];
/// `out_df_dse3` 3x6 = [−I | [local]×]: MRPT's convention, the right increment
/// (p ⊕ e^ε)⁻¹ ⊕ global, not the left one of eq. 10.25.
/// `out_local` may alias `global`. Statuses: OK, NULL_ARGUMENT, NON_FINITE, NOT_A_ROTATION,
/// INVALID_ARGUMENT, NOT_REPRESENTABLE.
///
/// \ingroup pose3d
#[must_use]
#[unsafe(no_mangle)]
pub unsafe extern "C" fn rigid_pose3d_inverse_compose_point(
    p: *const rigid_pose3d,
    global: *const rigid_point3d,
    out_local: *mut rigid_point3d,
    out_df_dpoint: *mut f64,
    out_df_dpose: *mut f64,
    out_df_dse3: *mut f64,
) -> rigid_status {
    if out_df_dpoint.is_null() && out_df_dpose.is_null() && out_df_dse3.is_null() {
        return guard(|| {
            required(out_local)?;
            let pose = input!(read_pose3d_deferred(p)?);
            let g = input!(read(global)?);
            let l = pose.inverse_compose_point(&g.to_vec(), None, None, None);
            finite_through(l.as_slice(), || input!(read_pose3d(p).and(read_point(global)).map(drop)))?;
            output!(write(out_local, rigid_point3d::from_vec(&l)));
            Ok(())
        });
    }
    pass!(inverse_compose_point_jacobians(p, global, out_local, out_df_dpoint, out_df_dpose, out_df_dse3))
}

#[inline(never)]
unsafe fn inverse_compose_point_jacobians(
    p: *const rigid_pose3d,
    global: *const rigid_point3d,
    out_local: *mut rigid_point3d,
    out_df_dpoint: *mut f64,
    out_df_dpose: *mut f64,
    out_df_dse3: *mut f64,
) -> rigid_status {
    guard(|| {
        required(out_local)?;
        let p = input!(read_pose3d(p)?);
        let g = input!(read_point(global)?);
        let outs = (out_local, out_df_dpoint, out_df_dpose, out_df_dse3);
        // The checks first, as in `compose_point_jacobians`.
        if finite(p.rot.tr_mul(&(g - p.t)).as_slice()).is_err() || !levers_bounded(&[&g, &p.t]) {
            return cold(|| pass!(inverse_compose_point_out::<true>(&p, &g, outs)));
        }
        pass!(inverse_compose_point_out::<false>(&p, &g, outs))
    })
}

/// The point and the requested Jacobians of
/// `rigid_pose3d_inverse_compose_point`, checked first where `CHECK`.
#[inline(always)]
unsafe fn inverse_compose_point_out<const CHECK: bool>(
    p: &Pose3D,
    g: &Vec3,
    (out, d1, d2, d3): (*mut rigid_point3d, *mut f64, *mut f64, *mut f64),
) -> FfiResult<()> {
    let (mut j1, mut j2, mut j3) = (Mat3::zeros(), Mat3x6::zeros(), Mat3x6::zeros());
    let l = p.inverse_compose_point(
        g,
        (!d1.is_null()).then_some(&mut j1),
        (!d2.is_null()).then_some(&mut j2),
        (!d3.is_null()).then_some(&mut j3),
    );
    pass!(write_point_and_jacobians::<CHECK>(out, &l, (d1, &j1), (d2, &j2), (d3, &j3)))
}

#[inline(always)]
unsafe fn binary(
    a: *const rigid_pose3d,
    b: *const rigid_pose3d,
    out: *mut rigid_pose3d,
    op: impl Fn(&Pose3D, &Pose3D) -> Pose3D,
) -> FfiResult<()> {
    // A non-finite entry of a rotation factor spoils a whole row or column of
    // the product (∞·0 is NaN), so the product's diagonal, with the
    // translation (which every translation entry reaches), shows any of them.
    {
        required(out)?;
        let (pa, pb) = input!((read_pose3d_deferred(a)?, read_pose3d_deferred(b)?));
        let c = op(&pa, &pb);
        let r = &c.rot;
        let v = [r[0], r[1], r[2], r[3], r[4], r[5], r[6], r[7], r[8], c.t.x, c.t.y, c.t.z];
        finite_through(&v, || input!(read_pose3d(a).and(read_pose3d(b)).map(drop)))?;
        output!(write(out, rigid_pose3d::from_core(&c)));
        Ok(())
    }
}

/// `out = a ⊕ b = [R_a R_b | R_a t_b + t_a]` (MRPT `composeFrom(a, b)` /
/// `operator+`; tutorial eq. 5.1). `out` may alias `a` or `b`. Statuses: OK, NULL_ARGUMENT,
/// NON_FINITE, NOT_A_ROTATION, INVALID_ARGUMENT, NOT_REPRESENTABLE.
///
/// \ingroup pose3d
#[must_use]
#[unsafe(no_mangle)]
pub unsafe extern "C" fn rigid_pose3d_compose_from(
    a: *const rigid_pose3d,
    b: *const rigid_pose3d,
    out: *mut rigid_pose3d,
) -> rigid_status {
    with_kernel(
        // SAFETY: `simd::took` runs the kernel only where the CPU has AVX2; the pointers are the export's (ffi contract 1, 2).
        kernel!(unsafe { crate::simd::pose3d_compose(a.cast(), b.cast(), out.cast()) }),
        || pass!(compose_from_portable(a, b, out)),
    )
}

/// [`rigid_pose3d_compose_from`] without the SIMD kernel: what other CPUs run.
#[doc(hidden)]
pub unsafe fn compose_from_portable(
    a: *const rigid_pose3d,
    b: *const rigid_pose3d,
    out: *mut rigid_pose3d,
) -> rigid_status {
    guard(|| pass!(binary(a, b, out, Pose3D::compose)))
}

/// `out = a ⊖ b = b⁻¹ ⊕ a = [R_bᵀ R_a | R_bᵀ(t_a − t_b)]` (MRPT
/// `inverseComposeFrom(a, b)` / `operator-`). `out` may alias `a` or `b`.
/// Statuses: as `rigid_pose3d_compose_from`.
///
/// \ingroup pose3d
#[must_use]
#[unsafe(no_mangle)]
pub unsafe extern "C" fn rigid_pose3d_inverse_compose_from(
    a: *const rigid_pose3d,
    b: *const rigid_pose3d,
    out: *mut rigid_pose3d,
) -> rigid_status {
    guard(|| pass!(binary(a, b, out, Pose3D::inverse_compose)))
}

/// `out = p⁻¹ = [Rᵀ | −Rᵀt]` (MRPT `inverse()`; tutorial eq. 6.5). `out` may
/// alias `p`. Statuses: OK, NULL_ARGUMENT, NON_FINITE, NOT_A_ROTATION, INVALID_ARGUMENT,
/// NOT_REPRESENTABLE.
///
/// \ingroup pose3d
#[must_use]
#[unsafe(no_mangle)]
pub unsafe extern "C" fn rigid_pose3d_inverse(p: *const rigid_pose3d, out: *mut rigid_pose3d) -> rigid_status {
    // Every entry of R and t reaches −Rᵀt through products and sums, and the
    // rotation is copied: the new translation is the only check.
    guard(|| {
        required(out)?;
        let inv = input!(read_pose3d_deferred(p)?).inverse();
        finite_through(inv.t.as_slice(), || input!(read_pose3d(p)).map(drop))?;
        output!(write(out, rigid_pose3d::from_core(&inv)));
        Ok(())
    })
}

#[inline(always)]
unsafe fn vector_op(
    p: *const rigid_pose3d,
    v: *const rigid_point3d,
    out: *mut rigid_point3d,
    op: impl Fn(&Pose3D, &Vec3) -> Vec3,
) -> rigid_status {
    // R and v reach R·v through sums and products; the translation does not.
    guard(|| -> FfiResult<()> {
        required(out)?;
        let pose = input!(read_pose3d_deferred(p)?);
        finite(pose.t.as_slice())?;
        let r = op(&pose, &input!(read(v)?).to_vec());
        finite_through(r.as_slice(), || input!(read_pose3d(p).and(read_point(v)).map(drop)))?;
        output!(write(out, rigid_point3d::from_vec(&r)));
        Ok(())
    })
}

/// `out = R·v`, the rotation alone (MRPT `rotateVector`). `out` may alias `v`.
/// Statuses: OK, NULL_ARGUMENT, NON_FINITE, NOT_A_ROTATION, INVALID_ARGUMENT,
/// NOT_REPRESENTABLE.
///
/// \ingroup pose3d
#[must_use]
#[unsafe(no_mangle)]
pub unsafe extern "C" fn rigid_pose3d_rotate_vector(
    p: *const rigid_pose3d,
    v: *const rigid_point3d,
    out: *mut rigid_point3d,
) -> rigid_status {
    pass!(vector_op(p, v, out, Pose3D::rotate_vector))
}

/// `out = Rᵀ·v` (MRPT `inverseRotateVector`). `out` may alias `v`. Statuses: as
/// `rigid_pose3d_rotate_vector`.
///
/// \ingroup pose3d
#[must_use]
#[unsafe(no_mangle)]
pub unsafe extern "C" fn rigid_pose3d_inverse_rotate_vector(
    p: *const rigid_pose3d,
    v: *const rigid_point3d,
    out: *mut rigid_point3d,
) -> rigid_status {
    pass!(vector_op(p, v, out, Pose3D::inverse_rotate_vector))
}

/// `out` = ‖t_a − t_b‖² (MRPT `sqrDistanceTo`). Statuses: OK, NULL_ARGUMENT,
/// NON_FINITE, NOT_A_ROTATION, INVALID_ARGUMENT, NOT_REPRESENTABLE.
///
/// \ingroup pose3d
#[must_use]
#[unsafe(no_mangle)]
pub unsafe extern "C" fn rigid_pose3d_sqr_distance_to(
    a: *const rigid_pose3d,
    b: *const rigid_pose3d,
    out: *mut f64,
) -> rigid_status {
    pass!(scalar_of_pair(a, b, out, read_pose3d, Pose3D::sqr_distance_to))
}

/// `out` = ‖t_a − t_b‖ (MRPT `distanceTo`), finite whenever representable.
/// Statuses: as `rigid_pose3d_sqr_distance_to`.
///
/// \ingroup pose3d
#[must_use]
#[unsafe(no_mangle)]
pub unsafe extern "C" fn rigid_pose3d_distance_to(
    a: *const rigid_pose3d,
    b: *const rigid_pose3d,
    out: *mut f64,
) -> rigid_status {
    pass!(scalar_of_pair(a, b, out, read_pose3d, Pose3D::distance_to))
}

/// `out` = ‖t − (x, y, z)‖ (MRPT `distance3DTo`). Statuses: as
/// `rigid_pose3d_sqr_distance_to`.
///
/// \ingroup pose3d
#[must_use]
#[unsafe(no_mangle)]
pub unsafe extern "C" fn rigid_pose3d_distance3d_to(
    p: *const rigid_pose3d,
    x: f64,
    y: f64,
    z: f64,
    out: *mut f64,
) -> rigid_status {
    pass!({
        scalar_of(p, out, read_pose3d, |p| {
            finite(&[x, y, z])?;
            Ok(p.distance_3d_to(&Vec3::new(x, y, z)))
        })
    })
}

/// `out` = ‖t‖ (MRPT `norm`). Statuses: as `rigid_pose3d_sqr_distance_to`.
///
/// \ingroup pose3d
#[must_use]
#[unsafe(no_mangle)]
pub unsafe extern "C" fn rigid_pose3d_norm(p: *const rigid_pose3d, out: *mut f64) -> rigid_status {
    pass!(scalar_of(p, out, read_pose3d, |p| Ok(p.norm())))
}

/// `out` = the distance of the 6-vectors `[x y z yaw pitch roll]`, each angle
/// difference wrapped to [−π, π) (MRPT `distanceEuclidean6D`; the angles as
/// `rigid_pose3d_get_yaw_pitch_roll` gives them). Statuses: as
/// `rigid_pose3d_sqr_distance_to`.
///
/// \ingroup pose3d
#[must_use]
#[unsafe(no_mangle)]
pub unsafe extern "C" fn rigid_pose3d_distance_euclidean_6d(
    a: *const rigid_pose3d,
    b: *const rigid_pose3d,
    out: *mut f64,
) -> rigid_status {
    super::guard::scalar_out(out, || {
        let ((pa, ya), (pb, yb)) = input!((read_pose3d_and_angles(a)?, read_pose3d_and_angles(b)?));
        Ok(crate::pose3d::distance_euclidean_6d(&pa.t, &ya, &pb.t, &yb))
    })
}
