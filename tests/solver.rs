//! `rigid::solver::Problem` beyond pose graphs (tests/pose_graph.rs): poses
//! and points with point and pinhole factors reach the optimum the noise
//! predicts; the left and right increments (eqs. 10.6, 10.7) and the dense
//! and sparse paths find the same optimum; every rejected input is its
//! error and leaves the problem as it was.

mod common;
use common::*;
use rigid::camera::{Pinhole, Vec2};
use rigid::factors::Increment;
use rigid::se3::{self, Mat6, Vec6};
use rigid::solver::{Mat2, Method, Options, Problem, ProblemError, Robust, Stop, Variable};
use rigid::{Mat3, Pose3D, Vec3};

fn pose_of(p: &Problem, k: usize) -> Pose3D {
    match p.variable(k) {
        Some(Variable::Pose(x)) => *x,
        _ => panic!("not a pose"),
    }
}

/// Poses (the first fixed) seeing points, by 3D observations (σ = 0.02)
/// and pinhole pixels (σ = 0.5 px); the points start 0.3 m off, the free
/// poses 0.1 m and a few degrees off.
fn scene(n_poses: usize, n_points: usize, seed: u64) -> (Problem, Vec<Pose3D>, usize) {
    let mut rng = Rng::new(seed);
    let camera = Pinhole { fx: 500.0, fy: 500.0, cx: 320.0, cy: 240.0 };
    let truth: Vec<Pose3D> = (0..n_poses)
        .map(|k| Pose3D::from_xyz_ypr(0.5 * k as f64, 0.1 * k as f64, 0.0, 0.05 * k as f64, 0.0, 0.0))
        .collect();
    let mut p = Problem::new();
    for (k, x) in truth.iter().enumerate() {
        let start = if k == 0 { *x } else { se3::exp(&(Vec6::new(0.1, -0.1, 0.05, 0.03, -0.02, 0.04))).compose(x) };
        p.add_pose(&start, k == 0).unwrap();
    }
    let mut residuals = 0;
    for _ in 0..n_points {
        let w = Vec3::new(rng.uniform(-3.0, 5.0), rng.uniform(-2.0, 2.0), rng.uniform(4.0, 9.0));
        let id = p.add_point(&(w + Vec3::new(0.3, -0.3, 0.3)), false).unwrap();
        for (k, x) in truth.iter().enumerate() {
            let l = x.inverse_compose_point(&w, None, None, None);
            let z = l + Vec3::new(rng.normal(), rng.normal(), rng.normal()) * 0.02;
            p.add_point_observation(k, id, &z, &(Mat3::identity() * 2500.0)).unwrap();
            let uv = camera.project(&l).unwrap() + Vec2::new(rng.normal(), rng.normal()) * 0.5;
            p.add_projection(k, id, &camera, &uv, &(Mat2::identity() * 4.0)).unwrap();
            residuals += 5;
        }
    }
    let unknowns = 6 * (n_poses - 1) + 3 * n_points;
    (p, truth, residuals - unknowns)
}

#[test]
fn points_and_pixels_reach_the_noise_floor() {
    for (poses, points) in [(3, 8), (6, 60)] {
        // 3 poses, 8 points: 36 unknowns; 6 and 60: 210.
        let (mut p, truth, dof) = scene(poses, points, 2100 + poses as u64);
        let s = p.optimize(&Options::default()).unwrap();
        let chi2 = 2.0 * s.final_cost;
        assert!((chi2 - dof as f64).abs() < 4.0 * (2.0 * dof as f64).sqrt(), "{poses}: χ² {chi2} dof {dof}");
        assert!(matches!(s.stop, Stop::Cost | Stop::Gradient | Stop::Step), "{:?}", s.stop);
        assert!(s.factor_entries >= s.unknowns);
        for (k, x) in truth.iter().enumerate() {
            assert!(se3::log(&x.inverse_compose(&pose_of(&p, k))).amax() < 0.02);
        }
    }
}

