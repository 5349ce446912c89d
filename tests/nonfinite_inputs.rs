//! Exports that check their inputs' finiteness through their output
//! (`finite_through`): a NaN or ±∞ in any one double of any input gives
//! NON_FINITE and leaves the output untouched, also where the other inputs have
//! exact zeros (identity rotation, zero point, quarter turns), which turn ∞·0
//! into NaN rather than letting it vanish.

mod common;
use common::Rng;
use rigid::ffi::pose3d::*;
use rigid::ffi::pose3d_quat::*;
use rigid::ffi::rigid_status::{self, *};
use rigid::ffi::{rigid_point3d, rigid_pose3d, rigid_pose3d_quat};
use std::ptr::null_mut;

const BAD: [f64; 3] = [f64::NAN, f64::INFINITY, f64::NEG_INFINITY];

fn pose(rng: &mut Rng, case: usize) -> rigid_pose3d {
    let (t, a) = match case % 4 {
        0 => ([0.0; 3], [0.0; 3]),
        1 => ([0.0, 1.0, 0.0], [std::f64::consts::FRAC_PI_2, 0.0, 0.0]),
        2 => ([rng.uniform(-9.0, 9.0), 0.0, 0.0], [0.0, std::f64::consts::FRAC_PI_2, std::f64::consts::PI]),
        _ => ([rng.uniform(-9.0, 9.0), rng.uniform(-9.0, 9.0), rng.uniform(-9.0, 9.0)], rng.ypr()),
    };
    let mut p = rigid_pose3d::default();
    assert_eq!(
        // SAFETY: every pointer is to a live local value or buffer of the size the function documents, or NULL where the test says so.
        unsafe { rigid_pose3d_from_xyz_yaw_pitch_roll(t[0], t[1], t[2], a[0], a[1], a[2], &mut p) },
        RIGID_STATUS_OK
    );
    if case.is_multiple_of(3) {
        p.ypr_cached = 0;
    }
    p
}

fn quat(rng: &mut Rng, case: usize) -> rigid_pose3d_quat {
    let mut q = rigid_pose3d_quat::default();
    // SAFETY: every pointer is to a live local value or buffer of the size the function documents, or NULL where the test says so.
    assert_eq!(unsafe { rigid_pose3d_quat_from_pose3d(&pose(rng, case), &mut q) }, RIGID_STATUS_OK);
    q
}

fn point(rng: &mut Rng, case: usize) -> rigid_point3d {
    match case % 3 {
        0 => rigid_point3d::default(),
        1 => rigid_point3d { x: 1.0, y: 0.0, z: 0.0 },
        _ => rigid_point3d { x: rng.uniform(-9.0, 9.0), y: rng.uniform(-9.0, 9.0), z: rng.uniform(-9.0, 9.0) },
    }
}

/// x, y, z, rot and, when cached, the angles.
fn slots(p: &rigid_pose3d) -> usize {
    if p.ypr_cached == 1 { 15 } else { 12 }
}

/// Doubles of `v` that are pose data (the first `n`), one at a time set to each bad value.
fn corrupt<T: Copy>(v: &T, n: usize) -> Vec<T> {
    let mut out = Vec::new();
    for k in 0..n {
        for b in BAD {
            let mut c = *v;
            // SAFETY: the record is #[repr(C)] and starts with the doubles indexed here (layout asserted in ffi/types.rs).
            unsafe { (&mut c as *mut T as *mut f64).add(k).write(b) };
            out.push(c);
        }
    }
    out
}

fn expect<T: PartialEq + std::fmt::Debug>(s: rigid_status, out: &T, before: &T, what: &str) {
    assert_eq!(s, RIGID_STATUS_NON_FINITE, "{what}");
    assert_eq!(out, before, "{what}: output written");
}

