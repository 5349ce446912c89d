//! SE(3) pose-graph least squares (tutorial §10): Gauss–Newton and
//! Levenberg–Marquardt over the between factors of [`crate::factors`], with
//! the left increment x ← e^ε·x (eq. 10.6), fixed poses as the gauge, robust
//! kernels, marginal covariances, and dense normal equations (the groundwork
//! of the §10 solver: the sparse factorization replaces [`solve_dense`] for
//! large graphs).
//!
//! The cost is `F = ½ Σ rₖᵀ Ωₖ rₖ` with `rₖ = log(Zₖ⁻¹·Xᵢ⁻¹·Xⱼ)`; χ² = 2F.
//! Levenberg–Marquardt damps with `λ·diag(H)` (Marquardt's scaling) and
//! updates λ by Nielsen's rule; a rejected step keeps the linearization,
//! so the next trial solves the same H with more damping.
#![forbid(unsafe_code)]

use crate::Pose3D;
use crate::factors::{self, Increment};
use crate::g2o::PoseGraph;
use crate::se3::{self, Mat6, Vec6};
use nalgebra::{DMatrix, DVector};
use std::collections::HashMap;

/// A robust kernel ρ on the squared Mahalanobis norm `s = rᵀΩr` of a factor:
/// the cost is `½ Σ ρ(sₖ)`, linearized by the weights `ρ'(sₖ)` (iteratively
/// reweighted least squares).
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Robust {
    /// ρ(s) = s.
    None,
    /// ρ(s) = s for s ≤ δ², else 2δ√s − δ² (linear in the norm beyond δ).
    Huber(f64),
    /// ρ(s) = δ²·ln(1 + s/δ²).
    Cauchy(f64),
}

impl Robust {
    /// (ρ(s), ρ'(s)).
    pub fn rho(self, s: f64) -> (f64, f64) {
        match self {
            Robust::None => (s, 1.0),
            Robust::Huber(d) if s <= d * d => (s, 1.0),
            Robust::Huber(d) => (2.0 * d * s.sqrt() - d * d, d / s.sqrt()),
            Robust::Cauchy(d) => {
                let d2 = d * d;
                (d2 * (s / d2).ln_1p(), 1.0 / (1.0 + s / d2))
            }
        }
    }
}

/// The method and its stopping rules.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Options {
    /// Levenberg–Marquardt (else Gauss–Newton, undamped).
    pub levenberg_marquardt: bool,
    pub max_iterations: usize,
    /// Stop when ‖g‖∞ ≤ this (g = Jᵀ Ω r, the cost's gradient).
    pub gradient_tolerance: f64,
    /// Stop when ‖δ‖ ≤ this · (‖x‖ + this), x the stacked log of the poses.
    pub step_tolerance: f64,
    /// Stop when an accepted step lowers F by less than this · F.
    pub cost_tolerance: f64,
    /// λ₀, the first damping (on diag(H), so dimensionless).
    pub initial_damping: f64,
    /// The kernel of every factor.
    pub robust: Robust,
}

impl Default for Options {
    fn default() -> Self {
        Options {
            levenberg_marquardt: true,
            max_iterations: 100,
            gradient_tolerance: 1e-10,
            step_tolerance: 1e-12,
            cost_tolerance: 1e-12,
            initial_damping: 1e-4,
            robust: Robust::None,
        }
    }
}

/// One iteration: the cost after it, ‖g‖∞ and ‖δ‖ of its linearization, λ,
/// and whether its step was accepted.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Iteration {
    pub cost: f64,
    pub gradient_norm: f64,
    pub step_norm: f64,
    pub damping: f64,
    pub accepted: bool,
}

/// Why the optimization stopped.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Stop {
    Gradient,
    Step,
    Cost,
    MaxIterations,
    /// No free variable, or no factor.
    NothingToDo,
    /// The normal equations could not be factored (an unconstrained
    /// direction: a pose without factors, or no fixed pose).
    Singular,
}

/// What `optimize` did.
#[derive(Clone, Debug, PartialEq)]
pub struct Summary {
    pub initial_cost: f64,
    pub final_cost: f64,
    pub iterations: Vec<Iteration>,
    pub stop: Stop,
}

