//! Criterion benches of the safe Rust core, for Rust-side regressions: one
//! table of operations over a ring of 256 inputs built once from a fixed seed,
//! each row `name => expression` with `i` the ring index and `j` the next one.
//! The C symbols against MRPT are timed by the side-by-side program
//! `c_tests/mrpt/bench_vs_mrpt.cpp` (`bash scripts/bench.sh`).

use criterion::{Criterion, criterion_group, criterion_main};
use rigid::gaussian::{Conversion, Mat6, Pose3DGaussian, pose3d_to_quat};
use rigid::{Mat3, Mat3x6, Mat3x7, Mat4x3, Pose3D, Pose3DQuat, Quaternion, Vec3, jacobians, se3, so3};
use std::hint::black_box;
use std::time::Duration;

const RING: usize = 256;

#[path = "../tests/common/mod.rs"]
mod common;
use common::Rng;

/// The ring of inputs every row reads.
struct Inputs {
    ypr: Vec<[f64; 6]>,
    poses: Vec<Pose3D>,
    quat_poses: Vec<Pose3DQuat>,
    points: Vec<Vec3>,
    xi: Vec<se3::Vec6>,
    g6: Vec<Pose3DGaussian>,
}

fn inputs() -> Inputs {
    let mut rng = Rng::new(0x5EED);
    let ypr: Vec<[f64; 6]> = (0..RING)
        .map(|_| {
            let t = rng.vec3(10.0);
            [t.x, t.y, t.z, rng.uniform(-3.1, 3.1), rng.uniform(-1.5, 1.5), rng.uniform(-3.1, 3.1)]
        })
        .collect();
    let poses: Vec<Pose3D> = ypr.iter().map(|a| Pose3D::from_xyz_ypr(a[0], a[1], a[2], a[3], a[4], a[5])).collect();
    let points = (0..RING).map(|_| rng.vec3(10.0)).collect();
    // The golden PDF covariance of c_tests/mrpt/mrpt_pdf.cpp on every mean.
    let mut cov = Mat6::from_diagonal(&se3::Vec6::new(0.01, 0.04, 0.09, 1e-4, 4e-4, 9e-4));
    (cov[(0, 1)], cov[(1, 0)], cov[(3, 5)], cov[(5, 3)]) = (0.005, 0.005, 1e-4, 1e-4);
    Inputs {
        quat_poses: poses.iter().map(Pose3DQuat::from_pose3d).collect(),
        xi: poses.iter().map(se3::log).collect(),
        g6: poses.iter().map(|p| Pose3DGaussian { mean: *p, cov }).collect(),
        ypr,
        poses,
        points,
    }
}

/// One criterion bench per row, each timing its expression over the ring.
macro_rules! table {
    ($c:expr, $d:ident, $i:ident, $j:ident; $($name:literal => $body:expr;)*) => {$(
        let mut k = 0usize;
        $c.bench_function($name, |b| {
            b.iter(|| {
                k = (k + 1) % RING;
                #[allow(unused_variables, reason = "rows of one operand do not read `j`")]
                let ($i, $j) = (black_box(k), (k + 1) % RING);
                black_box($body)
            })
        });
    )*};
}

