//! x86-64 AVX2 kernels of the hottest single-call exports, chosen at run time
//! where the CPU has AVX2. Each computes its core function's result with the
//! same operations in the same order (no FMA, no reassociation), so it is bit
//! for bit the same: `tests/simd.rs` checks each against the core.
#![cfg(target_arch = "x86_64")]

use super::guard::FfiResult;
use super::types::rigid_pose3d;
use std::arch::x86_64::*;
use std::mem::offset_of;

// Offsets in doubles into `rigid_pose3d`: x, y, z at 0, then `rot`, then
// `yaw, pitch, roll` and the 8 bytes of `ypr_cached, reserved` (32 bytes).
const ROT: usize = offset_of!(rigid_pose3d, rot) / 8;
const YAW: usize = offset_of!(rigid_pose3d, yaw) / 8;
const _: () = assert!(ROT == 3 && YAW == 12 && std::mem::size_of::<rigid_pose3d>() == 8 * YAW + 32);

/// Whether this CPU runs the kernels (a cached CPUID bit).
#[inline(always)]
pub(crate) fn available() -> bool {
    std::arch::is_x86_feature_detected!("avx2")
}

/// `out = a ⊕ b` as [`crate::Pose3D::compose`]: row i of `[R_a R_b | R_a t_b + t_a]`
/// is `(a_i0·B_0 + a_i1·B_1) + a_i2·B_2 + (−0, −0, −0, t_a,i)` with
/// `B_k = (R_b,k0, R_b,k1, R_b,k2, t_b,k)`, as nalgebra's product and `+ t_a`
/// (adding −0 is exact, signed zeros included). The finiteness of the inputs
/// is read from the result ([`super::guard::finite_through`]: ∞·0 is NaN, so
/// a non-finite entry spoils the product): `inputs` runs the full checks only
/// when a result entry is not finite, and decides (its error, or the result
/// when finite inputs overflowed). Nothing is written on error.
///
/// # Safety
/// The CPU has AVX2; `a`, `b` are readable and `out` writable `rigid_pose3d`s
/// (any alignment, `out` may alias either).
#[target_feature(enable = "avx2")]
pub(crate) unsafe fn pose3d_compose(
    a: *const rigid_pose3d,
    b: *const rigid_pose3d,
    out: *mut rigid_pose3d,
    inputs: impl FnOnce() -> FfiResult<()>,
) -> FfiResult<()> {
    unsafe {
        let (at, bt) = (a.cast::<f64>(), b.cast::<f64>());
        let (ar, br) = (at.add(ROT), bt.add(ROT));
        let one = |p: *const f64| _mm256_set1_pd(p.read_unaligned());
        // Row k of R_b with t_b,k in lane 3 (the 4-wide load of row 2 reads the
        // record's `yaw`, which lane 3 replaces).
        let brow = |k: usize| _mm256_blend_pd::<0b1000>(_mm256_loadu_pd(br.add(3 * k)), one(bt.add(k)));
        let (b0, b1, b2) = (brow(0), brow(1), brow(2));
        let neg0 = _mm256_set1_pd(-0.0);
        let row = |i: usize| {
            let c = |k: usize| one(ar.add(3 * i + k));
            let r = _mm256_add_pd(_mm256_mul_pd(c(0), b0), _mm256_mul_pd(c(1), b1));
            let r = _mm256_add_pd(r, _mm256_mul_pd(c(2), b2));
            _mm256_add_pd(r, _mm256_blend_pd::<0b1000>(neg0, one(at.add(i))))
        };
        let (r0, r1, r2) = (row(0), row(1), row(2));
        // Every entry of the product and the translation, summed: NaN or ±∞ if
        // one is (or on overflow, which only sends a valid call down the cold path).
        let s = _mm256_add_pd(_mm256_add_pd(r0, r1), r2);
        let ok = _mm256_movemask_pd(_mm256_cmp_pd::<_CMP_EQ_OQ>(_mm256_sub_pd(s, s), _mm256_setzero_pd()));
        if ok != 0b1111 {
            cold(inputs)?;
        }
        let o = out.cast::<f64>();
        let orot = o.add(ROT);
        // Rows overlap by one lane, stored in order: row 2's lane 3 lands on
        // `yaw`, which the zeros below overwrite with the empty YPR cache.
        _mm256_storeu_pd(orot, r0);
        _mm256_storeu_pd(orot.add(3), r1);
        _mm256_storeu_pd(orot.add(6), r2);
        _mm_storeu_pd(o, _mm256_extractf128_pd::<1>(_mm256_unpackhi_pd(r0, r1)));
        _mm_storeh_pd(o.add(2), _mm256_extractf128_pd::<1>(r2));
        _mm256_storeu_pd(o.add(YAW), _mm256_setzero_pd());
        Ok(())
    }
}

#[cold]
#[inline(never)]
fn cold(inputs: impl FnOnce() -> FfiResult<()>) -> FfiResult<()> {
    inputs()
}
