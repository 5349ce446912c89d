//! The factors of `rigid::factors` (tutorial §10): every Jacobian against
//! central finite differences of the residual under the increment it names
//! (left e^ε·x, right x·e^ε, R³ for points), on 1,000 fixed-seed random
//! configurations each, plus residuals near θ = π, exact measurements
//! (r = 0, where the Jacobians are ±Ad and ±I) and the gimbal lock.

mod common;
use common::*;
use rigid::factors::{self, Increment};
use rigid::se3::{self, Mat6, Vec6};
use rigid::{Pose3D, Vec3};
use std::f64::consts::PI;

const H: f64 = 1e-6;
const TOL: f64 = 2e-6;

fn bump(x: &Pose3D, eps: &Vec6, inc: Increment) -> Pose3D {
    match inc {
        Increment::Left => se3::exp(eps).compose(x),
        Increment::Right => x.compose(&se3::exp(eps)),
    }
}

fn unit(k: usize, h: f64) -> Vec6 {
    let mut e = Vec6::zeros();
    e[k] = h;
    e
}

/// Central differences of the 6-vector `f(ε)` at ε = 0.
fn numeric6(f: impl Fn(&Vec6) -> Vec6) -> Mat6 {
    let mut m = Mat6::zeros();
    for k in 0..6 {
        m.set_column(k, &((f(&unit(k, H)) - f(&unit(k, -H))) / (2.0 * H)));
    }
    m
}

fn worst(a: &Mat6, b: &Mat6) -> f64 {
    (a - b).abs().max()
}

/// Configurations: random poses and measurements near the truth (residual
/// angles up to ~0.5 rad), far from it (up to π − 1e-3), and the edges.
fn configurations() -> Vec<(Pose3D, Pose3D, Pose3D)> {
    let mut rng = Rng::new(1600);
    let mut v = Vec::new();
    for k in 0..1000 {
        let (xi, xj) = (rng.pose(), rng.pose());
        let truth = xj.inverse_compose(&xi);
        let spread = if k % 2 == 0 { 0.3 } else { 1.0 };
        let noise = Vec6::new(
            rng.normal(),
            rng.normal(),
            rng.normal(),
            rng.normal() * spread,
            rng.normal() * spread,
            rng.normal() * spread,
        );
        v.push((xi, xj, truth.compose(&se3::exp(&noise))));
    }
    for a in edge_ypr() {
        let xi = Pose3D::from_xyz_ypr(1.0, -2.0, 0.5, a[0], a[1], a[2]);
        let xj = Pose3D::from_xyz_ypr(-0.3, 0.7, 2.0, a[2], -a[1], a[0]);
        let truth = xj.inverse_compose(&xi);
        v.push((xi, xj, truth));
        // A residual rotation of π − 1e-3 about a fixed axis.
        let w = Vec3::new(0.3, -0.8, 0.52).normalize() * (PI - 1e-3);
        v.push((xi, xj, truth.compose(&se3::exp(&Vec6::new(0.1, 0.2, -0.3, w.x, w.y, w.z)))));
    }
    v
}

#[test]
fn between_jacobians_are_the_derivatives_of_the_residual() {
    for inc in [Increment::Left, Increment::Right] {
        let mut worst_i = 0.0f64;
        let mut worst_j = 0.0f64;
        for (xi, xj, z) in configurations() {
            let (r, ji, jj) = factors::between(&xi, &xj, &z, inc);
            assert!((r - se3::log(&z.inverse().compose(&xj.inverse_compose(&xi)))).abs().max() < 1e-12);
            let ni = numeric6(|e| factors::between(&bump(&xi, e, inc), &xj, &z, inc).0);
            let nj = numeric6(|e| factors::between(&xi, &bump(&xj, e, inc), &z, inc).0);
            let scale = 1.0 + ji.abs().max().max(jj.abs().max());
            worst_i = worst_i.max(worst(&ni, &ji) / scale);
            worst_j = worst_j.max(worst(&nj, &jj) / scale);
        }
        assert!(worst_i < TOL && worst_j < TOL, "{inc:?}: {worst_i:e} {worst_j:e}");
    }
}

#[test]
fn between_at_an_exact_measurement() {
    // r = 0: J_l⁻¹(0) = I, so the Jacobians are ∓Ad(Xⱼ⁻¹) (left) and
    // −Ad(Xⱼ⁻¹·Xᵢ) and I (right).
    let mut rng = Rng::new(1601);
    for _ in 0..100 {
        let (xi, xj) = (rng.pose(), rng.pose());
        let z = xj.inverse_compose(&xi);
        let (r, ji, jj) = factors::between(&xi, &xj, &z, Increment::Left);
        assert!(r.abs().max() < 1e-12);
        let ad = se3::adjoint(&xj.inverse());
        assert!(worst(&jj, &ad) < 1e-9 && worst(&ji, &-ad) < 1e-9);
        let (_, ji, jj) = factors::between(&xi, &xj, &z, Increment::Right);
        assert!(worst(&jj, &Mat6::identity()) < 1e-9);
        assert!(worst(&ji, &-se3::adjoint(&z.inverse())) < 1e-9);
    }
}

