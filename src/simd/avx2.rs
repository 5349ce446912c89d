//! The AVX2 kernels ([`super`] says what they compute and how they are chosen).

use crate::quaternion::{in_unit_band, inv_of_norm_sqr, inv_sqrt_of_norm_sqr};
use crate::tolerance::QUAT_NORM_SQR_RANGE;
use std::arch::x86_64::*;

use super::layout::{PLAIN_SCALE, POSE3D_FLAG, POSE3D_LEN, POSE3D_QUAT_Q, POSE3D_ROT as ROT, POSE3D_YAW as YAW};

/// `out = a ⊕ b` for `rigid_pose3d` records as [`crate::Pose3D::compose`]:
/// row i of `[R_a R_b | R_a t_b + t_a]` is `(a_i0·B_0 + a_i1·B_1) + a_i2·B_2 +
/// (−0, −0, −0, t_a,i)` with `B_k = (R_b,k0, R_b,k1, R_b,k2, t_b,k)`, as
/// nalgebra's product and `+ t_a` (adding −0 is exact, signed zeros included).
/// Takes the call when every result entry is finite (∞·0 is NaN, so a
/// non-finite input entry spoils the product), the cached angles are finite
/// and both cache flags are 0 or 1; the output's YPR cache is empty.
///
/// # Safety
/// The CPU has AVX2; `a`, `b` are NULL or readable and `out` NULL or writable
/// records (any alignment, `out` may alias either).
#[target_feature(enable = "avx2")]
pub unsafe fn pose3d_compose(a: *const f64, b: *const f64, out: *mut f64) -> bool {
    if a.is_null() | b.is_null() | out.is_null() {
        return false;
    }
    // SAFETY: three readable records (this function's contract).
    unsafe {
        let r = compose_rows(a, b);
        let (fa, fb) = (flag(a), flag(b));
        // The probes of the cached angles (lane 3 cleared), +0 or NaN each.
        let angles = |p: *const f64, f: u64| {
            if f == 1 {
                let v = _mm256_loadu_pd(p.add(YAW));
                _mm256_blend_pd::<0b1000>(probe(v), _mm256_setzero_pd())
            } else {
                _mm256_setzero_pd()
            }
        };
        // Every entry of the product and the translation, with the angle
        // probes: NaN or ±∞ if one is (or on overflow, which only sends a
        // valid call to the portable path).
        let s =
            _mm256_add_pd(_mm256_add_pd(r[0], r[1]), _mm256_add_pd(r[2], _mm256_add_pd(angles(a, fa), angles(b, fb))));
        // A zero first row of R_a gives a zero first row of the product: that
        // and a zero first row of R_b (the zero-initialized records) are the
        // portable path's to reject.
        let row0_zero = |v: __m256d| zero_mask(v) & 0b0111 == 0b0111;
        let zero_row = row0_zero(r[0]) | row0_zero(_mm256_loadu_pd(b.add(ROT)));
        if !all_zero(probe(s)) | ((fa | fb) > 1) | zero_row {
            return false;
        }
        store_rows(out, r);
        true
    }
}

/// `out[k] = a[k] ⊕ b[k]` for k < n `rigid_pose3d` records by
/// [`pose3d_compose`]'s arithmetic, when all 2n inputs pass
/// `pose3d_all_plain`; false, nothing written, otherwise.
///
/// # Safety
/// The CPU has AVX2; n records behind each pointer; `out` is disjoint from
/// `a` and `b` or exactly one of them.
#[target_feature(enable = "avx2")]
pub unsafe fn pose3d_compose_n(a: *const f64, b: *const f64, out: *mut f64, n: usize) -> bool {
    // SAFETY: n records behind each (this function's contract).
    unsafe {
        if !(pose3d_all_plain(a, n) & pose3d_all_plain(b, n)) {
            return false;
        }
        for k in 0..n {
            let o = POSE3D_LEN * k;
            store_rows(out.add(o), compose_rows(a.add(o), b.add(o)));
        }
    }
    true
}

