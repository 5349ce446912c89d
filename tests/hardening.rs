//! One regression test per class of the hardening issue: the ends of the
//! double range, overflow, large rotation vectors, values that used to get
//! in, batch counts and overlaps, singular bands, scale-free covariance
//! checks and the zero-initialized pose. (The documented status lists are
//! proven by the `abi_contract` ctest, which drives every export.)
#![allow(clippy::missing_safety_doc)]

use rigid::ffi::batch::*;
use rigid::ffi::camera::{rigid_pinhole, rigid_pinhole_project};
use rigid::ffi::manifold::rigid_pose3d_quat_manifold_plus;
use rigid::ffi::matrix::rigid_kronecker;
use rigid::ffi::pdf_types::*;
use rigid::ffi::pose3d::*;
use rigid::ffi::pose3d_pdf::*;
use rigid::ffi::pose3d_quat::*;
use rigid::ffi::pose3d_quat_pdf::rigid_pose3d_quat_pdf_gaussian_from_pose3d_pdf_gaussian;
use rigid::ffi::quaternion::*;
use rigid::ffi::se3::*;
use rigid::ffi::so3::*;
use rigid::ffi::status::rigid_status::*;
use rigid::ffi::{rigid_point3d, rigid_pose3d, rigid_pose3d_quat, rigid_quaternion};
use std::f64::consts::{PI, TAU};
use std::ptr::{null, null_mut};

const SENTINEL: f64 = -7.25;

fn q(r: f64, x: f64, y: f64, z: f64) -> rigid_quaternion {
    rigid_quaternion { qr: r, qx: x, qy: y, qz: z }
}

/// The rotation matrix of q/‖q‖ computed apart: q divided by its largest
/// component (exact enough: one rounding per component), then normalized.
fn expected_rotation(q: &rigid_quaternion) -> [f64; 9] {
    let a = [q.qr, q.qx, q.qy, q.qz];
    let m = a.iter().fold(0.0f64, |m, v| m.max(v.abs()));
    let a = a.map(|v| v / m);
    let n = a.iter().map(|v| v * v).sum::<f64>().sqrt();
    let [r, x, y, z] = a.map(|v| v / n);
    [
        1.0 - 2.0 * (y * y + z * z),
        2.0 * (x * y - r * z),
        2.0 * (x * z + r * y),
        2.0 * (x * y + r * z),
        1.0 - 2.0 * (x * x + z * z),
        2.0 * (y * z - r * x),
        2.0 * (x * z - r * y),
        2.0 * (y * z + r * x),
        1.0 - 2.0 * (x * x + y * y),
    ]
}

fn pose(x: f64, y: f64, z: f64, ypr: [f64; 3]) -> rigid_pose3d {
    let mut p = rigid_pose3d::default();
    assert_eq!(
        // SAFETY: every pointer is to a live local value.
        unsafe { rigid_pose3d_from_xyz_yaw_pitch_roll(x, y, z, ypr[0], ypr[1], ypr[2], &mut p) },
        RIGID_STATUS_OK
    );
    p
}

#[test]
fn quaternions_at_the_ends_of_the_double_range_are_rotations() {
    let m = f64::MAX;
    let cases = [
        q(m, 0.0, 0.0, 0.0),
        q(-m, m, -m, m),
        q(1.3e308, 1e308, 0.0, -2e307),
        q(5e-324, 0.0, 0.0, 0.0),
        q(0.0, 5e-324, 5e-324, 0.0),
        q(8e-309, -3e-309, 1e-320, 2e-309),
        q(1e-200, 3e-201, 0.0, 1e-199),
        q(-0.3, 1e-310, 0.9, 1e300),
    ];
    for c in cases {
        let (mut rot, mut n, mut pt) = ([0.0; 9], q(0.0, 0.0, 0.0, 0.0), rigid_point3d::default());
        // SAFETY: every pointer is to a live local value or buffer of the size the function documents.
        unsafe {
            assert_eq!(rigid_quaternion_rotation_matrix(&c, rot.as_mut_ptr()), RIGID_STATUS_OK, "{c:?}");
            assert_eq!(rigid_quaternion_normalize(&c, &mut n), RIGID_STATUS_OK, "{c:?}");
            let p = rigid_point3d { x: 1.0, y: -2.0, z: 3.0 };
            assert_eq!(rigid_quaternion_rotate_point(&c, &p, &mut pt), RIGID_STATUS_OK, "{c:?}");
            let (mut r, mut pi, mut y, mut j) = (0.0, 0.0, 0.0, [0.0; 12]);
            assert_eq!(rigid_quaternion_rpy_and_jacobian(&c, &mut r, &mut pi, &mut y, j.as_mut_ptr()), RIGID_STATUS_OK);
            assert!(j.iter().all(|v| v.is_finite()));
            let mut qp = rigid_pose3d_quat::default();
            assert_eq!(rigid_pose3d_quat_from_xyz_quaternion(1.0, 2.0, 3.0, &c, &mut qp), RIGID_STATUS_OK, "{c:?}");
            let mut w = [SENTINEL; 3];
            assert_eq!(rigid_quaternion_ln(&c, w.as_mut_ptr()), RIGID_STATUS_OK, "{c:?}");
            assert!(w.iter().all(|v| v.is_finite()));
            let raw = rigid_pose3d_quat { x: 1.0, y: 2.0, z: 3.0, qr: c.qr, qx: c.qx, qy: c.qy, qz: c.qz };
            let mut o = rigid_pose3d_quat::default();
            assert_eq!(rigid_pose3d_quat_compose_from(&raw, &raw, &mut o), RIGID_STATUS_OK, "{c:?}");
            assert_eq!(rigid_pose3d_quat_inverse(&raw, &mut o), RIGID_STATUS_OK, "{c:?}");
            let mut p3 = rigid_pose3d::default();
            assert_eq!(rigid_pose3d_from_pose3d_quat(&raw, &mut p3), RIGID_STATUS_OK, "{c:?}");
        }
        let e = expected_rotation(&c);
        for k in 0..9 {
            assert!((rot[k] - e[k]).abs() < 2e-15, "{c:?}: R[{k}] {} vs {}", rot[k], e[k]);
        }
        let nn = (n.qr * n.qr + n.qx * n.qx + n.qy * n.qy + n.qz * n.qz).sqrt();
        assert!((nn - 1.0).abs() < 1e-15 && n.qr >= 0.0, "{c:?}: {n:?}");
        let g = [e[0] - 2.0 * e[1] + 3.0 * e[2], e[3] - 2.0 * e[4] + 3.0 * e[5], e[6] - 2.0 * e[7] + 3.0 * e[8]];
        assert!((pt.x - g[0]).abs() < 1e-14 && (pt.y - g[1]).abs() < 1e-14 && (pt.z - g[2]).abs() < 1e-14);
    }
    // ln of (5e-324, 0, 0, 0) is the identity's.
    let mut w = [SENTINEL; 3];
    // SAFETY: every pointer is to a live local value or buffer of the size the function documents.
    assert_eq!(unsafe { rigid_quaternion_ln(&q(5e-324, 0.0, 0.0, 0.0), w.as_mut_ptr()) }, RIGID_STATUS_OK);
    assert_eq!(w, [0.0; 3]);
}

