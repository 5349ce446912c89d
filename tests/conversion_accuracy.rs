//! The accuracy contract of the conversions and pose operations, against the
//! 80-digit references of `scripts/conversion_reference.py`
//! (`tests/data/conversion_reference.txt`): every conversion within 4 ulp of
//! the exact result relative to the largest magnitude of its output, every
//! composite pose operation within 8 ulp (rotation and translation measured
//! each against its own largest magnitude), angles compared modulo 2π, and
//! angles judged as the rotation they make where they are ill-conditioned
//! (|cos pitch| < 1e-3). Prints the per-function table; with
//! `RIGID_ACCURACY_TABLE=<file>` also writes it as markdown rows
//! (`scripts/accuracy.sh` writes docs/accuracy.md from them).

use rigid::ffi::interpolation::*;
use rigid::ffi::pose3d::*;
use rigid::ffi::pose3d_quat::*;
use rigid::ffi::quaternion::*;
use rigid::ffi::status::rigid_status::*;
use rigid::ffi::{rigid_point3d, rigid_pose3d, rigid_pose3d_quat, rigid_quaternion};
use std::collections::BTreeMap;
use std::f64::consts::{PI, TAU};
use std::ptr::null_mut;

const DATA: &str = include_str!("data/conversion_reference.txt");

/// The ulp of the largest magnitude `m` (of a normal double; 0 has the
/// smallest subnormal's, so any error there counts).
fn ulp(m: f64) -> f64 {
    if m == 0.0 {
        return 5e-324;
    }
    // 2^(e − 52) from its bits: for a subnormal or near-subnormal m the
    // exponent field is 1 and the ulp is the smallest subnormal's multiple.
    let e = (m.to_bits() >> 52) & 0x7ff;
    if e > 52 { f64::from_bits((e - 52) << 52) } else { f64::from_bits(1 << e.saturating_sub(1)) }
}

/// max |a − r| in ulp of max |r|.
fn ulps(a: &[f64], r: &[f64]) -> f64 {
    let m = r.iter().fold(0.0f64, |m, v| m.max(v.abs()));
    a.iter().zip(r).map(|(x, y)| (x - y).abs()).fold(0.0, f64::max) / ulp(m)
}

/// The same for angles: differences wrapped to (−π, π].
fn angle_ulps(a: &[f64], r: &[f64]) -> f64 {
    let m = r.iter().fold(0.0f64, |m, v| m.max(v.abs()));
    let wrap = |d: f64| {
        if d > PI {
            d - TAU
        } else if d <= -PI {
            d + TAU
        } else {
            d
        }
    };
    a.iter().zip(r).map(|(x, y)| wrap(x - y).abs()).fold(0.0, f64::max) / ulp(m)
}

/// Quaternions equal up to sign (q and −q are one rotation).
fn quat_ulps(a: &[f64], r: &[f64]) -> f64 {
    let neg: Vec<f64> = a.iter().map(|v| -v).collect();
    ulps(a, r).min(ulps(&neg, r))
}

fn pose(rot: &[f64], t: &[f64]) -> rigid_pose3d {
    let mut p = rigid_pose3d::default();
    assert_eq!(
        // SAFETY: every pointer is to a live local value or buffer of the size the function documents.
        unsafe { rigid_pose3d_from_rotation_and_translation(rot.as_ptr(), t.as_ptr(), &mut p) },
        RIGID_STATUS_OK
    );
    p
}

fn quat(v: &[f64]) -> rigid_quaternion {
    rigid_quaternion { qr: v[0], qx: v[1], qy: v[2], qz: v[3] }
}

/// Angles judged against the exact result, or as the rotation they make where
/// they are ill-conditioned (|cos pitch| < 1e-3): then the largest entry of
/// R(angles) − R (≈ the angle between the two rotations), in ulp of the
/// largest exact angle, R(angles) evaluated in double (≤ 2 ulp of 1).
fn ypr_error(ypr: [f64; 3], exact: &[f64], rot: &[f64]) -> (f64, bool) {
    if exact[1].cos().abs() < 1e-3 {
        let m = rigid::ypr::rotation_from_ypr(ypr[0], ypr[1], ypr[2]);
        let d = (0..9).map(|k| (m[(k / 3, k % 3)] - rot[k]).abs()).fold(0.0, f64::max);
        let big = exact[..3].iter().fold(0.0f64, |m, v| m.max(v.abs()));
        (d / ulp(big), true)
    } else {
        (angle_ulps(&ypr, exact), false)
    }
}

