//! Bundle adjustment on BAL files (`rigid::solver::bal`): the reader's
//! errors and round trip, the cost against an evaluator of the format's
//! own definition, the Schur path against the full normal equations, and
//! convergence to the noise floor on generated scenes.

mod common;
use common::*;
use rigid::camera::Vec2;
use rigid::solver::bal::{self, BalErrorKind, BalProblem, Camera, Observation};
use rigid::solver::{Elimination, Method, Options, ReducedSolver, Stop};
use rigid::{Mat3, Vec3, so3};

/// The format's definition of a projection: P = R(ω)·X + t, p = −P/P_z,
/// u = f·(1 + k1‖p‖² + k2‖p‖⁴)·p; with P_z (negative in front).
fn bal_project(c: &Camera, x: &Vec3) -> (Vec2, f64) {
    let p = so3::exp(&c.rotation) * x + c.translation;
    let q = Vec2::new(-p.x / p.z, -p.y / p.z);
    let s = q.norm_squared();
    let [f, k1, k2] = c.intrinsics;
    (q * (f * (1.0 + k1 * s + k2 * s * s)), p.z)
}

/// ½Σ‖u − z‖² by the format's definition.
fn bal_cost(b: &BalProblem) -> f64 {
    b.observations
        .iter()
        .map(|o| 0.5 * (bal_project(&b.cameras[o.camera], &b.points[o.point]).0 - o.pixel).norm_squared())
        .sum()
}

/// Cameras on a circle around a box of points, looking at its centre
/// (down their −z); each point seen by every camera it is in front of and
/// within 500 px of the centre for, the pixels with noise of σ = `sigma`;
/// the truth, and the start: cameras 0.05 rad and 0.1 off, points 0.1 off,
/// f 2 % off.
fn scene(cameras: usize, points: usize, sigma: f64, seed: u64) -> (BalProblem, BalProblem) {
    let mut rng = Rng::new(seed);
    let mut truth = BalProblem::default();
    for k in 0..cameras {
        let a = 2.0 * std::f64::consts::PI * k as f64 / cameras as f64;
        let centre = Vec3::new(10.0 * a.cos(), 10.0 * a.sin(), rng.uniform(-1.0, 1.0));
        let z = centre.normalize();
        let x = Vec3::z().cross(&z).normalize();
        let y = z.cross(&x);
        let r = Mat3::from_rows(&[x.transpose(), y.transpose(), z.transpose()]);
        let f = rng.uniform(400.0, 600.0);
        truth.cameras.push(Camera {
            rotation: so3::log(&r),
            translation: -(r * centre),
            intrinsics: [f, rng.uniform(-0.1, 0.1), rng.uniform(-0.01, 0.01)],
        });
    }
    while truth.points.len() < points {
        let x = Vec3::new(rng.uniform(-3.0, 3.0), rng.uniform(-3.0, 3.0), rng.uniform(-2.0, 2.0));
        let seen: Vec<(usize, Vec2)> = truth
            .cameras
            .iter()
            .enumerate()
            .filter_map(|(k, c)| {
                let (u, z) = bal_project(c, &x);
                (z < 0.0 && u.norm() < 500.0).then_some((k, u))
            })
            .collect();
        if seen.len() < 2 {
            continue;
        }
        let j = truth.points.len();
        truth.points.push(x);
        for (k, u) in seen {
            let noise = Vec2::new(rng.normal(), rng.normal()) * sigma;
            truth.observations.push(Observation { camera: k, point: j, pixel: u + noise });
        }
    }
    let mut start = truth.clone();
    for (k, c) in start.cameras.iter_mut().enumerate().skip(1) {
        c.rotation += rng.vec3(0.05 / 3f64.sqrt());
        c.translation += rng.vec3(0.1);
        c.intrinsics[0] *= 1.0 + 0.02 * if k % 2 == 0 { 1.0 } else { -1.0 };
    }
    for x in &mut start.points {
        *x += rng.vec3(0.1);
    }
    (truth, start)
}