#[test]
fn products_of_valid_quaternions_normalize_at_any_magnitude() {
    let c = 0.5f64.sqrt();
    for (s, t) in [(1e150, 1e150), (1e154, 3e160), (1e-150, 1e-160), (1e300, 1e-300), (f64::MAX, f64::MAX)] {
        let (a, b) = (q(c * s, c * s, 0.0, 0.0), q(c * t, 0.0, c * t, 0.0));
        let mut o = q(0.0, 0.0, 0.0, 0.0);
        // SAFETY: every pointer is to a live local value.
        assert_eq!(unsafe { rigid_quaternion_cross_product(&a, &b, &mut o) }, RIGID_STATUS_OK, "{s:e} {t:e}");
        // (c + c i)(c + c j) = ½(1 + i + j + k), qr ≥ 0.
        for v in [o.qr, o.qx, o.qy, o.qz] {
            assert!((v - 0.5).abs() < 4e-16, "{s:e} {t:e}: {o:?}");
        }
        let pa = rigid_pose3d_quat { x: 1.0, y: 0.0, z: 0.0, qr: a.qr, qx: a.qx, qy: a.qy, qz: a.qz };
        let pb = rigid_pose3d_quat { x: 0.0, y: 1.0, z: 0.0, qr: b.qr, qx: b.qx, qy: b.qy, qz: b.qz };
        let mut out = rigid_pose3d_quat::default();
        // SAFETY: every pointer is to a live local value.
        assert_eq!(unsafe { rigid_pose3d_quat_compose_from(&pa, &pb, &mut out) }, RIGID_STATUS_OK, "{s:e} {t:e}");
        assert!((out.qr - 0.5).abs() < 4e-16 && (out.qz - 0.5).abs() < 4e-16);
    }
}

#[test]
fn rotation_vectors_beyond_1e150_are_invalid_argument_everywhere() {
    let big = [2e150, 0.0, 0.0];
    let xi = [0.0, 0.0, 0.0, 2e150, 0.0, 0.0];
    let (mut m, mut p, mut qo) =
        ([SENTINEL; 16], rigid_pose3d { x: SENTINEL, ..Default::default() }, q(SENTINEL, 0.0, 0.0, 0.0));
    let x7 = [0.0, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0];
    let mut o7 = [SENTINEL; 7];
    // SAFETY: every pointer is to a live local value or buffer of the size the function documents.
    unsafe {
        assert_eq!(rigid_quaternion_exp(big.as_ptr(), &mut qo), RIGID_STATUS_INVALID_ARGUMENT);
        assert_eq!(rigid_so3_exp(big.as_ptr(), m.as_mut_ptr()), RIGID_STATUS_INVALID_ARGUMENT);
        assert_eq!(rigid_so3_left_jacobian(big.as_ptr(), m.as_mut_ptr()), RIGID_STATUS_INVALID_ARGUMENT);
        assert_eq!(rigid_se3_exp(xi.as_ptr(), &mut p), RIGID_STATUS_INVALID_ARGUMENT);
        assert_eq!(rigid_se3_pseudo_exp(xi.as_ptr(), &mut p), RIGID_STATUS_INVALID_ARGUMENT);
        assert_eq!(rigid_se3_exp_n(xi.as_ptr(), &mut p, 1), RIGID_STATUS_INVALID_ARGUMENT);
        assert_eq!(
            rigid_pose3d_quat_manifold_plus(x7.as_ptr(), xi.as_ptr(), o7.as_mut_ptr()),
            RIGID_STATUS_INVALID_ARGUMENT
        );
        // The hat map is exact, so any finite ω.
        assert_eq!(rigid_so3_hat(big.as_ptr(), m.as_mut_ptr()), RIGID_STATUS_OK);
    }
    assert_eq!((p.x, qo.qr, o7[0]), (SENTINEL, SENTINEL, SENTINEL));
    // Just inside the range: unit results, the angle reduced by libm exactly.
    let edge = [0.99e150 / 3f64.sqrt(); 3];
    // SAFETY: every pointer is to a live local value.
    assert_eq!(unsafe { rigid_quaternion_exp(edge.as_ptr(), &mut qo) }, RIGID_STATUS_OK);
    let n = qo.qr * qo.qr + qo.qx * qo.qx + qo.qy * qo.qy + qo.qz * qo.qz;
    assert!((n - 1.0).abs() < 1e-15, "{qo:?}");
}

