//! Criterion benches of every issue-2 operation (and the Gaussian compositions), twice: the safe Rust core and
//! the exported C symbol. Inputs are a ring of 256 built once from a fixed seed.

use criterion::{Criterion, criterion_group, criterion_main};
use rigid::ffi::pose3d::*;
use rigid::ffi::pose3d_quat::*;
use rigid::ffi::quaternion::*;
use rigid::ffi::*;
use rigid::{Mat3, Mat3x4, Mat3x6, Mat3x7, Mat4x3, Pose3D, Pose3DQuat, Quaternion, Vec3};
use std::hint::black_box;
use std::time::Duration;

const RING: usize = 256;

#[path = "../tests/common/mod.rs"]
mod common;
use common::Rng;

struct Inputs {
    poses: Vec<Pose3D>,
    quat_poses: Vec<Pose3DQuat>,
    points: Vec<Vec3>,
    c_poses: Vec<rigid_pose3d>,
    c_matrix_poses: Vec<rigid_pose3d>,
    c_quat_poses: Vec<rigid_pose3d_quat>,
    c_points: Vec<rigid_point3d>,
    c_quats: Vec<rigid_quaternion>,
    homogeneous: Vec<[f64; 16]>,
    rotations: Vec<[f64; 9]>,
    ypr: Vec<[f64; 6]>,
}

fn inputs() -> Inputs {
    let mut rng = Rng::new(0x5EED);
    let ypr: Vec<[f64; 6]> = (0..RING)
        .map(|_| {
            [
                rng.uniform(-10.0, 10.0),
                rng.uniform(-10.0, 10.0),
                rng.uniform(-10.0, 10.0),
                rng.uniform(-3.1, 3.1),
                rng.uniform(-1.5, 1.5),
                rng.uniform(-3.1, 3.1),
            ]
        })
        .collect();
    let poses: Vec<Pose3D> = ypr.iter().map(|a| Pose3D::from_xyz_ypr(a[0], a[1], a[2], a[3], a[4], a[5])).collect();
    let quat_poses: Vec<Pose3DQuat> = poses.iter().map(Pose3DQuat::from_pose3d).collect();
    let points: Vec<Vec3> = (0..RING)
        .map(|_| Vec3::new(rng.uniform(-10.0, 10.0), rng.uniform(-10.0, 10.0), rng.uniform(-10.0, 10.0)))
        .collect();
    let c_poses: Vec<rigid_pose3d> = poses.iter().map(rigid_pose3d::from_core).collect();
    let c_matrix_poses =
        poses.iter().map(|p| rigid_pose3d::from_core(&Pose3D::from_rotation_translation(p.rot, p.t))).collect();
    let c_quat_poses = quat_poses.iter().map(rigid_pose3d_quat::from_core).collect();
    let c_points = points.iter().map(rigid_point3d::from_vec).collect();
    let c_quats = quat_poses.iter().map(|p| rigid_quaternion::from_core(&p.q)).collect();
    let homogeneous = poses
        .iter()
        .map(|p| {
            let m = p.homogeneous_matrix();
            std::array::from_fn(|i| m[(i / 4, i % 4)])
        })
        .collect();
    let rotations = poses.iter().map(|p| std::array::from_fn(|i| p.rot[(i / 3, i % 3)])).collect();
    Inputs {
        poses,
        quat_poses,
        points,
        c_poses,
        c_matrix_poses,
        c_quat_poses,
        c_points,
        c_quats,
        homogeneous,
        rotations,
        ypr,
    }
}

/// Times `f(i)` over the ring of inputs.
fn bench(c: &mut Criterion, name: &str, mut f: impl FnMut(usize)) {
    let mut i = 0usize;
    c.bench_function(name, |b| {
        b.iter(|| {
            i = (i + 1) % RING;
            f(black_box(i))
        })
    });
}

/// Times a core function and keeps its result.
fn bench_core<T>(c: &mut Criterion, name: &str, mut f: impl FnMut(usize) -> T) {
    bench(c, name, |i| {
        black_box(f(i));
    })
}

fn ok(s: rigid_status) {
    debug_assert_eq!(s, rigid_status::RIGID_STATUS_OK);
    black_box(s);
}