/// Whether all n `rigid_pose3d` records are plain (the rule of
/// `rigid_pose3d::is_plain`): x, y, z, `rot` below 2⁵¹⁰ in magnitude,
/// `ypr_cached` 0 or 1 (and `reserved` 0), the angles finite where it is 1,
/// and a non-zero first rotation row. The probes of the
/// doubles times [`PLAIN_SCALE`] are summed over the records (a sum of zeros
/// cannot overflow).
///
/// # Safety
/// The CPU has AVX2; n records behind `p`.
#[target_feature(enable = "avx2")]
unsafe fn pose3d_all_plain(p: *const f64, n: usize) -> bool {
    let (mut nan, mut flags) = (_mm256_setzero_pd(), _mm256_setzero_si256());
    let (one, lane3, zero) = (_mm256_set1_epi64x(1), _mm256_set_epi64x(-1, 0, 0, 0), _mm256_setzero_pd());
    let scale = _mm256_set1_pd(PLAIN_SCALE);
    // The probe sum of record k and its flag test (lane 3 of the last 4
    // doubles: `ypr_cached` | `reserved` << 32, which must be 0 or 1), with
    // bit 0 of the flag lane set for an all-zero first rotation row.
    // SAFETY: k < n records behind `p`.
    let record = |k: usize| unsafe {
        let r = p.add(POSE3D_LEN * k);
        let v = |i: usize| _mm256_loadu_pd(r.add(4 * i));
        let d = |i: usize| probe(_mm256_mul_pd(v(i), scale));
        // The angles and the flag word unscaled: the flag word, read as a
        // double, is subnormal, and a product of a subnormal costs a
        // microcode assist (~4x this loop, measured).
        let flag = _mm256_castpd_si256(v(3));
        let cached = _mm256_permute4x64_epi64::<0xFF>(_mm256_cmpeq_epi64(flag, one));
        let angles =
            _mm256_and_pd(probe(v(3)), _mm256_andnot_pd(_mm256_castsi256_pd(lane3), _mm256_castsi256_pd(cached)));
        let sum = _mm256_add_pd(_mm256_add_pd(d(0), d(1)), _mm256_add_pd(d(2), angles));
        // r₀₀ is lane 3 of the first 4 doubles, r₀₁ and r₀₂ lanes 0 and 1 of the
        // next: their zero masks brought to lane 3 and ANDed, all in vectors.
        let (z0, z1) = (_mm256_cmp_pd::<_CMP_EQ_OQ>(v(0), zero), _mm256_cmp_pd::<_CMP_EQ_OQ>(v(1), zero));
        let zero_row = _mm256_and_pd(
            z0,
            _mm256_and_pd(_mm256_permute4x64_pd::<0b0000_0000>(z1), _mm256_permute4x64_pd::<0b0101_0101>(z1)),
        );
        let bad = _mm256_or_si256(_mm256_andnot_si256(one, flag), _mm256_castpd_si256(zero_row));
        (sum, _mm256_and_si256(bad, lane3))
    };
    // Two records per step: one add per pair of records on the accumulator's chain.
    for k in (0..n / 2).map(|k| 2 * k) {
        let ((s0, f0), (s1, f1)) = (record(k), record(k + 1));
        nan = _mm256_add_pd(nan, _mm256_add_pd(s0, s1));
        flags = _mm256_or_si256(flags, _mm256_or_si256(f0, f1));
    }
    if n % 2 == 1 {
        let (s, f) = record(n - 1);
        nan = _mm256_add_pd(nan, s);
        flags = _mm256_or_si256(flags, f);
    }
    all_zero(nan) & (_mm256_testz_si256(flags, flags) == 1)
}

/// [`crate::tolerance::nan_probe`] of each lane.
#[inline]
#[target_feature(enable = "avx2")]
fn probe(v: __m256d) -> __m256d {
    _mm256_sub_pd(v, v)
}

/// Bit i set where lane i is zero (a probe sum: NaN lanes are not).
#[inline]
#[target_feature(enable = "avx2")]
fn zero_mask(v: __m256d) -> i32 {
    _mm256_movemask_pd(_mm256_cmp_pd::<_CMP_EQ_OQ>(v, _mm256_setzero_pd()))
}

/// Whether every lane is zero.
#[inline]
#[target_feature(enable = "avx2")]
fn all_zero(v: __m256d) -> bool {
    zero_mask(v) == 0b1111
}

/// Bit i set where lane i is finite.
#[inline]
#[target_feature(enable = "avx2")]
fn finite_mask(v: __m256d) -> i32 {
    zero_mask(probe(v))
}

/// The rows `[R_a R_b | R_a t_b + t_a]` (see [`pose3d_compose`]).
#[inline]
#[target_feature(enable = "avx2")]
unsafe fn compose_rows(a: *const f64, b: *const f64) -> [__m256d; 3] {
    // SAFETY: the CPU has AVX2 and the pointers are as this function's `# Safety` requires.
    unsafe {
        let (at, bt) = (a, b);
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
        [row(0), row(1), row(2)]
    }
}

