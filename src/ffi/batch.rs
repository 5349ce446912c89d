//! Batch exports: one call for N points or poses, allocation-free, every result
//! bit-for-bit equal to the single call's (the same core function runs per
//! element; SIMD without reassociation or FMA).
//!
//! Points are read and written through strided views (`rigid_points`,
//! `rigid_points_mut`): coordinate i of point k is at `x[k·stride]`, … . AoS
//! `double[N][3]` is `{p, p+1, p+2, 3}`, PCL-style padded points `{p, p+1, p+2, 4}`,
//! SoA `{X, Y, Z, 1}`. Pointers need no alignment; packed AoS (stride 3 or 4,
//! in and out alike) on 8-byte-aligned memory without Jacobians runs as a loop
//! over slices, which the compiler vectorizes. Every other layout runs as a
//! strided loop. All call the single-point
//! function or compute what it computes. The padding double of stride-4
//! points is neither read nor written.
//!
//! Contract of every batch function:
//! - N = 0: returns OK and touches nothing (pointers may then be NULL).
//! - A stride of 0, or N·stride overflowing, is `INVALID_ARGUMENT`.
//! - The output coordinates must not share an element with each other, nor with
//!   the input, unless the output view is exactly the input view (in place).
//!   Jacobian and pixel arrays must not overlap any view. Else `INVALID_ARGUMENT`.
//! - The pose is checked as in the single calls; the N points are not scanned for
//!   NaN (a memory-bound batch would pay a second pass): a non-finite point gives
//!   non-finite results for that point only.

use super::guard::{
    FfiResult, array_bytes, finite, finite_out, guard, input, kernel, output, pass, required, write, write_matrix,
};
use super::status::rigid_status;
use super::status::rigid_status::*;
use super::types::{Element, read_pose3d, read_pose3d_quat, rigid_pose3d, rigid_pose3d_quat};
use crate::batch::{self, PointSink, PointSource};
use crate::camera::Vec2;
use crate::simd;
use crate::tolerance::nan_probe;
use crate::{Mat3, Pose3D, Pose3DQuat, Vec3};
use nalgebra::SMatrix;

/// A read-only strided view of N points: coordinate x of point k is
/// `x[k·stride]` (likewise y, z). AoS `double[N][3]` is `{p, p+1, p+2, 3}`,
/// PCL-style padded points `{p, p+1, p+2, 4}`, SoA `{X, Y, Z, 1}`; no alignment
/// needed. Contract of every batch function: N = 0 returns OK and touches
/// nothing (pointers may then be NULL); a stride of 0 or N·stride overflowing
/// is INVALID_ARGUMENT; output coordinates must not share an element with each
/// other nor with the input unless the output view is exactly the input view
/// (in place), and Jacobian or pixel arrays must not overlap any view, else
/// INVALID_ARGUMENT; the pose is checked as in the single calls, the points are
/// not scanned for NaN (a non-finite point gives non-finite results for that
/// point only). Results are bit-for-bit those of N single calls.
///
/// \ingroup batch
#[repr(C)]
#[derive(Clone, Copy, Debug)]
pub struct rigid_points {
    /// First x coordinate.
    pub x: *const f64,
    /// First y coordinate.
    pub y: *const f64,
    /// First z coordinate.
    pub z: *const f64,
    /// Distance in doubles between consecutive points.
    pub stride: usize,
}

/// A writable strided view of N points.
///
/// \ingroup batch
#[repr(C)]
#[derive(Clone, Copy, Debug)]
pub struct rigid_points_mut {
    /// First x coordinate.
    pub x: *mut f64,
    /// First y coordinate.
    pub y: *mut f64,
    /// First z coordinate.
    pub z: *mut f64,
    /// Distance in doubles between consecutive points.
    pub stride: usize,
}

/// A stream of n doubles at `ptr` with `stride`, as a byte range.
#[derive(Clone, Copy)]
struct Stream {
    addr: usize,
    stride: usize,
    n: usize,
}

impl Stream {
    fn end(&self) -> usize {
        self.addr + 8 * (self.stride * (self.n - 1) + 1)
    }
    /// Whether the two streams share (a byte of) an element: some i < n,
    /// j < m with |a + i·S − (b + j·T)| < 8 (S, T the byte strides), found
    /// exactly: i·S − j·T runs over the multiples of g = gcd(S, T), so at most
    /// 15/g + 1 ≤ 2 candidates c lie in the window, each a linear Diophantine
    /// equation whose solutions i = i₀ + k·T/g, j = j₀ + k·S/g are tested
    /// against the bounds.
    fn collides(&self, o: &Stream) -> bool {
        if self.end() <= o.addr || o.end() <= self.addr {
            return false;
        }
        let (s, t) = (8 * self.stride as i128, 8 * o.stride as i128);
        let delta = o.addr as i128 - self.addr as i128;
        let (g, x, _) = ext_gcd(s, t);
        let (tg, sg) = (t / g, s / g);
        let mut c = (delta - 7).div_euclid(g) * g;
        if c < delta - 7 {
            c += g;
        }
        while c <= delta + 7 {
            // i₀ ≡ x·c/g (mod T/g), the least such i ≥ 0; then j₀ from i₀·S − j₀·T = c.
            let i0 = (x.rem_euclid(tg) * (c / g).rem_euclid(tg)).rem_euclid(tg);
            let j0 = (i0 * s - c) / t;
            // k ≥ 0 keeps i ≥ 0; i < n and 0 ≤ j < m bound k.
            let k_max_i = (self.n as i128 - 1 - i0).div_euclid(tg);
            let k_min_j = (-j0 + sg - 1).div_euclid(sg);
            let k_max_j = (o.n as i128 - 1 - j0).div_euclid(sg);
            if k_min_j.max(0) <= k_max_i.min(k_max_j) {
                return true;
            }
            c += g;
        }
        false
    }
}