/// Why a graph cannot be optimized.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum GraphError {
    /// An edge or a fixed id names no vertex.
    UnknownVertex(u64),
    /// The normal equations are not positive definite (marginals).
    Singular,
}

/// ½ Σ ρ(rᵀ Ω r) over the edges, the poses indexed by vertex.
fn cost(graph: &PoseGraph, poses: &[Pose3D], index: &HashMap<u64, usize>, robust: Robust) -> f64 {
    graph
        .edges
        .iter()
        .map(|e| {
            let (r, _, _) =
                factors::between(&poses[index[&e.from]], &poses[index[&e.to]], &e.measurement, Increment::Left);
            0.5 * robust.rho(r.dot(&(e.information * r))).0
        })
        .sum()
}

/// H = Σ w Jᵀ Ω J and g = Σ w Jᵀ Ω r over the free poses, w = ρ'(rᵀΩr)
/// (`column[k]`: the first row of pose k in the system, or None when fixed).
fn linearize(
    graph: &PoseGraph,
    poses: &[Pose3D],
    index: &HashMap<u64, usize>,
    column: &[Option<usize>],
    dim: usize,
    robust: Robust,
) -> (DMatrix<f64>, DVector<f64>) {
    let mut h = DMatrix::zeros(dim, dim);
    let mut g = DVector::zeros(dim);
    for e in &graph.edges {
        let (i, j) = (index[&e.from], index[&e.to]);
        let (r, ji, jj) = factors::between(&poses[i], &poses[j], &e.measurement, Increment::Left);
        let blocks: [(Option<usize>, Mat6); 2] = [(column[i], ji), (column[j], jj)];
        for (ca, ja) in &blocks {
            let Some(a) = *ca else { continue };
            let w = robust.rho(r.dot(&(e.information * r))).1;
            let wa: Mat6 = ja.transpose() * e.information * w;
            let ga: Vec6 = wa * r;
            for k in 0..6 {
                g[a + k] += ga[k];
            }
            for (cb, jb) in &blocks {
                let Some(b) = *cb else { continue };
                let hab: Mat6 = wa * jb;
                let mut view = h.view_mut((a, b), (6, 6));
                view += hab;
            }
        }
    }
    (h, g)
}

/// Solves `(H + λ·diag(H))·δ = −g` by Cholesky; None when not positive definite.
fn solve_dense(h: &DMatrix<f64>, g: &DVector<f64>, damping: f64) -> Option<DVector<f64>> {
    let mut a = h.clone();
    for k in 0..a.nrows() {
        a[(k, k)] += damping * h[(k, k)];
    }
    let chol = a.cholesky()?;
    Some(chol.solve(&-g))
}

/// The vertex index of each id, the first row of each free vertex in the
/// system, and the system's size; every id an edge or `fixed` names checked.
type Layout = (HashMap<u64, usize>, Vec<Option<usize>>, usize);

fn layout(graph: &PoseGraph) -> Result<Layout, GraphError> {
    let index: HashMap<u64, usize> = graph.vertices.iter().enumerate().map(|(k, v)| (v.id, k)).collect();
    for id in graph.edges.iter().flat_map(|e| [e.from, e.to]).chain(graph.fixed.iter().copied()) {
        if !index.contains_key(&id) {
            return Err(GraphError::UnknownVertex(id));
        }
    }
    let mut column = vec![None; graph.vertices.len()];
    let mut dim = 0;
    for (k, v) in graph.vertices.iter().enumerate() {
        if !graph.fixed.contains(&v.id) {
            column[k] = Some(dim);
            dim += 6;
        }
    }
    Ok((index, column, dim))
}