#[test]
fn left_and_right_increments_find_the_same_optimum() {
    let (a, _, _) = scene(5, 40, 2200);
    let mut b = a.clone();
    let mut a = a;
    // Tight enough that the two stopping points agree to 1e-9.
    let tight = Options { cost_tolerance: 1e-12, ..Options::default() };
    let sa = a.optimize(&tight).unwrap();
    let sb = b.optimize(&Options { increment: Increment::Left, ..tight }).unwrap();
    assert!((sa.final_cost - sb.final_cost).abs() <= 1e-9 * sa.final_cost);
    for k in 0..5 {
        assert!(se3::log(&pose_of(&a, k).inverse_compose(&pose_of(&b, k))).amax() < 1e-7);
    }
    // Gauss–Newton and Levenberg–Marquardt from the same start, and with a kernel.
    for method in [Method::GaussNewton, Method::LevenbergMarquardt] {
        let (mut c, _, _) = scene(5, 40, 2200);
        let sc = c.optimize(&Options { method, ..tight }).unwrap();
        assert!((sa.final_cost - sc.final_cost).abs() <= 1e-9 * sa.final_cost, "{method:?}");
        assert!(sc.stop.converged(), "{method:?}: {:?}", sc.stop);
    }
    let (mut d, _, _) = scene(5, 40, 2200);
    let sd = d.optimize(&Options { robust: Robust::Huber(3.0), ..Options::default() }).unwrap();
    assert!(sd.final_cost <= sa.final_cost);
}

#[test]
fn rejected_inputs_leave_the_problem_unchanged() {
    let (mut p, _, _) = scene(3, 4, 2300);
    let before = p.clone();
    let x = Pose3D::identity();
    let info = Mat6::identity();
    let n = p.variable_count();
    assert_eq!(p.add_between(0, n, &x, &info), Err(ProblemError::UnknownVariable(n)));
    assert_eq!(p.add_between(0, 0, &x, &info), Err(ProblemError::SameVariable(0)));
    assert_eq!(p.add_between(0, 3, &x, &info), Err(ProblemError::WrongKind(3)));
    assert_eq!(p.add_point_observation(3, 4, &Vec3::zeros(), &Mat3::identity()), Err(ProblemError::WrongKind(3)));
    let mut nan = info;
    nan[(2, 2)] = f64::NAN;
    assert_eq!(p.add_prior(0, &x, &nan), Err(ProblemError::NonFinite));
    let mut neg = info;
    neg[(4, 4)] = -1.0;
    assert_eq!(p.add_prior(0, &x, &neg), Err(ProblemError::NotPositiveSemiDefinite));
    let mut asym = info;
    asym[(0, 1)] = 0.5;
    assert_eq!(p.add_prior(0, &x, &asym), Err(ProblemError::NotPositiveSemiDefinite));
    assert_eq!(p.add_point(&Vec3::new(0.0, f64::INFINITY, 0.0), false), Err(ProblemError::NonFinite));
    assert_eq!(p.set_variable(0, &Variable::Point(Vec3::zeros())), Err(ProblemError::WrongKind(0)));
    assert_eq!(p.set_fixed(n, true), Err(ProblemError::UnknownVariable(n)));
    for bad in [
        Options { gradient_tolerance: -1.0, ..Options::default() },
        Options { step_tolerance: f64::NAN, ..Options::default() },
        Options { initial_damping: 0.0, ..Options::default() },
        Options { initial_radius: 0.0, ..Options::default() },
        Options { robust: Robust::Cauchy(-1.0), ..Options::default() },
        Options { robust: Robust::Huber(f64::INFINITY), ..Options::default() },
    ] {
        assert_eq!(p.optimize(&bad), Err(ProblemError::InvalidOption));
    }
    assert_eq!(p, before);
    // A point behind a camera at the start.
    let id = p.add_point(&Vec3::new(0.0, 0.0, -5.0), true).unwrap();
    let camera = Pinhole { fx: 500.0, fy: 500.0, cx: 320.0, cy: 240.0 };
    p.add_projection(0, id, &camera, &Vec2::new(320.0, 240.0), &Mat2::identity()).unwrap();
    let frozen = p.clone();
    assert!(matches!(p.optimize(&Options::default()), Err(ProblemError::BehindCamera(_))));
    assert_eq!(p, frozen);
}