/// (g, x, y) with a·x + b·y = g = gcd(a, b), for a, b > 0.
fn ext_gcd(a: i128, b: i128) -> (i128, i128, i128) {
    if b == 0 {
        (a, 1, 0)
    } else {
        let (g, x, y) = ext_gcd(b, a % b);
        (g, y, x - (a / b) * y)
    }
}

fn streams<T>(x: *const T, y: *const T, z: *const T, stride: usize, n: usize) -> FfiResult<[Stream; 3]> {
    if x.is_null() || y.is_null() || z.is_null() {
        return Err(RIGID_STATUS_NULL_ARGUMENT);
    }
    if stride == 0 || !fits(stride.checked_mul(n)) {
        return Err(RIGID_STATUS_INVALID_ARGUMENT);
    }
    Ok([x as usize, y as usize, z as usize].map(|addr| Stream { addr, stride, n }))
}

fn contiguous(p: *const f64, len: usize) -> FfiResult<Stream> {
    if p.is_null() {
        return Err(RIGID_STATUS_NULL_ARGUMENT);
    }
    if !fits(Some(len)) {
        return Err(RIGID_STATUS_INVALID_ARGUMENT);
    }
    Ok(Stream { addr: p as usize, stride: 1, n: len })
}

/// Whether a count of doubles (`None`: its product overflowed) can be one
/// allocation: at most `isize::MAX` bytes.
fn fits(doubles: Option<usize>) -> bool {
    doubles.is_some_and(|d| d <= isize::MAX as usize / 8)
}

/// The doubles of `n` elements of `per` doubles, if they can be one allocation.
fn doubles_of(n: usize, per: usize) -> FfiResult<usize> {
    n.checked_mul(per).filter(|d| fits(Some(*d))).ok_or(RIGID_STATUS_INVALID_ARGUMENT)
}

fn disjoint(a: &[Stream], b: &[Stream]) -> FfiResult<()> {
    if a.iter().any(|s| b.iter().any(|t| s.collides(t))) { Err(RIGID_STATUS_INVALID_ARGUMENT) } else { Ok(()) }
}

/// Validates the views and optional contiguous outputs (pointer, doubles per
/// point) for N points.
fn check(n: usize, input: &rigid_points, output: &rigid_points_mut, extra: &[(*mut f64, usize)]) -> FfiResult<()> {
    let i = streams(input.x, input.y, input.z, input.stride, n)?;
    let o = streams(output.x as *const f64, output.y as *const f64, output.z as *const f64, output.stride, n)?;
    disjoint(&o[0..1], &o[1..3])?;
    disjoint(&o[1..2], &o[2..3])?;
    let in_place = std::ptr::eq(input.x, output.x)
        && std::ptr::eq(input.y, output.y)
        && std::ptr::eq(input.z, output.z)
        && input.stride == output.stride;
    if !in_place {
        disjoint(&o, &i)?;
    }
    let extras: [Option<Stream>; 2] = [0, 1].map(|k| {
        extra.get(k).filter(|e| !e.0.is_null()).map(|e| (e.0, e.1)).map(|(p, per)| Stream {
            addr: p as usize,
            stride: 1,
            n: per.wrapping_mul(n),
        })
    });
    for (k, e) in extras.iter().enumerate() {
        if let Some(e) = e {
            doubles_of(n, extra[k].1)?;
            disjoint(&[*e], &i)?;
            disjoint(&[*e], &o)?;
            if k == 1
                && let Some(e0) = &extras[0]
            {
                disjoint(&[*e], &[*e0])?;
            }
        }
    }
    Ok(())
}

/// The first n points of a validated input view.
struct RawIn(rigid_points, usize);
struct RawOut(rigid_points_mut);

impl PointSource for RawIn {
    fn len(&self) -> usize {
        self.1
    }
    #[inline(always)]
    fn get(&self, i: usize) -> Vec3 {
        let k = i * self.0.stride;
        // SAFETY: `check` validated the views for the n points iterated.
        unsafe {
            Vec3::new(
                self.0.x.add(k).read_unaligned(),
                self.0.y.add(k).read_unaligned(),
                self.0.z.add(k).read_unaligned(),
            )
        }
    }
}