#[test]
fn pose3d_point_ops() {
    let mut rng = Rng::new(41);
    let sentinel = rigid_point3d { x: 7.0, y: 7.0, z: 7.0 };
    for case in 0..48 {
        let (p, l) = (pose(&mut rng, case), point(&mut rng, case));
        for bad in corrupt(&p, slots(&p)) {
            let mut o = sentinel;
            expect(
                // SAFETY: every pointer is to a live local value or buffer of the size the function documents, or NULL where the test says so.
                unsafe { rigid_pose3d_compose_point(&bad, &l, &mut o, null_mut(), null_mut(), null_mut(), 0) },
                &o,
                &sentinel,
                "compose_point pose",
            );
            expect(
                // SAFETY: every pointer is to a live local value or buffer of the size the function documents, or NULL where the test says so.
                unsafe { rigid_pose3d_inverse_compose_point(&bad, &l, &mut o, null_mut(), null_mut(), null_mut()) },
                &o,
                &sentinel,
                "inverse_compose_point pose",
            );
            // SAFETY: every pointer is to a live local value or buffer of the size the function documents, or NULL where the test says so.
            expect(unsafe { rigid_pose3d_rotate_vector(&bad, &l, &mut o) }, &o, &sentinel, "rotate_vector pose");
            expect(
                // SAFETY: every pointer is to a live local value or buffer of the size the function documents, or NULL where the test says so.
                unsafe { rigid_pose3d_inverse_rotate_vector(&bad, &l, &mut o) },
                &o,
                &sentinel,
                "inverse_rotate_vector pose",
            );
        }
        for bad in corrupt(&l, 3) {
            let mut o = sentinel;
            expect(
                // SAFETY: every pointer is to a live local value or buffer of the size the function documents, or NULL where the test says so.
                unsafe { rigid_pose3d_compose_point(&p, &bad, &mut o, null_mut(), null_mut(), null_mut(), 0) },
                &o,
                &sentinel,
                "compose_point point",
            );
            expect(
                // SAFETY: every pointer is to a live local value or buffer of the size the function documents, or NULL where the test says so.
                unsafe { rigid_pose3d_inverse_compose_point(&p, &bad, &mut o, null_mut(), null_mut(), null_mut()) },
                &o,
                &sentinel,
                "inverse_compose_point point",
            );
            // SAFETY: every pointer is to a live local value or buffer of the size the function documents, or NULL where the test says so.
            expect(unsafe { rigid_pose3d_rotate_vector(&p, &bad, &mut o) }, &o, &sentinel, "rotate_vector vector");
            expect(
                // SAFETY: every pointer is to a live local value or buffer of the size the function documents, or NULL where the test says so.
                unsafe { rigid_pose3d_inverse_rotate_vector(&p, &bad, &mut o) },
                &o,
                &sentinel,
                "inverse_rotate_vector vector",
            );
        }
    }
}

#[test]
fn pose3d_compositions() {
    let mut rng = Rng::new(42);
    let sentinel = rigid_pose3d { x: 7.0, ..Default::default() };
    for case in 0..48 {
        let (a, b) = (pose(&mut rng, case), pose(&mut rng, case / 4 + 1));
        for bad in corrupt(&a, slots(&a)) {
            let mut o = sentinel;
            // SAFETY: every pointer is to a live local value or buffer of the size the function documents, or NULL where the test says so.
            expect(unsafe { rigid_pose3d_compose_from(&bad, &b, &mut o) }, &o, &sentinel, "compose_from a");
            expect(
                // SAFETY: every pointer is to a live local value or buffer of the size the function documents, or NULL where the test says so.
                unsafe { rigid_pose3d_inverse_compose_from(&bad, &b, &mut o) },
                &o,
                &sentinel,
                "inverse_compose_from a",
            );
            // SAFETY: every pointer is to a live local value or buffer of the size the function documents, or NULL where the test says so.
            expect(unsafe { rigid_pose3d_compose_from(&b, &bad, &mut o) }, &o, &sentinel, "compose_from b");
            expect(
                // SAFETY: every pointer is to a live local value or buffer of the size the function documents, or NULL where the test says so.
                unsafe { rigid_pose3d_inverse_compose_from(&b, &bad, &mut o) },
                &o,
                &sentinel,
                "inverse_compose_from b",
            );
        }
    }
}

