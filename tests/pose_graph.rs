//! `rigid::pose_graph` on a synthetic ring of 60 poses with odometry and loop
//! closures (fixed seed, noise in rotation and translation, the initial
//! estimate composed from the noisy odometry): Levenberg–Marquardt and
//! Gauss–Newton reach the χ² that the noise predicts and the ground truth
//! within a few σ; the fixed pose stays; the gauge and bad ids are reported.

mod common;
use common::*;
use rigid::Pose3D;
use rigid::g2o::{self, Edge, PoseGraph, Vertex};
use rigid::pose_graph::{self, GraphError, Options, ProblemError, Stop};
use rigid::se3::{self, Mat6, Vec6};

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
    (truth, PoseGraph { vertices, edges, fixed: vec![0] })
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
fn levenberg_marquardt_and_gauss_newton_reach_the_noise_floor() {
    for lm in [true, false] {
        let (truth, mut g) = ring();
        let m = g.edges.len();
        let dof = 6 * m - 6 * (N - 1);
        let before = worst_error(&truth, &g);
        let s = pose_graph::optimize(&mut g, &Options { levenberg_marquardt: lm, ..Options::default() }).unwrap();
        let chi2 = 2.0 * s.final_cost;
        assert!(s.final_cost < s.initial_cost, "lm {lm}");
        assert!(chi2 > 0.4 * dof as f64 && chi2 < 1.8 * dof as f64, "lm {lm}: χ² {chi2} for {dof} dof");
        assert!(matches!(s.stop, Stop::Gradient | Stop::Step | Stop::Cost), "lm {lm}: {:?}", s.stop);
        let after = worst_error(&truth, &g);
        assert!(after.0 < 0.5 * before.0 && after.0 < 30.0 * SIGMA_T, "lm {lm}: {after:?} from {before:?}");
        assert!(after.1 < 30.0 * SIGMA_R, "lm {lm}: {after:?}");
        assert_eq!(g.vertices[0].pose, truth[0], "the fixed pose stays");
        // Each step Levenberg–Marquardt accepts lowers the cost (Gauss–Newton
        // takes every step).
        let mut last = s.initial_cost;
        for it in s.iterations.iter().filter(|i| i.accepted && lm) {
            assert!(it.cost < last);
            last = it.cost;
        }
    }
}

#[test]
fn both_methods_agree_and_survive_a_g2o_round_trip() {
    let (_, g) = ring();
    let mut text = String::new();
    g2o::write_g2o(&g, &mut text).unwrap();
    let mut a = g2o::read_g2o(&text).unwrap();
    let mut b = g.clone();
    let sa = pose_graph::optimize(&mut a, &Options::default()).unwrap();
    let sb = pose_graph::optimize(&mut b, &Options { levenberg_marquardt: false, ..Options::default() }).unwrap();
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
    assert_eq!(pose_graph::optimize(&mut g, &Options { levenberg_marquardt: false, ..Options::default() }), gauge);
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
}

#[test]
fn marginals_match_monte_carlo() {
    // A chain of 6 poses with one loop closure: re-solved for 400 draws of
    // the measurement noise, the spread of the last pose about the truth (in
    // the left increment) against the marginal covariance.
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
        PoseGraph { vertices, edges, fixed: vec![0] }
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
        let e = se3::log(&g.vertices[5].pose.compose(&truth[5].inverse()));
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