impl PointSink for RawOut {
    #[inline(always)]
    fn set(&mut self, i: usize, p: &Vec3) {
        let k = i * self.0.stride;
        // SAFETY: as for RawIn; outputs are element-disjoint from each other.
        unsafe {
            self.0.x.add(k).write_unaligned(p.x);
            self.0.y.add(k).write_unaligned(p.y);
            self.0.z.add(k).write_unaligned(p.z);
        }
    }
}

unsafe fn views(
    input: *const rigid_points,
    output: *const rigid_points_mut,
) -> FfiResult<(rigid_points, rigid_points_mut)> {
    input!(Ok((super::guard::read(input)?, super::guard::read(output)?)))
}

/// `out[k] = p ⊕ in[k]` for k < n (MRPT `composePoint` in a loop). Optional
/// contiguous per-point Jacobians: `out_df_dpoint` n×(3x3) and `out_df_dpose`
/// n×(3x6), row-major, as `rigid_pose3d_compose_point` (df_dpoint is R for every
/// point). Statuses: OK, NULL_ARGUMENT, NON_FINITE (pose), NOT_A_ROTATION, INVALID_ARGUMENT
/// (strides, overlap, `ypr_cached`), NOT_REPRESENTABLE.
///
/// \ingroup batch
#[must_use]
#[unsafe(no_mangle)]
pub unsafe extern "C" fn rigid_pose3d_compose_points(
    p: *const rigid_pose3d,
    n: usize,
    input: *const rigid_points,
    output: *const rigid_points_mut,
    out_df_dpoint: *mut f64,
    out_df_dpose: *mut f64,
) -> rigid_status {
    pass!(pose_points(p, n, input, output, out_df_dpoint, out_df_dpose, false))
}

/// `out[k] = in[k] ⊖ p` for k < n (MRPT `inverseComposePoint` in a loop), with
/// optional n×(3x3) and n×(3x6) Jacobians as `rigid_pose3d_inverse_compose_point`.
/// Statuses: as `rigid_pose3d_compose_points`.
///
/// \ingroup batch
#[must_use]
#[unsafe(no_mangle)]
pub unsafe extern "C" fn rigid_pose3d_inverse_compose_points(
    p: *const rigid_pose3d,
    n: usize,
    input: *const rigid_points,
    output: *const rigid_points_mut,
    out_df_dpoint: *mut f64,
    out_df_dpose: *mut f64,
) -> rigid_status {
    pass!(pose_points(p, n, input, output, out_df_dpoint, out_df_dpose, true))
}

/// The per-point Jacobian writer of the batch point functions: df_dpoint (3x3)
/// and df_dpose (3xC) of point k into their contiguous arrays, each if not NULL.
type JacobianSink<'a, const C: usize> = &'a mut dyn FnMut(usize, &Mat3, &SMatrix<f64, 3, C>);

/// The body shared by the four batch point functions: validate, then run `op`
/// over the views with the Jacobian sink when a Jacobian is requested.
#[inline(always)]
unsafe fn points_op<const C: usize>(
    n: usize,
    input: *const rigid_points,
    output: *const rigid_points_mut,
    out_df_dpoint: *mut f64,
    out_df_dpose: *mut f64,
    op: impl FnOnce(&RawIn, &mut RawOut, Option<JacobianSink<'_, C>>) -> FfiResult<()>,
) -> FfiResult<()> {
    let (i, o) = input!(views(input, output)?);
    check(n, &i, &o, &[(out_df_dpoint, 9), (out_df_dpose, 3 * C)])?;
    let mut write_jac = |k: usize, a: &Mat3, b: &SMatrix<f64, 3, C>| {
        output!({
            if !out_df_dpoint.is_null() {
                write_matrix(out_df_dpoint.add(9 * k), a);
            }
            if !out_df_dpose.is_null() {
                write_matrix(out_df_dpose.add(3 * C * k), b);
            }
        })
    };
    let want = !out_df_dpoint.is_null() || !out_df_dpose.is_null();
    op(&RawIn(i, n), &mut RawOut(o), want.then_some(&mut write_jac))
}

/// The pre-pass of a point batch whose pose is not plain
/// ([`Element::is_plain`]): the batch runs into this sink, which notes a point
/// below 1e150 in magnitude whose result or requested Jacobian is not finite,
/// so that the call returns NOT_REPRESENTABLE before writing anything. (With a
/// plain pose such points cannot overflow; the others are not scanned.)
struct OverflowCheck<'a> {
    src: &'a RawIn,
    bad: &'a std::cell::Cell<bool>,
}

fn point_is_plain(p: &Vec3) -> bool {
    p.iter().all(|v| v.abs() < 1e150)
}

impl PointSink for OverflowCheck<'_> {
    fn set(&mut self, i: usize, p: &Vec3) {
        if point_is_plain(&self.src.get(i)) && finite(p.as_slice()).is_err() {
            self.bad.set(true);
        }
    }
}

