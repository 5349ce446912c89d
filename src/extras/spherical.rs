//! Spherical coordinates of a point seen from a pose (MRPT
//! `CPose3D::sphericalCoordinates`, `CPose3DQuat::sphericalCoordinates`), and
//! MRPT's `isHorizontal`.
#![forbid(unsafe_code)]

use crate::pose3d::Pose3D;
use crate::scale::{euclidean_norm, norm3};
use crate::ypr::wrap_to_pi;
use crate::{Mat3, Vec3};
use core::f64::consts::PI;

/// `(range, yaw, pitch)` of the local point `l`: range = ‖l‖, yaw =
/// atan2(ly, lx) (0 on the z axis), pitch = −atan2(lz, √(lx² + ly²)) (0 at
/// the origin), as MRPT's, whose `−asin(lz/range)` loses digits near ±90°.
pub fn range_yaw_pitch(l: &Vec3) -> [f64; 3] {
    let range = norm3(l);
    let yaw = if l.x != 0.0 || l.y != 0.0 { crate::trig::atan2(l.y, l.x) } else { 0.0 };
    let pitch = if range != 0.0 { -crate::trig::atan2(l.z, euclidean_norm(&[l.x, l.y])) } else { 0.0 };
    [range, yaw, pitch]
}

/// ∂(range, yaw, pitch)/∂l (3x3): rows `lᵀ/r`, `(−ly, lx, 0)/ρ²`,
/// `(lx·lz, ly·lz, −ρ²)/(ρ r²)` (ρ = √(lx² + ly²)); `None` on the z axis
/// (ρ = 0, where yaw has no derivative; MRPT divides by zero).
pub fn range_yaw_pitch_jacobian(l: &Vec3) -> Option<Mat3> {
    let rho2 = l.x * l.x + l.y * l.y;
    if rho2 == 0.0 {
        return None;
    }
    let r2 = rho2 + l.z * l.z;
    let (r, rho) = (r2.sqrt(), rho2.sqrt());
    let k = 1.0 / (rho * r2);
    Some(Mat3::new(l.x / r, l.y / r, l.z / r, -l.y / rho2, l.x / rho2, 0.0, l.x * l.z * k, l.y * l.z * k, -rho / r2))
}

/// MRPT `CPose3D::isHorizontal(tolerance)`: pitch within `tolerance` of 0 or
/// ±π, and roll within it of 0 or ±π (the angles of
/// [`Pose3D::yaw_pitch_roll`]).
pub fn is_horizontal(p: &Pose3D, tolerance: f64) -> bool {
    is_horizontal_angles(&p.yaw_pitch_roll(), tolerance)
}

/// [`is_horizontal`] of the pose's angles `[yaw, pitch, roll]`.
#[inline]
pub fn is_horizontal_angles(&[_, pitch, roll]: &[f64; 3], tolerance: f64) -> bool {
    (pitch.abs() <= tolerance || PI - pitch.abs() <= tolerance)
        && (roll.abs() <= tolerance || wrap_to_pi(roll - PI).abs() <= tolerance)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn jacobian_against_central_differences() {
        let mut s = 0x9E3779B97F4A7C15u64;
        let mut u = || {
            s ^= s << 13;
            s ^= s >> 7;
            s ^= s << 17;
            (s >> 11) as f64 / (1u64 << 53) as f64 * 10.0 - 5.0
        };
        for _ in 0..1000 {
            let l = Vec3::new(u(), u(), u());
            let j = range_yaw_pitch_jacobian(&l).unwrap();
            for c in 0..3 {
                let h = 1e-6 * l[c].abs().max(1.0);
                let (mut a, mut b) = (l, l);
                a[c] += h;
                b[c] -= h;
                let (fa, fb) = (range_yaw_pitch(&a), range_yaw_pitch(&b));
                for r in 0..3 {
                    // yaw across its cut at ±π: the difference wrapped.
                    let d = if r == 1 { wrap_to_pi(fa[r] - fb[r]) } else { fa[r] - fb[r] };
                    let fd = d / (2.0 * h);
                    assert!((fd - j[(r, c)]).abs() <= 1e-6 * (1.0 + j[(r, c)].abs()), "{l} {r} {c}");
                }
            }
        }
        assert!(range_yaw_pitch_jacobian(&Vec3::new(0.0, 0.0, 2.0)).is_none());
        assert_eq!(range_yaw_pitch(&Vec3::zeros()), [0.0, 0.0, 0.0]);
        // Straight up: pitch −π/2 exactly; MRPT's asin gives the same there.
        assert_eq!(range_yaw_pitch(&Vec3::new(0.0, 0.0, 3.0))[2], -PI / 2.0);
    }
}
