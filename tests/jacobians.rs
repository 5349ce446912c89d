//! Every Jacobian of the core against central finite differences, on 1,000
//! fixed-seed random inputs plus the edge list.

mod common;
use common::*;
use rigid::{Mat3, Mat3x4, Mat3x6, Mat3x7, Mat4x3, Pose3D, Pose3DQuat, Quaternion, Vec3};

const N: usize = 1000;
const TOL: f64 = 1e-6;

fn poses(seed: u64) -> Vec<Pose3D> {
    let mut rng = Rng::new(seed);
    let mut v: Vec<Pose3D> =
        edge_ypr().into_iter().map(|[y, p, r]| Pose3D::from_xyz_ypr(1.0, -2.0, 3.0, y, p, r)).collect();
    v.extend((0..N).map(|_| rng.pose()));
    v
}

fn quaternions(seed: u64) -> Vec<Quaternion> {
    let mut rng = Rng::new(seed);
    let mut v = edge_quaternions();
    v.extend(edge_ypr().into_iter().map(|[y, p, r]| Quaternion::from_ypr(y, p, r, None)));
    v.extend((0..N).map(|_| rng.quaternion()));
    v
}

fn pose_vector(p: &Pose3D) -> Vec<f64> {
    let a = p.yaw_pitch_roll();
    vec![p.t.x, p.t.y, p.t.z, a[0], a[1], a[2]]
}

fn pose_from(x: &[f64]) -> Pose3D {
    Pose3D::from_xyz_ypr(x[0], x[1], x[2], x[3], x[4], x[5])
}

#[test]
fn pose3d_compose_point_jacobians() {
    let mut rng = Rng::new(11);
    for p in poses(1) {
        let l = rng.vec3(10.0);
        let (mut jp, mut jx, mut je) = (Mat3::zeros(), Mat3x6::zeros(), Mat3x6::zeros());
        let g = p.compose_point(&l, Some(&mut jp), Some(&mut jx), Some(&mut je), false);
        assert_jacobian(
            "df_dpoint",
            &jp,
            &|v| vec_of(&p.compose_point(&Vec3::from_column_slice(v), None, None, None, false)),
            &vec_of(&l),
            TOL,
        );
        assert_jacobian(
            "df_dpose",
            &jx,
            &|v| vec_of(&pose_from(v).compose_point(&l, None, None, None, false)),
            &pose_vector(&p),
            TOL,
        );
        let left = |e: &[f64]| vec_of(&(so3_exp(&Vec3::new(e[3], e[4], e[5])) * g + Vec3::new(e[0], e[1], e[2])));
        assert_jacobian("df_dse3 (left)", &je, &left, &[0.0; 6], TOL);
    }
}

#[test]
fn pose3d_compose_point_small_rotation_approximation_is_eq_3_4() {
    let mut rng = Rng::new(12);
    for _ in 0..N {
        let l = rng.vec3(10.0);
        let p = Pose3D::from_xyz_ypr(1.0, 2.0, 3.0, 0.0, 0.0, 0.0);
        let (mut exact, mut approx) = (Mat3x6::zeros(), Mat3x6::zeros());
        p.compose_point(&l, None, Some(&mut exact), None, false);
        let q = rng.pose();
        q.compose_point(&l, None, Some(&mut approx), None, true);
        // At yaw = pitch = roll = 0 the exact Jacobian equals eq. 3.4, whatever the pose.
        assert!((exact - approx).abs().max() < 1e-14);
    }
}

#[test]
fn pose3d_inverse_compose_point_jacobians() {
    let mut rng = Rng::new(21);
    for p in poses(2) {
        let g = rng.vec3(10.0);
        let (mut jp, mut jx, mut je) = (Mat3::zeros(), Mat3x6::zeros(), Mat3x6::zeros());
        p.inverse_compose_point(&g, Some(&mut jp), Some(&mut jx), Some(&mut je));
        assert_jacobian(
            "df_dpoint",
            &jp,
            &|v| vec_of(&p.inverse_compose_point(&Vec3::from_column_slice(v), None, None, None)),
            &vec_of(&g),
            TOL,
        );
        assert_jacobian(
            "df_dpose",
            &jx,
            &|v| vec_of(&pose_from(v).inverse_compose_point(&g, None, None, None)),
            &pose_vector(&p),
            TOL,
        );
        // MRPT's convention: right increment (p ⊕ e^ε)⁻¹ ⊕ g.
        let right = |e: &[f64]| {
            let inc =
                Pose3D::from_rotation_translation(so3_exp(&Vec3::new(e[3], e[4], e[5])), Vec3::new(e[0], e[1], e[2]));
            vec_of(&p.compose(&inc).inverse_compose_point(&g, None, None, None))
        };
        assert_jacobian("df_dse3 (right)", &je, &right, &[0.0; 6], TOL);
    }
}

fn pose_quat_from(x: &[f64]) -> Pose3DQuat {
    Pose3DQuat { t: Vec3::new(x[0], x[1], x[2]), q: Quaternion::new(x[3], x[4], x[5], x[6]) }
}

