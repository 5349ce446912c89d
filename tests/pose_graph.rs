//! `rigid::pose_graph` on a synthetic ring of 60 poses with odometry and loop
//! closures (fixed seed, noise in rotation and translation, the initial
//! estimate composed from the noisy odometry): Levenberg–Marquardt and
//! Gauss–Newton reach the χ² that the noise predicts and the ground truth
//! within a few σ; the fixed pose stays; the gauge and bad ids are reported.

mod common;
use common::*;
use rigid::Pose3D;
use rigid::Vec3;
use rigid::g2o::Information::QuaternionVector as QV;
use rigid::g2o::{self, Edge, PoseGraph, Vertex};
use rigid::pose_graph::{self, GraphError, Options, ProblemError, Stop};
use rigid::se3::{self, Mat6, Vec6};
use rigid::solver::{Initialization, Method, Problem, Variable, initialize};

const N: usize = 60;
const SIGMA_T: f64 = 0.05;
const SIGMA_R: f64 = 0.01;

/// The information of the measurement noise: diag(σ_t⁻², σ_r⁻²).
fn information() -> Mat6 {
    let (t, r) = (SIGMA_T.powi(-2), SIGMA_R.powi(-2));
    Mat6::from_diagonal(&Vec6::new(t, t, t, r, r, r))
}

fn noise(rng: &mut Rng) -> Pose3D {
    let n = Vec6::new(
        rng.normal() * SIGMA_T,
        rng.normal() * SIGMA_T,
        rng.normal() * SIGMA_T,
        rng.normal() * SIGMA_R,
        rng.normal() * SIGMA_R,
        rng.normal() * SIGMA_R,
    );
    se3::exp(&n)
}

/// The ground truth and the problem: poses on a rising circle, edges k→k+1
/// and a loop closure k→k+10 every 5 poses, each measurement the truth
/// perturbed as e^n·Z (the left increment of the residual).
fn ring() -> (Vec<Pose3D>, PoseGraph) {
    let mut rng = Rng::new(1800);
    let truth: Vec<Pose3D> = (0..N)
        .map(|k| {
            let a = k as f64 * 2.0 * std::f64::consts::PI / N as f64;
            Pose3D::from_xyz_ypr(10.0 * a.cos(), 10.0 * a.sin(), 0.05 * k as f64, a + 1.5, 0.1 * a.sin(), 0.05)
        })
        .collect();
    let info = information();
    let mut edges = Vec::new();
    let measure = |i: usize, j: usize, rng: &mut Rng| {
        let z = truth[j].inverse_compose(&truth[i]);
        Edge { from: i as u64, to: j as u64, measurement: z.compose(&noise(rng)), information: info }
    };
    for k in 0..N - 1 {
        edges.push(measure(k, k + 1, &mut rng));
    }
    for k in (0..N - 10).step_by(5) {
        edges.push(measure(k, k + 10, &mut rng));
    }
    // The initial estimate: the noisy odometry composed from the first pose.
    let mut init = vec![truth[0]];
    for e in edges.iter().take(N - 1) {
        let last = *init.last().unwrap();
        init.push(last.compose(&e.measurement));
    }
    let vertices = init.iter().enumerate().map(|(k, p)| Vertex { id: k as u64, pose: *p }).collect();
    (truth, PoseGraph { vertices, edges, fixed: vec![0], priors: Vec::new() })
}

fn worst_error(truth: &[Pose3D], g: &PoseGraph) -> (f64, f64) {
    let (mut t, mut r) = (0.0f64, 0.0f64);
    for (a, v) in truth.iter().zip(&g.vertices) {
        let d = se3::log(&a.inverse_compose(&v.pose));
        t = t.max(d.fixed_rows::<3>(0).norm());
        r = r.max(d.fixed_rows::<3>(3).norm());
    }
    (t, r)
}