fn pose3d(c: &mut Criterion) {
    let d = inputs();
    let n = |i: usize| (i + 1) % RING;
    bench(c, "core/pose3d_from_xyz_yaw_pitch_roll", |i| {
        let a = &d.ypr[i];
        black_box(Pose3D::from_xyz_ypr(a[0], a[1], a[2], a[3], a[4], a[5]));
    });
    bench(c, "ffi/rigid_pose3d_from_xyz_yaw_pitch_roll", |i| {
        let a = &d.ypr[i];
        let mut out = rigid_pose3d::default();
        ok(unsafe { rigid_pose3d_from_xyz_yaw_pitch_roll(a[0], a[1], a[2], a[3], a[4], a[5], &mut out) });
        black_box(out);
    });
    bench(c, "ffi/rigid_pose3d_from_homogeneous_matrix", |i| {
        let mut out = rigid_pose3d::default();
        ok(unsafe { rigid_pose3d_from_homogeneous_matrix(d.homogeneous[i].as_ptr(), &mut out) });
        black_box(out);
    });
    bench(c, "ffi/rigid_pose3d_from_rotation_and_translation", |i| {
        let mut out = rigid_pose3d::default();
        let t = [d.ypr[i][0], d.ypr[i][1], d.ypr[i][2]];
        ok(unsafe { rigid_pose3d_from_rotation_and_translation(d.rotations[i].as_ptr(), t.as_ptr(), &mut out) });
        black_box(out);
    });
    bench(c, "core/pose3d_from_pose3d_quat", |i| {
        black_box(Pose3D::from_pose3d_quat(&d.quat_poses[i]));
    });
    bench(c, "ffi/rigid_pose3d_from_pose3d_quat", |i| {
        let mut out = rigid_pose3d::default();
        ok(unsafe { rigid_pose3d_from_pose3d_quat(&d.c_quat_poses[i], &mut out) });
        black_box(out);
    });
    bench(c, "core/pose3d_from_quaternion_and_translation", |i| {
        black_box(Pose3D::from_quaternion_translation(&d.quat_poses[i].q, d.points[i]));
    });
    bench(c, "ffi/rigid_pose3d_from_quaternion_and_translation", |i| {
        let mut out = rigid_pose3d::default();
        ok(unsafe { rigid_pose3d_from_quaternion_and_translation(&d.c_quats[i], 1.0, 2.0, 3.0, &mut out) });
        black_box(out);
    });
    bench(c, "core/pose3d_yaw_pitch_roll (from R)", |i| {
        black_box(Pose3D::from_rotation_translation(d.poses[i].rot, d.poses[i].t).yaw_pitch_roll());
    });
    bench(c, "ffi/rigid_pose3d_get_yaw_pitch_roll (from R)", |i| {
        let (mut y, mut p, mut r) = (0.0, 0.0, 0.0);
        ok(unsafe { rigid_pose3d_get_yaw_pitch_roll(&d.c_matrix_poses[i], &mut y, &mut p, &mut r) });
        black_box((y, p, r));
    });
    bench(c, "ffi/rigid_pose3d_get_homogeneous_matrix", |i| {
        let mut m = [0.0; 16];
        ok(unsafe { rigid_pose3d_get_homogeneous_matrix(&d.c_poses[i], m.as_mut_ptr()) });
        black_box(m);
    });
    bench(c, "ffi/rigid_pose3d_get_inverse_homogeneous_matrix", |i| {
        let mut m = [0.0; 16];
        ok(unsafe { rigid_pose3d_get_inverse_homogeneous_matrix(&d.c_poses[i], m.as_mut_ptr()) });
        black_box(m);
    });
    bench(c, "core/pose3d_as_quaternion+jacobian", |i| {
        let mut j = Mat4x3::zeros();
        black_box(d.poses[i].as_quaternion(Some(&mut j)));
        black_box(j);
    });
    bench(c, "ffi/rigid_pose3d_get_as_quaternion+jacobian", |i| {
        let mut q = rigid_quaternion::default();
        let mut j = [0.0; 12];
        ok(unsafe { rigid_pose3d_get_as_quaternion(&d.c_poses[i], &mut q, j.as_mut_ptr()) });
        black_box((q, j));
    });
    bench(c, "core/pose3d_compose_point", |i| {
        black_box(d.poses[i].compose_point(&d.points[n(i)], None, None, None, false));
    });
    bench(c, "ffi/rigid_pose3d_compose_point", |i| {
        let mut g = rigid_point3d::default();
        let null = std::ptr::null_mut();
        ok(unsafe { rigid_pose3d_compose_point(&d.c_poses[i], &d.c_points[n(i)], &mut g, null, null, null, 0) });
        black_box(g);
    });
    bench(c, "core/pose3d_compose_point+3 jacobians", |i| {
        let (mut a, mut b, mut e) = (Mat3::zeros(), Mat3x6::zeros(), Mat3x6::zeros());
        black_box(d.poses[i].compose_point(&d.points[n(i)], Some(&mut a), Some(&mut b), Some(&mut e), false));
        black_box((a, b, e));
    });
    bench(c, "ffi/rigid_pose3d_compose_point+3 jacobians", |i| {
        let mut g = rigid_point3d::default();
        let (mut a, mut b, mut e) = ([0.0; 9], [0.0; 18], [0.0; 18]);
        ok(unsafe {
            rigid_pose3d_compose_point(
                &d.c_poses[i],
                &d.c_points[n(i)],
                &mut g,
                a.as_mut_ptr(),
                b.as_mut_ptr(),
                e.as_mut_ptr(),
                0,
            )
        });
        black_box((g, a, b, e));
    });
    bench(c, "core/pose3d_inverse_compose_point", |i| {
        black_box(d.poses[i].inverse_compose_point(&d.points[n(i)], None, None, None));
    });
    bench(c, "ffi/rigid_pose3d_inverse_compose_point", |i| {
        let mut g = rigid_point3d::default();
        let null = std::ptr::null_mut();
        ok(unsafe { rigid_pose3d_inverse_compose_point(&d.c_poses[i], &d.c_points[n(i)], &mut g, null, null, null) });
        black_box(g);
    });
    bench(c, "ffi/rigid_pose3d_inverse_compose_point+3 jacobians", |i| {
        let mut g = rigid_point3d::default();
        let (mut a, mut b, mut e) = ([0.0; 9], [0.0; 18], [0.0; 18]);
        ok(unsafe {
            rigid_pose3d_inverse_compose_point(
                &d.c_poses[i],
                &d.c_points[n(i)],
                &mut g,
                a.as_mut_ptr(),
                b.as_mut_ptr(),
                e.as_mut_ptr(),
            )
        });
        black_box((g, a, b, e));
    });
    bench(c, "core/pose3d_compose", |i| {
        black_box(d.poses[i].compose(&d.poses[n(i)]));
    });
    bench(c, "ffi/rigid_pose3d_compose_from", |i| {
        let mut out = rigid_pose3d::default();
        ok(unsafe { rigid_pose3d_compose_from(&d.c_poses[i], &d.c_poses[n(i)], &mut out) });
        black_box(out);
    });
    bench(c, "core/pose3d_inverse_compose", |i| {
        black_box(d.poses[i].inverse_compose(&d.poses[n(i)]));
    });
    bench(c, "ffi/rigid_pose3d_inverse_compose_from", |i| {
        let mut out = rigid_pose3d::default();
        ok(unsafe { rigid_pose3d_inverse_compose_from(&d.c_poses[i], &d.c_poses[n(i)], &mut out) });
        black_box(out);
    });
    bench(c, "core/pose3d_inverse", |i| {
        black_box(d.poses[i].inverse());
    });
    bench(c, "ffi/rigid_pose3d_inverse", |i| {
        let mut out = rigid_pose3d::default();
        ok(unsafe { rigid_pose3d_inverse(&d.c_poses[i], &mut out) });
        black_box(out);
    });
    bench_core(c, "core/pose3d_from_rotation_translation", |i| {
        Pose3D::from_rotation_translation(d.poses[i].rot, d.points[i])
    });
    bench_core(c, "core/pose3d_homogeneous_matrix", |i| d.poses[i].homogeneous_matrix());
    bench_core(c, "core/pose3d_inverse_homogeneous_matrix", |i| d.poses[i].inverse_homogeneous_matrix());
    bench_core(c, "core/pose3d_inverse_compose_point+3 jacobians", |i| {
        let (mut a, mut b, mut e) = (Mat3::zeros(), Mat3x6::zeros(), Mat3x6::zeros());
        let l = d.poses[i].inverse_compose_point(&d.points[n(i)], Some(&mut a), Some(&mut b), Some(&mut e));
        (l, a, b, e)
    });
    bench_core(c, "core/pose3d_rotate_vector", |i| d.poses[i].rotate_vector(&d.points[n(i)]));
    bench_core(c, "core/pose3d_inverse_rotate_vector", |i| d.poses[i].inverse_rotate_vector(&d.points[n(i)]));
    bench(c, "ffi/rigid_pose3d_rotate_vector", |i| {
        let mut g = rigid_point3d::default();
        ok(unsafe { rigid_pose3d_rotate_vector(&d.c_poses[i], &d.c_points[n(i)], &mut g) });
        black_box(g);
    });
    bench(c, "ffi/rigid_pose3d_inverse_rotate_vector", |i| {
        let mut g = rigid_point3d::default();
        ok(unsafe { rigid_pose3d_inverse_rotate_vector(&d.c_poses[i], &d.c_points[n(i)], &mut g) });
        black_box(g);
    });
}

