//! The panic boundary and the pointer helpers every export uses.

use super::status::rigid_status;
use super::status::rigid_status::*;
use crate::tolerance::{ROTATION_VECTOR_NORM_MAX, SINGULAR_BAND, nan_probe};
use nalgebra::SMatrix;
use std::panic::{AssertUnwindSafe, catch_unwind};

pub(crate) type FfiResult<T> = Result<T, rigid_status>;

/// Runs an export's body; a panic becomes `RIGID_STATUS_PANIC` instead of
/// unwinding into C.
#[inline(always)]
pub(crate) fn guard(body: impl FnOnce() -> FfiResult<()>) -> rigid_status {
    match catch_unwind(AssertUnwindSafe(body)) {
        Ok(Ok(())) => RIGID_STATUS_OK,
        Ok(Err(s)) => s,
        Err(_) => RIGID_STATUS_PANIC,
    }
}

/// An export with a SIMD kernel: `kernel`, inside the panic guard, where
/// [`crate::simd::took`] runs it and it takes the call; else `portable` (the
/// guarded portable export), which decides every other case. The portable
/// path stays out of the kernel's frame.
#[inline(always)]
pub(crate) fn with_kernel(kernel: impl FnOnce() -> bool, portable: impl FnOnce() -> rigid_status) -> rigid_status {
    match catch_unwind(AssertUnwindSafe(|| crate::simd::took(kernel))) {
        Ok(true) => RIGID_STATUS_OK,
        Ok(false) => portable(),
        Err(_) => RIGID_STATUS_PANIC,
    }
}

// The three kinds of raw-pointer access an export makes, each argued once
// here: an export's body names the kind (`input!`, `output!`, `pass!`) and
// holds no `unsafe` of its own. Every other `unsafe` block of `src/ffi`
// carries its own argument (the handle, the iteration records, `addr_of!`
// reads, the kernels).

/// Reads through an export's input pointers with the checked readers of
/// this module and `types` (`read`, `read_finite`, `read_pose3d`, …), which
/// reject NULL before any access.
macro_rules! input {
    ($e:expr) => {{
        // SAFETY: each pointer read is NULL (rejected) or valid for reads (ffi contract 1).
        unsafe { $e }
    }};
}
pub(crate) use input;

/// Writes an export's output after it was checked not NULL and every input
/// was read, so that aliasing cannot change a result.
macro_rules! output {
    ($e:expr) => {{
        // SAFETY: the output is not NULL (checked) and valid for writes (ffi contract 1); every input was read before (2).
        unsafe { $e }
    }};
}
pub(crate) use output;

/// Hands an export's pointers, unchanged, to a helper whose `# Safety` is
/// the ffi contract itself (the shared body of several exports).
macro_rules! pass {
    ($e:expr) => {{
        // SAFETY: the export's pointers are passed on unchanged, as the ffi contract (1-3) gives them.
        unsafe { $e }
    }};
}
pub(crate) use pass;

/// A kernel call for [`with_kernel`]: the call on x86-64, not taken elsewhere.
macro_rules! kernel {
    ($call:expr) => {{
        #[cfg(target_arch = "x86_64")]
        let k = || $call;
        #[cfg(not(target_arch = "x86_64"))]
        let k = || false;
        k
    }};
}
pub(crate) use kernel;

/// Copies `*p` (any alignment), so later writes through aliasing outputs cannot
/// change an input.
#[inline(always)]
pub(crate) unsafe fn read<T: Copy>(p: *const T) -> FfiResult<T> {
    if p.is_null() {
        return Err(RIGID_STATUS_NULL_ARGUMENT);
    }
    // SAFETY: `p` is not NULL (checked above) and is valid for reads of the value (ffi contract 1).
    Ok(unsafe { p.read_unaligned() })
}