#[test]
fn every_method_and_start_reaches_the_noise_floor() {
    let methods = [Method::Dogleg, Method::LevenbergMarquardt, Method::GaussNewton];
    let starts = [Initialization::Chordal, Initialization::None];
    for (method, initialization) in methods.into_iter().flat_map(|m| starts.map(|i| (m, i))) {
        let lm = format!("{method:?} from {initialization:?}");
        let (truth, mut g) = ring();
        let m = g.edges.len();
        let dof = 6 * m - 6 * (N - 1);
        let before = worst_error(&truth, &g);
        let options = Options { method, initialization, ..Options::default() };
        let s = pose_graph::optimize(&mut g, &options).unwrap();
        assert_eq!(s.initialization, initialization, "a pure pose graph is initialized as asked");
        let chi2 = 2.0 * s.final_cost;
        assert!(s.final_cost < s.initial_cost, "lm {lm}");
        assert!(chi2 > 0.4 * dof as f64 && chi2 < 1.8 * dof as f64, "lm {lm}: χ² {chi2} for {dof} dof");
        assert!(matches!(s.stop, Stop::Gradient | Stop::Step | Stop::Cost), "lm {lm}: {:?}", s.stop);
        let after = worst_error(&truth, &g);
        assert!(after.0 < 0.5 * before.0 && after.0 < 30.0 * SIGMA_T, "lm {lm}: {after:?} from {before:?}");
        assert!(after.1 < 30.0 * SIGMA_R, "lm {lm}: {after:?}");
        assert_eq!(g.vertices[0].pose, truth[0], "the fixed pose stays");
        // Each accepted step lowers the cost, from where the iterations start.
        let mut last = s.start_cost;
        for it in s.iterations.iter().filter(|i| i.accepted) {
            assert!(it.cost < last, "{lm}");
            last = it.cost;
        }
        assert_eq!(s.accepted(), s.iterations.iter().filter(|i| i.accepted).count());
    }
}

#[test]
fn both_methods_agree_and_survive_a_g2o_round_trip() {
    let (_, g) = ring();
    let mut text = String::new();
    g2o::write_g2o(&g, QV, &mut text).unwrap();
    let mut a = g2o::read_g2o(&text, QV).unwrap();
    let mut b = g.clone();
    let sa = pose_graph::optimize(&mut a, &Options::default()).unwrap();
    let sb = pose_graph::optimize(&mut b, &Options { method: Method::GaussNewton, ..Options::default() }).unwrap();
    assert!((sa.final_cost - sb.final_cost).abs() <= 1e-6 * sb.final_cost, "{} {}", sa.final_cost, sb.final_cost);
    for (u, v) in a.vertices.iter().zip(&b.vertices) {
        assert!(se3::log(&u.pose.inverse_compose(&v.pose)).amax() < 1e-6);
    }
}

#[test]
fn the_gauge_and_bad_graphs_are_reported() {
    let (_, mut g) = ring();
    g.fixed.clear();
    let before = g.vertices.clone();
    let gauge = Err(GraphError::Problem(ProblemError::Unconstrained(0)));
    assert_eq!(pose_graph::optimize(&mut g, &Options { method: Method::GaussNewton, ..Options::default() }), gauge);
    assert_eq!(g.vertices, before, "nothing moves when the gauge is free");
    let (_, mut g) = ring();
    g.edges[3].to = 999;
    assert_eq!(pose_graph::optimize(&mut g, &Options::default()), Err(GraphError::UnknownVertex(999)));
    let (_, mut g) = ring();
    g.fixed = g.vertices.iter().map(|v| v.id).collect();
    assert_eq!(pose_graph::optimize(&mut g, &Options::default()).unwrap().stop, Stop::NothingToDo);
    g.fixed = vec![0];
    g.edges.clear();
    let lone = Err(GraphError::Problem(ProblemError::Unconstrained(1)));
    assert_eq!(pose_graph::optimize(&mut g, &Options::default()), lone, "a free pose without factors");
}

