//! sin and cos together, of one angle or of several as lanes, for every
//! rotation the core builds (yaw-pitch-roll, exp, SLERP): one reduction by
//! π/2 and two short polynomials, inlined where the angles are, in place of
//! libm calls. Within 1 ulp of the exact values (`tests/trig_accuracy.rs`,
//! against mpmath). And `atan2` for every angle the core extracts (log,
//! yaw-pitch-roll, spherical coordinates), with a polynomial of its own.
#![forbid(unsafe_code)]

/// Beyond this |x| (and for NaN, ±∞), libm's `sin_cos`: the reduction
/// below needs |k| < 2²⁰ for `k·PIO2_1` to be exact.
const FAST_MAX: f64 = 1.0e6;

/// π/2 = PIO2_1 + PIO2_2 + PIO2_3 to 119 bits (mpmath); the first two
/// have 33 significant bits, so `k·PIO2_1` and `k·PIO2_2` are exact.
const PIO2_1: f64 = f64::from_bits(0x3FF9_21FB_5440_0000);
const PIO2_2: f64 = f64::from_bits(0x3DD0_B461_1A60_0000);
const PIO2_3: f64 = f64::from_bits(0x3BA3_198A_2E03_7073);

/// 1.5·2⁵²: `(v + ROUND) − ROUND` is v rounded to the nearest integer
/// (ties to even) for |v| < 2⁵¹, without SSE4.1's `roundsd`.
const ROUND: f64 = 6_755_399_441_055_744.0;

/// (sin x/x − 1)/x² as a polynomial in z = x² on z ≤ (π/4)²: the Chebyshev
/// fit of degree 6 (`python3 scripts/trig_reference.py --coefficients`,
/// mpmath), within 2⁻⁵⁷ of sin x relative with its coefficients as doubles.
const SIN: [f64; 7] = [
    -0.16666666666666666,
    0.008333333333333331,
    -0.00019841269841265063,
    2.7557319219337312e-06,
    -2.5052106231802837e-08,
    1.6058531516797758e-10,
    -7.586691094197958e-13,
];

/// (cos x − 1 + x²/2)/x⁴ in z = x², the fit of degree 5: within 2⁻⁵⁹ of
/// cos x relative.
const COS: [f64; 6] = [
    0.041666666666666664,
    -0.0013888888888887398,
    2.480158729876456e-05,
    -2.7557317271145144e-07,
    2.087614614655861e-09,
    -1.1382623647474604e-11,
];

/// Estrin's scheme for the two polynomials (independent products, not
/// Horner's chain), z² and z⁴ shared.
#[inline(always)]
fn sin_poly(z: f64, z2: f64, z4: f64) -> f64 {
    let c = &SIN;
    (c[0] + c[1] * z) + (c[2] + c[3] * z) * z2 + ((c[4] + c[5] * z) + c[6] * z2) * z4
}

#[inline(always)]
fn cos_poly(z: f64, z2: f64, z4: f64) -> f64 {
    let c = &COS;
    (c[0] + c[1] * z) + (c[2] + c[3] * z) * z2 + (c[4] + c[5] * z) * z4
}

/// `(sin x, cos x)`, as `f64::sin_cos` (libm) gives them, within 1 ulp:
/// [`sin_cos_n`] of one angle.
#[inline(always)]
pub fn sin_cos(x: f64) -> (f64, f64) {
    let (s, c) = sin_cos_n([x]);
    (s[0], c[0])
}