/// The Jacobians in the raw 7 numbers of a quaternion pose, where the
/// reader rescales a quaternion beyond the normal range by a power of two:
/// still the derivative in the raw q (its columns 1/s those at unit scale),
/// not in the rescaled one. Or NOT_REPRESENTABLE where that derivative is
/// beyond the double range.
#[test]
fn raw_quaternion_jacobians_at_the_ends_of_the_range() {
    use rigid::ffi::pose3d_quat_pdf::{
        rigid_pose3d_quat_pdf_inverse_jacobian, rigid_pose3d_quat_pdf_jacobians_pose_composition,
    };
    use rigid::ffi::spherical::rigid_pose3d_quat_spherical_coordinates;
    use rigid::ffi::uncertainty::rigid_pose3d_quat_to_pose3d_jacobian;
    let q = [0.6, 0.48, 0.0, 0.64];
    let pose = |s: f64, t: [f64; 3]| rigid_pose3d_quat {
        x: t[0],
        y: t[1],
        z: t[2],
        qr: q[0] * s,
        qx: q[1] * s,
        qy: q[2] * s,
        qz: q[3] * s,
    };
    let l = rigid_point3d { x: 0.5, y: -1.0, z: 2.0 };
    // Each export's Jacobian, row-major, and its number of columns.
    // SAFETY: every pointer is to a live local value or buffer of the size the function documents, or NULL.
    let jacobians = |s: f64| unsafe {
        let (p, u) = (pose(s, [1.0, 2.0, 3.0]), pose(1.0, [0.3, -0.2, 0.1]));
        let (mut g, mut r) = (rigid_point3d::default(), [0.0; 3]);
        let mut out: Vec<(&str, Vec<f64>, rigid::ffi::status::rigid_status)> = Vec::new();
        let mut j = vec![0.0; 21];
        let st = rigid_pose3d_quat_compose_point(&p, &l, &mut g, null_mut(), j.as_mut_ptr());
        out.push(("compose_point", j, st));
        let mut j = vec![0.0; 21];
        let st = rigid_pose3d_quat_inverse_compose_point(&p, &l, &mut g, null_mut(), j.as_mut_ptr());
        out.push(("inverse_compose_point", j, st));
        let mut j = vec![0.0; 21];
        let st = rigid_pose3d_quat_spherical_coordinates(
            &p,
            &l,
            &mut r[0],
            &mut r[1],
            &mut r[2],
            null_mut(),
            j.as_mut_ptr(),
        );
        out.push(("spherical_coordinates", j, st));
        let (mut jx, mut ju) = (vec![0.0; 49], vec![0.0; 49]);
        let st = rigid_pose3d_quat_pdf_jacobians_pose_composition(&p, &u, jx.as_mut_ptr(), ju.as_mut_ptr(), null_mut());
        out.push(("pdf_jacobians_pose_composition", jx, st));
        let mut j = vec![0.0; 49];
        let st = rigid_pose3d_quat_pdf_inverse_jacobian(&p, j.as_mut_ptr());
        out.push(("pdf_inverse_jacobian", j, st));
        let mut j = vec![0.0; 42];
        let st = rigid_pose3d_quat_to_pose3d_jacobian(&p, j.as_mut_ptr());
        out.push(("to_pose3d_jacobian", j, st));
        out
    };
    let unit = jacobians(1.0);
    for s in [2.0, 1e100, 1e160, 1e-160, 1e300, 1e-300] {
        for ((name, j, st), (_, j1, _)) in jacobians(s).iter().zip(&unit) {
            assert_eq!(*st, RIGID_STATUS_OK, "{name} at {s:e}");
            // The quaternion's columns 3..7 of each row of 7 scale by 1/s;
            // each entry within 1e-14 of the largest of its kind.
            let is_q = |k: usize| k % 7 >= 3;
            let largest =
                |q: bool| j1.iter().enumerate().filter(|(k, _)| is_q(*k) == q).fold(0.0f64, |m, (_, v)| m.max(v.abs()));
            let (mq, mt) = (largest(true) / s, largest(false));
            for (k, (a, b)) in j.iter().zip(j1).enumerate() {
                let (want, m) = if is_q(k) { (b / s, mq) } else { (*b, mt) };
                assert!((a - want).abs() <= 1e-14 * m, "{name} at {s:e}, entry {k}: {a:e}, want {want:e}");
            }
        }
    }
    // A derivative of 1/‖q‖ ≈ 10³²³: beyond the double range.
    assert_eq!(jacobians(5e-324)[0].2, RIGID_STATUS_NOT_REPRESENTABLE);
    // The first pose is converted before the next argument is read, as
    // before the exponent was kept: its status comes first.
    let bad = pose(1.0, [f64::NAN, 0.0, 0.0]);
    let (mut r, mut j) = ([0.0; 3], [0.0; 49]);
    // SAFETY: every pointer is to a live local value or buffer of the size the function documents, or NULL.
    unsafe {
        assert_eq!(
            rigid_pose3d_quat_spherical_coordinates(
                &bad,
                null(),
                &mut r[0],
                &mut r[1],
                &mut r[2],
                null_mut(),
                null_mut()
            ),
            RIGID_STATUS_NON_FINITE
        );
        assert_eq!(
            rigid_pose3d_quat_pdf_jacobians_pose_composition(&bad, null(), j.as_mut_ptr(), j.as_mut_ptr(), null_mut()),
            RIGID_STATUS_NON_FINITE
        );
    }
}