#[test]
fn a_trial_step_behind_a_camera_is_rejected_not_fatal() {
    // A camera 1 m in front of its points, started 0.9 m forward: an
    // undamped step may cross the points; LM rejects such steps and goes on.
    let camera = Pinhole { fx: 500.0, fy: 500.0, cx: 320.0, cy: 240.0 };
    let mut rng = Rng::new(2400);
    let mut p = Problem::new();
    let truth = Pose3D::identity();
    let cam = p.add_pose(&Pose3D::from_xyz_ypr(0.05, 0.0, 0.9, 0.0, 0.0, 0.0), false).unwrap();
    for _ in 0..20 {
        let w = Vec3::new(rng.uniform(-0.5, 0.5), rng.uniform(-0.5, 0.5), rng.uniform(1.0, 1.5));
        let id = p.add_point(&w, true).unwrap();
        let uv = camera.project(&truth.inverse_compose_point(&w, None, None, None)).unwrap();
        p.add_projection(cam, id, &camera, &uv, &Mat2::identity()).unwrap();
    }
    let s = p.optimize(&Options::default()).unwrap();
    assert!(s.final_cost < 1e-12, "{:?}", s);
    assert!(se3::log(&pose_of(&p, cam)).amax() < 1e-6);
}

/// Every variable of `p` as one vector: poses by their 12 entries, points
/// by 3.
fn flat(p: &Problem) -> Vec<f64> {
    (0..p.variable_count())
        .flat_map(|k| match p.variable(k) {
            Some(Variable::Pose(x)) => x.rot.iter().chain(x.t.iter()).copied().collect::<Vec<_>>(),
            Some(Variable::Point(v)) => v.iter().copied().collect(),
            _ => Vec::new(),
        })
        .collect()
}

#[test]
fn the_schur_complement_takes_the_full_systems_steps() {
    use rigid::solver::Elimination;
    for (poses, points) in [(3, 8), (6, 60)] {
        let (mut full, _, _) = scene(poses, points, 4100 + poses as u64);
        // A fixed point (not eliminated) and a point only one pose sees.
        let fixed = full.add_point(&Vec3::new(0.5, 0.2, 6.0), true).unwrap();
        full.add_point_observation(1, fixed, &Vec3::new(0.1, 0.2, 6.1), &(Mat3::identity() * 100.0)).unwrap();
        let lone = full.add_point(&Vec3::new(-0.5, 0.4, 5.0), false).unwrap();
        full.add_point_observation(1, lone, &Vec3::new(-0.4, 0.3, 5.2), &(Mat3::identity() * 100.0)).unwrap();
        for method in [Method::Dogleg, Method::LevenbergMarquardt, Method::GaussNewton] {
            for iterations in [1, 2, 100] {
                let run = |elimination| {
                    let mut p = full.clone();
                    let o = Options { method, elimination, max_iterations: iterations, ..Default::default() };
                    let s = p.optimize(&o).unwrap();
                    (p, s)
                };
                let (a, sa) = run(Elimination::None);
                let (b, sb) = run(Elimination::Points);
                let (fa, fb) = (flat(&a), flat(&b));
                let scale = fa.iter().fold(1.0f64, |m, v| m.max(v.abs()));
                let diff = fa.iter().zip(&fb).fold(0.0f64, |m, (x, y)| m.max((x - y).abs()));
                // The first two steps are the same to rounding. Later, the
                // chord step after a full Gauss–Newton step reuses the last
                // factor: the full path's old H, the Schur path's old S and C
                // with the new E (a different approximation of the new H), so
                // the two stop within the cost tolerance (2e-7) of the minimum
                // by slightly different routes.
                let (tol, cost_tol) = if iterations <= 2 { (1e-12, 1e-12) } else { (1e-4, 1e-6) };
                if iterations <= 2 {
                    assert_eq!(sa.iterations.len(), sb.iterations.len(), "{poses} {points} {method:?} {iterations}");
                }
                assert!(diff <= tol * scale, "{poses} {points} {method:?} {iterations}: {diff:e}");
                assert!((sa.final_cost - sb.final_cost).abs() <= cost_tol * sa.final_cost);
                // The Schur path's factor holds the reduced system and C⁻¹.
                assert!(sb.factor_entries > 0);
            }
        }
        // Marginals of a pose and of points, from both paths.
        let ids = [1, poses, lone];
        let o = |elimination| Options { elimination, ..Default::default() };
        let ma = full.marginal_covariances(&o(Elimination::None), &ids).unwrap();
        let mb = full.marginal_covariances(&o(Elimination::Points), &ids).unwrap();
        for (x, y) in ma.iter().zip(&mb) {
            let (x, y) = (x.as_ref().unwrap(), y.as_ref().unwrap());
            assert!((x - y).amax() <= 1e-10 * x.amax(), "{poses} {points}: {:e}", (x - y).amax());
        }
    }
}