#[test]
fn prior_jacobian_is_the_derivative_of_the_residual() {
    // Measurements of x whose residual angle spans (0, π − 1e-3): those of
    // the between configurations are of another pose, at any angle.
    let mut rng = Rng::new(1603);
    let w = Vec3::new(0.3, -0.8, 0.52).normalize() * (PI - 1e-3);
    let cases: Vec<(Pose3D, Pose3D)> = configurations()
        .into_iter()
        .enumerate()
        .map(|(k, (x, _, _))| {
            let a = rng.vec3(1.0).normalize() * rng.uniform(0.0, PI - 1e-3);
            let d = if k % 7 == 0 { w } else { a };
            (x, x.compose(&se3::exp(&Vec6::new(rng.normal(), rng.normal(), rng.normal(), d.x, d.y, d.z))))
        })
        .collect();
    for inc in [Increment::Left, Increment::Right] {
        for (x, z) in &cases {
            let (x, z) = (*x, *z);
            let (_, j) = factors::prior(&x, &z, inc);
            let n = numeric6(|e| factors::prior(&bump(&x, e, inc), &z, inc).0);
            assert!(worst(&n, &j) < TOL * (1.0 + j.abs().max()), "{inc:?}");
        }
    }
}

#[test]
fn point_observation_jacobians_are_the_derivatives_of_the_residual() {
    let mut rng = Rng::new(1602);
    for inc in [Increment::Left, Increment::Right] {
        for (x, _, _) in configurations() {
            let p = rng.vec3(10.0);
            let z = rng.vec3(5.0);
            let (r, jx, jp) = factors::point_observation(&x, &p, &z, inc);
            assert!((r - (x.inverse_compose_point(&p, None, None, None) - z)).abs().max() < 1e-12);
            for k in 0..6 {
                let f = |h: f64| factors::point_observation(&bump(&x, &unit(k, h), inc), &p, &z, inc).0;
                let col = (f(H) - f(-H)) / (2.0 * H);
                assert!((col - jx.column(k)).abs().max() < TOL * (1.0 + p.norm()), "{inc:?} {k}");
            }
            for k in 0..3 {
                let mut d = Vec3::zeros();
                d[k] = H;
                let col = (factors::point_observation(&x, &(p + d), &z, inc).0
                    - factors::point_observation(&x, &(p - d), &z, inc).0)
                    / (2.0 * H);
                assert!((col - jp.column(k)).abs().max() < TOL);
            }
        }
    }
}

#[test]
fn projection_jacobians_are_the_derivatives_of_the_residual() {
    use rigid::camera::{Pinhole, Vec2};
    let mut rng = Rng::new(1604);
    let camera = Pinhole { fx: 520.0, fy: 510.0, cx: 320.0, cy: 240.0 };
    let mut tested = 0;
    for inc in [Increment::Left, Increment::Right] {
        for (x, _, _) in configurations() {
            // A point 1..10 m in front of the camera, off its axis.
            let l = Vec3::new(rng.uniform(-2.0, 2.0), rng.uniform(-2.0, 2.0), rng.uniform(1.0, 10.0));
            let p = x.rot * l + x.t;
            let z = Vec2::new(rng.uniform(0.0, 640.0), rng.uniform(0.0, 480.0));
            let (r, jx, jp) = factors::projection(&x, &p, &camera, &z, inc).unwrap();
            let h = camera.project(&l).unwrap() - z;
            assert!((r - h).abs().max() < 1e-9 * (1.0 + h.abs().max()));
            let scale = 1.0 + jx.abs().max().max(jp.abs().max());
            for k in 0..6 {
                let f = |s: f64| factors::projection(&bump(&x, &unit(k, s), inc), &p, &camera, &z, inc).unwrap().0;
                let col = (f(H) - f(-H)) / (2.0 * H);
                assert!((col - jx.column(k)).abs().max() < TOL * scale, "{inc:?} pose {k}");
            }
            for k in 0..3 {
                let mut d = Vec3::zeros();
                d[k] = H;
                let f = |q: Vec3| factors::projection(&x, &q, &camera, &z, inc).unwrap().0;
                let col = (f(p + d) - f(p - d)) / (2.0 * H);
                assert!((col - jp.column(k)).abs().max() < TOL * scale, "{inc:?} point {k}");
            }
            tested += 1;
        }
    }
    assert!(tested > 2000);
    // Behind the camera: no residual.
    let x = Pose3D::identity();
    assert!(factors::projection(&x, &Vec3::new(0.0, 0.0, -1.0), &camera, &Vec2::zeros(), Increment::Left).is_none());
}