#[test]
fn overflow_is_not_representable_and_writes_nothing() {
    let p = pose(1e308, 0.0, 0.0, [0.0; 3]);
    let l = rigid_point3d { x: 1e308, y: 0.0, z: 0.0 };
    let mut o = rigid_point3d { x: SENTINEL, y: SENTINEL, z: SENTINEL };
    let mut j = [SENTINEL; 18];
    // SAFETY: every pointer is to a live local value or buffer of the size the function documents, or NULL.
    unsafe {
        assert_eq!(
            rigid_pose3d_compose_point(&p, &l, &mut o, null_mut(), null_mut(), null_mut(), 0),
            RIGID_STATUS_NOT_REPRESENTABLE
        );
        assert_eq!(
            rigid_pose3d_compose_point(&p, &l, &mut o, null_mut(), j.as_mut_ptr(), null_mut(), 0),
            RIGID_STATUS_NOT_REPRESENTABLE
        );
        let huge = rigid_pose3d { rot: [1e308, 0.0, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0, 1.0], ypr_cached: 0, ..p };
        assert_eq!(rigid_pose3d_rotate_vector(&huge, &l, &mut o), RIGID_STATUS_NOT_REPRESENTABLE);
        let mut pose_out = rigid_pose3d { x: SENTINEL, ..Default::default() };
        assert_eq!(rigid_pose3d_compose_from(&huge, &huge, &mut pose_out), RIGID_STATUS_NOT_REPRESENTABLE);
        let far = pose(-1e308, 0.0, 0.0, [0.0; 3]);
        assert_eq!(rigid_pose3d_inverse_compose_from(&far, &p, &mut pose_out), RIGID_STATUS_NOT_REPRESENTABLE);
        // A batch checks every pair before it writes the first.
        let a = [pose(1.0, 2.0, 3.0, [0.1, 0.2, 0.3]), huge];
        let mut outs = [pose_out; 2];
        assert_eq!(
            rigid_pose3d_compose_from_n(a.as_ptr(), a.as_ptr(), outs.as_mut_ptr(), 2),
            RIGID_STATUS_NOT_REPRESENTABLE
        );
        assert_eq!(outs[0].x, SENTINEL);
        let cam = rigid_pinhole { fx: 500.0, fy: 500.0, cx: 320.0, cy: 240.0 };
        let mut px = [SENTINEL; 2];
        let tiny_z = rigid_point3d { x: 1.0, y: 1.0, z: 5e-324 };
        assert_eq!(
            rigid_pinhole_project(&cam, &tiny_z, px.as_mut_ptr(), null_mut(), null_mut()),
            RIGID_STATUS_NOT_REPRESENTABLE
        );
        let (a2, b2, mut k) = ([1e200; 4], [1e200; 4], [SENTINEL; 16]);
        assert_eq!(
            rigid_kronecker(a2.as_ptr(), 2, 2, b2.as_ptr(), 2, 2, k.as_mut_ptr()),
            RIGID_STATUS_NOT_REPRESENTABLE
        );
        assert_eq!(k, [SENTINEL; 16]);
    }
    assert_eq!((o.x, o.y, o.z), (SENTINEL, SENTINEL, SENTINEL));
    assert_eq!(j, [SENTINEL; 18]);
}

/// Within `ulps` ulp of the largest magnitude of `want`.
fn near(got: [f64; 3], want: [f64; 3], ulps: f64) -> bool {
    let m = want.iter().fold(0.0f64, |m, v| m.max(v.abs()));
    got.iter().zip(want).all(|(g, w)| (g - w).abs() <= ulps * m * f64::EPSILON)
}