/// Copies `N` doubles from `p` and checks they are finite.
#[inline(always)]
pub(crate) unsafe fn read_finite<const N: usize>(p: *const f64) -> FfiResult<[f64; N]> {
    // SAFETY: each pointer read is NULL (rejected) or valid for reads (ffi contract 1).
    let a = unsafe { read(p.cast::<[f64; N]>())? };
    finite(&a)?;
    Ok(a)
}

/// All of `values` finite, with one branch on [`nan_probe`]: short slices
/// (the inputs: 3 to 15 values) sum it pairwise; long ones (outputs up to 144
/// values) OR its bits, which the compiler vectorizes where a serial sum or an
/// exponent test per value does not.
#[inline(always)]
pub(crate) fn finite(values: &[f64]) -> FfiResult<()> {
    let ok = if values.len() <= 16 {
        // Summed pairwise from the first probe (no `0.0 +` the compiler must
        // keep), a shorter dependency chain than one serial sum.
        let d = |v: &f64| nan_probe(*v);
        let mut it = values.chunks(2).map(|c| c.iter().map(d).fold(-0.0, |a, b| a + b));
        let first = it.next().unwrap_or(0.0);
        it.fold(first, |a, b| a + b) == 0.0
    } else {
        // The probes' bits ORed: zero exactly when every probe is +0.
        values.iter().fold(0u64, |b, v| b | nan_probe(*v).to_bits()) == 0
    };
    if ok { Ok(()) } else { Err(RIGID_STATUS_NON_FINITE) }
}

/// The deferred finiteness check: the inputs are read unchecked
/// (`read_pose3d_deferred`, …), the result is computed, and only the `out`
/// values are scanned; when one is not finite, `inputs` (the full checked
/// reads again) decide the status: theirs for a bad input, else
/// NOT_REPRESENTABLE (finite inputs that overflowed).
///
/// Why a bad input cannot pass: in IEEE arithmetic an expression built of
/// `+`, `−`, `×` (and fused multiply-adds) with a NaN or ±∞ leaf is NaN or
/// ±∞, whatever the other leaves: by induction on the tree, since NaN
/// absorbs every operation, ∞ + finite and ∞ × nonzero are ±∞, and ∞ − ∞
/// and ∞ × 0 are NaN. So the check is exact when every deferred input entry
/// is a leaf of some scanned output computed that way (no division, square
/// root, comparison or branch on it). The exports that use it, and what
/// they scan:
/// - `rigid_pose3d_compose_from`, `_inverse_compose_from`,
///   `rigid_pose3d_quat_compose_from`, `_inverse_compose_from` (where the
///   AVX2 kernel does not take the call): every entry of the product pose
///   (each entry of both rotations and translations is a leaf of it);
/// - `rigid_pose3d_compose_point`, `_inverse_compose_point`,
///   `rigid_pose3d_quat_compose_point`, `_inverse_compose_point` (without
///   Jacobians): the point, `R·l + t` or `Rᵀ(g − t)`, whose leaves are every
///   entry of R, t and the point (the quaternion's rotation matrix is formed
///   from q by products and sums);
/// - `rigid_pose3d_inverse`, `rigid_pose3d_get_inverse_homogeneous_matrix`:
///   the translation `−Rᵀt` alone, whose leaves are every entry of R and t
///   (the rotation Rᵀ is copied);
/// - `rigid_pose3d_rotate_vector`, `_inverse_rotate_vector`: `R·v`, with t
///   (not a leaf) checked before.
///
/// `tests/nonfinite_inputs.rs` puts a NaN or ±∞ in each double of each input
/// of these exports, beside exact zeros that turn ∞·0 into NaN.
#[inline(always)]
pub(crate) fn finite_through(out: &[f64], inputs: impl FnOnce() -> FfiResult<()>) -> FfiResult<()> {
    // The sum is NaN or ±∞ if a value is (or if finite values overflow, which
    // only sends a valid call down the cold path, to be told apart); summed
    // in pairs, a shorter dependency chain than one serial sum.
    let mut it = out.chunks(2).map(|c| c.iter().fold(-0.0, |a, v| a + v));
    let first = it.next().unwrap_or(0.0);
    if nan_probe(it.fold(first, |a, b| a + b)) == 0.0 { Ok(()) } else { cold_inputs(out, inputs) }
}