#[test]
fn robust_kernels_resist_outliers() {
    use rigid::pose_graph::Robust;
    for k in [Robust::Huber(2.0), Robust::Cauchy(2.0)] {
        // ρ' against central differences of ρ.
        for s in [0.1, 3.9, 4.1, 50.0, 1e4] {
            let h = 1e-6 * s;
            let num = (k.rho(s + h).0 - k.rho(s - h).0) / (2.0 * h);
            assert!((num - k.rho(s).1).abs() < 1e-6 * (1.0 + num.abs()), "{k:?} at {s}");
        }
    }
    // Five loop closures replaced by gross outliers (1 m, 0.5 rad off).
    let outlier = se3::exp(&Vec6::new(1.0, -1.0, 0.5, 0.5, 0.0, -0.3));
    let (truth, mut plain) = ring();
    for k in 0..5 {
        let e = &mut plain.edges[N - 1 + 2 * k];
        e.measurement = e.measurement.compose(&outlier);
    }
    let mut robust = plain.clone();
    pose_graph::optimize(&mut plain, &Options::default()).unwrap();
    let s = pose_graph::optimize(&mut robust, &Options { robust: Robust::Cauchy(3.0), ..Options::default() }).unwrap();
    let (bad, good) = (worst_error(&truth, &plain), worst_error(&truth, &robust));
    assert!(good.0 < 0.5 * bad.0 && good.1 < 0.5 * bad.1, "robust {good:?} vs plain {bad:?}");
    assert!(s.final_cost < s.initial_cost);
    // The SLAM setup: a kernel on the loop closures only, of the width of
    // a 6-row residual's 95 % χ² quantile (width 0).
    let (_, mut graph) = ring();
    for k in 0..5 {
        let e = &mut graph.edges[N - 1 + 2 * k];
        e.measurement = e.measurement.compose(&outlier);
    }
    let (mut p, _) = pose_graph::problem(&graph).unwrap();
    for k in N - 1..graph.edges.len() {
        p.set_robust(k, Some(Robust::Cauchy(0.0))).unwrap();
    }
    let s = p.optimize(&Options::default()).unwrap();
    assert!(s.stop.converged());
    for (k, v) in graph.vertices.iter_mut().enumerate() {
        if let Some(rigid::solver::Variable::Pose(x)) = p.variable(k) {
            v.pose = *x;
        }
    }
    let per_factor = worst_error(&truth, &graph);
    assert!(per_factor.0 < 0.5 * bad.0 && per_factor.1 < 0.5 * bad.1, "{per_factor:?} vs plain {bad:?}");
    assert_eq!(Robust::Cauchy(0.0).for_dimension(6), Robust::Cauchy(12.591587f64.sqrt()));
    assert_eq!(Robust::Huber(2.0).for_dimension(3), Robust::Huber(2.0));
    assert_eq!(p.set_robust(graph.edges.len(), None), Err(ProblemError::UnknownFactor(graph.edges.len())));
    assert_eq!(p.set_robust(0, Some(Robust::Huber(-1.0))), Err(ProblemError::InvalidOption));
}

#[test]
fn marginals_match_monte_carlo() {
    // A chain of 6 poses with one loop closure: re-solved for 400 draws of
    // the measurement noise, the spread of the last pose about the truth (in
    // the default right increment, X = X̄·e^ε) against the marginal covariance.
    let mut rng = Rng::new(1801);
    let truth: Vec<Pose3D> =
        (0..6).map(|k| Pose3D::from_xyz_ypr(k as f64, 0.3 * k as f64, 0.0, 0.2 * k as f64, 0.05, 0.0)).collect();
    let info = information();
    let pairs = [(0usize, 1usize), (1, 2), (2, 3), (3, 4), (4, 5), (0, 5)];
    let problem = |rng: &mut Rng| {
        let edges = pairs
            .iter()
            .map(|&(i, j)| Edge {
                from: i as u64,
                to: j as u64,
                measurement: truth[j].inverse_compose(&truth[i]).compose(&noise(rng)),
                information: info,
            })
            .collect();
        let vertices = truth.iter().enumerate().map(|(k, p)| Vertex { id: k as u64, pose: *p }).collect();
        PoseGraph { vertices, edges, fixed: vec![0], priors: Vec::new() }
    };
    let g = problem(&mut rng);
    let cov = pose_graph::marginal_covariances(&g, &Options::default(), &[0, 5]).unwrap();
    assert!(cov[0].is_none(), "a fixed pose has no marginal");
    let c = cov[1].unwrap();
    let mut sum = Mat6::zeros();
    let draws = 400;
    for _ in 0..draws {
        let mut g = problem(&mut rng);
        pose_graph::optimize(&mut g, &Options::default()).unwrap();
        let e = se3::log(&truth[5].inverse().compose(&g.vertices[5].pose));
        sum += e * e.transpose();
    }
    let mc = sum / draws as f64;
    for k in 0..6 {
        let ratio = mc[(k, k)] / c[(k, k)];
        assert!((0.8..1.25).contains(&ratio), "variance {k}: Monte Carlo / marginal = {ratio}");
    }
    let (_, mut free) = ring();
    free.fixed.clear();
    let gauge = Err(GraphError::Problem(ProblemError::Unconstrained(0)));
    assert_eq!(pose_graph::marginal_covariances(&free, &Options::default(), &[3]), gauge);
}