/// The marginal covariances (6x6, over the left increment ε of each pose)
/// of the vertices `ids` at the graph's current poses: the diagonal blocks
/// of H⁻¹, H = Σ w Jᵀ Ω J (the robust weights at the current residuals).
/// None for a fixed vertex; `GraphError::Singular` when H is not positive
/// definite (an unconstrained direction).
pub fn marginal_covariances(
    graph: &PoseGraph,
    options: &Options,
    ids: &[u64],
) -> Result<Vec<Option<Mat6>>, GraphError> {
    let (index, column, dim) = layout(graph)?;
    let poses: Vec<Pose3D> = graph.vertices.iter().map(|v| v.pose).collect();
    let (h, _) = linearize(graph, &poses, &index, &column, dim, options.robust);
    let chol = h.cholesky().ok_or(GraphError::Singular)?;
    ids.iter()
        .map(|id| {
            let k = *index.get(id).ok_or(GraphError::UnknownVertex(*id))?;
            Ok(column[k].map(|a| {
                let mut e = DMatrix::zeros(dim, 6);
                for i in 0..6 {
                    e[(a + i, i)] = 1.0;
                }
                let x = chol.solve(&e);
                let block = x.rows(a, 6);
                Mat6::from_fn(|r, c| 0.5 * (block[(r, c)] + block[(c, r)]))
            }))
        })
        .collect()
}

/// Minimizes the graph's cost over its free vertices (those not in
/// `graph.fixed`), in place, and returns what happened.
pub fn optimize(graph: &mut PoseGraph, options: &Options) -> Result<Summary, GraphError> {
    let (index, column, dim) = layout(graph)?;
    let mut poses: Vec<Pose3D> = graph.vertices.iter().map(|v| v.pose).collect();
    let mut f = cost(graph, &poses, &index, options.robust);
    let mut summary = Summary { initial_cost: f, final_cost: f, iterations: Vec::new(), stop: Stop::MaxIterations };
    if dim == 0 || graph.edges.is_empty() {
        summary.stop = Stop::NothingToDo;
        return Ok(summary);
    }
    let (mut h, mut g) = linearize(graph, &poses, &index, &column, dim, options.robust);
    let mut lambda = if options.levenberg_marquardt { options.initial_damping } else { 0.0 };
    let mut nu = 2.0;
    for _ in 0..options.max_iterations {
        let gradient_norm = g.amax();
        if gradient_norm <= options.gradient_tolerance {
            summary.stop = Stop::Gradient;
            break;
        }
        let Some(delta) = solve_dense(&h, &g, lambda) else {
            if options.levenberg_marquardt && lambda < 1e16 {
                lambda = if lambda == 0.0 { options.initial_damping } else { lambda * nu };
                nu *= 2.0;
                continue;
            }
            summary.stop = Stop::Singular;
            break;
        };
        let step_norm = delta.norm();
        let trial: Vec<Pose3D> = poses
            .iter()
            .zip(&column)
            .map(|(p, c)| match c {
                Some(a) => se3::exp(&Vec6::from_iterator(delta.rows(*a, 6).iter().copied())).compose(p),
                None => *p,
            })
            .collect();
        let f_new = cost(graph, &trial, &index, options.robust);
        // The decrease the linear model predicts: −gᵀδ − ½ δᵀHδ.
        let predicted = -(g.dot(&delta)) - 0.5 * delta.dot(&(&h * &delta));
        let rho = if predicted > 0.0 { (f - f_new) / predicted } else { -1.0 };
        let accepted = f_new.is_finite() && (!options.levenberg_marquardt || rho > 0.0);
        summary.iterations.push(Iteration {
            cost: if accepted { f_new } else { f },
            gradient_norm,
            step_norm,
            damping: lambda,
            accepted,
        });
        if accepted {
            let decrease = f - f_new;
            let x_norm: f64 = poses.iter().map(|p| se3::log(p).norm_squared()).sum::<f64>().sqrt();
            poses = trial;
            f = f_new;
            if options.levenberg_marquardt {
                lambda *= (1.0f64 / 3.0).max(1.0 - (2.0 * rho - 1.0).powi(3));
                nu = 2.0;
            }
            if step_norm <= options.step_tolerance * (x_norm + options.step_tolerance) {
                summary.stop = Stop::Step;
                break;
            }
            if decrease.abs() <= options.cost_tolerance * f.max(f64::MIN_POSITIVE) {
                summary.stop = Stop::Cost;
                break;
            }
            (h, g) = linearize(graph, &poses, &index, &column, dim, options.robust);
        } else {
            lambda *= nu;
            nu *= 2.0;
        }
    }
    for (v, p) in graph.vertices.iter_mut().zip(&poses) {
        v.pose = *p;
    }
    summary.final_cost = f;
    Ok(summary)
}