/// Runs `op` over the validated views into an [`OverflowCheck`] (and its
/// Jacobian check, if Jacobians are requested); NOT_REPRESENTABLE if it noted one.
unsafe fn overflow_prepass<const C: usize>(
    n: usize,
    input: *const rigid_points,
    output: *const rigid_points_mut,
    extra: [(*mut f64, usize); 2],
    op: impl FnOnce(&RawIn, &mut OverflowCheck, Option<JacobianSink<'_, C>>) -> FfiResult<()>,
) -> FfiResult<()> {
    let (i, o) = input!(views(input, output)?);
    check(n, &i, &o, &extra)?;
    let (src, bad) = (RawIn(i, n), std::cell::Cell::new(false));
    let mut jac = |k: usize, a: &Mat3, b: &SMatrix<f64, 3, C>| {
        if point_is_plain(&src.get(k)) && (finite(a.as_slice()).is_err() || finite(b.as_slice()).is_err()) {
            bad.set(true);
        }
    };
    let want = extra.iter().any(|e| !e.0.is_null());
    op(&src, &mut OverflowCheck { src: &src, bad: &bad }, want.then_some(&mut jac))?;
    if bad.get() { Err(RIGID_STATUS_NOT_REPRESENTABLE) } else { Ok(()) }
}

/// What the point batches need of a pose record: its checked pose, the map
/// of points (or its inverse) with C columns of ∂f/∂pose (6 for
/// `rigid_pose3d`'s se(3) increment, 7 for `rigid_pose3d_quat`'s), and the
/// packed loop.
trait PointMap<const C: usize>: Element {
    fn checked(&self) -> FfiResult<Self::Core>;
    fn map(
        pose: &Self::Core,
        inverse: bool,
        src: &impl PointSource,
        dst: &mut impl PointSink,
        jac: Option<JacobianSink<'_, C>>,
    ) -> FfiResult<()>;
    fn packed(pose: &Self::Core, inverse: bool, points: batch::PackedAos<'_>);
}

impl PointMap<6> for rigid_pose3d {
    #[inline(always)]
    fn checked(&self) -> FfiResult<Pose3D> {
        self.to_core()
    }
    #[inline(always)]
    fn map(
        pose: &Pose3D,
        inverse: bool,
        src: &impl PointSource,
        dst: &mut impl PointSink,
        jac: Option<JacobianSink<'_, 6>>,
    ) -> FfiResult<()> {
        if inverse {
            batch::pose3d_inverse_compose_points(pose, src, dst, jac);
        } else {
            batch::pose3d_compose_points(pose, src, dst, jac);
        }
        Ok(())
    }
    #[inline(always)]
    fn packed(pose: &Pose3D, inverse: bool, points: batch::PackedAos<'_>) {
        batch::pose3d_points_packed(pose, inverse, points);
    }
}

impl PointMap<7> for rigid_pose3d_quat {
    #[inline(always)]
    fn checked(&self) -> FfiResult<Pose3DQuat> {
        self.to_core()
    }
    #[inline(always)]
    fn map(
        pose: &Pose3DQuat,
        inverse: bool,
        src: &impl PointSource,
        dst: &mut impl PointSink,
        jac: Option<JacobianSink<'_, 7>>,
    ) -> FfiResult<()> {
        if inverse {
            batch::pose3d_quat_inverse_compose_points(pose, src, dst, jac)
        } else {
            batch::pose3d_quat_compose_points(pose, src, dst, jac)
        }
        .ok_or(RIGID_STATUS_ZERO_QUATERNION)
    }
    #[inline(always)]
    fn packed(pose: &Pose3DQuat, inverse: bool, points: batch::PackedAos<'_>) {
        batch::pose3d_quat_points_packed(pose, inverse, points);
    }
}

/// The body of the four point-batch exports of both pose records: a pose
/// that is not plain first runs the overflow pre-pass; packed AoS points
/// without Jacobians take the packed loop; any other layout the strided one.
#[inline(always)]
unsafe fn pose_points<const C: usize, P: PointMap<C>>(
    p: *const P,
    n: usize,
    input: *const rigid_points,
    output: *const rigid_points_mut,
    out_df_dpoint: *mut f64,
    out_df_dpose: *mut f64,
    inverse: bool,
) -> rigid_status {
    guard(|| {
        if n == 0 {
            return Ok(());
        }
        let record = input!(super::guard::read(p)?);
        let pose = record.checked()?;
        if !record.is_plain() {
            let extra = [(out_df_dpoint, 9), (out_df_dpose, 3 * C)];
            pass!(overflow_prepass::<C>(n, input, output, extra, |src, dst, jac| P::map(
                &pose, inverse, src, dst, jac
            ))?);
        }
        if out_df_dpoint.is_null()
            && out_df_dpose.is_null()
            && let Some(points) = pass!(packed_aos(n, input, output)?)
        {
            P::packed(&pose, inverse, points);
            return Ok(());
        }
        pass!(points_op::<C>(n, input, output, out_df_dpoint, out_df_dpose, |src, dst, jac| P::map(
            &pose, inverse, src, dst, jac
        )))
    })
}

/// Both views as slices when they are packed AoS (`{p, p+1, p+2, S}`, S = 3
/// or 4 on both sides, on 8-byte-aligned memory), in place or disjoint as
/// `check` validated; `None` for any other layout.
unsafe fn packed_aos<'a>(
    n: usize,
    input: *const rigid_points,
    output: *const rigid_points_mut,
) -> FfiResult<Option<batch::PackedAos<'a>>> {
    let (i, o) = input!(views(input, output)?);
    let packed = |x: *const f64, y: *const f64, z: *const f64| {
        y == x.wrapping_add(1) && z == x.wrapping_add(2) && x.is_aligned()
    };
    let stride = i.stride;
    // Another layout goes to the strided loop, which runs `check` itself.
    if !((stride == 3 || stride == 4) && o.stride == stride && packed(i.x, i.y, i.z) && packed(o.x, o.y, o.z))
        || n > isize::MAX as usize / 32
    {
        return Ok(None);
    }
    check(n, &i, &o, &[])?;
    let len = stride * (n - 1) + 3;
    // SAFETY: `check` validated the `len` doubles from each view's x and that the
    // output is disjoint from the input unless it is exactly the input; both aligned.
    let input = (!std::ptr::eq(i.x, o.x)).then(|| unsafe { std::slice::from_raw_parts(i.x, len) });
    // SAFETY: `check` validated the `len` doubles from each view's x (ffi contract 1, 3).
    let out = unsafe { std::slice::from_raw_parts_mut(o.x, len) };
    Ok(Some(if stride == 3 {
        batch::PackedAos::Stride3(batch::Packed { input, out })
    } else {
        batch::PackedAos::Stride4(batch::Packed { input, out })
    }))
}