#[test]
fn rotations_by_a_quaternion_that_overflow_midway_are_representable() {
    let xyz = |p: rigid_point3d| [p.x, p.y, p.z];
    let mut o = rigid_point3d::default();
    // SAFETY: every pointer is to a live local value.
    unsafe {
        // Half a turn of a point near DBL_MAX: the plain formula's p + 2(u×(u×p))
        // passes through −2p; the result is −p exactly.
        let (half, big) = (q(0.0, 0.0, 0.0, 1.0), rigid_point3d { x: 1.5e308, y: 0.0, z: 0.0 });
        assert_eq!(rigid_quaternion_rotate_point(&half, &big, &mut o), RIGID_STATUS_OK);
        assert_eq!(xyz(o), [-1.5e308, 0.0, 0.0]);
        assert_eq!(rigid_quaternion_inverse_rotate_point(&half, &big, &mut o), RIGID_STATUS_OK);
        assert_eq!(xyz(o), [-1.5e308, 0.0, 0.0]);
        // ‖q‖ = 1e100 with ‖p‖ = 1e300: u×p is 1e400 on the way.
        let (c, s) = (0.3f64.cos(), 0.3f64.sin());
        let unit = q(c, s * 0.6, -s * 0.8, 0.0);
        let scaled = q(c * 1e100, s * 0.6e100, -s * 0.8e100, 0.0);
        let p = rigid_point3d { x: 1e300, y: -2e300, z: 3e299 };
        let mut want = rigid_point3d::default();
        for (f, name) in [
            (rigid_quaternion_rotate_point as unsafe extern "C" fn(_, _, _) -> _, "rotate"),
            (rigid_quaternion_inverse_rotate_point, "inverse rotate"),
        ] {
            assert_eq!(f(&unit, &p, &mut want), RIGID_STATUS_OK, "{name}");
            assert_eq!(f(&scaled, &p, &mut o), RIGID_STATUS_OK, "{name}");
            assert!(near(xyz(o), xyz(want), 4.0), "{name}: {o:?} against {want:?}");
        }
        // The same through the quaternion poses (the repro).
        let qp = |t: [f64; 3], q: rigid_quaternion| rigid_pose3d_quat {
            x: t[0],
            y: t[1],
            z: t[2],
            qr: q.qr,
            qx: q.qx,
            qy: q.qy,
            qz: q.qz,
        };
        let (a_unit, a_scaled) = (qp([1.0, 2.0, 3.0], unit), qp([1.0, 2.0, 3.0], scaled));
        let b = qp([1e300, -2e299, 5e299], q(1.0, 0.0, 0.0, 0.0));
        let (mut want_c, mut got_c) = (rigid_pose3d_quat::default(), rigid_pose3d_quat::default());
        assert_eq!(rigid_pose3d_quat_compose_from(&a_unit, &b, &mut want_c), RIGID_STATUS_OK);
        assert_eq!(rigid_pose3d_quat_compose_from(&a_scaled, &b, &mut got_c), RIGID_STATUS_OK);
        assert!(near([got_c.x, got_c.y, got_c.z], [want_c.x, want_c.y, want_c.z], 4.0), "{got_c:?}");
        assert_eq!(rigid_pose3d_quat_inverse_compose_from(&b, &a_unit, &mut want_c), RIGID_STATUS_OK);
        assert_eq!(rigid_pose3d_quat_inverse_compose_from(&b, &a_scaled, &mut got_c), RIGID_STATUS_OK);
        assert!(near([got_c.x, got_c.y, got_c.z], [want_c.x, want_c.y, want_c.z], 4.0), "{got_c:?}");
        let l = rigid_point3d { x: 1e300, y: 2e300, z: -1e300 };
        assert_eq!(rigid_pose3d_quat_compose_point(&a_unit, &l, &mut want, null_mut(), null_mut()), RIGID_STATUS_OK);
        assert_eq!(rigid_pose3d_quat_compose_point(&a_scaled, &l, &mut o, null_mut(), null_mut()), RIGID_STATUS_OK);
        assert!(near(xyz(o), xyz(want), 4.0), "{o:?} against {want:?}");
        let inverse = rigid_pose3d_quat_inverse_compose_point;
        assert_eq!(inverse(&a_unit, &l, &mut want, null_mut(), null_mut()), RIGID_STATUS_OK);
        assert_eq!(inverse(&a_scaled, &l, &mut o, null_mut(), null_mut()), RIGID_STATUS_OK);
        assert!(near(xyz(o), xyz(want), 4.0), "{o:?} against {want:?}");
        // A result beyond the range is still NOT_REPRESENTABLE, written nowhere.
        let beyond = rigid_point3d { x: 1.5e308, y: 1.5e308, z: 0.0 };
        let mut kept = rigid_point3d { x: SENTINEL, y: SENTINEL, z: SENTINEL };
        let eighth = q((PI / 8.0).cos(), 0.0, 0.0, (PI / 8.0).sin());
        assert_eq!(rigid_quaternion_rotate_point(&eighth, &beyond, &mut kept), RIGID_STATUS_NOT_REPRESENTABLE);
        assert_eq!(xyz(kept), [SENTINEL; 3]);
    }
}

