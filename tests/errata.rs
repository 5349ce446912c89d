//! One named regression test per erratum of tutorial §1–6 (docs/errata.md),
//! with the errata's own test vectors; each fails on the printed formula.
#![allow(
    clippy::excessive_precision,
    clippy::approx_constant,
    reason = "the test vectors are the errata's 17-digit values, as printed"
)]

mod common;
use common::*;
use rigid::ypr::{rotation_from_ypr, ypr_from_rotation};
use rigid::{Mat3, Mat3x7, Mat4, Pose3D, Pose3DQuat, Quaternion, Vec3};
use std::f64::consts::{FRAC_PI_2, PI};

fn close(a: f64, b: f64, tol: f64) -> bool {
    (a - b).abs() <= tol
}

#[test]
fn erratum_1_7_normalization_jacobian_at_unit_norm_is_i_minus_qqt_not_i() {
    let q = Quaternion::from_ypr(0.4, -0.3, 1.2, None);
    let j = q.normalization_jacobian();
    let v = nalgebra::Vector4::from(q.to_array());
    assert!((j - (Mat4::identity() - v * v.transpose())).abs().max() < 1e-15);
    assert!((j - Mat4::identity()).abs().max() > 0.1);
}

#[test]
fn erratum_2_9_yaw_and_roll_need_the_two_argument_atan2() {
    let mut rng = Rng::new(29);
    let mut one_arg_wrong = 0;
    for _ in 0..2000 {
        let a = rng.ypr();
        let q = Quaternion::from_ypr(a[0], a[1], a[2], None);
        let b = q.rpy();
        assert!(rotation_distance(&rotation_from_ypr(a[0], a[1], a[2]), &rotation_from_ypr(b[0], b[1], b[2])) < 2e-15);
        let (r, x, y, z) = (q.r, q.x, q.y, q.z);
        let yaw1 = (2.0 * (r * z + x * y) / (1.0 - 2.0 * (y * y + z * z))).atan();
        let roll1 = (2.0 * (r * x + y * z) / (1.0 - 2.0 * (x * x + y * y))).atan();
        if rotation_distance(&rotation_from_ypr(a[0], a[1], a[2]), &rotation_from_ypr(yaw1, b[1], roll1)) > 1e-6 {
            one_arg_wrong += 1;
        }
    }
    // errata.md: 1454 of 2000 random poses come back wrong with the one-argument tan⁻¹.
    assert!(one_arg_wrong > 1000, "{one_arg_wrong}");
}

#[test]
fn erratum_2_10_t7_exact_lock_is_not_nan() {
    let h = 0.70710678118654757;
    let q = Quaternion::new(h, 0.0, h, 0.0);
    assert!(2.0 * (q.r * q.y - q.x * q.z) > 1.0, "Δ = 0.50000000000000011: asin would give NaN");
    assert_eq!(q.rpy(), [0.0, 1.5707963267948966, 0.0]);
    let (_, j) = q.rpy_and_jacobian().unwrap();
    assert!(j.iter().all(|v| v.is_finite()));
}

#[test]
fn erratum_2_10_t8_near_lock_pitch_and_yaw_minus_roll() {
    let q = Quaternion::new(0.68512454380278787, -0.17494101727950642, 0.68512454373216558, 0.17494101728304048);
    let [yaw, pitch, roll] = q.rpy();
    assert!(close(pitch, 1.5707963266948965, 1e-15), "{pitch}");
    assert!(close(yaw - roll, 0.5, 1e-14), "{}", yaw - roll);
    assert!(rotation_distance(&q.rotation_matrix(), &rotation_from_ypr(yaw, pitch, roll)) <= 1e-15);
}

