//! Exact scaling by powers of two: how a quaternion or a covariance at the
//! ends of the double range is brought to magnitude 1 without changing the
//! rotation it stands for or the sign of its eigenvalues.
#![forbid(unsafe_code)]

/// 2^k for k in [−1022, 1023].
#[inline(always)]
pub(crate) fn pow2(k: i32) -> f64 {
    f64::from_bits(((k + 1023) as u64) << 52)
}

/// `v · 2^k` for |k| ≤ 2044, in two steps whose factors are normal doubles
/// (exact unless the result is subnormal or beyond the range).
#[inline]
pub(crate) fn times_pow2(v: f64, k: i32) -> f64 {
    let k1 = k / 2;
    v * pow2(k1) * pow2(k - k1)
}

/// The binary exponent e of a positive finite `m` (2^e ≤ m < 2^(e+1)),
/// subnormals included.
#[inline]
pub(crate) fn exponent(m: f64) -> i32 {
    if m < f64::MIN_POSITIVE {
        return exponent(m * pow2(600)) - 600;
    }
    ((m.to_bits() >> 52) & 0x7ff) as i32 - 1023
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn exponents_and_scaling_are_exact_at_both_ends() {
        for (m, e) in [(1.0, 0), (1.5, 0), (f64::MAX, 1023), (f64::MIN_POSITIVE, -1022), (5e-324, -1074)] {
            assert_eq!(exponent(m), e, "{m:e}");
            assert!((1.0..2.0).contains(&times_pow2(m, -e)), "{m:e}");
        }
        assert_eq!(times_pow2(times_pow2(5e-324, 1074), -1074), 5e-324);
        assert_eq!(times_pow2(3.0, 1023), f64::INFINITY);
    }
}
