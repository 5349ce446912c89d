//! Conversions and group laws, at the edge list and on random inputs:
//! R → q → R and R → YPR → R within 2e-15 rad at pitch = ±(90° − 10⁻ᵏ).

mod common;
use common::*;
use rigid::ypr::{rotation_from_ypr, wrap_to_pi, ypr_from_rotation};
use rigid::{Mat3, Pose3D, Pose3DQuat, Quaternion, Vec3};
use std::f64::consts::{FRAC_PI_2, PI};

fn gimbal_rotations() -> Vec<Mat3> {
    let mut rng = Rng::new(100);
    let mut v = Vec::new();
    for k in 1..=12 {
        let d = 10f64.powi(-k);
        for s in [1.0, -1.0] {
            for _ in 0..20 {
                v.push(rotation_from_ypr(rng.uniform(-PI, PI), s * (FRAC_PI_2 - d), rng.uniform(-PI, PI)));
            }
        }
    }
    for s in [1.0, -1.0] {
        for _ in 0..20 {
            v.push(rotation_from_ypr(rng.uniform(-PI, PI), s * FRAC_PI_2, rng.uniform(-PI, PI)));
        }
    }
    v
}

fn all_rotations() -> Vec<Mat3> {
    let mut rng = Rng::new(101);
    let mut v = gimbal_rotations();
    v.extend(edge_ypr().iter().map(|a| rotation_from_ypr(a[0], a[1], a[2])));
    v.extend(edge_quaternions().iter().map(|q| q.rotation_matrix()));
    v.extend((0..2000).map(|_| {
        let a = rng.ypr();
        rotation_from_ypr(a[0], a[1], a[2])
    }));
    v
}

#[test]
fn rotation_to_quaternion_and_back_within_2e_15_rad() {
    for r in all_rotations() {
        let q = Quaternion::from_rotation_matrix(&r);
        assert!(q.r >= 0.0 && (q.norm() - 1.0).abs() < 4e-16);
        let e = rotation_distance(&r, &q.rotation_matrix());
        assert!(e <= 2e-15, "R→q→R error {e:e} for {r}");
    }
}

#[test]
fn rotation_to_ypr_and_back_within_2e_15_rad() {
    for r in all_rotations() {
        let a = ypr_from_rotation(&r);
        assert!(a[1].abs() <= FRAC_PI_2 && a[0].abs() <= PI && a[2].abs() <= PI);
        let e = rotation_distance(&r, &rotation_from_ypr(a[0], a[1], a[2]));
        assert!(e <= 2e-15, "R→YPR→R error {e:e} for {r}");
    }
}

#[test]
fn quaternion_to_ypr_and_back_within_2e_15_rad() {
    let mut rng = Rng::new(102);
    let mut qs: Vec<Quaternion> = gimbal_rotations().iter().map(Quaternion::from_rotation_matrix).collect();
    qs.extend(edge_quaternions());
    qs.extend((0..2000).map(|_| rng.quaternion()));
    for q in qs {
        let a = q.rpy();
        let e = rotation_distance(&q.rotation_matrix(), &rotation_from_ypr(a[0], a[1], a[2]));
        assert!(e <= 2e-15, "q→YPR→R error {e:e} for {q:?}");
    }
}

#[test]
fn pitch_is_accurate_to_1e_15_near_the_lock() {
    for k in 1..=12 {
        let pitch = FRAC_PI_2 - 10f64.powi(-k);
        for s in [1.0, -1.0] {
            let q = Quaternion::from_ypr(0.7, s * pitch, -1.1, None);
            assert!((q.rpy()[1] - s * pitch).abs() <= 1e-15, "k={k}");
            let r = rotation_from_ypr(0.7, s * pitch, -1.1);
            assert!((ypr_from_rotation(&r)[1] - s * pitch).abs() <= 1e-15, "k={k}");
        }
    }
}