#[test]
fn erratum_2_13_rpy_jacobian_at_exact_lock_is_the_finite_limit() {
    for s in [1.0, -1.0] {
        let q = Quaternion::from_ypr(0.8, s * FRAC_PI_2, 0.0, None);
        let q = if s > 0.0 { Quaternion::new(q.r, q.x, q.r, -q.x) } else { Quaternion::new(q.r, q.x, -q.r, q.x) };
        let (ypr, j) = q.rpy_and_jacobian().unwrap();
        assert_eq!(ypr[1], s * FRAC_PI_2);
        let d = q.r * q.r + q.x * q.x;
        let expect = [s * 2.0 * q.x / d, -s * 2.0 * q.r / d, 0.0, 0.0];
        for c in 0..4 {
            assert!(close(j[(0, c)], expect[c], 1e-15) && j[(1, c)] == 0.0 && j[(2, c)] == 0.0);
        }
    }
}

#[test]
fn erratum_2_17_ry_is_a_proper_rotation() {
    let c = 0.3f64;
    let r = rotation_from_ypr(0.0, c, 0.0);
    let expect = Mat3::new(c.cos(), 0.0, c.sin(), 0.0, 1.0, 0.0, -c.sin(), 0.0, c.cos());
    assert!((r - expect).abs().max() < 1e-16);
    assert!(close(r.determinant(), 1.0, 1e-15));
}

#[test]
fn erratum_2_19_t12_entry_11_is_qr2_plus_qx2_minus_qy2_minus_qz2() {
    let r = Quaternion::new(0.5, 0.5, 0.5, 0.5).rotation_matrix();
    assert_eq!(r, Mat3::new(0.0, 0.0, 1.0, 1.0, 0.0, 0.0, 0.0, 1.0, 0.0));
}

#[test]
fn erratum_2_20_n4_noisy_matrix_at_lock_keeps_its_rotation() {
    let mut rng = Rng::new(220);
    for k in [6, 9, 12] {
        let r0 = rotation_from_ypr(0.4, FRAC_PI_2 - 10f64.powi(-k), -1.3);
        let ulp = f64::EPSILON;
        let noisy = r0.map(|v| v + rng.uniform(-0.5, 0.5) * ulp);
        let a = ypr_from_rotation(&noisy);
        assert!(rotation_distance(&noisy, &rotation_from_ypr(a[0], a[1], a[2])) < 2e-15, "k={k}");
        // Shepperd, not the YPR route (errata: 8.5e-5 at δ = 1e-12).
        assert!(rotation_distance(&noisy, &Quaternion::from_rotation_matrix(&noisy).rotation_matrix()) < 2e-15);
    }
}

#[test]
fn erratum_2_6_n4_t9_matrix_to_quaternion_at_pi() {
    let q = Quaternion::from_rotation_matrix(&Mat3::from_diagonal(&Vec3::new(1.0, -1.0, -1.0)));
    assert_eq!(q.to_array().map(f64::abs), [0.0, 1.0, 0.0, 0.0]);
    let q = Quaternion::from_rotation_matrix(&Mat3::new(0.0, 1.0, 0.0, 1.0, 0.0, 0.0, 0.0, 0.0, -1.0));
    let h = 0.70710678118654757;
    for (a, b) in q.to_array().map(f64::abs).iter().zip([0.0, h, h, 0.0]) {
        assert!(close(*a, b, 2e-16));
    }
}

#[test]
fn erratum_3_6_row_3_uses_qr_qx() {
    let q = Quaternion::from_ypr(0.9, -0.4, 2.1, None);
    let p = Pose3DQuat { t: Vec3::new(0.5, -1.2, 2.0), q };
    let a = Vec3::new(0.3, -0.8, 1.5);
    let g = p.compose_point(&a, None, None).unwrap();
    let expect = rotation_from_ypr(0.9, -0.4, 2.1) * a + p.t;
    assert!((g - expect).abs().max() < 1e-15);
    let (r, x, y, z) = (q.r, q.x, q.y, q.z);
    let printed_z =
        p.t.z + 2.0 * ((x * z - r * y) * a.x + (0.0 * x + y * z) * a.y) + (r * r - x * x - y * y + z * z) * a.z;
    assert!((printed_z - g.z).abs() > 1e-3);
}

