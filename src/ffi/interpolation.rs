//! Exports for SLERP, the SE(3) geodesic and path interpolation (MRPT
//! `mrpt::math::slerp`, `slerp_ypr`, `CPose3DInterpolator::interpolate`).

use super::batch::array_overlap;
use super::guard::{FfiResult, array_bytes, finite, guard, input, output, pass, read, required, write};
use super::status::rigid_status;
use super::status::rigid_status::*;
use super::types::*;
use crate::Pose3D;
use crate::interpolation::{self, Method, Path, Stamped};

/// A pose at a time, as MRPT's `CPose3DInterpolator` stores it (a
/// `TPose3D`): `t` (s) and `x y z yaw pitch roll` (m, rad).
///
/// \ingroup interpolation
#[repr(C)]
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct rigid_stamped_pose {
    /// Time, s.
    pub t: f64,
    /// Translation, x.
    pub x: f64,
    /// Translation, y.
    pub y: f64,
    /// Translation, z.
    pub z: f64,
    /// Yaw, rad.
    pub yaw: f64,
    /// Pitch, rad.
    pub pitch: f64,
    /// Roll, rad.
    pub roll: f64,
}

/// `method` of the interpolators: MRPT `imSpline` (a cubic spline through
/// 4 points for each coordinate).
///
/// \ingroup interpolation
pub const RIGID_INTERP_SPLINE: i32 = 0;
/// MRPT `imLinear2Neig`: linear between the two neighbours.
///
/// \ingroup interpolation
pub const RIGID_INTERP_LINEAR_2_NEIG: i32 = 1;
/// MRPT `imLinear4Neig`: the least-squares line of the 4 nearest points.
///
/// \ingroup interpolation
pub const RIGID_INTERP_LINEAR_4_NEIG: i32 = 2;
/// MRPT `imSSLLLL`: spline for x, y; least-squares line for z and the angles.
///
/// \ingroup interpolation
pub const RIGID_INTERP_SSLLLL: i32 = 3;
/// MRPT `imSSLSLL`: spline for x, y, yaw; least-squares line for z, pitch, roll.
///
/// \ingroup interpolation
pub const RIGID_INTERP_SSLSLL: i32 = 4;
/// MRPT `imLinearSlerp` (its default): linear x, y, z; SLERP of the rotation.
///
/// \ingroup interpolation
pub const RIGID_INTERP_LINEAR_SLERP: i32 = 5;
/// MRPT `imSplineSlerp`: spline x, y, z; SLERP of the rotation.
///
/// \ingroup interpolation
pub const RIGID_INTERP_SPLINE_SLERP: i32 = 6;

fn method_of(m: i32) -> FfiResult<Method> {
    Ok(match m {
        RIGID_INTERP_SPLINE => Method::Spline,
        RIGID_INTERP_LINEAR_2_NEIG => Method::Linear2Neig,
        RIGID_INTERP_LINEAR_4_NEIG => Method::Linear4Neig,
        RIGID_INTERP_SSLLLL => Method::Ssllll,
        RIGID_INTERP_SSLSLL => Method::Sslsll,
        RIGID_INTERP_LINEAR_SLERP => Method::LinearSlerp,
        RIGID_INTERP_SPLINE_SLERP => Method::SplineSlerp,
        _ => return Err(RIGID_STATUS_INVALID_ARGUMENT),
    })
}

/// A fraction `t` in [0, 1].
fn fraction(t: f64) -> FfiResult<f64> {
    finite(&[t])?;
    if (0.0..=1.0).contains(&t) { Ok(t) } else { Err(RIGID_STATUS_INVALID_ARGUMENT) }
}