#[test]
fn ypr_given_by_the_user_reads_back_exactly() {
    let mut rng = Rng::new(103);
    for _ in 0..2000 {
        let a = [rng.uniform(-10.0, 10.0), rng.uniform(-10.0, 10.0), rng.uniform(-10.0, 10.0)];
        let p = Pose3D::from_xyz_ypr(1.0, 2.0, 3.0, a[0], a[1], a[2]);
        assert_eq!(p.yaw_pitch_roll(), a.map(wrap_to_pi));
    }
    // MRPT's wrapToPi maps π to −π and does not fold pitch into [−π/2, π/2].
    assert_eq!(
        Pose3D::from_xyz_ypr(0.0, 0.0, 0.0, PI, 2.0, 0.0).yaw_pitch_roll(),
        [-PI, wrap_to_pi(2.0), wrap_to_pi(0.0)]
    );
}

#[test]
fn angles_of_a_matrix_built_pose_describe_its_rotation() {
    let mut rng = Rng::new(104);
    for _ in 0..2000 {
        let a = rng.ypr();
        let p = Pose3D::from_rotation_translation(rotation_from_ypr(a[0], a[1], a[2]), Vec3::zeros());
        let b = p.yaw_pitch_roll();
        for i in 0..3 {
            assert!(angle_diff(a[i], b[i]).abs() < 1e-12 * (1.0 / a[1].cos()).max(1.0));
        }
    }
}

#[test]
fn group_laws_hold_for_both_pose_types() {
    let mut rng = Rng::new(105);
    for _ in 0..2000 {
        let (a, b) = (rng.pose(), rng.pose());
        let ab = a.compose(&b);
        // (a ⊕ b) ⊖ a = a⁻¹ ⊕ a ⊕ b = b
        let back = ab.inverse_compose(&a);
        assert!((back.rot - b.rot).abs().max() < 1e-14 && (back.t - b.t).abs().max() < 1e-13);
        let i = a.compose(&a.inverse());
        assert!((i.rot - Mat3::identity()).abs().max() < 1e-15 && i.t.abs().max() < 1e-14);
        assert!(
            (a.inverse_homogeneous_matrix() * a.homogeneous_matrix() - rigid::Mat4::identity()).abs().max() < 1e-14
        );
        // The quaternion pose agrees with the matrix pose.
        let (qa, qb) = (Pose3DQuat::from_pose3d(&a), Pose3DQuat::from_pose3d(&b));
        let qab = qa.compose(&qb).unwrap();
        assert!((qab.q.rotation_matrix() - ab.rot).abs().max() < 1e-14 && (qab.t - ab.t).abs().max() < 1e-13);
        let qd = qa.inverse_compose(&qb).unwrap();
        let d = a.inverse_compose(&b);
        assert!((qd.q.rotation_matrix() - d.rot).abs().max() < 1e-14 && (qd.t - d.t).abs().max() < 1e-13);
        let qi = qa.inverse();
        let ai = a.inverse();
        assert!((qi.q.rotation_matrix() - ai.rot).abs().max() < 1e-14 && (qi.t - ai.t).abs().max() < 1e-13);
        let l = rng.vec3(10.0);
        let g = a.compose_point(&l, None, None, None, false);
        assert!((qa.compose_point(&l, None, None).unwrap() - g).abs().max() < 1e-13);
        assert!((a.inverse_compose_point(&g, None, None, None) - l).abs().max() < 1e-13);
        assert!((qa.inverse_compose_point(&g, None, None).unwrap() - l).abs().max() < 1e-13);
        assert!((Pose3D::from_pose3d_quat(&qa).rot - a.rot).abs().max() < 1e-15);
    }
}

#[test]
fn unnormalized_and_negative_quaternions_are_their_unit_rotation() {
    let mut rng = Rng::new(106);
    for _ in 0..2000 {
        let q = rng.quaternion();
        let u = q.unit().unwrap();
        let m = u.rotation_matrix();
        assert!((q.rotation_matrix() - m).abs().max() < 1e-15);
        let neg = Quaternion::new(-q.r, -q.x, -q.y, -q.z);
        assert!((neg.rotation_matrix() - m).abs().max() < 1e-15);
        for i in 0..3 {
            assert!(angle_diff(q.rpy()[i], u.rpy()[i]).abs() < 1e-13 / u.rpy()[1].cos().max(1e-3));
        }
        let n = q.normalize().unwrap();
        assert!(n.r >= 0.0 && (n.norm() - 1.0).abs() < 4.5e-16);
        // ln is scale-invariant and exp(ln q) is q/‖q‖, same sign.
        let e = Quaternion::exp(&q.ln());
        assert!((e.to_array().iter().zip(u.to_array()).map(|(a, b)| (a - b).abs()).fold(0.0, f64::max)) < 1e-14);
    }
}