#[test]
fn nan_angles_reserved_bits_and_sut_no_longer_get_in() {
    let p = pose(1.0, 2.0, 3.0, [0.3, -0.2, 0.1]);
    let l = rigid_point3d { x: 0.5, y: -1.0, z: 2.0 };
    let (mut a, mut b) = (rigid_point3d::default(), rigid_point3d::default());
    // Uncached angles are not read: NaN there changes nothing.
    let clean = rigid_pose3d { ypr_cached: 0, yaw: 0.0, pitch: 0.0, roll: 0.0, ..p };
    let nan = rigid_pose3d { ypr_cached: 0, yaw: f64::NAN, pitch: f64::INFINITY, roll: f64::NAN, ..p };
    let (mut ya, mut yb) = ([0.0; 3], [0.0; 3]);
    // SAFETY: every pointer is to a live local value or buffer of the size the function documents, or NULL.
    unsafe {
        assert_eq!(
            rigid_pose3d_compose_point(&clean, &l, &mut a, null_mut(), null_mut(), null_mut(), 0),
            RIGID_STATUS_OK
        );
        assert_eq!(
            rigid_pose3d_compose_point(&nan, &l, &mut b, null_mut(), null_mut(), null_mut(), 0),
            RIGID_STATUS_OK
        );
        assert_eq!(rigid_pose3d_get_yaw_pitch_roll(&clean, &mut ya[0], &mut ya[1], &mut ya[2]), RIGID_STATUS_OK);
        assert_eq!(rigid_pose3d_get_yaw_pitch_roll(&nan, &mut yb[0], &mut yb[1], &mut yb[2]), RIGID_STATUS_OK);
    }
    assert_eq!((a.x.to_bits(), a.y.to_bits(), a.z.to_bits()), (b.x.to_bits(), b.y.to_bits(), b.z.to_bits()));
    assert_eq!(ya.map(f64::to_bits), yb.map(f64::to_bits));
    assert!(yb.iter().all(|v| v.is_finite()));
    // `reserved` must be zero.
    for r in [1u32, 0x8000_0000, u32::MAX] {
        let bad = rigid_pose3d { reserved: r, ..p };
        // SAFETY: every pointer is to a live local value.
        let s = unsafe { rigid_pose3d_compose_point(&bad, &l, &mut a, null_mut(), null_mut(), null_mut(), 0) };
        assert_eq!(s, RIGID_STATUS_INVALID_ARGUMENT, "reserved {r:#x}");
        let two = [bad, bad];
        let mut out = [p; 2];
        // SAFETY: every pointer is to a live local buffer of n records.
        let s = unsafe { rigid_pose3d_compose_from_n(two.as_ptr(), two.as_ptr(), out.as_mut_ptr(), 2) };
        assert_eq!(s, RIGID_STATUS_INVALID_ARGUMENT, "reserved {r:#x} (batch)");
    }
    // A NaN SUT parameter is rejected whatever the method.
    let g = rigid_pose3d_pdf_gaussian { mean: p, cov: std::array::from_fn(|k| if k % 7 == 0 { 0.01 } else { 0.0 }) };
    let mut o7 = rigid_pose3d_quat_pdf_gaussian { mean: Default::default(), cov: [SENTINEL; 49] };
    for sut in [
        rigid_sut_parameters { alpha: f64::NAN, kappa: 0.0, beta: 2.0 },
        rigid_sut_parameters { alpha: 1e-3, kappa: f64::INFINITY, beta: 2.0 },
    ] {
        for method in [RIGID_CONVERSION_LINEAR, RIGID_CONVERSION_UNSCENTED] {
            // SAFETY: every pointer is to a live local value.
            let s = unsafe { rigid_pose3d_quat_pdf_gaussian_from_pose3d_pdf_gaussian(&g, method, &sut, &mut o7) };
            assert_eq!(s, RIGID_STATUS_NON_FINITE, "method {method}");
        }
    }
    let neg = rigid_sut_parameters { alpha: -1.0, kappa: 0.0, beta: 2.0 };
    // SAFETY: every pointer is to a live local value.
    let s =
        unsafe { rigid_pose3d_quat_pdf_gaussian_from_pose3d_pdf_gaussian(&g, RIGID_CONVERSION_LINEAR, &neg, &mut o7) };
    assert_eq!(s, RIGID_STATUS_INVALID_ARGUMENT);
    assert_eq!(o7.cov[0], SENTINEL);
}