/// `(sin xᵢ, cos xᵢ)` of N angles at once, each within 1 ulp. The same
/// straight-line code runs in every lane, so the compiler packs the lanes
/// into vector registers: the 3 angles of a yaw-pitch-roll, or the 6 of
/// two, cost about what 2 or 3 scalar calls would.
///
/// x = k·π/2 + r with r = hi + lo (Cody–Waite in three parts, the last
/// rounding recovered by a two-sum), |r| ≤ π/4; then the polynomials at
/// hi, corrected to first order in lo, and the quadrant k mod 4 by bit
/// selection. ±0 gives (±0, 1); NaN, ±∞ and |x| > 10⁶ take libm's path.
#[inline(always)]
pub fn sin_cos_n<const N: usize>(x: [f64; N]) -> ([f64; N], [f64; N]) {
    let mut sin = [0.0; N];
    let mut cos = [0.0; N];
    let fast = x.iter().all(|v| v.abs() <= FAST_MAX);
    if !fast {
        for i in 0..N {
            (sin[i], cos[i]) = x[i].sin_cos();
        }
        return (sin, cos);
    }
    for i in 0..N {
        let x = x[i];
        // k = round(2x/π); the low bits of `shifted` hold k mod 4.
        let shifted = x * core::f64::consts::FRAC_2_PI + ROUND;
        let kf = shifted - ROUND;
        // Exact: kf·PIO2_1 has at most 53 bits and is within a factor 2 of x.
        let a = x - kf * PIO2_1;
        let w = kf * PIO2_2;
        let hi = a - w;
        // Two-sum: the rounding error of a − w, then the last part of π/2.
        let v = hi - a;
        let lo = ((a - (hi - v)) - (w + v)) - kf * PIO2_3;
        let z = hi * hi;
        let z2 = z * z;
        let z4 = z2 * z2;
        let hz = 0.5 * z;
        // sin r has the sign of r: the sign of hi also for hi = ±0.
        let s = (hi + (hi * z * sin_poly(z, z2, z4) + lo * (1.0 - hz))).copysign(hi);
        // cos hi = w1 + (1 − w1 − z/2) + z²·C(z), the rounding of
        // w1 = 1 − z/2 carried; cos(hi + lo) ≈ cos hi − lo·hi.
        let w1 = 1.0 - hz;
        let c = w1 + (((1.0 - w1) - hz) + (z2 * cos_poly(z, z2, z4) - hi * lo));
        // (s, c), (c, −s), (−s, −c), (−c, s) for k mod 4 = 0, 1, 2, 3.
        let q = shifted.to_bits();
        let swap = 0u64.wrapping_sub(q & 1);
        let (sb, cb) = (s.to_bits(), c.to_bits());
        sin[i] = f64::from_bits(((sb & !swap) | (cb & swap)) ^ ((q & 2) << 62));
        cos[i] = f64::from_bits(((cb & !swap) | (sb & swap)) ^ ((q.wrapping_add(1) & 2) << 62));
    }
    (sin, cos)
}

/// `atan2(y, x)` through [`atan_ratio`] of the smaller magnitude and the
/// larger: `atan(y/x)` (± π for x < 0) when |y| ≤ |x|, else
/// `±π/2 − atan(x/y)`. Within 2 ulp of the exact value
/// (`tests/trig_accuracy.rs`, against mpmath); the signs of zeros as
/// `f64::atan2`. Zero over zero, infinities and NaN take libm's path.
#[inline(always)]
pub fn atan2(y: f64, x: f64) -> f64 {
    let (ay, ax) = (y.abs(), x.abs());
    // NaN fails the first two tests (`f64::max` would have dropped it).
    if !(ay < f64::INFINITY && ax < f64::INFINITY && (ay > 0.0 || ax > 0.0)) {
        return atan2_libm(y, x);
    }
    // π and π/2 in two parts (the second the first's rounding, mpmath):
    // the low part joins the small term before the large one rounds.
    const PI_LO: f64 = 1.2246467991473532e-16;
    const PIO2_LO: f64 = 6.123233995736766e-17;
    // atan(v) for v = ±lo/hi, its sign that of y/x (a zero's too).
    let sign = (y.to_bits() ^ x.to_bits()) & (1 << 63);
    let atan = |lo: f64, hi: f64| f64::from_bits(atan_ratio(lo, hi).to_bits() ^ sign);
    if ay <= ax {
        let r = atan(ay, ax);
        if x < 0.0 { (r + PI_LO.copysign(y)) + core::f64::consts::PI.copysign(y) } else { r }
    } else {
        (PIO2_LO.copysign(y) - atan(ax, ay)) + core::f64::consts::FRAC_PI_2.copysign(y)
    }
}

/// (atan u/u − 1)/z as a polynomial in z = u² on z ≤ (7/16)²: the
/// Chebyshev fit of degree 11 (`python3 scripts/trig_reference.py
/// --coefficients`, mpmath), within 2⁻⁵⁷ of atan u relative with its
/// coefficients as doubles.
const ATAN: [f64; 12] = [
    -0.3333333333333333,
    0.1999999999999941,
    -0.14285714285566672,
    0.1111111109663336,
    -0.09090908355081977,
    0.07692285541401948,
    -0.06666241706297325,
    0.05876944220330461,
    -0.052166649790788854,
    0.044921989571273566,
    -0.03312674367384146,
    0.014771803541259421,
];

/// atan(1/2) and π/4 in two parts (the second the first's rounding, mpmath).
const ATAN_HALF: (f64, f64) = (0.4636476090008061, 2.2698777452961687e-17);
const PIO4: (f64, f64) = (core::f64::consts::FRAC_PI_4, 3.061616997868383e-17);