/// The outputs of `op` on `x` and their error in ulp: (error, judged as a rotation).
fn evaluate(op: &str, x: &[f64], r: &[f64]) -> Vec<(&'static str, f64)> {
    let p3 = |v: &[f64]| rigid_point3d { x: v[0], y: v[1], z: v[2] };
    // SAFETY: every pointer is to a live local value or buffer of the size the function documents, or NULL.
    unsafe {
        match op {
            "q2ypr" => {
                let (mut ro, mut pi, mut ya) = (0.0, 0.0, 0.0);
                assert_eq!(
                    rigid_quaternion_rpy_and_jacobian(&quat(x), &mut ro, &mut pi, &mut ya, null_mut()),
                    RIGID_STATUS_OK
                );
                let (e, judged) = ypr_error([ya, pi, ro], &r[..3], &r[3..]);
                vec![(if judged { "q → yaw, pitch, roll (as R, cos p < 1e-3)" } else { "q → yaw, pitch, roll" }, e)]
            }
            "ypr2q" => {
                let q = rigid::Quaternion::from_ypr(x[0], x[1], x[2], None);
                vec![("yaw, pitch, roll → q", ulps(&q.to_array(), r))]
            }
            "ypr2R" => {
                let m = rigid::ypr::rotation_from_ypr(x[0], x[1], x[2]);
                let got: Vec<f64> = (0..3).flat_map(|i| (0..3).map(move |j| m[(i, j)])).collect();
                vec![("yaw, pitch, roll → R", ulps(&got, r))]
            }
            "R2ypr" => {
                let p = pose(x, &[0.0; 3]);
                let mut a = [0.0; 3];
                assert_eq!(rigid_pose3d_get_yaw_pitch_roll(&p, &mut a[0], &mut a[1], &mut a[2]), RIGID_STATUS_OK);
                let (e, judged) = ypr_error(a, &r[..3], &r[3..]);
                vec![(if judged { "R → yaw, pitch, roll (as R, cos p < 1e-3)" } else { "R → yaw, pitch, roll" }, e)]
            }
            "q2R" => {
                let mut m = [0.0; 9];
                assert_eq!(rigid_quaternion_rotation_matrix(&quat(x), m.as_mut_ptr()), RIGID_STATUS_OK);
                vec![("q → R", ulps(&m, r))]
            }
            "R2q" => {
                let mut q = quat(&[0.0; 4]);
                assert_eq!(rigid_quaternion_from_rotation_matrix(x.as_ptr(), &mut q), RIGID_STATUS_OK);
                vec![("R → q", quat_ulps(&[q.qr, q.qx, q.qy, q.qz], r))]
            }
            "compose" => {
                let (a, b) = (pose(&x[..9], &x[9..12]), pose(&x[12..21], &x[21..24]));
                let mut o = rigid_pose3d::default();
                assert_eq!(rigid_pose3d_compose_from(&a, &b, &mut o), RIGID_STATUS_OK);
                vec![("pose ⊕ pose: R", ulps(&o.rot, &r[..9])), ("pose ⊕ pose: t", ulps(&[o.x, o.y, o.z], &r[9..]))]
            }
            "inverse" => {
                let mut o = rigid_pose3d::default();
                assert_eq!(rigid_pose3d_inverse(&pose(&x[..9], &x[9..12]), &mut o), RIGID_STATUS_OK);
                vec![("pose⁻¹: R", ulps(&o.rot, &r[..9])), ("pose⁻¹: t", ulps(&[o.x, o.y, o.z], &r[9..]))]
            }
            "point" => {
                let mut g = rigid_point3d::default();
                let p = pose(&x[..9], &x[9..12]);
                assert_eq!(
                    rigid_pose3d_compose_point(&p, &p3(&x[12..]), &mut g, null_mut(), null_mut(), null_mut(), 0),
                    RIGID_STATUS_OK
                );
                vec![("pose ⊕ point", ulps(&[g.x, g.y, g.z], r))]
            }
            "invpoint" => {
                let mut l = rigid_point3d::default();
                let p = pose(&x[..9], &x[9..12]);
                assert_eq!(
                    rigid_pose3d_inverse_compose_point(&p, &p3(&x[12..]), &mut l, null_mut(), null_mut(), null_mut()),
                    RIGID_STATUS_OK
                );
                vec![("point ⊖ pose", ulps(&[l.x, l.y, l.z], r))]
            }
            "qcompose" => {
                let rec =
                    |v: &[f64]| rigid_pose3d_quat { x: v[0], y: v[1], z: v[2], qr: v[3], qx: v[4], qy: v[5], qz: v[6] };
                let mut o = rigid_pose3d_quat::default();
                assert_eq!(rigid_pose3d_quat_compose_from(&rec(&x[..7]), &rec(&x[7..]), &mut o), RIGID_STATUS_OK);
                vec![
                    ("quat pose ⊕ quat pose: t", ulps(&[o.x, o.y, o.z], &r[..3])),
                    ("quat pose ⊕ quat pose: q", quat_ulps(&[o.qr, o.qx, o.qy, o.qz], &r[3..])),
                ]
            }
            "qpoint" => {
                let p = rigid_pose3d_quat { x: x[0], y: x[1], z: x[2], qr: x[3], qx: x[4], qy: x[5], qz: x[6] };
                let mut g = rigid_point3d::default();
                assert_eq!(
                    rigid_pose3d_quat_compose_point(&p, &p3(&x[7..]), &mut g, null_mut(), null_mut()),
                    RIGID_STATUS_OK
                );
                vec![("quat pose ⊕ point", ulps(&[g.x, g.y, g.z], r))]
            }
            "slerp" => {
                let mut q = quat(&[0.0; 4]);
                assert_eq!(rigid_quaternion_slerp(&quat(&x[..4]), &quat(&x[4..8]), x[8], &mut q), RIGID_STATUS_OK);
                vec![("slerp(q0, q1, t)", ulps(&[q.qr, q.qx, q.qy, q.qz], r))]
            }
            other => panic!("unknown op {other}"),
        }
    }
}