#[test]
fn batch_counts_overlaps_and_the_empty_batch() {
    let p = pose(1.0, 2.0, 3.0, [0.3, -0.2, 0.1]);
    let mut buf = [p; 4];
    let xi = [0.1; 24];
    let mut flat = [0.0; 24];
    let mut qbuf = [rigid_pose3d_quat { qr: 1.0, ..Default::default() }; 4];
    // Counts whose byte size wraps or exceeds isize::MAX: INVALID_ARGUMENT, no
    // access. (2⁵⁷ + 1 records of 128 bytes wrap; of 56 bytes they do not,
    // so the quaternion poses start at 2⁶⁰.)
    for n in [(1usize << 57) + 1, (1 << 60) + 1, 1 << 62, usize::MAX] {
        // SAFETY: the counts are rejected before any element is read (the contract under test).
        unsafe {
            assert_eq!(
                rigid_pose3d_compose_from_n(buf.as_ptr(), buf.as_ptr(), buf.as_mut_ptr(), n),
                RIGID_STATUS_INVALID_ARGUMENT,
                "{n}"
            );
            assert_eq!(rigid_se3_exp_n(xi.as_ptr(), buf.as_mut_ptr(), n), RIGID_STATUS_INVALID_ARGUMENT, "{n}");
            assert_eq!(rigid_se3_log_n(buf.as_ptr(), flat.as_mut_ptr(), n), RIGID_STATUS_INVALID_ARGUMENT, "{n}");
            if n > (1 << 57) + 1 {
                let s = rigid_pose3d_quat_compose_from_n(qbuf.as_ptr(), qbuf.as_ptr(), qbuf.as_mut_ptr(), n);
                assert_eq!(s, RIGID_STATUS_INVALID_ARGUMENT, "{n}");
            }
        }
    }
    // n = 0 touches nothing, the count output included.
    let cam = rigid_pinhole { fx: 500.0, fy: 500.0, cx: 320.0, cy: 240.0 };
    let pts = [1.0, 2.0, 3.0, -1.0, 0.5, 4.0];
    let view = rigid_points { x: pts.as_ptr(), y: pts[1..].as_ptr(), z: pts[2..].as_ptr(), stride: 3 };
    let (mut px, mut behind) = ([SENTINEL; 4], 99usize);
    // SAFETY: every pointer is to a live local value or buffer of the size the function documents, or NULL.
    unsafe {
        assert_eq!(rigid_pinhole_project_n(&cam, 0, &view, px.as_mut_ptr(), null_mut(), &mut behind), RIGID_STATUS_OK);
        assert_eq!(behind, 99);
        // The count output may not overlap the pixels.
        let count_in_pixels = px.as_mut_ptr().cast::<usize>();
        assert_eq!(
            rigid_pinhole_project_n(&cam, 2, &view, px.as_mut_ptr(), null_mut(), count_in_pixels),
            RIGID_STATUS_INVALID_ARGUMENT
        );
        assert_eq!(rigid_pinhole_project_n(&cam, 2, &view, px.as_mut_ptr(), null_mut(), &mut behind), RIGID_STATUS_OK);
        assert_eq!(behind, 0);
    }
    // Interleaved views that share no element are legal: input stride 8 at
    // elements 0..2, output stride 16 at 3..5 of one array.
    let n = 3;
    let mut arr = vec![0.0f64; 16 * n + 8];
    for k in 0..n {
        for c in 0..3 {
            arr[8 * k + c] = (k * 3 + c) as f64 * 0.25 - 1.0;
        }
    }
    let before = arr.clone();
    let base = arr.as_mut_ptr();
    // SAFETY: both views stay inside `arr` for n points.
    unsafe {
        let vin = rigid_points { x: base, y: base.add(1), z: base.add(2), stride: 8 };
        let vout = rigid_points_mut { x: base.add(3), y: base.add(4), z: base.add(5), stride: 16 };
        assert_eq!(rigid_pose3d_compose_points(&p, n, &vin, &vout, null_mut(), null_mut()), RIGID_STATUS_OK);
        for k in 0..n {
            let l = rigid_point3d { x: before[8 * k], y: before[8 * k + 1], z: before[8 * k + 2] };
            let mut g = rigid_point3d::default();
            assert_eq!(
                rigid_pose3d_compose_point(&p, &l, &mut g, null_mut(), null_mut(), null_mut(), 0),
                RIGID_STATUS_OK
            );
            assert_eq!([arr[16 * k + 3], arr[16 * k + 4], arr[16 * k + 5]], [g.x, g.y, g.z]);
        }
        // Shifted by one element onto the input's y: shares elements.
        let vbad = rigid_points_mut { x: base.add(1), y: base.add(2), z: base.add(3), stride: 8 };
        assert_eq!(
            rigid_pose3d_compose_points(&p, n, &vin, &vbad, null_mut(), null_mut()),
            RIGID_STATUS_INVALID_ARGUMENT
        );
        // Stride 16 from element 8 meets the input's element 8 (point 1's x).
        let vmeet = rigid_points_mut { x: base.add(8), y: base.add(6), z: base.add(7), stride: 16 };
        assert_eq!(
            rigid_pose3d_compose_points(&p, n, &vin, &vmeet, null_mut(), null_mut()),
            RIGID_STATUS_INVALID_ARGUMENT
        );
    }
    let _ = null::<f64>();
}

#[test]
fn singular_bands_of_the_inverse_jacobians_and_dlog_are_honest() {
    let mut m = [SENTINEL; 36];
    let at = |t: f64| [t, 0.0, 0.0];
    // SAFETY: every pointer is to a live local value or buffer of the size the function documents.
    unsafe {
        for t in [TAU, 2.0 * TAU, TAU * (1.0 + 5e-9), TAU * (1.0 - 5e-9), 1e9] {
            assert_eq!(
                rigid_so3_left_jacobian_inverse(at(t).as_ptr(), m.as_mut_ptr()),
                RIGID_STATUS_INVALID_ARGUMENT,
                "{t}"
            );
            assert_eq!(
                rigid_so3_right_jacobian_inverse(at(t).as_ptr(), m.as_mut_ptr()),
                RIGID_STATUS_INVALID_ARGUMENT,
                "{t}"
            );
            let xi = [1.0, 2.0, 3.0, t, 0.0, 0.0];
            assert_eq!(
                rigid_se3_left_jacobian_inverse(xi.as_ptr(), m.as_mut_ptr()),
                RIGID_STATUS_INVALID_ARGUMENT,
                "{t}"
            );
        }
        assert_eq!(m[0], SENTINEL);
        // Outside the band: OK, entries below ~1e8·θ.
        for t in [TAU * (1.0 + 2e-8), TAU * (1.0 - 2e-8), PI, 3.0 * PI, 0.0] {
            assert_eq!(rigid_so3_left_jacobian_inverse(at(t).as_ptr(), m.as_mut_ptr()), RIGID_STATUS_OK, "{t}");
            assert!(m[..9].iter().all(|v| v.abs() < 1e9), "{t}: {:?}", &m[..9]);
        }
        // ∂log/∂R: singular at θ = π.
        let half_turn = [1.0, 0.0, 0.0, 0.0, -1.0, 0.0, 0.0, 0.0, -1.0];
        let mut d = [SENTINEL; 27];
        assert_eq!(rigid_so3_jacob_dlogv_dv(half_turn.as_ptr(), d.as_mut_ptr()), RIGID_STATUS_INVALID_ARGUMENT);
        let mut r = [0.0; 9];
        let w = [PI * (1.0 - 2e-8), 0.0, 0.0];
        assert_eq!(rigid_so3_exp(w.as_ptr(), r.as_mut_ptr()), RIGID_STATUS_OK);
        assert_eq!(rigid_so3_jacob_dlogv_dv(r.as_ptr(), d.as_mut_ptr()), RIGID_STATUS_OK);
        let p = pose(0.0, 0.0, 0.0, [0.0, 0.0, PI]);
        let mut d6 = [SENTINEL; 72];
        assert_eq!(rigid_se3_jacob_dlogv_dv(&p, d6.as_mut_ptr()), RIGID_STATUS_INVALID_ARGUMENT);
    }
}