fn core(c: &mut Criterion) {
    let d = inputs();
    let g7: Vec<_> = d.g6.iter().map(|g| pose3d_to_quat(g, Conversion::Linear)).collect();
    let q = |i: usize| d.quat_poses[i].q;
    let w = |i: usize| Vec3::new(d.ypr[i][3], d.ypr[i][4], d.ypr[i][5]);
    table! { c, d, i, j;
        "pose3d/from_xyz_ypr" => { let a = &d.ypr[i]; Pose3D::from_xyz_ypr(a[0], a[1], a[2], a[3], a[4], a[5]) };
        "pose3d/from_rotation_translation" => Pose3D::from_rotation_translation(d.poses[i].rot, d.points[i]);
        "pose3d/from_pose3d_quat" => Pose3D::from_pose3d_quat(&d.quat_poses[i]);
        "pose3d/from_quaternion_translation" => Pose3D::from_quaternion_translation(&q(i), d.points[i]);
        "pose3d/yaw_pitch_roll (from R)" =>
            Pose3D::from_rotation_translation(d.poses[i].rot, d.poses[i].t).yaw_pitch_roll();
        "pose3d/as_quaternion+jacobian" => {
            let mut m = Mat4x3::zeros();
            (d.poses[i].as_quaternion(Some(&mut m)), m)
        };
        "pose3d/homogeneous_matrix" => d.poses[i].homogeneous_matrix();
        "pose3d/inverse_homogeneous_matrix" => d.poses[i].inverse_homogeneous_matrix();
        "pose3d/compose" => d.poses[i].compose(&d.poses[j]);
        "pose3d/inverse_compose" => d.poses[i].inverse_compose(&d.poses[j]);
        "pose3d/inverse" => d.poses[i].inverse();
        "pose3d/compose_point" => d.poses[i].compose_point(&d.points[j], None, None, None, false);
        "pose3d/compose_point+3 jacobians" => {
            let (mut a, mut b, mut e) = (Mat3::zeros(), Mat3x6::zeros(), Mat3x6::zeros());
            (d.poses[i].compose_point(&d.points[j], Some(&mut a), Some(&mut b), Some(&mut e), false), a, b, e)
        };
        "pose3d/inverse_compose_point" => d.poses[i].inverse_compose_point(&d.points[j], None, None, None);
        "pose3d/inverse_compose_point+3 jacobians" => {
            let (mut a, mut b, mut e) = (Mat3::zeros(), Mat3x6::zeros(), Mat3x6::zeros());
            (d.poses[i].inverse_compose_point(&d.points[j], Some(&mut a), Some(&mut b), Some(&mut e)), a, b, e)
        };
        "pose3d/rotate_vector" => d.poses[i].rotate_vector(&d.points[j]);
        "pose3d/inverse_rotate_vector" => d.poses[i].inverse_rotate_vector(&d.points[j]);
        "pose3d_quat/from_pose3d" => Pose3DQuat::from_pose3d(&d.poses[i]);
        "pose3d_quat/from_rotation_translation" => Pose3DQuat::from_rotation_translation(&d.poses[i].rot, d.points[i]);
        "pose3d_quat/from_xyz_quaternion" => Pose3DQuat::from_xyz_quaternion(d.points[i], &q(i));
        "pose3d_quat/homogeneous_matrix" => d.quat_poses[i].homogeneous_matrix();
        "pose3d_quat/compose" => d.quat_poses[i].compose(&d.quat_poses[j]);
        "pose3d_quat/inverse_compose" => d.quat_poses[i].inverse_compose(&d.quat_poses[j]);
        "pose3d_quat/inverse" => d.quat_poses[i].inverse();
        "pose3d_quat/compose_point" => d.quat_poses[i].compose_point(&d.points[j], None, None);
        "pose3d_quat/compose_point+2 jacobians" => {
            let (mut a, mut b) = (Mat3::zeros(), Mat3x7::zeros());
            (d.quat_poses[i].compose_point(&d.points[j], Some(&mut a), Some(&mut b)), a, b)
        };
        "pose3d_quat/inverse_compose_point" => d.quat_poses[i].inverse_compose_point(&d.points[j], None, None);
        "pose3d_quat/inverse_compose_point+2 jacobians" => {
            let (mut a, mut b) = (Mat3::zeros(), Mat3x7::zeros());
            (d.quat_poses[i].inverse_compose_point(&d.points[j], Some(&mut a), Some(&mut b)), a, b)
        };
        "quaternion/normalize" => q(i).normalize();
        "quaternion/normalization_jacobian" => q(i).normalization_jacobian();
        "quaternion/cross_product" => Quaternion::cross_product(&q(i), &q(j));
        "quaternion/rotate_point" => q(i).rotate_point(&d.points[j]);
        "quaternion/inverse_rotate_point" => q(i).inverse_rotate_point(&d.points[j]);
        "quaternion/rotation_matrix" => q(i).rotation_matrix();
        "quaternion/from_rotation_matrix" => Quaternion::from_rotation_matrix(&d.poses[i].rot);
        "quaternion/conj" => q(i).conj();
        "quaternion/ln" => q(i).ln();
        "quaternion/exp" => Quaternion::exp(&w(i));
        "quaternion/rpy_and_jacobian" => q(i).rpy_and_jacobian();
        "so3/exp" => so3::exp(&w(i));
        "so3/log" => so3::log(&d.poses[i].rot);
        "so3/jacob_dlogv_dv" => so3::jacob_dlogv_dv(&d.poses[i].rot);
        "se3/exp" => se3::exp(&d.xi[i]);
        "se3/log" => se3::log(&d.poses[i]);
        "se3/pseudo_exp" => se3::pseudo_exp(&d.xi[i]);
        "se3/pseudo_log" => se3::pseudo_log(&d.poses[i]);
        "se3/left_jacobian" => se3::left_jacobian(&d.xi[i]);
        "jacobians/jacob_dab_da" => jacobians::jacob_dab_da(&d.poses[i], &d.poses[j]);
        "gaussian/pose3d_compose (6D)" => d.g6[i].compose(&d.g6[j]);
        "gaussian/pose3d_quat_compose (7D)" => g7[i].compose(&g7[j]);
    }
}

fn config() -> Criterion {
    Criterion::default()
        .warm_up_time(Duration::from_millis(300))
        .measurement_time(Duration::from_millis(700))
        .sample_size(20)
}

criterion_group! { name = benches; config = config(); targets = core }
criterion_main!(benches);
