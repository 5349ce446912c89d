//! Yaw/pitch/roll: `R = Rz(yaw)·Ry(pitch)·Rx(roll)` (tutorial eq. 2.14–2.23, with
//! eq. 2.17's Ry corrected; MRPT `SO<3>::fromYPR`, `TPose3D::SO3_to_yaw_pitch_roll`).
#![forbid(unsafe_code)]

use crate::Mat3;
use crate::quaternion::Quaternion;
use crate::tolerance::{YPR_DIRECT_BELOW, YPR_LOCK_COS};

/// MRPT `mrpt::math::wrapToPi`: maps to [−π, π) with MRPT's exact arithmetic
/// (`fmod(a + π, 2π) − π`), so a wrapped angle equals MRPT's bit for bit.
/// Note `wrap_to_pi(π) = −π`, and in-range angles may move by an ulp.
#[inline]
pub fn wrap_to_pi(a: f64) -> f64 {
    let two_pi = 2.0 * std::f64::consts::PI;
    let b = a + std::f64::consts::PI;
    let was_neg = b < 0.0;
    // fmod(b, 2π) is b itself for |b| < 2π, and b ∓ 2π (exact: Sterbenz)
    // for 2π ≤ |b| < 4π: the call only beyond. Selects of 0 rather than
    // branches on the data: b − 0 is b (−0 included), and w + 0 differs from
    // w only for w = −0, which the final − π makes −π as it does +0.
    let ab = b.abs();
    let w = if ab < 2.0 * two_pi { b - if ab < two_pi { 0.0 } else { two_pi.copysign(b) } } else { b % two_pi };
    (w + if was_neg { two_pi } else { 0.0 }) - std::f64::consts::PI
}

/// Rotation matrix from yaw, pitch, roll (tutorial eq. 2.18).
#[inline]
pub fn rotation_from_ypr(yaw: f64, pitch: f64, roll: f64) -> Mat3 {
    let ([sy, sp, sr], [cy, cp, cr]) = crate::trig::sin_cos_n([yaw, pitch, roll]);
    Mat3::new(
        cy * cp,
        cy * sp * sr - sy * cr,
        cy * sp * cr + sy * sr,
        sy * cp,
        sy * sp * sr + cy * cr,
        sy * sp * cr - cy * sr,
        -sp,
        cp * sr,
        cp * cr,
    )
}

/// `∂R/∂yaw`, `∂R/∂pitch`, `∂R/∂roll` of eq. 2.18.
#[inline]
pub fn rotation_ypr_derivatives(yaw: f64, pitch: f64, roll: f64) -> [Mat3; 3] {
    let ([sy, sp, sr], [cy, cp, cr]) = crate::trig::sin_cos_n([yaw, pitch, roll]);
    [
        Mat3::new(
            -sy * cp,
            -sy * sp * sr - cy * cr,
            -sy * sp * cr + cy * sr,
            cy * cp,
            cy * sp * sr - sy * cr,
            cy * sp * cr + sy * sr,
            0.0,
            0.0,
            0.0,
        ),
        Mat3::new(-cy * sp, cy * cp * sr, cy * cp * cr, -sy * sp, sy * cp * sr, sy * cp * cr, -cp, -sp * sr, -sp * cr),
        Mat3::new(
            0.0,
            cy * sp * cr + sy * sr,
            -cy * sp * sr + sy * cr,
            0.0,
            sy * sp * cr - cy * sr,
            -sy * sp * sr - cy * cr,
            0.0,
            cp * cr,
            -cp * sr,
        ),
    ]
}