#[test]
fn the_cost_is_the_formats_and_the_round_trip_exact() {
    let (_, start) = scene(6, 80, 1.0, 2700);
    let mut text = String::new();
    bal::write_bal(&start, &mut text).unwrap();
    let back = bal::read_bal(&text).unwrap();
    assert_eq!(back, start);
    for shared in [false, true] {
        let (p, vars) = bal::problem(&start, shared).unwrap();
        let cost = p.cost(rigid::solver::Robust::None).unwrap();
        let mut expected = start.clone();
        if shared {
            let k = expected.cameras[0].intrinsics;
            expected.cameras.iter_mut().for_each(|c| c.intrinsics = k);
        }
        let reference = bal_cost(&expected);
        assert!((cost - reference).abs() <= 1e-10 * reference, "{cost} {reference}");
        // The problem's values written back are the file's.
        let mut b = expected.clone();
        bal::update(&mut b, &p, &vars);
        for (c, e) in b.cameras.iter().zip(&expected.cameras) {
            assert!((c.translation - e.translation).amax() < 1e-12 * (1.0 + e.translation.amax()));
            assert!((so3::exp(&c.rotation) - so3::exp(&e.rotation)).amax() < 1e-14);
        }
    }
}

#[test]
fn bundle_adjustment_reaches_the_noise_floor() {
    for (cameras, points, seed) in [(5, 60, 2701), (12, 300, 2702)] {
        let (truth, start) = scene(cameras, points, 1.0, seed);
        let (mut p, vars) = bal::problem(&start, false).unwrap();
        let o = Options { method: Method::LevenbergMarquardt, ..Default::default() };
        let s = p.optimize(&o).unwrap();
        assert!(matches!(s.stop, Stop::Cost | Stop::Gradient | Stop::Step), "{:?}", s.stop);
        // 2 residuals per observation; 9 per camera and 3 per point, less
        // the 7 of the similarity (one pose fixed, the scale free).
        let dof = 2 * start.observations.len() - (9 * cameras + 3 * start.points.len() - 7);
        let chi2 = 2.0 * s.final_cost;
        assert!((chi2 - dof as f64).abs() < 4.0 * (2.0 * dof as f64).sqrt(), "χ² {chi2} dof {dof}");
        let mut b = start.clone();
        bal::update(&mut b, &p, &vars);
        assert!((bal_cost(&b) - s.final_cost).abs() <= 1e-9 * s.final_cost);
        // At most the truth's cost (the truth is one point of the
        // objective; the optimum is below it).
        assert!(s.final_cost <= bal_cost(&truth));
    }
}

/// The dogleg where H is singular along the scale (one camera fixed) and
/// on a point that one camera sees (its block singular too): on both
/// paths it damps what it must (a damped reduced system on the Schur
/// path, the whole diagonal once a point's block fails) and stops at the
/// same minimum.
#[test]
fn the_dogleg_damps_the_free_scale_and_an_unseen_depth() {
    let (_, mut start) = scene(8, 120, 1.0, 2704);
    start.points.push(Vec3::new(0.5, -0.5, 0.3));
    let pixel = bal_project(&start.cameras[3], start.points.last().unwrap()).0;
    start.observations.push(Observation { camera: 3, point: start.points.len() - 1, pixel });
    for lone in [false, true] {
        let mut b = start.clone();
        if !lone {
            b.points.pop();
            b.observations.pop();
        }
        let costs: Vec<f64> = [Elimination::None, Elimination::Points]
            .into_iter()
            .map(|elimination| {
                let (mut p, _) = bal::problem(&b, false).unwrap();
                let s = p.optimize(&Options { elimination, ..Default::default() }).unwrap();
                assert!(s.stop.converged() && s.rank_deficient, "{lone} {elimination:?} {s:?}");
                s.final_cost
            })
            .collect();
        assert!((costs[0] - costs[1]).abs() <= 1e-6 * costs[0], "{lone} {costs:?}");
    }
}