/// `out` = the rotation a fraction `t` ∈ [0, 1] of the way from `q0` to
/// `q1` along the shorter arc, of `q0/‖q0‖` and `q1/‖q1‖` (MRPT
/// `mrpt::math::slerp`; `q0` itself when they are the same rotation). Exact
/// at every angle (MRPT blends linearly, unnormalized, below 0.001 rad:
/// docs/deviations.md). Statuses: OK, NULL_ARGUMENT, NON_FINITE,
/// ZERO_QUATERNION, INVALID_ARGUMENT (t).
///
/// \ingroup interpolation
#[must_use]
#[unsafe(no_mangle)]
pub unsafe extern "C" fn rigid_quaternion_slerp(
    q0: *const rigid_quaternion,
    q1: *const rigid_quaternion,
    t: f64,
    out: *mut rigid_quaternion,
) -> rigid_status {
    guard(|| {
        required(out)?;
        let (a, b) = input!((read(q0)?, read(q1)?));
        let (a, b) = (rotation_quaternion(&a)?, rotation_quaternion(&b)?);
        let t = fraction(t)?;
        let q = interpolation::slerp(&a, &b, t).ok_or(RIGID_STATUS_ZERO_QUATERNION)?;
        output!(write(out, rigid_quaternion::from_core(&q)));
        Ok(())
    })
}

unsafe fn read_two(p0: *const rigid_pose3d, p1: *const rigid_pose3d) -> FfiResult<(Pose3D, Pose3D)> {
    input!(Ok((read(p0)?.to_core()?, read(p1)?.to_core()?)))
}

/// `out` = MRPT `slerp(TPose3D p0, TPose3D p1, t, p)`: translation
/// `(1−t)·t0 + t·t1`, rotation `rigid_quaternion_slerp` of the poses'
/// rotations, stored as R (`ypr_cached` 0): its angles, MRPT's `TPose3D`
/// result, read by `rigid_pose3d_get_yaw_pitch_roll`, are accurate at
/// gimbal lock, where MRPT's `rpy` snaps. Statuses: OK, NULL_ARGUMENT, NON_FINITE,
/// NOT_A_ROTATION, INVALID_ARGUMENT (t, record).
///
/// \ingroup interpolation
#[must_use]
#[unsafe(no_mangle)]
pub unsafe extern "C" fn rigid_pose3d_slerp(
    p0: *const rigid_pose3d,
    p1: *const rigid_pose3d,
    t: f64,
    out: *mut rigid_pose3d,
) -> rigid_status {
    guard(|| {
        required(out)?;
        let (a, b) = pass!(read_two(p0, p1)?);
        let r = rigid_pose3d::from_core(&interpolation::slerp_pose(&a, &b, fraction(t)?));
        output!(write(out, r));
        Ok(())
    })
}

/// `out` = MRPT `slerp_ypr`: the rotation of `rigid_pose3d_slerp`, with
/// zero translation. Statuses: OK, NULL_ARGUMENT, NON_FINITE,
/// NOT_A_ROTATION, INVALID_ARGUMENT (t, record).
///
/// \ingroup interpolation
#[must_use]
#[unsafe(no_mangle)]
pub unsafe extern "C" fn rigid_pose3d_slerp_ypr(
    p0: *const rigid_pose3d,
    p1: *const rigid_pose3d,
    t: f64,
    out: *mut rigid_pose3d,
) -> rigid_status {
    guard(|| {
        required(out)?;
        let (a, b) = pass!(read_two(p0, p1)?);
        output!(write(out, rigid_pose3d::from_core(&interpolation::slerp_ypr(&a, &b, fraction(t)?))));
        Ok(())
    })
}

/// `out` = the SE(3) geodesic `a·exp(t·log(a⁻¹·b))`, t ∈ [0, 1] (tutorial
/// §9.4, eq. 10.6's ⊞ along `log(a⁻¹·b)`): the constant-twist motion from
/// `a` to `b`, the rotation as SLERP, the translation along the screw.
/// Beyond MRPT. Statuses: OK, NULL_ARGUMENT, NON_FINITE, NOT_A_ROTATION,
/// INVALID_ARGUMENT (t, record), NOT_REPRESENTABLE.
///
/// \ingroup interpolation
#[must_use]
#[unsafe(no_mangle)]
pub unsafe extern "C" fn rigid_pose3d_geodesic(
    a: *const rigid_pose3d,
    b: *const rigid_pose3d,
    t: f64,
    out: *mut rigid_pose3d,
) -> rigid_status {
    guard(|| {
        required(out)?;
        let (a, b) = input!((read(a)?.to_core()?, read(b)?.to_core()?));
        let t = fraction(t)?;
        let r = rigid_pose3d::checked_from_core(&interpolation::geodesic(&a, &b, t))?;
        output!(write(out, r));
        Ok(())
    })
}