/// Whether every component of the levers (the points and translations a
/// Jacobian multiplies by bounded factors: rotation entries, sines, cosines)
/// is below 2¹⁰¹⁵, so that sums of a few such products stay finite.
#[inline(always)]
pub(crate) fn levers_bounded(levers: &[&crate::Vec3]) -> bool {
    let k = crate::scale::pow2(9);
    levers.iter().flat_map(|v| v.iter()).fold(0.0, |s, v| s + nan_probe(v * k)) == 0.0
}

/// Runs `f` off the hot path (the checked path of a failed fast test).
#[cold]
#[inline(never)]
pub(crate) fn cold<T>(f: impl FnOnce() -> T) -> T {
    f()
}

/// Off the hot path: the status of a failed fast test of [`finite_through`].
#[cold]
#[inline(never)]
fn cold_inputs(out: &[f64], inputs: impl FnOnce() -> FfiResult<()>) -> FfiResult<()> {
    inputs()?;
    finite_out(out)
}

/// Outputs computed from checked inputs: all finite, else NOT_REPRESENTABLE.
#[inline(always)]
pub(crate) fn finite_out(values: &[f64]) -> FfiResult<()> {
    finite(values).map_err(|_| RIGID_STATUS_NOT_REPRESENTABLE)
}

/// The outputs whose flag is true (the requested ones) finite, else
/// NOT_REPRESENTABLE.
#[inline(always)]
pub(crate) fn finite_requested(parts: &[(&[f64], bool)]) -> FfiResult<()> {
    parts.iter().filter(|(_, wanted)| *wanted).try_for_each(|(values, _)| finite_out(values))
}

/// A rotation vector ω (finite, checked before) within
/// [`ROTATION_VECTOR_NORM_MAX`], else `INVALID_ARGUMENT`.
#[inline(always)]
pub(crate) fn rotation_vector(w: &[f64]) -> FfiResult<()> {
    let n2 = w[0] * w[0] + w[1] * w[1] + w[2] * w[2];
    if n2 <= ROTATION_VECTOR_NORM_MAX * ROTATION_VECTOR_NORM_MAX { Ok(()) } else { Err(RIGID_STATUS_INVALID_ARGUMENT) }
}

/// θ outside the band of [`SINGULAR_BAND`] around the singular points 2πk,
/// k ≥ 1 (of J⁻¹), else `INVALID_ARGUMENT`. Beyond θ ≈ 3e8 every θ is in
/// the band: the relative condition number of J⁻¹ exceeds 1e8 everywhere.
#[inline(always)]
pub(crate) fn away_from_2pi_k(theta: f64) -> FfiResult<()> {
    let tau = std::f64::consts::TAU;
    let k = (theta / tau).round();
    if k >= 1.0 && (theta - k * tau).abs() <= SINGULAR_BAND * theta {
        return Err(RIGID_STATUS_INVALID_ARGUMENT);
    }
    Ok(())
}

/// A rotation angle θ ∈ [0, π] outside the band of [`SINGULAR_BAND`] below π
/// (of ∂log/∂R), else `INVALID_ARGUMENT`.
#[inline(always)]
pub(crate) fn away_from_pi(theta: f64) -> FfiResult<()> {
    let pi = std::f64::consts::PI;
    if pi - theta <= SINGULAR_BAND * pi { Err(RIGID_STATUS_INVALID_ARGUMENT) } else { Ok(()) }
}

/// A required output must not be NULL.
#[inline(always)]
pub(crate) fn required<T>(p: *mut T) -> FfiResult<()> {
    if p.is_null() { Err(RIGID_STATUS_NULL_ARGUMENT) } else { Ok(()) }
}

