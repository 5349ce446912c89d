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

use super::guard::{FfiResult, guard, kernel, required, write, write_matrix};
use super::status::rigid_status;
use super::status::rigid_status::*;
use super::types::{Element, read_pose3d, read_pose3d_quat, rigid_pose3d, rigid_pose3d_quat};
use crate::batch::{self, PointSink, PointSource};
use crate::simd;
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
#[repr(C)]
#[derive(Clone, Copy, Debug)]
pub struct rigid_points {
    pub x: *const f64,
    pub y: *const f64,
    pub z: *const f64,
    /// Distance in doubles between consecutive points.
    pub stride: usize,
}

/// A writable strided view of N points.
#[repr(C)]
#[derive(Clone, Copy, Debug)]
pub struct rigid_points_mut {
    pub x: *mut f64,
    pub y: *mut f64,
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
    /// Whether the two streams share (part of) an element.
    fn collides(&self, o: &Stream) -> bool {
        if self.end() <= o.addr || o.end() <= self.addr {
            return false;
        }
        if self.stride != o.stride || self.stride == 1 {
            return true;
        }
        let d = self.addr.abs_diff(o.addr);
        !d.is_multiple_of(8) || (d / 8).is_multiple_of(self.stride)
    }
}

fn streams<T>(x: *const T, y: *const T, z: *const T, stride: usize, n: usize) -> FfiResult<[Stream; 3]> {
    if x.is_null() || y.is_null() || z.is_null() {
        return Err(RIGID_STATUS_NULL_ARGUMENT);
    }
    if stride == 0 || stride.checked_mul(n).and_then(|v| v.checked_mul(8)).is_none() {
        return Err(RIGID_STATUS_INVALID_ARGUMENT);
    }
    Ok([x as usize, y as usize, z as usize].map(|addr| Stream { addr, stride, n }))
}

fn contiguous(p: *const f64, len: usize) -> FfiResult<Stream> {
    if p.is_null() {
        return Err(RIGID_STATUS_NULL_ARGUMENT);
    }
    len.checked_mul(8).ok_or(RIGID_STATUS_INVALID_ARGUMENT)?;
    Ok(Stream { addr: p as usize, stride: 1, n: len })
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
            n: per * n,
        })
    });
    for (k, e) in extras.iter().enumerate() {
        if let Some(e) = e {
            e.n.checked_mul(8).ok_or(RIGID_STATUS_INVALID_ARGUMENT)?;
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
    // SAFETY: each pointer read is NULL (rejected) or valid for reads (ffi contract 1).
    unsafe { Ok((super::guard::read(input)?, super::guard::read(output)?)) }
}

/// `out[k] = p ⊕ in[k]` for k < n (MRPT `composePoint` in a loop). Optional
/// contiguous per-point Jacobians: `out_df_dpoint` n×(3x3) and `out_df_dpose`
/// n×(3x6), row-major, as `rigid_pose3d_compose_point` (df_dpoint is R for every
/// point). Statuses: OK, NULL_ARGUMENT, NON_FINITE (pose), INVALID_ARGUMENT
/// (strides, overlap, `ypr_cached`).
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
    // SAFETY: the export's pointers are passed on unchanged, as the ffi contract (1-3) gives them.
    unsafe { pose_points(p, n, input, output, out_df_dpoint, out_df_dpose, false) }
}

/// `out[k] = in[k] ⊖ p` for k < n (MRPT `inverseComposePoint` in a loop), with
/// optional n×(3x3) and n×(3x6) Jacobians as `rigid_pose3d_inverse_compose_point`.
/// Statuses: as `rigid_pose3d_compose_points`.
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
    // SAFETY: the export's pointers are passed on unchanged, as the ffi contract (1-3) gives them.
    unsafe { pose_points(p, n, input, output, out_df_dpoint, out_df_dpose, true) }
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
    // SAFETY: each pointer read is NULL (rejected) or valid for reads (ffi contract 1).
    let (i, o) = unsafe { views(input, output)? };
    check(n, &i, &o, &[(out_df_dpoint, 9), (out_df_dpose, 3 * C)])?;
    // SAFETY: the output is not NULL (checked) and valid for writes (ffi contract 1); every input was read before (2).
    let mut write_jac = |k: usize, a: &Mat3, b: &SMatrix<f64, 3, C>| unsafe {
        if !out_df_dpoint.is_null() {
            write_matrix(out_df_dpoint.add(9 * k), a);
        }
        if !out_df_dpose.is_null() {
            write_matrix(out_df_dpose.add(3 * C * k), b);
        }
    };
    let want = !out_df_dpoint.is_null() || !out_df_dpose.is_null();
    op(&RawIn(i, n), &mut RawOut(o), want.then_some(&mut write_jac))
}

