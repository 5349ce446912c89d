//! The §7 and §10 Jacobians and the SO(3) log derivative (eq. 10.11) against
//! central finite differences on 1,000 fixed-seed random points and at the
//! singular points (θ = 0, tiny θ, both sides of the series switch, near π,
//! gimbal lock). The SO(3)/SE(3) Jacobians and the adjoint are in the
//! Lie-group battery, `tests/lie_groups.rs`.

mod common;
use common::*;
use rigid::jacobians::{self as jac, Vec12};
use rigid::se3::{self, Vec6};
use rigid::{Pose3D, Vec3, so3};
use std::f64::consts::PI;

const TOL: f64 = 1e-6;

fn rotation_vectors() -> Vec<Vec3> {
    let mut rng = Rng::new(400);
    let axis = Vec3::new(0.3, -0.8, 0.52).normalize();
    let mut v: Vec<Vec3> = edge_thetas().into_iter().map(|t| axis * t).collect();
    v.extend((0..1000).map(|_| {
        let a = rng.vec3(1.0).normalize();
        a * rng.uniform(0.0, PI - 1e-3)
    }));
    v
}

fn poses() -> Vec<Pose3D> {
    let mut rng = Rng::new(401);
    let mut v: Vec<Pose3D> =
        edge_ypr().iter().map(|a| Pose3D::from_xyz_ypr(1.0, -2.0, 0.5, a[0], a[1], a[2])).collect();
    v.extend((0..1000).map(|_| rng.pose()));
    v
}

fn v6(x: &[f64]) -> Vec6 {
    Vec6::from_column_slice(x)
}
fn s6(v: &Vec6) -> Vec<f64> {
    v.iter().copied().collect()
}
fn s12(v: &Vec12) -> Vec<f64> {
    v.iter().copied().collect()
}

/// The formal ω(R) = acos((tr R − 1)/2)/(2 sin θ)·[R − Rᵀ]∇ on any 9 numbers.
fn formal_log(v: &[f64]) -> Vec<f64> {
    let r = rigid::Mat3::from_column_slice(v);
    let c = 0.5 * (r.trace() - 1.0);
    let th = c.acos();
    let k = th / (2.0 * (1.0 - c * c).sqrt());
    vec_of(&(so3::vee_r_minus_rt(&r) * k))
}

#[test]
fn so3_log_jacobian_10_11_is_the_formal_derivative() {
    for w in rotation_vectors().into_iter().filter(|w| w.norm() > 1e-3 && w.norm() < 3.0) {
        let r = so3::exp(&w);
        let x: Vec<f64> = r.iter().copied().collect();
        assert_jacobian("10.11", &so3::jacob_dlogv_dv(&r), &formal_log, &x, 1e-5);
        // Chained with the left perturbation it is J_l⁻¹ (errata N5).
        let mut perturb = nalgebra::SMatrix::<f64, 9, 3>::zeros();
        for i in 0..3 {
            let col: Vec3 = r.column(i).into_owned();
            perturb.fixed_view_mut::<3, 3>(3 * i, 0).copy_from(&(-so3::hat(&col)));
        }
        assert!((so3::jacob_dlogv_dv(&r) * perturb - so3::left_jacobian_inverse(&w)).abs().max() < 1e-9);
    }
}