/// A graph of random poses (rotations of any angle) joined by exact
/// measurements: a chain and random chords.
fn exact_graph(rng: &mut Rng, n: usize) -> (Vec<Pose3D>, Problem) {
    let truth: Vec<Pose3D> = (0..n).map(|_| rng.pose()).collect();
    let mut p = Problem::new();
    for (k, x) in truth.iter().enumerate() {
        // Every free pose starts at the identity: far from the truth.
        p.add_pose(&if k == 0 { *x } else { Pose3D::identity() }, k == 0).unwrap();
    }
    let mut info = information();
    info[(0, 4)] = 3.0;
    info[(4, 0)] = 3.0;
    for k in 1..n {
        p.add_between(k - 1, k, &truth[k].inverse_compose(&truth[k - 1]), &info).unwrap();
    }
    for _ in 0..n {
        let (i, j) = ((rng.next_u64() as usize) % n, (rng.next_u64() as usize) % n);
        if i != j {
            p.add_between(i, j, &truth[j].inverse_compose(&truth[i]), &info).unwrap();
        }
    }
    (truth, p)
}

fn pose_at(p: &[Variable], k: usize) -> Pose3D {
    match p[k] {
        Variable::Pose(x) => x,
        _ => panic!("not a pose"),
    }
}

#[test]
fn auto_starts_from_the_chordal_relaxation_unless_the_start_fits() {
    let run = |g: &PoseGraph, initialization| {
        let mut g = g.clone();
        let s = pose_graph::optimize(&mut g, &Options { initialization, ..Options::default() }).unwrap();
        (s, g.vertices)
    };
    // The 99 % quantile of χ² with m = 6·edges degrees of freedom is about
    // m + z√(2m) + 2(z² − 1)/3 (Wilson–Hilferty is within 0.2 % of it here).
    let (truth, g) = ring();
    let dof = (6 * g.edges.len()) as f64;
    let quantile = dof + 2.33 * (2.0 * dof).sqrt() + 3.0;
    // The noisy odometry's start: χ² above the quantile.
    let (auto, x_auto) = run(&g, Initialization::Auto);
    let (chordal, x_chordal) = run(&g, Initialization::Chordal);
    assert!(2.0 * auto.initial_cost > 1.5 * quantile, "{}", auto.initial_cost);
    assert_eq!(auto.initialization, Initialization::Chordal);
    assert!(!auto.start_fit && !chordal.start_fit);
    assert_eq!((auto.final_cost, &x_auto), (chordal.final_cost, &x_chordal));
    // At the truth, χ² is a draw of χ² with 6·edges degrees of freedom:
    // within the quantile, the solve starts there, as Initialization::None.
    let mut at_truth = g.clone();
    for (v, t) in at_truth.vertices.iter_mut().zip(&truth) {
        v.pose = *t;
    }
    let (auto, x_auto) = run(&at_truth, Initialization::Auto);
    let (none, x_none) = run(&at_truth, Initialization::None);
    assert!(2.0 * auto.initial_cost < 0.95 * quantile, "{}", auto.initial_cost);
    assert_eq!(auto.initialization, Initialization::None);
    assert!(auto.start_fit && !none.start_fit);
    assert_eq!((auto.final_cost, &x_auto), (none.final_cost, &x_none));
    // 5 % above the quantile it is relaxed: the information scaled up moves
    // the same start past it.
    let scale = 1.05 * quantile / (2.0 * auto.initial_cost);
    for e in &mut at_truth.edges {
        e.information *= scale;
    }
    let relaxed = run(&at_truth, Initialization::Auto).0;
    assert_eq!((relaxed.initialization, relaxed.start_fit), (Initialization::Chordal, false));
}

#[test]
fn the_chordal_initialization_is_exact_on_exact_graphs() {
    let mut rng = Rng::new(1803);
    for n in [2, 5, 40, 300] {
        let (truth, p) = exact_graph(&mut rng, n);
        let x = initialize(&p).expect("a pure pose graph");
        for (k, t) in truth.iter().enumerate() {
            let e = se3::log(&t.inverse_compose(&pose_at(&x, k))).amax();
            assert!(e < 1e-9, "{n} poses, pose {k}: {e:e}");
        }
        assert_eq!(pose_at(&x, 0), truth[0], "the fixed pose keeps its value");
    }
}

#[test]
fn priors_anchor_the_chordal_initialization() {
    // No fixed pose: a prior on pose 2 holds the gauge.
    let mut rng = Rng::new(1804);
    let (truth, mut p) = exact_graph(&mut rng, 30);
    p.set_fixed(0, false).unwrap();
    p.add_prior(2, &truth[2], &information()).unwrap();
    let x = initialize(&p).unwrap();
    for (k, t) in truth.iter().enumerate() {
        assert!(se3::log(&t.inverse_compose(&pose_at(&x, k))).amax() < 1e-9, "pose {k}");
    }
    // Optimized from there, the exact graph is at its minimum at once.
    let s = p.optimize(&Options::default()).unwrap();
    assert_eq!(s.initialization, Initialization::Chordal);
    assert!(s.start_cost < 1e-12 && s.final_cost < 1e-12, "{s:?}");
}