#[test]
fn pose3d_quat_ops() {
    let mut rng = Rng::new(43);
    let sp = rigid_point3d { x: 7.0, y: 7.0, z: 7.0 };
    let sq = rigid_pose3d_quat { x: 7.0, ..Default::default() };
    for case in 0..48 {
        let (a, b, l) = (quat(&mut rng, case), quat(&mut rng, case / 4 + 1), point(&mut rng, case));
        for bad in corrupt(&a, 7) {
            let (mut o, mut oq) = (sp, sq);
            expect(
                // SAFETY: every pointer is to a live local value or buffer of the size the function documents, or NULL where the test says so.
                unsafe { rigid_pose3d_quat_compose_point(&bad, &l, &mut o, null_mut(), null_mut()) },
                &o,
                &sp,
                "quat compose_point pose",
            );
            expect(
                // SAFETY: every pointer is to a live local value or buffer of the size the function documents, or NULL where the test says so.
                unsafe { rigid_pose3d_quat_inverse_compose_point(&bad, &l, &mut o, null_mut(), null_mut()) },
                &o,
                &sp,
                "quat inverse_compose_point pose",
            );
            // SAFETY: every pointer is to a live local value or buffer of the size the function documents, or NULL where the test says so.
            expect(unsafe { rigid_pose3d_quat_compose_from(&bad, &b, &mut oq) }, &oq, &sq, "quat compose_from a");
            // SAFETY: every pointer is to a live local value or buffer of the size the function documents, or NULL where the test says so.
            expect(unsafe { rigid_pose3d_quat_compose_from(&b, &bad, &mut oq) }, &oq, &sq, "quat compose_from b");
            expect(
                // SAFETY: every pointer is to a live local value or buffer of the size the function documents, or NULL where the test says so.
                unsafe { rigid_pose3d_quat_inverse_compose_from(&bad, &b, &mut oq) },
                &oq,
                &sq,
                "quat inverse_compose_from a",
            );
            expect(
                // SAFETY: every pointer is to a live local value or buffer of the size the function documents, or NULL where the test says so.
                unsafe { rigid_pose3d_quat_inverse_compose_from(&b, &bad, &mut oq) },
                &oq,
                &sq,
                "quat inverse_compose_from b",
            );
        }
        for bad in corrupt(&l, 3) {
            let mut o = sp;
            expect(
                // SAFETY: every pointer is to a live local value or buffer of the size the function documents, or NULL where the test says so.
                unsafe { rigid_pose3d_quat_compose_point(&a, &bad, &mut o, null_mut(), null_mut()) },
                &o,
                &sp,
                "quat compose_point point",
            );
            expect(
                // SAFETY: every pointer is to a live local value or buffer of the size the function documents, or NULL where the test says so.
                unsafe { rigid_pose3d_quat_inverse_compose_point(&a, &bad, &mut o, null_mut(), null_mut()) },
                &o,
                &sp,
                "quat inverse_compose_point point",
            );
        }
    }
}

#[test]
fn quaternion_point_ops() {
    use rigid::ffi::quaternion::{rigid_quaternion_inverse_rotate_point, rigid_quaternion_rotate_point};
    let mut rng = Rng::new(44);
    let sp = rigid_point3d { x: 7.0, y: 7.0, z: 7.0 };
    for case in 0..48 {
        let (a, l) = (quat(&mut rng, case), point(&mut rng, case));
        let q = rigid::ffi::rigid_quaternion { qr: a.qr, qx: a.qx, qy: a.qy, qz: a.qz };
        for bad in corrupt(&q, 4) {
            let mut o = sp;
            // SAFETY: every pointer is to a live local value or buffer of the size the function documents, or NULL where the test says so.
            expect(unsafe { rigid_quaternion_rotate_point(&bad, &l, &mut o) }, &o, &sp, "rotate_point q");
            expect(
                // SAFETY: every pointer is to a live local value or buffer of the size the function documents, or NULL where the test says so.
                unsafe { rigid_quaternion_inverse_rotate_point(&bad, &l, &mut o) },
                &o,
                &sp,
                "inverse_rotate_point q",
            );
        }
        for bad in corrupt(&l, 3) {
            let mut o = sp;
            // SAFETY: every pointer is to a live local value or buffer of the size the function documents, or NULL where the test says so.
            expect(unsafe { rigid_quaternion_rotate_point(&q, &bad, &mut o) }, &o, &sp, "rotate_point p");
            expect(
                // SAFETY: every pointer is to a live local value or buffer of the size the function documents, or NULL where the test says so.
                unsafe { rigid_quaternion_inverse_rotate_point(&q, &bad, &mut o) },
                &o,
                &sp,
                "inverse_rotate_point p",
            );
        }
    }
}