/// `ypr_cached | reserved << 32` of the record at `p` (0 or 1 in a valid
/// record).
#[inline(always)]
unsafe fn flag(p: *const f64) -> u64 {
    // SAFETY: the CPU has AVX2 and the pointers are as this function's `# Safety` requires.
    unsafe { p.add(POSE3D_FLAG).cast::<u64>().read_unaligned() }
}

/// Writes the rows `[R | t]` as a `rigid_pose3d` with an empty YPR cache.
#[inline]
#[target_feature(enable = "avx2")]
unsafe fn store_rows(out: *mut f64, r: [__m256d; 3]) {
    // SAFETY: the CPU has AVX2 and the pointers are as this function's `# Safety` requires.
    unsafe {
        let orot = out.add(ROT);
        // Rows overlap by one lane, stored in order: row 2's lane 3 lands on
        // `yaw`, which the zeros below overwrite with the empty YPR cache.
        _mm256_storeu_pd(orot, r[0]);
        _mm256_storeu_pd(orot.add(3), r[1]);
        _mm256_storeu_pd(orot.add(6), r[2]);
        _mm_storeu_pd(out, _mm256_extractf128_pd::<1>(_mm256_unpackhi_pd(r[0], r[1])));
        _mm_storeh_pd(out.add(2), _mm256_extractf128_pd::<1>(r[2]));
        _mm256_storeu_pd(out.add(YAW), _mm256_setzero_pd());
    }
}

/// `out = a ⊕ b` for quaternion poses as [`crate::Pose3DQuat::compose`], when
/// it is the plain case: no NULL, ‖q_a‖² in the unit band and ‖q_b‖² in
/// [1e-300, 1e300] (where the portable path takes the stored q), a finite
/// non-zero product and a finite translation. Returns false, having written nothing, for any other
/// input: the portable path then decides. Lanes hold (x, y, z, ·) and
/// (qr, qx, qy, qz); every lane computes its scalar formula's operations in
/// their order: the cross products `u × p` of nalgebra, `p + (c·qr + u × c)·k`
/// with `k = 2/‖q_a‖²` (Newton's `2 − ‖q‖²` in the unit band, as
/// [`crate::Quaternion::inv_norm_sqr`]), the Hamilton product
/// `((a_r·b + a_x·B₁) + a_y·B₂) + a_z·B₃` (B_k: b permuted, signs flipped:
/// `x − y·z` is `x + y·(−z)` exactly) and its normalization, qr ≥ 0.
///
/// # Safety
/// The CPU has AVX2; `a`, `b` are NULL or readable and `out` NULL or writable
/// (any alignment; `out` may alias either).
#[target_feature(enable = "avx2")]
pub unsafe fn pose3d_quat_compose(a: *const f64, b: *const f64, out: *mut f64) -> bool {
    if a.is_null() | b.is_null() | out.is_null() {
        return false;
    }
    // SAFETY: the CPU has AVX2 and the pointers are as this function's `# Safety` requires.
    unsafe {
        let Some((na, qa, q)) = unit_product(a.add(POSE3D_QUAT_Q), b.add(POSE3D_QUAT_Q)) else { return false };
        if !in_unit_band(na) {
            return false;
        }
        // R(q_a) t_b + t_a.
        let p = _mm256_loadu_pd(b);
        let ar = _mm256_set1_pd(a.add(POSE3D_QUAT_Q).read_unaligned());
        let g = _mm256_add_pd(p, _mm256_mul_pd(rotation_term(qa, p, ar), _mm256_set1_pd(2.0 * inv_of_norm_sqr(na))));
        let t = _mm256_add_pd(g, _mm256_loadu_pd(a));
        if finite_mask(t) & 0b111 != 0b111 {
            return false;
        }
        // (x, y, z, ·) then (qr, qx, qy, qz) over lane 3.
        _mm256_storeu_pd(out, t);
        _mm256_storeu_pd(out.add(POSE3D_QUAT_Q), q);
        true
    }
}

/// `out = p ⊕ l = R(q) l + t` (or, `INVERSE`, `l ⊖ p = R(q)ᵀ(l − t)`) as
/// [`crate::Pose3DQuat::compose_point`] (`inverse_compose_point`) without
/// Jacobians, when it is the plain case: no NULL, ‖q‖² in the unit band, a
/// finite result. Returns false, having written nothing, otherwise: the
/// portable path decides. Lanes as in [`pose3d_quat_compose`]:
/// `x + (c·(±qr) + u × c)·k`, c = u × x, k = 2/‖q‖².
///
/// # Safety
/// The CPU has AVX2; `p`, `l` NULL or readable, `out` NULL or writable (any
/// alignment; `out` may alias `l`).
#[target_feature(enable = "avx2")]
pub unsafe fn pose3d_quat_point<const INVERSE: bool>(p: *const f64, l: *const f64, out: *mut f64) -> bool {
    // t with qr in lane 3.
    // SAFETY: the CPU has AVX2 and the pointers are as this function's `# Safety` requires.
    !p.is_null() && unsafe { rotate_point::<INVERSE>(p.add(POSE3D_QUAT_Q), Some(_mm256_loadu_pd(p)), l, out) }
}