#[test]
fn the_chordal_initialization_applies_to_pose_graphs_only() {
    let mut rng = Rng::new(1805);
    let (_, mut p) = exact_graph(&mut rng, 10);
    let q = p.add_point(&Vec3::new(1.0, 2.0, 3.0), false).unwrap();
    p.add_point_observation(3, q, &Vec3::new(0.5, 0.0, 1.0), &rigid::Mat3::identity()).unwrap();
    assert!(initialize(&p).is_none());
    let s = p.optimize(&Options::default()).unwrap();
    assert_eq!(s.initialization, Initialization::None, "started where it was");
    assert_eq!(s.start_cost, s.initial_cost);
    // A rotation without information where it is the only link: singular.
    let mut p = Problem::new();
    p.add_pose(&Pose3D::identity(), true).unwrap();
    p.add_pose(&Pose3D::identity(), false).unwrap();
    let mut info = information();
    for k in 3..6 {
        info[(k, k)] = 0.0;
    }
    p.add_between(0, 1, &Pose3D::from_xyz_ypr(1.0, 0.0, 0.0, 0.3, 0.0, 0.0), &info).unwrap();
    assert!(initialize(&p).is_none());
}

/// The rotation noise (rad) of the odometry the ring's start composes.
const WIND: f64 = 1.0;

#[test]
fn the_chordal_start_reaches_the_minimum_the_file_start_misses() {
    // A ring whose start composes odometry with 1 rad of rotation noise.
    let mut rng = Rng::new(1806);
    let n = 200;
    let truth: Vec<Pose3D> = (0..n)
        .map(|k| {
            let a = k as f64 * 2.0 * std::f64::consts::PI / n as f64;
            Pose3D::from_xyz_ypr(10.0 * a.cos(), 10.0 * a.sin(), 0.0, a + 1.5, 0.0, 0.0)
        })
        .collect();
    let mut p = Problem::new();
    let mut start = truth[0];
    for k in 0..n {
        p.add_pose(&start, k == 0).unwrap();
        let z = truth[(k + 1) % n].inverse_compose(&truth[k]).compose(&se3::exp(&Vec6::new(
            0.0,
            0.0,
            0.0,
            WIND * rng.normal(),
            WIND * rng.normal(),
            WIND * rng.normal(),
        )));
        start = start.compose(&z);
    }
    let info = information();
    for k in 0..n {
        let z = truth[(k + 1) % n].inverse_compose(&truth[k]);
        p.add_between(k, (k + 1) % n, &z.compose(&noise(&mut rng)), &info).unwrap();
    }
    let mut from_file = p.clone();
    let chordal = p.optimize(&Options::default()).unwrap();
    let file = from_file.optimize(&Options { initialization: Initialization::None, ..Options::default() }).unwrap();
    assert!(chordal.stop.converged(), "{:?}", chordal.stop);
    // From the wound-up start the local method stops in a far worse minimum.
    assert!(chordal.final_cost * 10.0 < file.final_cost, "{} {}", chordal.final_cost, file.final_cost);
    assert!(chordal.iterations.len() < 10, "{}", chordal.iterations.len());
}