fn pose3d_quat(c: &mut Criterion) {
    let d = inputs();
    let n = |i: usize| (i + 1) % RING;
    bench(c, "core/pose3d_quat_from_pose3d", |i| {
        black_box(Pose3DQuat::from_pose3d(&d.poses[i]));
    });
    bench(c, "ffi/rigid_pose3d_quat_from_pose3d", |i| {
        let mut out = rigid_pose3d_quat::default();
        ok(unsafe { rigid_pose3d_quat_from_pose3d(&d.c_poses[i], &mut out) });
        black_box(out);
    });
    bench(c, "ffi/rigid_pose3d_quat_from_homogeneous_matrix", |i| {
        let mut out = rigid_pose3d_quat::default();
        ok(unsafe { rigid_pose3d_quat_from_homogeneous_matrix(d.homogeneous[i].as_ptr(), &mut out) });
        black_box(out);
    });
    bench(c, "ffi/rigid_pose3d_quat_from_xyz_quaternion", |i| {
        let mut out = rigid_pose3d_quat::default();
        ok(unsafe { rigid_pose3d_quat_from_xyz_quaternion(1.0, 2.0, 3.0, &d.c_quats[i], &mut out) });
        black_box(out);
    });
    bench(c, "ffi/rigid_pose3d_quat_get_homogeneous_matrix", |i| {
        let mut m = [0.0; 16];
        ok(unsafe { rigid_pose3d_quat_get_homogeneous_matrix(&d.c_quat_poses[i], m.as_mut_ptr()) });
        black_box(m);
    });
    bench(c, "core/pose3d_quat_compose_point", |i| {
        black_box(d.quat_poses[i].compose_point(&d.points[n(i)], None, None));
    });
    bench(c, "ffi/rigid_pose3d_quat_compose_point", |i| {
        let mut g = rigid_point3d::default();
        let null = std::ptr::null_mut();
        ok(unsafe { rigid_pose3d_quat_compose_point(&d.c_quat_poses[i], &d.c_points[n(i)], &mut g, null, null) });
        black_box(g);
    });
    bench(c, "core/pose3d_quat_compose_point+2 jacobians", |i| {
        let (mut a, mut b) = (Mat3::zeros(), Mat3x7::zeros());
        black_box(d.quat_poses[i].compose_point(&d.points[n(i)], Some(&mut a), Some(&mut b)));
        black_box((a, b));
    });
    bench(c, "ffi/rigid_pose3d_quat_compose_point+2 jacobians", |i| {
        let mut g = rigid_point3d::default();
        let (mut a, mut b) = ([0.0; 9], [0.0; 21]);
        ok(unsafe {
            rigid_pose3d_quat_compose_point(
                &d.c_quat_poses[i],
                &d.c_points[n(i)],
                &mut g,
                a.as_mut_ptr(),
                b.as_mut_ptr(),
            )
        });
        black_box((g, a, b));
    });
    bench(c, "core/pose3d_quat_inverse_compose_point", |i| {
        black_box(d.quat_poses[i].inverse_compose_point(&d.points[n(i)], None, None));
    });
    bench(c, "ffi/rigid_pose3d_quat_inverse_compose_point", |i| {
        let mut g = rigid_point3d::default();
        let null = std::ptr::null_mut();
        ok(unsafe {
            rigid_pose3d_quat_inverse_compose_point(&d.c_quat_poses[i], &d.c_points[n(i)], &mut g, null, null)
        });
        black_box(g);
    });
    bench(c, "ffi/rigid_pose3d_quat_inverse_compose_point+2 jacobians", |i| {
        let mut g = rigid_point3d::default();
        let (mut a, mut b) = ([0.0; 9], [0.0; 21]);
        ok(unsafe {
            rigid_pose3d_quat_inverse_compose_point(
                &d.c_quat_poses[i],
                &d.c_points[n(i)],
                &mut g,
                a.as_mut_ptr(),
                b.as_mut_ptr(),
            )
        });
        black_box((g, a, b));
    });
    bench(c, "core/pose3d_quat_compose", |i| {
        black_box(d.quat_poses[i].compose(&d.quat_poses[n(i)]));
    });
    bench(c, "ffi/rigid_pose3d_quat_compose_from", |i| {
        let mut out = rigid_pose3d_quat::default();
        ok(unsafe { rigid_pose3d_quat_compose_from(&d.c_quat_poses[i], &d.c_quat_poses[n(i)], &mut out) });
        black_box(out);
    });
    bench(c, "ffi/rigid_pose3d_quat_inverse_compose_from", |i| {
        let mut out = rigid_pose3d_quat::default();
        ok(unsafe { rigid_pose3d_quat_inverse_compose_from(&d.c_quat_poses[i], &d.c_quat_poses[n(i)], &mut out) });
        black_box(out);
    });
    bench_core(c, "core/pose3d_quat_from_rotation_translation", |i| {
        Pose3DQuat::from_rotation_translation(&d.poses[i].rot, d.points[i])
    });
    bench_core(c, "core/pose3d_quat_from_xyz_quaternion", |i| {
        Pose3DQuat::from_xyz_quaternion(d.points[i], &d.quat_poses[i].q)
    });
    bench_core(c, "core/pose3d_quat_homogeneous_matrix", |i| d.quat_poses[i].homogeneous_matrix());
    bench_core(c, "core/pose3d_quat_inverse_compose_point+2 jacobians", |i| {
        let (mut a, mut b) = (Mat3::zeros(), Mat3x7::zeros());
        let l = d.quat_poses[i].inverse_compose_point(&d.points[n(i)], Some(&mut a), Some(&mut b));
        (l, a, b)
    });
    bench_core(c, "core/pose3d_quat_inverse_compose", |i| d.quat_poses[i].inverse_compose(&d.quat_poses[n(i)]));
    bench_core(c, "core/pose3d_quat_inverse", |i| d.quat_poses[i].inverse());
    bench(c, "ffi/rigid_pose3d_quat_inverse", |i| {
        let mut out = rigid_pose3d_quat::default();
        ok(unsafe { rigid_pose3d_quat_inverse(&d.c_quat_poses[i], &mut out) });
        black_box(out);
    });
}