/// Two and three threads (factors and points split between them) take
/// the steps one thread takes, to rounding (camera 1 fixed too: along a
/// free scale, rounding is all that decides); 0 and 65 threads are
/// refused.
#[test]
fn threads_take_the_same_steps() {
    let (_, start) = scene(12, 800, 1.0, 2705);
    assert!(start.observations.len() >= 3 * 2048, "{}", start.observations.len());
    for elimination in [Elimination::Points, Elimination::None] {
        let run = |threads| {
            let (mut p, vars) = bal::problem(&start, false).unwrap();
            p.set_fixed(vars.pose(1), true).unwrap();
            let o = Options { elimination, threads, max_iterations: 3, ..Default::default() };
            let s = p.optimize(&o).unwrap();
            let mut b = start.clone();
            bal::update(&mut b, &p, &vars);
            (s.final_cost, b)
        };
        let (cost, one) = run(1);
        for threads in [2, 3] {
            let (c, b) = run(threads);
            assert!((c - cost).abs() <= 1e-9 * cost, "{threads} {c} {cost}");
            for (x, y) in one.points.iter().zip(&b.points) {
                assert!((x - y).amax() <= 1e-8 * (1.0 + x.amax()), "{threads} {elimination:?}");
            }
        }
    }
    let (mut p, _) = bal::problem(&start, false).unwrap();
    for threads in [0, 65] {
        let o = Options { threads, ..Default::default() };
        assert!(matches!(p.optimize(&o), Err(rigid::solver::ProblemError::InvalidOption)));
    }
}

/// The reduced system by conjugate gradients (with LM, whose damping
/// conditions it) reaches the noise floor and the direct path's minimum.
#[test]
fn conjugate_gradients_reach_the_minimum() {
    let (_, start) = scene(8, 200, 1.0, 2706);
    let costs: Vec<f64> = [ReducedSolver::Cholesky, ReducedSolver::ConjugateGradients]
        .into_iter()
        .map(|reduced_solver| {
            let (mut p, _) = bal::problem(&start, false).unwrap();
            let o = Options {
                method: Method::LevenbergMarquardt,
                elimination: Elimination::Points,
                reduced_solver,
                cost_tolerance: 1e-12,
                ..Default::default()
            };
            let s = p.optimize(&o).unwrap();
            assert!(s.stop.converged(), "{reduced_solver:?} {s:?}");
            s.final_cost
        })
        .collect();
    let dof = 2 * start.observations.len() - (9 * 8 + 3 * start.points.len() - 7);
    assert!((2.0 * costs[1] - dof as f64).abs() < 4.0 * (2.0 * dof as f64).sqrt(), "{costs:?} {dof}");
    assert!((costs[0] - costs[1]).abs() <= 1e-8 * costs[0], "{costs:?}");
}