#[test]
fn covariance_checks_are_scale_free() {
    let p = pose(1.0, 2.0, 3.0, [0.3, -0.2, 0.1]);
    let spd = |s: f64| std::array::from_fn(|k| s * if k % 7 == 0 { 2.0 } else { 1.0 });
    for s in [1e-310, 1e-200, 1.0, 1e200, 1e300] {
        let g = rigid_pose3d_pdf_gaussian { mean: p, cov: spd(s) };
        let mut o = rigid_pose3d::default();
        // SAFETY: every pointer is to a live local value or buffer of the size the function documents.
        let st = unsafe { rigid_pose3d_pdf_gaussian_draw_single_sample(&g, [0.0; 6].as_ptr(), &mut o) };
        assert_eq!(st, RIGID_STATUS_OK, "{s:e}·(I + 11ᵀ)");
        // The same scale with one negative eigenvalue: I + 11ᵀ − 3·e₀e₀ᵀ.
        let mut bad = spd(s);
        bad[0] = -s;
        let g = rigid_pose3d_pdf_gaussian { mean: p, cov: bad };
        // SAFETY: every pointer is to a live local value or buffer of the size the function documents.
        let st = unsafe { rigid_pose3d_pdf_gaussian_draw_single_sample(&g, [0.0; 6].as_ptr(), &mut o) };
        assert_eq!(st, RIGID_STATUS_NOT_SYMMETRIC_PSD, "{s:e}");
    }
}

#[test]
fn zero_initialized_poses_are_rejected_and_identities_are_exact() {
    let zero = rigid_pose3d::default();
    let l = rigid_point3d { x: 1.0, y: 2.0, z: 3.0 };
    let mut o = rigid_point3d { x: SENTINEL, ..Default::default() };
    let mut po = rigid_pose3d { x: SENTINEL, ..Default::default() };
    let (mut y, mut pi, mut r) = (0.0, 0.0, 0.0);
    let p = pose(1.0, 2.0, 3.0, [0.3, -0.2, 0.1]);
    // SAFETY: every pointer is to a live local value or buffer of the size the function documents, or NULL.
    unsafe {
        assert_eq!(
            rigid_pose3d_compose_point(&zero, &l, &mut o, null_mut(), null_mut(), null_mut(), 0),
            RIGID_STATUS_NOT_A_ROTATION
        );
        assert_eq!(rigid_pose3d_compose_from(&zero, &p, &mut po), RIGID_STATUS_NOT_A_ROTATION);
        assert_eq!(rigid_pose3d_compose_from(&p, &zero, &mut po), RIGID_STATUS_NOT_A_ROTATION);
        assert_eq!(rigid_pose3d_get_yaw_pitch_roll(&zero, &mut y, &mut pi, &mut r), RIGID_STATUS_NOT_A_ROTATION);
        let two = [p, zero];
        let mut out = [po; 2];
        assert_eq!(
            rigid_pose3d_compose_from_n(two.as_ptr(), two.as_ptr(), out.as_mut_ptr(), 2),
            RIGID_STATUS_NOT_A_ROTATION
        );
        assert_eq!(out[0].x, SENTINEL);
        let pts = [1.0, 2.0, 3.0];
        let vin = rigid_points { x: pts.as_ptr(), y: pts[1..].as_ptr(), z: pts[2..].as_ptr(), stride: 3 };
        let mut dst = [SENTINEL; 3];
        let b = dst.as_mut_ptr();
        let vout = rigid_points_mut { x: b, y: b.add(1), z: b.add(2), stride: 3 };
        assert_eq!(
            rigid_pose3d_compose_points(&zero, 1, &vin, &vout, null_mut(), null_mut()),
            RIGID_STATUS_NOT_A_ROTATION
        );
        assert_eq!(dst, [SENTINEL; 3]);
        let mut id = rigid_pose3d::default();
        assert_eq!(rigid_pose3d_identity(&mut id), RIGID_STATUS_OK);
        let expect =
            rigid_pose3d { rot: [1.0, 0.0, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0, 1.0], ypr_cached: 1, ..Default::default() };
        assert_eq!(format!("{id:?}"), format!("{expect:?}"));
        assert!(id.rot.iter().chain(&[id.x, id.y, id.z, id.yaw, id.pitch, id.roll]).all(|v| v.is_sign_positive()));
        let mut qp = rigid_pose3d_quat::default();
        assert_eq!(rigid_pose3d_quat_identity(&mut qp), RIGID_STATUS_OK);
        assert_eq!(qp, rigid_pose3d_quat { qr: 1.0, ..Default::default() });
        let mut qq = q(0.0, 0.0, 0.0, 0.0);
        assert_eq!(rigid_quaternion_identity(&mut qq), RIGID_STATUS_OK);
        assert_eq!(qq, q(1.0, 0.0, 0.0, 0.0));
        assert_eq!(rigid_pose3d_identity(null_mut()), RIGID_STATUS_NULL_ARGUMENT);
    }
}