fn quaternion(c: &mut Criterion) {
    let d = inputs();
    let n = |i: usize| (i + 1) % RING;
    let q = |i: usize| d.quat_poses[i].q;
    bench_core(c, "core/quaternion_normalize", |i| q(i).normalize());
    bench_core(c, "core/quaternion_normalization_jacobian", |i| q(i).normalization_jacobian());
    bench_core(c, "core/quaternion_cross_product", |i| Quaternion::cross_product(&q(i), &q(n(i))));
    bench_core(c, "core/quaternion_rotate_point", |i| q(i).rotate_point(&d.points[n(i)]));
    bench_core(c, "core/quaternion_inverse_rotate_point", |i| q(i).inverse_rotate_point(&d.points[n(i)]));
    bench_core(c, "core/quaternion_rotation_matrix", |i| q(i).rotation_matrix());
    bench_core(c, "core/quaternion_conj", |i| q(i).conj());
    bench_core(c, "core/quaternion_ln", |i| q(i).ln());
    bench_core(c, "core/quaternion_exp", |i| Quaternion::exp(&Vec3::new(d.ypr[i][3], d.ypr[i][4], d.ypr[i][5])));
    bench(c, "ffi/rigid_quaternion_normalize", |i| {
        let mut out = rigid_quaternion::default();
        ok(unsafe { rigid_quaternion_normalize(&d.c_quats[i], &mut out) });
        black_box(out);
    });
    bench(c, "ffi/rigid_quaternion_normalization_jacobian", |i| {
        let mut m = [0.0; 16];
        ok(unsafe { rigid_quaternion_normalization_jacobian(&d.c_quats[i], m.as_mut_ptr()) });
        black_box(m);
    });
    bench(c, "ffi/rigid_quaternion_cross_product", |i| {
        let mut out = rigid_quaternion::default();
        ok(unsafe { rigid_quaternion_cross_product(&d.c_quats[i], &d.c_quats[n(i)], &mut out) });
        black_box(out);
    });
    bench(c, "ffi/rigid_quaternion_rotate_point", |i| {
        let mut g = rigid_point3d::default();
        ok(unsafe { rigid_quaternion_rotate_point(&d.c_quats[i], &d.c_points[n(i)], &mut g) });
        black_box(g);
    });
    bench(c, "ffi/rigid_quaternion_inverse_rotate_point", |i| {
        let mut g = rigid_point3d::default();
        ok(unsafe { rigid_quaternion_inverse_rotate_point(&d.c_quats[i], &d.c_points[n(i)], &mut g) });
        black_box(g);
    });
    bench(c, "ffi/rigid_quaternion_rotation_matrix", |i| {
        let mut m = [0.0; 9];
        ok(unsafe { rigid_quaternion_rotation_matrix(&d.c_quats[i], m.as_mut_ptr()) });
        black_box(m);
    });
    bench(c, "core/quaternion_from_rotation_matrix", |i| {
        black_box(Quaternion::from_rotation_matrix(&d.poses[i].rot));
    });
    bench(c, "ffi/rigid_quaternion_from_rotation_matrix", |i| {
        let mut out = rigid_quaternion::default();
        ok(unsafe { rigid_quaternion_from_rotation_matrix(d.rotations[i].as_ptr(), &mut out) });
        black_box(out);
    });
    bench_core(c, "core/quaternion_rpy_and_jacobian", |i| -> Option<([f64; 3], Mat3x4)> { q(i).rpy_and_jacobian() });
    bench(c, "ffi/rigid_quaternion_rpy_and_jacobian", |i| {
        let (mut r, mut p, mut y) = (0.0, 0.0, 0.0);
        let mut j = [0.0; 12];
        ok(unsafe { rigid_quaternion_rpy_and_jacobian(&d.c_quats[i], &mut r, &mut p, &mut y, j.as_mut_ptr()) });
        black_box((r, p, y, j));
    });
    bench(c, "ffi/rigid_quaternion_conj", |i| {
        let mut out = rigid_quaternion::default();
        ok(unsafe { rigid_quaternion_conj(&d.c_quats[i], &mut out) });
        black_box(out);
    });
    bench(c, "ffi/rigid_quaternion_ln", |i| {
        let mut w = [0.0; 3];
        ok(unsafe { rigid_quaternion_ln(&d.c_quats[i], w.as_mut_ptr()) });
        black_box(w);
    });
    bench(c, "ffi/rigid_quaternion_exp", |i| {
        let mut out = rigid_quaternion::default();
        let w = [d.ypr[i][3], d.ypr[i][4], d.ypr[i][5]];
        ok(unsafe { rigid_quaternion_exp(w.as_ptr(), &mut out) });
        black_box(out);
    });
}