/// A path in the caller's memory: `n` records at `p`, any alignment.
struct CPath {
    p: *const rigid_stamped_pose,
    n: usize,
}

impl Path for CPath {
    fn len(&self) -> usize {
        self.n
    }
    #[inline(always)]
    fn at(&self, i: usize) -> Stamped {
        assert!(i < self.n);
        // SAFETY: i < n records behind `p` (checked by `path_in`; ffi contract 1, 3).
        let r = unsafe { self.p.add(i).read_unaligned() };
        (r.t, [r.x, r.y, r.z, r.yaw, r.pitch, r.roll])
    }
}

/// The `n` stamped poses at `path` (NULL allowed for n = 0).
fn path_in(path: *const rigid_stamped_pose, n: usize) -> FfiResult<CPath> {
    if n > 0 && path.is_null() {
        return Err(RIGID_STATUS_NULL_ARGUMENT);
    }
    array_bytes::<rigid_stamped_pose>(n)?;
    Ok(CPath { p: path, n })
}

/// The points in `range` finite and strictly increasing in time (else
/// NON_FINITE, INVALID_ARGUMENT); and whether they are bounded: coordinates
/// within ±1e50, times within ±1e100 and every gap in [1e-20, 1e20]. On a
/// bounded path every method's result is finite: the spline is within
/// 20·Y·R⁴ and the least-squares line within 600·Y·R² of the largest
/// coordinate Y (R the ratio of the largest gap to the smallest, at most
/// 1e40), and so are their intermediate terms.
fn check_path(path: &CPath, range: core::ops::Range<usize>) -> FfiResult<bool> {
    let first = range.start;
    let mut prev = f64::NEG_INFINITY;
    let mut bounded = true;
    for i in range {
        let (t, p) = path.at(i);
        finite(&[t])?;
        finite(&p)?;
        if t <= prev {
            return Err(RIGID_STATUS_INVALID_ARGUMENT);
        }
        let gap = t - prev;
        bounded &=
            t.abs() <= 1e100 && p.iter().all(|v| v.abs() <= 1e50) && (i == first || (1e-20..=1e20).contains(&gap));
        prev = t;
    }
    Ok(bounded)
}

/// One query on a checked path at index `i3 = locate(path, t)`: the pose
/// and whether it is valid.
#[inline(always)]
fn query(path: &CPath, i3: usize, t: f64, method: Method, max_dt: f64) -> FfiResult<(rigid_pose3d, i32)> {
    match interpolation::interpolate_at(path, i3, t, method, max_dt) {
        Ok(p) => Ok((rigid_pose3d::checked_from_core(&p.pose())?, 1)),
        Err(_) => Ok((rigid_pose3d::from_core(&Pose3D::identity()), 0)),
    }
}