fn t11() -> (Pose3DQuat, Vec3) {
    let q = Quaternion::new(0.82956135578434020, 0.20739033894608505, -0.31108550841912758, 0.41478067789217010);
    (Pose3DQuat { t: Vec3::new(0.5, -1.2, 2.0), q }, Vec3::new(0.3, -0.8, 1.5))
}

#[test]
fn erratum_4_1_t11_inverse_compose_is_rt_not_r() {
    let (p, a) = t11();
    let l = p.inverse_compose_point(&a, None, None).unwrap();
    let expect = Vec3::new(-0.21290322580645160, 0.34838709677419355, -0.53225806451612900);
    assert!((l - expect).abs().max() < 1e-15, "{l}");
    assert!((l - Vec3::new(-0.24731182795698928, 0.41720430107526879, -0.46344086021505376)).abs().max() > 0.03);
}

#[test]
fn erratum_4_5_t11_jacobian_signs() {
    let (p, a) = t11();
    let mut j = Mat3x7::zeros();
    p.inverse_compose_point(&a, None, Some(&mut j)).unwrap();
    let before_jnorm = nalgebra::SMatrix::<f64, 3, 4>::new(
        0.020739033894608534,
        -0.66364908462747219,
        0.74660522020590625,
        0.78808328799512317,
        -0.041478067789217012,
        -1.0369516947304254,
        -0.49773681347060411,
        -0.020739033894608534,
        -0.041478067789217025,
        -0.41478067789217010,
        -0.62217101683825515,
        -0.33182454231373609,
    );
    let expect = before_jnorm * p.q.normalization_jacobian();
    assert!((j.fixed_view::<3, 4>(0, 3) - expect).abs().max() < 1e-14);
    assert!((j.fixed_view::<3, 3>(0, 0) + p.q.rotation_matrix().transpose()).abs().max() < 1e-16);
}

#[test]
fn erratum_5_5_quaternion_composition_is_the_stacked_7_vector() {
    let mut rng = Rng::new(55);
    for _ in 0..200 {
        let (a, b) = (rng.pose(), rng.pose());
        let (qa, qb) = (Pose3DQuat::from_pose3d(&a), Pose3DQuat::from_pose3d(&b));
        let c = qa.compose(&qb).unwrap();
        let m = a.compose(&b);
        assert!((c.t - m.t).abs().max() < 1e-13);
        assert!((c.q.rotation_matrix() - m.rot).abs().max() < 1e-14);
        assert!(c.q.r >= 0.0 && close(c.q.norm(), 1.0, 4.5e-16));
    }
}

#[test]
fn erratum_6_1_inverse_translation_is_minus_rt_t() {
    let (p, _) = t11();
    let i = p.inverse();
    let r = p.q.rotation_matrix();
    assert!((i.t + r.transpose() * p.t).abs().max() < 1e-15);
    assert!((i.t + r * p.t).abs().max() > 0.1, "the printed 4.1 gives −R t");
    assert_eq!(i.q.to_array(), [p.q.r, -p.q.x, -p.q.y, -p.q.z]);
}

#[test]
fn erratum_6_5_fast_homogeneous_inverse() {
    let p = Pose3D::from_xyz_ypr(1.0, 2.0, 3.0, 0.5, -0.2, 2.9);
    let inv = p.inverse_homogeneous_matrix();
    let full = p.homogeneous_matrix().try_inverse().unwrap();
    assert!((inv - full).abs().max() < 1e-14);
}

