//! The core's Jacobians outside the Lie-group battery (`tests/lie_groups.rs`)
//! against central finite differences, on 1,000 fixed-seed random inputs plus
//! the edge list.

mod common;
use common::*;
use rigid::{Mat3x4, Mat3x6, Mat4x3, Pose3D, Quaternion};

const N: usize = 1000;
const TOL: f64 = 1e-6;

fn quaternions(seed: u64) -> Vec<Quaternion> {
    let mut rng = Rng::new(seed);
    let mut v = edge_quaternions();
    v.extend(edge_ypr().into_iter().map(|[y, p, r]| Quaternion::from_ypr(y, p, r, None)));
    v.extend((0..N).map(|_| rng.quaternion()));
    v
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