/// `out[k] = p ⊕ in[k]` for the quaternion pose, k < n (MRPT
/// `CPose3DQuat::composePoint` in a loop), optional n×(3x3) and n×(3x7)
/// Jacobians. Statuses: OK, NULL_ARGUMENT, NON_FINITE (pose), ZERO_QUATERNION,
/// INVALID_ARGUMENT.
///
/// \ingroup batch
#[must_use]
#[unsafe(no_mangle)]
pub unsafe extern "C" fn rigid_pose3d_quat_compose_points(
    p: *const rigid_pose3d_quat,
    n: usize,
    input: *const rigid_points,
    output: *const rigid_points_mut,
    out_df_dpoint: *mut f64,
    out_df_dpose: *mut f64,
) -> rigid_status {
    pass!(pose_points(p, n, input, output, out_df_dpoint, out_df_dpose, false))
}

/// `out[k] = in[k] ⊖ p` for the quaternion pose, k < n. Statuses: OK, NULL_ARGUMENT,
/// NON_FINITE, ZERO_QUATERNION, INVALID_ARGUMENT, NOT_REPRESENTABLE.
///
/// \ingroup batch
#[must_use]
#[unsafe(no_mangle)]
pub unsafe extern "C" fn rigid_pose3d_quat_inverse_compose_points(
    p: *const rigid_pose3d_quat,
    n: usize,
    input: *const rigid_points,
    output: *const rigid_points_mut,
    out_df_dpoint: *mut f64,
    out_df_dpose: *mut f64,
) -> rigid_status {
    pass!(pose_points(p, n, input, output, out_df_dpoint, out_df_dpose, true))
}

/// Whether the arrays `a[0..na]` and `b[0..nb]` overlap; INVALID_ARGUMENT
/// for a count whose byte size could not be one allocation (it overflows).
pub(crate) fn array_overlap<A, B>(a: *const A, na: usize, b: *const B, nb: usize) -> FfiResult<bool> {
    let (a0, b0) = (a as usize, b as usize);
    let (a1, b1) = (a0 + array_bytes::<A>(na)?, b0 + array_bytes::<B>(nb)?);
    Ok(a0 < b1 && b0 < a1)
}

/// The arrays of a pairwise batch: `out[k] = op(a[k], b[k])` for k < n.
#[derive(Clone, Copy)]
struct Pairs<C> {
    a: *const C,
    b: *const C,
    out: *mut C,
    n: usize,
}