/// Relative bundle adjustment (Sibley et al.): each point held in the
/// frame of an anchor camera, seen through `add_anchored_projection`, is
/// the absolute problem reparametrized, so both reach one minimum (cameras
/// 0 and 1 fixed: no gauge), by the full system and by the Schur path.
#[test]
fn relative_bundle_adjustment_reaches_the_absolute_minimum() {
    use rigid::Pose3D;
    use rigid::camera::Pinhole;
    use rigid::solver::{Mat2, Problem};
    let mut rng = Rng::new(2707);
    let camera = Pinhole { fx: 500.0, fy: 500.0, cx: 0.0, cy: 0.0 };
    let cams: Vec<Pose3D> = (0..6)
        .map(|k| {
            let a = 2.0 * std::f64::consts::PI * k as f64 / 6.0;
            let c = Vec3::new(10.0 * a.cos(), 10.0 * a.sin(), rng.uniform(-1.0, 1.0));
            let z = (-c).normalize();
            let x = Vec3::z().cross(&z).normalize();
            Pose3D::from_rotation_translation(Mat3::from_columns(&[x, z.cross(&x), z]), c)
        })
        .collect();
    let points: Vec<Vec3> = (0..60).map(|_| rng.vec3(2.0)).collect();
    let pixels: Vec<Vec<Vec2>> = points
        .iter()
        .map(|p| {
            cams.iter()
                .map(|c| {
                    let l = c.inverse_compose_point(p, None, None, None);
                    camera.project(&l).unwrap() + Vec2::new(rng.normal(), rng.normal())
                })
                .collect()
        })
        .collect();
    let jitter =
        |p: &Pose3D, rng: &mut Rng| p.compose(&rigid::se3::exp(&rigid::se3::Vec6::from_fn(|_, _| 0.01 * rng.normal())));
    let start: Vec<Pose3D> =
        cams.iter().enumerate().map(|(k, c)| if k < 2 { *c } else { jitter(c, &mut rng) }).collect();
    let moved: Vec<Vec3> = points.iter().map(|p| p + rng.vec3(0.05)).collect();
    let info = Mat2::identity();
    let mut costs = Vec::new();
    for relative in [false, true] {
        for elimination in [Elimination::None, Elimination::Points] {
            let mut pb = Problem::new();
            let poses: Vec<usize> = start.iter().enumerate().map(|(k, c)| pb.add_pose(c, k < 2).unwrap()).collect();
            for (j, p) in moved.iter().enumerate() {
                let anchor = j % 6;
                let q = if relative { start[anchor].inverse_compose_point(p, None, None, None) } else { *p };
                let v = pb.add_point(&q, false).unwrap();
                for (k, uv) in pixels[j].iter().enumerate() {
                    if relative {
                        pb.add_anchored_projection(poses[anchor], poses[k], v, &camera, uv, &info).unwrap();
                    } else {
                        pb.add_projection(poses[k], v, &camera, uv, &info).unwrap();
                    }
                }
            }
            let o = Options { elimination, cost_tolerance: 1e-14, ..Default::default() };
            let s = pb.optimize(&o).unwrap();
            assert!(s.stop.converged(), "{relative} {elimination:?} {s:?}");
            costs.push(s.final_cost);
        }
    }
    let dof = 2 * 60 * 6 - (6 * 4 + 3 * 60);
    assert!((2.0 * costs[0] - dof as f64).abs() < 4.0 * (2.0 * dof as f64).sqrt(), "{costs:?}");
    for c in &costs[1..] {
        assert!((c - costs[0]).abs() <= 1e-9 * costs[0], "{costs:?}");
    }
    // The anchor named as a point, or a point as the anchor, is refused.
    let mut pb = Problem::new();
    let (a, b, q) = (
        pb.add_pose(&cams[0], true).unwrap(),
        pb.add_pose(&cams[1], false).unwrap(),
        pb.add_point(&points[0], false).unwrap(),
    );
    let uv = pixels[0][1];
    assert!(pb.add_anchored_projection(q, b, q, &camera, &uv, &info).is_err());
    assert!(pb.add_anchored_projection(a, b, a, &camera, &uv, &info).is_err());
    assert!(pb.add_anchored_projection(9, b, q, &camera, &uv, &info).is_err());
    assert!(pb.add_anchored_projection(b, b, q, &camera, &uv, &info).is_ok());
}

/// With one camera fixed, H is singular along the scale, and the two paths
/// may resolve it differently where nothing damps it (the dogleg's
/// Gauss–Newton step): there camera 1 is fixed too.
#[test]
fn the_schur_path_takes_the_full_systems_steps() {
    let (_, start) = scene(4, 30, 1.0, 2703);
    for shared in [false, true] {
        for method in [Method::LevenbergMarquardt, Method::Dogleg] {
            for iterations in [1, 3] {
                let run = |elimination| {
                    let (mut p, vars) = bal::problem(&start, shared).unwrap();
                    if method == Method::Dogleg {
                        p.set_fixed(vars.pose(1), true).unwrap();
                    }
                    let o = Options { method, elimination, max_iterations: iterations, ..Default::default() };
                    p.optimize(&o).unwrap();
                    let mut b = start.clone();
                    bal::update(&mut b, &p, &vars);
                    b
                };
                let (a, b) = (run(Elimination::None), run(Elimination::Points));
                for (x, y) in a.points.iter().zip(&b.points) {
                    assert!((x - y).amax() <= 1e-11 * x.amax(), "{shared} {method:?} {iterations}");
                }
                for (x, y) in a.cameras.iter().zip(&b.cameras) {
                    assert!((x.translation - y.translation).amax() <= 1e-11 * (1.0 + x.translation.amax()));
                    assert!((x.intrinsics[0] - y.intrinsics[0]).abs() <= 1e-11 * x.intrinsics[0]);
                }
            }
        }
    }
}