fn lie(c: &mut Criterion) {
    let d = inputs();
    let xi: Vec<rigid::se3::Vec6> = d.poses.iter().map(rigid::se3::log).collect();
    bench_core(c, "core/so3_log", |i| rigid::so3::log(&d.poses[i].rot));
    bench_core(c, "core/so3_exp", |i| rigid::so3::exp(&Vec3::new(xi[i][3], xi[i][4], xi[i][5])));
    bench_core(c, "core/se3_log", |i| rigid::se3::log(&d.poses[i]));
    bench_core(c, "core/se3_exp", |i| rigid::se3::exp(&xi[i]));
    bench_core(c, "core/se3_pseudo_log", |i| rigid::se3::pseudo_log(&d.poses[i]));
    bench_core(c, "core/se3_pseudo_exp", |i| rigid::se3::pseudo_exp(&xi[i]));
    bench(c, "ffi/rigid_se3_log", |i| {
        let mut v = [0.0; 6];
        ok(unsafe { rigid::ffi::se3::rigid_se3_log(&d.c_poses[i], v.as_mut_ptr()) });
        black_box(v);
    });
    bench(c, "ffi/rigid_se3_pseudo_log", |i| {
        let mut v = [0.0; 6];
        ok(unsafe { rigid::ffi::se3::rigid_se3_pseudo_log(&d.c_poses[i], v.as_mut_ptr()) });
        black_box(v);
    });
    bench(c, "ffi/rigid_se3_exp", |i| {
        let mut p = rigid_pose3d::default();
        ok(unsafe { rigid::ffi::se3::rigid_se3_exp(xi[i].as_ptr(), &mut p) });
        black_box(p);
    });
    bench(c, "ffi/rigid_so3_log", |i| {
        let mut w = [0.0; 3];
        ok(unsafe { rigid::ffi::so3::rigid_so3_log(d.rotations[i].as_ptr(), w.as_mut_ptr()) });
        black_box(w);
    });
    bench_core(c, "core/se3_left_jacobian", |i| rigid::se3::left_jacobian(&xi[i]));
    bench_core(c, "core/so3_jacob_dlogv_dv", |i| rigid::so3::jacob_dlogv_dv(&d.poses[i].rot));
    bench_core(c, "core/jacob_dab_da", |i| rigid::jacobians::jacob_dab_da(&d.poses[i], &d.poses[n1(i)]));
}