/// The body of the pairwise compositions: `out[k] = op(a[k], b[k])`, every input
/// validated before anything is written; `out` may be exactly `a` or `b`. After
/// the argument checks, `kernel` (which validates and computes all pairs, or
/// takes nothing) where [`crate::simd::took`] runs it; else a first pass tests
/// all 2n inputs by [`Element::is_plain`] without a branch per element, and only
/// if one fails do they go through the single calls' checked reads, and their
/// results through a check before the pass that writes.
#[inline(always)]
unsafe fn pairwise<C: Element>(
    pairs: Pairs<C>,
    read: unsafe fn(*const C) -> FfiResult<C::Core>,
    op: impl Fn(&C::Core, &C::Core) -> FfiResult<C>,
    kernel: impl FnOnce() -> bool,
) -> FfiResult<()> {
    let Pairs { a, b, out, n } = pairs;
    if n == 0 {
        return Ok(());
    }
    required(out)?;
    if a.is_null() || b.is_null() {
        return Err(RIGID_STATUS_NULL_ARGUMENT);
    }
    for src in [a, b] {
        if array_overlap(src, n, out, n)? && !std::ptr::eq(src, out) {
            return Err(RIGID_STATUS_INVALID_ARGUMENT);
        }
    }
    if crate::simd::took(kernel) {
        return Ok(());
    }
    // SAFETY: k < n elements behind `p` (ffi contract 3), each read as a copy.
    let all_plain = |p: *const C| (0..n).fold(true, |ok, k| ok & unsafe { p.add(k).read_unaligned() }.is_plain());
    let valid = all_plain(a) & all_plain(b);
    // A bad element (its status is returned), one `read` adjusts (a quaternion
    // rescaled by a power of two) or one whose result may overflow: then a
    // first pass computes and checks every result before the pass that
    // writes. One call site of `op` for both passes, so that it inlines into
    // the loop (out of line, each element would reload what the previous
    // call stored).
    for write_pass in [valid, true] {
        for k in 0..n {
            // SAFETY: k < n elements behind `a` and `b` (ffi contract 3), each read as a copy.
            let (x, y) = unsafe {
                if valid {
                    (a.add(k).read_unaligned().to_core_valid(), b.add(k).read_unaligned().to_core_valid())
                } else {
                    (read(a.add(k))?, read(b.add(k))?)
                }
            };
            let r = op(&x, &y)?;
            if write_pass {
                // SAFETY: k < n elements behind `out` (ffi contract 3), written after every input was read (2).
                unsafe { write(out.add(k), r) };
            } else if !r.is_valid() {
                return Err(RIGID_STATUS_NOT_REPRESENTABLE);
            }
        }
        if valid {
            break;
        }
    }
    Ok(())
}

/// `out[k] = a[k] ⊕ b[k]` for k < n (arrays of poses; `rigid_pose3d_compose_from`
/// per element). `out` may be exactly `a` or `b` (in place); any other overlap is
/// INVALID_ARGUMENT. Every pair is checked before anything is written.
/// Statuses: OK, NULL_ARGUMENT, NON_FINITE, NOT_A_ROTATION, INVALID_ARGUMENT,
/// NOT_REPRESENTABLE.
///
/// \ingroup batch
#[must_use]
#[unsafe(no_mangle)]
pub unsafe extern "C" fn rigid_pose3d_compose_from_n(
    a: *const rigid_pose3d,
    b: *const rigid_pose3d,
    out: *mut rigid_pose3d,
    n: usize,
) -> rigid_status {
    let pairs = Pairs { a, b, out, n };
    guard(|| {
        // SAFETY: `simd::took` runs the kernel only where the CPU has AVX2, after
        // `pairwise` checked the arrays; n records behind each (ffi contract 3).
        let kernel = kernel!(unsafe { simd::pose3d_compose_n(a.cast(), b.cast(), out.cast(), n) });
        pass!(pairwise(pairs, read_pose3d, pose3d_op, kernel))
    })
}

fn pose3d_op(x: &Pose3D, y: &Pose3D) -> FfiResult<rigid_pose3d> {
    Ok(rigid_pose3d::from_core(&x.compose(y)))
}

/// [`rigid_pose3d_compose_from_n`] without the SIMD kernel: what other CPUs run.
#[doc(hidden)]
pub unsafe fn compose_from_n_portable(
    a: *const rigid_pose3d,
    b: *const rigid_pose3d,
    out: *mut rigid_pose3d,
    n: usize,
) -> rigid_status {
    guard(|| pass!(pairwise(Pairs { a, b, out, n }, read_pose3d, pose3d_op, || false)))
}

/// `out[k] = a[k] ⊕ b[k]` for quaternion poses, k < n
/// (`rigid_pose3d_quat_compose_from` per element). Aliasing as
/// `rigid_pose3d_compose_from_n`. Statuses: OK, NULL_ARGUMENT, NON_FINITE, ZERO_QUATERNION,
/// INVALID_ARGUMENT, NOT_REPRESENTABLE.
///
/// \ingroup batch
#[must_use]
#[unsafe(no_mangle)]
pub unsafe extern "C" fn rigid_pose3d_quat_compose_from_n(
    a: *const rigid_pose3d_quat,
    b: *const rigid_pose3d_quat,
    out: *mut rigid_pose3d_quat,
    n: usize,
) -> rigid_status {
    guard(|| input!(pairwise(Pairs { a, b, out, n }, read_pose3d_quat, quat_op, || false)))
}

fn quat_op(x: &Pose3DQuat, y: &Pose3DQuat) -> FfiResult<rigid_pose3d_quat> {
    Ok(rigid_pose3d_quat::from_core(&x.compose(y).ok_or(RIGID_STATUS_ZERO_QUATERNION)?))
}