#[test]
fn malformed_files_are_refused_at_their_line() {
    let good = "2 2 3\n0 0 1.5 -2\n1 0 3 4\n1 1 5 6\n";
    // 9 values per camera, 3 per point.
    let values: String = (0..24).map(|k| format!("{}\n", 0.5 + k as f64)).collect();
    assert!(bal::read_bal(&format!("{good}{values}")).is_ok());
    let cases: Vec<(String, usize, BalErrorKind)> = vec![
        (String::new(), 1, BalErrorKind::BadCount { field: 0 }),
        ("2 2\n".into(), 1, BalErrorKind::BadCount { field: 2 }),
        ("2 x 3\n".into(), 1, BalErrorKind::BadCount { field: 1 }),
        ("2 -2 3\n".into(), 1, BalErrorKind::BadCount { field: 1 }),
        (format!("{} 1 0\n", u64::MAX), 1, BalErrorKind::TooLarge),
        ("2 2 3\n0 0 1.5 -2\n".into(), 2, BalErrorKind::Truncated { expected: 24, found: 0 }),
        ("2 2 1\n2 0 1 1\n".into(), 2, BalErrorKind::CameraOutOfRange(2)),
        ("2 2 1\n0 7 1 1\n".into(), 2, BalErrorKind::PointOutOfRange(7)),
        ("2 2 1\n0 0 nan 1\n".into(), 2, BalErrorKind::BadNumber { field: 2 }),
        ("2 2 1\n0 0 1 inf\n".into(), 2, BalErrorKind::BadNumber { field: 3 }),
        ("2 2 1\n0 0 1\n".into(), 2, BalErrorKind::FieldCount { found: 3 }),
        ("2 2 1\n0 0 1 2 3\n".into(), 2, BalErrorKind::FieldCount { found: 5 }),
        ("2 2 1\n0 -1 1 2\n".into(), 2, BalErrorKind::BadIndex { field: 1 }),
        (format!("{good}{}", &values[..values.len() - 5]), 27, BalErrorKind::Truncated { expected: 24, found: 23 }),
        (format!("{good}{values}1\n"), 29, BalErrorKind::TrailingData),
        (format!("{good}{}", values.replacen("3.5", "3.5e999", 1)), 8, BalErrorKind::BadNumber { field: 0 }),
        // Counts far beyond the text: refused when the text ends, nothing
        // sized by them.
        (
            "1000000000000 1000000000 0\n".into(),
            1,
            BalErrorKind::Truncated { expected: 9_000_000_000_000 + 3_000_000_000, found: 0 },
        ),
        ("3 3 1000000000000000000\n0 0 1 1\n".into(), 2, BalErrorKind::Truncated { expected: 36, found: 0 }),
        // Nothing holds a camera or a point in no observation.
        (format!("2 2 2\n0 0 1 1\n0 1 1 1\n{values}"), 1, BalErrorKind::UnobservedCamera(1)),
        (format!("2 2 2\n0 0 1 1\n1 0 1 1\n{values}"), 1, BalErrorKind::UnobservedPoint(1)),
    ];
    for (text, line, kind) in cases {
        let e = bal::read_bal(&text).unwrap_err();
        assert_eq!((e.line, &e.kind), (line, &kind), "{text:?}: {e}");
        assert!(!e.to_string().is_empty());
    }
}