fn gaussian(c: &mut Criterion) {
    use rigid::ffi::pdf_types::*;
    use rigid::gaussian::{Conversion, Mat6, Pose3DGaussian, pose3d_to_quat};
    let d = inputs();
    // MRPT's golden PDF covariance (mrpt-notes §3.9) on every mean.
    let mut cov = Mat6::zeros();
    for (i, s) in [0.1, 0.2, 0.3, 0.01, 0.02, 0.03].iter().enumerate() {
        cov[(i, i)] = s * s;
    }
    cov[(0, 1)] = 0.005;
    cov[(1, 0)] = 0.005;
    cov[(3, 5)] = 1e-4;
    cov[(5, 3)] = 1e-4;
    let g6: Vec<Pose3DGaussian> = d.poses.iter().map(|p| Pose3DGaussian { mean: *p, cov }).collect();
    let g7: Vec<_> = g6.iter().map(|g| pose3d_to_quat(g, Conversion::Linear)).collect();
    let rows = |m: &Mat6| std::array::from_fn::<f64, 36, _>(|k| m[(k / 6, k % 6)]);
    let c6: Vec<rigid_pose3d_pdf_gaussian> =
        g6.iter().zip(&d.c_poses).map(|(g, p)| rigid_pose3d_pdf_gaussian { mean: *p, cov: rows(&g.cov) }).collect();
    let c7: Vec<rigid_pose3d_quat_pdf_gaussian> = g7
        .iter()
        .map(|g| rigid_pose3d_quat_pdf_gaussian {
            mean: rigid_pose3d_quat::from_core(&g.mean),
            cov: std::array::from_fn(|k| g.cov[(k / 7, k % 7)]),
        })
        .collect();
    bench_core(c, "core/pose3d_pdf_gaussian_compose", |i| g6[i].compose(&g6[n1(i)]));
    bench_core(c, "core/pose3d_quat_pdf_gaussian_compose", |i| g7[i].compose(&g7[n1(i)]));
    bench(c, "ffi/rigid_pose3d_pdf_gaussian_compose", |i| {
        let mut o = c6[i];
        ok(unsafe { rigid::ffi::pose3d_pdf::rigid_pose3d_pdf_gaussian_compose(&c6[i], &c6[n1(i)], &mut o) });
        black_box(o);
    });
    bench(c, "ffi/rigid_pose3d_quat_pdf_gaussian_compose", |i| {
        let mut o = c7[i];
        ok(unsafe { rigid::ffi::pose3d_quat_pdf::rigid_pose3d_quat_pdf_gaussian_compose(&c7[i], &c7[n1(i)], &mut o) });
        black_box(o);
    });
}

fn n1(i: usize) -> usize {
    (i + 1) % RING
}

fn config() -> Criterion {
    Criterion::default()
        .warm_up_time(Duration::from_millis(300))
        .measurement_time(Duration::from_millis(700))
        .sample_size(20)
}

criterion_group! { name = benches; config = config(); targets = pose3d, pose3d_quat, quaternion, lie, gaussian }
criterion_main!(benches);