#[test]
fn matrix_calculus_section_7() {
    let ps = poses();
    let mut rng = Rng::new(404);
    for k in 0..ps.len() {
        let (a, b) = (ps[k], ps[(k + 1) % ps.len()]);
        let (va, vb) = (jac::vec12(&a), jac::vec12(&b));
        let p = rng.vec3(10.0);
        let dab_da = |x: &[f64]| s12(&jac::vec12(&jac::from_vec12(&Vec12::from_column_slice(x)).compose(&b)));
        assert_jacobian("7.11", &jac::jacob_dab_da(&a, &b), &dab_da, &s12(&va), TOL);
        let dab_db = |x: &[f64]| s12(&jac::vec12(&a.compose(&jac::from_vec12(&Vec12::from_column_slice(x)))));
        assert_jacobian("7.12", &jac::jacob_dab_db(&a, &b), &dab_db, &s12(&vb), TOL);
        let dap = |x: &[f64]| {
            vec_of(&jac::from_vec12(&Vec12::from_column_slice(x)).compose_point(&p, None, None, None, false))
        };
        assert_jacobian("7.14", &jac::jacob_dap_da(&p), &dap, &s12(&va), TOL);
        let dinv = |x: &[f64]| s12(&jac::vec12(&jac::from_vec12(&Vec12::from_column_slice(x)).inverse()));
        assert_jacobian("7.15", &jac::jacob_dinv_da(&a), &dinv, &s12(&va), TOL);
        let dpa = |x: &[f64]| {
            vec_of(&jac::from_vec12(&Vec12::from_column_slice(x)).inverse_compose_point(&p, None, None, None))
        };
        assert_jacobian("7.18", &jac::jacob_dpa_da(&a, &p), &dpa, &s12(&va), TOL);
        // 7.18 = 7.14 · 7.15.
        assert!((jac::jacob_dpa_da(&a, &p) - jac::jacob_dap_da(&p) * jac::jacob_dinv_da(&a)).abs().max() < 1e-12);
    }
}

#[test]
fn on_manifold_jacobians_section_10() {
    let ps = poses();
    let mut rng = Rng::new(405);
    let e = |x: &[f64]| se3::exp(&v6(x));
    let z = [0.0; 6];
    for k in 0..ps.len() {
        let (a, d) = (ps[k], ps[(k + 7) % ps.len()]);
        let p = rng.vec3(10.0);
        assert_jacobian("10.10", &jac::jacob_dexpe_de(), &|x: &[f64]| s12(&jac::vec12(&e(x))), &z, TOL);
        assert_jacobian("10.15", &jac::jacob_dexped_de(&d), &|x: &[f64]| s12(&jac::vec12(&e(x).compose(&d))), &z, TOL);
        assert_jacobian("10.19", &jac::jacob_ddexpe_de(&d), &|x: &[f64]| s12(&jac::vec12(&d.compose(&e(x)))), &z, TOL);
        assert_jacobian(
            "10.28",
            &jac::jacob_daexped_de(&a, &d),
            &|x: &[f64]| s12(&jac::vec12(&a.compose(&e(x)).compose(&d))),
            &z,
            TOL,
        );
        assert_jacobian(
            "10.23",
            &jac::jacob_dexpedp_de(&d, &p),
            &|x: &[f64]| vec_of(&e(x).compose(&d).compose_point(&p, None, None, None, false)),
            &z,
            TOL,
        );
        assert_jacobian(
            "10.25",
            &jac::jacob_dp_inv_expd_de(&d, &p),
            &|x: &[f64]| vec_of(&e(x).compose(&d).inverse_compose_point(&p, None, None, None)),
            &z,
            TOL,
        );
        assert_jacobian(
            "10.30",
            &jac::jacob_daexpedp_de(&a, &d, &p),
            &|x: &[f64]| vec_of(&a.compose(&e(x)).compose(&d).compose_point(&p, None, None, None, false)),
            &z,
            TOL,
        );
        assert_jacobian(
            "10.32",
            &jac::jacob_dp_inv_aexpd_de(&a, &d, &p),
            &|x: &[f64]| vec_of(&a.compose(&e(x)).compose(&d).inverse_compose_point(&p, None, None, None)),
            &z,
            TOL,
        );
        let p2 = ps[(k + 3) % ps.len()];
        let (j1, j2) = jac::jacob_ddinvp1invp2_de1e2(&d, &a, &p2);
        let f1 = |x: &[f64]| s6(&se3::pseudo_log(&d.compose(&a.compose(&e(x)).inverse()).compose(&p2)));
        let f2 = |x: &[f64]| s6(&se3::pseudo_log(&d.compose(&a.inverse()).compose(&p2.compose(&e(x)))));
        let m = d.compose(&a.inverse()).compose(&p2);
        if so3::log(&m.rot).norm() < 3.0 {
            assert_jacobian("dDinvP1invP2 J1", &j1, &f1, &z, 1e-5);
            assert_jacobian("dDinvP1invP2 J2", &j2, &f2, &z, 1e-5);
        }
    }
}