/// The contract: 4 ulp for a conversion, 8 for a composite pose operation
/// (and an interpolation).
fn bound(name: &str) -> f64 {
    if name.contains('⊕') || name.contains('⊖') || name.contains('⁻') || name.starts_with("slerp") {
        8.0
    } else {
        4.0
    }
}

#[test]
fn conversions_and_pose_operations_meet_the_ulp_contract() {
    let mut table: BTreeMap<&str, (usize, f64, String)> = BTreeMap::new();
    for line in DATA.lines().filter(|l| !l.starts_with('#')) {
        let (head, out) = line.split_once(" | ").expect("`op inputs | outputs`");
        let mut it = head.split(' ');
        let op = it.next().unwrap();
        let x: Vec<f64> = it.map(|v| v.parse().unwrap()).collect();
        let r: Vec<f64> = out.split(' ').map(|v| v.parse().unwrap()).collect();
        for (name, e) in evaluate(op, &x, &r) {
            let row = table.entry(name).or_insert((0, 0.0, String::new()));
            row.0 += 1;
            if e > row.1 {
                row.1 = e;
                row.2 = head.to_string();
            }
        }
    }
    let mut rows = String::new();
    for (name, (n, worst, at)) in &table {
        println!("{name:48} {n:5} cases  worst {worst:5.2} ulp  (bound {})", bound(name));
        if std::env::var("RIGID_ACCURACY_WORST").is_ok() {
            println!("    at {at}");
        }
        rows.push_str(&format!("| {name} | {n} | {worst:.2} | {} |\n", bound(name)));
    }
    if let Ok(path) = std::env::var("RIGID_ACCURACY_TABLE") {
        std::fs::write(path, rows).unwrap();
    }
    let failures: Vec<_> = table.iter().filter(|(name, row)| row.1 > bound(name)).collect();
    assert!(failures.is_empty(), "beyond the contract: {failures:#?}");
}