/// A 0/1 integer flag.
#[inline(always)]
pub(crate) fn flag(v: i32) -> FfiResult<bool> {
    match v {
        0 => Ok(false),
        1 => Ok(true),
        _ => Err(RIGID_STATUS_INVALID_ARGUMENT),
    }
}

#[inline(always)]
pub(crate) unsafe fn write<T>(p: *mut T, v: T) {
    // SAFETY: the caller passes `p` not NULL and valid for writes of the value (ffi contract 1).
    unsafe { p.write_unaligned(v) }
}

/// Writes `v` to an optional output: skipped when `p` is NULL.
#[inline(always)]
pub(crate) unsafe fn write_if<T>(p: *mut T, v: T) {
    if !p.is_null() {
        // SAFETY: `p` is not NULL (checked); the caller passes it valid for writes (ffi contract 1).
        unsafe { write(p, v) }
    }
}

/// The bytes of `n` elements of `T`, INVALID_ARGUMENT when they could not be
/// one allocation (more than `isize::MAX` bytes, or the product overflows).
#[inline(always)]
pub(crate) fn array_bytes<T>(n: usize) -> FfiResult<usize> {
    n.checked_mul(size_of::<T>()).filter(|b| *b <= isize::MAX as usize).ok_or(RIGID_STATUS_INVALID_ARGUMENT)
}

/// Writes `m` row-major to `p` (R·C doubles, any alignment).
#[inline(always)]
pub(crate) unsafe fn write_matrix<const R: usize, const C: usize>(p: *mut f64, m: &SMatrix<f64, R, C>) {
    // Row by row for the small matrices; column by column (contiguous reads)
    // for the 12x12s, which in row order the compiler spills to the stack and
    // copies one entry at a time (the 12x6s are faster in row order).
    if R * C > 100 {
        for c in 0..C {
            for r in 0..R {
                // SAFETY: the caller passes `p` not NULL and valid for writes of the value (ffi contract 1).
                unsafe { p.add(r * C + c).write_unaligned(m[(r, c)]) };
            }
        }
    } else {
        for r in 0..R {
            for c in 0..C {
                // SAFETY: the caller passes `p` not NULL and valid for writes of the value (ffi contract 1).
                unsafe { p.add(r * C + c).write_unaligned(m[(r, c)]) };
            }
        }
    }
}

/// Writes `m` row-major if `p` is not NULL.
#[inline(always)]
pub(crate) unsafe fn write_optional<const R: usize, const C: usize>(p: *mut f64, m: &SMatrix<f64, R, C>) {
    if !p.is_null() {
        // SAFETY: the output is not NULL (checked) and valid for writes (ffi contract 1); every input was read before (2).
        unsafe { write_matrix(p, m) }
    }
}

/// The common export shape: check `out`, run `f` inside the guard, write its
/// R×C result row-major. A non-finite result is `NOT_REPRESENTABLE`, never
/// written (singular points are `f`'s to reject first).
#[inline(always)]
pub(crate) fn matrix_out<const R: usize, const C: usize>(
    out: *mut f64,
    f: impl FnOnce() -> FfiResult<SMatrix<f64, R, C>>,
) -> rigid_status {
    checked_matrix_out::<true, R, C>(out, f)
}

/// One double into `out` (not NULL), finite, else NOT_REPRESENTABLE: [`matrix_out`] of a 1x1.
#[inline(always)]
pub(crate) fn scalar_out(out: *mut f64, f: impl FnOnce() -> FfiResult<f64>) -> rigid_status {
    matrix_out(out, || Ok(SMatrix::<f64, 1, 1>::new(f()?)))
}

/// [`matrix_out`] for a result whose entries are input entries (copied,
/// negated, permuted), constants, or otherwise finite for finite inputs
/// (`so3::vee_skew_part`), so the output scan is skipped.
#[inline(always)]
pub(crate) fn exact_matrix_out<const R: usize, const C: usize>(
    out: *mut f64,
    f: impl FnOnce() -> FfiResult<SMatrix<f64, R, C>>,
) -> rigid_status {
    checked_matrix_out::<false, R, C>(out, f)
}