#[inline(always)]
unsafe fn pose_points(
    p: *const rigid_pose3d,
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
        // SAFETY: each pointer read is NULL (rejected) or valid for reads (ffi contract 1).
        let pose = unsafe { read_pose3d(p)? };
        if out_df_dpoint.is_null()
            && out_df_dpose.is_null()
            // SAFETY: the export's pointers are passed on unchanged, as the ffi contract (1-3) gives them.
            && let Some(points) = unsafe { packed_aos(n, input, output)? }
        {
            batch::pose3d_points_packed(&pose, inverse, points);
            return Ok(());
        }
        // SAFETY: the export's pointers are passed on unchanged, as the ffi contract (1-3) gives them.
        unsafe {
            points_op::<6>(n, input, output, out_df_dpoint, out_df_dpose, |src, dst, jac| {
                if inverse {
                    batch::pose3d_inverse_compose_points(&pose, src, dst, jac);
                } else {
                    batch::pose3d_compose_points(&pose, src, dst, jac);
                }
                Ok(())
            })
        }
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
    // SAFETY: each pointer read is NULL (rejected) or valid for reads (ffi contract 1).
    let (i, o) = unsafe { views(input, output)? };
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
    // SAFETY: the export's pointers are passed on unchanged, as the ffi contract (1-3) gives them.
    unsafe { quat_points(p, n, input, output, out_df_dpoint, out_df_dpose, false) }
}

/// `out[k] = in[k] ⊖ p` for the quaternion pose, k < n. Statuses: as
/// `rigid_pose3d_quat_compose_points`.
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
    // SAFETY: the export's pointers are passed on unchanged, as the ffi contract (1-3) gives them.
    unsafe { quat_points(p, n, input, output, out_df_dpoint, out_df_dpose, true) }
}

#[inline(always)]
unsafe fn quat_points(
    p: *const rigid_pose3d_quat,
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
        // SAFETY: each pointer read is NULL (rejected) or valid for reads (ffi contract 1).
        let pose = unsafe { read_pose3d_quat(p)? };
        if out_df_dpoint.is_null()
            && out_df_dpose.is_null()
            // SAFETY: the export's pointers are passed on unchanged, as the ffi contract (1-3) gives them.
            && let Some(points) = unsafe { packed_aos(n, input, output)? }
        {
            batch::pose3d_quat_points_packed(&pose, inverse, points);
            return Ok(());
        }
        // SAFETY: the export's pointers are passed on unchanged, as the ffi contract (1-3) gives them.
        unsafe {
            points_op::<7>(n, input, output, out_df_dpoint, out_df_dpose, |src, dst, jac| {
                if inverse {
                    batch::pose3d_quat_inverse_compose_points(&pose, src, dst, jac)
                } else {
                    batch::pose3d_quat_compose_points(&pose, src, dst, jac)
                }
                .ok_or(RIGID_STATUS_ZERO_QUATERNION)
            })
        }
    })
}