/// `(‖q_a‖², q_a, normalize(q_a ⊗ q_b))` for the quaternions at `a`, `b` (qr
/// first), when both ‖q‖² are in [1e-300, 1e300] (the range the portable path
/// takes a stored q in unchanged) and the product is non-zero and finite.
///
/// # Safety
/// Four doubles readable at each.
#[inline]
#[target_feature(enable = "avx2")]
unsafe fn unit_product(a: *const f64, b: *const f64) -> Option<(f64, __m256d, __m256d)> {
    // SAFETY: the CPU has AVX2 and the pointers are as this function's `# Safety` requires.
    let (qa, qb) = unsafe { (_mm256_loadu_pd(a), _mm256_loadu_pd(b)) };
    let na = norm_sqr(qa);
    if !(QUAT_NORM_SQR_RANGE.contains(&na) & QUAT_NORM_SQR_RANGE.contains(&norm_sqr(qb))) {
        return None;
    }
    // SAFETY: the CPU has AVX2 and the pointers are as this function's `# Safety` requires.
    Some((na, qa, normalize(unsafe { hamilton(a, qb) })?))
}

/// The Hamilton product `a ⊗ b` as [`crate::Quaternion::hamilton`]:
/// `((a_r·b + a_x·B₁) + a_y·B₂) + a_z·B₃`, B_k the lanes of b permuted with
/// signs flipped (`x − y·z` is `x + y·(−z)` exactly); `a` points at qr.
///
/// # Safety
/// Four doubles readable at `a`.
#[inline]
#[target_feature(enable = "avx2")]
unsafe fn hamilton(a: *const f64, b: __m256d) -> __m256d {
    let flip = |v: __m256d, m: [f64; 4]| _mm256_xor_pd(v, _mm256_setr_pd(m[0], m[1], m[2], m[3]));
    let b1 = flip(_mm256_permute_pd::<0b0101>(b), [-0.0, 0.0, -0.0, 0.0]);
    let b2 = flip(_mm256_permute4x64_pd::<0b01_00_11_10>(b), [-0.0, 0.0, 0.0, -0.0]);
    let b3 = flip(_mm256_permute4x64_pd::<0b00_01_10_11>(b), [-0.0, -0.0, 0.0, 0.0]);
    // SAFETY: the CPU has AVX2 and the pointers are as this function's `# Safety` requires.
    let c = |i: usize| _mm256_set1_pd(unsafe { a.add(i).read_unaligned() });
    let h = _mm256_add_pd(_mm256_mul_pd(c(0), b), _mm256_mul_pd(c(1), b1));
    _mm256_add_pd(_mm256_add_pd(h, _mm256_mul_pd(c(2), b2)), _mm256_mul_pd(c(3), b3))
}

/// [`crate::Quaternion::normalize`] of the lanes (qr, qx, qy, qz): `q·(±k)`,
/// k = [`crate::Quaternion::inv_norm`], the sign of `qr·k` flipped exactly by
/// the sign bit; `None` for zero or non-finite.
#[inline]
#[target_feature(enable = "avx2")]
fn normalize(h: __m256d) -> Option<__m256d> {
    let k = inv_sqrt_of_norm_sqr(norm_sqr(h))?;
    let q = _mm256_mul_pd(h, _mm256_set1_pd(k));
    let neg = _mm256_permute4x64_pd::<0>(_mm256_cmp_pd::<_CMP_LT_OQ>(q, _mm256_setzero_pd()));
    Some(_mm256_xor_pd(q, _mm256_and_pd(neg, _mm256_set1_pd(-0.0))))
}

/// `out = normalize(a ⊗ b)` as `rigid_quaternion_cross_product` when both
/// ‖q‖² are in [1e-300, 1e300] and the product is non-zero and finite; false,
/// nothing written, otherwise (the portable path decides).
///
/// # Safety
/// The CPU has AVX2; `a`, `b` NULL or readable, `out` NULL or writable.
#[target_feature(enable = "avx2")]
pub unsafe fn quaternion_cross_product(a: *const f64, b: *const f64, out: *mut f64) -> bool {
    if a.is_null() | b.is_null() | out.is_null() {
        return false;
    }
    // SAFETY: the CPU has AVX2 and the pointers are as this function's `# Safety` requires.
    unsafe {
        let Some((_, _, q)) = unit_product(a, b) else { return false };
        _mm256_storeu_pd(out, q);
        true
    }
}