#[test]
fn undetermined_directions_are_reported() {
    // Pose 1 is tied to the fixed pose 0 by an edge without rotation
    // information: its rotation is not determined.
    // The dogleg says so; Gauss–Newton cannot factor H and stops; LM's
    // damping hides it (only an unknown without any information shows).
    for method in [Method::Dogleg, Method::LevenbergMarquardt, Method::GaussNewton] {
        let mut p = Problem::new();
        p.add_pose(&Pose3D::identity(), true).unwrap();
        let start = Pose3D::from_xyz_ypr(0.5, 0.2, 0.0, 0.3, 0.1, 0.0);
        p.add_pose(&start, false).unwrap();
        let mut info = information();
        for k in 3..6 {
            info[(k, k)] = 0.0;
        }
        p.add_between(0, 1, &Pose3D::from_xyz_ypr(1.0, 0.0, 0.0, 0.0, 0.0, 0.0), &info).unwrap();
        let options = Options { method, ..Options::default() };
        let s = p.optimize(&options).unwrap();
        match method {
            Method::Dogleg => assert!(s.rank_deficient && s.stop.converged(), "{s:?}"),
            Method::GaussNewton => assert_eq!(s.stop, Stop::Singular),
            Method::LevenbergMarquardt => assert!(!s.rank_deficient && s.stop.converged(), "{s:?}"),
        }
        if method != Method::GaussNewton {
            assert!(s.final_cost < 1e-12, "{method:?}: the determined directions are solved");
        }
    }
    // A pose no factor informs at all: a zero diagonal, whatever the method.
    let mut p = Problem::new();
    p.add_pose(&Pose3D::identity(), true).unwrap();
    p.add_pose(&Pose3D::identity(), false).unwrap();
    p.add_between(0, 1, &Pose3D::identity(), &Mat6::zeros()).unwrap();
    let s = p.optimize(&Options { method: Method::LevenbergMarquardt, ..Options::default() }).unwrap();
    assert!(s.rank_deficient, "{s:?}");
    let (_, mut g) = ring();
    assert!(!pose_graph::optimize(&mut g, &Options::default()).unwrap().rank_deficient);
}

#[test]
fn the_default_tolerance_stops_within_it_of_the_minimum() {
    // The defaults (with the Newton-decrement look-ahead) against a solve to
    // round-off, from the file's start and from the chordal start.
    for initialization in [Initialization::Chordal, Initialization::None] {
        let (_, mut a) = ring();
        let mut b = a.clone();
        let defaults = Options { initialization, ..Options::default() };
        let tight = Options { cost_tolerance: 1e-15, gradient_tolerance: 1e-13, max_iterations: 500, ..defaults };
        let sa = pose_graph::optimize(&mut a, &defaults).unwrap();
        let sb = pose_graph::optimize(&mut b, &tight).unwrap();
        assert_eq!(sa.stop, Stop::Cost, "{sa:?}");
        let gap = (sa.final_cost - sb.final_cost) / sb.final_cost;
        assert!((0.0..=defaults.cost_tolerance).contains(&gap), "{initialization:?}: {gap:e}");
        assert!(sa.iterations.len() < sb.iterations.len(), "the look-ahead saves iterations");
    }
}

/// A graph whose measurements disagree far beyond their information (χ²
/// ≈ 10³ per degree of freedom, like GTSAM's pose3example): Gauss–Newton
/// converges only linearly there.
fn large_residual_graph(seed: u64) -> Problem {
    let mut rng = Rng::new(seed);
    let truth: Vec<Pose3D> = (0..6).map(|_| rng.pose()).collect();
    let mut p = Problem::new();
    for (k, x) in truth.iter().enumerate() {
        p.add_pose(x, k == 0).unwrap();
    }
    let info = Mat6::from_diagonal(&Vec6::new(1e4, 1e4, 1e4, 1e5, 1e5, 1e5));
    for (i, j) in [(0, 1), (1, 2), (2, 3), (3, 4), (4, 5), (0, 2), (1, 3), (2, 4), (0, 5), (1, 4)] {
        let big = se3::exp(&Vec6::from_fn(|r, _| rng.normal() * if r < 3 { 3.0 } else { 0.8 }));
        p.add_between(i, j, &truth[j].inverse_compose(&truth[i]).compose(&big), &info).unwrap();
    }
    p
}

#[test]
fn large_residuals_converge_within_the_accuracy() {
    // Gauss–Newton's rate here is 0.2–0.9 per step (up to 170 steps to
    // round-off); the extrapolated steps of a steady rate (Aitken) take the
    // defaults to 1e-6 of the minimum on every seed in 98 iterations in all,
    // where plain steps need 141 and stop 2.3e-6 above it on seed 2.
    let tight = Options { cost_tolerance: 1e-15, gradient_tolerance: 1e-13, max_iterations: 500, ..Options::default() };
    let mut total = 0;
    for seed in 4000..4008 {
        let mut a = large_residual_graph(seed);
        let mut b = a.clone();
        let sa = a.optimize(&Options::default()).unwrap();
        let sb = b.optimize(&tight).unwrap();
        assert!(sb.final_cost > 1e5, "{seed}: a large-residual problem ({})", sb.final_cost);
        let gap = (sa.final_cost - sb.final_cost) / sb.final_cost;
        assert!((0.0..=1e-6).contains(&gap), "{seed}: {gap:e}");
        assert_eq!(sa.stop, Stop::Cost, "{seed}");
        total += sa.iterations.len();
    }
    assert!(total <= 110, "{total} iterations");
}