#[inline(always)]
fn checked_matrix_out<const SCAN: bool, const R: usize, const C: usize>(
    out: *mut f64,
    f: impl FnOnce() -> FfiResult<SMatrix<f64, R, C>>,
) -> rigid_status {
    guard(|| {
        required(out)?;
        let m = f()?;
        if SCAN {
            finite_out(m.as_slice())?;
        }
        // SAFETY: the output is not NULL (checked) and valid for writes (ffi contract 1); every input was read before (2).
        unsafe { write_matrix(out, &m) };
        Ok(())
    })
}

/// Writes `m`, zero off its N×N diagonal blocks (I ⊗ B, as
/// `jacob_dab_db`), row-major: the zeros by one memset, then the blocks,
/// rather than every entry of a matrix built on the stack.
///
/// # Safety
/// `p` is not NULL and valid for writes of R·R doubles, aligned or not
/// (ffi contract 1).
#[inline(always)]
pub(crate) unsafe fn write_block_diagonal<const R: usize, const N: usize>(p: *mut f64, m: &SMatrix<f64, R, R>) {
    const { assert!(N > 0 && R.is_multiple_of(N)) };
    debug_assert!(
        (0..R).all(|r| (0..R).all(|c| r / N == c / N || m[(r, c)] == 0.0)),
        "write_block_diagonal: an entry off the diagonal blocks is not zero"
    );
    // SAFETY: as the caller guarantees; bytes, so alignment does not matter.
    unsafe { p.cast::<u8>().write_bytes(0, R * R * size_of::<f64>()) };
    for k in 0..R / N {
        for r in N * k..N * (k + 1) {
            for c in N * k..N * (k + 1) {
                // SAFETY: as above, r and c below R.
                unsafe { p.add(r * R + c).write_unaligned(m[(r, c)]) };
            }
        }
    }
}

/// Reads a row-major R×C matrix of finite doubles.
#[inline(always)]
pub(crate) unsafe fn read_matrix<const R: usize, const C: usize>(p: *const f64) -> FfiResult<SMatrix<f64, R, C>> {
    // SAFETY: each pointer read is NULL (rejected) or valid for reads (ffi contract 1).
    let m = unsafe { read_matrix_any::<R, C>(p)? };
    finite(m.as_slice())?;
    Ok(m)
}

/// Reads a row-major R×C matrix, finite or not (the caller's check covers it).
#[inline(always)]
pub(crate) unsafe fn read_matrix_any<const R: usize, const C: usize>(p: *const f64) -> FfiResult<SMatrix<f64, R, C>> {
    if p.is_null() {
        return Err(RIGID_STATUS_NULL_ARGUMENT);
    }
    let mut m = SMatrix::<f64, R, C>::zeros();
    for r in 0..R {
        for c in 0..C {
            // SAFETY: `p` is not NULL (checked above) and is valid for reads of the value (ffi contract 1).
            m[(r, c)] = unsafe { p.add(r * C + c).read_unaligned() };
        }
    }
    Ok(m)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_panic_becomes_a_status() {
        let prev = std::panic::take_hook();
        std::panic::set_hook(Box::new(|_| {}));
        let s = guard(|| panic!("boom"));
        std::panic::set_hook(prev);
        assert_eq!(s, RIGID_STATUS_PANIC);
        assert_eq!(guard(|| Ok(())), RIGID_STATUS_OK);
        assert_eq!(guard(|| Err(RIGID_STATUS_NON_FINITE)), RIGID_STATUS_NON_FINITE);
    }

    #[test]
    fn finite_rejects_nan_and_infinities() {
        assert!(finite(&[0.0, -1e308, 5e-324]).is_ok());
        for bad in [f64::NAN, f64::INFINITY, f64::NEG_INFINITY] {
            assert_eq!(finite(&[1.0, bad, 2.0]), Err(RIGID_STATUS_NON_FINITE));
        }
    }
}