fn array_overlap<A, B>(a: *const A, na: usize, b: *const B, nb: usize) -> bool {
    let (a0, b0) = (a as usize, b as usize);
    let (a1, b1) = (a0 + na * size_of::<A>(), b0 + nb * size_of::<B>());
    a0 < b1 && b0 < a1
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
/// all 2n inputs by [`Element::is_valid`] without a branch per element, and only
/// if one fails do they go through the single calls' checked reads.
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
        if !std::ptr::eq(src, out) && array_overlap(src, n, out, n) {
            return Err(RIGID_STATUS_INVALID_ARGUMENT);
        }
    }
    if crate::simd::took(kernel) {
        return Ok(());
    }
    // SAFETY: k < n elements behind `p` (ffi contract 3), each read as a copy.
    let all_valid = |p: *const C| (0..n).fold(true, |ok, k| ok & unsafe { p.add(k).read_unaligned() }.is_valid());
    let valid = all_valid(a) & all_valid(b);
    if !valid {
        // A bad element (its status is returned) or one `read` adjusts (a
        // quaternion rescaled by a power of two).
        for k in 0..n {
            // SAFETY: k < n elements behind `a` and `b` (ffi contract 3).
            unsafe { (read(a.add(k))?, read(b.add(k))?) };
        }
    }
    // One call site of `op`, so that it inlines into the loop (out of line,
    // each element would reload what the previous call stored).
    for k in 0..n {
        // SAFETY: k < n elements behind `a` and `b` (ffi contract 3), each read once as a copy.
        let (x, y) = unsafe {
            if valid {
                (a.add(k).read_unaligned().to_core_valid(), b.add(k).read_unaligned().to_core_valid())
            } else {
                (read(a.add(k))?, read(b.add(k))?)
            }
        };
        // SAFETY: k < n elements behind `out` (ffi contract 3), written after every input was read (2).
        unsafe { write(out.add(k), op(&x, &y)?) };
    }
    Ok(())
}

/// `out[k] = a[k] ⊕ b[k]` for k < n (arrays of poses; `rigid_pose3d_compose_from`
/// per element). `out` may be exactly `a` or `b` (in place); any other overlap is
/// INVALID_ARGUMENT. On a bad pose (NON_FINITE, INVALID_ARGUMENT) nothing is
/// written. Statuses: OK, NULL_ARGUMENT, NON_FINITE, INVALID_ARGUMENT.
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
        // SAFETY: the export's pointers are passed on unchanged, as the ffi contract (1-3) gives them.
        unsafe { pairwise(pairs, read_pose3d, pose3d_op, kernel) }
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
    // SAFETY: the export's pointers are passed on unchanged, as the ffi contract (1-3) gives them.
    guard(|| unsafe { pairwise(Pairs { a, b, out, n }, read_pose3d, pose3d_op, || false) })
}

/// `out[k] = a[k] ⊕ b[k]` for quaternion poses, k < n
/// (`rigid_pose3d_quat_compose_from` per element). Aliasing and statuses as
/// `rigid_pose3d_compose_from_n`, plus ZERO_QUATERNION.
#[must_use]
#[unsafe(no_mangle)]
pub unsafe extern "C" fn rigid_pose3d_quat_compose_from_n(
    a: *const rigid_pose3d_quat,
    b: *const rigid_pose3d_quat,
    out: *mut rigid_pose3d_quat,
    n: usize,
) -> rigid_status {
    // SAFETY: each pointer read is NULL (rejected) or valid for reads (ffi contract 1).
    guard(|| unsafe { pairwise(Pairs { a, b, out, n }, read_pose3d_quat, quat_op, || false) })
}

fn quat_op(x: &Pose3DQuat, y: &Pose3DQuat) -> FfiResult<rigid_pose3d_quat> {
    Ok(rigid_pose3d_quat::from_core(&x.compose(y).ok_or(RIGID_STATUS_ZERO_QUATERNION)?))
}

/// `out[k] = e^ξₖ` for k < n, ξ an n×6 array (`rigid_se3_exp` per element; the
/// true exponential). `xi` and `out` must not overlap. On a non-finite ξ nothing
/// is written. Statuses: OK, NULL_ARGUMENT, NON_FINITE, INVALID_ARGUMENT.
#[must_use]
#[unsafe(no_mangle)]
pub unsafe extern "C" fn rigid_se3_exp_n(xi: *const f64, out: *mut rigid_pose3d, n: usize) -> rigid_status {
    guard(|| {
        if n == 0 {
            return Ok(());
        }
        required(out)?;
        contiguous(xi, n.checked_mul(6).ok_or(RIGID_STATUS_INVALID_ARGUMENT)?)?;
        if array_overlap(xi, 6 * n, out, n) {
            return Err(RIGID_STATUS_INVALID_ARGUMENT);
        }
        for k in 0..n {
            // SAFETY: each pointer read is NULL (rejected) or valid for reads (ffi contract 1).
            unsafe { super::guard::read_finite::<6>(xi.add(6 * k))? };
        }
        for k in 0..n {
            // SAFETY: each pointer read is NULL (rejected) or valid for reads (ffi contract 1).
            let v = crate::se3::Vec6::from(unsafe { super::guard::read_finite::<6>(xi.add(6 * k))? });
            // SAFETY: the output is not NULL (checked) and valid for writes (ffi contract 1); every input was read before (2).
            unsafe { write(out.add(k), rigid_pose3d::from_core(&crate::se3::exp(&v))) };
        }
        Ok(())
    })
}