/// MRPT `CPose3DInterpolator::interpolate(t, out, valid)` on the `n` poses
/// at `path`, sorted by strictly increasing `t` (MRPT's map): the stored
/// pose at a stored time; else `method` (`RIGID_INTERP_*`) on the two
/// neighbours of `t` (and the next ones out, for the 4-point methods), as
/// the pose of those `x y z yaw pitch roll`. `*out_valid` = 0 and `out` =
/// the identity (MRPT's zero `TPose3D`) where MRPT's `valid` is false:
/// before the first or after the last time, without the points the method
/// needs, or across a gap between them longer than `max_dt` (s; 0 or less:
/// no limit, MRPT's default). An interpolation search (a guess from the
/// first and last times, then galloping and bisection near it); the call
/// checks only the points it interpolates (finite, increasing; INVALID_ARGUMENT else), so
/// an unsorted path gives a wrong pose, never a crash; `rigid_pose3d_interpolate_n`
/// checks the whole path. Statuses: OK,
/// NULL_ARGUMENT, NON_FINITE, INVALID_ARGUMENT (method, path, n),
/// NOT_REPRESENTABLE.
///
/// \ingroup interpolation
#[must_use]
#[unsafe(no_mangle)]
pub unsafe extern "C" fn rigid_pose3d_interpolate(
    path: *const rigid_stamped_pose,
    n: usize,
    t: f64,
    method: i32,
    max_dt: f64,
    out: *mut rigid_pose3d,
    out_valid: *mut i32,
) -> rigid_status {
    guard(|| {
        required(out)?;
        required(out_valid)?;
        let method = method_of(method)?;
        finite(&[t, max_dt])?;
        let path = path_in(path, n)?;
        let i3 = interpolation::locate(&path, t);
        check_path(&path, interpolation::support(&path, i3, t, method))?;
        let (p, valid) = query(&path, i3, t, method, max_dt)?;
        output!({
            write(out, p);
            write(out_valid, valid);
        });
        Ok(())
    })
}

/// `rigid_pose3d_interpolate` at each of the `m` times `times`, into
/// `out[k]`, `out_valid[k]`, after one check of the whole path (finite,
/// strictly increasing) and of every time. The outputs must not overlap the
/// inputs. Statuses: OK, NULL_ARGUMENT, NON_FINITE, INVALID_ARGUMENT
/// (method, path, n, m, overlap), NOT_REPRESENTABLE.
///
/// \ingroup interpolation
#[must_use]
#[unsafe(no_mangle)]
pub unsafe extern "C" fn rigid_pose3d_interpolate_n(
    path: *const rigid_stamped_pose,
    n: usize,
    times: *const f64,
    m: usize,
    method: i32,
    max_dt: f64,
    out: *mut rigid_pose3d,
    out_valid: *mut i32,
) -> rigid_status {
    guard(|| {
        let method = method_of(method)?;
        finite(&[max_dt])?;
        let path = path_in(path, n)?;
        if m == 0 {
            return Ok(());
        }
        required(out)?;
        required(out_valid)?;
        if times.is_null() {
            return Err(RIGID_STATUS_NULL_ARGUMENT);
        }
        let outs_meet = array_overlap(out, m, out_valid, m)?;
        let ins_meet = [array_overlap(path.p, n, out, m)?, array_overlap(path.p, n, out_valid, m)?];
        let times_meet = [array_overlap(times, m, out, m)?, array_overlap(times, m, out_valid, m)?];
        if outs_meet || ins_meet.contains(&true) || times_meet.contains(&true) {
            return Err(RIGID_STATUS_INVALID_ARGUMENT);
        }
        let time = |k: usize| {
            // SAFETY: k < m doubles behind `times` (ffi contract 3).
            unsafe { times.add(k).read_unaligned() }
        };
        let bounded = check_path(&path, 0..n)?;
        for k in 0..m {
            finite(&[time(k)])?;
        }
        // Outputs are written only when every query succeeds: a first pass
        // unless the path is bounded (then every result is finite).
        if !bounded {
            for k in 0..m {
                let t = time(k);
                query(&path, interpolation::locate(&path, t), t, method, max_dt)?;
            }
        }
        for k in 0..m {
            let t = time(k);
            let (p, valid) = query(&path, interpolation::locate(&path, t), t, method, max_dt)?;
            // SAFETY: k < m elements behind each output, which overlap no input (checked) (ffi contract 1, 3).
            unsafe {
                write(out.add(k), p);
                write(out_valid.add(k), valid);
            }
        }
        Ok(())
    })
}