#[test]
fn quaternion_exp_ln_near_zero_and_pi() {
    for k in 0..=15 {
        let th = 10f64.powi(-k);
        for w in [Vec3::new(th, 0.0, 0.0), Vec3::new(0.0, -th, 0.0), Vec3::new(th, th, -th) / 3f64.sqrt()] {
            let l = Quaternion::exp(&w).ln();
            assert!((l - w).norm() <= 1e-15 * th, "θ={th:e}: {l:?}");
            let lp = Quaternion::exp(&(w.normalize() * (PI - th))).ln();
            assert!((lp - w.normalize() * (PI - th)).norm() <= 2e-15, "π−{th:e}");
        }
    }
}

#[test]
fn inverse_squared_norm_is_within_an_ulp_of_the_division() {
    let mut rng = Rng::new(107);
    let band = rigid::tolerance::NEWTON_UNIT_BAND;
    for k in 0..20000 {
        // Near-unit quaternions (inside and just outside the band) and arbitrary ones.
        let u = rng.quaternion().unit().unwrap();
        let s = match k % 3 {
            0 => 1.0 + band * rng.uniform(-0.49, 0.49),
            1 => 1.0 + band * rng.uniform(0.51, 2.0) * if k % 2 == 0 { 1.0 } else { -1.0 },
            _ => rng.uniform(0.1, 10.0),
        };
        let q = Quaternion::new(u.r * s, u.x * s, u.y * s, u.z * s);
        let exact = 1.0 / q.norm_sqr();
        let got = q.inv_norm_sqr();
        assert!((got - exact).abs() <= f64::EPSILON * exact, "{q:?}: {got} vs {exact}");
        // Rotating without R equals rotating with R(q/‖q‖), both directions.
        let p = Vec3::new(rng.uniform(-10.0, 10.0), rng.uniform(-10.0, 10.0), rng.uniform(-10.0, 10.0));
        let m = u.rotation_matrix();
        assert!((q.rotate_point(&p) - m * p).amax() < 1e-14 * 10.0);
        assert!((q.inverse_rotate_point(&p) - m.transpose() * p).amax() < 1e-14 * 10.0);
    }
}

/// The rotation test of `rigid_pose3d_from_rotation_and_translation` and the
/// homogeneous-matrix constructors: every rotation of the edge list is
/// accepted, also with each entry moved by 1e-11 (drift, 12 printed digits);
/// each entry moved by 1e-8, NaN or ±∞ in each entry, a reflection, a scale of
/// 1 + 4e-9 and a shear are rejected.
#[test]
fn the_rotation_test_accepts_rotations_and_rejects_the_rest() {
    use rigid::so3::is_rotation;
    for r in all_rotations() {
        assert!(is_rotation(&r), "{r}");
        for k in 0..9 {
            let (mut near, mut off) = (r, r);
            near[k] += 1e-11;
            off[k] += 1e-8;
            assert!(is_rotation(&near), "entry {k} moved by 1e-11");
            assert!(!is_rotation(&off), "entry {k} moved by 1e-8");
            for bad in [f64::NAN, f64::INFINITY, f64::NEG_INFINITY] {
                let mut b = r;
                b[k] = bad;
                assert!(!is_rotation(&b), "entry {k} = {bad}");
            }
        }
        assert!(!is_rotation(&(-r)), "reflection");
        assert!(!is_rotation(&(r * (1.0 + 4e-9))), "scaled");
        let mut shear = r;
        shear.set_column(1, &(r.column(1) + r.column(0) * 1e-6));
        assert!(!is_rotation(&shear), "shear");
    }
}