/// `atan t` for t in [0, 1] (and +0): [`atan_ratio`]`(t, 1)`.
#[inline(always)]
pub fn atan_unit(t: f64) -> f64 {
    atan_ratio(t, 1.0)
}

/// `atan(lo/hi)` for finite 0 ≤ lo ≤ hi, hi > 0, with one division and no
/// libm call: the ratio t = lo/hi brought within 7/16 of 0 by
/// atan t = atan(1/2) + atan((2lo − hi)/(2hi + lo)) from t = 7/16 and
/// π/4 + atan((lo − hi)/(lo + hi)) from 11/16 (both numerators exact, by
/// Sterbenz's lemma), then u + u·z·P(z), P of `ATAN` by Estrin's scheme.
/// The three cases are selections, not branches. hi beyond [2⁻¹⁰⁰⁰, 2¹⁰¹⁸]
/// is first brought to 1 by a power of two (both exactly, but for a
/// subnormal lo whose ratio is below 2⁻¹⁰⁷⁴ anyway), so that 16lo, 7hi and
/// 2hi + lo neither overflow nor round.
#[inline(always)]
pub fn atan_ratio(lo: f64, hi: f64) -> f64 {
    if !ATAN_RATIO_HI.contains(&hi) {
        return atan_ratio_rescaled(lo, hi);
    }
    // 16lo exact; a rounded 7hi or 11hi moves a switch by an ulp, where both
    // sides of it are accurate.
    let (mid, high) = (16.0 * lo >= 7.0 * hi, 16.0 * lo >= 11.0 * hi);
    let num = if high {
        lo - hi
    } else if mid {
        2.0 * lo - hi
    } else {
        lo
    };
    let den = if high {
        lo + hi
    } else if mid {
        2.0 * hi + lo
    } else {
        hi
    };
    let (c_hi, c_lo) = if high {
        PIO4
    } else if mid {
        ATAN_HALF
    } else {
        (0.0, 0.0)
    };
    let u = num / den;
    let z = u * u;
    let (z2, c) = (z * z, &ATAN);
    let z4 = z2 * z2;
    let p = ((c[0] + c[1] * z) + (c[2] + c[3] * z) * z2)
        + ((c[4] + c[5] * z) + (c[6] + c[7] * z) * z2) * z4
        + ((c[8] + c[9] * z) + (c[10] + c[11] * z) * z2) * (z4 * z4);
    c_hi + (u + (c_lo + u * z * p))
}

/// The range of hi that [`atan_ratio`] takes as it is: [2⁻¹⁰⁰⁰, 2¹⁰¹⁸].
const ATAN_RATIO_HI: core::ops::RangeInclusive<f64> =
    f64::from_bits(0x0170_0000_0000_0000)..=f64::from_bits(0x7F90_0000_0000_0000);

/// [`atan_ratio`] of `lo·2⁻ᵉ, hi·2⁻ᵉ`, 2ᵉ ≤ hi < 2ᵉ⁺¹: the same ratio.
#[cold]
#[inline(never)]
fn atan_ratio_rescaled(lo: f64, hi: f64) -> f64 {
    let e = crate::scale::exponent(hi);
    atan_ratio(crate::scale::times_pow2(lo, -e), crate::scale::times_pow2(hi, -e))
}