/// `out[k] = e^ξₖ` for k < n, ξ an n×6 array (`rigid_se3_exp` per element; the
/// true exponential). `xi` and `out` must not overlap. Every ξ is checked
/// before anything is written. Statuses: OK, NULL_ARGUMENT, NON_FINITE,
/// INVALID_ARGUMENT (overlap, n, ‖ω‖ > 1e150), NOT_REPRESENTABLE.
///
/// \ingroup batch
#[must_use]
#[unsafe(no_mangle)]
pub unsafe extern "C" fn rigid_se3_exp_n(xi: *const f64, out: *mut rigid_pose3d, n: usize) -> rigid_status {
    guard(|| {
        if n == 0 {
            return Ok(());
        }
        required(out)?;
        contiguous(xi, doubles_of(n, 6)?)?;
        if array_overlap(xi, 6 * n, out, n)? {
            return Err(RIGID_STATUS_INVALID_ARGUMENT);
        }
        for k in 0..n {
            // SAFETY: k < n vectors behind `xi` (ffi contract 3).
            let v = unsafe { xi.add(6 * k).cast::<[f64; 6]>().read_unaligned() };
            // A plain ξ is finite, ‖ω‖ is in range and e^ξ finite.
            if !exp_is_plain(&v) {
                exp_input_checked(&v)?;
            }
        }
        for k in 0..n {
            let v = crate::se3::Vec6::from(input!(super::guard::read_finite::<6>(xi.add(6 * k))?));
            output!(write(out.add(k), rigid_pose3d::from_core(&crate::se3::exp(&v))));
        }
        Ok(())
    })
}

/// A ξ that failed [`exp_is_plain`]: NON_FINITE, INVALID_ARGUMENT for ‖ω‖
/// beyond the bound, NOT_REPRESENTABLE where e^ξ leaves the double range. Out
/// of line, so that the batch's loop keeps one inlined `se3::exp`.
#[cold]
#[inline(never)]
fn exp_input_checked(v: &[f64; 6]) -> FfiResult<()> {
    finite(v)?;
    super::guard::rotation_vector(&v[3..])?;
    if rigid_pose3d::from_core(&crate::se3::exp(&crate::se3::Vec6::from(*v))).is_valid() {
        Ok(())
    } else {
        Err(RIGID_STATUS_NOT_REPRESENTABLE)
    }
}

/// The first pass of `rigid_se3_log_n`: every pose valid, and its log finite
/// (computed only for a pose that is not plain). Out of line, so that the
/// second pass inlines `se3::log` as a loop of its own would.
///
/// # Safety
/// n records behind `p`.
#[inline(never)]
unsafe fn log_inputs(p: *const rigid_pose3d, n: usize) -> FfiResult<()> {
    for k in 0..n {
        // SAFETY: k < n records behind `p` (this function's contract), read once as a copy.
        let record = unsafe { p.add(k).read_unaligned() };
        let pose = record.to_core()?;
        if !record.is_plain() {
            log_finite(&pose)?;
        }
    }
    Ok(())
}

/// log(p) of a pose that is not plain finite, else NOT_REPRESENTABLE. Out of
/// line, as [`exp_input_checked`].
#[cold]
#[inline(never)]
fn log_finite(pose: &crate::Pose3D) -> FfiResult<()> {
    finite_out(crate::se3::log(pose).as_slice())
}

/// Whether e^ξ is finite without computing it: |tᵢ| < 2⁵⁰⁰ and |ωᵢ| < 2²⁵⁰
/// keep ω×(ω×t) in range (the probe of `v·2^(1024 − bound)` is NaN beyond).
fn exp_is_plain(v: &[f64; 6]) -> bool {
    let (kt, kw) = (crate::scale::pow2(524), crate::scale::pow2(774));
    let d = |i: usize, k: f64| nan_probe(v[i] * k);
    ((d(0, kt) + d(1, kt)) + (d(2, kt) + d(3, kw))) + (d(4, kw) + d(5, kw)) == 0.0
}

/// `out[6k..6k+6] = log(p[k])` for k < n (`rigid_se3_log` per element; the true
/// logarithm). `p` and `out` must not overlap. Every pose is checked before
/// anything is written. Statuses: OK, NULL_ARGUMENT, NON_FINITE, NOT_A_ROTATION,
/// INVALID_ARGUMENT (overlap, n, `ypr_cached`), NOT_REPRESENTABLE.
///
/// \ingroup batch
#[must_use]
#[unsafe(no_mangle)]
pub unsafe extern "C" fn rigid_se3_log_n(p: *const rigid_pose3d, out: *mut f64, n: usize) -> rigid_status {
    guard(|| {
        if n == 0 {
            return Ok(());
        }
        required(out)?;
        if p.is_null() {
            return Err(RIGID_STATUS_NULL_ARGUMENT);
        }
        if array_overlap(p, n, out, doubles_of(n, 6)?)? {
            return Err(RIGID_STATUS_INVALID_ARGUMENT);
        }
        // One branch for the common case, every record plain (valid, with a
        // finite log); else the checks record by record before any write.
        // SAFETY: k < n records behind `p` (ffi contract 3), each read as a copy.
        let plain = (0..n).fold(true, |ok, k| ok & unsafe { p.add(k).read_unaligned() }.is_plain());
        if !plain {
            // SAFETY: n records behind `p` (ffi contract 3).
            unsafe { log_inputs(p, n)? };
        }
        for k in 0..n {
            // SAFETY: k < n records behind `p` (ffi contract 3), each read as a copy; all were checked.
            let record = unsafe { p.add(k).read_unaligned() };
            let v = crate::se3::log(&if plain { record.to_core_valid() } else { record.to_core()? });
            output!(write(out.add(6 * k).cast::<[f64; 6]>(), [v[0], v[1], v[2], v[3], v[4], v[5]]));
        }
        Ok(())
    })
}

