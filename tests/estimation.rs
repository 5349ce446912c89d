//! `rigid::estimation`: Horn's registration and the DLT are exact on exact
//! matches; PnP and registration with noise recover the pose, and their
//! covariances match the spread of 300 noise draws; degenerate, short and
//! non-finite inputs are errors.

mod common;
use common::*;
use rigid::camera::{Pinhole, Vec2};
use rigid::estimation::{self, EstimationError};
use rigid::se3::{self, Mat6};
use rigid::solver::Options;
use rigid::{Pose3D, Vec3};

const CAMERA: Pinhole = Pinhole { fx: 520.0, fy: 510.0, cx: 320.0, cy: 240.0 };

/// A camera pose and `n` world points 2–10 m in front of it.
fn scene(rng: &mut Rng, n: usize) -> (Pose3D, Vec<Vec3>, Vec<Vec3>) {
    let x = rng.pose();
    let local: Vec<Vec3> =
        (0..n).map(|_| Vec3::new(rng.uniform(-2.0, 2.0), rng.uniform(-1.5, 1.5), rng.uniform(2.0, 10.0))).collect();
    let world = local.iter().map(|l| x.rot * l + x.t).collect();
    (x, local, world)
}

fn error(a: &Pose3D, b: &Pose3D) -> f64 {
    se3::log(&a.inverse_compose(b)).amax()
}

#[test]
fn closed_forms_are_exact_on_exact_matches() {
    let mut rng = Rng::new(2500);
    for _ in 0..200 {
        let (x, local, world) = scene(&mut rng, 20);
        assert!(error(&estimation::horn(&local, &world).unwrap(), &x) < 1e-11);
        let pixels: Vec<Vec2> = local.iter().map(|l| CAMERA.project(l).unwrap()).collect();
        assert!(error(&estimation::dlt(&pixels, &world, &CAMERA).unwrap(), &x) < 1e-7);
        let e = estimation::pnp(&pixels, &world, &CAMERA, 1.0, None, &Options::default()).unwrap();
        assert!(error(&e.pose, &x) < 1e-9);
    }
}

/// The covariance of ε = log(X̂·X⁻¹) over draws, against the estimate's.
fn check_covariance(draws: &[(Pose3D, Mat6)], truth: &Pose3D) {
    let mut sum = Mat6::zeros();
    for (x, _) in draws {
        let e = se3::log(&x.compose(&truth.inverse()));
        sum += e * e.transpose();
    }
    let mc = sum / draws.len() as f64;
    let cov = draws[0].1;
    for k in 0..6 {
        let ratio = mc[(k, k)] / cov[(k, k)];
        assert!((0.75..1.33).contains(&ratio), "variance {k}: Monte Carlo / estimate = {ratio}");
    }
}

#[test]
fn pnp_and_registration_covariances_match_the_noise() {
    let mut rng = Rng::new(2501);
    let (x, local, world) = scene(&mut rng, 100);
    let (mut pnp, mut reg) = (Vec::new(), Vec::new());
    for _ in 0..300 {
        let pixels: Vec<Vec2> =
            local.iter().map(|l| CAMERA.project(l).unwrap() + Vec2::new(rng.normal(), rng.normal()) * 0.5).collect();
        let e = estimation::pnp(&pixels, &world, &CAMERA, 0.5, None, &Options::default()).unwrap();
        assert!(error(&e.pose, &x) < 0.05);
        pnp.push((e.pose, e.covariance));
        let noisy: Vec<Vec3> =
            local.iter().map(|l| l + Vec3::new(rng.normal(), rng.normal(), rng.normal()) * 0.01).collect();
        let e = estimation::register(&noisy, &world, 0.01, &Options::default()).unwrap();
        reg.push((e.pose, e.covariance));
    }
    check_covariance(&pnp, &x);
    check_covariance(&reg, &x);
}

#[test]
fn bad_matches_are_errors() {
    let mut rng = Rng::new(2502);
    let (x, local, world) = scene(&mut rng, 10);
    let pixels: Vec<Vec2> = local.iter().map(|l| CAMERA.project(l).unwrap()).collect();
    let o = Options::default();
    assert_eq!(estimation::register(&local[..2], &world[..2], 1.0, &o), Err(EstimationError::TooFew));
    assert_eq!(estimation::register(&local, &world, 0.0, &o), Err(EstimationError::TooFew));
    assert_eq!(estimation::pnp(&pixels[..5], &world[..5], &CAMERA, 1.0, None, &o), Err(EstimationError::TooFew));
    // Collinear points leave the rotation about their line free.
    let line: Vec<Vec3> = (0..10).map(|k| Vec3::new(k as f64, 2.0 * k as f64, 1.0)).collect();
    let moved: Vec<Vec3> = line.iter().map(|p| x.rot * p + x.t).collect();
    assert_eq!(estimation::horn(&line, &moved), Err(EstimationError::Degenerate));
    // Coplanar points: the DLT is degenerate; from a start, PnP works.
    let plane_local: Vec<Vec3> = (0..30).map(|k| Vec3::new((k % 6) as f64 - 2.5, (k / 6) as f64 - 2.0, 6.0)).collect();
    let plane: Vec<Vec3> = plane_local.iter().map(|l| x.rot * l + x.t).collect();
    let uv: Vec<Vec2> = plane_local.iter().map(|l| CAMERA.project(l).unwrap()).collect();
    assert_eq!(estimation::dlt(&uv, &plane, &CAMERA), Err(EstimationError::Degenerate));
    let start = se3::exp(&rigid::se3::Vec6::new(0.05, -0.05, 0.1, 0.02, 0.01, -0.02)).compose(&x);
    let e = estimation::pnp(&uv, &plane, &CAMERA, 1.0, Some(&start), &o).unwrap();
    assert!(error(&e.pose, &x) < 1e-8);
    // A start facing away from the points.
    let away = x.compose(&Pose3D::from_xyz_ypr(0.0, 0.0, 0.0, 0.0, 0.0, std::f64::consts::PI));
    assert_eq!(estimation::pnp(&pixels, &world, &CAMERA, 1.0, Some(&away), &o), Err(EstimationError::BehindCamera));
    let mut nan = world.clone();
    nan[3].y = f64::NAN;
    assert_eq!(estimation::register(&local, &nan, 1.0, &o), Err(EstimationError::NonFinite));
    assert_eq!(estimation::pnp(&pixels, &nan, &CAMERA, 1.0, None, &o), Err(EstimationError::NonFinite));
}