#[test]
fn mrpt_golden_values() {
    // MRPT 2.5.8 outputs printed by an independent C++ run (docs/errata.md, test vectors).
    let d = PI / 180.0;
    let p1 = Pose3D::from_xyz_ypr(1.0, 2.0, 3.0, 30.0 * d, 10.0 * d, 60.0 * d);
    let p2 = Pose3D::from_xyz_ypr(4.0, -5.0, 6.0, -20.0 * d, 40.0 * d, 5.0 * d);
    let q = p1.as_quaternion(None);
    for (a, b) in q.to_array().iter().zip([0.844611889707483, 0.461589668147994, 0.201824280020944, 0.181197941538545])
    {
        assert!(close(*a, b, 1e-14));
    }
    let s = p1.compose(&p2);
    let a = s.yaw_pitch_roll();
    let expect =
        [8.0595208724534, -2.81093506988737, 0.99548788860669, 1.13002407072969, 0.72744683375161, 1.54425631608359];
    for (v, e) in [s.t.x, s.t.y, s.t.z, a[0], a[1], a[2]].iter().zip(expect) {
        assert!(close(*v, e, 1e-13), "{v} vs {e}");
    }
    let g = p1.compose_point(&Vec3::new(10.0, 11.0, 12.0), None, None, None, false);
    assert!((g - Vec3::new(14.3097376070658, 4.03523355136864, 16.5539185928808)).abs().max() < 1e-12);
    let l = p1.inverse_compose_point(&Vec3::new(10.0, 11.0, 12.0), None, None, None);
    assert!((l - Vec3::new(10.5446180771246, 11.1717831031657, 2.64618440464746)).abs().max() < 1e-12);
}

// ---- Lie-group errata (tutorial §9–10, errata N1, N2, N5, T1–T15) ----

use rigid::se3::{self, Vec6};
use rigid::{jacobians, so3};

#[test]
fn erratum_9_19_t1_log_near_pi() {
    let r = Mat3::new(-1.0, -1.0000000000000001e-09, 0.0, 1.0000000000000001e-09, -1.0, 0.0, 0.0, 0.0, 1.0);
    let w = so3::log(&r);
    assert!((w - Vec3::new(0.0, 0.0, 3.1415926525897930)).norm() <= 1e-15, "{w}");
}

#[test]
fn erratum_9_19_t2_log_at_exactly_pi() {
    let w = so3::log(&Mat3::new(0.0, 1.0, 0.0, 1.0, 0.0, 0.0, 0.0, 0.0, -1.0));
    let e = Vec3::new(2.2214414690791831, 2.2214414690791831, 0.0);
    assert!((w - e).norm().min((w + e).norm()) <= 1e-15, "{w}");
}

#[test]
fn erratum_9_19_t3_log_near_zero() {
    let r = Mat3::new(
        1.0,
        -3.0000000000999999e-10,
        -1.9999999998499999e-10,
        2.9999999999000000e-10,
        1.0,
        -1.0000000003000000e-10,
        2.0000000001500000e-10,
        9.9999999969999998e-11,
        1.0,
    );
    let w = so3::log(&r);
    let e = Vec3::new(9.9999999999999991e-11, -1.9999999999999998e-10, 3.0000000000000000e-10);
    assert!((w - e).norm() <= 1e-15 * e.norm(), "{w}");
}

#[test]
fn erratum_9_27_t4_se3_log_small_rotation() {
    let rot = Mat3::new(
        0.99999999999993505,
        3.0000000999999298e-07,
        1.9999998499999533e-07,
        -2.9999998999999302e-07,
        0.99999999999995004,
        -1.0000002999999767e-07,
        -2.0000001499999533e-07,
        9.9999969999997663e-08,
        0.99999999999997502,
    );
    let t = Vec3::new(0.99999974999996921, -2.0000001749999683, 0.49999980000001082);
    let v = se3::log(&Pose3D::from_rotation_translation(rot, t));
    let e = [1.0, -2.0, 0.5, 9.9999999999999995e-08, 1.9999999999999999e-07, -2.9999999999999999e-07];
    for i in 0..6 {
        assert!(close(v[i], e[i], 1e-14), "{i}: {}", v[i]);
    }
}