/// Pinhole projections of n camera-frame points: `out_pixels` n×2, optional
/// `out_df_dpoint` n×(2x3) (`rigid_pinhole_project` per point). A point with
/// z ≤ 0 is counted in `*out_n_behind` (may be NULL) and its pixels and
/// Jacobian are not written (they keep what the caller put there, NaN say, to
/// mark it); the call still returns OK. As every point batch, a point that is
/// not finite or of 1e150 or more in magnitude passes through: its pixels and
/// Jacobian as computed (NaN for a NaN point, which is not counted behind).
/// The other points are checked before anything is written: one whose
/// projection (or requested Jacobian) overflows is NOT_REPRESENTABLE.
/// `out_n_behind` must not overlap the views or the arrays. n = 0 touches
/// nothing. Statuses: OK, NULL_ARGUMENT, NON_FINITE (camera),
/// INVALID_ARGUMENT (strides, overlap), NOT_REPRESENTABLE.
///
/// \ingroup batch
#[must_use]
#[unsafe(no_mangle)]
pub unsafe extern "C" fn rigid_pinhole_project_n(
    camera: *const super::camera::rigid_pinhole,
    n: usize,
    input: *const rigid_points,
    out_pixels: *mut f64,
    out_df_dpoint: *mut f64,
    out_n_behind: *mut usize,
) -> rigid_status {
    guard(|| {
        if n == 0 {
            return Ok(());
        }
        required(out_pixels)?;
        let cam = input!(super::camera::camera_in(camera)?);
        let i = input!(super::guard::read(input)?);
        let ins = streams(i.x, i.y, i.z, i.stride, n)?;
        let px = contiguous(out_pixels, doubles_of(n, 2)?)?;
        let mut jac_stream = None;
        disjoint(&[px], &ins)?;
        if !out_df_dpoint.is_null() {
            let j = contiguous(out_df_dpoint, doubles_of(n, 6)?)?;
            disjoint(&[j], &ins)?;
            disjoint(&[j], &[px])?;
            jac_stream = Some(j);
        }
        if !out_n_behind.is_null() {
            let c = Stream { addr: out_n_behind as usize, stride: 1, n: 1 };
            disjoint(&[c], &ins)?;
            disjoint(&[c], &[px])?;
            if let Some(j) = jac_stream {
                disjoint(&[c], &[j])?;
            }
        }
        let src = RawIn(i, n);
        let want_jacobian = !out_df_dpoint.is_null();
        // The projection of point k, None behind the camera; the first pass
        // checks them all, the second writes.
        let project = |k: usize| -> FfiResult<Option<(Vec2, crate::camera::Mat2x3)>> {
            let p = src.get(k);
            if !point_is_plain(&p) {
                // Passed through: as computed, behind only for z ≤ 0.
                if p.z <= 0.0 {
                    return Ok(None);
                }
                return Ok(Some((cam.project_any(&p), cam.jacobian_any(&p))));
            }
            let Some(pixel) = cam.project(&p) else { return Ok(None) };
            let jac = cam.jacobian(&p).unwrap_or_default();
            finite_out(pixel.as_slice())?;
            if want_jacobian {
                finite_out(jac.as_slice())?;
            }
            Ok(Some((pixel, jac)))
        };
        for k in 0..n {
            project(k)?;
        }
        let mut behind = 0usize;
        for k in 0..n {
            let Some((pixel, jac)) = project(k)? else {
                behind += 1;
                continue;
            };
            pass!({
                write(out_pixels.add(2 * k).cast::<[f64; 2]>(), [pixel.x, pixel.y]);
                if want_jacobian {
                    write_matrix(out_df_dpoint.add(6 * k), &jac);
                }
            })
        }
        if !out_n_behind.is_null() {
            output!(write(out_n_behind, behind));
        }
        Ok(())
    })
}

#[cfg(test)]
mod tests {
    use super::Stream;

    /// The exact overlap test against brute force over every pair of
    /// elements, for small streams at every byte offset and stride.
    #[test]
    fn collides_is_exact() {
        let shares = |a: &Stream, b: &Stream| {
            (0..a.n).any(|i| (0..b.n).any(|j| (a.addr + 8 * i * a.stride).abs_diff(b.addr + 8 * j * b.stride) < 8))
        };
        let mut checked = 0;
        for sa in 1..7 {
            for sb in 1..7 {
                for na in 1..5 {
                    for nb in 1..5 {
                        for off in 0..160 {
                            let a = Stream { addr: 4096, stride: sa, n: na };
                            let b = Stream { addr: 4096 - 80 + off, stride: sb, n: nb };
                            assert_eq!(a.collides(&b), shares(&a, &b), "{sa} {sb} {na} {nb} {off}");
                            assert_eq!(b.collides(&a), shares(&a, &b));
                            checked += 1;
                        }
                    }
                }
            }
        }
        assert_eq!(checked, 36 * 16 * 160);
    }
}