/// [`atan2`] off its path: libm's.
#[cold]
#[inline(never)]
fn atan2_libm(y: f64, x: f64) -> f64 {
    y.atan2(x)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_parts_of_pi_over_2_sum_to_it() {
        // π/2 to 2⁻¹¹⁰ by the parts; the f64 constant is their rounding.
        assert_eq!(PIO2_1 + PIO2_2, core::f64::consts::FRAC_PI_2);
        assert_eq!(PIO2_1.to_bits() & 0xF_FFFF, 0);
        assert_eq!(PIO2_2.to_bits() & 0xF_FFFF, 0);
    }

    #[test]
    fn signs_zeros_and_the_libm_range() {
        assert_eq!(sin_cos(0.0), (0.0, 1.0));
        assert!(sin_cos(-0.0).0.is_sign_negative());
        let (s, c) = sin_cos(f64::NAN);
        assert!(s.is_nan() && c.is_nan());
        let (s, c) = sin_cos(f64::INFINITY);
        assert!(s.is_nan() && c.is_nan());
        assert_eq!(sin_cos(1e300), 1e300f64.sin_cos());
        // cos(π/2 as a double) is the tail of π/2, as libm.
        assert_eq!(sin_cos(core::f64::consts::FRAC_PI_2), (1.0, 6.123233995736766e-17));
    }

    #[test]
    fn atan_unit_is_monotone_and_libm_s_across_its_reductions() {
        // At the switches 7/16 and 11/16, and at 0 and 1, a few ulps either
        // side: non-decreasing, and within 1 ulp of libm's atan.
        for t0 in [0.0f64, 7.0 / 16.0, 11.0 / 16.0, 1.0] {
            let mut t = t0;
            for _ in 0..8 {
                t = f64::from_bits(t.to_bits().saturating_sub(1)).max(0.0);
            }
            let mut last = atan_unit(t);
            for _ in 0..16 {
                t = f64::from_bits(t.to_bits() + 1);
                if t > 1.0 {
                    break;
                }
                let (a, b) = (atan_unit(t), t.atan());
                assert!(a >= last, "atan_unit falls at {t:e}");
                assert!((a - b).abs() <= f64::EPSILON * b, "atan_unit({t:e}) = {a:e}, libm {b:e}");
                last = a;
            }
        }
        assert_eq!(atan_unit(0.0).to_bits(), 0);
        assert_eq!(atan_unit(1.0), core::f64::consts::FRAC_PI_4);
        assert_eq!(atan_unit(1e-300), 1e-300);
    }

    #[test]
    fn atan2_is_scale_free_to_the_ends_of_the_range() {
        // A power of two scales every operation of atan_ratio exactly, its
        // prescaling above 2¹⁰¹⁸ included: the same bits at every scale, up
        // to DBL_MAX and down to where the smaller magnitude is subnormal.
        let ratios = [0.0, 1e-3, 0.3, 0.4375, 0.5, 0.6875, 0.9, 1.0];
        for k in [-1000, -500, 0, 500, 1000, 1017, 1018, 1019, 1022] {
            let s = 2f64.powi(k);
            for t in ratios {
                for (y, x) in [(t, 1.0), (1.0, t), (-t, 1.0), (t, -1.0), (-1.0, -t)] {
                    let (a, b) = (atan2(y * s, x * s), atan2(y, x));
                    assert_eq!(a.to_bits(), b.to_bits(), "2^{k}: atan2({y}, {x}) {a:e} vs {b:e}");
                }
            }
        }
        // Below 2⁻¹⁰⁰⁰ (atan_ratio's rescaled path), among subnormals too:
        // ratios of few bits, exact there.
        for k in [-1001, -1010, -1022, -1040] {
            let s = 2f64.powi(k / 2) * 2f64.powi(k - k / 2);
            for t in [0.0, 0.25, 0.4375, 0.5, 0.6875, 0.75, 1.0] {
                for (y, x) in [(t, 1.0), (1.0, t), (-t, -1.0)] {
                    let (a, b) = (atan2(y * s, x * s), atan2(y, x));
                    assert_eq!(a.to_bits(), b.to_bits(), "2^{k}: atan2({y}, {x}) {a:e} vs {b:e}");
                }
            }
        }
        let max = f64::MAX;
        assert_eq!(atan2(max, max), core::f64::consts::FRAC_PI_4);
        assert_eq!(atan2(-max, -max), -3.0 * core::f64::consts::FRAC_PI_4);
        for (y, x) in [(max, 0.9 * max), (0.6 * max, max), (max, 5e-324), (5e-324, 1e-323), (3e-323, 5e-323)] {
            let (a, b) = (atan2(y, x), y.atan2(x));
            assert!((a - b).abs() <= 2.0 * f64::EPSILON * b.abs(), "atan2({y:e}, {x:e}) = {a:e}, libm {b:e}");
        }
        assert_eq!(atan2(0.0, 5e-324).to_bits(), 0);
    }

    #[test]
    fn the_lanes_are_the_scalar_function() {
        let x = [0.3, -2.9, 0.0, -0.0, 1e7, core::f64::consts::FRAC_PI_2];
        let (s, c) = sin_cos_n(x);
        let (s0, c0) = sin_cos_n([x[0], x[1], x[2], x[3], 4.0, x[5]]);
        for i in 0..6 {
            // A lane beyond 10⁶ sends every lane to libm.
            assert_eq!((s[i].to_bits(), c[i].to_bits()), (x[i].sin_cos().0.to_bits(), x[i].sin_cos().1.to_bits()));
            if i != 4 {
                assert_eq!((s0[i].to_bits(), c0[i].to_bits()), (sin_cos(x[i]).0.to_bits(), sin_cos(x[i]).1.to_bits()));
            }
        }
    }
}
