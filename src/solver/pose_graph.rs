//! SE(3) pose graphs (tutorial §10) read from g2o or TORO files, solved by
//! [`crate::solver`]: each vertex a pose variable, each edge a relative-pose
//! factor, each prior a prior factor, the `FIX` ids fixed.
#![forbid(unsafe_code)]

use crate::g2o::PoseGraph;
use crate::se3::Mat6;
pub use crate::solver::{Iteration, Options, ProblemError, Robust, Stop, Summary};
use crate::solver::{Problem, Variable};
use std::collections::HashMap;

/// Why a graph cannot be optimized; the graph is unchanged.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum GraphError {
    /// An edge or a fixed id names no vertex.
    UnknownVertex(u64),
    /// The problem of the graph is rejected (variables are vertex indices).
    Problem(ProblemError),
}

impl From<ProblemError> for GraphError {
    fn from(e: ProblemError) -> Self {
        GraphError::Problem(e)
    }
}

/// The problem of a graph: variable k is vertex k; and each id's vertex.
pub fn problem(graph: &PoseGraph) -> Result<(Problem, HashMap<u64, usize>), GraphError> {
    let index: HashMap<u64, usize> = graph.vertices.iter().enumerate().map(|(k, v)| (v.id, k)).collect();
    let at = |id: u64| index.get(&id).copied().ok_or(GraphError::UnknownVertex(id));
    let mut fixed = vec![false; graph.vertices.len()];
    for &id in &graph.fixed {
        fixed[at(id)?] = true;
    }
    let mut p = Problem::new();
    p.reserve(graph.vertices.len(), graph.edges.len() + graph.priors.len());
    for (v, &f) in graph.vertices.iter().zip(&fixed) {
        p.add_pose(&v.pose, f)?;
    }
    for e in &graph.edges {
        p.add_between(at(e.from)?, at(e.to)?, &e.measurement, &e.information)?;
    }
    for r in &graph.priors {
        p.add_prior(at(r.id)?, &r.measurement, &r.information)?;
    }
    Ok((p, index))
}

/// Minimizes the graph's cost over its free vertices, in place.
pub fn optimize(graph: &mut PoseGraph, options: &Options) -> Result<Summary, GraphError> {
    optimize_with(graph, options, &mut |_| true)
}

/// As [`optimize`], calling `on_iteration` after each iteration (false stops).
pub fn optimize_with(
    graph: &mut PoseGraph,
    options: &Options,
    on_iteration: &mut dyn FnMut(&Iteration) -> bool,
) -> Result<Summary, GraphError> {
    let (mut p, _) = problem(graph)?;
    let summary = p.optimize_with(options, on_iteration)?;
    for (k, v) in graph.vertices.iter_mut().enumerate() {
        if let Some(Variable::Pose(x)) = p.variable(k) {
            v.pose = *x;
        }
    }
    Ok(summary)
}

/// The marginal covariances (6x6, over each pose's increment) of the
/// vertices `ids` at the graph's poses; None for a fixed vertex.
pub fn marginal_covariances(
    graph: &PoseGraph,
    options: &Options,
    ids: &[u64],
) -> Result<Vec<Option<Mat6>>, GraphError> {
    let (p, index) = problem(graph)?;
    let vars = ids
        .iter()
        .map(|id| index.get(id).copied().ok_or(GraphError::UnknownVertex(*id)))
        .collect::<Result<Vec<_>, _>>()?;
    let cov = p.marginal_covariances(options, &vars)?;
    Ok(cov.into_iter().map(|m| m.map(|m| Mat6::from_fn(|r, c| m[(r, c)]))).collect())
}