#[test]
fn erratum_9_16_t5_exp_at_exactly_zero() {
    assert_eq!(so3::exp(&Vec3::zeros()), Mat3::identity());
    assert_eq!(so3::left_jacobian(&Vec3::zeros()), Mat3::identity());
    let p = se3::exp(&Vec6::new(1.0, 2.0, 3.0, 0.0, 0.0, 0.0));
    assert_eq!(p.rot, Mat3::identity());
    assert_eq!(p.t, Vec3::new(1.0, 2.0, 3.0));
}

#[test]
fn erratum_9_24_t6_se3_exp_tiny_rotation() {
    let p = se3::exp(&Vec6::new(1.0, 0.0, 0.0, 0.0, 0.0, 1e-9));
    assert!(close(p.t.x, 1.0, 1e-16) && close(p.t.y, 5.0000000000000003e-10, 1e-25) && p.t.z == 0.0, "{}", p.t);
}

#[test]
fn erratum_10_11_t10_row_1_has_b_at_position_6() {
    let r = Mat3::new(
        0.51888412962373565,
        -0.53207696984048070,
        -0.66906902348710673,
        0.28698020568653471,
        0.84567981516233026,
        -0.44996445611972630,
        0.80523389246152111,
        0.041469849196482944,
        0.59150539307675665,
    );
    let j = so3::jacob_dlogv_dv(&r);
    let (b, a1) = (0.61045799358058150, -0.066305266070330465);
    let row = [a1, 0.0, 0.0, 0.0, a1, b, 0.0, -b, a1];
    for c in 0..9 {
        assert!(close(j[(0, c)], row[c], 1e-14), "col {c}: {}", j[(0, c)]);
    }
    assert!(close(j[(1, 0)], 0.19891579821099140, 1e-14) && close(j[(2, 0)], -0.11050877678388411, 1e-14));
}

#[test]
fn erratum_10_11_t10b_no_constant_branch_near_zero() {
    // θ = 0.01 sits at the series switch (closed form); just below it the series.
    for w in [0.01 * (1.0 - 1e-12), 0.01, 0.01 * (1.0 + 1e-12)] {
        let j = so3::jacob_dlogv_dv(&so3::exp(&Vec3::new(w, 0.0, 0.0)));
        assert!(close(j[(0, 5)], 0.50000833343055662, 2e-15), "{}", j[(0, 5)]);
        assert!(close(j[(0, 0)], -0.0016667055561706433, 2e-15), "{}", j[(0, 0)]);
    }
}

#[test]
fn erratum_10_19_t13_sign_of_the_first_block() {
    let d = Pose3D::from_rotation_translation(rotation_from_ypr(FRAC_PI_2, 0.0, 0.0), Vec3::new(1.0, 2.0, 3.0));
    let j = jacobians::jacob_ddexpe_de(&d);
    for r in 0..3 {
        for c in 0..6 {
            let e = if (r, c) == (0, 5) || (r, c) == (2, 4) { -1.0 } else { 0.0 };
            assert!(close(j[(r, c)], e, 1e-15), "({r},{c}) = {}", j[(r, c)]);
        }
    }
}

#[test]
fn erratum_9_27_t14_v_inverse_coefficient() {
    for (t, d) in [
        (1e-8, 0.083333333333333329),
        (1e-3, 0.083333334722222249),
        (0.5, 0.083682635354059898),
        (PI - 1e-6, 0.10132116856794056),
        (PI, 0.10132118364233778),
    ] {
        let got = so3::Coefficients::of(t).d;
        assert!((got - d).abs() <= 2e-16 * d, "θ = {t}: {got}");
    }
}

#[test]
fn erratum_n5_t15_jl_inverse_near_pi() {
    let j = so3::left_jacobian_inverse(&Vec3::new(0.0, 0.0, PI - 1e-6));
    let e = [
        7.8539791339751381e-07,
        1.5707958267948967,
        0.0,
        -1.5707958267948967,
        7.8539791339751381e-07,
        0.0,
        0.0,
        0.0,
        1.0,
    ];
    for i in 0..9 {
        assert!(close(j[(i / 3, i % 3)], e[i], 1e-15), "{i}: {}", j[(i / 3, i % 3)]);
    }
}
