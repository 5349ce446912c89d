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

/// ‖d‖₂ of finite values: the plain sum of squares, and where it overflows or
/// underflows, the same scaled exactly by the power of two of the largest
/// magnitude, so that the norm is finite whenever it is representable.
#[inline]
pub fn euclidean_norm(d: &[f64]) -> f64 {
    let n = d.iter().map(|v| v * v).sum::<f64>().sqrt();
    if n.is_finite() && n > 1e-150 { n } else { scaled_norm(d) }
}

/// [`euclidean_norm`] of a 3-vector.
#[inline]
pub fn norm3(v: &crate::Vec3) -> f64 {
    euclidean_norm(&[v.x, v.y, v.z])
}

#[cold]
#[inline(never)]
fn scaled_norm(d: &[f64]) -> f64 {
    let m = d.iter().fold(0.0f64, |m, v| m.max(v.abs()));
    if m == 0.0 || !m.is_finite() {
        return m;
    }
    // Scaled by the power of two of the largest magnitude: exact both ways.
    let k = exponent(m);
    let sum = d.iter().map(|v| times_pow2(*v, -k)).map(|w| w * w).sum::<f64>();
    times_pow2(sum.sqrt(), k)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn euclidean_norm_is_finite_when_representable() {
        assert_eq!(euclidean_norm(&[3.0, 4.0]), 5.0);
        // Beyond the plain sum's range, within an ulp of the correctly rounded hypot.
        for (a, b) in [(3e200, 4e200), (3e-200, 4e-200), (1e308, 1e308), (5e-324, 5e-324)] {
            let (n, h) = (euclidean_norm(&[a, b]), a.hypot(b));
            assert!((n - h).abs() <= f64::EPSILON * h, "{a:e}, {b:e}: {n:e} vs {h:e}");
        }
        assert_eq!(euclidean_norm(&[0.0, 0.0, 0.0]), 0.0);
        assert_eq!(euclidean_norm(&[f64::MAX, f64::MAX]), f64::INFINITY);
        assert_eq!(euclidean_norm(&[f64::MAX, 0.0]), f64::MAX);
    }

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