/// Matrix → (yaw, pitch, roll). While cos pitch ≥ [`YPR_LOCK_COS`] by
/// tutorial eq. 2.20 and 2.22 directly: atan2 of the given entries, within an
/// ulp or two (MRPT's form); within 1e-3 of the lock through Shepperd's
/// quaternion and the half-angle formulas (errata N4: eq. 2.20–2.23 lose
/// yaw∓roll there for noisy input), accurate as a rotation. Yaw and roll in
/// (−π, π], pitch in [−π/2, π/2].
#[inline(always)]
pub fn ypr_from_rotation(m: &Mat3) -> [f64; 3] {
    let s = -m[(2, 0)];
    let c = (m[(0, 0)] * m[(0, 0)] + m[(1, 0)] * m[(1, 0)]).sqrt();
    if c >= YPR_LOCK_COS {
        return [
            crate::trig::atan2(m[(1, 0)], m[(0, 0)]),
            crate::trig::atan2(s, c),
            crate::trig::atan2(m[(2, 1)], m[(2, 2)]),
        ];
    }
    Quaternion::from_rotation_matrix(m).rpy()
}

/// `E(yaw, R)`, the map from (yaw, pitch, roll) rates to the world-frame angular
/// velocity of `R = Rz(yaw)·Ry(pitch)·Rx(roll)`: columns `ẑ`, `Rz(yaw)·ŷ`, `R·x̂`
/// (∂R/∂yaw = \[ẑ\]×R, ∂R/∂pitch = [Rz ŷ]×R, ∂R/∂roll = [R x̂]×R); the yaw given
/// as `(sin, cos)`.
#[inline]
pub fn euler_rate_matrix((sy, cy): (f64, f64), rot: &Mat3) -> Mat3 {
    Mat3::new(
        0.0,
        -sy,
        rot[(0, 0)], //
        0.0,
        cy,
        rot[(1, 0)], //
        1.0,
        0.0,
        rot[(2, 0)],
    )
}

/// `E⁻¹` at the angles of `rot` (those of [`ypr_from_rotation`]), from its first
/// column without trigonometry: rows `(cy·tan p, sy·tan p, 1)`, `(−sy, cy, 0)`,
/// `(cy, sy, 0)/cos p`. `None` within the lock zone `|R₃₁| ≥ YPR_DIRECT_BELOW`,
/// where the entries grow as 1/cos(pitch) and the caller takes the quaternion
/// route instead.
#[inline]
pub fn euler_rate_inverse(rot: &Mat3) -> Option<Mat3> {
    let sp = -rot[(2, 0)];
    if sp.abs() >= YPR_DIRECT_BELOW {
        return None;
    }
    let (c0, c1) = (rot[(0, 0)], rot[(1, 0)]);
    let cp = (c0 * c0 + c1 * c1).sqrt();
    let (cy, sy) = (c0 / cp, c1 / cp);
    let tp = sp / cp;
    Some(Mat3::new(
        cy * tp,
        sy * tp,
        1.0, //
        -sy,
        cy,
        0.0, //
        cy / cp,
        sy / cp,
        0.0,
    ))
}

#[cfg(test)]
mod wrap_tests {
    use super::wrap_to_pi;
    use std::f64::consts::PI;

    /// MRPT's `wrapToPi` as written: `fmod(a + π, 2π)`, + 2π if negative, − π.
    fn mrpt_wrap(a: f64) -> f64 {
        let b = a + PI;
        let mut w = b % (2.0 * PI);
        if b < 0.0 {
            w += 2.0 * PI;
        }
        w - PI
    }

    #[test]
    fn fast_paths_are_fmod_bit_for_bit() {
        let mut cases = vec![0.0, -0.0, 1e-300, -1e300, 1e300, f64::MAX, -f64::MAX];
        for k in -8..=8 {
            let c = k as f64 * PI;
            for d in [c, c.next_up(), c.next_down(), c.next_up().next_up(), c.next_down().next_down()] {
                cases.extend([d, d - PI, d + PI]);
            }
        }
        let mut s = 0x2545F4914F6CDD1Du64;
        for _ in 0..100_000 {
            s ^= s << 13;
            s ^= s >> 7;
            s ^= s << 17;
            cases.push(((s >> 11) as f64 / (1u64 << 53) as f64 - 0.5) * 60.0);
        }
        for a in cases {
            assert_eq!(wrap_to_pi(a).to_bits(), mrpt_wrap(a).to_bits(), "{a:e}");
        }
    }
}