/// `R(q) l (+ t)` or `R(q)ᵀ(l (− t))` for the quaternion at `q` (qr first).
///
/// # Safety
/// The CPU has AVX2; four doubles readable at `q`; `l`, `out` as the callers'.
#[inline]
#[target_feature(enable = "avx2")]
unsafe fn rotate_point<const INVERSE: bool>(q: *const f64, t: Option<__m256d>, l: *const f64, out: *mut f64) -> bool {
    if l.is_null() | out.is_null() {
        return false;
    }
    // SAFETY: the CPU has AVX2 and the pointers are as this function's `# Safety` requires.
    unsafe {
        let qv = _mm256_loadu_pd(q);
        let n2 = norm_sqr(qv);
        if !in_unit_band(n2) {
            return false;
        }
        let v = load_point(l);
        let x = match (INVERSE, t) {
            (true, Some(t)) => _mm256_sub_pd(v, t),
            _ => v,
        };
        let r = _mm256_set1_pd(if INVERSE { -q.read_unaligned() } else { q.read_unaligned() });
        let g = _mm256_add_pd(x, _mm256_mul_pd(rotation_term(qv, x, r), _mm256_set1_pd(2.0 * inv_of_norm_sqr(n2))));
        store_point(
            out,
            match (INVERSE, t) {
                (false, Some(t)) => _mm256_add_pd(g, t),
                _ => g,
            },
        )
    }
}

/// A point's three doubles in lanes 0–2 (lane 3 zero; nothing past it read).
#[inline]
#[target_feature(enable = "avx2")]
unsafe fn load_point(p: *const f64) -> __m256d {
    // SAFETY: the CPU has AVX2 and the pointers are as this function's `# Safety` requires.
    unsafe { _mm256_insertf128_pd::<1>(_mm256_castpd128_pd256(_mm_loadu_pd(p)), _mm_load_sd(p.add(2))) }
}

/// Writes lanes 0–2 when they are finite (plain stores: a masked store would
/// not forward to the caller's loads); false, nothing written, otherwise.
#[inline]
#[target_feature(enable = "avx2")]
unsafe fn store_point(out: *mut f64, g: __m256d) -> bool {
    if finite_mask(g) & 0b111 != 0b111 {
        return false;
    }
    // SAFETY: the CPU has AVX2 and the pointers are as this function's `# Safety` requires.
    unsafe {
        _mm_storeu_pd(out, _mm256_castpd256_pd128(g));
        _mm_store_sd(out.add(2), _mm256_extractf128_pd::<1>(g));
    }
    true
}

/// `((qr² + qx²) + qy²) + qz²` of the lanes (qr, qx, qy, qz), as
/// [`crate::Quaternion::norm_sqr`].
#[inline]
#[target_feature(enable = "avx2")]
fn norm_sqr(q: __m256d) -> f64 {
    let s = _mm256_mul_pd(q, q);
    let (lo, hi) = (_mm256_castpd256_pd128(s), _mm256_extractf128_pd::<1>(s));
    ((_mm_cvtsd_f64(lo) + _mm_cvtsd_f64(_mm_unpackhi_pd(lo, lo))) + _mm_cvtsd_f64(hi))
        + _mm_cvtsd_f64(_mm_unpackhi_pd(hi, hi))
}

/// `c·r + u × c` with `c = u × x`, u the vector part of the lanes
/// (qr, qx, qy, qz) of `q`, in nalgebra's cross-product order per lane.
#[inline]
#[target_feature(enable = "avx2")]
fn rotation_term(q: __m256d, x: __m256d, r: __m256d) -> __m256d {
    let yzx = |v: __m256d| _mm256_permute4x64_pd::<0b11_00_10_01>(v);
    let zxy = |v: __m256d| _mm256_permute4x64_pd::<0b11_01_00_10>(v);
    let u = _mm256_permute4x64_pd::<0b00_11_10_01>(q);
    let cross = |v: __m256d| _mm256_sub_pd(_mm256_mul_pd(yzx(u), zxy(v)), _mm256_mul_pd(zxy(u), yzx(v)));
    let c = cross(x);
    _mm256_add_pd(_mm256_mul_pd(c, r), cross(c))
}