#[test]
fn pose3d_quat_point_jacobians_include_normalization() {
    let mut rng = Rng::new(31);
    for q in quaternions(3) {
        let p = Pose3DQuat { t: rng.vec3(10.0), q };
        let x = [p.t.x, p.t.y, p.t.z, q.r, q.x, q.y, q.z];
        let a = rng.vec3(10.0);
        let (mut jp, mut jx) = (Mat3::zeros(), Mat3x7::zeros());
        p.compose_point(&a, Some(&mut jp), Some(&mut jx)).unwrap();
        assert_jacobian(
            "compose df_dpoint",
            &jp,
            &|v| vec_of(&p.compose_point(&Vec3::from_column_slice(v), None, None).unwrap()),
            &vec_of(&a),
            TOL,
        );
        assert_jacobian(
            "compose df_dpose",
            &jx,
            &|v| vec_of(&pose_quat_from(v).compose_point(&a, None, None).unwrap()),
            &x,
            TOL,
        );
        p.inverse_compose_point(&a, Some(&mut jp), Some(&mut jx)).unwrap();
        assert_jacobian(
            "inverse df_dpoint",
            &jp,
            &|v| vec_of(&p.inverse_compose_point(&Vec3::from_column_slice(v), None, None).unwrap()),
            &vec_of(&a),
            TOL,
        );
        assert_jacobian(
            "inverse df_dpose",
            &jx,
            &|v| vec_of(&pose_quat_from(v).inverse_compose_point(&a, None, None).unwrap()),
            &x,
            TOL,
        );
    }
}

#[test]
fn quaternion_normalization_jacobian() {
    for q in quaternions(4) {
        let j = q.normalization_jacobian();
        let f = |v: &[f64]| Quaternion::new(v[0], v[1], v[2], v[3]).unit().unwrap().to_array().to_vec();
        assert_jacobian("normalization", &j, &f, &q.to_array(), TOL);
    }
}

#[test]
fn quaternion_from_ypr_jacobian_eq_2_8() {
    let mut rng = Rng::new(5);
    let mut angles = edge_ypr();
    angles.extend((0..N).map(|_| rng.ypr()));
    for a in angles {
        let mut j = Mat4x3::zeros();
        Quaternion::from_ypr(a[0], a[1], a[2], Some(&mut j));
        let f = |v: &[f64]| Quaternion::from_ypr(v[0], v[1], v[2], None).to_array().to_vec();
        assert_jacobian("dq_dypr", &j, &f, &a, TOL);
    }
}

/// YPR of q unwrapped around `base`, so differences do not jump by 2π.
fn rpy_near(q: &Quaternion, base: &[f64; 3]) -> Vec<f64> {
    let a = q.rpy();
    (0..3).map(|i| base[i] + angle_diff(a[i], base[i])).collect()
}

#[test]
fn quaternion_rpy_jacobian_times_jnorm_is_derivative_of_rpy() {
    let mut rng = Rng::new(6);
    let mut qs = quaternions(7);
    qs.retain(|q| {
        let p = q.rpy()[1];
        p.cos() > 1e-3
    });
    qs.extend((0..N).map(|_| rng.quaternion()));
    for q in qs {
        let (ypr, j) = q.rpy_and_jacobian().unwrap();
        let jq: Mat3x4 = j * q.normalization_jacobian();
        let f = |v: &[f64]| rpy_near(&Quaternion::new(v[0], v[1], v[2], v[3]), &ypr);
        let h = 1e-6 * ypr[1].cos().min(1.0);
        let fd = numeric_jacobian(&f, &q.to_array(), h);
        let scale = fd.iter().flatten().fold(1.0f64, |m, v| m.max(v.abs()));
        for r in 0..3 {
            for c in 0..4 {
                assert!(
                    (jq[(r, c)] - fd[r][c]).abs() <= 1e-5 * scale,
                    "q={q:?} r={r} c={c}: {} vs {}",
                    jq[(r, c)],
                    fd[r][c]
                );
            }
        }
    }
}

#[test]
fn quaternion_rpy_jacobian_near_gimbal_lock() {
    // pitch = ±(π/2 − 10⁻ᵏ): the entries grow as 10ᵏ; the step shrinks with δ.
    for k in 1..=8 {
        let d = 10f64.powi(-k);
        for s in [1.0, -1.0] {
            let q = Quaternion::from_ypr(0.3, s * (std::f64::consts::FRAC_PI_2 - d), -0.2, None);
            let (ypr, j) = q.rpy_and_jacobian().unwrap();
            let jq: Mat3x4 = j * q.normalization_jacobian();
            let f = |v: &[f64]| rpy_near(&Quaternion::new(v[0], v[1], v[2], v[3]), &ypr);
            let fd = numeric_jacobian(&f, &q.to_array(), 1e-3 * d);
            let scale = fd.iter().flatten().fold(1.0f64, |m, v| m.max(v.abs()));
            for r in 0..3 {
                for c in 0..4 {
                    assert!(
                        (jq[(r, c)] - fd[r][c]).abs() <= 1e-4 * scale,
                        "k={k} r={r} c={c}: {} vs {}",
                        jq[(r, c)],
                        fd[r][c]
                    );
                }
            }
        }
    }
}

/// The raw (MRPT-convention) Jacobian is the derivative of the tutorial's
/// non-scale-invariant formulas (errata 2.13), evaluated on the raw q.
#[test]
fn quaternion_rpy_jacobian_matches_mrpt_definition() {
    let mut rng = Rng::new(8);
    for _ in 0..N {
        let q = rng.quaternion().normalize().unwrap();
        let (_, j) = q.rpy_and_jacobian().unwrap();
        if q.rpy()[1].cos() < 1e-2 {
            continue;
        }
        let base = q.rpy();
        let f = |v: &[f64]| {
            let (r, x, y, z) = (v[0], v[1], v[2], v[3]);
            let yaw = (2.0 * (r * z + x * y)).atan2(1.0 - 2.0 * (y * y + z * z));
            let pitch = (2.0 * (r * y - x * z)).asin();
            let roll = (2.0 * (r * x + y * z)).atan2(1.0 - 2.0 * (x * x + y * y));
            let a = [yaw, pitch, roll];
            (0..3).map(|i| base[i] + angle_diff(a[i], base[i])).collect()
        };
        assert_jacobian("dr_dq (MRPT form)", &j, &f, &q.to_array(), 1e-5);
    }
}