/// `out[6k..6k+6] = log(p[k])` for k < n (`rigid_se3_log` per element; the true
/// logarithm). `p` and `out` must not overlap. Statuses: OK, NULL_ARGUMENT,
/// NON_FINITE, INVALID_ARGUMENT.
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
        if array_overlap(p, n, out, n.checked_mul(6).ok_or(RIGID_STATUS_INVALID_ARGUMENT)?) {
            return Err(RIGID_STATUS_INVALID_ARGUMENT);
        }
        for k in 0..n {
            // SAFETY: each pointer read is NULL (rejected) or valid for reads (ffi contract 1).
            unsafe { read_pose3d(p.add(k))? };
        }
        for k in 0..n {
            // SAFETY: each pointer read is NULL (rejected) or valid for reads (ffi contract 1).
            let v = crate::se3::log(&unsafe { read_pose3d(p.add(k))? });
            // SAFETY: the output is not NULL (checked) and valid for writes (ffi contract 1); every input was read before (2).
            unsafe { write(out.add(6 * k).cast::<[f64; 6]>(), [v[0], v[1], v[2], v[3], v[4], v[5]]) };
        }
        Ok(())
    })
}

/// Pinhole projections of n camera-frame points: `out_pixels` n×2, optional
/// `out_df_dpoint` n×(2x3) (`rigid_pinhole_project` per point). A point with z ≤ 0
/// gets NaN pixels (and NaN Jacobian) and is counted in `*out_n_behind` (may be
/// NULL); the call still returns OK. Statuses: OK, NULL_ARGUMENT, NON_FINITE
/// (camera), INVALID_ARGUMENT (strides, overlap).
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
            if !out_n_behind.is_null() {
                // SAFETY: the output is not NULL (checked) and valid for writes (ffi contract 1); every input was read before (2).
                unsafe { write(out_n_behind, 0) };
            }
            return Ok(());
        }
        required(out_pixels)?;
        // SAFETY: each pointer read is NULL (rejected) or valid for reads (ffi contract 1).
        let cam = unsafe { super::camera::camera_in(camera)? };
        // SAFETY: each pointer read is NULL (rejected) or valid for reads (ffi contract 1).
        let i = unsafe { super::guard::read(input)? };
        let ins = streams(i.x, i.y, i.z, i.stride, n)?;
        let px = contiguous(out_pixels, n.checked_mul(2).ok_or(RIGID_STATUS_INVALID_ARGUMENT)?)?;
        disjoint(&[px], &ins)?;
        if !out_df_dpoint.is_null() {
            let j = contiguous(out_df_dpoint, n.checked_mul(6).ok_or(RIGID_STATUS_INVALID_ARGUMENT)?)?;
            disjoint(&[j], &ins)?;
            disjoint(&[j], &[px])?;
        }
        let src = RawIn(i, n);
        let mut behind = 0usize;
        for k in 0..n {
            let p = src.get(k);
            let (pixel, jac) = match (cam.project(&p), cam.jacobian(&p)) {
                (Some(a), Some(b)) => ([a.x, a.y], b),
                _ => {
                    behind += 1;
                    ([f64::NAN; 2], crate::camera::Mat2x3::from_element(f64::NAN))
                }
            };
            // SAFETY: the export's pointers are passed on unchanged, as the ffi contract (1-3) gives them.
            unsafe {
                write(out_pixels.add(2 * k).cast::<[f64; 2]>(), pixel);
                if !out_df_dpoint.is_null() {
                    write_matrix(out_df_dpoint.add(6 * k), &jac);
                }
            }
        }
        if !out_n_behind.is_null() {
            // SAFETY: the output is not NULL (checked) and valid for writes (ffi contract 1); every input was read before (2).
            unsafe { write(out_n_behind, behind) };
        }
        Ok(())
    })
}
